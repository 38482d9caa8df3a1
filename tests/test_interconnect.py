"""The one interconnection helper (railsusp_nb.core.systems.joining): series and feedback against block matrices
written out by hand, the algebraic loop with feedthrough on both sides, shared disturbances and merged track states,
outputs of one name in two blocks, renaming, new outputs, and every refusal."""

import numpy as np
import pytest

from railsusp_nb import MK3, LinearModel, Skyhook, close_loop, feedback, interconnect, quarter_car, series
from railsusp_nb.core.systems import rename, with_outputs

RNG = np.random.default_rng(20240610)


def _block(name: str, inputs: tuple, outputs: tuple, disturbances: tuple = (), n: int = 2, role: str = "filter",
           feedthrough: bool = True, **matrices) -> LinearModel:
    """A random block with ``n`` states ``<name>_1 …``, owned by ``name``."""
    m, p, q = len(inputs), len(disturbances), len(outputs)
    shapes = {"A": (n, n), "B": (n, m), "G": (n, p), "C": (q, n), "D": (q, m), "H": (q, p)}
    arrays = {k: RNG.normal(size=s) for k, s in shapes.items()}
    arrays["A"] -= 3.0 * np.eye(n)                       # comfortably stable
    if not feedthrough:
        arrays["D"] = np.zeros(shapes["D"])
    arrays.update(matrices)
    return LinearModel(**arrays, states=tuple(f"{name}_{k}" for k in range(1, n + 1)), inputs=inputs,
                       disturbances=disturbances, outputs=outputs, roles=(role,) * n, owners=(name,) * n,
                       lift=np.zeros(n), labels={name: f"block {name}"})


# --- series -----------------------------------------------------------------------------------------------------

def test_series_is_the_cascade_written_out_by_hand():
    """x1' = A1 x1 + B1 u + G1 w, y = C1 x1 + D1 u + H1 w; x2' = A2 x2 + B2 y, z = C2 x2 + D2 y."""
    first = _block("f", inputs=("u",), outputs=("y",), disturbances=("w",))
    second = _block("s", inputs=("y",), outputs=("z",))
    cascade = series(first, second)
    A1, B1, G1, C1, D1, H1 = (getattr(first, k) for k in "ABGCDH")
    A2, B2, C2, D2 = second.A, second.B, second.C, second.D
    np.testing.assert_allclose(cascade.A, np.block([[A1, np.zeros((2, 2))], [B2 @ C1, A2]]), rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(cascade.B, np.vstack([B1, B2 @ D1]), rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(cascade.G, np.vstack([G1, B2 @ H1]), rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(cascade.C, np.block([[C1, np.zeros((1, 2))], [D2 @ C1, C2]]), rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(cascade.D, np.vstack([D1, D2 @ D1]), rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(cascade.H, np.vstack([H1, D2 @ H1]), rtol=1e-14, atol=1e-15)
    assert cascade.inputs == ("u",) and cascade.disturbances == ("w",) and cascade.outputs == ("y", "z")
    assert cascade.states == first.states + second.states
    assert cascade.owners == ("f", "f", "s", "s") and cascade.labels == {"f": "block f", "s": "block s"}


def test_series_of_a_weighting_filter_leaves_the_plant_s_outputs_alone():
    from railsusp_nb import weighted_system

    plant = quarter_car(MK3)
    weighted = weighted_system(plant, "Wb")
    n = len(plant.states)
    np.testing.assert_array_equal(weighted.A[:n, :n], plant.A)
    np.testing.assert_array_equal(weighted.A[:n, n:], 0.0)          # the filter does not feed back
    np.testing.assert_array_equal(weighted.C[: len(plant.outputs), :n], plant.C)
    assert weighted.roles[n:] == ("filter",) * 8 and weighted.lift[n:].tolist() == [0.0] * 8


# --- feedback and the algebraic loop ------------------------------------------------------------------------------

def _closed_by_hand(plant: LinearModel, controller: LinearModel):
    """u = Ck xk + Dk y, y = Cp xp + Dp u + Hp w, solved for u: (I − Dk Dp) u = Dk Cp xp + Ck xk + Dk Hp w."""
    Ap, Bp, Gp, Cp, Dp, Hp = (getattr(plant, k) for k in "ABGCDH")
    Ak, Bk, Ck, Dk = controller.A, controller.B, controller.C, controller.D
    M = np.linalg.inv(np.eye(Dk.shape[0]) - Dk @ Dp)
    u_x = np.hstack([M @ Dk @ Cp, M @ Ck])               # u = u_x x + u_w w
    u_w = M @ Dk @ Hp
    y_x = np.hstack([Cp, np.zeros((Cp.shape[0], Ak.shape[0]))]) + Dp @ u_x
    y_w = Hp + Dp @ u_w
    A = np.block([[Ap, np.zeros((Ap.shape[0], Ak.shape[0]))], [np.zeros((Ak.shape[0], Ap.shape[0])), Ak]])
    A = A + np.vstack([Bp @ u_x, Bk @ y_x])
    G = np.vstack([Gp + Bp @ u_w, Bk @ y_w])
    return A, G, np.vstack([y_x, u_x]), np.vstack([y_w, u_w])


def test_feedback_with_feedthrough_on_both_sides_is_the_algebraic_loop_solved_by_hand():
    plant = _block("p", inputs=("u",), outputs=("y",), disturbances=("w",), n=3)
    controller = _block("k", inputs=("y",), outputs=("u",), n=2, role="controller",
                        D=np.array([[0.7]]))
    plant = LinearModel(**{**_fields(plant), "D": np.array([[0.4]])})     # Dk Dp = 0.28: a genuine loop
    closed = feedback(plant, controller)
    A, G, C, H = _closed_by_hand(plant, controller)
    np.testing.assert_allclose(closed.A, A, rtol=1e-13, atol=1e-14)
    np.testing.assert_allclose(closed.G, G, rtol=1e-13, atol=1e-14)
    assert closed.outputs == ("y", "u") and closed.inputs == () and closed.B.shape == (5, 0)
    np.testing.assert_allclose(closed.C, C, rtol=1e-13, atol=1e-14)
    np.testing.assert_allclose(closed.H, H, rtol=1e-13, atol=1e-14)
    assert closed.roles == ("filter",) * 3 + ("controller",) * 2


def test_feedback_with_several_signals_and_an_external_input():
    """Two measured signals, two driven inputs, one plant input left open (an external force)."""
    plant = _block("p", inputs=("u1", "u2", "f"), outputs=("y1", "y2"), disturbances=("w",), n=3)
    controller = _block("k", inputs=("y1", "y2"), outputs=("u1", "u2"), n=2, role="controller")
    closed = interconnect(plant, controller)
    assert closed.inputs == ("f",)
    # by hand: reorder the plant's inputs as [u1 u2 | f]
    Bp, Dp = plant.B[:, :2], plant.D[:, :2]
    reduced = LinearModel(**{**_fields(plant), "B": Bp, "D": Dp, "inputs": ("u1", "u2")})
    A, G, C, H = _closed_by_hand(reduced, controller)
    np.testing.assert_allclose(closed.A, A, rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(closed.G, G, rtol=1e-12, atol=1e-13)
    # the open input enters through the loop: u = M (Dk (Cp x + Dp_f f) + Ck xk), so B' = [Bp_f + Bp_u M Dk Dp_f; ...]
    Dk, Bk = controller.D, controller.B
    M = np.linalg.inv(np.eye(2) - Dk @ Dp)
    u_f = M @ Dk @ plant.D[:, 2:]
    y_f = plant.D[:, 2:] + Dp @ u_f
    np.testing.assert_allclose(closed.B, np.vstack([plant.B[:, 2:] + Bp @ u_f, Bk @ y_f]), rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(closed.D, np.vstack([y_f, u_f]), rtol=1e-12, atol=1e-13)


def test_a_loop_without_a_solution_is_refused():
    plant = LinearModel(**{**_fields(_block("p", ("u",), ("y",), ("w",))), "D": np.array([[2.0]])})
    controller = _block("k", ("y",), ("u",), role="controller", D=np.array([[0.5]]))     # Dk Dp = 1
    with pytest.raises(ValueError, match="algebraic loop"):
        feedback(plant, controller)


def test_a_loop_of_high_gain_through_a_strictly_proper_path_is_solved():
    """Dk Dp = 0 but Dk large: I − S D = [[1, c], [0, 1]] (the ideal skyhook) has a solution for every c."""
    plant = quarter_car(MK3)
    for c in (1e3, 1e6, 1e8):
        closed = close_loop(plant, Skyhook(c, fc=None))
        expected = plant.A.copy()
        expected[1, 1] -= c / MK3.m_b
        expected[4, 1] += c / MK3.m_t
        np.testing.assert_allclose(closed.A, expected, rtol=1e-14, atol=1e-12 * c / MK3.m_t)


def test_the_skyhook_loop_equals_the_corrected_eqs_9_10_through_its_outputs():
    """The plant's own f_act output (D = 1: the force it is given) and the controller's f_act (the law) are one
    output after the connection: −c ż_v."""
    plant, c = quarter_car(MK3), 45e3
    closed = close_loop(plant, Skyhook(c, fc=None))
    assert closed.outputs.count("f_act") == 1 and closed.outputs == plant.outputs
    np.testing.assert_allclose(closed.C[closed.output_index("f_act")], -c * np.eye(6)[1])


# --- disturbances and track states ----------------------------------------------------------------------------

def _integrator(name: str = "z_t", disturbance: str = "zd_t") -> dict:
    return dict(A=np.zeros((1, 1)), G=np.ones((1, 1)), lift=np.ones(1), states=(name,), roles=("track",),
                owners=(name,), tracks={disturbance: name}, disturbances=(disturbance,))


def test_blocks_share_a_disturbance_and_merge_a_track_state_of_one_name():
    plant = quarter_car(MK3)
    # a second block that integrates the same track velocity in a state of the same name, and feeds a filter
    other = LinearModel(A=np.array([[0.0, 0.0], [1.0, -2.0]]), B=np.zeros((2, 0)), G=np.array([[1.0], [0.5]]),
                        C=np.array([[0.0, 1.0]]), D=np.zeros((1, 0)), H=np.zeros((1, 1)), states=("z_t", "e_1"),
                        inputs=(), disturbances=("zd_t",), outputs=("e",), roles=("track", "filter"),
                        owners=("z_t", "e"), lift=np.array([1.0, 0.0]), tracks={"zd_t": "z_t"})
    both = interconnect(plant, other)
    assert both.states == plant.states + ("e_1",) and both.disturbances == ("zd_t",)
    assert dict(both.tracks) == {"zd_t": "z_t"} and both.G.shape == (7, 1)
    t = both.state_index("z_t")
    np.testing.assert_array_equal(both.A[6], [0, 0, 0, 0, 0, 1.0, -2.0])      # e_1 sees the one shared z_t
    np.testing.assert_array_equal(both.G[:, 0], np.r_[plant.G[:, 0], 0.5])
    assert both.G[t, 0] == 1.0 and both.lift.tolist() == plant.lift.tolist() + [0.0]


def test_a_shared_track_state_must_be_the_same_integrator():
    plant = quarter_car(MK3)
    bad = LinearModel(**_integrator(), B=np.zeros((1, 0)), C=np.zeros((0, 1)), D=np.zeros((0, 0)), H=np.zeros((0, 1)),
                      inputs=(), outputs=())
    bad = LinearModel(**{**_fields(bad), "G": np.array([[2.0]])})            # integrates twice the velocity
    with pytest.raises(ValueError, match="track state 'z_t' differs"):
        interconnect(plant, bad)


def test_one_disturbance_in_two_track_states_of_different_names_is_refused():
    plant = quarter_car(MK3)
    other = LinearModel(**_integrator("z_t2"), B=np.zeros((1, 0)), C=np.zeros((0, 1)), D=np.zeros((0, 0)),
                        H=np.zeros((0, 1)), inputs=(), outputs=())
    with pytest.raises(ValueError, match="integrated by states 'z_t' and 'z_t2'"):
        interconnect(plant, other)


def test_separate_disturbances_stay_separate():
    a = _block("a", (), ("ya",), ("w1",), feedthrough=False)
    b = _block("b", (), ("yb",), ("w2",), feedthrough=False)
    both = interconnect(a, b)
    assert both.disturbances == ("w1", "w2")
    np.testing.assert_array_equal(both.G, np.block([[a.G, np.zeros((2, 1))], [np.zeros((2, 1)), b.G]]))


# --- outputs of one name ----------------------------------------------------------------------------------------

def test_outputs_of_one_name_that_disagree_are_refused():
    a = _block("a", (), ("y",), ("w",))
    b = _block("b", (), ("y",), ("w",))
    with pytest.raises(ValueError, match="output 'y'"):
        interconnect(a, b)


def test_outputs_of_one_name_that_agree_are_kept_once():
    """y_twice is y passed through one static block (echo) and through two (echo, then twice): one output."""
    a = _block("a", ("u",), ("y", "u_copy"), ("w",), feedthrough=False)
    echo = LinearModel(A=np.zeros((0, 0)), B=np.zeros((0, 1)), G=np.zeros((0, 0)), C=np.zeros((2, 0)),
                       D=np.array([[1.0], [1.0]]), H=np.zeros((2, 0)), states=(), inputs=("y",), disturbances=(),
                       outputs=("y_again", "y_twice"), roles=(), owners=(), lift=np.zeros(0))
    twice = LinearModel(A=np.zeros((0, 0)), B=np.zeros((0, 1)), G=np.zeros((0, 0)), C=np.zeros((1, 0)),
                        D=np.array([[1.0]]), H=np.zeros((1, 0)), states=(), inputs=("y_again",), disturbances=(),
                        outputs=("y_twice",), roles=(), owners=(), lift=np.zeros(0))
    joined = interconnect(a, echo, twice)
    assert joined.outputs.count("y_twice") == 1
    row = joined.output_index("y_twice")
    np.testing.assert_allclose(joined.C[row], np.r_[a.C[0]], rtol=1e-15)
    np.testing.assert_allclose(joined.H[row], a.H[0], rtol=1e-15)
    assert joined.inputs == ("u",)


# --- refusals -----------------------------------------------------------------------------------------------------

def test_interconnect_refusals():
    plant = quarter_car(MK3)
    with pytest.raises(ValueError, match="systems is empty"):
        interconnect()
    with pytest.raises(TypeError, match=r"systems\[1\]"):
        interconnect(plant, "controller")
    with pytest.raises(TypeError, match=r"systems\[0\]"):
        interconnect([plant])
    with pytest.raises(ValueError, match=r"systems\[0\] and systems\[1\] both have the state 'z_v'"):
        interconnect(plant, plant)
    a = _block("a", ("u",), ("ya",))
    b = _block("b", ("u",), ("yb",))
    with pytest.raises(ValueError, match=r"systems\[0\] and systems\[1\] both have the input 'u'"):
        interconnect(a, b)
    c = _block("c", ("y",), ("yc",))
    d1, d2 = _block("d1", (), ("y",)), _block("d2", (), ("y",))
    with pytest.raises(ValueError, match="'y' could be driven by 2 blocks"):
        interconnect(c, d1, d2)
    other = quarter_car(MK3.replace(c_rz=6e4))
    renamed = rename(other, states={s: s + "_2" for s in other.states if s != "z_t"},
                     outputs={y: y + "_2" for y in other.outputs}, inputs={"f_act": "f_2"})
    with pytest.raises(ValueError, match="different vehicle parameters"):
        interconnect(plant, renamed)


def test_a_block_is_never_connected_to_its_own_output():
    loop = _block("s", ("y",), ("y",), feedthrough=False)
    alone = interconnect(loop)
    assert alone.inputs == ("y",)
    np.testing.assert_array_equal(alone.A, loop.A)


def test_series_and_feedback_check_the_shape_the_caller_meant():
    plant, law = quarter_car(MK3), Skyhook(30e3).realisation()
    with pytest.raises(ValueError, match="feedback loop"):
        series(plant, law)
    with pytest.raises(ValueError, match="nothing to connect"):
        series(_block("a", (), ("ya",)), _block("b", ("u",), ("yb",)))
    with pytest.raises(ValueError, match="does not drive the system's input"):
        feedback(plant, _block("k", ("zd_v",), ("g",), role="controller"))
    with pytest.raises(ValueError, match="measures \\['nope'\\]"):
        feedback(plant, _block("k", ("nope",), ("f_act",), role="controller"))
    for call, name in ((lambda: series("a", law), "first"), (lambda: series(plant, None), "second"),
                       (lambda: feedback(MK3, law), "system"), (lambda: feedback(plant, Skyhook(3e4)), "controller")):
        with pytest.raises(TypeError, match=name):
            call()


# --- rename and with_outputs ------------------------------------------------------------------------------------

def test_rename_changes_names_only():
    plant = quarter_car(MK3)
    renamed = rename(plant, states={"z_v": "body"}, outputs={"defl": "d"}, inputs={"f_act": "u"},
                     owners={"z_v": "carbody"})
    for k in "ABGCDH":
        np.testing.assert_array_equal(getattr(renamed, k), getattr(plant, k))
    assert renamed.states[0] == "body" and renamed.output_index("d") == plant.output_index("defl")
    assert renamed.inputs == ("u",) and renamed.owners[:2] == ("carbody", "carbody")
    assert renamed.label("carbody") == "vehicle body" and renamed.roles == plant.roles
    track = rename(plant, states={"z_t": "rail"})
    assert dict(track.tracks) == {"zd_t": "rail"}
    with pytest.raises(ValueError, match="states has no 'nope'"):
        rename(plant, states={"nope": "x"})
    with pytest.raises(ValueError, match="holds a name twice"):
        rename(plant, states={"z_v": "z_b"})
    with pytest.raises(TypeError, match="system"):
        rename("plant", states={})


def test_with_outputs_adds_linear_combinations_of_outputs():
    plant = quarter_car(MK3)
    more = with_outputs(plant, {"gap": {"z_v": 1.0, "z_b": -1.0}, "twice_acc": {"zdd_v": 2.0}})
    assert more.outputs == plant.outputs + ("gap", "twice_acc")
    np.testing.assert_array_equal(more.C[more.output_index("gap")], plant.C[plant.output_index("defl")])
    np.testing.assert_array_equal(more.D[-1], 2.0 * plant.D[plant.output_index("zdd_v")])
    with pytest.raises(ValueError, match="output 'defl' exists already"):
        with_outputs(plant, {"defl": {"z_v": 1.0}})
    with pytest.raises(ValueError, match="output = 'nope'"):
        with_outputs(plant, {"x": {"nope": 1.0}})
    with pytest.raises(ValueError, match="combinations\\['x'\\]\\['z_v'\\]"):
        with_outputs(plant, {"x": {"z_v": np.nan}})
    with pytest.raises(TypeError, match="combinations\\['x'\\]\\['z_v'\\]"):
        with_outputs(plant, {"x": {"z_v": "1"}})


@pytest.mark.parametrize("combinations", [[("x", {"z_v": 1.0})], {"x": ["z_v"]}, {"x": 1.0}])
def test_with_outputs_refuses_what_is_not_a_mapping_of_mappings(combinations):
    with pytest.raises(TypeError, match="combinations"):
        with_outputs(quarter_car(MK3), combinations)


def _fields(model: LinearModel) -> dict:
    import dataclasses

    return {f.name: getattr(model, f.name) for f in dataclasses.fields(model)}
