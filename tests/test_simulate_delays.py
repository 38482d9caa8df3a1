"""simulate on a coach: every wheelset's input is the leading one's shifted by whole samples, against lsim with the
delayed inputs built by hand, against a dense exact recursion at fine and coarse steps, and the gradient entry."""

import dataclasses

import numpy as np
import pytest
from scipy import linalg, signal

import railsusp_nb as rs
from railsusp_nb.core.systems import wheelset_delays, whole_sample_shifts

TRACK = rs.RandomTrack(2.5e-7, 31.0)


def _delayed_inputs(v, shifts):
    """Each wheelset's track velocity, samples x wheelsets: v delayed by its shift, zero before (level track)."""
    U = np.zeros((v.size, len(shifts)))
    for j, n in enumerate(shifts):
        U[n:, j] = v[:v.size - n]
    return U


@pytest.mark.parametrize("params, controller", [
    (rs.MK3_COACH, rs.Skyhook(30e3)), (rs.MANCHESTER_BENCHMARK, None),
    (rs.MK3_COACH, rs.ModalSkyhook(30e3, 2e6, actuator_hz=5.0)),
], ids=["MK3-local-practical", "Manchester-passive", "MK3-modal-lag"])
def test_simulate_equals_lsim_with_the_delayed_inputs_built_by_hand(params, controller):
    system = rs.coach(params) if controller is None else rs.close_loop(rs.coach(params), controller)
    dt = rs.delay_step(system, TRACK.speed, 1e-3)
    t = dt * np.arange(6001)
    v = TRACK.sample_velocity(t, seed=11)
    ours = rs.simulate(system, t, v, speed=TRACK.speed)
    U = _delayed_inputs(v, whole_sample_shifts(wheelset_delays(system, TRACK.speed), dt))
    _, y, _ = signal.lsim(signal.StateSpace(system.A, system.G, system.C, system.H), U, t, interp=False)
    # both are exact zero-order holds; they differ by the round-off carried along the recursion: expm's Φ and Γ are
    # good to about eps |A| dt (scaling and squaring; max|A| dt = 5.5 and 3.4 for the first two, 3.6e3 with the
    # actuator's force state beside displacements), and lsim's track states, poles at z = 1, carry an error
    # undamped through all N steps: N eps |A| dt of the peak, 7.3e-12, 4.6e-12 and 4.8e-9
    tol = t.size * np.finfo(float).eps * np.abs(system.A).max() * dt
    for k, name in enumerate(system.outputs):
        peak = np.abs(y[:, k]).max()
        assert np.abs(ours[name] - y[:, k]).max() <= tol * peak, name


def _dense(system, t, v, shifts):
    """x[k+1] = Φ x[k] + Γ ζ[k] in absolute coordinates, one step at a time: the slow exact recursion."""
    n, p = system.G.shape
    block = np.zeros((n + p, n + p))
    block[:n, :n], block[:n, n:] = system.A, system.G
    E = linalg.expm(block * (t[1] - t[0]))
    phi, gamma = E[:n, :n], E[:n, n:]
    zeta = _delayed_inputs(v, shifts)
    x = np.zeros(n)
    y = np.empty((t.size, system.C.shape[0]))
    for k in range(t.size):
        y[k] = system.C @ x + system.H @ zeta[k]
        x = phi @ x + gamma @ zeta[k]
    return y


@pytest.mark.parametrize("dt", [2e-5, 1e-4, 1e-3, 5e-3])
def test_simulate_is_exact_at_fine_and_coarse_steps(dt):
    """The blocked recursion with the rails apart against the dense recursion in absolute coordinates, one step at a
    time, from 20 µs to the coarse limit."""
    system = rs.close_loop(rs.coach(rs.MK3_COACH), rs.Skyhook(30e3))
    speed = 20.0                       # delays 0.13, 0.8, 0.93 s: whole samples of every dt here
    t = dt * np.arange(round((1.2 if dt < 1e-3 else 4.0) / dt) + 1)
    v = rs.step_velocity(t, height=0.2, duration=0.1, start=0.05)
    ours = rs.simulate(system, t, v, speed=speed)
    reference = _dense(system, t, v, whole_sample_shifts(wheelset_delays(system, speed), dt))
    for k, name in enumerate(system.outputs):
        peak = np.abs(reference[:, k]).max()
        if peak > 0.0:
            assert np.abs(ours[name] - reference[:, k]).max() <= 1e-10 * peak, (name, dt)


def test_simulate_on_a_coach_needs_the_speed_and_whole_sample_delays():
    system = rs.coach(rs.MK3_COACH)
    t = rs.time_grid(1.0, 1e-3)
    with pytest.raises(ValueError, match="speed is required"):
        rs.simulate(system, t, np.zeros(t.size))
    with pytest.raises(ValueError, match="does not divide the wheelset delay"):
        rs.simulate(system, t, np.zeros(t.size), speed=31.0)
    coarse = 0.04 * np.arange(101)                        # 40 ms: delays are whole samples at 5 m/s ...
    with pytest.raises(ValueError, match="too coarse"):   # ... but the bogie modes are not resolved
        rs.simulate(system, coarse, np.zeros(101), speed=5.0)
    # one wheelset: the speed changes nothing
    plant = rs.quarter_car(rs.MK3)
    v = TRACK.sample_velocity(t, seed=1)
    assert np.array_equal(rs.simulate(plant, t, v)["zdd_v"], rs.simulate(plant, t, v, speed=31.0)["zdd_v"])


def test_the_gradient_entry_pitches_the_body_nose_up_first_and_with_no_delay_is_the_quarter_cars():
    p = rs.MK3_COACH
    entry = rs.gradient_entry(p, rs.Skyhook(30e3), TRACK, transition=rs.GradientTransition(horizon=20.0))
    pitch = entry["th_c"]
    first = np.flatnonzero(np.abs(pitch) > 1e-3 * np.abs(pitch).max())[0]
    assert pitch[first] > 0.0                    # the front bogie climbs first: nose up
    # on the climb the body lies along the 1 % slope (1e-3 relative: 20 s after the entry the transient has decayed
    # to ~1e-5 of it), having overshot it on the way
    assert pitch[-1] == pytest.approx(0.01, rel=1e-3) and np.abs(pitch).max() > 0.0101
    assert rs.gradient_peak(p, rs.Skyhook(30e3), TRACK, transition=rs.GradientTransition(horizon=20.0)) == max(
        np.abs(entry["defl_front"]).max(), np.abs(entry["defl_rear"]).max())
    # all wheelsets at one x: the ends follow the quarter car's gradient response exactly (1e-9 of the peak; both
    # are exact zero-order holds of the same grid)
    coach = rs.close_loop(rs.coach(p), rs.Skyhook(30e3))
    level = dataclasses.replace(coach, positions={d: 0.0 for d in coach.disturbances})
    t = entry.t
    v = rs.gradient_velocity(t, speed=TRACK.speed, start=0.0)
    quarter = rs.simulate(rs.close_loop(rs.quarter_car(rs.MK3), rs.Skyhook(30e3)), t, v)["defl"]
    ends = rs.simulate(level, t, v, speed=TRACK.speed)
    for end in ("front", "rear"):
        assert np.abs(ends[f"defl_{end}"] - quarter).max() <= 1e-9 * np.abs(quarter).max(), end
