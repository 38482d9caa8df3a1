"""The practical preview law on the coach: at gain 0 the local skyhook, its exact evaluation against the spectral
quadrature and a long simulation, the criterion's choice against its budget, the local skyhook and the bound, the
mean squares quadratic in the gain, the speed error, the gradient entry, and the refusals."""

from __future__ import annotations

import math

import numpy as np
import pytest

import railsusp_nb as rs

COACHES = {"MK3": rs.MK3_COACH, "Manchester": rs.MANCHESTER_BENCHMARK}
SPEEDS = (31.0, 55.0)
NAMES = ("zdd_c", "zdd_front", "zdd_rear", "defl_front", "defl_rear", "f_act_front", "f_act_rear")
FIELDS = ("acc_centre", "acc_front", "acc_rear", "defl_front", "defl_rear", "force_front", "force_rear")


def _objective(ride) -> float:
    return math.sqrt(0.5 * (ride.acc_front ** 2 + ride.acc_rear ** 2))


def _larger_defl(ride) -> float:
    return max(ride.defl_front, ride.defl_rear)


@pytest.fixture(scope="module")
def choices():
    return {(name, speed): rs.preview_gain(params, rs.RandomTrack(2.5e-7, speed))
            for name, params in COACHES.items() for speed in SPEEDS}


@pytest.mark.parametrize("name", COACHES)
@pytest.mark.parametrize("speed", SPEEDS)
def test_gain_zero_is_the_local_skyhook(name, speed):
    params, track = COACHES[name], rs.RandomTrack(2.5e-7, speed)
    local = rs.ride_quality(params, rs.Skyhook(30e3), track)
    law = rs.ride_quality(params, rs.PreviewSkyhook(30e3, 0.0), track)
    # the same loop with the feed-forward's states added and never read: one Lyapunov solution each, rounded
    # differently (measured 1e-15); 1e-11 leaves the solver's ~1e-13 a factor 100
    for field in FIELDS:
        assert math.isclose(getattr(law, field), getattr(local, field), rel_tol=1e-11), field


@pytest.mark.parametrize("name", COACHES)
def test_the_feed_forward_adds_no_pole_to_the_loop(name):
    coach = rs.coach(COACHES[name])
    law = rs.PreviewSkyhook(30e3, 2.0, delay_error=0.1)
    # open loop: the loop's matrix is block triangular, the local skyhook's loop beside the feed-forward's own block
    block, local = law.realisation_for(coach), rs.Skyhook(30e3).realisation_for(coach)
    own = [i for i, state in enumerate(block.states) if state not in local.states]
    feed_forward = np.linalg.eigvals(block.A[np.ix_(own, own)])
    expected = np.concatenate([np.linalg.eigvals(rs.close_loop(coach, rs.Skyhook(30e3)).A), feed_forward])
    found = np.linalg.eigvals(rs.close_loop(coach, law).A)
    assert found.size == expected.size
    # eigenvalues of the whole and of its blocks, each to ~1e-12 of the largest (the rails' integrators, a multiple
    # zero, to ~1e-8 of it); 1e-6 of the largest tells each pole from its neighbours
    scale = np.abs(expected).max()
    assert all(np.abs(found - pole).min() < 1e-6 * scale for pole in expected)
    assert feed_forward.real.max() <= 0.0        # stable, bar the taps' rail integrators at 0


@pytest.mark.parametrize("name", COACHES)
@pytest.mark.parametrize("speed_error", [0.0, 0.05])
def test_the_exact_evaluation_agrees_with_the_spectral_quadrature(choices, name, speed_error):
    track = rs.RandomTrack(2.5e-7, 31.0)
    law = choices[(name, 31.0)].law.with_speed_error(speed_error)
    loop = rs.close_loop(rs.coach(COACHES[name]), law)
    # with a speed error the taps lie between the wheelsets, delays of their own
    assert len(loop.disturbances) == (4 if speed_error == 0.0 else 6)
    exact = rs.stationary_rms(loop, track, NAMES)
    quadrature = rs.rms_from_psd(loop, track, NAMES)
    # the closed form against Gauss panels over the spectrum with every delay's phase (a method that shares only the
    # model with it); measured agreement 1e-14 to 8e-11, the quadrature's own error, so 1e-8 is a safe margin
    for name_ in NAMES:
        assert math.isclose(quadrature[name_], exact[name_], rel_tol=1e-8), name_


def test_a_long_simulation_of_the_law_reproduces_its_rms(choices):
    track = rs.RandomTrack(2.5e-7, 31.0)
    choice = choices[("MK3", 31.0)]
    loop = rs.close_loop(rs.coach(rs.MK3_COACH), choice.law)
    dt = rs.delay_step(loop, track.speed, 1e-3)
    names = ("zdd_front", "zdd_rear", "defl_front", "defl_rear", "f_act_rear")
    found = rs.rms_from_simulation(loop, track, names, duration=math.floor(2020.0 / dt) * dt, dt=dt, discard=20.0,
                                   batches=40, seed=11)
    exact = {"zdd_front": choice.ride.acc_front, "zdd_rear": choice.ride.acc_rear,
             "defl_front": choice.ride.defl_front, "defl_rear": choice.ride.defl_rear,
             "f_act_rear": choice.ride.force_rear}
    for name in names:
        # four standard errors of the batch means (a 1-in-16 000 miss for one Gaussian estimate; about 1 % of the
        # r.m.s. for a 2000 s record) plus the held input's O(dt) bias, ~1e-3 at this step
        assert abs(found[name].rms - exact[name]) < 4.0 * found[name].stderr + 2e-3 * exact[name], name


@pytest.mark.parametrize("name", COACHES)
@pytest.mark.parametrize("speed", SPEEDS)
def test_the_chosen_law_meets_its_budget_beats_the_local_skyhook_and_lies_above_the_bound(choices, name, speed):
    params, track = COACHES[name], rs.RandomTrack(2.5e-7, speed)
    choice = choices[(name, speed)]
    local = rs.ride_quality(params, rs.Skyhook(30e3), track)
    # the budget is the gain-0 law's deflection, the local skyhook's to round-off (the first test)
    assert math.isclose(choice.budget, _larger_defl(local), rel_tol=1e-11)
    # a binding budget is the root of an exact quadratic, met to its round-off (~1e-13 of the mean square)
    assert _larger_defl(choice.ride) <= choice.budget * (1.0 + 1e-9)
    assert choice.law.gain > 0.0 and choice.acc < _objective(local)
    assert math.isclose(choice.acc, _objective(rs.ride_quality(params, choice.law, track)), rel_tol=1e-12)
    # no gain beside the chosen one is both within the budget and better (the criterion's claim, checked directly)
    for gain in (choice.law.gain - 1e-3, choice.law.gain + 1e-3):
        other = rs.ride_quality(params, rs.PreviewSkyhook(30e3, gain), track)
        assert _larger_defl(other) > choice.budget or _objective(other) >= choice.acc
    # the law is one of the causal controllers the bound bounds (measured 3 to 11 times above it)
    bound = rs.coach_bound(params, track, choice.budget)
    assert bound.acc <= choice.acc


def test_every_mean_square_is_a_quadratic_in_the_gain():
    params, track = rs.MK3_COACH, rs.RandomTrack(2.5e-7, 31.0)
    rides = {g: rs.ride_quality(params, rs.PreviewSkyhook(30e3, g), track) for g in (0.0, 1.0, 2.0, 0.37)}
    for field in FIELDS:
        m0, m1, m2 = (getattr(rides[g], field) ** 2 for g in (0.0, 1.0, 2.0))
        c = 0.5 * (m0 - 2.0 * m1 + m2)
        predicted = m0 + (m1 - m0 - c) * 0.37 + c * 0.37 ** 2
        # the feed-forward is open loop: the loop is affine in the gain, exactly; three mean squares each good to
        # ~1e-13 leave the interpolation there, 1e-10 a factor 1000
        assert math.isclose(getattr(rides[0.37], field) ** 2, predicted, rel_tol=1e-10), field


def test_a_looser_budget_binds_at_the_rear_or_not_at_all(choices):
    track = rs.RandomTrack(2.5e-7, 31.0)
    passive = rs.ride_quality(rs.MK3_COACH, None, track)
    loose = rs.preview_gain(rs.MK3_COACH, track, defl_rms=_larger_defl(passive))
    tight = choices[("MK3", 31.0)]
    assert tight.binding == ("defl_rear",)
    # the MK III's own optimum lies within the passive coach's travel: the budget no longer binds
    assert loose.binding == () and loose.law.gain > tight.law.gain and loose.acc < tight.acc
    assert _larger_defl(loose.ride) < loose.budget


def test_the_delay_that_matches_the_speed_is_within_half_a_percent_of_the_best(choices):
    track = rs.RandomTrack(2.5e-7, 31.0)
    choice = choices[("MK3", 31.0)]
    law = choice.law.with_speed_error(0.02)
    assert math.isclose(law.delay_error, 1.0 / 1.02 - 1.0, rel_tol=1e-15)
    loop = rs.close_loop(rs.coach(rs.MK3_COACH), law)
    x = rs.MK3_COACH.wheelset_positions
    # the taps lie (1 + e)·2l behind the front bogie's wheelsets
    assert np.allclose([loop.positions["zd_tap1"], loop.positions["zd_tap2"]],
                       [x[0] - (1.0 + law.delay_error) * 2.0 * rs.MK3_COACH.l,
                        x[1] - (1.0 + law.delay_error) * 2.0 * rs.MK3_COACH.l], rtol=0.0, atol=1e-12)
    acc = {eps: _objective(rs.ride_quality(rs.MK3_COACH, choice.law.with_speed_error(eps), track))
           for eps in (-0.05, -0.02, 0.0, 0.02, 0.05)}
    # measured: -5 % +3.1 %, -2 % -0.05 %, +2 % +2.0 %, +5 % +6.7 %; the high-pass filter's phase lead makes a
    # delay a few ms longer than 2l/V the best one, so e = 0 is not the best, but within 0.5 % of it; a speed
    # overestimated (a delay too short) always costs, a 5 % error of either sign costs several per cent
    assert acc[0.0] <= min(acc.values()) * 1.005
    assert acc[0.0] < acc[0.02] < acc[0.05]
    assert acc[-0.05] > 1.02 * acc[0.0] and acc[0.05] > 1.05 * acc[0.0]
    assert max(acc.values()) < 1.08 * acc[0.0]


@pytest.mark.parametrize("name", COACHES)
def test_the_gradient_entry_settles_as_under_the_local_skyhook(choices, name):
    params, track = COACHES[name], rs.RandomTrack(2.5e-7, 31.0)
    transition = rs.GradientTransition(horizon=60.0)
    local = rs.gradient_entry(params, rs.Skyhook(30e3), track, transition)
    law = rs.gradient_entry(params, choices[(name, 31.0)].law, track, transition)
    for end in ("front", "rear"):
        # the feed-forward's transient is large (the high-pass lets the climb through) ...
        peak = np.abs(law[f"defl_{end}"] - local[f"defl_{end}"]).max()
        # ... and dies out with the filter's slowest mode, e^{-ζ ω_c t}: after 59 s it is below 1e-11 of its size,
        # and the two loops' own settled deflections agree to round-off
        assert abs(law[f"defl_{end}"][-1] - local[f"defl_{end}"][-1]) < 1e-9 * max(peak, 1e-3)
    assert np.abs(law["defl_rear"]).max() > 2.0 * np.abs(local["defl_rear"]).max()
    assert abs(law["f_preview_rear"][-1]) < 1e-9 * np.abs(law["f_preview_rear"]).max()


def test_a_gradient_budget_holds_exactly_and_costs_ride(choices):
    track = rs.RandomTrack(2.5e-7, 31.0)
    free = choices[("MK3", 31.0)]
    limit = 2.0 * free.local_gradient_defl
    held = rs.preview_gain(rs.MK3_COACH, track, gradient_defl=limit)
    assert held.binding == ("gradient_defl",) and held.gradient_budget == limit
    assert free.gradient_defl > limit > held.gradient_defl * (1.0 - 1e-9)
    assert 0.0 < held.law.gain < free.law.gain and free.acc < held.acc < _objective(free.local)
    # the peak from two simulations (each instant affine in the gain) against a simulation at the chosen gain:
    # the same exact discretisation, round-off ~1e-12 of the deflection
    entry = rs.gradient_entry(rs.MK3_COACH, held.law, track)
    direct = max(np.abs(entry["defl_front"]).max(), np.abs(entry["defl_rear"]).max())
    assert math.isclose(direct, held.gradient_defl, rel_tol=1e-9)
    assert math.isclose(direct, limit, rel_tol=1e-9)


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match=r"gain = 2\.5 is out of range; valid range: 0 to 2"):
        rs.PreviewSkyhook(30e3, 2.5)
    with pytest.raises(TypeError, match="gain"):
        rs.PreviewSkyhook(30e3, None)
    with pytest.raises(ValueError, match="c_sky"):
        rs.PreviewSkyhook(-1.0, 0.5)
    with pytest.raises(ValueError, match="fc = None"):
        rs.PreviewSkyhook(30e3, 0.5, fc=None)
    with pytest.raises(ValueError, match=r"delay_error = 0\.5 is out of range; valid range: -0\.5 < delay_error"):
        rs.PreviewSkyhook(30e3, 0.5, delay_error=0.5)
    with pytest.raises(TypeError, match="delay_error"):
        rs.PreviewSkyhook(30e3, 0.5, delay_error="2 %")
    with pytest.raises(ValueError, match="speed_error = -0.4 is out of range"):
        rs.PreviewSkyhook(30e3, 0.5).with_speed_error(-0.4)
    with pytest.raises(ValueError, match="close it around a coach"):
        rs.PreviewSkyhook(30e3, 0.5).realisation()
    with pytest.raises(ValueError, match="preview law of a coach"):
        rs.close_loop(rs.quarter_car(rs.MK3), rs.PreviewSkyhook(30e3, 0.5))
    track = rs.RandomTrack(2.5e-7, 31.0)
    with pytest.raises(TypeError, match="params"):
        rs.preview_gain(rs.MK3, track)
    with pytest.raises(TypeError, match="track"):
        rs.preview_gain(rs.MK3_COACH, 31.0)
    with pytest.raises(ValueError, match="defl_rms"):
        rs.preview_gain(rs.MK3_COACH, track, defl_rms=-1e-3)
    with pytest.raises(ValueError, match=r"defl_rms = 0\.001 m with gradient_defl = None m: no preview gain"):
        rs.preview_gain(rs.MK3_COACH, track, defl_rms=1e-3)
    with pytest.raises(ValueError, match="gradient_defl >= about"):
        rs.preview_gain(rs.MK3_COACH, track, gradient_defl=1e-3)
    with pytest.raises(ValueError, match="c_sky"):
        rs.preview_gain(rs.MK3_COACH, track, c_sky=-1.0)
