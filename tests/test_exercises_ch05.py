"""The checked exercises of notebook 05: each expected answer agrees with an independent computation of what the
chapter asks, and a wrong answer gets "not yet" with the hint."""

import numpy as np
import pytest
from exercise_support import check_verdicts

import railsusp_nb as rs
from railsusp_nb.exercises import EXERCISES

TRACK = rs.RandomTrack(2.5e-7, 31.0)


def test_05_1_the_ideal_law_s_offset_on_a_steeper_climb():
    check_verdicts("05.1", wrong=87.75)      # the right size with the wrong sign
    offset = EXERCISES["05.1"].expected()
    # independent: the settled value of the sweep's own simulation of the climb
    two_percent = rs.GradientTransition(gradient=0.02)
    swept = rs.sweep(rs.MK3, TRACK, c_sky=[50e3], fc=None, transition=two_percent).gradient_settled_mm[0]
    assert offset == pytest.approx(swept, rel=1e-9)


def test_05_2_the_gain_of_least_deflection():
    check_verdicts("05.2", wrong=93.0)         # the ideal law's, not the 0.1 Hz curve's
    gain = EXERCISES["05.2"].expected()
    defl = [rs.ride_quality(rs.MK3, rs.Skyhook(1e3 * c, 0.1, 0.7), TRACK).defl for c in (gain - 1, gain, gain + 1)]
    assert defl[1] < defl[0] and defl[1] < defl[2]
    grid = rs.sweep(rs.MK3, TRACK, c_sky=np.arange(50e3, 100e3, 0.1e3), fc=[0.1])
    assert grid.c_sky[np.argmin(grid.defl)] / 1e3 == pytest.approx(gain, abs=0.1)


def test_05_3_the_best_gain_at_the_paper_s_cutoff_by_brute_force():
    check_verdicts("05.3", wrong=30.0)
    gain = EXERCISES["05.3"].expected()
    passive_defl = rs.ride_quality(rs.MK3, None, TRACK).defl
    budget = rs.gradient_peak(rs.MK3, None, TRACK) + 3 * passive_defl

    def fits(c):
        design = rs.Skyhook(1e3 * c, 0.1, 0.7)
        ride = rs.ride_quality(rs.MK3, design, TRACK)
        return ride.defl <= passive_defl and rs.gradient_peak(rs.MK3, design, TRACK) + 3 * ride.defl <= budget

    # acceleration falls with the gain here, so the best gain is the largest that fits the limits
    assert fits(gain) and not fits(gain + 1.0)
