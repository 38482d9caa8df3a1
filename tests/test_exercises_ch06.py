"""The exercises of notebook 06: each expected answer is what the chapter says it is, checked by an independent
route, and the check tells right from wrong (with the hint) and unanswered from both."""

import math

import numpy as np
import pytest

from railsusp_nb import MK3, RandomTrack, Skyhook, modes, paper, quarter_car, ride_quality
from railsusp_nb.exercises import EXERCISES, _framework, ch06, grade

# every chapter's exercises, not only this one's: grade() fills the registry itself only while it is empty, and
# other test modules in this process may rely on that
_framework._load_chapters()

P = paper.PAPER_OPERATING_POINT
TRACK = RandomTrack(P.A_r, P.speed)
KEYS = ("06.1", "06.2", "06.3", "06.4")


def test_the_speed_reproduces_the_paper_s_passive_acceleration_and_is_near_km_h():
    speed = ch06.speed_for_paper_passive_acc()
    # independent: run the model at that speed (a Lyapunov solve, not the sqrt(V) scaling); 1e-12 is round-off
    at = ride_quality(MK3, None, RandomTrack(P.A_r, speed))
    assert at.acc_pct_g == pytest.approx(paper.PAPER_PASSIVE.acc_pct_g, rel=1e-12)
    # the chapter: within half a per cent of 31 x 3.6 = 111.6 (the km/h hypothesis), so 111.6 is right too
    assert speed == pytest.approx(3.6 * P.speed, rel=0.005)
    assert grade("06.1", 3.6 * P.speed).right


def test_row_30_if_proportional_is_the_trend_line_and_far_below_the_printed_row():
    predicted = ch06.row_30_if_proportional()
    trend = {c.column: c for c in paper.table3_trend()}["acc_pct_g"]
    # proportional line and least-squares line agree within the last printed digit's rounding (5e-4 of 1.3)
    assert predicted == pytest.approx(trend.predicted, abs=5e-4)
    printed = next(r.acc_pct_g for r in paper.PAPER_ACTIVE if r.c_sky == 30e3)
    assert printed / predicted > 1.1                 # the chapter: row 30 is 13 % above the line


def test_the_mis_signed_limit_is_where_a_closed_loop_eigenvalue_crosses_the_axis():
    limit = 1e3 * ch06.mis_signed_limit_kN()
    plant = quarter_car(MK3)
    zd_v = plant.C[plant.output_index("zd_v")]

    def max_real(c):   # f = +c zd_v fed back by hand; the track's rigid mode (eigenvalue 0) left out
        eig = np.linalg.eigvals(plant.A + plant.B[:, [0]] @ (c * zd_v[None, :]))
        return max(e.real for e in eig if abs(e) > 1e-9)

    assert max_real(0.999 * limit) < 0 < max_real(1.001 * limit)
    body = next(m for m in modes(plant) if m.owner == "z_v")
    own = 2 * body.damping * 2 * math.pi * body.natural_hz * MK3.m_b
    assert limit == pytest.approx(own, rel=0.1)      # the chapter: about the body mode's own damping coefficient
    assert limit < min(paper.PAPER_GAINS)            # so every gain of Table 3 is unstable mis-signed


def test_the_paper_s_reduction_at_30_exceeds_ours_and_its_worst_row_is_50():
    change = ch06.paper_reduction_at_30_pct()
    assert round(change) == -34
    passive = ride_quality(MK3, None, TRACK)
    ours = 100 * (ride_quality(MK3, Skyhook(30e3, fc=P.fc, zeta=P.zeta), TRACK).acc / passive.acc - 1)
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
