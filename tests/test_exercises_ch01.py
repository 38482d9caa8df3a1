"""The checked exercises of notebook 01: each right answer is what the chapter shows, computed a second way where
one exists, and a wrong answer gets "not yet" with the hint."""

from __future__ import annotations

import re

import numpy as np
import pytest

import railsusp_nb as rs
from railsusp_nb.exercises import EXERCISES, ch01
from exercise_support import cell, check_verdicts, printed, printed_basis

NOTEBOOK = "01_model.ipynb"


def test_the_bogie_coefficient_is_minus_k_sz_over_m_t():
    # the hand derivation of the exercise: the node passes the bag spring's force on to the bogie
    assert ch01.bogie_midpoint_coefficient() == pytest.approx(-rs.MK3.k_sz / rs.MK3.m_t, rel=1e-12)
    assert "entry of A: -464.0 1/s²" in printed(NOTEBOOK, "ex-1-1-solution")


def test_the_bounce_frequency_is_the_one_the_chapter_prints():
    shown = re.search(r"vehicle body: oscillatory, ([\d.]+) Hz", printed_basis(NOTEBOOK)).group(1)
    assert f"{EXERCISES['01.2'].expected():.3f}" == shown


def test_the_orifice_trend_matches_the_damping_ratios_the_solution_prints():
    pairs = re.findall(r"damping ratio ([\d.]+) \(rs\.MK3: ([\d.]+)\)", printed(NOTEBOOK, "ex-1-3-solution"))
    assert len(pairs) == 2
    trend = tuple("rises" if float(changed) > float(reference) else "falls" for changed, reference in pairs)
    assert EXERCISES["01.3"].expected() == trend == ("rises", "falls")


def test_the_isolation_onset_agrees_with_a_fine_grid():
    # an independent method: the first grid point above the body mode where |z_v/z_t| < 1 (grid step 1e-5 Hz)
    f = np.arange(0.48, 1.0, 1e-5)
    T = 2 * np.pi * f * np.abs(rs.frequency_response(rs.quarter_car(rs.MK3), "z_v", "zd_t", f))
    first = f[np.argmax(T < 1.0)]
    assert EXERCISES["01.4"].expected() == pytest.approx(first, abs=1e-5)
    assert f"|z_v/z_t| = 1 at {EXERCISES['01.4'].expected():.4f} Hz" in printed(NOTEBOOK, "ex-1-4-solution")


@pytest.mark.parametrize("key, wrong", [("01.1", 464.0), ("01.2", 0.879), ("01.3", ("rises", "rises")),
                                        ("01.4", 0.669)])
def test_right_unanswered_and_wrong_with_the_hint(key, wrong):
    check_verdicts(key, wrong)


def test_the_question_names_the_dampings_the_check_uses():
    text = cell(NOTEBOOK, "ex-1-3").source
    for c_rz in ch01.ORIFICE_DAMPINGS:
        assert f"{c_rz / 1e3:g} kN·s/m" in text
