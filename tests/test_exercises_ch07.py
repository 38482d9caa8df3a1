"""The checked exercises of notebook 07: each expected answer against an independent value — the PSD integral of
the force balances of tests/exercise_references.py with EN 12299's W_b and Sperling's B(f) written from their
formulas — and a wrong answer gets "not yet" with the hint."""

import pytest
from exercise_support import check_verdicts

import exercise_references as ref
import railsusp_nb as rs
from railsusp_nb.exercises import EXERCISES, ch07
from railsusp_nb.paper import PAPER_OPERATING_POINT as OP


def _skyhook(actuator_hz=None) -> ref.End:
    return ref.quarter_car(rs.MK3, ref.skyhook(OP.best_c_sky, OP.fc, OP.zeta, actuator_hz))


def _wb_rms(end: ref.End) -> float:
    return ref.rms(lambda f: ref.w_b(f) * end.acc(f), OP.A_r, OP.speed)


def test_07_1_the_weighted_rms_by_a_psd_integral():
    check_verdicts("07.1", wrong=1.201)          # the unweighted figure
    by_psd = 100 * _wb_rms(ref.quarter_car(rs.MK3)) / rs.G_STANDARD
    assert EXERCISES["07.1"].expected() == pytest.approx(by_psd, rel=ref.WEIGHTED_RMS_RTOL)


def test_07_2_the_slow_actuator_s_cost_by_psd_integrals():
    check_verdicts("07.2", wrong=5.0)          # the unweighted loss
    by_psd = 100 * (_wb_rms(_skyhook(ch07.SLOW_ACTUATOR_HZ)) / _wb_rms(_skyhook()) - 1)
    # 100 (a/a0 − 1) with a and a0 each good to WEIGHTED_RMS_RTOL: an absolute error of 100 · 2 · that [%]
    assert EXERCISES["07.2"].expected() == pytest.approx(by_psd, abs=200 * ref.WEIGHTED_RMS_RTOL)
    assert 0 < by_psd < 10


def test_07_3_sperling_s_index_by_a_psd_integral():
    check_verdicts("07.3", wrong=1.81)           # the passive vehicle's
    by_psd = ref.sperling_wz(_skyhook(ch07.REAL_ACTUATOR_HZ).acc, OP.A_r, OP.speed)
    # W_z = (2 ∫ B² S)^0.15 takes 0.15 of the mean square's relative error, twice the r.m.s.'s
    assert EXERCISES["07.3"].expected() == pytest.approx(by_psd, rel=0.3 * ref.WEIGHTED_RMS_RTOL)
