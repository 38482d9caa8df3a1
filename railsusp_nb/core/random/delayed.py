"""A vehicle whose wheelsets run over one rail with delays, in track-relative coordinates, and the closed form of
its stationary covariance (the algebra; :func:`railsusp_nb.stationary_rms` solves and checks it).

The leading wheelset's rail velocity v is white with intensity W (:attr:`railsusp_nb.RandomTrack.intensity`);
wheelset j sees it delayed by τ_j >= 0 (:func:`railsusp_nb.core.systems.delays.wheelset_delays`). The state model keeps
one rail integrator per wheelset, so each wheelset's input alone has a pole at 0 — it lifts and pitches bogie and
body without bound — and only the sum over the wheelsets has a finite variance: a Lyapunov solver rejects the
model as it is. In **track-relative coordinates** about the leading rail z_r, with the rigid lift e (A e = 0),

    x_v = x[v] − z_r e[v]   (v: every state but the rails),     d_j = z_j − z_r   (rail-height differences),

    x_v' = A_v x_v + Σ_j a_j d_j + Σ_j g_j ζ_j − e_v ζ_r,     y = C_v x_v + Σ_j c_j d_j + (C e) z_r + Σ_j h_j ζ_j,

where A_v (the vehicle on fixed rails) is asymptotically stable and d_j(t) = −∫_{t−τ_j}^t v is a moving integral
of the white velocity over the delay window: bounded, no pole. An output has a finite variance only if C e = 0 (it
does not follow the absolute rail height) and, for each delay value, the ``h_j`` of the wheelsets with that delay
sum to 0 (no white noise passes straight through).

**The closed form.** The impulse response of y to v is, between consecutive distinct delays s_i <= s < s_{i+1},
``C_v e^{A_v (s − s_i)} u_i + κ_i`` (the windows still open force x_v with −Σ a_j, whose equilibrium p_i gives the
constant κ_i) and, after the last delay, ``C_v e^{A_v (s − s_m)} x_m``. Each interval's integral of its square is a
Van Loan integral (Van Loan 1978), ∫_0^Δ e^{Ar} u uᵀ e^{Aᵀr} dr = P(u) − P(e^{AΔ} u) with P(w) the Lyapunov
solution for w wᵀ, plus closed-form cross and constant terms, so that

    σ² = W · (C_v P C_vᵀ + Σ_i [2 κ_i C_v ∫_0^{Δ_i} e^{Ar} u_i dr + κ_i² Δ_i]),   A_v P + P A_vᵀ + Q = 0,
    Q = Σ_i (u_i u_iᵀ − Φ_i u_i u_iᵀ Φ_iᵀ) + x_m x_mᵀ:

one Lyapunov solution with a low-rank right-hand side and one matrix exponential per interval. Exact up to
round-off; no Padé approximation anywhere.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
from scipy import linalg

from .. import _checks
from ..systems import (LIFT_TOLERANCE, LinearModel, checked_variances, lifts_rigidly, refuse_unstable, schur,
                       schur_quadratic, wheelset_delays)
from ..vehicle import RandomTrack

__all__ = ["DelayedForm", "delayed_form", "delayed_relative", "refusals", "impulse_terms", "delayed_rms"]

_WALK = ("it follows the absolute rail height, a random walk with no stationary variance (use a relative quantity "
         "such as a deflection, or a velocity or acceleration)")
_WHITE = ("white track velocity passes straight into it (wheelsets at one delay feed it directly, e.g. through a "
          "primary damper), so its variance is infinite")


@dataclass(frozen=True)
class DelayedForm:
    """``system`` in track-relative coordinates about its leading rail (module docstring): ``A`` = A_v, the columns
    ``a`` (on the rail differences d_j) and ``g`` (on the rail velocities ζ_j), the lift ``e`` on the vehicle states,
    output rows ``C`` (C_v), ``Ct`` (on the rails) and ``H``, ``walks`` (True for an output that follows the absolute
    rail height), the real Schur form ``A = Z T Zᵀ`` and the eigenvalues ``real + i imag`` (not yet judged stable:
    :func:`railsusp_nb.core.random.stationary.delayed_relative` does). The vehicle states are balanced by powers of 2,
    which leaves every output unchanged. Columns are in the order of ``system.disturbances``."""

    A: np.ndarray
    a: np.ndarray
    g: np.ndarray
    e: np.ndarray
    C: np.ndarray
    Ct: np.ndarray
    H: np.ndarray
    walks: np.ndarray
    outputs: tuple[str, ...]
    T: np.ndarray
    Z: np.ndarray
    real: np.ndarray
    imag: np.ndarray


def delayed_form(system: LinearModel) -> DelayedForm:
    """The track-relative form of ``system`` (module docstring). Raises ``ValueError`` naming what the construction
    needs and the system lacks: a track state per disturbance that integrates it and nothing else, and a rigid lift
    that is an equilibrium (A e = 0)."""
    __tracebackhide__ = True
    p = len(system.disturbances)
    if len(system.tracks) != p:
        raise ValueError(f"every disturbance must be a rail velocity integrated by a track state; this system has "
                         f"disturbances {system.disturbances} and track states {dict(system.tracks)}")
    t = np.array([system.state_index(system.tracks[d]) for d in system.disturbances], dtype=int)
    A, e = system.A, system.lift
    for j, i in enumerate(t):
        if np.any(A[i] != 0.0) or np.any(system.B[i] != 0.0) or np.any(system.G[i] != np.eye(p)[j]) or e[i] != 1.0:
            raise ValueError(f"track state {system.states[i]!r} must integrate disturbance "
                             f"{system.disturbances[j]!r} and nothing else, with lift 1")
    if not lifts_rigidly(A, e):
        raise ValueError("lifting the whole system with the rails is not an equilibrium (A e != 0): is it tied to "
                         "fixed ground, or does a controller feed back an absolute displacement? Track-relative "
                         "coordinates need a rigid translation with the track")
    v = np.setdiff1d(np.arange(len(system.states)), t)
    Av = A[np.ix_(v, v)]
    # displacements [m] beside forces [N] (an actuator lag) cost the Lyapunov solution digits unless balanced
    T, Z, real, imag, sc = schur(Av, balance=True)
    Av = Av * sc[None, :] / sc[:, None]          # the balanced matrix itself: powers of 2, exact
    C = system.C
    walks = np.abs(C @ e) > LIFT_TOLERANCE * np.maximum(np.abs(C).max(axis=1, initial=0.0), 1.0)
    return DelayedForm(A=Av, a=A[np.ix_(v, t)] / sc[:, None], g=system.G[v] / sc[:, None], e=e[v] / sc,
                       C=C[:, v] * sc[None, :], Ct=C[:, t], H=system.H, walks=walks, outputs=system.outputs,
                       T=T, Z=Z, real=real, imag=imag)


def refusals(form: DelayedForm, tau: np.ndarray) -> dict[str, str]:
    """The outputs of ``form`` without a finite stationary variance at the delays ``tau`` [s], and why."""
    refused = {form.outputs[i]: _WALK for i in np.flatnonzero(form.walks)}
    groups = tau[:, None] == np.unique(tau)[None, :]              # wheelsets x distinct delays
    size = np.abs(form.H).max(axis=1, initial=0.0)[:, None]
    white = np.any(np.abs(form.H @ groups) > 1e-12 * np.maximum(size, 1e-300), axis=1)
    for i in np.flatnonzero(white & ~form.walks):
        refused[form.outputs[i]] = _WHITE
    return refused


def impulse_terms(form: DelayedForm, tau: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(Q, cross)`` of the closed form (module docstring) for the output ``rows`` at the delays ``tau`` [s] (one
    of them 0): σ² = W (diag(C_v P C_vᵀ) + cross) with A_v P + P A_vᵀ + Q = 0. Rows must be finite
    (:func:`refusals`)."""
    A, n = form.A, form.A.shape[0]
    C, Ct = form.C[rows], form.Ct[rows]
    lu = linalg.lu_factor(A)
    s = np.unique(tau)
    x = form.g[:, tau == 0.0].sum(axis=1) - form.e     # the jump of x_v when the impulse reaches the leading rail
    Q = np.zeros((n, n))
    cross = np.zeros(len(rows))
    block = np.zeros((n + 1, n + 1))
    block[:n, :n] = A
    for start, stop in zip(s[:-1], s[1:]):
        open_ = tau > start                                         # wheelsets whose window (d_j = -1) is open
        p = linalg.lu_solve(lu, form.a[:, open_].sum(axis=1))       # the interval's equilibrium
        u = x - p
        span = stop - start
        block[:n, n] = u
        E = linalg.expm(block * span)                               # [[Φ, ∫_0^Δ e^{Ar} dr u], [0, 1]]
        end = E[:n, :n] @ u
        kappa = C @ p - Ct[:, open_].sum(axis=1)
        cross += 2.0 * kappa * (C @ E[:n, n]) + kappa**2 * span
        Q += np.outer(u, u) - np.outer(end, end)
        x = end + p + form.g[:, tau == stop].sum(axis=1)
    Q += np.outer(x, x)
    return Q, cross


_DELAYED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def delayed_relative(system: LinearModel) -> DelayedForm:
    """``system``, a vehicle on several wheelsets, in the track-relative coordinates of
    :mod:`railsusp_nb.core.random.delayed` about its leading rail; :class:`NotStableError` if the vehicle on fixed rails
    is not asymptotically stable. Memoised per system (systems are immutable)."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.coach(railsusp_nb.MK3_COACH)")
    form = _DELAYED.get(system)
    if form is None:
        form = delayed_form(system)
        refuse_unstable(form.real, form.imag, np.abs(system.A).max())
        _DELAYED[system] = form
    return form


def delayed_rms(system: LinearModel, track: RandomTrack, outputs: str | tuple[str, ...] | None = None
                ) -> dict[str, float]:
    """The stationary r.m.s. [SI] of ``outputs`` (a name, names, or ``None``: every output that has one) of
    ``system``, a vehicle on several wheelsets, on ``track`` at its speed, by the closed form (module docstring):
    the delays, the track-relative form, the refusals, the impulse terms and one Lyapunov solution. What
    :func:`railsusp_nb.stationary_rms` answers for such a system."""
    __tracebackhide__ = True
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
    quadratic, size = schur_quadratic(form.T, form.Z, -(form.Z.T @ Q @ form.Z), form.C[rows])
    W = track.intensity
    variances = W * (quadratic + cross)
    if np.any(variances <= 0.0):
        variances = checked_variances(variances, W * (size + np.abs(cross)))
    return dict(zip(wanted, np.sqrt(variances).tolist()))
