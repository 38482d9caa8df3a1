"""The checked exercises of notebook 04: each expected answer against an independent value from the force balances
of tests/exercise_references.py with the practical skyhook written as Φ(s) — their PSD integral, the roots of their
characteristic polynomial, and a root-found stability limit — and a wrong answer gets "not yet" with the hint."""

import pytest
from exercise_support import check_verdicts
from scipy.optimize import brentq

import exercise_references as ref
import railsusp_nb as rs
from railsusp_nb.exercises import EXERCISES
from railsusp_nb.paper import PAPER_OPERATING_POINT as OP


def _loop(c_sky: float, fc: float = OP.fc) -> ref.End:
    return ref.quarter_car(rs.MK3, ref.skyhook(c_sky, fc, OP.zeta))


def test_04_1_the_body_relative_to_the_rail_by_a_psd_integral():
    check_verdicts("04.1", wrong=1.0)
    ratio = EXERCISES["04.1"].expected()
    # the PSD integral of z_v − z_t per unit track velocity, (Z_v/U − 1)/s, passive and with the skyhook
    passive, skyhook = (ref.rms(end.body_to_rail, OP.A_r, OP.speed) for end in (ref.quarter_car(rs.MK3),
                                                                             _loop(OP.best_c_sky)))
    assert ratio == pytest.approx(passive / skyhook, rel=2 * ref.RMS_RTOL)     # a ratio of two
    assert ratio > 1.0                                    # the skyhook holds the body closer to the rail


def _body_damping(c_sky: float) -> float:
    # no mode naming: the body's pair is the slowest oscillatory one above the filter's pair near 0.1 Hz
    return ref.damping_ratio(ref.lowest_pair(_loop(c_sky).eigenvalues(), above_hz=0.2))


def test_04_2_the_gain_that_damps_the_body_mode_to_one_half():
    check_verdicts("04.2", wrong=30.0)
    gain = EXERCISES["04.2"].expected()
    by_roots = brentq(lambda c: _body_damping(c) - 0.5, 30e3, 100e3, xtol=1e-3) / 1e3
    # the expected answer's root-finding stops within 1 N·s/m (its xtol), this one within 1e-3 N·s/m; the damping
    # ratios agree to round-off (ROOT_RTOL), which moves the root by 1e-9 / (dζ/dc ≈ 1e-5 per N·s/m), far less
    assert gain == pytest.approx(by_roots, abs=1.1e-3)
    assert 0.3 < ref.natural_hz(ref.lowest_pair(_loop(1e3 * gain).eigenvalues(), above_hz=0.2)) < 0.5


def test_04_3_the_stability_limit_at_one_hertz_by_root_finding_on_the_roots():
    check_verdicts("04.3", wrong=803.0)      # the limit at 0.1 Hz is not the answer

    def max_real(c_sky: float) -> float:
        return max(_loop(c_sky, fc=1.0).eigenvalues().real)

    # stable from 0 up to the limit, and one crossing: checked on a grid of gains below it
    limit = brentq(max_real, 100e3, 300e3, xtol=1e-6)
    assert all(max_real(c) < 0 for c in [0.1 * k * limit for k in range(10)])
    # the expected answer is the lower end of a bisection bracket of relative width 1e-6, so it lies within 1e-6
    # below the crossing; the package's stability margin (1e-12 of max|A| on Re λ) moves it by ~1e-8 relative
    # (Re λ rises by 1.2e-6 /s per N·s/m there)
    assert EXERCISES["04.3"].expected() == pytest.approx(limit / 1e3, rel=1.1e-6)
