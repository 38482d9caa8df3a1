"""The checked exercises of notebook 04: each expected answer agrees with an independent computation of what the
chapter asks, and a wrong answer gets "not yet" with the hint."""

import math

import numpy as np
import pytest
from exercise_support import check_verdicts

import railsusp_nb as rs
from railsusp_nb.exercises import EXERCISES

TRACK = rs.RandomTrack(2.5e-7, 31.0)
PLANT = rs.quarter_car(rs.MK3)


def test_04_1_the_body_relative_to_the_rail_by_a_psd_integral():
    check_verdicts("04.1", wrong=1.0)
    ratio = EXERCISES["04.1"].expected()
    closed = rs.close_loop(PLANT, rs.Skyhook(30e3, 0.1, 0.7))
    # independent method: the PSD integral (adaptive quadrature), not the Lyapunov equation
    by_psd = rs.rms_from_psd(PLANT, TRACK, "z_vt")["z_vt"] / rs.rms_from_psd(closed, TRACK, "z_vt")["z_vt"]
    assert ratio == pytest.approx(by_psd, rel=1e-6)      # quadrature's tolerance, far below the 0.5 % asked for
    assert ratio > 1.0                                    # the skyhook holds the body closer to the rail


def test_04_2_the_gain_that_damps_the_body_mode_to_one_half():
    check_verdicts("04.2", wrong=30.0)
    gain = EXERCISES["04.2"].expected()
    eigenvalues = np.linalg.eigvals(rs.close_loop(PLANT, rs.Skyhook(1e3 * gain, 0.1, 0.7)).A)
    # no mode naming here: the slowest pair above the filter's 0.1 Hz is the body's
    pairs = sorted((abs(lam) / (2 * math.pi), -lam.real / abs(lam)) for lam in eigenvalues if lam.imag > 0)
    body_hz, damping = next(p for p in pairs if p[0] > 0.2)
    assert damping == pytest.approx(0.5, abs=1e-3) and 0.3 < body_hz < 0.5


def test_04_3_the_stability_limit_at_one_hertz():
    check_verdicts("04.3", wrong=803.0)      # the limit at 0.1 Hz is not the answer
    limit = EXERCISES["04.3"].expected()
    rs.close_loop(PLANT, rs.Skyhook(0.999 * 1e3 * limit, fc=1.0, zeta=0.7))
    with pytest.raises(rs.NotStableError):
        rs.close_loop(PLANT, rs.Skyhook(1.001 * 1e3 * limit, fc=1.0, zeta=0.7))
