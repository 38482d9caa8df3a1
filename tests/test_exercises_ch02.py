"""The checked exercises of notebook 02: each right answer is what the chapter derives or measures, computed a
second, independent way, and a wrong answer gets "not yet" with the hint."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

import railsusp_nb as rs
from railsusp_nb.exercises import ch02
from railsusp_nb.paper import PAPER_OPERATING_POINT as OP
from exercise_support import cell, check_verdicts, printed, printed_basis

NOTEBOOK = "02_step_verification.ipynb"


def test_a_step_down_settles_at_minus_the_rise():
    # static consistency: at rest no spring is strained; the tail of the ringing is far below the tolerance
    assert ch02.settled_after_step_down() == pytest.approx(-1e3 * OP.step_height * OP.step_duration, abs=1e-3)
    assert "settled at -60.000 mm" in printed(NOTEBOOK, "ex-2-1-solution")


def test_the_downhill_standing_deflection_is_the_static_formula():
    p = rs.MK3
    k_static = 1.0 / (1.0 / p.k_sz + 1.0 / p.k_rz)
    formula = -1e3 * OP.best_c_sky * (-2 * OP.gradient) * OP.speed / k_static
    # the simulation settles to the formula within the ringing left after 60 s (measured: < 1e-6 mm)
    assert ch02.standing_deflection_downhill() == pytest.approx(formula, abs=1e-3)
    assert ch02.standing_deflection_downhill() > 0       # downhill: the sign of the climb's deflection turned


def test_the_ringing_decay_is_the_one_measured_on_the_simulation():
    measured = float(re.search(r"peak-to-peak ratio: measured ([\d.]+)", printed_basis(NOTEBOOK)).group(1))
    assert ch02.ringing_decay() == pytest.approx(measured, abs=5e-5)   # the four printed digits


@pytest.mark.parametrize("key, wrong", [("02.1", 60.0), ("02.2", -26.3), ("02.3", 0.95)])
def test_right_unanswered_and_wrong_with_the_hint(key, wrong):
    check_verdicts(key, wrong)


def test_a_chapter_imported_alone_does_not_hide_the_others():
    # a fresh interpreter: importing one chapter's module must not keep grade() from loading the rest
    code = "from railsusp_nb.exercises import ch01, grade; print(grade('02.3', None).status)"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert run.stdout.strip() == "unanswered"


def test_the_questions_name_the_inputs_the_checks_use():
    assert ch02.STEP_DOWN == -OP.step_height and "height=-OP.step_height" in cell(NOTEBOOK, "ex-2-1").source
    assert ch02.DOWNHILL == -2 * OP.gradient and "gradient=-2 * OP.gradient" in cell(NOTEBOOK, "ex-2-2").source
    assert f"{-100 * ch02.DOWNHILL:g} % downhill" in cell(NOTEBOOK, "ex-2-2").source
