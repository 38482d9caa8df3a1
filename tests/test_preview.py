"""The whole coach's bound with wheelbase preview: the continuous preview LQ against the sampled shift-register LQ,
the bound against the local skyhook, monotony in the budget, its realisable controller on the package's own exact
loop and in a long simulation, and the refusals."""

from __future__ import annotations

import math

import numpy as np
import pytest

import railsusp_nb as rs

TRACK = rs.RandomTrack(2.5e-7, 31.0)
COACHES = {"MK3": rs.MK3_COACH, "Manchester": rs.MANCHESTER_BENCHMARK}


def _budget(params, controller, track):
    ride = rs.ride_quality(params, controller, track)
    return ride, max(ride.defl_front, ride.defl_rear)


def _objective(ride):
    return 0.5 * (ride.acc_front ** 2 + ride.acc_rear ** 2)


def _lagrangian(ride, multipliers):
    return (_objective(ride) + multipliers["q_front"] * ride.defl_front ** 2
            + multipliers["q_rear"] * ride.defl_rear ** 2 + multipliers["r_front"] * ride.force_front ** 2
            + multipliers["r_rear"] * ride.force_rear ** 2)


@pytest.fixture(scope="module")
def at_passive():
    return rs.coach_bound(rs.MK3_COACH, TRACK, _budget(rs.MK3_COACH, None, TRACK)[1])


def test_the_two_methods_agree(at_passive):
    # the sampled shift-register LQ at steps h, h/2, h/4 (h = 0.2 m / V divides every delay): its error is
    # c1 h + c2 h² + c3 h³ + … (the zero-order hold of white noise), so the second Richardson extrapolation removes
    # the first two orders. Measured at h = 6.45, 3.23, 1.61, 0.81 ms: +6.0e-2, +1.59e-2, +4.27e-3, +1.20e-3; the
    # second extrapolation of the first three −3.4e-4, of the last three −4.7e-5, the third of all four −5e-6. A
    # deterministic computation (the discrete Riccati solution and the Van Loan cost are good to 1e-10): 1e-3 leaves
    # the O(h³) rest a factor 3
    exact = at_passive.lagrangian
    h = rs.delay_step(rs.coach(rs.MK3_COACH), TRACK.speed, 0.2 / TRACK.speed)
    J = [rs.sampled_preview_cost(rs.MK3_COACH, TRACK, at_passive.multipliers, h / k) for k in (1, 2, 4)]
    errors = [j / exact - 1.0 for j in J]
    assert errors[0] > errors[1] > errors[2] > 0.0          # converging from above: the held input knows less
    first = [2.0 * J[1] - J[0], 2.0 * J[2] - J[1]]
    extrapolated = (4.0 * first[1] - first[0]) / 3.0
    assert abs(extrapolated / exact - 1.0) < 1e-3


def test_the_lagrangian_is_the_sum_of_its_mean_squares(at_passive):
    # two routes through the same optimum: the value function's c(0−) and the impulse response's energies (the
    # Lyapunov and Van Loan terms of every signal); round-off of both is ~1e−12, 1e-10 leaves a factor 100
    b = at_passive
    assert math.isclose(_lagrangian(b, b.multipliers), b.lagrangian, rel_tol=1e-10)
    # the budget binds at both ends (1e-11 in log mean square, the search's tolerance; 1e-10 in r.m.s. is lenient)
    assert set(b.active) == {"defl_front", "defl_rear"}
    assert math.isclose(b.defl_front, b.defl_rear, rel_tol=1e-10)


@pytest.mark.parametrize("name", COACHES)
@pytest.mark.parametrize("speed", [31.0, 55.0])
def test_the_bound_lies_below_the_local_skyhook(name, speed):
    params, track = COACHES[name], rs.RandomTrack(2.5e-7, speed)
    sky, budget = _budget(params, rs.Skyhook(30e3), track)
    b = rs.coach_bound(params, track, budget)
    # the skyhook meets the budget at both ends, so it is one of the controllers the bound bounds; the margin is
    # large (the bound is several times better), so no tolerance beyond the exact evaluations' round-off matters
    assert b.acc ** 2 <= _objective(sky)
    assert max(b.defl_front, b.defl_rear) <= budget * (1.0 + 1e-10)


@pytest.mark.parametrize("name", COACHES)
@pytest.mark.parametrize("speed", [31.0, 55.0])
@pytest.mark.parametrize("at", ["passive", "skyhook"])
def test_the_bound_lies_below_the_reference_without_memory(name, speed, at):
    params, track = COACHES[name], rs.RandomTrack(2.5e-7, speed)
    budget = _budget(params, None if at == "passive" else rs.Skyhook(30e3), track)[1]
    bound = rs.coach_bound(params, track, budget)
    blind = rs.coach_bound(params, track, budget, preview=False)
    assert blind.preview is False and bound.preview is True
    # the reference meets the same budgets (the search's 1e-11 in log mean square) …
    assert max(blind.defl_front, blind.defl_rear) <= budget * (1.0 + 1e-10)
    # … so it is a causal controller the bound bounds; its margin is at least 2 % here, far above round-off
    assert bound.acc < blind.acc
    # the reference's closed form (the kernel's constant parts alone) against the package's exact delayed loop of
    # its realised controller, which on the wheelsets' taps is the law itself (no cell average: the kernel is
    # constant between wheelsets): two independent exact computations, each ~1e-12 of the r.m.s.
    loop = rs.ride_quality(params, blind.controller, track)
    for field in ("acc_front", "acc_rear", "acc_centre", "defl_front", "defl_rear", "force_front", "force_rear"):
        assert math.isclose(getattr(loop, field), getattr(blind, field), rel_tol=1e-9), field
    # the excess is a difference of two sums of the same cell energies: zero up to their round-off
    assert abs(blind.controller_excess) < 1e-12


def test_a_larger_budget_never_gives_a_larger_bound():
    budgets = np.geomspace(3e-3, 2e-2, 8)
    acc = [rs.coach_bound(rs.MK3_COACH, TRACK, d).acc for d in budgets]
    # each design meets its budget to 1e-11 in log mean square: a rise beyond 1e-9 would be a real violation
    assert all(b <= a * (1.0 + 1e-9) for a, b in zip(acc[:-1], acc[1:]))


@pytest.mark.parametrize("name", COACHES)
def test_the_realised_controller_on_the_exact_loop_is_the_bound_plus_its_excess(name):
    params = COACHES[name]
    b = rs.coach_bound(params, TRACK, _budget(params, None, TRACK)[1])
    loop = rs.ride_quality(params, b.controller, TRACK)       # the package's closed form with every delay exact
    # the controller's Lagrangian exceeds the bound's by exactly W ∫(k − k̃)ᵀ S (k − k̃) (module docstring): two
    # independent computations (the package's delayed closed form of the loop, the bound's kernel integrals), each
    # good to ~1e-12 of the Lagrangian; measured agreement 1e-13, so 1e-9 is a safe margin
    assert math.isclose(_lagrangian(loop, b.multipliers), b.lagrangian * (1.0 + b.controller_excess), rel_tol=1e-9)
    assert 0.0 <= b.controller_excess < 1e-3
    # each weighted signal of the loop differs from the bound's by a response whose energy is at most the excess
    # (the loop from the feed-forward to the weighted signals is R^{1/2} times inner): |Δ r.m.s.| <= √(excess J / w)
    weights = {"acc_front": 0.5, "acc_rear": 0.5, "defl_front": b.multipliers["q_front"],
               "defl_rear": b.multipliers["q_rear"]}
    for field, w in weights.items():
        assert abs(getattr(loop, field) - getattr(b, field)) <= math.sqrt(b.controller_excess * b.lagrangian / w) \
            * (1.0 + 1e-6) + 1e-12 * getattr(b, field)


def test_a_force_budget_binds_and_costs_ride(at_passive):
    force = 0.8 * min(at_passive.force_front, at_passive.force_rear)
    b = rs.coach_bound(rs.MK3_COACH, TRACK, at_passive.defl_front, force_rms=force)
    assert {"force_front", "force_rear"} <= set(b.active)
    # budgets hold to the search's 1e-11 in log mean square
    assert max(b.force_front, b.force_rear) <= force * (1.0 + 1e-10)
    assert max(b.defl_front, b.defl_rear) <= at_passive.defl_front * (1.0 + 1e-10)
    assert b.acc > at_passive.acc
    # a force budget that cannot bind gives the design without it: the same Newton solve from the same start, equal
    # to the search's tolerance (1e-11 in log mean square moves the acceleration by less than 1e-9)
    loose = rs.coach_bound(rs.MK3_COACH, TRACK, at_passive.defl_front, force_rms=1e3 * force)
    assert loose.active == at_passive.active and math.isclose(loose.acc, at_passive.acc, rel_tol=1e-9)


def test_a_long_simulation_of_the_controller_reproduces_its_rms(at_passive):
    loop = rs.close_loop(rs.coach(rs.MK3_COACH), at_passive.controller)
    dt = rs.delay_step(loop, TRACK.speed, 1e-3)
    names = ("zdd_front", "zdd_rear", "defl_front", "defl_rear")
    found = rs.rms_from_simulation(loop, TRACK, names, duration=math.floor(620.0 / dt) * dt, dt=dt,
                                   discard=20.0, batches=30, seed=7)
    # against the bound itself: the realised loop differs from it by at most √(excess J / w) (the test above), 1e-6
    # relative here, far inside the statistical error
    exact = {"zdd_front": at_passive.acc_front, "zdd_rear": at_passive.acc_rear, "defl_front": at_passive.defl_front,
             "defl_rear": at_passive.defl_rear}
    for name in names:
        # four standard errors of the batch means (a 1-in-16 000 miss for one Gaussian estimate); the held input's
        # bias at this step is O(dt) of the r.m.s., ~1e-3, far below the statistical error of a 2000 s record
        # (about 1 %)
        assert abs(found[name].rms - exact[name]) < 4.0 * found[name].stderr + 2e-3 * exact[name]


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match="defl_rms"):
        rs.coach_bound(rs.MK3_COACH, TRACK, -1e-3)
    with pytest.raises(ValueError, match=r"defl_rms = 5\.0 m is out of range; valid range"):
        rs.coach_bound(rs.MK3_COACH, TRACK, 5.0)
    with pytest.raises(ValueError, match="force_rms"):
        rs.coach_bound(rs.MK3_COACH, TRACK, 8e-3, force_rms=0.0)
    with pytest.raises(TypeError, match="params"):
        rs.coach_bound(rs.MK3, TRACK, 8e-3)
    with pytest.raises(TypeError, match="track"):
        rs.coach_bound(rs.MK3_COACH, 31.0, 8e-3)
    with pytest.raises(ValueError, match="step"):
        rs.sampled_preview_cost(rs.MK3_COACH, TRACK, {"q_front": 1.0, "q_rear": 1.0}, 1e-3)
    with pytest.raises(ValueError, match="q_rear or r_rear > 0"):
        rs.preview_design(rs.MK3_COACH, TRACK, {"q_front": 1.0})


def test_the_controller_refuses_gains_of_the_wrong_shape(at_passive):
    c = at_passive.controller
    with pytest.raises(ValueError, match=r"K has shape \(2, 3\); valid: \(2, 14\)"):
        rs.PreviewFeedback(np.zeros((2, 3)), c.tap_gains, c.spacing, rs.MK3_COACH, TRACK.speed)
    with pytest.raises(ValueError, match=r"spacing = 0\.3 m does not divide the wheelset distances"):
        rs.PreviewFeedback(c.K, c.tap_gains, 0.3, rs.MK3_COACH, TRACK.speed)
    with pytest.raises(ValueError, match=r"tap_gains has shape \(2, 5\); valid: \(2, 94\)"):
        rs.PreviewFeedback(c.K, np.zeros((2, 5)), c.spacing, rs.MK3_COACH, TRACK.speed)
    with pytest.raises(TypeError, match="params"):
        rs.PreviewFeedback(c.K, c.tap_gains, c.spacing, rs.MK3, TRACK.speed)
    # the wheelsets of another coach are not where the taps are: refused where the loop is joined
    with pytest.raises(ValueError, match="enters at x"):
        rs.close_loop(rs.coach(rs.MANCHESTER_BENCHMARK), c)


def test_preview_worth_sets_the_designs_at_one_budget():
    local, budget = _budget(rs.MK3_COACH, rs.Skyhook(30e3), TRACK)
    worth = rs.preview_worth(rs.MK3_COACH, TRACK, budget)
    # the pitch ratio 1 is the local pair exactly (the modal docstring's convention): the same loop by two routes
    pair = rs.ride_quality(rs.MK3_COACH, rs.ModalSkyhook(30e3, 30e3 * rs.MK3_COACH.l ** 2), TRACK)
    assert math.isclose(pair.acc_rear, local.acc_rear, rel_tol=1e-10)
    assert worth.local == local
    # the modal design meets the budget and is no worse than the local pair, which the scan holds
    assert max(worth.modal.defl_front, worth.modal.defl_rear) <= budget * (1.0 + 1e-12)
    assert rs.floor_rms(worth.modal) <= rs.floor_rms(local)
    # the modal design meets the budget, so the bound bounds it (by a factor of 4 here, far above round-off)
    assert rs.floor_rms(worth.bound) < rs.floor_rms(worth.modal)
    assert worth.worth == rs.floor_rms(worth.blind) / rs.floor_rms(worth.bound) > 1.0
    with pytest.raises(ValueError, match=r"budget = 0\.001 m is below the local skyhook's own larger end deflection; "
                                         r"valid: budget >= 0\.008521"):
        rs.preview_worth(rs.MK3_COACH, TRACK, 1e-3)
    with pytest.raises(TypeError, match=r"preview = 'no' is a str; valid: True or False"):
        rs.coach_bound(rs.MK3_COACH, TRACK, budget, preview="no")
