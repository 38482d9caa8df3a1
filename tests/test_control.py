import math

import numpy as np
import pytest
from scipy import signal

from railsusp_nb import (MK3, NotStableError, RandomTrack, Skyhook, close_loop, quarter_car, ride_quality,
                         stability_limit, stationary_rms, sweep, track_relative)
from railsusp_nb.core.design import ride

TRACK = RandomTrack(2.5e-7, 31.0)
PLANT = quarter_car(MK3)


@pytest.mark.parametrize("kwargs, name, valid", [
    ({"c_sky": -1.0}, "c_sky", "0 to 1e+08"), ({"c_sky": math.nan}, "c_sky", "0 to 1e+08"),
    ({"c_sky": 2e8}, "c_sky", "0 to 1e+08"), ({"c_sky": 1e4, "fc": 0.0}, "fc", "0.0001 to 100"),
    ({"c_sky": 1e4, "fc": -0.1}, "fc", "0.0001 to 100"), ({"c_sky": 1e4, "fc": math.inf}, "fc", "0.0001 to 100"),
    ({"c_sky": 1e4, "fc": 200.0}, "fc", "0.0001 to 100"), ({"c_sky": 1e4, "zeta": 0.0}, "zeta", "0.05 to 10"),
    ({"c_sky": 1e4, "zeta": 0.04}, "zeta", "0.05 to 10"), ({"c_sky": 1e4, "zeta": 11.0}, "zeta", "0.05 to 10"),
    ({"c_sky": 1e4, "zeta": math.nan}, "zeta", "0.05 to 10"),
    ({"c_sky": 1e4, "actuator_hz": 0.005}, "actuator_hz", "0.01 to 10000"),
    ({"c_sky": 1e4, "actuator_hz": 2e4}, "actuator_hz", "0.01 to 10000"),
])
def test_skyhook_refuses_bad_parameters(kwargs, name, valid):
    with pytest.raises(ValueError, match=name) as info:
        Skyhook(**kwargs)
    assert valid in str(info.value)


@pytest.mark.parametrize("kwargs, name", [
    ({"c_sky": "30e3"}, "c_sky"), ({"c_sky": None}, "c_sky"), ({"c_sky": True}, "c_sky"),
    ({"c_sky": 1e4, "fc": "0.1"}, "fc"), ({"c_sky": 1e4, "zeta": None}, "zeta"),
    ({"c_sky": 1e4, "actuator_hz": "5"}, "actuator_hz"),
])
def test_skyhook_refuses_the_wrong_type(kwargs, name):
    with pytest.raises(TypeError, match=name):
        Skyhook(**kwargs)


def test_skyhook_range_ends_are_valid():
    for kwargs in ({"c_sky": 0.0, "fc": 1e-4, "zeta": 0.05, "actuator_hz": 0.01},
                   {"c_sky": 1e8, "fc": 100.0, "zeta": 10.0, "actuator_hz": 1e4}):
        sky = Skyhook(**kwargs)
        assert (sky.c_sky, sky.fc, sky.zeta, sky.actuator_hz) == tuple(kwargs.values())


def _controller_response(sky, f):
    k = sky.realisation()
    s = 2j * np.pi * f
    return np.array([(k.C @ np.linalg.solve(x * np.eye(k.A.shape[0]) - k.A, k.B) + k.D)[0, 0] for x in s])


def test_practical_law_is_integrator_times_second_order_high_pass():
    f = np.logspace(-3, 2, 40)
    sky = Skyhook(30e3, fc=0.1, zeta=0.7)
    w = 2 * np.pi * 0.1
    s = 2j * np.pi * f
    expected = -30e3 * s / (s**2 + 2 * 0.7 * w * s + w**2)
    np.testing.assert_allclose(_controller_response(sky, f), expected, rtol=1e-12)


def test_butterworth_case_matches_scipy_butter():
    f = np.logspace(-3, 2, 40)
    w = 2 * np.pi * 0.2
    b, a = signal.butter(2, w, btype="high", analog=True)
    _, hp = signal.freqs(b, a, worN=2 * np.pi * f)
    expected = -1.0 * hp / (2j * np.pi * f)   # c_sky = 1: -(1/s) HP(s)
    np.testing.assert_allclose(_controller_response(Skyhook(1.0, fc=0.2, zeta=1 / math.sqrt(2)), f), expected,
                               rtol=1e-10)


def test_ideal_closed_loop_is_the_corrected_eqs_9_10():
    """Eq. (9)-(10) with k_mp -> z_mp: the skyhook adds -c_sky/m_b to the body and +c_sky/m_t to the bogie."""
    plant, c = quarter_car(MK3), 45e3
    closed = close_loop(plant, Skyhook(c, fc=None))
    expected = plant.A.copy()
    expected[1, 1] -= c / MK3.m_b
    expected[4, 1] += c / MK3.m_t
    np.testing.assert_allclose(closed.A, expected, rtol=1e-14, atol=1e-12)
    f_row = closed.C[closed.outputs.index("f_act")]
    np.testing.assert_allclose(f_row, -c * np.eye(6)[1])


def test_zero_gain_equals_passive():
    passive = ride_quality(MK3, None, TRACK)
    for sky in (Skyhook(0.0, fc=None), Skyhook(0.0, fc=0.1, zeta=0.7)):
        rq = ride_quality(MK3, sky, TRACK)
        # the loop is open: identical up to the round-off of a different-size Lyapunov solve
        assert rq.acc == pytest.approx(passive.acc, rel=1e-10) and rq.defl == pytest.approx(passive.defl, rel=1e-10)
        assert rq.force == 0.0


def test_ideal_skyhook_is_the_limit_of_vanishing_cut_off():
    """The filter error is first order in fc: each decade of fc must shrink the gap about tenfold."""
    ideal = ride_quality(MK3, Skyhook(30e3, fc=None), TRACK)
    gaps = []
    for fc in (1e-2, 1e-3, 1e-4):
        rq = ride_quality(MK3, Skyhook(30e3, fc=fc, zeta=0.7), TRACK)
        gaps.append(max(abs(rq.acc / ideal.acc - 1), abs(rq.defl / ideal.defl - 1), abs(rq.force / ideal.force - 1)))
    assert gaps[2] < 1e-3
    assert gaps[1] < 0.2 * gaps[0] and gaps[2] < 0.2 * gaps[1]


def test_closed_loop_keeps_the_model_interface():
    closed = close_loop(quarter_car(MK3), Skyhook(30e3))
    assert closed.states[-2:] == ("xi_1", "xi_2") and closed.inputs == ()
    assert closed.outputs[-1] == "zd_v_est" and "f_act" in closed.outputs
    assert closed.A.shape == (8, 8) and closed.G.shape == (8, 1)
    # what each state is travels through the loop: the filter's states are the controller's, the lift is the plant's
    assert closed.roles == PLANT.roles + ("controller", "controller")
    assert closed.owners[-2:] == ("skyhook", "skyhook") and closed.tracks == {"zd_t": "z_t"}
    np.testing.assert_array_equal(closed.lift, np.r_[PLANT.lift, 0.0, 0.0])
    np.testing.assert_allclose(closed.A @ closed.lift, 0.0, atol=1e-9)    # lifting with the rail: an equilibrium
    with pytest.raises(TypeError, match="controller"):
        close_loop(quarter_car(MK3), 30e3)
    with pytest.raises(TypeError, match="system"):
        close_loop(MK3, Skyhook(30e3))


@pytest.mark.parametrize("fc", [None, 0.1])
def test_a_controller_block_is_named_after_the_signals_it_connects(fc):
    block = Skyhook(30e3, fc=fc).realisation()
    assert block.inputs == (("zd_v",) if fc is None else ("zdd_v",))
    assert block.outputs[0] == "f_act" and block.disturbances == () and block.params is None
    assert set(block.roles) <= {"controller"}
    lagged = Skyhook(30e3, fc=fc, actuator_hz=2.0).realisation()
    assert lagged.roles[-1] == "actuator" and "f_act" in lagged.outputs and lagged.inputs == block.inputs


# --- the fast path of ride_quality: affine in the gain --------------------------------------------------------------

DESIGNS = [(c, fc, zeta, fa) for c in (0.0, 1e3, 30e3, 45e3, 120e3) for fc in (None, 0.02, 0.1, 0.3)
           for zeta in (0.7, 1.0) for fa in (None, 0.5, 4.0, 100.0)]


@pytest.mark.parametrize("fc, zeta, fa", sorted({d[1:] for d in DESIGNS}, key=str))
def test_ride_quality_fast_path_equals_close_loop_and_stationary_rms(fc, zeta, fa):
    """ride_quality for a Skyhook without weighting solves A0 + c dA (two loops built once) instead of closing the
    loop; it must be the same Lyapunov problem.

    The matrices: dA = A1 − A0 holds the round-off of the loops at c = 0 and 1 (eps of each entry), which A0 + c dA
    multiplies by c on the entries the gain touches; each entry of close_loop is a sum of at most n (states) products.

    The r.m.s., to first order (σ² = c P cᵀ, P and Q the controllability and observability Gramians in the balanced
    coordinates the solver uses): a backward error E of A moves σ² by 2 tr(P Q E), so a solve good to n eps of |A|
    gives σ to ½ κ n eps, κ = 2 ‖PQ‖_* ‖A‖/σ² ≤ 4.3e4 here (the 100 Hz actuator beside the body mode; the
    eigenvalue ratio max|λ|/min|Re λ|, ≤ 7.1e3, understates it for these non-normal loops); A0 + c dA's own
    perturbation adds ≤ 5.1e-11 (at 120 kN·s/m), and evaluating c P cᵀ as pᵀ Y p in the Schur basis (p = cZ,
    Y = Zᵀ P Z) costs ½ (2n+1) u F, F = |p|ᵀ|Y||p| / pᵀYp ≤ 4.4e3 the cancellation of its terms (u = eps/2).
    Over these designs the sum of both solves' bounds is at most 7.6e-11."""
    design = ride.skyhook_design(MK3, fc, zeta, fa)
    eps = np.finfo(float).eps
    spread = (np.abs(design.A0) + np.abs(design.A0 + design.dA))[design.dA != 0].max(initial=0.0)
    for c in (0.0, 1e3, 30e3, 45e3, 120e3):
        sky = Skyhook(c, fc, zeta, fa)
        closed = close_loop(PLANT, sky)
        rel = track_relative(closed)
        A = design.A0 + c * design.dA
        n = A.shape[0]
        np.testing.assert_allclose(A, rel.A, rtol=0, atol=n * eps * (np.abs(rel.A).max() + c * spread))
        rq = ride_quality(MK3, sky, TRACK)
        exact = stationary_rms(closed, TRACK, ("zdd_v", "defl", "f_act"))
        assert rq.acc == pytest.approx(exact["zdd_v"], rel=8e-11)
        assert rq.defl == pytest.approx(exact["defl"], rel=8e-11)
        assert rq.force == pytest.approx(exact["f_act"], rel=8e-11, abs=1e-300)


def test_ride_quality_fast_path_refuses_an_unstable_design_like_close_loop():
    sky = Skyhook(300e3, fc=1.0)
    with pytest.raises(NotStableError, match="not asymptotically stable"):
        close_loop(PLANT, sky)
    with pytest.raises(NotStableError, match="not asymptotically stable"):
        ride_quality(MK3, sky, TRACK)


@pytest.mark.parametrize("c_sky, rtol", [(1e6, 9e-14), (2e6, 2e-13), (1e7, 4e-10), (1e8, 8e-7)])
def test_a_high_ideal_gain_closes_the_loop_as_the_fast_path_does(c_sky, rtol):
    """The ideal law at a valid gain of 1 MN·s/m and more: ride_quality's fast path (and sweep) give a number; the
    general path must give the same one. The loop I − S·D = [[1, c], [0, 1]] is solvable for every c (the plant's
    ż_v has no feedthrough from f_act) although its condition number is c². At such gains the Lyapunov problem is
    stiff (c/m_t = 4e4 1/s beside the 0.1 Hz body; max|λ|/min|Re λ| = 1.4e2, 2.6e2, 7.4e3, 7.5e5). Both paths
    solve the same 5-state loop; each σ is good to ½ κ n eps + ½ (2n+1) u F (the bound of the test above): κ =
    2 ‖PQ‖_* ‖A‖/σ² = 69, 1.3e2, 3.7e2, 1.7e4 and F = |p|ᵀ|Y||p| / pᵀYp = 4, 7.8, 3.2e5, 6.0e8
    (the body acceleration c P cᵀ in the Schur basis is a small difference of large terms once the skyhook holds
    the body). Twice that per gain: 8.2e-14, 1.6e-13, 3.9e-10, 7.3e-7 — the tolerances."""
    sky = Skyhook(c_sky, fc=None)
    closed = close_loop(PLANT, sky)
    rq = ride_quality(MK3, sky, TRACK)
    assert rq.acc == pytest.approx(stationary_rms(closed, TRACK, "zdd_v")["zdd_v"], rel=rtol)


# --- one stability rule ----------------------------------------------------------------------------------------------

def test_stability_limit_of_the_practical_law_is_the_eigenvalue_crossing():
    limit = stability_limit(MK3, lambda c: Skyhook(c, fc=0.1, zeta=0.7), rtol=1e-9)
    design = ride.skyhook_design(MK3, 0.1, 0.7, None)

    def growth(c):
        return np.linalg.eigvals(design.A0 + c * design.dA).real.max()

    assert growth(limit * (1 - 1e-6)) < 0 < growth(limit * (1 + 1e-6))
    assert 700e3 < limit < 900e3         # about 803 kN·s/m (notebook 06)


def test_close_loop_sweep_and_ride_quality_share_one_stability_rule():
    """A marginal design is stable in a sweep exactly when close_loop accepts it: one stability rule."""
    limit = stability_limit(MK3, lambda c: Skyhook(c, fc=0.1, zeta=0.7), rtol=1e-12)
    gains = limit * np.array([1 - 1e-3, 1 - 1e-6, 1 + 1e-6, 1 + 1e-3])
    result = sweep(MK3, TRACK, c_sky=gains, fc=[0.1])
    for c, swept in zip(gains, result.stable):
        try:
            close_loop(PLANT, Skyhook(float(c), 0.1, 0.7))
            accepted = True
        except NotStableError:
            accepted = False
        try:
            ride_quality(MK3, Skyhook(float(c), 0.1, 0.7), TRACK)
            fast = True
        except NotStableError:
            fast = False
        assert swept == accepted == fast == (c < limit), c


def test_stability_limit_reports_a_stable_law_as_infinite():
    assert stability_limit(MK3, lambda c: Skyhook(c, fc=None), upper=1e6) == math.inf


@pytest.mark.parametrize("kwargs, error, name", [
    ({"rtol": 0.5}, ValueError, "rtol"), ({"rtol": 0.0}, ValueError, "rtol"), ({"upper": -1.0}, ValueError, "upper"),
    ({"upper": math.inf}, ValueError, "upper"), ({"rtol": "1e-6"}, TypeError, "rtol"),
    ({"upper": None}, TypeError, "upper"),
])
def test_stability_limit_refuses_bad_settings(kwargs, error, name):
    with pytest.raises(error, match=name):
        stability_limit(MK3, lambda c: Skyhook(c), **kwargs)


def test_stability_limit_refuses_what_is_not_a_family_of_controllers():
    with pytest.raises(TypeError, match="params"):
        stability_limit("MK3", lambda c: Skyhook(c))
    with pytest.raises(TypeError, match="controller_of_gain"):
        stability_limit(MK3, Skyhook(30e3))
    with pytest.raises(TypeError, match="controller"):
        stability_limit(MK3, lambda c: c)                 # returns a number, not a controller
