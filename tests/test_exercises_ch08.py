"""Notebook 08's exercises: each answer is what the chapter's text and tables say, and a wrong answer gets "not yet"
with its hint."""

import pytest

import railsusp_nb as rs
from exercise_support import check_verdicts, printed
from railsusp_nb.exercises import EXERCISES, grade

NOTEBOOK = "08_whole_coach.ipynb"


def test_8_1_the_rear_wheelset_is_2_l_plus_a_behind():
    check_verdicts("08.1", 0.3)
    assert EXERCISES["08.1"].expected() == pytest.approx(2 * (8.0 + 1.3) / 31.0, rel=1e-12)
    assert grade("08.1", 0.6).right and not grade("08.1", 0.61).right      # 3 significant figures
    assert "Exercise 08.1: right — 0.6 s." in printed(NOTEBOOK, "ex-8-1-solution")


def test_8_2_is_the_manchester_body_pitch_mode():
    check_verdicts("08.2", 1.08)                                          # the bounce frequency, not the pitch
    assert EXERCISES["08.2"].expected() == pytest.approx(1.309, abs=5e-4)
    assert "right — 1.309 Hz" in printed(NOTEBOOK, "ex-8-2-solution")


def test_8_3_the_first_bounce_zero_meets_the_bounce_mode_at_a_slow_trains_speed():
    check_verdicts("08.3", 31.0)
    speed = EXERCISES["08.3"].expected()
    bounce = next(m for m in rs.modes(rs.coach(rs.MK3_COACH)) if m.owner == "z_c").natural_hz
    assert speed / (4 * rs.MK3_COACH.l) == pytest.approx(bounce, rel=1e-12)
    assert float(rs.geometric_filters(rs.MK3_COACH, bounce, speed)[0]) < 1e-12
    assert f"right — {speed:.4g} m/s" in printed(NOTEBOOK, "ex-8-3-solution")


def test_8_4_the_rear_rides_worse_and_the_word_is_checked_without_case():
    check_verdicts("08.4", "front")
    assert EXERCISES["08.4"].expected() == "rear" and grade("08.4", " Rear ").right
    assert "right — 'rear'" in printed(NOTEBOOK, "ex-8-4-solution")
