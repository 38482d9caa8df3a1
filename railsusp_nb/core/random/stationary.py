"""Stationary random response: exact r.m.s. values by covariance analysis (Lyapunov equation).

Under the random track the track velocity ζ is white with intensity W (:class:`railsusp_nb.RandomTrack`), so the
track displacement z_t is a random walk: the model has an eigenvalue at 0 and the absolute displacements have no
stationary variance. We therefore work in **track-relative coordinates** x_rel = x − z_t e along the rigid lift e
of the model (every network displacement 1, every velocity and signal state 0; from the derivation, A e = 0). Then

    x_rel' = A x_rel + (G − e) ζ,   y = C x_rel + (C e) z_t + H ζ,

and the z_t row drops out. An output has a finite stationary variance only if C e = 0 (it does not see the random
walk) and H = 0 (no white noise passes straight through); for those, with A_rel P + P A_relᵀ + W g gᵀ = 0,
σ² = c P cᵀ. The Lyapunov equation is solved by Bartels–Stewart on the real Schur form of A_rel balanced by powers
of 2 (the kernel :mod:`railsusp_nb.core.systems.lyapunov`), which also proves stability.

A vehicle on **several wheelsets** (:func:`railsusp_nb.coach`) has one track integrator per wheelset and its
wheelsets see one rail with delays τ_j = (x_1 − x_j)/V: :func:`stationary_rms` then works in the track-relative
coordinates of :mod:`railsusp_nb.core.random.delayed` about the leading rail, with the delays of ``track.speed`` applied
exactly (one Lyapunov solution and a matrix exponential per delay interval, the closed form there).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..systems import LIFT_TOLERANCE, LinearModel, lifts_rigidly, lyapunov_variances, refuse_unstable, schur
from ..threads import single_threaded
from ..vehicle import RandomTrack
from .delayed import delayed_rms

__all__ = ["TrackRelative", "track_relative", "stationary_rms"]


@dataclass(frozen=True)
class TrackRelative:
    """A system in track-relative coordinates: ``x' = A x + g ζ``, rows of ``C`` for the outputs whose stationary
    variance is finite, the reason for each output that has none, and the real Schur form ``S⁻¹ A S = Z T Zᵀ`` of
    ``A`` balanced by the powers of 2 ``S = diag(scale)`` (it proves stability and solves the Lyapunov equation:
    :meth:`variances`). Displacements [m] beside forces [N] (an actuator lag) and a weighting filter's 100 Hz poles
    cost the unbalanced solution digits (2e-9 relative of a W_b-weighted r.m.s.); the balanced one keeps them, and
    the scaling changes no eigenvalue and no variance."""

    A: np.ndarray
    g: np.ndarray
    C: np.ndarray
    outputs: tuple[str, ...]
    refused: dict[str, str]
    T: np.ndarray
    Z: np.ndarray
    scale: np.ndarray

    def variances(self, rows: np.ndarray, intensity: float, g: np.ndarray | None = None) -> np.ndarray:
        """Stationary variances of ``rows @ x`` (rows over the states of ``A``) under white noise of ``intensity``
        entering through ``g`` (default: the track's column): :func:`lyapunov_variances` in the balanced
        coordinates."""
        g = self.g if g is None else g
        return lyapunov_variances(self.T, self.Z, g / self.scale, rows * self.scale, intensity)


_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


@single_threaded
def track_relative(system: LinearModel, lift: np.ndarray | None = None) -> TrackRelative:
    """``system`` in track-relative coordinates along ``lift`` (default: its rigid lift ``system.lift``); refuses,
    with :class:`NotStableError`, a system that is not asymptotically stable in these coordinates. Memoised per
    system (systems are immutable): sliders and sweeps ask again and again.

    ``lift`` other than the rigid one serves models that are not statically consistent (the paper's printed
    eq. (1), :func:`railsusp_nb.paper.lifted_equilibrium`): any e with A e = 0 and a 1 at the track state."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    e = system.lift if lift is None else _checks.array("lift", lift, unit="(one entry per state)")
    key = None if lift is None else e.tobytes()
    cached = _CACHE.get(system)
    if cached is not None and key in cached:
        return cached[key]
    result = _track_relative(system, e)
    _CACHE.setdefault(system, {})[key] = result
    return result


def _track_relative(system: LinearModel, e: np.ndarray) -> TrackRelative:
    __tracebackhide__ = True
    if len(system.tracks) != 1 or len(system.disturbances) != 1:
        raise ValueError(f"track-relative coordinates need one track velocity integrated by one track state; this "
                         f"system has disturbances {system.disturbances} and track states {dict(system.tracks)}")
    (track_state,) = system.tracks.values()
    t = system.states.index(track_state)
    if e.shape != (len(system.states),) or not np.all(np.isfinite(e)) or e[t] != 1.0:
        raise ValueError(f"lift must be {len(system.states)} finite numbers with 1 at the track state {track_state!r}")
    if not lifts_rigidly(system.A, e):
        raise ValueError("lifting the whole system with the track is not an equilibrium (A e != 0): is it tied "
                         "to fixed ground, or does a controller feed back an absolute displacement? "
                         "Track-relative coordinates need a rigid translation with the track")
    keep_states = np.arange(len(system.states)) != t
    A = np.ascontiguousarray(system.A[keep_states][:, keep_states])
    T, Z, real, imag, balance = schur(A, balance=True)
    refuse_unstable(real, imag, np.abs(system.A).max())

    sees_walk = np.abs(system.C @ e) > LIFT_TOLERANCE * np.maximum(np.abs(system.C).max(axis=1), 1.0)
    feedthrough = system.H[:, 0] != 0.0
    refused = {}
    for name, walk, direct in zip(system.outputs, sees_walk, feedthrough):
        if walk:
            refused[name] = ("it follows the absolute track displacement, a random walk with no stationary "
                             "variance (use a relative quantity such as defl, or a velocity)")
        elif direct:
            refused[name] = ("white track velocity passes straight into it (H ≠ 0, e.g. through the primary "
                             "damper), so its variance is infinite")
    keep = ~(sees_walk | feedthrough)
    return TrackRelative(A=A, g=(system.G[:, 0] - e)[keep_states], C=system.C[keep][:, keep_states],
                         outputs=tuple(n for n, k in zip(system.outputs, keep) if k), refused=refused, T=T, Z=Z,
                         scale=balance)


@single_threaded
def stationary_rms(system: LinearModel, track: RandomTrack, outputs: str | tuple[str, ...] | None = None,
                   lift: np.ndarray | None = None) -> dict[str, float]:
    """Exact stationary r.m.s. of ``outputs`` (a name, a sequence of names, or ``None``: every output that has
    one) of ``system`` on ``track``, SI units, by covariance analysis in track-relative coordinates along
    ``lift`` (default: the rigid lift; see :func:`track_relative`).

    A system on several wheelsets (:func:`railsusp_nb.coach` and loops closed around it) runs front first at
    ``track.speed``: wheelset j sees the leading wheelset's rail delayed by τ_j = (x_1 − x_j)/V, exactly (module
    docstring); ``lift`` does not apply to it.

    Raises ``TypeError`` for a wrong kind of argument, ``ValueError`` naming any requested output without a finite
    stationary variance and why, :class:`NotStableError` for an unstable system.

    >>> import railsusp_nb as rs
    >>> rms = rs.stationary_rms(rs.quarter_car(rs.MK3), rs.RandomTrack(2.5e-7, 31.0), ("zdd_v", "defl"))
    >>> print(f"{rms['zdd_v']:.4f} m/s^2, {1e3 * rms['defl']:.2f} mm")
    0.1178 m/s^2, 11.18 mm
    """
    __tracebackhide__ = True
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    if len(system.tracks) > 1:
        if lift is not None:
            raise ValueError("lift applies to a system on one wheelset; a system on several is lifted rigidly with "
                             "its rails (its own lift)")
        return delayed_rms(system, track, outputs)
    rel = track_relative(system, lift)
    wanted = rel.outputs if outputs is None else _checks.names("outputs", outputs, system.outputs)
    for name in wanted:
        if name in rel.refused:
            raise ValueError(f"output {name!r} has no finite stationary r.m.s.: {rel.refused[name]}")
    variances = rel.variances(rel.C[[rel.outputs.index(n) for n in wanted]], track.intensity)
    return dict(zip(wanted, np.sqrt(variances).tolist()))
