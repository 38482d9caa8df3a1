"""The Padé lesson: the approximants are right as rational functions, their rational model is solved exactly, and
they still miss the exact delays."""

import math

import numpy as np
import pytest

import railsusp_nb as rs
from railsusp_nb.core.random import (delayed_relative, pade_coefficients, pade_factors, pade_realisation,
                                     pade_variances, spectrum, transfer)
from railsusp_nb.core.systems import wheelset_delays

TRACK = rs.RandomTrack(2.5e-7, 31.0)


def test_pade_coefficients_are_the_classical_ones():
    np.testing.assert_allclose(pade_coefficients(1), [1.0, 1 / 2], rtol=1e-15)
    np.testing.assert_allclose(pade_coefficients(2), [1.0, 1 / 2, 1 / 12], rtol=1e-15)
    np.testing.assert_allclose(pade_coefficients(3), [1.0, 1 / 2, 1 / 10, 1 / 120], rtol=1e-15)
    with pytest.raises(ValueError, match="order"):
        pade_coefficients(21)


@pytest.mark.parametrize("order", [1, 3, 6])
def test_the_realisation_factors_and_the_delay_agree_where_they_must(order):
    tau, w = 0.6, np.array([0.1, 1.0, 5.0, 40.0])
    A, B, C, D = pade_realisation(tau, order)
    realised = np.array([C @ np.linalg.solve(1j * x * np.eye(order) - A, B) + D for x in w])
    E, Dj = pade_factors(np.array([tau]), w, order)
    np.testing.assert_allclose(realised, E[0], rtol=1e-12)             # one rational function, two evaluations
    np.testing.assert_allclose(np.abs(E[0]), 1.0, rtol=1e-14)          # an all-pass
    np.testing.assert_allclose(Dj[0], (E[0] - 1) / (1j * w), rtol=1e-9)
    # the phase is right only for ωτ ≲ n: at ωτ = 0.06 to ~10 digits for every order; at ωτ = 24 it is not
    assert abs(E[0][0] - np.exp(-1j * w[0] * tau)) < 1e-4
    assert abs(E[0][3] - np.exp(-1j * w[3] * tau)) > 0.1


def test_the_pade_model_is_solved_exactly():
    """Its Lyapunov variance against the trapezoidal integral of its own (rational, non-oscillating) spectrum."""
    system = rs.coach(rs.MK3_COACH)
    rows = np.array([system.output_index("zdd_c")])
    form, tau = delayed_relative(system), wheelset_delays(system, TRACK.speed)
    w = np.linspace(1e-4, 3000.0, 600001)
    psd = np.abs(transfer(spectrum(form, tau, rows), *pade_factors(tau, w, 3), w)[0]) ** 2
    quadrature = TRACK.intensity / math.pi * np.trapezoid(psd, w)
    # a 5 ms grid and a tail above 3000 rad/s below 1e-5 of the total
    assert pade_variances(form, tau, TRACK.intensity, rows, 3)[0] == pytest.approx(quadrature, rel=1e-4)


def test_the_lesson_pade_misses_the_ends_even_at_order_eight():
    lesson = rs.pade_lesson(rs.coach(rs.MK3_COACH), TRACK, orders=(2, 8))
    assert lesson.speed == 31.0 and lesson.f_hz.shape == (2000,)
    assert lesson.rms == rs.stationary_rms(rs.coach(rs.MK3_COACH), TRACK, ("zdd_c", "zdd_front", "zdd_rear"))
    for row in lesson.orders:
        # the rear floor's delay of 0.6 s makes ωτ ≈ 30 at the bogie modes: far beyond any order here
        assert abs(row.rms["zdd_rear"] / lesson.rms["zdd_rear"] - 1) > 0.01, row.order
        assert abs(row.band_error["zdd_rear"]) > 0.5, row.order
        # the peak (the body modes, below 1 Hz) is right; the error lives in the bogie band, small beside the peak
        assert row.psd["zdd_rear"].shape == lesson.f_hz.shape and 1e-3 < row.psd_error["zdd_rear"] < 0.1
