"""Covariance analysis against two independent methods: the PSD integral and a long time simulation."""

import dataclasses

import numpy as np
import pytest
from scipy import integrate

from railsusp_nb import (MK3, LinearModel, NotStableError, RandomTrack, Skyhook, close_loop, modes, output_psd,
                         quarter_car, ride_quality, rms_from_psd, rms_from_simulation, simulate, stationary_rms,
                         time_grid, track_relative)

TRACK = RandomTrack(A_r=2.5e-7, speed=31.0)
PLANT = quarter_car(MK3)
SYSTEMS = {
    "passive": PLANT,
    "practical skyhook": close_loop(PLANT, Skyhook(30e3, fc=0.1, zeta=0.7)),
    "ideal skyhook": close_loop(PLANT, Skyhook(30e3, fc=None)),
}
OUTPUTS = ("zdd_v", "defl", "zd_v", "zd_b", "defl_p", "z_vt")


def _psd_integral(system, output):
    """∫_0^∞ S_y(f) df with adaptive quadrature, split at every mode so that no peak is stepped over."""
    breaks = sorted({0.0, *(m.natural_hz for m in modes(system) if m.natural_hz > 0), 50.0})
    g = lambda f: output_psd(system, TRACK, output, np.array([max(f, 1e-12)]))[0]  # noqa: E731
    total = sum(integrate.quad(g, a, b, limit=400, epsabs=0, epsrel=1e-10)[0] for a, b in zip(breaks, breaks[1:]))
    return np.sqrt(total + integrate.quad(g, 50.0, np.inf, limit=400, epsabs=0, epsrel=1e-10)[0])


@pytest.mark.parametrize("name", SYSTEMS)
def test_lyapunov_equals_psd_integral(name):
    system = SYSTEMS[name]
    rms = stationary_rms(system, TRACK, OUTPUTS + (("f_act",) if name != "passive" else ()))
    for output, value in rms.items():
        # quad is converged to 1e-10; 1e-4 leaves room for the quadrature of the tails
        assert value == pytest.approx(_psd_integral(system, output), rel=1e-4), output


@pytest.mark.parametrize("name", ["passive", "practical skyhook"])
def test_lyapunov_equals_long_time_simulation(name):
    """2200 s of seeded track at 1 kHz; the first 200 s (many body time constants of 3.5 s) are discarded.
    The tolerance is 4 standard errors of the simulated r.m.s., estimated from 40 batches of 50 s (each much
    longer than the correlation time, so batches are nearly independent), plus 1e-3 for the zero-order hold:
    held white noise has PSD S sinc²(f dt), within (pi f dt)²/3 < 4e-4 of S below 10 Hz."""
    system = SYSTEMS[name]
    t = time_grid(2200.0, 1e-3)
    r = simulate(system, t, TRACK.sample_velocity(t, seed=2024))
    exact = stationary_rms(system, TRACK, ("zdd_v", "defl"))
    for output in ("zdd_v", "defl"):
        y = r[output][t >= 200.0]
        batches = (y[: y.size // 40 * 40] ** 2).reshape(40, -1).mean(axis=1)
        rms = np.sqrt(batches.mean())
        stderr = batches.std(ddof=1) / np.sqrt(batches.size) / (2 * rms)
        assert abs(rms - exact[output]) <= 4 * stderr + 1e-3 * exact[output], (output, rms, exact[output], stderr)


def test_outputs_without_finite_variance_are_refused_with_the_reason():
    with pytest.raises(ValueError, match="z_v.*random walk"):
        stationary_rms(PLANT, TRACK, ("z_v",))
    with pytest.raises(ValueError, match="zdd_b.*primary damper"):
        stationary_rms(PLANT, TRACK, ("zdd_b",))
    assert set(stationary_rms(PLANT, TRACK)) == {"zd_v", "zdd_v", "zd_b", "f_act", "defl", "defl_p", "z_vt"}
    with pytest.raises(ValueError, match="outputs holds 'nope'"):
        stationary_rms(PLANT, TRACK, ("nope",))


def test_one_output_name_is_one_output_not_its_characters():
    """stationary_rms(system, track, "defl") takes one name (not the characters of the string)."""
    one = stationary_rms(PLANT, TRACK, "defl")
    assert list(one) == ["defl"] and one["defl"] == stationary_rms(PLANT, TRACK, ("defl",))["defl"]
    assert stationary_rms(PLANT, TRACK, ["zdd_v", "defl"]) == stationary_rms(PLANT, TRACK, ("zdd_v", "defl"))


@pytest.mark.parametrize("args, name", [
    (("system", TRACK), "system"), ((None, TRACK), "system"), ((MK3, TRACK), "system"),
    ((PLANT, 2.5e-7), "track"), ((PLANT, "track"), "track"), ((PLANT, TRACK, 5), "outputs"),
    ((PLANT, TRACK, ("defl", 5)), "outputs"), ((PLANT, TRACK, {"defl"}), "outputs"),
])
def test_stationary_rms_refuses_the_wrong_kind_of_object(args, name):
    """stationary_rms given the wrong kind of object is a TypeError naming the parameter."""
    with pytest.raises(TypeError, match=name):
        stationary_rms(*args)


def test_stationary_rms_refuses_an_empty_list_of_outputs():
    with pytest.raises(ValueError, match="outputs is empty"):
        stationary_rms(PLANT, TRACK, ())


@pytest.mark.parametrize("lift, error", [
    ([1.0, 0.0], ValueError), (np.full(6, np.nan), ValueError), ([1.0, 0, 1, 1, 0, 0.5], ValueError),
    (np.ones((6, 1)), ValueError),
    ("abc", TypeError), (object(), TypeError),
])
def test_stationary_rms_refuses_a_bad_lift_naming_it(lift, error):
    with pytest.raises(error, match="lift"):
        stationary_rms(PLANT, TRACK, "defl", lift=lift)


def test_an_explicit_rigid_lift_is_the_default():
    ours = stationary_rms(PLANT, TRACK, lift=PLANT.lift)
    assert ours == stationary_rms(PLANT, TRACK)       # same Lyapunov equation, same e: bit-identical


def _negative_damper(c: float = 2e5) -> LinearModel:
    """A destabilising 'controller' block: f = +c ż_v pumps energy into the body."""
    return LinearModel(A=np.zeros((0, 0)), B=np.zeros((0, 1)), G=np.zeros((0, 0)), C=np.zeros((1, 0)), D=[[c]],
                       H=np.zeros((1, 0)), states=(), inputs=("zd_v",), disturbances=(), outputs=("f_act",),
                       roles=(), owners=(), lift=np.zeros(0))


class _NegativeDamper:
    def realisation(self):
        return _negative_damper()


def test_an_unstable_closed_loop_is_refused():
    with pytest.raises(ValueError, match="not asymptotically stable"):
        close_loop(PLANT, _NegativeDamper())


def test_a_model_tied_to_ground_is_refused():
    tied = dataclasses.replace(PLANT, A=PLANT.A - np.diag([1.0, 0, 0, 0, 0, 0]))
    with pytest.raises(ValueError, match="not an equilibrium"):
        stationary_rms(tied, TRACK)


def test_track_relative_is_memoised_per_system_and_lift():
    closed = close_loop(PLANT, Skyhook(30e3))
    assert track_relative(closed) is track_relative(closed)
    assert track_relative(closed, closed.lift) is track_relative(closed, closed.lift)
    # systems compare by identity: an equal but distinct system has its own entry, with the same numbers
    again = dataclasses.replace(closed)
    assert again != closed and track_relative(again) is not track_relative(closed)
    np.testing.assert_array_equal(track_relative(again).A, track_relative(closed).A)
    rel = track_relative(closed)
    assert "z_t" not in rel.outputs and rel.A.shape == (7, 7) and rel.refused["z_v"].startswith("it follows")


def test_ride_quality_is_the_three_rms_figures_in_display_units():
    rq = ride_quality(MK3, None, TRACK)
    rms = stationary_rms(PLANT, TRACK, ("zdd_v", "defl"))
    assert rq.acc == rms["zdd_v"] and rq.defl == rms["defl"] and rq.force == 0.0
    assert rq.acc_pct_g == pytest.approx(100 * rq.acc / 9.80665, rel=1e-15)
    assert rq.defl_mm == pytest.approx(1e3 * rq.defl) and rq.force_kN == 0.0
    # r.m.s. scale with the square root of the input PSD, i.e. of A_r * V
    faster = ride_quality(MK3, None, RandomTrack(A_r=2.5e-7, speed=4 * 31.0))
    assert faster.acc == pytest.approx(2 * rq.acc, rel=1e-12)
    with pytest.raises(TypeError, match="track"):
        ride_quality(MK3, None, 2.5e-7)


def test_package_crosschecks_agree_with_the_test_s_own_quadrature_and_lyapunov():
    system = SYSTEMS["practical skyhook"]
    exact = stationary_rms(system, TRACK, ("zdd_v", "defl"))
    for output in ("zdd_v", "defl"):
        assert rms_from_psd(system, TRACK, output)[output] == pytest.approx(_psd_integral(system, output), rel=1e-8)
        assert rms_from_psd(system, TRACK, output)[output] == pytest.approx(exact[output], rel=1e-4)
    short = rms_from_simulation(system, TRACK, ("zdd_v",), duration=400.0, discard=50.0, batches=20)
    # same tolerance reasoning as the long-simulation test above
    assert abs(short["zdd_v"].rms - exact["zdd_v"]) <= 4 * short["zdd_v"].stderr + 1e-3 * exact["zdd_v"]
    assert set(rms_from_simulation(system, TRACK, "zdd_v", duration=20.0, discard=5.0, batches=2)) == {"zdd_v"}
    with pytest.raises(ValueError, match="discard"):
        rms_from_simulation(system, TRACK, ("zdd_v",), duration=10.0, discard=20.0)


def test_instability_has_its_own_error_type():
    with pytest.raises(NotStableError):
        close_loop(PLANT, _NegativeDamper())
    assert issubclass(NotStableError, ValueError)


@pytest.mark.parametrize("output", ["z_v", "zdd_b"])
def test_crosschecks_refuse_outputs_without_a_stationary_rms(output):
    """stationary_rms refuses z_v (random walk) and zdd_b (white noise straight through the primary damper); the
    independent estimates must not return a number for them either: quad returns a finite value of a divergent
    integral (with an IntegrationWarning only), and a finite simulation always has an r.m.s."""
    with pytest.raises(ValueError, match=output):
        rms_from_psd(PLANT, TRACK, output)
    with pytest.raises(ValueError, match=output):
        rms_from_simulation(PLANT, TRACK, output, duration=20.0, discard=5.0, batches=2)


def test_crosschecks_refuse_an_unstable_system():
    from railsusp_nb.core.systems import feedback

    unstable = feedback(PLANT, _negative_damper())     # not via close_loop, which would refuse it
    with pytest.raises(NotStableError):
        stationary_rms(unstable, TRACK, "zdd_v")
    with pytest.raises(NotStableError):
        rms_from_psd(unstable, TRACK, "zdd_v")
    with pytest.raises(NotStableError):
        rms_from_simulation(unstable, TRACK, "zdd_v", duration=100.0, discard=1.0, batches=2)


@pytest.mark.parametrize("kwargs, error, name", [
    ({"duration": "x"}, TypeError, "duration"), ({"duration": None}, TypeError, "duration"),
    ({"duration": -1.0}, ValueError, "duration"), ({"dt": 0.0}, ValueError, "dt"), ({"seed": "a"}, TypeError, "seed"),
    ({"batches": 1}, ValueError, "batches"), ({"batches": 2.0}, TypeError, "batches"),
    ({"discard": np.nan}, ValueError, "discard"), ({"duration": 10.0, "discard": 1.0, "dt": 0.3}, ValueError, "dt"),
])
def test_rms_from_simulation_refuses_bad_settings(kwargs, error, name):
    with pytest.raises(error, match=name):
        rms_from_simulation(PLANT, TRACK, "zdd_v", **kwargs)


@pytest.mark.parametrize("args, error, name", [
    (("system", TRACK, "zdd_v"), TypeError, "system"), ((PLANT, "track", "zdd_v"), TypeError, "track"),
    ((PLANT, TRACK, "nope"), ValueError, "output"),
    # track and outputs swapped: refused, naming the misplaced track (as the output it was passed as)
    ((PLANT, "zdd_v", TRACK), (TypeError, ValueError), "RandomTrack"),
])
def test_rms_from_psd_refuses_bad_arguments(args, error, name):
    with pytest.raises(error, match=name):
        rms_from_psd(*args)


# --- the Lyapunov solver's guards: dtrsyl info = 1 and negative variances raise ---------------------------------
#
# Both guards sit behind the stability test (Re λ < −1e-12 max|A|), which keeps every λᵢ + λⱼ at least 2e-12 max|A|
# from 0 — far above dtrsyl's perturbation threshold (eps max|T|) — so no public entry point can reach them with a
# system that passes it. They are tested on the solver itself, core.stationary.lyapunov_variances, with a real Schur
# form built by hand.

def test_lyapunov_solver_refuses_a_perturbed_solve():
    """λ = −1e-17 next to λ = −1: λ + λ is below eps·max|T|, dtrsyl perturbs and says so with info = 1."""
    from railsusp_nb.core.systems import lyapunov_variances

    T = np.array([[-1e-17, 0.0], [0.0, -1.0]])
    with pytest.raises(NotStableError, match="stability limit"):
        lyapunov_variances(T, np.eye(2), np.array([1.0, 1.0]), np.eye(2), 1.0)


def test_lyapunov_solver_refuses_a_clearly_negative_variance_and_keeps_an_exact_zero():
    from railsusp_nb.core.systems import lyapunov_variances

    # an unstable T: the formula gives −W h²/(2λ) < 0, a variance that cannot be
    with pytest.raises(ValueError, match="negative"):
        lyapunov_variances(np.array([[1.0]]), np.eye(1), np.array([1.0]), np.eye(1), 1.0)
    # an output the input does not reach is exactly 0, and the reached one is W/(2·1)
    T = np.array([[-1.0, 0.0], [0.0, -2.0]])
    variances = lyapunov_variances(T, np.eye(2), np.array([1.0, 0.0]), np.array([[0.0, 1.0], [1.0, 0.0]]), 1.0)
    np.testing.assert_allclose(variances, [0.0, 0.5], rtol=1e-15, atol=0)
