"""Stationary random response: exact r.m.s. values by covariance analysis (Lyapunov equation).

Under the random track the track velocity ζ is white with intensity W (:class:`railsusp_nb.RandomTrack`), so the
track displacement z_t is a random walk: the model has an eigenvalue at 0 and the absolute displacements have no
stationary variance. We therefore work in **track-relative coordinates** x_rel = x − z_t e along the rigid lift e
of the model (every network displacement 1, every velocity and signal state 0; from the derivation, A e = 0). Then

    x_rel' = A x_rel + (G − e) ζ,   y = C x_rel + (C e) z_t + H ζ,

and the z_t row drops out. An output has a finite stationary variance only if C e = 0 (it does not see the random
walk) and H = 0 (no white noise passes straight through); for those, with A_rel P + P A_relᵀ + W g gᵀ = 0,
σ² = c P cᵀ. The Lyapunov equation is solved by Bartels–Stewart on the real Schur form of A_rel balanced by powers
of 2 (LAPACK dgebal, dgees, dtrsyl), which also proves stability.

A vehicle on **several wheelsets** (:func:`railsusp_nb.side_view`) has one track integrator per wheelset and its
wheelsets see one rail with delays τ_j = (x_1 − x_j)/V: :func:`stationary_rms` then works in the track-relative
coordinates of :mod:`railsusp_nb.core.random.delayed` about the leading rail, with the delays of ``track.speed`` applied
exactly (one Lyapunov solution and a matrix exponential per delay interval, the closed form there).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
from scipy.linalg import lapack

from .. import _checks
from ..systems import LinearModel, wheelset_delays
from ..threads import single_threaded
from ..vehicle import RandomTrack
from .delayed import DelayedForm, delayed_form, impulse_terms, refusals

__all__ = ["NotStableError", "TrackRelative", "track_relative", "delayed_relative", "stationary_rms", "stable",
           "STABILITY_MARGIN", "balanced_schur", "lyapunov_variances", "checked_variances"]

#: An eigenvalue counts as decaying only if Re λ < −STABILITY_MARGIN · max|A|: closer to the axis than the round-off
#: of its computation, its sign is not known. The one rule of the package (closed loops, sweeps, limits).
STABILITY_MARGIN = 1e-12


class NotStableError(ValueError):
    """A system (a closed loop, in track-relative coordinates) that is not asymptotically stable: it has no
    stationary response. A ``ValueError``, so callers that catch bad input catch it too."""


def stable(real_parts: np.ndarray, scale: float | np.ndarray) -> np.ndarray | bool:
    """True where every real part (last axis) is below −:data:`STABILITY_MARGIN` · ``scale`` (max|A| of its
    system): the package's single test of asymptotic stability."""
    return np.all(np.asarray(real_parts) < -STABILITY_MARGIN * np.asarray(scale)[..., None], axis=-1)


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


def _no_sorting(*_: float) -> None:
    """dgees' eigenvalue-selection callback, unused (no reordering is asked for)."""


def balanced_schur(A: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(T, Z, real, imag, scale)``: the real Schur form ``S⁻¹ A S = Z T Zᵀ`` of ``A`` balanced by the powers of 2
    ``S = diag(scale)`` (LAPACK dgebal, no permutation), and the eigenvalues ``real + i imag``. Straight from LAPACK:
    the SciPy wrappers cost more than the decomposition of a matrix of a few dozen states."""
    __tracebackhide__ = True
    balanced, _, _, scale, info = lapack.dgebal(A, permute=0, scale=1)
    if info != 0:
        raise ValueError(f"balancing the system matrix failed (LAPACK dgebal info = {info})")
    T, _, real, imag, Z, _, info = lapack.dgees(_no_sorting, balanced)
    if info != 0:
        raise ValueError(f"the Schur decomposition failed (LAPACK dgees info = {info})")
    return T, Z, real, imag, scale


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
    scale = np.abs(system.A).max()
    if np.abs(system.A @ e).max() > 1e-9 * scale:
        raise ValueError("lifting the whole system with the track is not an equilibrium (A e != 0): is it tied "
                         "to fixed ground, or does a controller feed back an absolute displacement? "
                         "Track-relative coordinates need a rigid translation with the track")
    keep_states = np.arange(len(system.states)) != t
    A = np.ascontiguousarray(system.A[keep_states][:, keep_states])
    T, Z, real, imag, balance = balanced_schur(A)
    _refuse_unstable(real, imag, scale)

    sees_walk = np.abs(system.C @ e) > 1e-9 * np.maximum(np.abs(system.C).max(axis=1), 1.0)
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


def _refuse_unstable(real: np.ndarray, imag: np.ndarray, scale: float) -> None:
    """:class:`NotStableError` naming the worst eigenvalue unless every one decays (the package's one rule)."""
    __tracebackhide__ = True
    if not stable(real, scale):
        k = int(np.argmax(real))
        worst = complex(real[k], imag[k])
        raise NotStableError(f"the system is not asymptotically stable (track-relative): eigenvalue {worst:.6g} "
                             "has a real part >= 0, so no stationary response exists")


_DELAYED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def delayed_relative(system: LinearModel) -> DelayedForm:
    """``system``, a vehicle on several wheelsets, in the track-relative coordinates of
    :mod:`railsusp_nb.core.random.delayed` about its leading rail; :class:`NotStableError` if the vehicle on fixed rails
    is not asymptotically stable. Memoised per system (systems are immutable)."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.side_view(railsusp_nb.MK3_COACH)")
    form = _DELAYED.get(system)
    if form is None:
        form = delayed_form(system)
        _refuse_unstable(form.real, form.imag, np.abs(system.A).max())
        _DELAYED[system] = form
    return form


def _schur_quadratic(T: np.ndarray, Z: np.ndarray, rhs: np.ndarray, rows: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
    """``diag(rows P rowsᵀ)`` for ``A P + P Aᵀ = Z rhs Zᵀ`` with ``A = Z T Zᵀ`` (Bartels–Stewart: ``T Y + Y Tᵀ =
    rhs``), and the size that bounds the round-off of each: (Σ|row|)² max|Y|, since Y is exact only to a few eps of
    its largest entry (a variance that is truly 0, e.g. the pitch of a symmetric coach on level rails, comes out as
    round-off of either sign on that scale)."""
    __tracebackhide__ = True
    Y, scale, info = lapack.dtrsyl(T, T, rhs, tranb="T")
    if info < 0:
        raise ValueError(f"the Lyapunov solver rejected its input (LAPACK dtrsyl info = {info})")
    if info == 1:
        raise NotStableError("the Lyapunov equation is ill-posed: eigenvalues of the system nearly cancel their "
                             "mirror images (a design at its stability limit); no reliable stationary r.m.s.")
    projected = rows @ Z
    quadratic = ((projected @ Y) * projected).sum(axis=1) / scale
    return quadratic, np.abs(projected).sum(axis=1) ** 2 * np.abs(Y).max(initial=0.0) / scale


def lyapunov_variances(T: np.ndarray, Z: np.ndarray, g: np.ndarray, rows: np.ndarray, intensity: float
                       ) -> np.ndarray:
    """Variances of ``rows @ x`` for ``x' = A x + g ζ`` with ``A = Z T Zᵀ`` (real Schur), ζ white of
    ``intensity`` W: Bartels–Stewart, with P = Z Y Zᵀ and T Y + Y Tᵀ = −W (Zᵀg)(Zᵀg)ᵀ.

    A variance within round-off of 0 below it (an output the input does not reach) is returned as 0; a clearly
    negative one, or a solver that had to perturb its problem (dtrsyl info = 1: eigenvalues of T and −T nearly
    meet, a loop at its stability limit), raises ``ValueError`` — the number would be wrong."""
    __tracebackhide__ = True
    h = Z.T @ g
    variances, size = _schur_quadratic(T, Z, -intensity * np.outer(h, h), rows)
    if np.any(variances <= 0.0):
        return checked_variances(variances, size)
    return variances


def checked_variances(variances: np.ndarray, size: np.ndarray) -> np.ndarray:
    """``variances`` with those within round-off of 0 below it (|v| <= 1e-10 ``size``, ``size`` the sum of the
    magnitudes of the terms that make each one) set to 0; ``ValueError`` if one is clearly negative."""
    __tracebackhide__ = True
    bad = variances < -1e-10 * size
    if np.any(bad):
        k = int(np.flatnonzero(bad.ravel())[0])
        raise ValueError(f"a computed variance is negative ({variances.ravel()[k]:.3g}, terms of size "
                         f"{size.ravel()[k]:.3g}): the Lyapunov solution lost its accuracy (an ill-conditioned "
                         "system)")
    return np.where(variances <= 0.0, 0.0, variances)


@single_threaded
def stationary_rms(system: LinearModel, track: RandomTrack, outputs: str | tuple[str, ...] | None = None,
                   lift: np.ndarray | None = None) -> dict[str, float]:
    """Exact stationary r.m.s. of ``outputs`` (a name, a sequence of names, or ``None``: every output that has
    one) of ``system`` on ``track``, SI units, by covariance analysis in track-relative coordinates along
    ``lift`` (default: the rigid lift; see :func:`track_relative`).

    A system on several wheelsets (:func:`railsusp_nb.side_view` and loops closed around it) runs front first at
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
        return _delayed_rms(system, track, outputs, lift)
    rel = track_relative(system, lift)
    wanted = rel.outputs if outputs is None else _checks.names("outputs", outputs, system.outputs)
    for name in wanted:
        if name in rel.refused:
            raise ValueError(f"output {name!r} has no finite stationary r.m.s.: {rel.refused[name]}")
    variances = rel.variances(rel.C[[rel.outputs.index(n) for n in wanted]], track.intensity)
    return dict(zip(wanted, np.sqrt(variances).tolist()))


def _delayed_rms(system: LinearModel, track: RandomTrack, outputs: str | tuple[str, ...] | None,
                 lift: np.ndarray | None) -> dict[str, float]:
    """:func:`stationary_rms` of a system on several wheelsets, by the closed form of
    :mod:`railsusp_nb.core.random.delayed`."""
    __tracebackhide__ = True
    if lift is not None:
        raise ValueError("lift applies to a system on one wheelset; a system on several is lifted rigidly with "
                         "its rails (its own lift)")
    tau = wheelset_delays(system, track.speed)
    form = delayed_relative(system)
    refused = refusals(form, tau)
    wanted = (tuple(n for n in system.outputs if n not in refused) if outputs is None
              else _checks.names("outputs", outputs, system.outputs))
    for name in wanted:
        if name in refused:
            raise ValueError(f"output {name!r} has no finite stationary r.m.s.: {refused[name]}")
    rows = np.array([system.output_index(n) for n in wanted], dtype=int)
    Q, cross = impulse_terms(form, tau, rows)
    quadratic, size = _schur_quadratic(form.T, form.Z, -(form.Z.T @ Q @ form.Z), form.C[rows])
    W = track.intensity
    variances = W * (quadratic + cross)
    if np.any(variances <= 0.0):
        variances = checked_variances(variances, W * (size + np.abs(cross)))
    return dict(zip(wanted, np.sqrt(variances).tolist()))
