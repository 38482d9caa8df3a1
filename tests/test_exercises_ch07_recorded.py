"""The exercise of notebook 07's section on recordings: its expected answer is the hand computation the solution
shows, with W_b from the standard's formula (tests/exercise_references.py), and a wrong answer gets "not yet" with
the hint."""

from __future__ import annotations

import math

import pytest

import exercise_references as ref
from railsusp_nb.exercises import EXERCISES, ch07_recorded as ex, grade


def _by_hand() -> float:
    # |W_b| from EN 12299's formula written in the tests, not the package's filter
    return 6 * ex.TONE_AMPLITUDE / math.sqrt(2) * abs(ref.w_b(ex.TONE_HZ))


def test_expected_is_the_hand_computation():
    """The report's vertical part equals 6·A|W_b(f)|/√2 to 2e-4 (the start-up transient after 5 s, e^{−1.78·5};
    6.3 Hz has a whole number of periods in 5 s), well inside the exercise's 0.5 %."""
    expected = EXERCISES[ex.KEY].expected()
    assert expected == pytest.approx(_by_hand(), rel=2e-4)
    assert 0.5 < expected < 1.5


def test_the_solution_is_right_and_a_wrong_answer_gets_the_hint():
    assert grade(ex.KEY, _by_hand()).right
    wrong = grade(ex.KEY, math.sqrt(2) * _by_hand())     # forgot the √2
    assert wrong.status == "wrong" and "Hint: a sinusoid of amplitude A has the r.m.s. A/√2" in wrong.message
    assert grade(ex.KEY, None).status == "unanswered"
