import numpy as np
import pytest

from railsusp_nb import (MK3, GradientTransition, NotStableError, RandomTrack, Skyhook, close_loop, gradient_peak,
                         gradient_velocity, quarter_car, ride_quality, simulate, sweep, sweep_points, time_grid,
                         track_relative)

TRACK = RandomTrack(2.5e-7, 31.0)


def test_sweep_equals_point_by_point_ride_quality():
    c = np.array([0.0, 30e3, 45e3, 120e3])
    fc = np.array([0.02, 0.1, 0.3])
    result = sweep(MK3, TRACK, c_sky=c, fc=fc, zeta=0.7)
    assert result.shape == (4, 3) and result.c_sky.size == 12
    for i in range(result.c_sky.size):
        rq = ride_quality(MK3, Skyhook(result.c_sky[i], result.fc[i], 0.7), TRACK)
        # Kronecker solve vs Bartels-Stewart (scipy) of the same Lyapunov equation: both backward stable
        assert result.acc[i] == pytest.approx(rq.acc, rel=1e-9)
        assert result.defl[i] == pytest.approx(rq.defl, rel=1e-9)
        assert result.force[i] == pytest.approx(rq.force, rel=1e-9, abs=1e-9)
    np.testing.assert_array_equal(result.grid("c_sky")[:, 0], c)
    np.testing.assert_array_equal(result.grid("fc")[0], fc)


def test_ideal_sweep_and_its_settled_gradient_deflection():
    c = np.array([0.0, 30e3, 100e3])
    result = sweep(MK3, TRACK, c_sky=c, fc=None)
    assert np.all(np.isnan(result.fc))
    for i, gain in enumerate(c):
        assert result.acc[i] == pytest.approx(ride_quality(MK3, Skyhook(gain, fc=None), TRACK).acc, rel=1e-9)
    # on the climb the air spring (k_sz and k_rz in series) carries the steady skyhook force c * gamma * V
    k_static = 1 / (1 / MK3.k_sz + 1 / MK3.k_rz)
    np.testing.assert_allclose(result.gradient_settled, -c * 0.01 * 31.0 / k_static, rtol=1e-9, atol=1e-12)


def test_practical_law_settles_to_zero_deflection_on_the_gradient():
    result = sweep(MK3, TRACK, c_sky=np.array([30e3, 90e3]), fc=np.array([0.05, 0.1]))
    np.testing.assert_allclose(result.gradient_settled, 0.0, atol=1e-12)   # the high-pass self-zeroes


@pytest.mark.parametrize("controller", [Skyhook(60e3, 0.1), Skyhook(60e3, None), Skyhook(0.0, 0.1)])
def test_gradient_peak_equals_simulate_on_the_same_grid(controller):
    result = sweep(MK3, TRACK, c_sky=np.array([controller.c_sky]),
                   fc=None if controller.fc is None else np.array([controller.fc]))
    system = close_loop(quarter_car(MK3), controller)
    dt = min(0.01, 0.1 * 2 * np.pi / np.abs(np.linalg.eigvals(track_relative(system).A)).max())
    t = time_grid(30.0, dt)
    r = simulate(system, t, gradient_velocity(t, gradient=0.01, speed=31.0, accel_limit=0.2, start=0.0))
    # both are the exact ZOH recursion on one grid (batched einsum vs blocked matrix products): round-off only
    assert result.gradient_peak[0] == pytest.approx(np.abs(r["defl"]).max(), rel=1e-9)


def test_unstable_design_points_are_marked_not_raised():
    result = sweep(MK3, TRACK, c_sky=np.array([30e3, 300e3]), fc=np.array([0.05, 1.0]))
    grid = result.grid("stable")
    assert grid[0].all() and not grid[1, 1]
    assert np.isnan(result.grid("acc")[1, 1]) and np.isfinite(result.grid("acc")[0, 0])
    with pytest.raises(ValueError, match="not asymptotically stable"):
        close_loop(quarter_car(MK3), Skyhook(300e3, 1.0))


@pytest.mark.parametrize("kwargs, name", [({"c_sky": [-1.0]}, "c_sky"), ({"c_sky": [np.nan]}, "c_sky"),
                                          ({"c_sky": []}, "c_sky"), ({"c_sky": [1e4], "fc": [0.0]}, "fc"),
                                          ({"c_sky": [1e4], "fc": [np.inf]}, "fc"), ({"c_sky": [[1e4]]}, "c_sky"),
                                          ({"c_sky": [1e9]}, "c_sky"), ({"c_sky": [1e4], "fc": [200.0]}, "fc"),
                                          ({"c_sky": [1e4], "fc": []}, "fc"), ({"c_sky": [1e4], "zeta": 0.0}, "zeta"),
                                          ({"c_sky": [1e4], "actuator_hz": 0.0}, "actuator_hz"),
                                          ({"c_sky": [1e4], "transition": GradientTransition(horizon=1.0)},
                                           "horizon")])
@pytest.mark.parametrize("function", [sweep, sweep_points])
def test_sweep_refuses_bad_arguments_naming_them(function, kwargs, name):
    """sweep(fc=[]) names fc; a transition whose horizon ends on the ramp names horizon."""
    with pytest.raises(ValueError, match=rf"\b{name} "):
        function(MK3, TRACK, **kwargs)


@pytest.mark.parametrize("kwargs, name", [({"c_sky": [1e4], "zeta": None}, "zeta"),
                                          ({"c_sky": [1e4], "horizon": "30"}, "horizon"),
                                          ({"c_sky": [1e4], "gradient": "1%"}, "gradient"),
                                          ({"c_sky": [1e4], "actuator_hz": True}, "actuator_hz")])
@pytest.mark.parametrize("function", [sweep, sweep_points])
def test_sweep_refuses_the_wrong_types(function, kwargs, name):
    with pytest.raises(TypeError, match=name):
        function(MK3, TRACK, **kwargs)


@pytest.mark.parametrize("kwargs, name", [({"c_sky": "30e3"}, "c_sky"), ({"c_sky": [1e4], "fc": "0.1"}, "fc")])
@pytest.mark.parametrize("function", [sweep, sweep_points])
def test_sweep_refuses_a_string_for_an_array(function, kwargs, name):
    with pytest.raises(TypeError, match=name):
        function(MK3, TRACK, **kwargs)


@pytest.mark.parametrize("function", [sweep, sweep_points])
def test_sweep_refuses_what_is_not_a_vehicle_or_a_track(function):
    with pytest.raises(TypeError, match="params"):
        function("MK3", TRACK, [1e4])
    with pytest.raises(TypeError, match="track"):
        function(MK3, 31.0, [1e4])


@pytest.mark.parametrize("transition, error, name", [
    ("30 s", TypeError, "transition"),
    (GradientTransition(gradient=0.1, accel_limit=0.1, horizon=20.0), ValueError, "horizon"),   # a 31 s ramp
])
def test_sweep_points_checks_every_argument_even_if_no_point_is_stable(transition, error, name):
    with pytest.raises(error, match=name):
        sweep_points(MK3, TRACK, [300e3], [1.0], transition=transition)


def test_sweep_grid_refuses_an_unknown_column():
    result = sweep(MK3, TRACK, c_sky=[0.0, 30e3], fc=[0.1])
    with pytest.raises(ValueError, match="name = 'nope' is not a column"):
        result.grid("nope")


def test_gradient_peak_takes_the_speed_from_the_track_and_a_downhill_gradient():
    slow = RandomTrack(2.5e-7, 15.5)
    # half the speed and half the acceleration limit halve the track velocity min(a t, gradient × speed) at every
    # instant; the model is linear, so the peak halves too
    gentle = GradientTransition(accel_limit=0.1)
    assert gradient_peak(MK3, Skyhook(30e3), slow, gentle) == pytest.approx(
        0.5 * gradient_peak(MK3, Skyhook(30e3), TRACK, GradientTransition(accel_limit=0.2)), rel=1e-9)
    assert gradient_peak(MK3, Skyhook(30e3), TRACK, GradientTransition(gradient=-0.01)) == pytest.approx(
        gradient_peak(MK3, Skyhook(30e3), TRACK, GradientTransition(gradient=0.01)), rel=1e-12)
    result = sweep(MK3, slow, c_sky=[30e3], fc=[0.1], transition=gentle)
    assert result.gradient_peak[0] == pytest.approx(gradient_peak(MK3, Skyhook(30e3), slow, gentle),
                                                    rel=1e-9)


@pytest.mark.parametrize("kwargs, error, name", [
    ({"track": 31.0}, TypeError, "track"), ({"params": "MK3"}, TypeError, "params"),
    ({"controller": 30e3}, TypeError, "controller"), ({"transition": 30.0}, TypeError, "transition"),
    ({"transition": GradientTransition(horizon=1.5)}, ValueError, "horizon"),     # ends on the 1.55 s ramp
])
def test_gradient_peak_refuses_bad_arguments(kwargs, error, name):
    args = {"params": MK3, "controller": Skyhook(30e3), "track": TRACK, **kwargs}
    with pytest.raises(error, match=name):
        gradient_peak(**args)


def test_gradient_peak_of_an_unstable_loop_is_not_stable_error():
    with pytest.raises(NotStableError):
        gradient_peak(MK3, Skyhook(300e3, 1.0), TRACK)


def test_display_units():
    result = sweep(MK3, TRACK, c_sky=np.array([30e3]), fc=np.array([0.1]))
    assert result.acc_pct_g[0] == pytest.approx(100 * result.acc[0] / 9.80665)
    assert result.defl_mm[0] == pytest.approx(1e3 * result.defl[0]) and result.force_kN[0] == pytest.approx(
        1e-3 * result.force[0])
    assert result.gradient_peak_mm[0] == pytest.approx(1e3 * result.gradient_peak[0])


def test_sweep_with_a_real_actuator_equals_point_by_point():
    result = sweep(MK3, TRACK, c_sky=np.array([30e3, 80e3]), fc=np.array([0.1]), actuator_hz=2.0)
    for i in range(2):
        rq = ride_quality(MK3, Skyhook(result.c_sky[i], 0.1, 0.7, actuator_hz=2.0), TRACK)
        # an extra (lag) state makes the Kronecker system larger and less well conditioned: 1e-8
        assert result.acc[i] == pytest.approx(rq.acc, rel=1e-8) and result.force[i] == pytest.approx(rq.force,
                                                                                                     rel=1e-8)
