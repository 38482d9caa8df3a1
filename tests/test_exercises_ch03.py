"""The checked exercises of notebook 03: each right answer is what the chapter computes, by a second, independent
method where one exists, and a wrong answer gets "not yet" with the hint."""

from __future__ import annotations

import re

import numpy as np
import pytest
from scipy.linalg import solve_continuous_lyapunov

import railsusp_nb as rs
from railsusp_nb.exercises import ch03, grade
from railsusp_nb.paper import PAPER_OPERATING_POINT as OP
from exercise_support import cell, check_verdicts, printed, printed_basis

NOTEBOOK = "03_random_track.ipynb"
TRACK = rs.RandomTrack(OP.A_r, OP.speed)


def test_the_sampled_spread_is_that_of_a_long_sample():
    # 4e5 samples: the sample std has a relative standard error of 1/sqrt(2 n) ~ 1e-3, so 5e-3 is five of them
    t = rs.time_grid(100.0, ch03.SAMPLE_TIME)
    assert TRACK.sample_velocity(t, seed=7).std() == pytest.approx(ch03.sampled_velocity_std(), rel=5e-3)
    # and the chapter's 1 ms sample: twice the step, 1/sqrt(2) of the spread
    shown = float(re.search(r"velocity std ([\d.]+) m/s", printed_basis(NOTEBOOK)).group(1))
    assert shown == pytest.approx(ch03.sampled_velocity_std(1e-3), abs=2e-3)


def test_the_rms_scales_with_the_square_root_of_the_speed():
    # white input: the output variance is proportional to the PSD, hence to V (an independent argument)
    assert ch03.acc_at_speed(ch03.FAST) == pytest.approx(ch03.passive_acc() * np.sqrt(ch03.FAST / OP.speed),
                                                         rel=1e-12)


def test_the_lyapunov_answer_is_scipy_s_and_the_psd_integral_s():
    model = rs.quarter_car(rs.MK3)
    keep = [i for i, s in enumerate(model.states) if s != "z_t"]
    g = (model.G[:, 0] - model.lift)[keep]
    P = solve_continuous_lyapunov(model.A[np.ix_(keep, keep)], -TRACK.intensity * np.outer(g, g))
    c = model.C[model.output_index("zdd_v"), keep]
    by_hand = 100 * np.sqrt(c @ P @ c) / rs.G_STANDARD
    by_psd = 100 * rs.rms_from_psd(model, TRACK, "zdd_v")["zdd_v"] / rs.G_STANDARD
    assert ch03.passive_acc() == pytest.approx(by_hand, rel=1e-9)
    assert ch03.passive_acc() == pytest.approx(by_psd, rel=1e-9)
    assert "r.m.s. body acceleration 1.2013 %g" in printed(NOTEBOOK, "ex-3-3-solution")


@pytest.mark.parametrize("key, wrong", [("03.1", 0.391), ("03.2", 1.201), ("03.3", 2.284)])
def test_right_unanswered_and_wrong_with_the_hint(key, wrong):
    check_verdicts(key, wrong)


def test_four_significant_figures_means_four():
    # 03.3 asks for 4 significant figures: an answer off in the fourth digit is wrong
    assert not grade("03.3", ch03.passive_acc() * 1.002).right


def test_the_questions_name_the_inputs_the_checks_use():
    assert f"{1e3 * ch03.SAMPLE_TIME:g} ms" in cell(NOTEBOOK, "ex-3-1").source
    assert f"{ch03.FAST:g} m/s" in cell(NOTEBOOK, "ex-3-2").source
