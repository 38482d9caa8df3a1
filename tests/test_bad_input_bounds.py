"""Bad and extreme input to the H2 bound, its fronts, LQG and the robustness tools: every refusal names the parameter,
its value and the valid range; every feasible budget, however loose, gives its bound; the ranges rest on numbers
checked here against an extended-precision solution."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

import railsusp_nb as rs
from railsusp_nb.core.bound import Q_RANGE, h2_problem
from railsusp_nb.core.control import InactiveConstraint, evaluate
from mp_lyapunov import lyapunov

TRACK = rs.RandomTrack(2.5e-7, 31.0)
PASSIVE = rs.ride_quality(rs.MK3, None, TRACK)
PLANT = rs.quarter_car(rs.MK3)
SKY = rs.Skyhook(30e3, 0.1, 0.7)
MODAL = rs.ModalSkyhook(30e3, 30e3)


def _refused(call, error, *texts):
    """``call`` raises ``error`` whose message holds every one of ``texts`` (the parameter, its value, a range)."""
    with pytest.raises(error) as info:
        call()
    message = str(info.value)
    for text in texts:
        assert text in message, (text, message)
    return message


# ------------------------------------------------------------------------------------------------ 1. the budgets
@pytest.mark.parametrize("defl_rms", [0.02, 0.05, 0.1])
def test_loose_feasible_budgets_give_their_bound(defl_rms):
    b = rs.h2_bound(rs.MK3, TRACK, defl_rms)
    assert b.active == ("defl",) and b.q > 0.0
    assert b.defl == pytest.approx(defl_rms, rel=1e-6)
    assert 0.0 < b.acc < PASSIVE.acc
    # the package's own closed loop of the controller (Lyapunov on the absolute-coordinate loop) agrees
    ride = rs.ride_quality(rs.MK3, b.controller, TRACK)
    assert ride.defl == pytest.approx(defl_rms, rel=1e-6) and ride.acc == pytest.approx(b.acc, rel=1e-6)


def test_the_loose_end_of_the_range_is_computed_too():
    tight, loose, *_ = rs.core.bound.optimal.deflection_range(rs.MK3, TRACK)
    for budget in (1.0001 * tight, 0.9999 * loose):
        assert rs.h2_bound(rs.MK3, TRACK, budget).defl == pytest.approx(budget, rel=1e-6)
    # a tight budget costs acceleration (above the passive vehicle's), a loose one buys it
    assert rs.h2_bound(rs.MK3, TRACK, 1.0001 * tight).acc > PASSIVE.acc > rs.h2_bound(rs.MK3, TRACK, 0.9999 * loose).acc


@pytest.mark.parametrize("defl_rms", [8.288, 0.5, 1e-6])
def test_implausible_or_unresolved_budgets_name_defl_rms_and_the_range(defl_rms):
    message = _refused(lambda: rs.h2_bound(rs.MK3, TRACK, defl_rms), ValueError, f"defl_rms = {defl_rms!r}",
                       "valid range", " mm", "q = 1e+08 and 1e-12")
    assert "multiplier iteration" not in message


def test_the_range_s_reason_is_stated_in_si_and_mm():
    message = _refused(lambda: rs.h2_bound(rs.MK3, TRACK, 8.288), ValueError, "defl_rms = 8.288")
    tight, loose, *_ = rs.core.bound.optimal.deflection_range(rs.MK3, TRACK)
    assert f"{tight:.3g} to {loose:.3g} m" in message and f"{1e3 * tight:.3g} to {1e3 * loose:.3g} mm" in message
    assert "more than any secondary suspension travels" in message
    assert "0.008288 m is in range: a length in millimetres typed as metres?" in message


@pytest.mark.parametrize("force_rms", [1e6, 1e9])
def test_a_force_budget_that_cannot_bind_gives_the_design_without_it(force_rms):
    free = rs.h2_bound(rs.MK3, TRACK, 8.288e-3)
    b = rs.h2_bound(rs.MK3, TRACK, 8.288e-3, force_rms=force_rms)
    assert b.active == ("defl",) and b.r == 0.0 and b.force < force_rms
    assert b.acc == pytest.approx(free.acc, rel=1e-9)


def test_a_loose_deflection_budget_beside_a_binding_force_budget_is_slack():
    b = rs.h2_bound(rs.MK3, TRACK, 0.1, force_rms=3e3)
    assert b.active == ("force",) and b.q == 0.0 and b.defl < 0.1
    assert b.force == pytest.approx(3e3, rel=1e-6)
    # beyond the range it is accepted only while another budget binds instead
    assert rs.h2_bound(rs.MK3, TRACK, 8.288, force_rms=3e3).active == ("force",)
    _refused(lambda: rs.h2_bound(rs.MK3, TRACK, 8.288, force_rms=1e9), ValueError, "defl_rms = 8.288", "valid range")


def test_an_infeasible_deflection_with_a_force_budget_names_the_least_deflection():
    least = rs.least_deflection(rs.MK3, TRACK, 10.0)
    _refused(lambda: rs.h2_bound(rs.MK3, TRACK, 8.288e-3, force_rms=10.0), ValueError, "defl_rms = 0.008288",
             "force_rms = 10.0", f"valid range: defl_rms > {least:.6g} m")


def test_lqg_recovery_and_fronts_take_loose_budgets_too():
    lqg = rs.lqg_at_deflection(rs.MK3, TRACK, 0.1)
    assert rs.noisy_ride_quality(rs.MK3, lqg, TRACK).defl == pytest.approx(0.1, rel=1e-8)
    sweep = rs.recovery_sweep(rs.MK3, TRACK, 0.1, [0.0])
    assert sweep.defl[0] == pytest.approx(0.1, rel=1e-8) and sweep.acc[0] < PASSIVE.acc
    front = rs.bound_front(rs.MK3, TRACK, [5e-3, 0.1])
    np.testing.assert_allclose(front.defl, [5e-3, 0.1], rtol=1e-6)
    assert front.active == (("defl",), ("defl",)) and np.all(front.acc < PASSIVE.acc)


@pytest.mark.parametrize("call, text", [
    (lambda: rs.lqg_at_deflection(rs.MK3, TRACK, 8.288), "defl_rms = 8.288"),
    (lambda: rs.lqg_at_deflection(rs.MK3, TRACK, 1e-6), "defl_rms = 1e-06"),
    (lambda: rs.recovery_sweep(rs.MK3, TRACK, 8.288, [0.0]), "defl_rms = 8.288"),
    (lambda: rs.bound_front(rs.MK3, TRACK, [5e-3, 8.288]), "defl_rms = 8.288"),
])
def test_the_other_entry_points_refuse_the_same_budgets(call, text):
    _refused(call, ValueError, text, "valid range")


def test_lqg_budget_out_of_the_noisy_loop_s_reach_names_its_range():
    _refused(lambda: rs.lqg_at_deflection(rs.MK3, TRACK, 0.3), ValueError, "defl_rms = 0.3", "valid range",
             "looser than the LQG loop's deflection")
    _refused(lambda: rs.lqg_at_deflection(rs.MK3, TRACK, 8e-3, rs.SensorNoise(10.0, 0.1)), ValueError,
             "defl_rms = 0.008", "valid range", "out of reach")


def test_least_deflection_of_a_tiny_force_is_the_passive_one():
    """A force budget f so small that it cannot bind is no error (no InactiveConstraint): the deflection it buys
    falls below the passive one by an amount of first order in f, so doubling f doubles it."""
    one, two = (PASSIVE.defl - rs.least_deflection(rs.MK3, TRACK, f) for f in (1e-5, 2e-5))
    assert 0.0 < one < 1e-6 * PASSIVE.defl
    # the difference is about 6e-9 of the deflection and each deflection is good to its solve's round-off, 1e-14
    # to 1e-13 of it: the ratio to 2e-5 at most (second-order terms, f / 1 kN, are smaller still); 1e-3 is far
    # above that and far below a wrong slope
    assert two == pytest.approx(2.0 * one, rel=1e-3)
    assert rs.least_deflection(rs.MK3, TRACK, 1e-12) == pytest.approx(PASSIVE.defl, rel=1e-12)


def test_least_deflection_falls_with_force_and_refuses_what_it_cannot_resolve():
    forces = [1e-3, 1.0, 1e2, 3e3, 3e4]
    values = [rs.least_deflection(rs.MK3, TRACK, f) for f in forces]
    assert np.all(np.diff(values) < 0)
    # the least deflection is the edge of the bound's feasible budgets
    assert rs.h2_bound(rs.MK3, TRACK, 1.001 * values[3], force_rms=3e3).active == ("defl", "force")
    for force in (1e6, 1e9):
        _refused(lambda: rs.least_deflection(rs.MK3, TRACK, force), ValueError, f"force_rms = {force!r}",
                 "valid range: 0 < force_rms <=", "kN")


def test_no_public_entry_point_leaks_the_internal_exception():
    for call in (lambda: rs.least_deflection(rs.MK3, TRACK, 1e6), lambda: rs.h2_bound(rs.MK3, TRACK, 1e-6),
                 lambda: rs.h2_bound(rs.MK3, TRACK, 8.288), lambda: rs.h2_bound(rs.MK3, TRACK, 8e-3, force_rms=10.0)):
        with pytest.raises(ValueError) as info:
            call()
        assert type(info.value) is ValueError and not isinstance(info.value, InactiveConstraint)
    for force in (1e-12, 1e-6, 1e-3):
        assert rs.least_deflection(rs.MK3, TRACK, force) > 0.0


def _reference(problem, q, dps=30):
    """E[acc²], E[defl²] of the LQ optimum at q by Newton–Kleinman in ``dps`` digits from the double gain."""
    mpmath.mp.dps = dps
    A, b, g = (mpmath.matrix(x.tolist()) for x in (problem.A, problem.b, problem.g))
    ca, cd = (mpmath.matrix(s.c.tolist()) for s in (problem.objective, problem.constraints[0]))
    da = mpmath.mpf(problem.objective.d)
    K = mpmath.matrix(evaluate(problem, np.array([q])).K.tolist())
    for _ in range(6):
        e0 = ca + da * K
        P = lyapunov(A + b * K.T, e0 * e0.T + mpmath.mpf(q) * cd * cd.T)
        K = -(P * b + ca * da) / (da * da)
    X = lyapunov((A + b * K.T).T, mpmath.mpf(problem.W) * g * g.T)
    e0 = ca + da * K
    return float((e0.T * X * e0)[0]), float((cd.T * X * cd)[0])


@pytest.mark.parametrize("q", Q_RANGE)
def test_the_ends_of_the_q_range_agree_with_an_extended_precision_solution(q):
    problem = h2_problem(rs.MK3, TRACK, None, False, False)
    acc2, defl2 = _reference(problem, q)
    ev = evaluate(problem, np.array([q]))
    assert ev.mean_square[0] == pytest.approx(acc2, rel=1e-8)
    assert ev.mean_square[1] == pytest.approx(defl2, rel=1e-8)


@pytest.mark.parametrize("changes", [
    dict(m_b=1.8e5, m_t=330.0, k_sz=6.6, k_rz=1.9e9, c_rz=4e5, k_pz=15.0, c_pz=10.0),      # mean squares lost at q = 1e8
    dict(m_b=3.6e3, m_t=36.0, k_sz=2.5e8, k_rz=1.2e5, c_rz=4e4, k_pz=3.4e7, c_pz=21.0),     # no solution at q = 1e-12
])
def test_an_extreme_vehicle_gets_its_own_reliable_range(changes):
    params = rs.MK3.replace(**changes)
    tight, loose, q_low, q_high = rs.core.bound.optimal.deflection_range(params, TRACK)
    assert (q_low, q_high) != Q_RANGE and Q_RANGE[0] <= q_low < q_high <= Q_RANGE[1]
    middle = math.sqrt(tight * loose)
    assert rs.h2_bound(params, TRACK, middle).defl == pytest.approx(middle, rel=1e-6)
    _refused(lambda: rs.h2_bound(params, TRACK, 2.0 * loose), ValueError, "defl_rms = ", "valid range",
             f"q = {q_high:g} and {q_low:g} 1/s^4")


def test_a_defl_integral_budget_out_of_reach_names_its_range():
    _refused(lambda: rs.h2_bound(rs.MK3, TRACK, 8e-3, defl_integral_rms=1e3), ValueError,
             "defl_integral_rms = 1000.0", "valid range", "m*s")
    _refused(lambda: rs.h2_bound(rs.MK3, TRACK, 8e-3, defl_integral_rms=1e-9), ValueError,
             "defl_integral_rms = 1e-09", "valid range")
    b = rs.h2_bound(rs.MK3, TRACK, 8e-3, defl_integral_rms=0.3)
    assert b.defl_integral == pytest.approx(0.3, rel=1e-6) and b.defl == pytest.approx(8e-3, rel=1e-6)


# ---------------------------------------------------------------------------------------- 2. LQG and sensor noise
@pytest.mark.parametrize("q", [1e30, 1e-30, 1e9, 1e-13])
def test_lqg_refuses_a_multiplier_outside_the_reliable_range_on_construction(q):
    _refused(lambda: rs.LQG(rs.MK3, TRACK, q), ValueError, f"q = {q!r}", "valid range: 1e-12 to 1e+08 1/s^4")


def test_lqg_at_the_ends_of_the_range_closes_its_loop():
    for q in Q_RANGE:
        assert isinstance(rs.close_loop(PLANT, rs.LQG(rs.MK3, TRACK, q)), rs.LinearModel)


def test_the_riccati_failure_path_is_a_clear_value_error():
    problem = h2_problem(rs.MK3, TRACK, None, False, False)
    for q in (1e-30, 1e30):             # far outside the range: the Hamiltonian's ordering fails (a LinAlgError)
        with pytest.raises(ValueError) as info:
            evaluate(problem, np.array([q]))
        assert not isinstance(info.value, np.linalg.LinAlgError)
        assert "Riccati" in str(info.value) or "stabilis" in str(info.value)


@pytest.mark.parametrize("field, value, unit", [("acc", 1e300, "ug/sqrt(Hz)"), ("defl", 1e300, "m/sqrt(Hz)"),
                                                ("acc", 1e-12, "ug/sqrt(Hz)"), ("defl", 1.0, "m/sqrt(Hz)")])
def test_sensor_noise_outside_what_sensors_can_be_is_refused(field, value, unit):
    _refused(lambda: rs.SensorNoise(**{field: value}), ValueError, f"{field} = {value!r}", "valid range", unit)


def test_noise_scaling_keeps_the_densities_plausible():
    low, high = rs.SensorNoise().factor_range()
    assert low < 0.1 and high > 1e3           # the chapter's sweep, 0.1 … 1e3, is inside
    _refused(lambda: rs.SensorNoise().scaled(1e9), ValueError, "factor = 1000000000.0", "valid range")
    _refused(lambda: rs.noise_sweep(rs.MK3, TRACK, 8e-3, [1.0, 1e9]), ValueError, "factors holds 1000000000.0",
             "valid range")


def test_kalman_filter_with_far_apart_noise_densities_is_solved():
    # 98 (m/s²)/√Hz beside 1 µm/√Hz: without scaling each measurement by its noise the Riccati solver fails
    c = rs.LQG(rs.MK3, TRACK, 1.0, rs.SensorNoise(98.0, 1e-6))
    assert np.all(np.isfinite(c.L)) and rs.noisy_ride_quality(rs.MK3, c, TRACK, c.noise).acc > 0.0


def test_lqg_recovery_out_of_range_is_refused():
    _refused(lambda: rs.LQG(rs.MK3, TRACK, 1.0, recovery=1e20), ValueError, "recovery = 1e+20", "valid range")
    _refused(lambda: rs.recovery_sweep(rs.MK3, TRACK, 8e-3, [0.0, 1e20]), ValueError, "recoveries holds 1e+20",
             "valid range")


# ------------------------------------------------------------------------------------------------ 3. margins
@pytest.mark.parametrize("controller", [MODAL, SKY])
def test_margins_of_a_side_view_name_the_one_actuator_loop(controller):
    message = _refused(lambda: rs.margins(rs.coach(rs.MK3_COACH), controller), ValueError, "system has the inputs",
                       "('f_act_front', 'f_act_rear')", "one actuator loop", "valid", "quarter_car")
    assert "close it around a coach" not in message and "tuple.index" not in message


def test_margins_of_a_modal_skyhook_on_the_quarter_car_name_the_controller():
    _refused(lambda: rs.margins(PLANT, MODAL), ValueError, "controller = ModalSkyhook(", "valid",
             "a controller for the quarter car")


def test_margins_of_a_closed_loop_ask_for_the_open_loop_plant():
    closed = rs.close_loop(PLANT, SKY)
    message = _refused(lambda: rs.margins(closed, SKY), ValueError, "system has no inputs", "already a closed loop",
                       "valid: the open-loop plant")
    assert "two blocks" not in message


def test_margins_of_an_unstable_controller_name_it_and_the_eigenvalue():
    _refused(lambda: rs.margins(PLANT, rs.Skyhook(1e8)), rs.NotStableError, "controller = Skyhook(c_sky=100000000.0",
             "eigenvalue", "valid: a stabilising controller")


# ------------------------------------------------------------------------------------------------ 4. noise sweep
def test_noise_sweep_type_checks_noise():
    _refused(lambda: rs.noise_sweep(rs.MK3, TRACK, 8e-3, [1.0], noise="default"), TypeError, "noise = 'default'",
             "valid: a SensorNoise")


@pytest.mark.parametrize("defl_rms", [0.0, -8e-3])
def test_noise_sweep_refuses_a_budget_not_above_zero(defl_rms):
    _refused(lambda: rs.noise_sweep(rs.MK3, TRACK, defl_rms, [1.0]), ValueError, f"defl_rms = {defl_rms!r}",
             "valid range: finite and > 0 m")


def test_noise_sweep_refuses_an_implausible_budget():
    _refused(lambda: rs.noise_sweep(rs.MK3, TRACK, 8.288, [1.0]), ValueError, "defl_rms = 8.288", "valid range")


# ------------------------------------------------------------------------------------------- 5. gradient bound
@pytest.mark.parametrize("kwargs, text, valid", [
    (dict(horizon=0.0), "horizon = 0.0", "valid range: 1 to 3600 s"),
    (dict(gradient=0.0, horizon=10.0), "gradient = 0.0", "0 < |gradient| <= 0.1"),
    (dict(gradient=0.5, horizon=10.0), "gradient = 0.5", "0 < |gradient| <= 0.1"),
    (dict(accel_limit=0.0, horizon=10.0), "accel_limit = 0.0", "valid range: finite and > 0 m/s^2"),
])
def test_gradient_bound_checks_its_transition_up_front(kwargs, text, valid):
    _refused(lambda: rs.gradient_bound(rs.MK3, TRACK, 8.288e-3, 0.02, transition=rs.GradientTransition(**kwargs)),
             ValueError, text, valid)


def test_gradient_bound_takes_a_slack_deflection_budget():
    b = rs.gradient_bound(rs.MK3, TRACK, 8.288, 0.02, transition=rs.GradientTransition(horizon=10.0))
    assert b.active == ("defl_int",) and b.defl < 8.288


# ------------------------------------------------------------------------------------------------- 6. headline
def test_headline_with_a_skyhook_without_force_names_its_gain():
    message = _refused(lambda: rs.headline(rs.MK3, TRACK, skyhook=rs.Skyhook(0.0)), ValueError,
                       "skyhook = Skyhook(c_sky=0.0", "c_sky = 0", "valid: a skyhook with c_sky > 0")
    assert "force_rms" not in message


def test_headline_with_an_unstable_skyhook_names_it():
    _refused(lambda: rs.headline(rs.MK3, TRACK, skyhook=rs.Skyhook(1e8)), rs.NotStableError,
             "skyhook = Skyhook(c_sky=100000000.0", "valid")


# ---------------------------------------------------------------------------------------- 7. parameter errors
@pytest.mark.parametrize("factors, bad", [((1e6,), 1e6), ((0.8, 30.0), 30.0), ((1e-6, 1.0), 1e-6)])
def test_parameter_errors_name_factors_and_their_range(factors, bad):
    message = _refused(lambda: rs.parameter_errors(rs.MK3, SKY, TRACK, factors), ValueError,
                       f"factors holds {bad!r}", "valid range: 2.63e-05 to 26.3", "m_b", "k_sz")
    assert "np.float64" not in message


def test_parameter_errors_of_a_coach_controller_name_the_controller():
    _refused(lambda: rs.parameter_errors(rs.MK3, MODAL, TRACK), ValueError, "controller = ModalSkyhook(",
             "a controller for the quarter car")


def test_parameter_errors_at_the_range_s_edge_are_computed():
    errors = rs.parameter_errors(rs.MK3, SKY, TRACK, (26.3,))
    assert errors.m_b_factor.tolist() == [26.3] and errors.k_sz_factor.tolist() == [26.3]


# -------------------------------------------------------------------------------------------------- 8. fronts
def test_bound_front_takes_a_scalar_as_one_budget():
    one = rs.bound_front(rs.MK3, TRACK, 5e-3)
    listed = rs.bound_front(rs.MK3, TRACK, [5e-3])
    assert one.budget.shape == (1,) and one.acc[0] == listed.acc[0]


@pytest.mark.parametrize("label", [3, None, b"bytes"])
def test_skyhook_front_refuses_a_label_that_is_not_a_string(label):
    _refused(lambda: rs.skyhook_front(rs.MK3, TRACK, [0.0, 3e4], label=label), TypeError, "label = ",
             "valid: a string")


# ------------------------------------------------------------------------------- 9. destabilising state feedback
def test_destabilising_gains_are_refused_with_the_eigenvalue():
    K = rs.h2_bound(rs.MK3, TRACK, 8.288e-3).controller.K
    bad = rs.StateFeedback(-1e9 * np.abs(K), rs.MK3)
    # the one message of an unstable loop, whichever path finds it: the controller and the eigenvalue
    _refused(lambda: rs.close_loop(PLANT, bad), rs.NotStableError, "eigenvalue")
    # the entry points of the bound name the controller as well
    _refused(lambda: rs.gradient_settled(rs.MK3, bad), rs.NotStableError, "controller = StateFeedback(K=",
             "eigenvalue", "valid: a stabilising controller")
    _refused(lambda: rs.margins(PLANT, bad), rs.NotStableError, "controller = StateFeedback(K=", "eigenvalue")


# ---------------------------------------------------------------------------------------- further entry points
def test_gradient_settled_names_an_unstable_or_foreign_controller():
    _refused(lambda: rs.gradient_settled(rs.MK3, rs.Skyhook(1e8)), rs.NotStableError,
             "controller = Skyhook(c_sky=100000000.0", "valid")
    _refused(lambda: rs.gradient_settled(rs.MK3, MODAL), ValueError, "controller = ModalSkyhook(",
             "valid: a controller for the quarter car")


def test_sensor_noise_tools_name_a_foreign_controller_or_plant():
    _refused(lambda: rs.noisy_ride_quality(rs.MK3, MODAL, TRACK), ValueError, "controller = ModalSkyhook(", "valid")
    _refused(lambda: rs.noisy_ride_quality(rs.MK3, rs.Skyhook(1e8), TRACK), rs.NotStableError,
             "controller = Skyhook(c_sky=100000000.0", "valid")
    _refused(lambda: rs.with_sensor_noise(rs.coach(rs.MK3_COACH), SKY, ("zdd_v",)), ValueError,
             "system has 4 track inputs", "valid: the quarter car")
    _refused(lambda: rs.with_sensor_noise(PLANT, MODAL, ("zdd_v",)), ValueError, "controller = ModalSkyhook(",
             "valid")


def test_budget_results_hold_their_promise():
    for kwargs in (dict(defl_rms=0.1), dict(defl_rms=2e-5), dict(defl_rms=8e-3, force_rms=2e3),
                   dict(defl_rms=8e-3, defl_integral_rms=0.01)):
        b = rs.h2_bound(rs.MK3, TRACK, **kwargs)
        achieved = {"defl_rms": b.defl, "force_rms": b.force, "defl_integral_rms": b.defl_integral}
        names = {"defl_rms": "defl", "force_rms": "force", "defl_integral_rms": "defl_int"}
        for key, value in kwargs.items():
            if names[key] in b.active:
                assert achieved[key] == pytest.approx(value, rel=1e-6), (kwargs, key)
            else:
                assert achieved[key] <= value * (1 + 1e-9), (kwargs, key)
        assert math.isfinite(b.acc) and b.acc > 0.0
