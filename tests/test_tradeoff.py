"""The trade-off helpers: Pareto front, the best-gain rules, joining sweeps; and the sweep they read, checked
point by point against the independent single-design computation."""

import math

import numpy as np
import pytest

import railsusp_nb as rs
from railsusp_nb.core.design import tradeoff as to

TRACK = rs.RandomTrack(2.5e-7, 31.0)
GAINS = np.linspace(0.0, 300e3, 13)                 # 0, 25, ..., 300 kN·s/m
CUTOFFS = [0.02, 0.1, 0.5, 1.0]                      # 0.5 Hz is unstable at high gains: NaN rows to ignore


@pytest.fixture(scope="module")
def result():
    r = rs.sweep(rs.MK3, TRACK, c_sky=GAINS, fc=CUTOFFS)
    # preconditions of the tests below: both stable and unstable rows present
    assert r.stable.any() and (~r.stable).any()
    return r


@pytest.fixture(scope="module")
def ideal():
    return rs.sweep(rs.MK3, TRACK, c_sky=GAINS, fc=None)


def _dominates(a, b):
    """a dominates b (minimise both): no worse in both, better in one."""
    return a[0] <= b[0] and a[1] <= b[1] and (a[0] < b[0] or a[1] < b[1])


# --- pareto_front ----------------------------------------------------------------------------------------------

def test_pareto_front_of_a_hand_made_set():
    #             0    1    2    3    4    5    6     7
    acc = np.array([5.0, 4.0, 3.0, 4.0, 1.0, 2.0, np.nan, 3.0])
    defl = np.array([1.0, 2.0, 3.0, 3.0, 5.0, 6.0, 0.0, 3.0])
    # 3 is dominated by 2 (same defl, more acc), 5 by 4, 6 is NaN, 7 equals 2 (the lower index is kept)
    assert to.pareto_front(acc, defl).tolist() == [0, 1, 2, 4]


def test_pareto_front_keeps_a_single_point_and_returns_empty_for_all_nan():
    assert to.pareto_front([1.0], [2.0]).tolist() == [0]
    assert to.pareto_front([np.nan, 1.0], [1.0, np.nan]).size == 0


@pytest.mark.parametrize("seed", range(5))
def test_pareto_front_brute_force_on_random_sets_with_ties(seed):
    rng = np.random.default_rng(seed)
    # small integers make exact ties in one or both objectives common
    acc = rng.integers(0, 12, 200).astype(float)
    defl = rng.integers(0, 12, 200).astype(float)
    acc[rng.integers(0, 200, 10)] = np.nan
    front = to.pareto_front(acc, defl)
    points = [(a, d) for a, d in zip(acc, defl)]
    valid = [i for i in range(200) if not (math.isnan(acc[i]) or math.isnan(defl[i]))]
    on = set(front.tolist())
    # sorted by deflection (strictly: equal-defl points cannot both be on the front)
    assert np.all(np.diff(defl[front]) > 0)
    # no front point is dominated by any point; all front points are distinct
    assert not any(_dominates(points[j], points[i]) for i in on for j in valid)
    assert len({points[i] for i in on}) == len(on)
    # every other valid point is dominated by, or equal to, a front point
    for i in set(valid) - on:
        assert any(_dominates(points[j], points[i]) or points[j] == points[i] for j in on)
    # NaN rows never appear
    assert on <= set(valid)


@pytest.mark.parametrize("acc, defl, name", [
    ([1.0, 2.0], [1.0], "same length"), ([[1.0]], [[1.0]], "acc"), ([1.0, math.inf], [1.0, 2.0], "acc"),
    ([1.0, 2.0], [-math.inf, 2.0], "defl"),
])
def test_pareto_front_refuses_bad_arrays(acc, defl, name):
    with pytest.raises(ValueError, match=name):
        to.pareto_front(acc, defl)


@pytest.mark.parametrize("acc, defl, name", [("abc", [1.0], "acc"), ([object()], [1.0], "acc"),
                                             ([1.0], None, "defl")])
def test_pareto_front_refuses_what_is_not_numbers_naming_it(acc, defl, name):
    with pytest.raises(TypeError, match=name):
        to.pareto_front(acc, defl)


def test_pareto_front_of_nothing_is_empty():
    assert to.pareto_front([], []).size == 0


# --- the sweep the criteria read -------------------------------------------------------------------------------

@pytest.mark.parametrize("c_sky, fc", [(25e3, 0.02), (150e3, 0.1), (75e3, 1.0), (300e3, None), (0.0, 0.5)])
def test_sweep_agrees_with_point_by_point_ride_quality(result, ideal, c_sky, fc):
    """Two independent routes (batched Kronecker-form Lyapunov solve vs scipy's solver on one closed loop):
    agreement to 1e-9 relative is far above round-off (~1e-13 for these well-conditioned 7x7 systems) and far
    below any physical difference."""
    r, column = (ideal, 0) if fc is None else (result, CUTOFFS.index(fc))
    row = int(np.flatnonzero(GAINS == c_sky)[0])
    expected = rs.ride_quality(rs.MK3, rs.Skyhook(c_sky, fc, 0.7) if c_sky else None, TRACK)
    assert r.grid("acc")[row, column] == pytest.approx(expected.acc, rel=1e-9)
    assert r.grid("defl")[row, column] == pytest.approx(expected.defl, rel=1e-9)
    assert r.grid("force")[row, column] == pytest.approx(expected.force, rel=1e-9, abs=1e-9)


def test_ideal_law_holds_the_static_gradient_deflection(ideal):
    """On the climb the ideal skyhook pushes −c γV and the air spring carries it: z_v − z_b = −c γV / k_static,
    k_static = k_az + k_sz k_rz / (k_sz + k_rz). Exact algebra, checked to 1e-9 relative."""
    p = rs.MK3
    k_static = p.k_az + p.k_sz * p.k_rz / (p.k_sz + p.k_rz)
    expected = -GAINS * 0.01 * TRACK.speed / k_static
    np.testing.assert_allclose(ideal.gradient_settled, expected, rtol=1e-9, atol=1e-12)


# --- design_point ---------------------------------------------------------------------------------------------

def test_design_point_copies_the_row_and_converts_units(result):
    i = 3 * len(CUTOFFS) + 1                          # c_sky = 75 kN·s/m, fc = 0.1 Hz
    point = to.design_point(result, i)
    assert (point.c_sky, point.fc, point.acc) == (75e3, 0.1, result.acc[i])
    assert point.c_sky_kNs == pytest.approx(75.0) and point.defl_mm == pytest.approx(1e3 * result.defl[i])
    assert point.acc_pct_g == pytest.approx(result.acc_pct_g[i]) and not point.ideal
    assert point.travel(2.0) == pytest.approx(result.gradient_peak[i] + 2.0 * result.defl[i])


@pytest.mark.parametrize("index", [-1, 10**6])
def test_design_point_refuses_bad_indices(result, index):
    with pytest.raises(ValueError, match="index"):
        to.design_point(result, index)


@pytest.mark.parametrize("index", [1.0, True, "0", None])
def test_design_point_refuses_an_index_that_is_not_an_integer(result, index):
    with pytest.raises(TypeError, match="index"):
        to.design_point(result, index)


def test_design_point_refuses_an_unstable_row(result):
    with pytest.raises(ValueError, match="unstable"):
        to.design_point(result, int(np.flatnonzero(~result.stable)[0]))


# --- best_gain -------------------------------------------------------------------------------------------------

LIMITS = [
    {},
    {"max_defl": 9e-3},
    {"max_gradient_peak": 60e-3},
    {"max_defl": 11e-3, "max_gradient_peak": 80e-3, "max_force": 2e3},
    {"max_travel": 71e-3},
    {"max_travel": 90e-3, "sigmas": 2.0, "max_defl": 12e-3},
]


@pytest.mark.parametrize("limits", LIMITS)
def test_best_gain_respects_its_limits_and_equals_brute_force(result, limits):
    best = to.best_gain(result, **limits)
    sigmas = limits.get("sigmas", 3.0)

    def feasible(i):
        return (result.stable[i]
                and result.defl[i] <= limits.get("max_defl", math.inf)
                and result.gradient_peak[i] <= limits.get("max_gradient_peak", math.inf)
                and result.gradient_peak[i] + sigmas * result.defl[i] <= limits.get("max_travel", math.inf)
                and result.force[i] <= limits.get("max_force", math.inf))

    rows = [i for i in range(result.c_sky.size) if feasible(i)]
    brute = min(rows, key=lambda i: (result.acc[i], i))
    assert best.index == brute
    assert feasible(best.index)
    assert best.acc == result.acc[brute] and best.c_sky == result.c_sky[brute]
    assert best.criterion.startswith("least r.m.s. acceleration")


def test_best_gain_without_limits_is_the_least_acceleration_of_the_stable_rows(result):
    best = to.best_gain(result)
    assert best.acc == np.nanmin(result.acc)
    assert best.criterion == "least r.m.s. acceleration"


def test_a_tighter_limit_never_gives_a_better_acceleration(result):
    accs = [to.best_gain(result, max_travel=t).acc for t in (200e-3, 100e-3, 80e-3, 72e-3)]
    assert all(b >= a for a, b in zip(accs, accs[1:]))


def test_best_gain_reports_an_infeasible_set(result):
    with pytest.raises(ValueError, match="max_defl.*least in the sweep"):
        to.best_gain(result, max_defl=1e-3)


@pytest.mark.parametrize("kwargs, name", [
    ({"max_defl": -1e-3}, "max_defl"), ({"max_gradient_peak": 0.0}, "max_gradient_peak"),
    ({"max_travel": math.nan}, "max_travel"), ({"max_travel": 0.07, "sigmas": -1.0}, "sigmas"),
    ({"max_force": math.inf}, "max_force"),
])
def test_best_gain_refuses_bad_limits(result, kwargs, name):
    with pytest.raises(ValueError, match=name):
        to.best_gain(result, **kwargs)


@pytest.mark.parametrize("kwargs, name", [({"max_force": "2e3"}, "max_force"), ({"max_defl": True}, "max_defl"),
                                          ({"sigmas": "3"}, "sigmas")])
def test_best_gain_refuses_limits_of_the_wrong_type(result, kwargs, name):
    with pytest.raises(TypeError, match=name):
        to.best_gain(result, **kwargs)


@pytest.mark.parametrize("call", [lambda: to.best_gain({"acc": [1.0]}), lambda: to.least_cost("sweep"),
                                  lambda: to.design_point(None, 0), lambda: to.join_cutoffs([1.0])])
def test_the_rules_refuse_what_is_not_a_sweep(call):
    with pytest.raises(TypeError, match="SweepResult"):
        call()


# --- least_cost -----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("weights", [{}, {"w_gradient": 0.0}, {"w_acc": 2.0, "w_defl": 0.5, "w_gradient": 1.0},
                                     {"w_acc": 0.0, "w_defl": 0.0}])
def test_least_cost_equals_brute_force(result, weights):
    w = {"w_acc": 1.0, "w_defl": 1.0, "w_gradient": 1.0, **weights}
    p = 0                                             # row 0: c_sky = 0, the passive vehicle
    assert result.c_sky[p] == 0.0

    def cost(i):
        return (w["w_acc"] * result.acc[i] / result.acc[p] + w["w_defl"] * result.defl[i] / result.defl[p]
                + w["w_gradient"] * result.gradient_peak[i] / result.gradient_peak[p])

    rows = [i for i in range(result.c_sky.size) if result.stable[i]]
    brute = min(rows, key=lambda i: (cost(i), i))
    assert to.least_cost(result, **weights).index == brute
    # passive J = sum of the weights, up to round-off of the divisions (1e-12)
    assert cost(p) == pytest.approx(sum(w.values()), rel=1e-12)


def test_least_cost_with_an_outside_reference_equals_the_same_sweep_with_its_passive_row(result):
    r = rs.sweep(rs.MK3, TRACK, c_sky=GAINS[1:], fc=CUTOFFS)     # without c_sky = 0
    reference = to.design_point(result, 0)
    assert to.least_cost(r, reference=reference).c_sky == to.least_cost(result).c_sky
    # same design, same numbers: the sweeps differ only in which rows they hold
    assert to.least_cost(r, reference=reference).acc == pytest.approx(to.least_cost(result).acc, rel=1e-12)


def test_least_cost_refuses_bad_weights_and_a_sweep_without_passive(result):
    r = rs.sweep(rs.MK3, TRACK, c_sky=[10e3, 20e3], fc=[0.1])
    with pytest.raises(ValueError, match="c_sky = 0"):
        to.least_cost(r)
    with pytest.raises(ValueError, match="reference"):
        to.least_cost(r, reference=to.design_point(r, 0))
    with pytest.raises(ValueError, match="all 0"):
        to.least_cost(r, w_acc=0, w_defl=0, w_gradient=0)
    with pytest.raises(ValueError, match="w_defl"):
        to.least_cost(r, w_defl=-1.0)
    with pytest.raises(ValueError, match="w_acc"):
        to.least_cost(r, w_acc=math.inf)
    with pytest.raises(TypeError, match="w_gradient"):
        to.least_cost(r, w_gradient="1")


# --- join_cutoffs ---------------------------------------------------------------------------------------------

def test_join_cutoffs_puts_columns_side_by_side(result, ideal):
    joined = to.join_cutoffs(ideal, result)
    assert joined.shape == (GAINS.size, 1 + len(CUTOFFS))
    assert np.isnan(joined.grid("fc")[:, 0]).all()
    np.testing.assert_array_equal(joined.grid("fc")[0, 1:], CUTOFFS)
    for name in ("c_sky", "acc", "defl", "force", "gradient_peak", "gradient_settled", "stable"):
        np.testing.assert_array_equal(joined.grid(name)[:, :1], ideal.grid(name))
        np.testing.assert_array_equal(joined.grid(name)[:, 1:], result.grid(name))
    # still c-major: the flat rows of a gain are contiguous
    np.testing.assert_array_equal(joined.c_sky, np.repeat(GAINS, 1 + len(CUTOFFS)))


def test_join_cutoffs_refuses_mismatched_sweeps(result):
    other = rs.sweep(rs.MK3, TRACK, c_sky=[0.0, 1e3], fc=[0.1])
    with pytest.raises(ValueError, match="c_sky"):
        to.join_cutoffs(result, other)
    with pytest.raises(ValueError, match="zeta"):
        to.join_cutoffs(result, rs.sweep(rs.MK3, TRACK, c_sky=GAINS, fc=[0.1], zeta=0.5))
    with pytest.raises(ValueError, match="results is empty"):
        to.join_cutoffs()


# --- the notebook's panel, driven directly (ipywidgets would swallow a failing callback) ------------------------

def test_tradeoff_panel_marker_follows_the_sliders(ideal, result):
    from railsusp_nb.present import widgets

    curves = to.join_cutoffs(ideal, result)
    panel = widgets.TradeoffPanel(curves, references={"paper, Table 3": ([24.9, 16.6], [2.211, 1.501])})
    panel.c_sky.value, panel.fc.value = 60.0, 0.05    # each assignment runs the observer, as a slider release does
    assert panel.error is None
    expected = rs.ride_quality(rs.MK3, rs.Skyhook(60e3, 0.05, 0.7), TRACK)
    x, y = panel.marker.get_data()
    assert (x[0], y[0]) == pytest.approx((expected.defl_mm, expected.acc_pct_g), rel=1e-12)
    assert f"{expected.acc_pct_g:.3f}" in panel.readout.value
    assert panel.png()[:8] == b"\x89PNG\r\n\x1a\n"
