import numpy as np
import pytest
from scipy import signal

from railsusp_nb import MK3, RandomTrack, Skyhook, close_loop, quarter_car, simulate, step_velocity, time_grid
from railsusp_nb.core.systems import discretise, max_time_step

PLANT = quarter_car(MK3)
SYSTEMS = {
    "passive": PLANT,
    "ideal skyhook": close_loop(PLANT, Skyhook(40e3, fc=None)),
    "practical skyhook": close_loop(PLANT, Skyhook(40e3, fc=0.1, zeta=0.7)),
    # c_sky = 0 leaves the filter uncoupled with a double pole (zeta = 1): a Jordan block, which no eigenvector
    # basis holds
    "repeated pole": close_loop(PLANT, Skyhook(0.0, fc=0.5, zeta=1.0)),
}


def _lsim(system, t, u):
    _, y, _ = signal.lsim(signal.StateSpace(system.A, system.G, system.C, system.H), u, t, interp=False)
    return y


@pytest.mark.parametrize("name", SYSTEMS)
def test_simulate_equals_lsim_zero_order_hold(name):
    system = SYSTEMS[name]
    t = time_grid(30.0, 1e-3)
    u = RandomTrack().sample_velocity(t, seed=11) + step_velocity(t)
    ours, reference = simulate(system, t, u), _lsim(system, t, u)
    for k, output in enumerate(system.outputs):
        peak = np.abs(reference[:, k]).max()
        # the same exact ZOH recursion by two routes: 1e-9 of the peak is far above round-off (~1e-12)
        np.testing.assert_allclose(ours[output], reference[:, k], rtol=0, atol=1e-9 * peak, err_msg=output)


def test_step_response_follows_the_track():
    """After the pulse the track is 6 cm higher; body and bogie must settle there with zero deflection. The body
    mode decays as exp(-0.28 t): after 58 s below 1e-7 of its start, so 1e-6 m is a safe tolerance."""
    t = time_grid(60.0, 1e-3)
    r = simulate(PLANT, t, step_velocity(t, height=0.2, duration=0.3, start=1.0))
    assert r["z_v"][-1] == pytest.approx(0.06, abs=1e-6) and r["z_b"][-1] == pytest.approx(0.06, abs=1e-6)
    assert abs(r["defl"][-1]) < 1e-6 and abs(r["zdd_v"][-1]) < 1e-6
    assert set(r.y) == set(PLANT.outputs) and np.array_equal(r.t, t)


def test_simulate_refuses_bad_grids_and_inputs():
    t = time_grid(1.0, 1e-3)
    with pytest.raises(ValueError, match="uniform"):
        simulate(PLANT, np.r_[t[:10], t[11:]], np.zeros(t.size - 1))
    coarse = time_grid(10.0, 0.05)
    with pytest.raises(ValueError, match=r"dt = 0.05 s is too coarse.*dt <= "):
        simulate(PLANT, coarse, np.zeros(coarse.size))
    with pytest.raises(ValueError, match="shape"):
        simulate(PLANT, t, np.zeros(5))
    with pytest.raises(ValueError, match="finite"):
        simulate(PLANT, t, np.full(t.size, np.nan))


def test_max_time_step_is_a_tenth_of_the_fastest_period():
    fastest = np.abs(np.linalg.eigvals(PLANT.A)).max()
    assert max_time_step(PLANT) == pytest.approx(0.2 * np.pi / fastest)


@pytest.mark.parametrize("args, name", [
    (("system", time_grid(1.0, 1e-3), np.zeros(1001)), "system"),
    ((None, time_grid(1.0, 1e-3), np.zeros(1001)), "system"),
    ((MK3, time_grid(1.0, 1e-3), np.zeros(1001)), "system"), ((PLANT, "t", np.zeros(1001)), "t"),
    ((PLANT, time_grid(1.0, 1e-3), "zd_t"), "zd_t"),
])
def test_simulate_refuses_the_wrong_kind_of_object(args, name):
    """simulate given the wrong kind of object is a TypeError naming the parameter."""
    with pytest.raises(TypeError, match=name):
        simulate(*args)


@pytest.mark.parametrize("t, zd_t, name", [
    (np.ones((2, 2)), np.zeros((2, 2)), "t"), (np.array([0.0]), np.zeros(1), "t"),
    (np.array([0.0, np.inf]), np.zeros(2), "t"), (time_grid(1.0, 1e-3)[::-1], np.zeros(1001), "uniform, increasing"),
    (time_grid(1.0, 1e-3), np.full(1001, np.inf), "zd_t"), (time_grid(1.0, 1e-3), 0.1, "zd_t"),
])
def test_simulate_refuses_bad_arrays(t, zd_t, name):
    with pytest.raises(ValueError, match=name):
        simulate(PLANT, t, zd_t)


def test_simulate_refuses_a_system_without_one_track_velocity():
    from railsusp_nb import Skyhook

    with pytest.raises(ValueError, match="one disturbance"):
        simulate(Skyhook(30e3).realisation(), time_grid(1.0, 1e-3), np.zeros(1001))


def test_response_names_what_it_holds():
    """Response["foo"] is a ValueError naming the valid outputs, not a bare KeyError."""
    t = time_grid(1.0, 1e-3)
    r = simulate(PLANT, t, np.zeros(t.size))
    for bad in ("foo", 5, ["zdd_v"]):
        with pytest.raises(ValueError, match=r"output = .* is not in this response; valid: \('z_v'"):
            r[bad]
    assert "zdd_v" in r and "foo" not in r
    np.testing.assert_array_equal(r["zdd_v"], r.y["zdd_v"])


def test_simulate_is_linear_in_the_input():
    t = time_grid(20.0, 1e-3)
    one = simulate(PLANT, t, step_velocity(t, height=0.2))
    two = simulate(PLANT, t, zd_t=step_velocity(t, height=0.4))
    for name in ("z_v", "zdd_v", "defl"):
        np.testing.assert_allclose(two[name], 2 * one[name], rtol=0, atol=1e-12 * np.abs(two[name]).max())


def _extended_precision(system, t, zd_t):
    """``C x[k] + H ζ[k]`` by the zero-order-hold recursion x[k+1] = Φ x[k] + Γ ζ[k] in long double (80-bit on x86: 3 more
    digits than the simulation), with the same Φ and Γ: the reference for the rounding of the filter paths."""
    phi, gamma = (m.astype(np.longdouble) for m in discretise(system, float(t[1] - t[0])))
    x = np.zeros(phi.shape[0], dtype=np.longdouble)
    C, H = system.C.astype(np.longdouble), system.H[:, 0].astype(np.longdouble)
    y = np.empty((C.shape[0], t.size))
    for k, z in enumerate(zd_t):
        y[:, k] = (C @ x + H * np.longdouble(z)).astype(float)
        x = phi @ x + gamma[:, 0] * np.longdouble(z)
    return y


EXACTNESS = {
    "passive": PLANT,
    "practical skyhook 0.1 Hz": close_loop(PLANT, Skyhook(30e3, fc=0.1)),
    "practical skyhook 0.01 Hz": close_loop(PLANT, Skyhook(30e3, fc=0.01)),
    "skyhook with a 5 Hz actuator": close_loop(PLANT, Skyhook(30e3, fc=0.1, actuator_hz=5.0)),
    "repeated pole": SYSTEMS["repeated pole"],
}


@pytest.mark.parametrize("dt", [2e-5, 1e-4, 1e-3, "coarse"])
@pytest.mark.parametrize("name", EXACTNESS)
def test_simulate_is_exact_to_1e_10_of_the_peak(name, dt):
    """From 20 µs (slow modes close to z = 1, where a recursion's rounding has the longest memory) to the coarse-grid
    limit, every output stays within 1e-10 of its peak of the same recursion run in extended precision. 2 s of
    seeded track (1e5 samples at 20 µs: the extended-precision loop is slow) are enough: the rounding of a pole
    shows within the first periods of the fastest modes and grows with time, so a late-peaking error would show."""
    system = EXACTNESS[name]
    step = max_time_step(system) * (1 - 1e-9) if dt == "coarse" else dt
    n = int(round(2.0 / step)) if dt != 2e-5 else 50_000
    t = step * np.arange(n + 1)
    zd_t = RandomTrack(2.5e-7, 31.0).sample_velocity(t, seed=11)
    got = np.vstack([simulate(system, t, zd_t)[name_] for name_ in system.outputs])
    want = _extended_precision(system, t, zd_t)
    peak = np.maximum(np.abs(want).max(axis=1), 1e-300)
    assert (np.abs(got - want).max(axis=1) / peak).max() <= 1e-10
