"""A coach's worst-end criterion and the modal skyhook's gain search (railsusp_nb.core.design.coach_tradeoff): the
chosen point is the grid's optimum of the criterion recomputed independently, the grid is not refined, unstable
designs are kept and never chosen, the result is deterministic, and bad input is refused naming the parameter."""

import math

import numpy as np
import pytest

import railsusp_nb as rs

TRACK = rs.RandomTrack(2.5e-7, 31.0)
COACH = rs.MK3_COACH
# the chapter's ranges (notebook 08, §7) on a coarse grid; its gradient entry simulated for 20 s as there
BOUNCE, PITCH = (0.0, 120e3), (0.0, 8e6)
ENTRY = rs.GradientTransition(horizon=20.0)


@pytest.fixture(scope="module")
def search():
    result = rs.modal_gain_search(COACH, TRACK, BOUNCE, PITCH, n_bounce=4, n_pitch=3, transition=ENTRY)
    # preconditions: the budgets cut the grid, so the constrained optimum is not the unconstrained one
    assert result.feasible.any() and (~result.feasible).any()
    assert np.nanargmin(result.acc) != np.ravel_multi_index(result.best, result.acc.shape)
    return result


def _independent(c_bounce: float, c_pitch: float, sigmas: float = 3.0) -> tuple[float, float, float]:
    """(worst-end acceleration, larger r.m.s. deflection, worst excursion) of one modal design, from
    stationary_rms of the closed loop and the gradient entry, without the package's criterion code."""
    controller = None if c_bounce is None else rs.ModalSkyhook(c_bounce, c_pitch, fc=0.1, zeta=0.7)
    plant = rs.coach(COACH)
    loop = plant if controller is None else rs.close_loop(plant, controller)
    rms = rs.stationary_rms(loop, TRACK, ("zdd_front", "zdd_rear", "defl_front", "defl_rear"))
    entry = rs.gradient_entry(COACH, controller, TRACK, transition=ENTRY)
    excursion = max(np.abs(entry[f"defl_{end}"]).max() + sigmas * rms[f"defl_{end}"] for end in ("front", "rear"))
    return max(rms["zdd_front"], rms["zdd_rear"]), max(rms["defl_front"], rms["defl_rear"]), excursion


def test_the_chosen_point_is_the_grids_optimum_of_the_criterion_recomputed_independently(search):
    # every figure is one Lyapunov solve of the same loop (different output rows) or the same simulation, so the two
    # paths agree to round-off: 1e-12 relative leaves a margin of 10^3 over the loop's conditioning
    acc_f, defl_f, exc_f = _independent(None, None)
    assert search.defl_budget == pytest.approx(defl_f, rel=1e-12)
    assert search.travel_budget == pytest.approx(exc_f, rel=1e-12)
    figures = np.array([[_independent(cb, cp) for cb in search.c_bounce] for cp in search.c_pitch])
    np.testing.assert_allclose(search.acc, figures[..., 0], rtol=1e-12)
    np.testing.assert_allclose(search.defl, figures[..., 1], rtol=1e-12)
    np.testing.assert_allclose(search.excursion, figures[..., 2], rtol=1e-12)
    feasible = (figures[..., 1] <= search.defl_budget) & (figures[..., 2] <= search.travel_budget)
    np.testing.assert_array_equal(search.feasible, feasible)
    expected = np.unravel_index(np.argmin(np.where(feasible, figures[..., 0], np.inf)), feasible.shape)
    assert search.best == tuple(int(k) for k in expected)
    assert search.acc[search.best] == search.acc[search.feasible].min()


def test_the_result_holds_the_grid_as_columns_and_the_chosen_controller(search):
    assert search.c_bounce.shape == (4,) and search.c_pitch.shape == (3,)
    np.testing.assert_array_equal(search.c_bounce, np.linspace(*BOUNCE, 4))
    np.testing.assert_array_equal(search.c_pitch, np.linspace(*PITCH, 3))
    for grid in (search.acc, search.defl, search.excursion, search.stable, search.feasible):
        assert grid.shape == (3, 4) and not grid.flags.writeable
    i, j = search.best
    assert search.controller == rs.ModalSkyhook(search.c_bounce[j], search.c_pitch[i], fc=0.1, zeta=0.7)
    assert (search.best_c_bounce, search.best_c_pitch) == (search.c_bounce[j], search.c_pitch[i])


def test_the_grid_is_not_refined_the_points_it_shares_with_a_finer_grid_are_the_same(search):
    finer = rs.modal_gain_search(COACH, TRACK, BOUNCE, PITCH, n_bounce=7, n_pitch=3, transition=ENTRY)
    shared = finer.c_bounce[::2]                            # 0, 40, 80, 120 kN·s/m: the coarse grid's gains
    np.testing.assert_array_equal(shared, search.c_bounce)
    np.testing.assert_array_equal(finer.acc[:, ::2], search.acc)
    np.testing.assert_array_equal(finer.feasible[:, ::2], search.feasible)
    # the chosen gains are grid points, and a finer grid can only do as well or better
    assert search.best_c_bounce in search.c_bounce and search.best_c_pitch in search.c_pitch
    assert finer.acc[finer.best] <= search.acc[search.best]


def test_the_search_is_deterministic(search):
    again = rs.modal_gain_search(COACH, TRACK, BOUNCE, PITCH, n_bounce=4, n_pitch=3, transition=ENTRY)
    for name in ("c_bounce", "c_pitch", "acc", "defl", "excursion", "stable", "feasible"):
        np.testing.assert_array_equal(getattr(again, name), getattr(search, name))
    assert (again.best, again.defl_budget, again.travel_budget) == (search.best, search.defl_budget,
                                                                      search.travel_budget)


def test_meets_judges_any_design_by_the_same_budgets(search):
    i, j = search.best
    best = rs.worst_end(COACH, search.controller, TRACK, transition=ENTRY)
    assert search.meets(best) and best.acc == search.acc[i, j]
    paper = rs.worst_end(COACH, rs.Skyhook(30e3, fc=0.1, zeta=0.7), TRACK, transition=ENTRY)
    assert search.meets(paper) == (paper.defl <= search.defl_budget and paper.excursion <= search.travel_budget)
    high = rs.worst_end(COACH, rs.ModalSkyhook(120e3, 8e6), TRACK, transition=ENTRY)
    assert not search.meets(high)
    with pytest.raises(TypeError, match="point"):
        search.meets(paper.ride)


def test_worst_end_is_the_ends_worst_of_the_coachs_ride():
    point = rs.worst_end(COACH, rs.Skyhook(30e3, fc=0.1, zeta=0.7), TRACK, sigmas=2.0, transition=ENTRY)
    ride = rs.ride_quality(COACH, rs.Skyhook(30e3, fc=0.1, zeta=0.7), TRACK)
    assert point.ride == ride
    assert point.acc == max(ride.acc_front, ride.acc_rear) and point.defl == max(ride.defl_front, ride.defl_rear)
    entry = rs.gradient_entry(COACH, rs.Skyhook(30e3, fc=0.1, zeta=0.7), TRACK, transition=ENTRY)
    assert point.excursion == max(np.abs(entry[f"defl_{e}"]).max() + 2.0 * getattr(ride, f"defl_{e}")
                                  for e in ("front", "rear"))


def test_unstable_designs_stay_in_the_map_and_are_never_chosen():
    result = rs.modal_gain_search(COACH, TRACK, (40e3, 1e6), (4e6, 1e8), n_bounce=2, n_pitch=2, transition=ENTRY)
    assert result.stable[0, 0] and not result.stable.all()
    assert np.isnan(result.acc[~result.stable]).all() and not result.feasible[~result.stable].any()
    assert result.best == (0, 0)


def test_a_grid_without_a_design_within_the_budgets_is_refused_naming_what_it_reaches():
    with pytest.raises(ValueError, match=r"no design of the grid .* least excursion"):
        rs.modal_gain_search(COACH, TRACK, (100e3, 120e3), (7e6, 8e6), n_bounce=2, n_pitch=2, transition=ENTRY)
    with pytest.raises(ValueError, match="no design is stable"):
        rs.modal_gain_search(COACH, TRACK, (9e5, 1e6), (9e7, 1e8), n_bounce=2, n_pitch=2, transition=ENTRY,
                             actuator_hz=1.0)


@pytest.mark.parametrize("changes, error, words", [
    ({"c_bounce": (120e3, 0.0)}, ValueError, r"c_bounce = \(120000.0, 0.0\) is out of range; valid: \(low, high\) "
                                             r"with 0 <= low < high \[N\*s/m\]"),
    ({"c_bounce": (-1.0, 10.0)}, ValueError, r"c_bounce = \(-1.0, 10.0\) is out of range; valid: .*0 <= low"),
    ({"c_bounce": (5.0, 5.0)}, ValueError, "c_bounce .* low < high"),
    ({"c_bounce": (0.0, 1e3, 2e3)}, ValueError, "c_bounce .* holds 3 values; valid: \\(low, high\\)"),
    ({"c_bounce": (0.0, math.inf)}, ValueError, r"c_bounce\[1\] = inf is not finite"),
    ({"c_pitch": (0.0, 2e10)}, ValueError, r"c_pitch = 20000000000.0 is out of range; valid range: 0 to 1e\+10 "
                                           r"N\*m\*s/rad"),
    ({"c_bounce": "0-120"}, TypeError, "c_bounce = '0-120' is not a sequence; valid: \\(low, high\\)"),
    ({"c_bounce": 120e3}, TypeError, "c_bounce = 120000.0 is not a sequence"),
    ({"c_pitch": (0.0, "8e6")}, TypeError, r"c_pitch\[1\] = '8e6' is not a real number"),
    ({"n_bounce": 1}, ValueError, "n_bounce = 1 is out of range; valid range: integers >= 2"),
    ({"n_pitch": 0}, ValueError, "n_pitch = 0 is out of range; valid range: integers >= 2"),
    ({"n_pitch": 2.5}, TypeError, "n_pitch = 2.5 is not an integer"),
    ({"n_bounce": True}, TypeError, "n_bounce = True is not an integer"),
    ({"n_bounce": 200, "n_pitch": 51}, ValueError, r"n_bounce = 200 by n_pitch = 51 makes 10200 designs; valid: "
                                                   r"n_bounce \* n_pitch <= 10000"),
    ({"sigmas": -1.0}, ValueError, "sigmas = -1.0 is out of range; valid range: finite and >= 0"),
    ({"fc": 0.0}, ValueError, "fc = 0.0 is out of range; valid range: 0.0001 to 100 Hz"),
    ({"zeta": "0.7"}, TypeError, "zeta = '0.7' is not a real number; valid: 0.05 to 10"),
    ({"transition": 20.0}, TypeError, "transition = 20.0 is a float; valid: a GradientTransition"),
    ({"params": rs.MK3}, TypeError, "params = .* is a VehicleParams; valid: a CoachParams"),
    ({"track": None}, TypeError, "track = None is a NoneType; valid: a RandomTrack"),
])
def test_bad_input_is_refused_naming_the_parameter_and_its_valid_range(changes, error, words):
    arguments = {"params": COACH, "track": TRACK, "c_bounce": BOUNCE, "c_pitch": PITCH, "n_bounce": 2, "n_pitch": 2,
                 "transition": ENTRY} | changes
    with pytest.raises(error, match=words):
        rs.modal_gain_search(**arguments)


def test_worst_end_refuses_a_negative_sigmas():
    with pytest.raises(ValueError, match="sigmas"):
        rs.worst_end(COACH, None, TRACK, sigmas=-0.5)


def test_a_hand_made_result_must_be_consistent(search):
    fields = {name: getattr(search, name) for name in search.__dataclass_fields__}
    with pytest.raises(ValueError, match=r"acc has shape \(2, 4\)"):
        rs.ModalGainSearch(**(fields | {"acc": search.acc[:2]}))
    infeasible = tuple(int(k) for k in np.argwhere(~search.feasible)[0])
    with pytest.raises(ValueError, match="best = .* is not a feasible point"):
        rs.ModalGainSearch(**(fields | {"best": infeasible}))
