"""The derivation against an independent hand derivation, physics checks, and the generated module."""

import dataclasses
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from railsusp_nb import MK3, ROLES, VehicleParams, quarter_car
from railsusp_nb.core.vehicle import RANGES
from railsusp_nb.symbolic import derive, errata
from railsusp_nb.symbolic.network import COACH, Body, Damper, Mirror, Network, Node, Output, Spring, Track


def hand_derived(p: VehicleParams):
    """Newton's law written out by hand (independently of railsusp_nb.derive), states
    [z_v, zd_v, z_mp, z_b, zd_b, z_t]. Mid-point balance: k_sz(z_v-z_mp) + k_rz(z_b-z_mp) + c_rz(zd_b-zd_mp) = 0."""
    A = np.zeros((6, 6))
    A[0, 1] = 1.0
    A[1, [0, 2, 3]] = [-(p.k_az + p.k_sz) / p.m_b, p.k_sz / p.m_b, p.k_az / p.m_b]
    A[2, [0, 2, 3, 4]] = [p.k_sz / p.c_rz, -(p.k_sz + p.k_rz) / p.c_rz, p.k_rz / p.c_rz, 1.0]
    A[3, 4] = 1.0
    A[4, [0, 2, 3, 4, 5]] = [(p.k_az + p.k_sz) / p.m_t, -p.k_sz / p.m_t, -(p.k_az + p.k_pz) / p.m_t,
                             -p.c_pz / p.m_t, p.k_pz / p.m_t]
    B = np.array([[0, 1 / p.m_b, 0, 0, -1 / p.m_t, 0]]).T
    G = np.array([[0, 0, 0, 0, p.c_pz / p.m_t, 1]]).T
    C = np.zeros((10, 6))
    C[0, 0] = C[1, 1] = C[3, 4] = C[4, 3] = 1.0
    C[2] = A[1]
    C[6, [0, 3]] = [1.0, -1.0]
    C[7] = A[4]
    C[8, [3, 5]] = [1.0, -1.0]
    C[9, [0, 5]] = [1.0, -1.0]
    D = np.array([[0, 0, 1 / p.m_b, 0, 0, 1, 0, -1 / p.m_t, 0, 0]]).T
    H = np.zeros((10, 1))
    H[7, 0] = p.c_pz / p.m_t
    return A, B, G, C, D, H


positive = st.floats(min_value=1e-2, max_value=1e2)


@st.composite
def vehicle_params(draw):
    """MK3 with every parameter scaled by a random factor in [0.01, 100] (and k_az possibly 0), each kept within
    its physical range (params.RANGES: a 100-fold body mass would be 3800 t)."""
    scale = {name: draw(positive) for name in MK3.as_dict()}
    changes = {name: value * scale[name] for name, value in MK3.as_dict().items() if name != "k_az"}
    changes["k_az"] = draw(st.sampled_from([0.0, 1.0])) * 2e5 * scale["k_az"]
    return MK3.replace(**{name: min(max(value, RANGES[name][0]), RANGES[name][1]) for name, value in changes.items()})


def _assert_matches_hand(p):
    model = quarter_car(p)
    for name, expected in zip("ABGCDH", hand_derived(p)):
        got = getattr(model, name)
        assert got.shape == expected.shape and got.dtype == np.float64, name
        # 1e-12 relative to the largest entry: both sides are a few floating-point operations per entry
        np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max(), err_msg=name)


def test_mk3_matches_hand_derivation():
    _assert_matches_hand(MK3)
    _assert_matches_hand(MK3.replace(k_az=3e5, c_rz=8e4, m_t=3000.0))


@settings(max_examples=60, deadline=None)
@given(vehicle_params())
def test_random_parameters_match_hand_derivation_and_are_stable(p):
    _assert_matches_hand(p)
    eigenvalues = np.linalg.eigvals(quarter_car(p).A)
    scale = np.abs(eigenvalues).max()
    zero = np.abs(eigenvalues) < 1e-9 * scale
    # exactly one rigid-body eigenvalue (the track random walk); every other mode decays
    assert zero.sum() == 1
    assert np.all(eigenvalues[~zero].real < 0)
    # the derivation's rigid lift is an equilibrium for every vehicle (1e-12 of the largest entry: each row sums
    # a few terms that cancel)
    model = quarter_car(p)
    np.testing.assert_allclose(model.A @ model.lift, 0.0, atol=1e-12 * np.abs(model.A).max())


def test_rigid_translation_is_an_equilibrium():
    """Static check: everything lifted by the same height and at rest gives zero forces, so A x = 0."""
    model = quarter_car(MK3)
    rigid = np.array([1.0 if s in ("z_v", "z_mp", "z_b", "z_t") else 0.0 for s in model.states])
    np.testing.assert_allclose(model.A @ rigid, 0.0, atol=1e-9)
    np.testing.assert_array_equal(model.lift, rigid)          # the lift the derivation emits is that translation


def test_the_derivation_says_what_each_state_is():
    model = quarter_car(MK3)
    assert model.roles == ("displacement", "velocity", "node", "displacement", "velocity", "track")
    assert set(model.roles) <= set(ROLES)
    assert model.owners == ("z_v", "z_v", "z_mp", "z_b", "z_b", "z_t")
    assert dict(model.tracks) == {"zd_t": "z_t"}
    # the track state integrates its disturbance and nothing else
    t = model.state_index("z_t")
    assert model.A[t].tolist() == [0.0] * 6 and model.G[t].tolist() == [1.0] and model.B[t].tolist() == [0.0]
    assert model.label("z_v") == "vehicle body" and model.label("nope") == "nope"


def test_labels_are_display_only():
    """Nothing reads meaning from labels: blank them and every number and name stays."""
    import dataclasses

    from railsusp_nb import RandomTrack, modes, stationary_rms

    model = quarter_car(MK3)
    blank = dataclasses.replace(model, labels={})
    track = RandomTrack(2.5e-7, 31.0)
    assert stationary_rms(blank, track) == stationary_rms(model, track)
    assert [(m.owner, m.kind, m.eigenvalue) for m in modes(blank)] == [(m.owner, m.kind, m.eigenvalue)
                                                                      for m in modes(model)]
    assert [m.label for m in modes(blank)] == ["z_t", "z_v", "z_mp", "z_b"]


def test_names_and_orders():
    model = quarter_car(MK3)
    assert model.states == ("z_v", "zd_v", "z_mp", "z_b", "zd_b", "z_t")
    assert model.outputs == ("z_v", "zd_v", "zdd_v", "zd_b", "z_b", "f_act", "defl", "zdd_b", "defl_p", "z_vt")
    assert model.inputs == ("f_act",) and model.disturbances == ("zd_t",)
    assert model.params is MK3
    with pytest.raises(ValueError, match="zddd_b"):
        model.output_index("zddd_b")
    with pytest.raises(TypeError, match="params = .* valid: a VehicleParams"):
        quarter_car({"m_b": 1.0})


def test_generated_module_is_up_to_date():
    assert derive.GENERATED_PATH.read_text() == derive.generate_source(), (
        "railsusp_nb/core/_generated.py drifted from the derivation: run `python -m railsusp_nb.symbolic.derive`")


def test_runtime_imports_no_sympy():
    code = ("import sys, railsusp_nb as rs; rs.quarter_car(rs.MK3); rs.modes(rs.quarter_car(rs.MK3));"
            "print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_network_is_data_a_new_body_is_only_new_elements():
    """A two-mass automotive quarter car (sprung m_s, unsprung m_u, tyre k_t) through the same law."""
    net = Network(
        coordinates=(Body("z_s", "m_s"), Body("z_u", "m_u"), Track("z_r")),
        elements=(Spring("k_s", "z_s", "z_u"), Damper("c_s", "z_s", "z_u"), Spring("k_t", "z_u", "z_r")),
        outputs=(Output("zdd_s", "zdd_s"),),
    )
    model = derive.state_space(net)
    m_s, m_u, k_s, c_s, k_t = (model.symbol(n) for n in ("m_s", "m_u", "k_s", "c_s", "k_t"))
    expected = sp.Matrix([[0, 1, 0, 0, 0],
                          [-k_s / m_s, -c_s / m_s, k_s / m_s, c_s / m_s, 0],
                          [0, 0, 0, 1, 0],
                          [k_s / m_u, c_s / m_u, -(k_s + k_t) / m_u, -c_s / m_u, k_t / m_u],
                          [0, 0, 0, 0, 0]])
    assert sp.simplify(model.A - expected) == sp.zeros(5, 5)
    assert model.G.T == sp.Matrix([[0, 0, 0, 0, 1]])
    assert sp.simplify(model.C - expected[1, :]) == sp.zeros(1, 5)


def test_pitch_attachment_points_are_linear_expressions():
    """A pitching beam on two springs: generalised force on theta is the moment (lever arm l)."""
    net = Network(
        coordinates=(Body("z_c", "m"), Body("theta_c", "J"), Track("z_1"), Track("z_2")),
        elements=(Spring("k", "z_c + l*theta_c", "z_1"), Spring("k", "z_c - l*theta_c", "z_2")),
        outputs=(Output("thetadd_c", "thetadd_c"),),
    )
    model = derive.state_space(net)
    J, k, l = (model.symbol(n) for n in ("J", "k", "l"))
    row = model.states.index("thetad_c")
    assert sp.simplify(model.A[row, model.states.index("theta_c")] + 2 * k * l**2 / J) == 0


def test_massless_node_without_damper_is_refused():
    net = Network(coordinates=(Body("z_a", "m"), Node("z_n"), Track("z_g")),
                  elements=(Spring("k_1", "z_a", "z_n"), Spring("k_2", "z_n", "z_g")), outputs=())
    with pytest.raises(ValueError, match="damper"):
        derive.state_space(net)


def test_output_outside_the_state_is_refused():
    net = Network(coordinates=(Body("z_a", "m"), Track("z_g")), elements=(Spring("k", "z_a", "z_g"),),
                  outputs=(Output("jerk", "zddd_a"),))
    with pytest.raises(ValueError, match="zddd_a"):
        derive.state_space(net)


def test_every_erratum_is_confirmed_and_eqs_2_3_agree():
    found = errata.errata()
    assert len(found) == 5
    printed = errata.printed_equations()
    for e in found:
        assert e.confirmed, e.label
        assert e.printed == printed[e.equation], e.label
    # five checks of four printed equations: eq. (1) fails two (chapter 01 counts both from here)
    assert [e.equation for e in found] == ["eq. (1)", "eq. (1)", "eq. (9)", "eq. (10)", "skyhook law (§3)"]
    # the printed eq. (1) fails the static check by exactly (3 k_rz - k_sz) z_0 / c_rz
    s = derive.symbols(derive.QUARTER_CAR)
    assert sp.simplify(found[0].printed_residual - errata.z_0 * (3 * s["k_rz"] - s["k_sz"]) / s["c_rz"]) == 0
    assert all(r == 0 for r in errata.agreeing_equations().values())


def test_printed_roughness_exponent_is_unphysical():
    """A_r = 2.5e7 would mean tens of km of r.m.s. track displacement; 2.5e-7 gives millimetres."""
    printed = float(errata.track_rms_displacement(sp.Float(2.5e7)))
    meant = float(errata.track_rms_displacement(sp.Float(2.5e-7)))
    assert printed > 1e4 and 1e-3 < meant < 1e-2
    assert meant == pytest.approx(np.sqrt(2.5e-7 * (1 / 0.01 - 1 / 1.0)), rel=1e-12)


def test_a_long_equation_set_on_lines_is_the_same_equation():
    """The aligned lines of the side view's pitch equation, their layout removed, are its one-line LaTeX."""
    pitch = derive.equations_of_motion(COACH)[1]
    lines = derive.latex(pitch, terms_per_line=2)
    assert lines.startswith(r"\begin{aligned}") and lines.count(r"\\") == 2      # six terms, three lines

    def bare(text: str) -> str:
        for markup in (r"\begin{aligned}", r"\end{aligned}", r"\\", r"\quad", "&"):
            text = text.replace(markup, "")
        return "".join(text.split())

    assert bare(lines) == bare(derive.latex(pitch))
    assert derive.latex(pitch, terms_per_line=6) == derive.latex(pitch)             # short enough: one line
    with pytest.raises(ValueError, match="terms_per_line"):
        derive.latex(pitch, terms_per_line=0)


def test_display_names_of_the_coach_coordinates():
    assert derive.latex(sp.Symbol("thdd_c")) == r"\ddot{\theta}_{c}"
    assert derive.latex(sp.Symbol("f_act_front")) == r"f_{act,front}"
    assert derive.latex(sp.Symbol("zd_v")) == r"\dot{z}_{v}"


def test_the_side_view_mirror_is_proven_and_carried_to_every_signal():
    model = derive.state_space(COACH)
    assert set(model.mirror) == set(model.states) | set(model.inputs) | set(model.disturbances) | set(model.outputs)
    assert model.mirror["th_c"] == ("th_c", -1) and model.mirror["thd_b1"] == ("thd_b2", -1)
    assert model.mirror["zdd_front"] == ("zdd_rear", 1) and model.mirror["defl_p1"] == ("defl_p4", 1)
    assert model.mirror["f_act_front"] == ("f_act_rear", 1) and model.mirror["zd_t2"] == ("zd_t3", 1)
    assert derive.state_space(derive.QUARTER_CAR).mirror == {}


def _beam(rear_spring: str = "k") -> Network:
    """A rigid beam bouncing and pitching on a spring at each end over two rails: symmetric front to rear unless
    the rear spring has a parameter of its own."""
    return Network(
        coordinates=(Body("z_c", "m"), Body("th_c", "J"), Track("z_t1"), Track("z_t2")),
        elements=(Spring("k", "z_c + l*th_c", "z_t1"), Spring(rear_spring, "z_c - l*th_c", "z_t2"),
                  Damper("c", "z_c + l*th_c", "z_t1"), Damper("c", "z_c - l*th_c", "z_t2")),
        outputs=(Output("zdd_front", "zdd_c + l*thdd_c"), Output("zdd_rear", "zdd_c - l*thdd_c")),
        mirror=(Mirror("z_c", "z_c"), Mirror("th_c", "th_c", -1), Mirror("z_t1", "z_t2")))


def test_a_mirror_is_carried_to_the_outputs_and_one_the_equations_do_not_obey_is_refused():
    assert derive.state_space(_beam()).mirror["zdd_front"] == ("zdd_rear", 1)
    with pytest.raises(ValueError, match="not a symmetry"):
        derive.state_space(_beam(rear_spring="k_rear"))
    with pytest.raises(ValueError, match="every coordinate"):
        derive.state_space(dataclasses.replace(_beam(), mirror=_beam().mirror[:-1]))
