"""Exact wheelbase delays in the stationary response of a coach: the closed form against the frequency-domain
quadrature, the zero-delay reduction to the quarter car, a long seeded simulation, and what is refused and why."""

import dataclasses

import numpy as np
import pytest
from scipy import linalg

import railsusp_nb as rs
from railsusp_nb.core.random import (delayed_relative, exact_factors, impulse_terms, spectral_variances, spectrum,
                                     transfer)
from railsusp_nb.core.systems import delay_step, wheelset_delays, whole_sample_shifts

TRACK31, TRACK55 = rs.RandomTrack(2.5e-7, 31.0), rs.RandomTrack(2.5e-7, 55.0)
RIDE = ("zdd_c", "zdd_front", "zdd_rear", "defl_front", "defl_rear")


def _system(params, controller=None):
    plant = rs.coach(params)
    return plant if controller is None else rs.close_loop(plant, controller)


# --- geometry ----------------------------------------------------------------------------------------------------

def test_delays_are_the_distances_behind_the_leading_wheelset_over_the_speed():
    tau = wheelset_delays(rs.coach(rs.MK3_COACH), 31.0)
    # one closed formula two ways, in IEEE arithmetic alone (no BLAS: the same bits on every CPU): x = l ± a rounds
    # twice (1.3 and the sum), x_1 − x_2 = 2.6 cancels 9.3 against 6.7 (errors 18.6 u over 2.6: 7.2 u), then the
    # division and the reference's literal and division: at most 10.2 u = 1.13e-15 (u = 2^-53)
    np.testing.assert_allclose(tau, np.array([0.0, 2.6, 16.0, 18.6]) / 31.0, rtol=1.2e-15)
    with pytest.raises(ValueError, match="speed"):
        wheelset_delays(rs.coach(rs.MK3_COACH), 0.0)
    with pytest.raises(ValueError, match="no wheelset positions"):
        wheelset_delays(dataclasses.replace(rs.coach(rs.MK3_COACH), positions={}), 31.0)


@pytest.mark.parametrize("params", [rs.MK3_COACH, rs.MANCHESTER_BENCHMARK], ids=["MK3", "Manchester"])
@pytest.mark.parametrize("speed", [20.0, 31.0, 55.0, 70.0])
def test_delay_step_makes_every_delay_a_whole_number_of_samples(params, speed):
    system = rs.coach(params)
    dt = delay_step(system, speed, 1e-3)
    assert 0.5e-3 < dt <= 1e-3
    shifts = whole_sample_shifts(wheelset_delays(system, speed), dt)
    np.testing.assert_allclose(shifts * dt, wheelset_delays(system, speed), rtol=1e-12, atol=1e-15)
    with pytest.raises(ValueError, match="does not divide the wheelset delay"):
        whole_sample_shifts(wheelset_delays(system, speed), dt * 1.01)


def test_geometric_filters_vanish_where_whole_wavelengths_fit_the_spans():
    p, V = rs.MK3_COACH, 31.0
    zeros_bounce = np.array([V / (4 * p.l), 3 * V / (4 * p.l), V / (4 * p.a)])
    zeros_pitch = np.array([V / (2 * p.l), V / p.l, V / (4 * p.a)])
    bounce, pitch = rs.geometric_filters(p, zeros_bounce, V)
    assert np.abs(bounce).max() < 1e-12
    bounce, pitch = rs.geometric_filters(p, zeros_pitch, V)
    assert np.abs(pitch).max() < 1e-12
    bounce, pitch = rs.geometric_filters(p, 0.0, V)
    assert (float(bounce), float(pitch)) == (1.0, 0.0)
    # the bounce filter is the mean of the four wheelsets' phases about the body's centre
    f = np.linspace(0.05, 10.0, 50)
    x = np.array(p.wheelset_positions)
    mean = np.abs(np.exp(2j * np.pi * np.outer(f, x) / V).mean(axis=1))
    np.testing.assert_allclose(rs.geometric_filters(p, f, V)[0], mean, atol=1e-13)


# --- the stationary r.m.s.: two independent methods ------------------------------------------------------------

CASES = [(rs.MK3_COACH, None, TRACK31), (rs.MK3_COACH, None, TRACK55), (rs.MANCHESTER_BENCHMARK, None, TRACK31),
         (rs.MANCHESTER_BENCHMARK, None, TRACK55), (rs.MK3_COACH, rs.Skyhook(30e3), TRACK31),
         (rs.MANCHESTER_BENCHMARK, rs.Skyhook(30e3, fc=None), TRACK55),
         (rs.MK3_COACH, rs.ModalSkyhook(30e3, 2e6, fc=0.1, actuator_hz=5.0), TRACK55)]


@pytest.mark.parametrize("params, controller, track", CASES,
                         ids=["MK3-31", "MK3-55", "Man-31", "Man-55", "MK3-local-31", "Man-ideal-55", "MK3-modal-55"])
def test_closed_form_and_frequency_domain_quadrature_agree(params, controller, track):
    system = _system(params, controller)
    exact = rs.stationary_rms(system, track)
    names = [name for name, value in exact.items() if value > 0.0]
    assert set(exact) - set(names) <= {"f_act_front", "f_act_rear"}        # a passive coach has no force
    rows = np.array([system.output_index(n) for n in names])
    variances, errors = spectral_variances(delayed_relative(system), wheelset_delays(system, track.speed),
                                           track.intensity, rows)
    for name, variance, error in zip(names, variances, errors):
        # the bound, 1e-6 relative; the quadrature's own error estimate must lie far inside it (else the
        # agreement would prove little); measured agreement ~1e-12
        assert abs(np.sqrt(variance) / exact[name] - 1.0) <= 1e-6, name
        assert error <= 1e-8 * variance, name


def test_rms_from_psd_is_the_quadrature_for_a_coach():
    system = _system(rs.MK3_COACH, rs.Skyhook(30e3))
    exact = rs.stationary_rms(system, TRACK31, "zdd_rear")["zdd_rear"]
    assert rs.rms_from_psd(system, TRACK31, "zdd_rear")["zdd_rear"] == pytest.approx(exact, rel=1e-6)
    with pytest.raises(ValueError, match="random walk"):
        rs.rms_from_psd(system, TRACK31, "z_c")


def test_output_psd_of_a_coach_is_the_delayed_sum_of_its_wheelsets():
    """track_response (absolute coordinates, one resolvent per wheelset) against the transfer function in the
    track-relative eigenbasis used by the quadrature: independent evaluations of the same spectrum."""
    system = _system(rs.MANCHESTER_BENCHMARK, rs.Skyhook(30e3))
    f = np.geomspace(0.05, 30.0, 200)
    tau = wheelset_delays(system, 31.0)
    rows = np.array([system.output_index(n) for n in RIDE])
    sp = spectrum(delayed_relative(system), tau, rows)
    w = 2 * np.pi * f
    relative = transfer(sp, *exact_factors(tau, w), w)
    for k, name in enumerate(RIDE):
        absolute = rs.track_response(system, TRACK31, name, f)
        # 1e-9 of the peak: the absolute form cancels the wheelsets' 1/f terms at low frequency
        assert np.abs(absolute - relative[k]).max() <= 1e-9 * np.abs(relative[k]).max(), name
        np.testing.assert_allclose(rs.output_psd(system, TRACK31, name, f), np.abs(absolute) ** 2 *
                                   TRACK31.velocity_psd, rtol=1e-12)


def test_van_loan_integral_of_an_interval_is_the_difference_of_two_lyapunov_solutions():
    form = delayed_relative(rs.coach(rs.MK3_COACH))
    A, n = form.A, form.A.shape[0]
    u = form.g[:, 0] - form.e
    span = 0.05     # short: the Van Loan block holds e^{-A span}, which grows with the fast modes
    block = np.zeros((2 * n, 2 * n))
    block[:n, :n], block[:n, n:], block[n:, n:] = -A, np.outer(u, u), A.T
    F = linalg.expm(block * span)
    van_loan = F[n:, n:].T @ F[:n, n:]
    phi = linalg.expm(A * span)
    P = linalg.solve_continuous_lyapunov(A, -np.outer(u, u))
    # the same integral two ways; round-off ~1e-14 of the Lyapunov solution
    assert np.abs(van_loan - (P - phi @ P @ phi.T)).max() <= 1e-11 * np.abs(P).max()


def test_each_wheelset_alone_has_a_pole_at_zero_but_the_four_together_have_a_finite_variance():
    model = rs.coach(rs.MK3_COACH)
    assert np.sum(np.abs(np.linalg.eigvals(model.A)) < 1e-9 * np.abs(model.A).max()) == 4
    with pytest.raises(ValueError, match="one track velocity integrated by one track state"):
        rs.track_relative(model)        # the one-wheelset coordinates leave three integrators: not stable
    assert 0.0 < rs.stationary_rms(model, TRACK31, "thdd_c")["thdd_c"] < np.inf


def test_outputs_without_a_stationary_rms_are_refused_with_the_reason():
    model = rs.coach(rs.MK3_COACH)
    with pytest.raises(ValueError, match="random walk"):
        rs.stationary_rms(model, TRACK31, "z_c")
    with pytest.raises(ValueError, match="lift applies to a system on one wheelset"):
        rs.stationary_rms(model, TRACK31, "zdd_c", lift=model.lift)
    with pytest.raises(ValueError, match="no wheelset positions"):
        rs.stationary_rms(dataclasses.replace(model, positions={}), TRACK31, "zdd_c")
    assert "z_c" not in rs.stationary_rms(model, TRACK31) and "th_c" in rs.stationary_rms(model, TRACK31)
    # white velocity passing straight into an output: refused unless the wheelsets at one delay cancel it
    H = model.H.copy()
    H[model.output_index("zdd_front"), :2] = [1.0, -1.0]
    direct = dataclasses.replace(model, H=H)
    with pytest.raises(ValueError, match="passes straight into it"):
        rs.stationary_rms(direct, TRACK31, "zdd_front")
    level = dataclasses.replace(direct, positions={d: 0.0 for d in model.disturbances})
    assert rs.stationary_rms(level, TRACK31, "zdd_front")["zdd_front"] > 0.0


def test_an_unstable_loop_around_the_coach_is_refused():
    plant = rs.coach(rs.MK3_COACH)
    # positive velocity feedback at both ends, far beyond the passive damping: a negative skyhook
    pushing = rs.LinearModel(A=np.zeros((0, 0)), B=np.zeros((0, 2)), G=np.zeros((0, 0)), C=np.zeros((2, 0)),
                             D=np.diag([4e5, 4e5]), H=np.zeros((2, 0)), states=(), inputs=("zd_front", "zd_rear"),
                             disturbances=(), outputs=("f_act_front", "f_act_rear"), roles=(), owners=(),
                             lift=np.zeros(0))
    with pytest.raises(rs.NotStableError, match="not asymptotically stable"):
        rs.stationary_rms(rs.feedback(plant, pushing), TRACK31)


# --- the reduction to the quarter car ----------------------------------------------------------------------------

@pytest.mark.parametrize("controller", [None, rs.Skyhook(30e3, fc=None), rs.Skyhook(30e3, fc=0.1, zeta=0.7),
                                        rs.Skyhook(15e3, fc=0.3, zeta=0.7, actuator_hz=5.0)],
                         ids=["passive", "ideal", "practical", "practical-lag"])
def test_with_all_delays_zero_the_mk3_coach_is_the_quarter_car(controller):
    """All four wheelsets at one x: no delay, the symmetric coach bounces without pitch, and each end is the paper's
    quarter car — the reading of Table 4 as totals, with c_sky the total gain shared by the ends."""
    coach = _system(rs.MK3_COACH, controller)
    level = dataclasses.replace(coach, positions={d: 0.0 for d in coach.disturbances})
    quarter = rs.quarter_car(rs.MK3) if controller is None else rs.close_loop(rs.quarter_car(rs.MK3), controller)
    ref = rs.stationary_rms(quarter, TRACK31, ("zdd_v", "defl", "f_act"))
    got = rs.stationary_rms(level, TRACK31, RIDE + ("f_act_front", "f_act_rear", "thdd_c"))
    # two Lyapunov solves of different systems (14–20 coach states, 5–8 quarter-car ones), each σ good to
    # ½ κ n eps + ½ (2n+1) u F (κ = 2 ‖PQ‖_* ‖A‖/σ², the Gramians' condition; F the Schur-basis cancellation of
    # c P cᵀ; test_control): the sum is at most 2.8e-12 without the actuator and 1.1e-11 with it (κ = 3.4e3 coach,
    # 4.2e3 quarter car, beside the actuator's force state)
    for name in ("zdd_c", "zdd_front", "zdd_rear"):
        assert got[name] == pytest.approx(ref["zdd_v"], rel=1.2e-11, abs=0.0), name
    for name in ("defl_front", "defl_rear"):
        assert got[name] == pytest.approx(ref["defl"], rel=1.2e-11, abs=0.0), name
    for name in ("f_act_front", "f_act_rear"):
        assert 2 * got[name] == pytest.approx(ref["f_act"], rel=1.2e-11, abs=1e-12), name
    # no pitch: the symmetric coach on level rails does not excite it, and what comes out is the pitch response to
    # the round-off that breaks the symmetry, first order in it: a backward error E (‖E‖ ≤ n eps ‖A‖) through the
    # pitch row's resolvent gives l σ_θ̈ ≤ l n eps ‖A‖ ‖c_θ(sI − A)⁻¹‖_∞ √tr P, over σ_z̈: 6.1e-12, 2.8e-12,
    # 3.7e-12 and 1.4e-11 for the four controllers
    assert rs.MK3_COACH.l * got["thdd_c"] <= 1.5e-11 * got["zdd_c"]


def test_the_closed_form_at_zero_delay_is_one_lyapunov_solution():
    """With every delay 0 there is no interval: Q is the outer product of the impulse's jump alone."""
    form = delayed_relative(rs.coach(rs.MK3_COACH))
    rows = np.array([0, 1])
    Q, cross = impulse_terms(form, np.zeros(4), rows)
    jump = form.g.sum(axis=1) - form.e
    np.testing.assert_array_equal(Q, np.outer(jump, jump))
    assert cross.tolist() == [0.0, 0.0]


# --- a long seeded simulation ----------------------------------------------------------------------------------

def test_a_long_seeded_simulation_agrees_with_the_exact_rms_within_its_statistical_error():
    system = _system(rs.MK3_COACH, rs.Skyhook(30e3))
    dt = delay_step(system, 31.0, 1e-3)                        # 0.92 ms: delays 91, 560, 651 samples
    names = ("zdd_c", "zdd_front", "zdd_rear", "thdd_c", "defl_front", "defl_rear")
    duration = dt * 1_600_000
    found = rs.rms_from_simulation(system, TRACK31, names, duration=duration, dt=dt, seed=2024, discard=100.0,
                                   batches=35)
    exact = rs.stationary_rms(system, TRACK31, names)
    for name in names:
        # 4 standard errors of batch means over ~40 s batches (many correlation times of the 0.5 Hz body modes);
        # the zero-order hold's own bias, ~(π f dt)²/3 ≈ 3e-4 at the 12 Hz bogie pitch, is far below
        assert abs(found[name].rms - exact[name]) <= 4 * found[name].stderr, name
        assert found[name].stderr <= 0.03 * exact[name], name     # sharp enough to mean something
