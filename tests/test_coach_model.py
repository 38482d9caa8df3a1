"""The whole coach in side view: its network through the same derivation as the quarter car, its parameter sets,
and the wheelset positions the model carries."""

import dataclasses
import math

import numpy as np
import pytest

import railsusp_nb as rs
from railsusp_nb.core.systems import interconnect, rename, with_outputs
from railsusp_nb.core.vehicle import COACH_RANGES, coach_from_quarter_car
from railsusp_nb.symbolic import derive
from railsusp_nb.symbolic.network import COACH, COACH_SIMPLE

COACHES = [rs.MK3_COACH, rs.MANCHESTER_BENCHMARK]


@pytest.mark.parametrize("network", [COACH, COACH_SIMPLE], ids=["air spring", "simple"])
def test_the_derivation_lifts_every_vertical_coordinate_and_no_rotation(network):
    """The rigid lift on a raised rail: bounce coordinates and mid-points 1, pitch angles 0, velocities 0."""
    lift = dict(zip(derive.state_space(network).states, derive.rigid_lift(network)))
    for state, value in lift.items():
        vertical = state.startswith(("z_c", "z_m", "z_b", "z_t"))
        assert value == (1.0 if vertical else 0.0), state


@pytest.mark.parametrize("params", COACHES, ids=["MK3_COACH", "MANCHESTER_BENCHMARK"])
def test_side_view_model_carries_roles_tracks_and_wheelset_positions(params):
    model = rs.coach(params)
    assert model.disturbances == ("zd_t1", "zd_t2", "zd_t3", "zd_t4")
    assert dict(model.tracks) == {f"zd_t{j}": f"z_t{j}" for j in range(1, 5)}
    assert [model.positions[d] for d in model.disturbances] == list(params.wheelset_positions)
    assert model.inputs == ("f_act_front", "f_act_rear")
    # the lift is an equilibrium, and every deflection is zero along it (1e-12: a few terms cancel per row)
    assert np.abs(model.A @ model.lift).max() <= 1e-12 * np.abs(model.A).max()
    for name in ("defl_front", "defl_rear", "defl_p1", "defl_p4", "zdd_c", "th_c"):
        assert abs(model.C[model.output_index(name)] @ model.lift) <= 1e-12
    # one rigid eigenvalue per wheelset; the vehicle on fixed rails decays
    rails = [model.state_index(s) for s in model.tracks.values()]
    vehicle = np.setdiff1d(np.arange(len(model.states)), rails)
    assert np.sum(np.abs(np.linalg.eigvals(model.A)) < 1e-9) == 4
    assert np.linalg.eigvals(model.A[np.ix_(vehicle, vehicle)]).real.max() < 0
    assert model.params is params and rs.coach(params) is model      # cached: immutable


def test_the_side_view_matrices_are_newtons_law_by_hand():
    """Entries written out by hand from the free-body diagrams of the simple-secondary coach (independently of the
    derivation): body bounce and pitch on two secondaries at ±l, bogie pitch on two primaries at ±a, and a front
    rail's push on the front bogie. 1e-12 relative: each entry is a few floating-point operations."""
    p = rs.MANCHESTER_BENCHMARK
    m = rs.coach(p)

    def entry(rate, state):
        return m.A[m.state_index(rate), m.state_index(state)]

    expected = {("zd_c", "z_c"): -2 * p.k_s / p.m_b, ("thd_c", "th_c"): -2 * p.k_s * p.l**2 / p.J_b,
                ("thd_c", "z_b1"): p.k_s * p.l / p.J_b, ("thd_c", "z_b2"): -p.k_s * p.l / p.J_b,
                ("zd_b1", "z_b1"): -(p.k_s + 2 * p.k_pz) / p.m_t, ("zd_b1", "th_c"): p.k_s * p.l / p.m_t,
                ("thd_b1", "th_b1"): -2 * p.k_pz * p.a**2 / p.J_t, ("thd_b1", "thd_b1"): -2 * p.c_pz * p.a**2 / p.J_t,
                ("thd_b1", "z_t1"): p.k_pz * p.a / p.J_t, ("thd_b1", "z_t2"): -p.k_pz * p.a / p.J_t,
                ("zd_b2", "z_t3"): p.k_pz / p.m_t, ("zd_c", "z_t1"): 0.0}
    for (rate, state), value in expected.items():
        assert entry(rate, state) == pytest.approx(value, rel=1e-12, abs=1e-12 * abs(value)), (rate, state)
    G = m.G[m.state_index("thd_b1")]
    assert G.tolist() == pytest.approx([p.c_pz * p.a / p.J_t, -p.c_pz * p.a / p.J_t, 0.0, 0.0], rel=1e-12)
    # the actuators act on the body point above their bogie and against the bogie centre
    B = m.B[[m.state_index("zd_c"), m.state_index("thd_c"), m.state_index("zd_b1")]]
    np.testing.assert_allclose(B, [[1 / p.m_b, 1 / p.m_b], [p.l / p.J_b, -p.l / p.J_b], [-1 / p.m_t, 0.0]],
                               rtol=1e-12)


def test_the_air_spring_coach_is_the_quarter_car_network_at_each_bogie():
    """MK3_COACH's front air spring: the mid-point's rate equals the quarter car's with the body point above the
    bogie in place of the body (per-bogie values are half the totals, which leaves k/c unchanged)."""
    coach, quarter = rs.coach(rs.MK3_COACH), rs.quarter_car(rs.MK3)
    row_c, row_q = coach.A[coach.state_index("z_m1")], quarter.A[quarter.state_index("z_mp")]
    l = rs.MK3_COACH.l
    assert row_c[coach.state_index("z_m1")] == pytest.approx(row_q[quarter.state_index("z_mp")], rel=1e-14)
    assert row_c[coach.state_index("z_c")] == pytest.approx(row_q[quarter.state_index("z_v")], rel=1e-14)
    assert row_c[coach.state_index("th_c")] == pytest.approx(l * row_q[quarter.state_index("z_v")], rel=1e-14)
    assert row_c[coach.state_index("zd_b1")] == 1.0


def test_mk3_coach_reads_table_4_as_whole_vehicle_totals():
    p, q = rs.MK3_COACH, rs.MK3
    assert (p.m_b, 2 * p.m_t, 2 * p.k_sz, 2 * p.k_rz, 2 * p.c_rz, 4 * p.k_pz, 4 * p.c_pz, p.k_az) == (
        q.m_b, q.m_t, q.k_sz, q.k_rz, q.c_rz, q.k_pz, q.c_pz, 0.0)
    assert p.J_b == pytest.approx(38000.0 * 23.0**2 / 12, rel=1e-15)
    assert p.J_t == pytest.approx(1250.0 * 2.6**2 / 12, rel=1e-15)
    assert (p.l, p.a) == (8.0, 1.3) and p.wheelset_positions == (9.3, 6.7, -6.7, -9.3)
    assert p.secondary == "air spring"


def test_manchester_benchmark_is_the_published_side_view():
    """Iwnicki (1998), per-side values doubled (as TTB-2D's TrainProp_Manchester_BenchMark.m does)."""
    p = rs.MANCHESTER_BENCHMARK
    assert p.as_dict() == {"m_b": 32000.0, "J_b": 1.97e6, "m_t": 2615.0, "J_t": 1476.0, "k_pz": 2 * 1.2e6,
                           "c_pz": 2 * 4e3, "l": 9.5, "a": 1.28, "k_s": 2 * 430e3, "c_s": 2 * 20e3}
    assert p.secondary == "simple"


@pytest.mark.parametrize("changes, error, name", [
    ({"m_b": 0.0}, ValueError, "m_b"), ({"J_t": math.nan}, ValueError, "J_t"), ({"a": 9.5}, ValueError, "a = 9.5"),
    ({"l": "8"}, TypeError, "l"), ({"k_s": 1e6}, ValueError, "secondary"), ({"k_sz": None}, ValueError, "secondary"),
    ({"m_x": 1.0}, ValueError, "unknown"), ({"k_az": -1.0}, ValueError, "k_az"),
])
def test_bad_coach_parameters_are_named(changes, error, name):
    with pytest.raises(error, match=name):
        rs.MK3_COACH.replace(**changes)


def test_coach_ranges_share_the_quarter_cars_and_the_builder_checks_its_geometry():
    assert COACH_RANGES["m_b"] == rs.core.vehicle.params.RANGES["m_b"]
    with pytest.raises(TypeError, match="params"):
        coach_from_quarter_car(rs.MK3_COACH, 8.0, 1.3, 23.0)
    with pytest.raises(ValueError, match="body_length"):
        coach_from_quarter_car(rs.MK3, 8.0, 1.3, 10.0)
    with pytest.raises(TypeError, match="params = .* valid: a CoachParams"):
        rs.coach(rs.MK3)


def test_positions_are_validated_and_carried_through_every_interconnection():
    model = rs.coach(rs.MK3_COACH)
    with pytest.raises(ValueError, match="positions"):
        dataclasses.replace(model, positions={"zd_t1": 9.3})
    with pytest.raises(ValueError, match="positions"):
        dataclasses.replace(model, positions={**model.positions, "zd_t1": math.inf})
    with pytest.raises(TypeError, match="positions"):
        dataclasses.replace(model, positions=[9.3, 6.7, -6.7, -9.3])
    closed = rs.close_loop(model, rs.Skyhook(30e3, actuator_hz=5.0))
    weighted = rs.weighted_system(closed, "Wb", "zdd_front")
    for system in (closed, weighted, rename(closed, outputs={"zdd_c": "acc"}),
                   with_outputs(closed, {"pitch_ends": {"zdd_front": 1.0, "zdd_rear": -1.0}})):
        assert dict(system.positions) == dict(model.positions)
    other = dataclasses.replace(rs.coach(rs.MANCHESTER_BENCHMARK), positions=dict(model.positions))
    shifted = rename(dataclasses.replace(other, positions={**model.positions, "zd_t1": 0.0}),
                     states={s: f"{s}_other" for s in other.states if not s.startswith("z_t")},
                     outputs={o: f"{o}_other" for o in other.outputs}, inputs={i: f"{i}_other" for i in other.inputs})
    with pytest.raises(ValueError, match="enters at x"):
        interconnect(model, shifted)
