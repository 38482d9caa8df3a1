"""Bad input refused where it enters, naming the parameter, its value and what is valid: parameter sets, track
inputs, loops, maps and stability limits, responses, time horizons of a slow coach, the Padé lesson, and the
package's one version."""

import dataclasses
import importlib.metadata
import math

import numpy as np
import pytest

import railsusp_nb as rs
from railsusp_nb.core.systems import delay_step

TRACK = rs.RandomTrack(2.5e-7, 31.0)
T = rs.time_grid(2.0, 1e-3)


@pytest.mark.parametrize("name", ["m_b", "J_b", "m_t", "J_t", "k_pz", "c_pz", "l", "a"])
def test_a_coach_parameter_every_coach_has_cannot_be_none(name):
    with pytest.raises(TypeError, match=rf"{name} = None is not a real number; valid range: "):
        rs.MK3_COACH.replace(**{name: None})
    with pytest.raises(TypeError, match=rf"{name} = None"):
        rs.CoachParams(**{**rs.MANCHESTER_BENCHMARK.as_dict(), name: None})


def test_the_secondary_of_the_other_kind_stays_none():
    assert rs.MANCHESTER_BENCHMARK.k_sz is None and rs.MK3_COACH.k_s is None
    with pytest.raises(ValueError, match="secondary suspension"):
        rs.MK3_COACH.replace(k_sz=None)


@pytest.mark.parametrize("kwargs, name", [
    ({"start": 5.0}, "start"), ({"start": 1e300}, "start"), ({"duration": 1e300}, "duration"),
    ({"start": 1.9, "duration": 0.3}, "duration")])
def test_a_step_must_lie_on_the_time_grid(kwargs, name):
    """A pulse after the grid's end was an all-zero input, one running past it a smaller step than asked for."""
    with pytest.raises(ValueError, match=rf"{name} = .* valid range: "):
        rs.step_velocity(T, **kwargs)
    assert rs.step_velocity(T, start=1.7, duration=0.3).sum() > 0          # ends exactly at the grid's end


@pytest.mark.parametrize("kwargs, name", [({"speed": 1e300}, "speed"), ({"accel_limit": 1e300}, "accel_limit"),
                                          ({"start": 5.0}, "start")])
def test_a_gradient_transition_has_physical_limits(kwargs, name):
    with pytest.raises(ValueError, match=rf"{name} = .* valid range: "):
        rs.gradient_velocity(T, **kwargs)


def test_a_modal_skyhook_on_a_quarter_car_names_both_parameters():
    with pytest.raises(ValueError, match=r"controller = ModalSkyhook\(.*the model given has inputs \('f_act',\).*valid: "
                                         r"a coach in side view"):
        rs.close_loop(rs.quarter_car(rs.MK3), rs.ModalSkyhook(3e4, 1e6))
    with pytest.raises(ValueError, match=r"controller = ModalSkyhook\("):
        rs.ride_quality(rs.MK3, rs.ModalSkyhook(3e4, 1e6), TRACK)


def test_an_unstable_loop_names_the_controller_that_made_it():
    controller = rs.Skyhook(1e8, fc=0.1)
    with pytest.raises(rs.NotStableError, match=r"controller = Skyhook\(c_sky=100000000.0.*eigenvalue"):
        rs.close_loop(rs.quarter_car(rs.MK3), controller)
    with pytest.raises(rs.NotStableError, match=r"controller = Skyhook\(c_sky=100000000.0"):
        rs.gradient_peak(rs.MK3, controller, TRACK)


def test_a_design_point_holds_numbers():
    good = dict(index=0, c_sky=0.0, fc=0.1, acc=0.1, defl=0.01, force=0.0, gradient_peak=0.02,
                gradient_settled=-0.01)
    assert rs.DesignPoint(**{**good, "fc": math.nan}).ideal
    for name, value, error in (("acc", math.nan, ValueError), ("defl", -1.0, ValueError), ("index", 1.5, TypeError),
                               ("criterion", 3, TypeError), ("fc", 0.0, ValueError)):
        with pytest.raises(error, match=name):
            rs.DesignPoint(**{**good, name: value})


def test_a_sweep_result_holds_one_row_per_design_point():
    result = rs.sweep(rs.MK3, TRACK, c_sky=[0.0, 30e3], fc=[0.1])
    with pytest.raises(ValueError, match="acc has 1 rows; valid: 2"):
        dataclasses.replace(result, acc=result.acc[:1])
    with pytest.raises(ValueError, match="acc holds NaN in a stable row"):
        dataclasses.replace(result, acc=np.array([np.nan, 0.1]))
    with pytest.raises(ValueError, match="stable must be 2 booleans"):
        dataclasses.replace(result, stable=np.array([1, 1]))


def test_a_map_too_large_for_memory_is_refused_before_it_is_built():
    with pytest.raises(ValueError, match=r"c_sky \(1000000 gains\) x fc \(1 cut-offs\) makes 1000000 design points; "
                                         r"valid: at most 100000"):
        rs.sweep(rs.MK3, TRACK, c_sky=np.linspace(0.0, 1e5, 1_000_000), fc=[0.1])


def test_join_cutoffs_names_its_parameter():
    with pytest.raises(ValueError, match="results is empty"):
        rs.join_cutoffs()
    with pytest.raises(TypeError, match=r"results\[0\]"):
        rs.join_cutoffs("sweep")


def test_stability_limit_names_what_was_wrong():
    with pytest.raises(ValueError, match=r"upper = 1e\+300 is out of range; valid range: 0 to 1e\+08"):
        rs.stability_limit(rs.MK3, lambda c: rs.Skyhook(c), upper=1e300)
    with pytest.raises(TypeError, match=r"controller_of_gain\(0\) returned 0.0, a float"):
        rs.stability_limit(rs.MK3, lambda c: c)
    from railsusp_nb.paper import MisSignedSkyhook
    with pytest.raises(rs.NotStableError, match=r"controller_of_gain\(0\) = .* is already unstable"):
        rs.stability_limit(rs.MK3, lambda c: MisSignedSkyhook(c + 1e5, fc=None))


def test_a_gradient_run_must_last_until_the_ramp_is_over():
    """At 150 m/s the ramp to a 1 % climb at 0.2 m/s^2 lasts 7.5 s: a 5 s run would report a peak the vehicle has
    not reached yet."""
    fast = rs.RandomTrack(2.5e-7, 150.0)
    with pytest.raises(ValueError, match=r"horizon = 5.0 s ends before the vehicle has finished the gradient "
                                         r"transition at 7.5 s .*valid range: 7.5 to 3600 s"):
        rs.gradient_peak(rs.MK3, None, fast, transition=rs.GradientTransition(horizon=5.0))
    with pytest.raises(ValueError, match="horizon = 5.0 s ends before the vehicle"):
        rs.sweep(rs.MK3, fast, c_sky=[0.0], fc=[0.1], transition=rs.GradientTransition(horizon=5.0))
    assert rs.gradient_peak(rs.MK3, None, fast, transition=rs.GradientTransition(horizon=10.0)) > 0.0


def test_a_slow_coach_needs_a_horizon_that_reaches_its_rear_wheelset():
    """At 0.5 m/s the rear wheelset meets the gradient 37 s after the front: a 30 s run would end before it and
    report a peak the rear end never reached."""
    slow = rs.RandomTrack(2.5e-7, 0.5)
    with pytest.raises(ValueError, match=r"horizon = 30.0 s ends before the rear wheelset has finished the gradient "
                                         r"transition at 37.2 s .*valid range: 37.2 to 3600 s"):
        rs.gradient_entry(rs.MK3_COACH, None, slow)
    with pytest.raises(ValueError, match="horizon = 30.0 s ends before"):
        rs.gradient_peak(rs.MK3_COACH, None, slow)
    run = rs.gradient_entry(rs.MK3_COACH, None, slow, transition=rs.GradientTransition(horizon=60.0))
    assert run.t[-1] == pytest.approx(60.0, rel=1e-12) and np.abs(run["defl_rear"]).max() > 0.0


def test_one_wheelset_is_a_vehicle_without_delays():
    quarter = rs.quarter_car(rs.MK3)
    f = np.array([0.5, 1.0, 5.0])
    np.testing.assert_allclose(rs.track_response(quarter, rs.RandomTrack(2.5e-7, 31.0), "zdd_v", f),
                               rs.frequency_response(quarter, "zdd_v", "zd_t", f), rtol=1e-14)
    assert delay_step(quarter, 31.0, 1e-3) == 1e-3


def test_a_psd_that_overflows_is_refused_not_returned_as_inf():
    with pytest.raises(ValueError, match=r"f_hz holds 1e-300 Hz, where the PSD of 'z_v' overflows"):
        rs.output_psd(rs.quarter_car(rs.MK3), TRACK, "z_v", np.array([1e-300, 1.0]))


def test_a_model_says_where_it_is_not_finite():
    model = rs.quarter_car(rs.MK3)
    A = model.A.copy()
    A[1, 0] = np.nan
    with pytest.raises(ValueError, match=r"A\[1, 0\] = nan is not finite"):
        dataclasses.replace(model, A=A)


def test_interconnections_name_the_blocks_that_clash():
    plant = rs.quarter_car(rs.MK3)
    with pytest.raises(ValueError, match="plant and controller both have the state 'z_v'"):
        rs.feedback(plant, plant)
    with pytest.raises(ValueError, match="systems is empty"):
        rs.interconnect()


@pytest.mark.parametrize("kwargs, name", [({"band_hz": 25.0}, "band_hz"), ({"band_hz": 1e9}, "band_hz"),
                                          ({"band_hz": 0.05}, "band_hz"), ({"orders": ()}, "orders"),
                                          ({"orders": (2, 2)}, "orders"), ({"orders": (30,)}, "orders"),
                                          ({"f_hz": np.linspace(20.0, 0.1, 50)}, "f_hz")])
def test_the_pade_lesson_refuses_a_band_or_grid_it_cannot_integrate(kwargs, name):
    """A band above the frequency grid gave a band error of NaN (an integral over no points)."""
    with pytest.raises(ValueError, match=rf"{name} = |{name} has"):
        rs.pade_lesson(rs.coach(rs.MK3_COACH), TRACK, **kwargs)


@pytest.mark.parametrize("rate", [math.nan, math.inf])
def test_gain_error_table_names_the_rate_it_refuses(rate):
    with pytest.raises(ValueError, match=r"rates\[1\] = "):
        rs.gain_error_table("Wb", rates=(100.0, rate))


@pytest.mark.parametrize("t, y, match", [
    (np.linspace(2.0, 0.0, 5), {"a": np.zeros(5)}, "increasing"),
    (np.array([0.0, np.nan, 1.0]), {"a": np.zeros(3)}, "t holds nan"),
    (np.linspace(0.0, 1.0, 5), {"a": np.zeros(4)}, r"y\['a'\] has shape \(4,\)"),
    (np.linspace(0.0, 1.0, 5), np.zeros(5), "y = "),
])
def test_a_response_is_one_value_per_time(t, y, match):
    with pytest.raises((ValueError, TypeError), match=match):
        rs.Response(t=t, y=y)


def test_the_package_has_one_version():
    assert importlib.metadata.version("railsusp_nb") == rs.__version__
