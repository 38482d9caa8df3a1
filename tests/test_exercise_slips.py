"""The check names a student's common slips on every numeric exercise without giving the answer away: a unit off by
a thousand, a percentage for a fraction (or the reverse), a wrong sign, text or a list or NaN where a number is
asked; and the right answer stays right."""

from numbers import Real

import pytest

from railsusp_nb.exercises import EXERCISES, grade

grade("01.1", None)                       # loads every chapter's exercises
NUMERIC = sorted(key for key, e in EXERCISES.items()
                 if isinstance(e.expected(), Real) and not isinstance(e.expected(), bool) and e.expected() != 0)


def test_the_slips_are_checked_on_every_numeric_exercise():
    assert len(NUMERIC) >= 25


@pytest.mark.parametrize("key", NUMERIC)
def test_each_slip_is_named_and_the_answer_is_not_given_away(key):
    exercise = EXERCISES[key]
    right = exercise.expected()
    assert grade(key, right).right
    for factor, words in ((1e3, "1000 times the right one"), (1e-3, "1/1000 of the right one"),
                          (1e2, "100 times the right one"), (1e-2, "1/100 of the right one")):
        verdict = grade(key, factor * right)
        assert verdict.status == "wrong" and words in verdict.message, (factor, verdict.message)
        assert f"{right:.4g}" not in verdict.message.split("Hint:")[0]
        if exercise.unit:
            assert f"The answer is in {exercise.unit}." in verdict.message
    verdict = grade(key, -1e3 * right)
    assert "1000 times the right one and the wrong sign" in verdict.message
    assert "right size but the wrong sign" in grade(key, -right).message


@pytest.mark.parametrize("key", NUMERIC)
def test_an_answer_of_the_wrong_kind_is_told_what_kind_is_expected(key):
    right = EXERCISES[key].expected()
    assert "the answer must be a number" in grade(key, f"{right}").message
    assert "remove the quotes" in grade(key, f"{right}").message
    assert "not a finite number" in grade(key, float("nan")).message
    assert "float(...) of the one item" in grade(key, [right]).message


def test_an_answer_near_no_slip_gets_the_plain_verdict_with_its_tolerance():
    right = EXERCISES["01.2"].expected()
    message = grade("01.2", 1.3 * right).message
    assert "is not the answer (to within" in message and "times the right one" not in message
