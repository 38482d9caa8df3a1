"""Time responses: exact zero-order-hold simulation, run in blocks of samples as matrix products.

Discretisation: with the input held constant over each step dt, ``x[k+1] = Φ x[k] + Γ ζ[k]`` exactly, where
``[[Φ, Γ], [0, I]] = expm([[A, G], [0, 0]] dt)``. The recursion runs in :mod:`railsusp_nb.core.systems.blocked`: the
outputs of every block of samples are one matrix product of its starting state and inputs, and the starting states
follow from the same construction one level up. Nothing is diagonalised, so repeated poles (a critically damped
filter) need no other path, and the rounding is that of the one-step recursion: exact to 1e-10 of each output's
peak from dt = 20 µs to the coarse-grid limit (tests/test_response.py checks it against the recursion in extended
precision).

**The rails apart.** A track state integrates its rail velocity: a pole at exactly z = 1, which ``expm`` would
return as 1 + δ and which would then drift by N δ over N steps (1e-8 of the peak after 1e5 steps for δ of a few
eps · |Φ|). With the rail heights z (each one's running sum ``dt Σ_{i<k}`` of its velocity, an exact integrator
appended to the recursion) and S = −A_v⁻¹ A_vr the vehicle's static response to them, the vehicle's states are
x_v = x̃ + S z, where x̃' = A_v x̃ + (G_v − S) ζ is driven by the rail velocities only and has no pole at 1, and the
outputs are y = C_v x̃ + (C_v S + C_r) z + H ζ. (A system whose track states are not each the pure integrator of
its own disturbance is filtered whole.)

**A vehicle on several wheelsets** (:func:`railsusp_nb.coach`) runs front first over one rail: the input is the
leading wheelset's track velocity v, and wheelset j sees it delayed by τ_j = (x_1 − x_j)/V, a whole number n_j of
samples (the grid is chosen so: :func:`railsusp_nb.core.systems.delays.delay_step`), so that each wheelset's input is
exactly the leading one's, shifted — no Padé, no interpolation; the blocked recursion reads each wheelset's input as
a window of the one padded record.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from scipy import linalg

from .. import _checks
from ..threads import single_threaded
from . import blocked
from .delays import wheelset_delays, whole_sample_shifts
from .model import LinearModel

__all__ = ["Response", "simulate", "discretise", "max_time_step", "time_step_limit", "uniform_step", "zoh_filter"]


@dataclass(frozen=True)
class Response:
    """Time response: ``t`` [s] and ``y``, every output of the system by name (SI units): ``t`` increasing, each
    output an array of its length (``ValueError``/``TypeError`` otherwise)."""

    t: np.ndarray
    y: Mapping[str, np.ndarray]

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        t = _checks.array("t", self.t, unit="s")
        if t.size < 2 or not np.all(t[1:] > t[:-1]):
            raise ValueError(f"t must hold at least 2 increasing times [s]; got {t.size} that "
                             f"{'do not increase' if t.size >= 2 else 'are too few'}")
        _checks.instance("y", self.y, Mapping, "a mapping of output names to arrays, one value per time")
        for name, values in self.y.items():
            if not isinstance(name, str) or not isinstance(values, np.ndarray) or values.shape != t.shape:
                raise ValueError(f"y[{name!r}] has shape {np.shape(values)}; valid: an array of shape {t.shape}, "
                                 "one value per time of t")
        object.__setattr__(self, "t", t)

    def __getitem__(self, name: str) -> np.ndarray:
        __tracebackhide__ = True
        try:
            return self.y[name]
        except (KeyError, TypeError):
            raise ValueError(f"output = {name!r} is not in this response; valid: {tuple(self.y)}") from None

    def __contains__(self, name: object) -> bool:
        return name in self.y


def max_time_step(system: LinearModel) -> float:
    """Largest admissible time step [s] of ``system``: :func:`time_step_limit` of its fastest mode."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel")
    return _max_step(system.A)


def time_step_limit(fastest: float) -> float:
    """Largest admissible time step [s] for a system whose fastest mode has |λ| = ``fastest`` [rad/s]: a tenth of
    its period 2π/|λ| (coarser grids alias the bogie and filter dynamics); ∞ for a system without dynamics."""
    return math.inf if fastest == 0.0 else 0.1 * 2 * math.pi / fastest


def _max_step(A: np.ndarray) -> float:
    return time_step_limit(float(np.max(np.abs(np.linalg.eigvals(A)))) if A.size else 0.0)


def uniform_step(t: np.ndarray) -> float:
    """The step dt [s] of the uniform, increasing grid ``t``; ``ValueError`` for any other grid (the
    zero-order-hold discretisation uses one dt)."""
    __tracebackhide__ = True
    t = _checks.array("t", t, unit="s")
    if t.size < 2:
        raise ValueError(f"t must hold at least 2 times [s]; got {t.size}")
    steps = np.diff(t)
    dt = float((t[-1] - t[0]) / (t.size - 1))
    if dt <= 0 or steps.max() - steps.min() > 1e-6 * dt:
        raise ValueError(f"t must be a uniform, increasing grid (zero-order-hold discretisation uses one dt); "
                         f"its steps range from {steps.min():.6g} s to {steps.max():.6g} s")
    return dt


def discretise(system: LinearModel, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretisation ``(Φ, Γ)`` of ``x' = A x + G ζ`` at step ``dt`` [s]."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel")
    return _discretise(system.A, system.G, _checks.positive("dt", dt, "s"))


def _discretise(A: np.ndarray, G: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    n, p = G.shape
    block = np.zeros((n + p, n + p))
    block[:n, :n] = A
    block[:n, n:] = G
    phi_gamma = linalg.expm(block * dt)
    return phi_gamma[:n, :n], phi_gamma[:n, n:]


def zoh_filter(A: np.ndarray, b: np.ndarray, C: np.ndarray, u: np.ndarray, dt: float, what: str = "this system"
               ) -> np.ndarray:
    """Rows ``C x[k]`` of ``x' = A x + b u``, from rest, with the samples ``u`` held over each step ``dt`` [s]: the
    exact zero-order-hold recursion, run by :mod:`railsusp_nb.core.systems.blocked`. For inputs other than the track (e.g.
    sensor noise). Raises ``ValueError`` if ``dt`` is above a tenth of the period of the fastest mode of ``A``
    (``what`` names the system in the message)."""
    _check_step(A, dt, what)
    phi, gamma = _discretise(np.asarray(A, dtype=float), np.asarray(b, dtype=float).reshape(-1, 1), dt)
    C = np.asarray(C, dtype=float)
    return blocked.run(phi, gamma, C, np.zeros((C.shape[0], 1)), np.asarray(u, dtype=float))


def _check_step(A: np.ndarray, dt: float, what: str) -> None:
    limit = _max_step(A)
    if dt > limit * (1 + 1e-9):
        raise ValueError(f"dt = {dt:.6g} s is too coarse for {what}; valid range: dt <= {limit:.6g} s "
                         "(a tenth of the period of its fastest mode)")


@single_threaded
def simulate(system: LinearModel, t: np.ndarray, zd_t: np.ndarray, *, speed: float | None = None) -> Response:
    """Response of ``system`` (starting at rest, track at 0) to the track velocity ``zd_t`` [m/s] sampled on
    the uniform grid ``t`` [s] and held between samples (zero-order hold, like ``scipy.signal.lsim(...,
    interp=False)``). Actuator inputs are zero (a closed loop computes its own).

    A system on several wheelsets (:func:`railsusp_nb.coach`) needs ``speed`` [m/s]: ``zd_t`` is then the
    leading wheelset's track velocity, and wheelset j sees it delayed exactly by τ_j = (x_1 − x_j)/V (module
    docstring); ``t``'s step must divide every delay (:func:`railsusp_nb.core.systems.delays.delay_step` gives one).
    The speed is given as a number because the input is already a sampled signal: pass ``track.speed`` for a
    :class:`railsusp_nb.RandomTrack`'s sample, or the ``speed`` given to :func:`railsusp_nb.gradient_velocity`. It
    is ignored by a system on one wheelset.

    Raises ``TypeError`` for a system that is not a LinearModel, ``ValueError`` for a non-uniform grid, for ``dt``
    above :func:`max_time_step` (a tenth of the fastest mode's period: coarser grids alias the bogie and filter
    dynamics), for a bad input array, for a system on several wheelsets without ``speed`` or with delays that are
    not whole samples of ``dt``."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    dt = uniform_step(t)
    t = np.asarray(t, dtype=float)
    zd = _checks.array("zd_t", zd_t, unit="m/s")
    if zd.shape != t.shape:
        raise ValueError(f"zd_t must have the shape of t {t.shape}; got shape {zd.shape}")
    if system.G.shape[1] == 0:
        raise ValueError(f"simulate drives one disturbance, a track velocity (on several wheelsets the leading one's); "
                         f"this system has none {system.disturbances}")
    if system.G.shape[1] > 1 and speed is None:
        raise ValueError(f"speed is required: this system runs on {system.G.shape[1]} wheelsets "
                         f"{system.disturbances}, and zd_t, the leading wheelset's track velocity, reaches each of "
                         "the others after (x_1 - x_j)/speed; give speed= [m/s], e.g. track.speed")
    shifts = (whole_sample_shifts(wheelset_delays(system, speed), dt) if system.G.shape[1] > 1
              else np.zeros(1, dtype=int))
    y = _outputs(system, zd, dt, shifts)
    return Response(t=t, y={name: y[k] for k, name in enumerate(system.outputs)})


def _rails(system: LinearModel) -> tuple[np.ndarray, np.ndarray] | None:
    """The track state of each disturbance, in disturbance order, and the other (vehicle) states, when every
    disturbance is a rail velocity that only its own track state integrates (module docstring) and the vehicle's A is
    regular; else None."""
    if len(system.tracks) != len(system.disturbances):
        return None
    rails = np.array([system.state_index(system.tracks[d]) for d in system.disturbances], dtype=int)
    vehicle = np.setdiff1d(np.arange(len(system.states)), rails)
    if (system.A[rails].any() or not np.array_equal(system.G[rails], np.eye(rails.size))
            or np.linalg.cond(system.A[np.ix_(vehicle, vehicle)]) >= 1e12):
        return None
    return rails, vehicle


def _outputs(system: LinearModel, v: np.ndarray, dt: float, shifts: np.ndarray) -> np.ndarray:
    """Every output of ``system`` (rows x samples) from rest on level rails, disturbance j being ``v`` [m/s] delayed
    by ``shifts[j]`` samples of ``dt`` [s]: with the rails apart (module docstring) when they can be, else whole."""
    split = _rails(system)
    if split is None:
        _check_step(system.A, dt, "this system")
        phi, gamma = _discretise(system.A, system.G, dt)
        C = system.C
    else:
        rails, vehicle = split
        A = system.A[np.ix_(vehicle, vehicle)]
        _check_step(A, dt, "this system")
        static = -np.linalg.solve(A, system.A[np.ix_(vehicle, rails)])      # S: x_v = x̃ + S z
        phi_v, gamma_v = _discretise(A, system.G[vehicle] - static, dt)
        n, m = vehicle.size, rails.size
        phi = np.zeros((n + m, n + m))
        phi[:n, :n], phi[n:, n:] = phi_v, np.eye(m)                          # the heights: exact integrators
        gamma = np.vstack([gamma_v, dt * np.eye(m)])
        C = np.hstack([system.C[:, vehicle], system.C[:, vehicle] @ static + system.C[:, rails]])
    return blocked.run(phi, gamma, C, system.H, v, -shifts)
