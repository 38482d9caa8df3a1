"""The checked exercises of notebook 05: each expected answer against an independent value from the force balances
of tests/exercise_references.py — the closed loop's static gain, the PSD integral of the deflection, and the exact
peak of the gradient transition — and a wrong answer gets "not yet" with the hint."""

import math

import pytest
from exercise_support import check_verdicts
from scipy.optimize import minimize_scalar

import exercise_references as ref
import railsusp_nb as rs
from railsusp_nb.exercises import EXERCISES, ch05
from railsusp_nb.paper import PAPER_OPERATING_POINT as OP


def _loop(c_sky: float) -> ref.End:
    """The practical law at the paper's cut-off (``c_sky`` 0: passive)."""
    return ref.quarter_car(rs.MK3, ref.skyhook(c_sky, OP.fc, OP.zeta) if c_sky else ref.PASSIVE)


def _defl(c_sky: float) -> float:
    return ref.rms(_loop(c_sky).defl, OP.A_r, OP.speed)


def test_05_1_the_ideal_law_s_offset_on_a_steeper_climb():
    check_verdicts("05.1", wrong=87.75)      # the right size with the wrong sign
    # the static gain of the deflection per unit track velocity of the ideal law's loop (Φ = c_sky s), times γV:
    # one polynomial evaluation at s = 0, against the chapter's k_static formula, a few roundings apart
    ideal = ref.quarter_car(rs.MK3, ref.skyhook(ch05.CLIMB_GAIN))
    settled = 1e3 * ideal.defl(0.0).real * ch05.CLIMB_GRADIENT * OP.speed
    assert EXERCISES["05.1"].expected() == pytest.approx(settled, rel=1e-12)


def test_05_2_the_gain_of_least_deflection():
    check_verdicts("05.2", wrong=93.0)         # the ideal law's, not the 0.1 Hz curve's
    least = minimize_scalar(lambda c: _defl(1e3 * c), bounds=(30.0, 150.0), method="bounded",
                            options={"xatol": 1e-4}).x
    # a minimum is ill-conditioned: a relative error ε of the r.m.s. moves it by √(2ε/κ), κ = σ''/σ [(kN·s/m)⁻²]
    # (here from the reference's own curvature); ε = RMS_RTOL covers both r.m.s. routes, and the two searches stop
    # within their xatol (1e-3 and 1e-4 kN·s/m)
    kappa = (_defl(1e3 * (least + 1)) - 2 * _defl(1e3 * least) + _defl(1e3 * (least - 1))) / _defl(1e3 * least)
    assert kappa > 0
    assert EXERCISES["05.2"].expected() == pytest.approx(least, abs=math.sqrt(2 * ref.RMS_RTOL / kappa) + 1.1e-3)


def test_05_3_the_best_gain_at_the_paper_s_cutoff_by_brute_force():
    check_verdicts("05.3", wrong=30.0)
    gain = EXERCISES["05.3"].expected()
    climb = OP.gradient * OP.speed

    def travel(c_sky):
        # the gradient transition of the exercise (1 %, 0.2 m/s², from t = 0, 30 s) met at 3σ of the random deflection
        peak = ref.ramp_hold_peak(_loop(c_sky).defl, OP.accel_limit, climb / OP.accel_limit, 30.0)
        return peak + 3 * _defl(c_sky), _defl(c_sky)

    budget, passive_defl = travel(0.0)
    margins = []
    for c in (gain, gain + 1.0):
        worst, defl = travel(1e3 * c)
        margins.append(((worst - budget) / budget, (defl - passive_defl) / passive_defl))
    # the package's peak is the largest sample of a 10 ms zero-order-hold run: the sampling and the hold's half-step
    # shift change a smooth peak of the body's period (ω ≈ π/s) only at second order, (ω · 10 ms)²/8 ≈ 1.2e-4 of
    # it, in the design's and in the passive budget's: each travel margin must exceed twice that for the verdict on
    # the grid to be the same by both routes (the r.m.s. deflections agree to RMS_RTOL)
    (travel_in, defl_in), (travel_out, _) = margins
    assert travel_in < -2.5e-4 and travel_out > 2.5e-4 and defl_in < -1e3 * ref.RMS_RTOL
    # acceleration falls with the gain here, so the best gain is the largest that fits the limits
    assert ref.rms(_loop(1e3 * gain).acc, OP.A_r, OP.speed) < ref.rms(_loop(1e3 * (gain - 1)).acc, OP.A_r, OP.speed)
