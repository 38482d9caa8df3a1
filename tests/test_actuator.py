"""The actuator lag of ``Skyhook(..., actuator_hz=...)``: its transfer function, the limit of a wide bandwidth,
validation, the closed loop's affinity in c_sky (what ``sweep`` relies on) and the gradient figure. (The design
panel's bandwidth slider is tested with the panels, in test_widgets.py.)"""

import math

import numpy as np
import pytest

from railsusp_nb import (MK3, GradientTransition, RandomTrack, Skyhook, close_loop, frequency_response, gradient_peak,
                         gradient_velocity, quarter_car, ride_quality, simulate, stationary_rms, sweep, sweep_points,
                         time_grid, track_relative)
from railsusp_nb.core.design import ride, tradeoff

TRACK = RandomTrack(2.5e-7, 31.0)
PLANT = quarter_car(MK3)


@pytest.mark.parametrize("value", [0.0, -5.0, math.inf, math.nan, 1e-3, 2e4])
def test_actuator_bandwidth_is_validated(value):
    with pytest.raises(ValueError, match="actuator_hz"):
        Skyhook(30e3, actuator_hz=value)


@pytest.mark.parametrize("value", ["10", True])
def test_actuator_bandwidth_of_the_wrong_type_is_a_type_error(value):
    with pytest.raises(TypeError, match="actuator_hz"):
        Skyhook(30e3, actuator_hz=value)


def test_no_actuator_is_the_ideal_actuator_as_before():
    sky = Skyhook(30e3, 0.1, 0.7)
    assert sky.actuator_hz is None and sky.ideal_actuator and not Skyhook(30e3, actuator_hz=5.0).ideal_actuator
    k = sky.realisation()
    assert k.states == ("xi_1", "xi_2") and k.D[0, 0] == 0.0
    assert Skyhook(30e3, actuator_hz=5).actuator_hz == 5.0 and isinstance(Skyhook(30e3, actuator_hz=5).actuator_hz,
                                                                         float)


@pytest.mark.parametrize("fc, measured", [(0.1, "zd_v_est"), (None, "zd_v")])
def test_delivered_force_is_the_demand_through_a_first_order_lag(fc, measured):
    """f_act(jω) / v(jω) = −c_sky ω_a / (jω + ω_a), v the velocity the law uses (the estimate, or ż_v)."""
    c, fa = 40e3, 3.0
    closed = close_loop(PLANT, Skyhook(c, fc=fc, actuator_hz=fa))
    assert closed.states[-1] == "f_act_lag" and len(closed.states) == len(PLANT.states) + (3 if fc else 1)
    f = np.logspace(-1.5, 1.5, 25)
    ratio = (frequency_response(closed, "f_act", "zd_t", f) / frequency_response(closed, measured, "zd_t", f))
    wa = 2 * np.pi * fa
    np.testing.assert_allclose(ratio, -c * wa / (2j * np.pi * f + wa), rtol=1e-9)


def test_wide_bandwidth_converges_to_the_ideal_actuator_like_one_over_bandwidth():
    """The lag is 1 − jω/ω_a + O(ω/ω_a)²: every decade of bandwidth shrinks the gap tenfold."""
    for fc in (0.1, None):
        ideal = ride_quality(MK3, Skyhook(30e3, fc=fc), TRACK)
        gaps = []
        for fa in (1e2, 1e3, 1e4):
            rq = ride_quality(MK3, Skyhook(30e3, fc=fc, actuator_hz=fa), TRACK)
            gaps.append(max(abs(rq.acc / ideal.acc - 1), abs(rq.defl / ideal.defl - 1),
                            abs(rq.force / ideal.force - 1)))
        assert gaps[2] < 2e-5
        for wide, narrow in zip(gaps[1:], gaps):
            assert 0.07 < wide / narrow < 0.13, gaps
        # and the weighted figure converges too
        rq = ride_quality(MK3, Skyhook(30e3, fc=fc, actuator_hz=1e4), TRACK, weighting="Wb")
        assert rq.acc == pytest.approx(ride_quality(MK3, Skyhook(30e3, fc=fc), TRACK, weighting="Wb").acc, rel=2e-4)


def test_a_slower_actuator_costs_ride_quality_monotonically():
    accs = [ride_quality(MK3, Skyhook(45e3, actuator_hz=fa), TRACK, "Wb").acc for fa in (50, 20, 10, 5, 2, 1)]
    assert np.all(np.diff(accs) > 0)


def test_closed_loop_with_an_actuator_stays_affine_in_the_gain():
    """sweep and ride_quality build A(c) = A₀ + c (A₁ − A₀) from two loops (core.ride.skyhook_design); with the lag
    after the gain that stays exact. Compare the affine form with the loop closed at each gain, in track-relative
    coordinates, and the sweep with point-by-point stationary_rms of those loops."""
    gains = np.array([0.0, 30e3, 45e3, 120e3])
    for fc in (0.1, None):
        design = ride.skyhook_design(MK3, fc, 0.7, 4.0)
        result = sweep(MK3, TRACK, c_sky=gains, fc=None if fc is None else [fc], actuator_hz=4.0)
        for i, c in enumerate(gains):
            closed = close_loop(PLANT, Skyhook(c, fc, 0.7, actuator_hz=4.0))
            direct = track_relative(closed)
            np.testing.assert_allclose(design.A0 + c * design.dA, direct.A, rtol=0,
                                       atol=1e-9 * np.abs(direct.A).max())
            np.testing.assert_allclose(design.g0 + c * design.dg, direct.g, rtol=0, atol=1e-12)
            exact = stationary_rms(closed, TRACK, ("zdd_v", "defl", "f_act"))
            np.testing.assert_allclose([result.acc[i], result.defl[i], result.force[i]],
                                       [exact["zdd_v"], exact["defl"], exact["f_act"]], rtol=1e-8, atol=1e-9)


def test_sweep_unchanged_models_the_ideal_actuator():
    """sweep builds Skyhook(c, f, zeta): no actuator, exactly as before the option existed."""
    result = sweep(MK3, TRACK, c_sky=np.array([30e3, 60e3]), fc=np.array([0.1]))
    for i, c in enumerate((30e3, 60e3)):
        assert result.acc[i] == pytest.approx(ride_quality(MK3, Skyhook(c, 0.1, 0.7), TRACK).acc, rel=1e-9)
        assert result.gradient_peak[i] == pytest.approx(gradient_peak(MK3, Skyhook(c, 0.1, 0.7)), rel=1e-9)


def test_simulate_and_stationary_rms_work_on_a_loop_with_an_actuator():
    closed = close_loop(PLANT, Skyhook(30e3, actuator_hz=2.0))
    t = time_grid(600.0, 2e-3)
    r = simulate(closed, t, TRACK.sample_velocity(t, seed=3))
    exact = stationary_rms(closed, TRACK, ("f_act",))["f_act"]
    y = r["f_act"][t >= 60.0]
    batches = (y[: y.size // 20 * 20] ** 2).reshape(20, -1).mean(axis=1)
    rms = math.sqrt(batches.mean())
    stderr = batches.std(ddof=1) / math.sqrt(batches.size) / (2 * rms)
    assert abs(rms - exact) <= 4 * stderr + 2e-3 * exact, (rms, exact, stderr)
    # the lag slows the force: on the gradient transition it peaks later (by about 0.19 s at 0.5 Hz), and the
    # deflection peak is lower (0.0417 against 0.0467 m)
    t = time_grid(30.0, 1e-3)
    climb = gradient_velocity(t, gradient=0.01, speed=TRACK.speed, start=0.0)
    peaks = [t[np.argmax(np.abs(simulate(close_loop(PLANT, Skyhook(30e3, actuator_hz=fa)), t, climb)["f_act"]))]
             for fa in (None, 0.5)]
    assert peaks[1] > peaks[0] + 0.1
    assert gradient_peak(MK3, Skyhook(30e3, actuator_hz=0.5)) < 0.95 * gradient_peak(MK3, Skyhook(30e3))


def test_gradient_peak_of_the_passive_vehicle_and_bad_input():
    assert gradient_peak(MK3, None) == pytest.approx(sweep(MK3, TRACK, c_sky=[0.0], fc=[0.1]).gradient_peak[0],
                                                     rel=1e-9)
    with pytest.raises(ValueError, match="horizon"):
        gradient_peak(MK3, None, transition=GradientTransition(horizon=0.0))


def test_sweep_points_is_sweep_point_by_point_and_takes_an_actuator_and_a_weighting():
    c, fc = np.array([0.0, 30e3, 300e3]), [0.1, 1.0]
    fast, slow = sweep(MK3, TRACK, c_sky=c, fc=fc), sweep_points(MK3, TRACK, c, fc)
    np.testing.assert_array_equal(fast.stable, slow.stable)
    assert fast.shape == slow.shape and not slow.stable[-1]
    for name in ("c_sky", "fc", "acc", "defl", "force", "gradient_peak", "gradient_settled"):
        np.testing.assert_allclose(getattr(slow, name), getattr(fast, name), rtol=1e-9, atol=1e-12)
    real = sweep_points(MK3, TRACK, [20e3, 40e3], [0.1], actuator_hz=2.0, weighting="Wb")
    for i, gain in enumerate((20e3, 40e3)):
        controller = Skyhook(gain, 0.1, 0.7, actuator_hz=2.0)
        assert real.acc[i] == ride_quality(MK3, controller, TRACK, "Wb").acc
        assert real.gradient_peak[i] == gradient_peak(MK3, controller)
    best = tradeoff.best_gain(real, max_defl=ride_quality(MK3, None, TRACK).defl)
    assert best.c_sky == 40e3                              # the rules of tradeoff apply unchanged
    with pytest.raises(ValueError, match="c_sky"):
        sweep_points(MK3, TRACK, [-1.0])
    with pytest.raises(ValueError, match="fc"):
        sweep_points(MK3, TRACK, [1e3], [0.0])
