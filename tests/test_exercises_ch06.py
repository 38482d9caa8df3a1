"""The exercises of notebook 06: each expected answer against an independent value — the PSD integral of the force
balances of tests/exercise_references.py, a least-squares line through the paper's printed rows, and the roots of the
mis-signed loop's characteristic polynomial — and the check tells right from wrong (with the hint) and unanswered
from both."""


import numpy as np
import pytest
from scipy.optimize import brentq

import exercise_references as ref
from railsusp_nb import MK3, G_STANDARD, paper
from railsusp_nb.exercises import EXERCISES, _framework, ch06, grade

# every chapter's exercises, not only this one's: grade() fills the registry itself only while it is empty, and
# other test modules in this process may rely on that
_framework._load_chapters()

P = paper.PAPER_OPERATING_POINT
HAND = ref.quarter_car(MK3)
KEYS = ("06.1", "06.2", "06.3", "06.4")


def _acc_pct_g(end: ref.End, speed: float) -> float:
    return 100 * ref.rms(end.acc, P.A_r, speed) / G_STANDARD


def test_the_speed_reproduces_the_paper_s_passive_acceleration_and_is_near_km_h():
    speed = ch06.speed_for_paper_passive_acc()
    # the PSD integral at that speed (not the √V scaling): the r.m.s. of two routes (RMS_RTOL)
    assert _acc_pct_g(HAND, speed) == pytest.approx(paper.PAPER_PASSIVE.acc_pct_g, rel=ref.RMS_RTOL)
    # the chapter: within half a per cent of 31 x 3.6 = 111.6 (the km/h hypothesis), so 111.6 is right too
    assert speed == pytest.approx(3.6 * P.speed, rel=0.005)
    assert grade("06.1", 3.6 * P.speed).right


def test_row_30_if_proportional_is_the_least_squares_line_and_far_below_the_printed_row():
    rows = [r for r in paper.PAPER_ACTIVE if r.c_sky >= 40e3]
    c = np.array([r.c_sky for r in rows])
    slope = np.linalg.lstsq(c[:, None], np.array([r.acc_pct_g for r in rows]), rcond=None)[0][0]
    # two proportional fits of rows printed to ±5e-4 %g at 40 kN·s/m and above: their slopes differ by at most
    # 5e-4/40e3 per N·s/m, their predictions at 30 kN·s/m by 30/40 of 5e-4
    predicted = ch06.row_30_if_proportional()
    assert predicted == pytest.approx(30e3 * slope, abs=0.75 * 5e-4)
    printed = next(r.acc_pct_g for r in paper.PAPER_ACTIVE if r.c_sky == 30e3)
    assert printed / predicted > 1.1                 # the chapter: row 30 is 13 % above the line


def test_the_mis_signed_limit_is_where_a_root_of_the_characteristic_polynomial_crosses_the_axis():
    def max_real(c_sky):          # f = +c_sky ż_v: Φ = −c_sky s
        return max(ref.quarter_car(MK3, ref.skyhook(-c_sky)).eigenvalues().real)

    by_roots = brentq(max_real, 1e3, 1e5, xtol=1e-9)
    # the package bisects to 1e-9 relative on its stability test, whose margin (1e-12 of max|A| ≈ 2e-9 /s on Re λ)
    # moves the limit by 2e-9 / (dRe λ/dc ≈ 1/(2 m_b) = 1.3e-5 per N·s/m) ≈ 2e-4 N·s/m, 3e-8 of it
    limit = 1e3 * ch06.mis_signed_limit_kN()
    assert limit == pytest.approx(by_roots, rel=5e-8)
    body = ref.lowest_pair(HAND.eigenvalues())
    own = 2 * ref.damping_ratio(body) * abs(body) * MK3.m_b
    assert limit == pytest.approx(own, rel=0.1)      # the chapter: about the body mode's own damping coefficient
    assert limit < min(paper.PAPER_GAINS)            # so every gain of Table 3 is unstable mis-signed


def test_the_paper_s_reduction_at_30_exceeds_ours_and_its_worst_row_is_50():
    change = ch06.paper_reduction_at_30_pct()
    assert round(change) == -34
    skyhook = ref.quarter_car(MK3, ref.skyhook(30e3, P.fc, P.zeta))
    ours = 100 * (_acc_pct_g(skyhook, P.speed) / _acc_pct_g(HAND, P.speed) - 1)
    assert change < ours < 0                         # the paper's tables reduce more at 30 kN s/m than our model
    changes = {r.c_sky: 100 * (r.acc_pct_g / paper.PAPER_PASSIVE.acc_pct_g - 1) for r in paper.PAPER_ACTIVE}
    assert max(changes, key=changes.get) == 50e3 and round(changes[50e3]) == -3


@pytest.mark.parametrize("key", KEYS)
def test_the_check_says_right_wrong_with_the_hint_or_not_answered(key):
    exercise = EXERCISES[key]
    expected = exercise.expected()
    assert grade(key, expected).right
    assert grade(key, None).status == "unanswered"
    wrong = grade(key, expected * (1 + 3 * exercise.rtol))
    assert wrong.status == "wrong" and "not yet" in wrong.message and exercise.hint in wrong.message
    assert grade(key, "a word").status == "wrong"
