import math

import numpy as np
import pytest

from railsusp_nb import GradientTransition, RandomTrack, gradient_velocity, step_velocity, time_grid


def test_time_grid():
    t = time_grid(2.0, 1e-3)
    assert t.size == 2001 and t[-1] == pytest.approx(2.0) and np.all(np.diff(t) > 0)
    assert time_grid(1.0, 0.25).tolist() == [0.0, 0.25, 0.5, 0.75, 1.0]
    # decimal steps are not exact in binary: 1e-3 and 0.1 must still be whole numbers of steps
    assert time_grid(0.3, 0.1).size == 4 and time_grid(30.0, 1e-3).size == 30001
    for name, args in (("duration", (0.0, 1e-3)), ("dt", (1.0, -1.0)), ("dt", (1.0, 2.0))):
        with pytest.raises(ValueError, match=name):
            time_grid(*args)


@pytest.mark.parametrize("dt, end", [(0.3, "0.9"), (0.6, "1.2")])
def test_time_grid_refuses_a_duration_that_is_not_a_whole_number_of_steps(dt, end):
    """time_grid refuses a duration that is not a whole number of steps (1.0 s at 0.3 s would stop at 0.9 s)."""
    with pytest.raises(ValueError, match=rf"duration = 1.0 s is not a whole number of steps dt = {dt} s.*{end} s"):
        time_grid(1.0, dt)


@pytest.mark.parametrize("args, name", [(("1", 0.1), "duration"), ((1.0, None), "dt"), ((True, 0.1), "duration"),
                                        ((1.0, "0.1"), "dt")])
def test_time_grid_refuses_the_wrong_type(args, name):
    with pytest.raises(TypeError, match=name):
        time_grid(*args)


def test_step_rises_the_track_by_height_times_duration():
    t = time_grid(5.0, 1e-3)
    v = step_velocity(t, height=0.2, duration=0.3, start=1.0)
    # zero-order hold: the rise is the sum of held samples times dt, exact when dt divides start and duration
    assert v.sum() * 1e-3 == pytest.approx(0.06, rel=1e-12)
    assert v[t < 1.0].max() == 0.0 and v[(t >= 1.0) & (t < 1.3 - 1e-6)].min() == 0.2 and v[t >= 1.3].max() == 0


def test_gradient_transition_is_acceleration_limited():
    t = time_grid(10.0, 1e-3)
    v = gradient_velocity(t, gradient=0.01, speed=31.0, accel_limit=0.2, start=1.0)
    assert v.max() == pytest.approx(0.31)
    assert np.max(np.diff(v)) / 1e-3 == pytest.approx(0.2, rel=1e-9)   # the acceleration limit
    reached = t[np.argmax(v >= 0.31 - 1e-12)]
    assert reached == pytest.approx(1.0 + 0.31 / 0.2, abs=2e-3)


def test_a_negative_height_is_a_step_down_and_a_negative_gradient_is_downhill():
    t = time_grid(10.0, 1e-3)
    np.testing.assert_array_equal(step_velocity(t, height=-0.2), -step_velocity(t, height=0.2))
    down = gradient_velocity(t, gradient=-0.01, speed=31.0, accel_limit=0.2, start=1.0)
    np.testing.assert_array_equal(down, -gradient_velocity(t, gradient=0.01, speed=31.0, accel_limit=0.2, start=1.0))
    assert down.min() == pytest.approx(-0.31)


@pytest.mark.parametrize("kwargs, name", [({"height": 0.0}, "height"), ({"height": 11.0}, "height"),
                                          ({"height": -11.0}, "height"), ({"duration": -1.0}, "duration"),
                                          ({"start": math.nan}, "start"), ({"start": -1.0}, "start")])
def test_step_refuses_bad_parameters(kwargs, name):
    with pytest.raises(ValueError, match=name):
        step_velocity(time_grid(1.0, 1e-3), **kwargs)


@pytest.mark.parametrize("kwargs, name", [({"gradient": 0.2}, "gradient"), ({"gradient": -0.2}, "gradient"),
                                          ({"gradient": 0.0}, "gradient"), ({"speed": 0.0}, "speed"),
                                          ({"accel_limit": math.inf}, "accel_limit")])
def test_gradient_refuses_bad_parameters(kwargs, name):
    with pytest.raises(ValueError, match=name):
        gradient_velocity(time_grid(1.0, 1e-3), **kwargs)


@pytest.mark.parametrize("kwargs, error, name", [
    ({"gradient": 0.2}, ValueError, "gradient"), ({"gradient": 0.0}, ValueError, "gradient"),
    ({"accel_limit": 0.0}, ValueError, "accel_limit"), ({"accel_limit": 11.0}, ValueError, "accel_limit"),
    ({"horizon": 0.5}, ValueError, "horizon"), ({"horizon": 3601.0}, ValueError, "horizon"),
    ({"horizon": math.nan}, ValueError, "horizon"), ({"gradient": "1 %"}, TypeError, "gradient"),
])
def test_a_gradient_transition_refuses_what_gradient_velocity_refuses_and_a_bad_horizon(kwargs, error, name):
    with pytest.raises(error, match=name):
        GradientTransition(**kwargs)


def test_a_gradient_transition_is_the_paper_s_and_holds_its_signal():
    run = GradientTransition()
    assert (run.gradient, run.accel_limit, run.horizon) == (0.01, 0.2, 30.0)
    t = time_grid(10.0, 1e-3)
    np.testing.assert_array_equal(run.velocity(t, 31.0, start=1.0),
                                  gradient_velocity(t, gradient=0.01, speed=31.0, accel_limit=0.2, start=1.0))
    # |gradient| V / a by hand: 0.01 * 31 / 0.2 = 1.55 s, for either sign
    assert GradientTransition(gradient=-0.01).ramp(31.0) == pytest.approx(1.55, rel=1e-15)
    assert GradientTransition(gradient=-0.01).climb(31.0) == pytest.approx(-0.31, rel=1e-15)


def test_a_gradient_transition_s_horizon_must_outlast_the_ramp_at_the_last_wheelset():
    run = GradientTransition(horizon=2.0)
    assert run.checked_horizon(31.0) == 2.0                       # the 1.55 s ramp ends inside
    with pytest.raises(ValueError, match=r"horizon = 2.0 s ends before the rear wheelset .* 2.55 s"):
        run.checked_horizon(31.0, delay=1.0)


@pytest.mark.parametrize("max_dt, step", [(1.0, 0.01), (7e-3, 30.0 / 4286), (0.01, 0.01)])
def test_a_gradient_transition_s_grid_divides_its_horizon_with_the_largest_allowed_step(max_dt, step):
    t = GradientTransition().grid(max_dt)
    # the step is the largest of at most min(10 ms, max_dt) that divides 30 s: 30/ceil(30/min(...))
    assert t[0] == 0.0 and t[-1] == pytest.approx(30.0, rel=1e-12)
    assert np.diff(t).max() == pytest.approx(step, rel=1e-9) and np.diff(t).max() <= min(0.01, max_dt) * (1 + 1e-12)


@pytest.mark.parametrize("call, name", [
    (lambda t: step_velocity(t, height="0.2"), "height"), (lambda t: step_velocity(t, duration=None), "duration"),
    (lambda t: gradient_velocity(t, gradient=True), "gradient"), (lambda t: gradient_velocity(t, speed="31"), "speed"),
    (lambda t: step_velocity("t"), "t"),
])
def test_track_inputs_refuse_the_wrong_type(call, name):
    with pytest.raises(TypeError, match=name):
        call(time_grid(1.0, 1e-3))


def test_track_inputs_refuse_bad_grids():
    with pytest.raises(ValueError, match="increasing"):
        step_velocity(np.array([0.0, 1.0, 0.5]))


def test_random_track_spectrum_convention():
    track = RandomTrack(A_r=2.5e-7, speed=31.0)
    assert track.velocity_psd == pytest.approx((2 * math.pi) ** 2 * 2.5e-7 * 31.0, rel=1e-15)
    assert track.intensity == pytest.approx(track.velocity_psd / 2, rel=1e-15)
    f = np.array([0.5, 2.0])
    # the velocity PSD is (2 pi f)^2 times the displacement PSD
    np.testing.assert_allclose((2 * np.pi * f) ** 2 * track.displacement_psd(f), track.velocity_psd, rtol=1e-14)


@pytest.mark.parametrize("kwargs, name", [({"A_r": 0.0}, "A_r"), ({"A_r": -2.5e-7}, "A_r"),
                                          ({"A_r": math.nan}, "A_r"), ({"A_r": 2.5e7}, "A_r"),
                                          ({"A_r": 1e-13}, "A_r"), ({"speed": math.inf}, "speed"),
                                          ({"speed": 0.0}, "speed"), ({"speed": 151.0}, "speed"),
                                          ({"speed": 0.05}, "speed")])
def test_random_track_refuses_bad_parameters(kwargs, name):
    with pytest.raises(ValueError, match=name):
        RandomTrack(**kwargs)


@pytest.mark.parametrize("kwargs, name", [({"A_r": "2.5e-7"}, "A_r"), ({"A_r": None}, "A_r"),
                                          ({"speed": True}, "speed"), ({"speed": "31"}, "speed")])
def test_random_track_refuses_the_wrong_type(kwargs, name):
    with pytest.raises(TypeError, match=name):
        RandomTrack(**kwargs)


def test_random_track_range_ends_are_valid():
    for A_r, speed in ((1e-12, 0.1), (1e-3, 150.0)):
        track = RandomTrack(A_r, speed)
        assert track.velocity_psd == pytest.approx((2 * math.pi) ** 2 * A_r * speed, rel=1e-15)


def test_random_track_sample_is_seeded_with_the_zoh_variance():
    track = RandomTrack()
    t = time_grid(1000.0, 1e-3)
    a, b = track.sample_velocity(t, seed=3), track.sample_velocity(t, seed=3)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, track.sample_velocity(t, seed=4))
    # variance S/(2 dt); the sample variance of 1e6 normal samples has relative std sqrt(2/N) = 1.4e-3: 5 sigma
    assert a.var() == pytest.approx(track.velocity_psd / (2 * 1e-3), rel=5 * math.sqrt(2 / a.size))
    with pytest.raises(TypeError, match="seed"):
        track.sample_velocity(t, seed=1.5)
    with pytest.raises(ValueError, match="seed"):
        track.sample_velocity(t, seed=-1)
    with pytest.raises(ValueError, match="uniform"):
        track.sample_velocity(np.array([0.0, 1e-3, 3e-3]), seed=1)
