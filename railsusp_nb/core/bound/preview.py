"""The whole coach's H2 bound with wheelbase preview: the least ride any controller can give the coach in side view
when it knows every state and the track its leading wheelset has run over — which the other three wheelsets meet
exactly τ_j = (x_1 − x_j)/V later (:func:`railsusp_nb.core.systems.delays.wheelset_delays`).

**Why the quarter car's bound is no bound here.** :func:`railsusp_nb.h2_bound` is the least cost of a controller
that knows the state. On a coach the rear bogie's input is the front's, delayed: a controller with memory of the
track knows the rear input up to 2(l + a)/V in advance, and static state feedback no longer bounds it.

**The problem.** Minimise (E[z̈_front²] + E[z̈_rear²])/2 with each end's secondary-deflection r.m.s. at most
``defl_rms`` (and each end's actuator force r.m.s. at most ``force_rms``) over causal controllers that know x(t)
and w(s), s <= t, w the leading rail's velocity, white with intensity W. For multipliers λ >= 0 the Lagrangian is
an LQ cost E[[x; u]ᵀ H [x; u]] with H = [[Q, N], [Nᵀ, R]]; the budgets are met as for the quarter car (Newton on
the multipliers; weak duality makes the Lagrangian's minimum a lower bound at any λ, and the design at the λ where
the binding budgets hold with equality attains it).

**Coordinates.** About the leading rail z_1 (the random walk removed, :mod:`railsusp_nb.core.random.delayed`):
x' = A x + B u + Σ_j a_j d_j + Σ_j g_j ζ_j − e ζ_1, with A the coach on fixed rails (stable), ζ_j(t) = w(t − τ_j) and
the rail differences d_j(t) = −∫_{t−τ_j}^t w, a moving integral of the stored track. An impulse of w at time 0
forces the coach by a jump m_0 = g_{τ=0} − e at 0, a density ρ(t) = −Σ_{τ_j > t} a_j on [0, τ_max) and jumps
m_i = Σ_{τ_j = s_i} g_j at the distinct delays s_i > 0 — all of it known to the controller from time 0 on.

**The optimal law** (Tomizuka 1976, the finite-preview LQ problem, here in continuous time with a distributed
preview; Roh & Park 1999 reduce the stochastic preview regulator to the same deterministic preview controller). With
w white, each impulse's whole future forcing is known when it arrives and the impulses are independent, so the
stationary cost is W times the least energy of the response to one impulse — a deterministic LQ problem with known
forcing, solved by the value function V(t, x) = xᵀ P x + 2 k(t)ᵀ x + c(t):

* P, K = R⁻¹(BᵀP + Nᵀ): the ordinary Riccati solution and gain, the same as without preview; A_c = A − B K;
* k̇ = −A_cᵀ k − P ρ on each interval between delays, k jumps by P m_i at s_i, k = 0 after τ_max: on (s_i, s_{i+1})
  k(r) = e^{A_cᵀ (s_{i+1} − r)} κ_i + k̄_i with k̄_i = −A_c⁻ᵀ P ρ_i;
* ċ = kᵀ S k − 2 kᵀ ρ, c jumps by m_iᵀ P m_i + 2 kᵀ m_i (S = B R⁻¹ Bᵀ);

and u(t) = −K x(t) − R⁻¹ Bᵀ ψ(t), ψ(t) = ∫_0^{τ_max} k(r) w(t − r) dr: state feedback plus a feed-forward of the
stored track over the preview window. The optimal cost is J* = W c(0−) = J_0 − W ∫_0^{τ_max} kᵀ S k dr: the cost
J_0 of the state feedback alone minus a finite preview integral. (Proof of the last step: with u = −K x + ũ the map
ũ ↦ signals of the optimal loop is R^{1/2} times an inner function — the full-information structure of Doyle,
Glover, Khargonekar & Francis 1989 — so J(ũ) = J* + E[(ũ − ũ*)ᵀ R (ũ − ũ*)] for every causal ũ.) Every integral is
over a finite interval of decaying exponentials: one matrix exponential per interval and Lyapunov solutions
(Van Loan 1978), no Padé, no sampling. The mean square of each signal comes from the optimal impulse response,
x(t) = Y e^{A_cᵀ (s_{i+1} − t)} κ_i + x̄_i + e^{A_c (t − s_i)} α_i on each interval (A_c Y + Y A_cᵀ = S), in closed
form.

**Realising the law.** The kernel grows with the lag, k(r) ∝ e^{−A_cᵀ r}: any finite-dimensional realisation with
point delays of ∫_0^τ e^{−A_cᵀ r} M w(t − r) dr has the unstable modes of −A_cᵀ, cancelled only by the exact delayed
input (the known problem of implementing distributed delays: Van Assche, Dambrine, Lafay & Richard 1999; Richard
2003) — no stable exact realisation exists, and with the coach's fastest closed-loop modes e^{|λ| τ} overflows.
:class:`PreviewFeedback` therefore stores the track as rail heights at taps ``spacing`` apart (a real preview
controller's shift register) and applies the kernel's average over each cell: a stable, causal controller that
:func:`railsusp_nb.close_loop`, :func:`railsusp_nb.stationary_rms` and :func:`railsusp_nb.simulate` take as they are,
whose cost exceeds J* by exactly W ∫ (k − k̃)ᵀ S (k − k̃) dr (the identity above), reported as
:attr:`CoachBound.controller_excess`; the cell average is the projection that makes it least, O(spacing²).

**The second method** (:func:`sampled_preview_cost`): the sampled shift-register LQ of Tomizuka and of Roh & Park —
the track velocity held over steps h (variance W/h), the state augmented with the last τ_max/h samples, the cost
discretised exactly (cross term included) and the discrete Riccati equation solved. It converges to J* at first
order in h (the zero-order hold of white noise), so two steps and Richardson's extrapolation check the bound.

SI units: m, m/s, m/s², N; multipliers q [s⁻⁴] on each end's E[defl²], r [(m/s²)²/N²] on each end's E[f²].
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
from scipy import linalg

from .. import _checks
from ..design import CoachRideQuality
from ..systems import LinearModel, delay_step, wheelset_delays
from ..threads import single_threaded
from ..units import display_property
from ..vehicle import CoachParams, RandomTrack, coach

__all__ = ["PREVIEW_SIGNALS", "PREVIEW_MULTIPLIERS", "TAP_SPACING", "PreviewFeedback", "CoachBound", "coach_bound",
           "preview_design", "sampled_preview_cost"]

#: The signals of the coach's cost: the body acceleration at the centre (reported, not weighted), on the floor above
#: each bogie (the objective, each with weight 1/2), and the secondary deflection and actuator force at each end (the
#: budgets, weighted by :data:`PREVIEW_MULTIPLIERS` in that order).
PREVIEW_SIGNALS = ("zdd_c", "zdd_front", "zdd_rear", "defl_front", "defl_rear", "f_act_front", "f_act_rear")
#: The multipliers, one per budget: q_front, q_rear [s⁻⁴] on E[defl²], r_front, r_rear [(m/s²)²/N²] on E[f²].
PREVIEW_MULTIPLIERS = ("q_front", "q_rear", "r_front", "r_rear")
#: The largest distance [m] between two stored track samples of :class:`PreviewFeedback` (the spacing used is the
#: largest divisor of every wheelset spacing at most this): 0.2 m puts the controller's excess over the bound for
#: MK III at 31 m/s at 5e−9 of the bound's Lagrangian at the passive coach's deflection and 5e−4 at q = 1e4 s⁻⁴
#: (about 2 mm); it falls as the spacing squared (1.3e−4 at 0.1 m).
TAP_SPACING = 0.2
_OBJECTIVE = np.array([0.0, 0.5, 0.5])
#: The equal deflection multipliers [s⁻⁴] scanned for a start, loose to tight; their deflections are the range of
#: budgets accepted. At the loose end the Lagrangian's two routes (value function, sum of mean squares) agree to
#: 3e−10 (MK III; 2e−8 at 1e−6, where Q and the cross term's N R⁻¹ Nᵀ nearly cancel, and no stabilising Schur
#: solution at 1e−8); its deflection, 37 mm r.m.s. for MK III at 31 m/s, is more than a secondary suspension travels.
_Q_SCAN = tuple(10.0 ** k for k in range(-4, 9))
_TOL = 1e-11          # |log(E[s²]/budget)| of every binding budget at the solution
_FLOOR = 1e-12        # a multiplier this far below its start has left the active set


@dataclass(frozen=True, eq=False)
class _Plant:
    """The coach ``model`` about its leading rail at ``speed`` (module docstring): A, B, a, g, e on its vehicle
    states; the forcing of an impulse (the jumps at the distinct delays ``s`` and the density on each interval
    between them); signal rows C, D of :data:`PREVIEW_SIGNALS`; the delays ``tau``."""

    model: LinearModel
    speed: float
    A: np.ndarray
    B: np.ndarray
    a: np.ndarray
    g: np.ndarray
    e: np.ndarray
    jumps: tuple[np.ndarray, ...]
    densities: tuple[np.ndarray, ...]
    C: np.ndarray
    D: np.ndarray
    tau: np.ndarray
    s: np.ndarray


@functools.lru_cache(maxsize=64)      # params are immutable; budget searches and fronts ask again
def _plant(params: CoachParams, speed: float) -> _Plant:
    model = coach(params)
    t = np.array([model.state_index(model.tracks[d]) for d in model.disturbances], dtype=int)
    v = np.setdiff1d(np.arange(len(model.states)), t)
    rows = [model.output_index(name) for name in PREVIEW_SIGNALS]
    # the cost's signals neither follow a rail nor see white noise directly: they live on the vehicle states alone
    if np.any(model.C[np.ix_(rows, t)] != 0.0) or np.any(model.H[rows] != 0.0):
        raise ValueError("the coach's floor accelerations, deflections and forces must not depend on the rails")
    tau = wheelset_delays(model, speed)
    s = np.unique(tau)
    A, g, e = model.A[np.ix_(v, v)], model.G[v], model.lift[v]
    a = model.A[np.ix_(v, t)]
    jumps = [g[:, tau == x].sum(axis=1) for x in s]
    jumps[0] = jumps[0] - e
    densities = tuple(-a[:, tau > x].sum(axis=1) for x in s[:-1])
    return _Plant(model=model, speed=speed, A=A, B=model.B[v], a=a, g=g, e=e, C=model.C[np.ix_(rows, v)],
                  D=model.D[rows], tau=tau, s=s, jumps=tuple(jumps), densities=densities)


def _weights(lam: np.ndarray) -> np.ndarray:
    return np.concatenate([_OBJECTIVE, lam])


@dataclass(frozen=True, eq=False)
class _Design:
    """The preview-LQ optimum at multipliers ``lam``: Riccati solution P, gain K, R, S = B R⁻¹ Bᵀ, the closed loop
    A_c, the kernel's (κ_i, k̄_i) on each interval, the Lagrangian's minimum ``J`` [its units: (m/s²)²] and without
    the feed-forward ``J0`` (``preview`` false: the state feedback alone, ``J`` = ``J0``), and the mean squares of
    :data:`PREVIEW_SIGNALS`."""

    lam: np.ndarray
    preview: bool
    J: float
    J0: float
    mean_squares: np.ndarray
    P: np.ndarray
    K: np.ndarray
    kappa: tuple[np.ndarray, ...]
    kbar: tuple[np.ndarray, ...]
    R: np.ndarray
    S: np.ndarray
    A_c: np.ndarray


def _gramian_difference(A: np.ndarray, x: np.ndarray, E: np.ndarray) -> np.ndarray:
    """∫_0^Δ e^{A r} x xᵀ e^{Aᵀ r} dr = Z − E Z Eᵀ with A Z + Z Aᵀ + x xᵀ = 0 and E = e^{AΔ} (A stable)."""
    Z = linalg.solve_continuous_lyapunov(A, -np.outer(x, x))
    return Z - E @ Z @ E.T


def _design(plant: _Plant, lam: np.ndarray, intensity: float, preview: bool = True) -> _Design:
    """The optimum at ``lam`` (module docstring); with ``preview`` false the state feedback u = −K x alone, its
    kernel zero and its mean squares those of the real coach under it. ``ValueError`` if the Riccati equation has no
    stabilising solution there."""
    w = _weights(lam)
    A, B, C, D = plant.A, plant.B, plant.C, plant.D
    Q, N, R = C.T @ (w[:, None] * C), C.T @ (w[:, None] * D), D.T @ (w[:, None] * D)
    try:
        P = linalg.solve_continuous_are(A, B, Q, R, s=N)
    except (linalg.LinAlgError, ValueError) as error:
        raise ValueError(f"no stabilising Riccati solution at multipliers {lam.tolist()} ({error})") from None
    K = np.linalg.solve(R, B.T @ P + N.T)
    for _ in range(2):
        # Newton–Kleinman steps (Kleinman 1968) take the Schur solution's ~1e−10 to the Lyapunov solver's round-off
        A_c = A - B @ K
        P = linalg.solve_continuous_lyapunov(A_c.T, -(Q - N @ K - K.T @ N.T + K.T @ R @ K))
        P = 0.5 * (P + P.T)
        K = np.linalg.solve(R, B.T @ P + N.T)
    A_c = A - B @ K
    poles = np.linalg.eigvals(A_c)
    if not np.all(np.isfinite(P)) or poles.real.max() >= 0.0:
        raise ValueError(f"the Riccati solution at multipliers {lam.tolist()} does not stabilise the coach")
    n = A.shape[0]
    S = B @ np.linalg.solve(R, B.T)
    F = A_c.T
    X = linalg.solve_continuous_lyapunov(A_c, -S)
    s = plant.s
    kappa, kbar = [None] * (len(s) - 1), [None] * (len(s) - 1)
    k, c, benefit = np.zeros(n), 0.0, 0.0
    for i in range(len(s) - 1, 0, -1):             # backward in time: the value function's k and c
        m = plant.jumps[i]
        c += m @ P @ m + 2.0 * k @ m
        k = k + P @ m
        rho, span = plant.densities[i - 1], s[i] - s[i - 1]
        kb = -np.linalg.solve(F, P @ rho)
        kap = k - kb
        E = linalg.expm(F * span)
        Ek = E @ kap
        int_k = np.linalg.solve(F, Ek - kap)        # ∫_0^Δ e^{Fq} dq κ
        kSk = kap @ X @ kap - Ek @ X @ Ek + 2.0 * kb @ S @ int_k + span * kb @ S @ kb
        c += 2.0 * rho @ (int_k + span * kb) - kSk
        benefit += kSk
        kappa[i - 1], kbar[i - 1] = kap, kb
        k = Ek + kb
    m = plant.jumps[0]
    c += m @ P @ m + 2.0 * k @ m
    J0 = float(intensity * (c + benefit))
    if not preview:
        # without memory the law keeps the kernel's constant parts k̄_i: a gain on the rail differences d_j now
        kappa = [np.zeros(n)] * len(kappa)
        mean_squares = intensity * _energies(plant, K, R, S, X, A_c, kappa, kbar)
        return _Design(lam=lam, preview=False, P=P, K=K, R=R, S=S, A_c=A_c, kappa=tuple(kappa), kbar=tuple(kbar),
                       J=float(w @ mean_squares), J0=J0, mean_squares=mean_squares)
    energies = _energies(plant, K, R, S, X, A_c, kappa, kbar)
    return _Design(lam=lam, preview=True, P=P, K=K, R=R, S=S, A_c=A_c, kappa=tuple(kappa), kbar=tuple(kbar),
                   J=float(intensity * c), J0=J0, mean_squares=intensity * energies)


def _energies(plant: _Plant, K: np.ndarray, R: np.ndarray, S: np.ndarray, X: np.ndarray, A_c: np.ndarray,
              kappa: list, kbar: list) -> np.ndarray:
    """∫_0^∞ s_k(t)² dt of every signal's optimal impulse response (module docstring): on each interval the
    response is a constant plus a mode decaying forward from its start plus one decaying backward from its end, so
    every square and cross term is a Lyapunov difference or a Van Loan block of two stable matrices."""
    n = A_c.shape[0]
    F = A_c.T
    E_rows = plant.C - plant.D @ K                 # the signals' rows on the state with u = −K x
    feed = plant.D @ np.linalg.solve(R, plant.B.T)  # … and on k through the feed-forward −R⁻¹Bᵀk
    M1 = -E_rows @ X - feed                        # on the backward mode (Y = −X)
    x = plant.jumps[0].copy()
    total = np.zeros(E_rows.shape[0])
    block = np.zeros((2 * n, 2 * n))
    for i, (kap, kb) in enumerate(zip(kappa, kbar)):
        rho, span = plant.densities[i], plant.s[i + 1] - plant.s[i]
        EF = linalg.expm(F * span)
        EA = EF.T
        xbar = np.linalg.solve(A_c, S @ kb - rho)
        alpha = x + X @ EF @ kap - xbar
        gamma = E_rows @ xbar - feed @ kb
        back = np.einsum("ij,jk,ik->i", M1, _gramian_difference(F, kap, EF), M1)
        forward = np.einsum("ij,jk,ik->i", E_rows, _gramian_difference(A_c, alpha, EA), E_rows)
        block[:n, :n], block[:n, n:], block[n:, n:] = F, np.outer(kap, alpha), A_c.T
        cross = np.einsum("ij,jk,ik->i", M1, linalg.expm(block * span)[:n, n:], E_rows)
        linear = M1 @ np.linalg.solve(F, (EF - np.eye(n)) @ kap) + E_rows @ np.linalg.solve(A_c, (EA - np.eye(n))
                                                                                          @ alpha)
        total += back + forward + 2.0 * cross + 2.0 * gamma * linear + gamma**2 * span
        x = -X @ kap + xbar + EA @ alpha + plant.jumps[i + 1]
    Z = linalg.solve_continuous_lyapunov(A_c, -np.outer(x, x))
    return total + np.einsum("ij,jk,ik->i", E_rows, Z, E_rows)


@dataclass(frozen=True, eq=False)
class PreviewFeedback:
    """Full-state feedback with wheelbase preview on the coach ``params`` at ``speed`` [m/s]: the forces
    ``f_act_front``, ``f_act_rear`` [N] are ``−K x + tap_gains · z_taps`` with x the coach's vehicle states relative
    to the leading rail (:attr:`states`, SI units) and z_taps the rail heights [m] stored at ``spacing`` [m]
    intervals behind the leading wheelset, from 0 to the last wheelset's distance (the gains on them sum to zero:
    only the track's shape acts). Built by :func:`coach_bound` (module docstring, *Realising the law*).

    Its :meth:`realisation` measures nothing from the coach: it knows the state as an exact copy of the coach's
    equations driven by the stored track and by its own forces (the coach's wheelsets run over the taps at their
    distances), which in exact arithmetic is the state — the idealisation of knowing every state. It is a
    controller like any other (:class:`railsusp_nb.Controller`) for ``coach(params)`` run at ``speed``."""

    K: np.ndarray
    tap_gains: np.ndarray
    spacing: float
    params: CoachParams
    speed: float

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        _checks.instance("params", self.params, CoachParams, "a CoachParams, e.g. railsusp_nb.MK3_COACH")
        object.__setattr__(self, "speed", _checks.speed("speed", self.speed))
        object.__setattr__(self, "spacing", _checks.positive("spacing", self.spacing, "m"))
        plant = coach(self.params)
        n = len(plant.states) - len(plant.tracks)
        K = _checks.array("K", self.K, ndim=2, unit="(SI gains: N/m, N*s/m, ...)")
        if K.shape != (len(plant.inputs), n):
            raise ValueError(f"K has shape {K.shape}; valid: {(len(plant.inputs), n)}, one row per actuator "
                             f"{plant.inputs} and one column per vehicle state")
        x = np.array([plant.positions[d] for d in plant.disturbances])
        taps = (x.max() - x) / self.spacing
        if np.abs(taps - np.rint(taps)).max() > 1e-9 * max(1.0, taps.max()):
            raise ValueError(f"spacing = {self.spacing!r} m does not divide the wheelset distances "
                             f"{(x.max() - x).tolist()} m; valid: a common divisor of them")
        gains = _checks.array("tap_gains", self.tap_gains, ndim=2, unit="N/m")
        shape = (len(plant.inputs), int(round(taps.max())) + 1)
        if gains.shape != shape:
            raise ValueError(f"tap_gains has shape {gains.shape}; valid: {shape}, one column per stored rail height")
        for value in (K, gains):
            value.setflags(write=False)
        object.__setattr__(self, "K", K)
        object.__setattr__(self, "tap_gains", gains)

    @property
    def states(self) -> tuple[str, ...]:
        """What the columns of ``K`` multiply: the coach's vehicle states, each relative to the leading rail if a
        displacement (its lift)."""
        plant = coach(self.params)
        return tuple(name for name in plant.states if name not in plant.tracks.values())

    def realisation(self) -> LinearModel:
        """The controller as a block with no measured input, driving ``f_act_front``, ``f_act_rear``: states the
        copy of the coach (``<state>_copy``, role ``"controller"``) and the stored rail heights (track states: the
        coach's own ``z_t…`` at the wheelsets' distances, ``z_stored_<k>`` between them), each integrating the rail
        velocity at its distance. Built once: the controller is immutable."""
        return self._realisation

    @functools.cached_property
    def _realisation(self) -> LinearModel:
        plant = coach(self.params)
        track_states = set(plant.tracks.values())
        v = [i for i, name in enumerate(plant.states) if name not in track_states]
        x = {d: plant.positions[d] for d in plant.disturbances}
        lead = max(x.values())
        taps = self.tap_gains.shape[1]
        by_tap = {int(round((lead - x[d]) / self.spacing)): d for d in plant.disturbances}
        disturbances = tuple(by_tap.get(k, f"zd_stored_{k}") for k in range(taps))
        tap_states = tuple(plant.tracks[by_tap[k]] if k in by_tap else f"z_stored_{k}" for k in range(taps))
        n, m = len(v), len(plant.inputs)
        column = {name: k for k, name in enumerate(tap_states)}
        # the copy's coupling to the rails: the coach's columns on its track states, at the taps that are wheelsets
        Ar = np.zeros((n, taps))
        Gr = np.zeros((n, taps))
        for d in plant.disturbances:
            k = column[plant.tracks[d]]
            Ar[:, k] = plant.A[v, plant.state_index(plant.tracks[d])]
            Gr[:, k] = plant.G[v, plant.disturbances.index(d)]
        e = plant.lift[v]
        # u = −K (x̂ − z_lead e) + gains · z: lifting everything with the rails changes no force
        Cr = self.tap_gains.copy()
        Cr[:, 0] += self.K @ e
        Bu = plant.B[v]
        A = np.zeros((n + taps, n + taps))
        A[:n, :n] = plant.A[np.ix_(v, v)] - Bu @ self.K
        A[:n, n:] = Ar + Bu @ Cr
        G = np.zeros((n + taps, taps))
        G[:n] = Gr
        G[n:] = np.eye(taps)
        return LinearModel(
            A=A, B=np.zeros((n + taps, 0)), G=G, C=np.hstack([-self.K, Cr]), D=np.zeros((m, 0)), H=np.zeros((m, taps)),
            states=tuple(f"{plant.states[i]}_copy" for i in v) + tap_states, inputs=(), disturbances=disturbances,
            outputs=plant.inputs, roles=("controller",) * n + ("track",) * taps,
            owners=("preview copy",) * n + tuple(f"stored track {k}" for k in range(taps)),
            lift=np.concatenate([e, np.ones(taps)]), tracks=dict(zip(disturbances, tap_states)),
            labels={"preview copy": "the preview controller's copy of the coach"},
            positions={d: x.get(d, lead - k * self.spacing) for k, d in enumerate(disturbances)})


@dataclass(frozen=True, eq=False, kw_only=True)
class CoachBound(CoachRideQuality):
    """The coach's H2 bound with wheelbase preview (module docstring), SI units: the fields of
    :class:`railsusp_nb.CoachRideQuality` (accelerations at the centre and above each bogie, each end's deflection
    and force, with their display units ``acc_front_pct_g``, ``defl_rear_mm``, ``force_front_kN`` …) for the
    optimal law, and ``acc`` [m/s²] = √((E[z̈_front²] + E[z̈_rear²])/2), the objective (``acc_pct_g``).

    ``multipliers`` maps :data:`PREVIEW_MULTIPLIERS` to their values; ``active`` names the budgets that bind
    (``"defl_front"``, ``"defl_rear"``, ``"force_front"``, ``"force_rear"``; held with equality to 1e−11 in log mean
    square); ``preview`` says whether the law uses the stored track (``coach_bound(..., preview=False)`` is the
    reference without it); ``lagrangian`` [(m/s²)²] is the Lagrangian at the multipliers, the cost the second method
    checks; ``controller`` is the realisable law (:class:`PreviewFeedback`) and ``controller_excess`` the relative amount
    by which its Lagrangian exceeds ``lagrangian`` (exact: module docstring); ``poles`` the eigenvalues of A − B K."""

    acc: float
    multipliers: dict[str, float]
    active: tuple[str, ...]
    preview: bool
    lagrangian: float
    controller: PreviewFeedback = field(repr=False)
    controller_excess: float
    poles: np.ndarray = field(repr=False)

    acc_pct_g = display_property("acc", "%g")


def _spacing(plant: _Plant) -> float:
    """The tap spacing [m]: the largest divisor of every wheelset distance at most :data:`TAP_SPACING`."""
    return delay_step(plant.model, plant.speed, TAP_SPACING / plant.speed) * plant.speed


def _controller(plant: _Plant, design: _Design, params: CoachParams, intensity: float
                ) -> tuple[PreviewFeedback, float]:
    """The realisable law of ``design`` (module docstring): the kernel averaged over each cell between taps, and its
    excess Lagrangian W ∫ (k − k̃)ᵀ S (k − k̃) dr relative to the bound's (by the projection's orthogonality, the
    kernel's energy less the cells')."""
    spacing = _spacing(plant)
    step = spacing / plant.speed
    F, S = design.A_c.T, design.S
    n = F.shape[0]
    cells, energy, kept = [], 0.0, 0.0
    X = linalg.solve_continuous_lyapunov(design.A_c, -S)
    for i, (kap, kb) in enumerate(zip(design.kappa, design.kbar)):
        span = plant.s[i + 1] - plant.s[i]
        count = int(round(span / step))
        E = linalg.expm(F * step)
        mean = np.linalg.solve(F, (E - np.eye(n)) @ kap) / step      # cell average of e^{Fq} κ over q in [0, step]
        averages = []
        for _ in range(count):                    # cells from the interval's end (q = s_{i+1} − r) backwards
            averages.append(mean + kb)
            mean = E @ mean
        cells += averages[::-1]                   # in order of lag
        Eend = linalg.expm(F * span)
        int_k = np.linalg.solve(F, (Eend - np.eye(n)) @ kap)
        energy += kap @ X @ kap - (Eend @ kap) @ X @ (Eend @ kap) + 2.0 * kb @ S @ int_k + span * kb @ S @ kb
        kept += step * sum(c @ S @ c for c in averages)
    feed = -np.linalg.solve(design.R, plant.B.T) @ np.array(cells).T        # actuators x cells, on ∫_cell w
    gains = np.zeros((feed.shape[0], feed.shape[1] + 1))
    gains[:, :-1] += feed                         # ∫_cell w = z(lag r_c) − z(lag r_{c+1})
    gains[:, 1:] -= feed
    controller = PreviewFeedback(K=design.K, tap_gains=gains, spacing=spacing, params=params, speed=plant.speed)
    return controller, float(intensity * (energy - kept) / design.J)


def _result(plant: _Plant, design: _Design, params: CoachParams, intensity: float, active: tuple[str, ...]
            ) -> CoachBound:
    rms = dict(zip(PREVIEW_SIGNALS, np.sqrt(design.mean_squares).tolist()))
    controller, excess = _controller(plant, design, params, intensity)
    return CoachBound(acc_centre=rms["zdd_c"], acc_front=rms["zdd_front"], acc_rear=rms["zdd_rear"],
                      defl_front=rms["defl_front"], defl_rear=rms["defl_rear"], force_front=rms["f_act_front"],
                      force_rear=rms["f_act_rear"], weighting=None,
                      acc=math.sqrt(0.5 * (design.mean_squares[1] + design.mean_squares[2])),
                      multipliers=dict(zip(PREVIEW_MULTIPLIERS, design.lam.tolist())), active=active,
                      preview=design.preview, lagrangian=design.J, controller=controller, controller_excess=excess,
                      poles=np.linalg.eigvals(design.A_c))


def _arguments(params: object, track: object) -> None:
    __tracebackhide__ = True
    _checks.instance("params", params, CoachParams, "a CoachParams, e.g. railsusp_nb.MK3_COACH")
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")


def _multipliers(value: object) -> np.ndarray:
    __tracebackhide__ = True
    if not isinstance(value, dict) or set(value) - set(PREVIEW_MULTIPLIERS):
        raise TypeError(f"multipliers = {value!r:.80} is not a dict with keys among {PREVIEW_MULTIPLIERS}; valid: a "
                        "dict such as {'q_front': 1.0, 'q_rear': 1.0}")
    lam = np.array([_checks.non_negative(f"multipliers[{k!r}]", value.get(k, 0.0),
                                         "s^-4" if k.startswith("q") else "(m/s^2)^2/N^2")
                    for k in PREVIEW_MULTIPLIERS])
    if not (lam[0] > 0.0 or lam[2] > 0.0) or not (lam[1] > 0.0 or lam[3] > 0.0):
        raise ValueError(f"multipliers = {value!r}: each end needs a positive deflection or force multiplier (without "
                         "either the controller cancels the air spring and the body drifts at no cost); valid: "
                         "q_front or r_front > 0 and q_rear or r_rear > 0")
    return lam


@single_threaded
def preview_design(params: CoachParams, track: RandomTrack, multipliers: dict[str, float], *, preview: bool = True
                   ) -> CoachBound:
    """The preview-LQ optimum (module docstring) of the coach ``params`` on ``track`` at fixed ``multipliers``
    (keys of :data:`PREVIEW_MULTIPLIERS`, missing ones 0), with no budget: a point of the bound's front
    (``preview=False``: of the reference without memory, as in :func:`coach_bound`). ``active`` is empty.
    ``ValueError`` naming a bad multiplier, or if the Riccati equation has no stabilising solution."""
    __tracebackhide__ = True
    _arguments(params, track)
    lam = _multipliers(multipliers)
    plant = _plant(params, track.speed)
    preview = _checks.instance("preview", preview, bool, "True or False")
    return _result(plant, _design(plant, lam, track.intensity, preview), params, track.intensity, ())


_BUDGET_NAMES = ("defl_front", "defl_rear", "force_front", "force_rear")


def _solve(plant: _Plant, W: float, budgets: dict[int, float], lam0: np.ndarray, preview: bool) -> _Design:
    """Newton's method on s = log λ of the binding budgets ``budgets`` (index of :data:`PREVIEW_MULTIPLIERS` → mean
    square), the others held at ``lam0``: F(s) = log E[s_k²] − log budget_k with a forward-difference Jacobian
    (step 1e−6 in s) and a backtracking line search on |F|. Converged at |F| < 1e−11, or at the round-off floor
    (a step that does not halve a residual below 1e−8). A multiplier driven below 1e−12 of its start, or one whose
    budget holds with room (1e−3 in log) while the Newton step would cut it by e² and the other budget of its end
    binds, raises :class:`_Inactive` naming
    it: that budget does not bind."""
    keys = sorted(budgets)
    target = np.log([budgets[k] for k in keys])
    lam = lam0.copy()

    def at(s: np.ndarray) -> tuple[_Design, np.ndarray]:
        trial = lam.copy()
        trial[keys] = np.exp(s)
        d = _design(plant, trial, W, preview)
        return d, np.log(d.mean_squares[3 + np.array(keys)]) - target

    s = np.log(lam[keys])
    start = s.copy()
    design, F = at(s)
    for _ in range(60):
        if np.abs(F).max() < _TOL:
            return design
        h = 1e-6
        J = np.empty((len(keys), len(keys)))
        for j in range(len(keys)):
            e = np.zeros(len(keys))
            e[j] = h
            J[:, j] = (at(s + e)[1] - F) / h
        try:
            step = -np.linalg.solve(J, F)
        except np.linalg.LinAlgError:
            raise ValueError("the budgets' Jacobian is singular: the budgets cannot be met together") from None
        # a budget well inside its limit whose multiplier Newton would cut by e², at an end whose other budget binds
        # (an end with neither multiplier has no regular LQ problem)
        partnered = np.array([(k + 2) % 4 in keys for k in keys])
        leaving = np.flatnonzero((F < -1e-3) & (step < -2.0) & partnered)
        if leaving.size:
            raise _Inactive(keys[int(leaving[0])])
        step *= min(1.0, 3.0 / np.abs(step).max())     # at most a factor e³ per multiplier and step
        for _ in range(30):
            try:
                trial_design, trial_F = at(s + step)
            except ValueError:
                step *= 0.5
                continue
            if np.abs(trial_F).max() < np.abs(F).max() or np.abs(step).max() < 1e-12:
                break
            step *= 0.5
        else:
            raise ValueError("the multiplier search stalled: no step reduces the budgets' residual")
        if np.abs(F).max() < 1e-8 and np.abs(trial_F).max() > 0.5 * np.abs(F).max():
            return design           # the round-off floor: a Newton step no longer halves the residual
        s = s + step
        design, F = trial_design, trial_F
        low = np.flatnonzero(s < start + math.log(_FLOOR))
        if low.size:
            raise _Inactive(keys[int(low[0])])
    if np.abs(F).max() < 1e-8:          # the round-off floor of the mean squares' logarithms
        return design
    raise ValueError(f"the multiplier search did not converge (log residual {np.abs(F).max():.3g})")


class _Inactive(ValueError):
    def __init__(self, index: int) -> None:
        super().__init__(f"budget {_BUDGET_NAMES[index]} does not bind")
        self.index = index


def _start(plant: _Plant, W: float, defl_ms: float, preview: bool) -> float:
    """Equal deflection multipliers q [s⁻⁴] whose larger end deflection is near the budget: the scan of
    :data:`_Q_SCAN` interpolated in log–log. ``ValueError`` naming ``defl_rms`` and the range if it is outside."""
    __tracebackhide__ = True
    scanned = []
    for q in _Q_SCAN:
        d = _design(plant, np.array([q, q, 0.0, 0.0]), W, preview)
        scanned.append((math.log(q), math.log(max(d.mean_squares[3], d.mean_squares[4]))))
    target = math.log(defl_ms)
    for (a, fa), (b, fb) in zip(scanned[:-1], scanned[1:]):
        if fa >= target >= fb:
            return math.exp(a + (b - a) * (fa - target) / (fa - fb))
    loose, tight = (math.sqrt(math.exp(scanned[k][1])) for k in (0, -1))
    raise ValueError(f"defl_rms = {math.sqrt(defl_ms)!r} m is out of range; valid range: {tight:.4g} to {loose:.4g} m "
                     f"(the larger end deflection of the preview bound at q = {_Q_SCAN[-1]:g} to {_Q_SCAN[0]:g} s^-4 "
                     "at each end, where the Riccati solution is reliable; a looser budget is more than any secondary "
                     "suspension travels)")


@single_threaded
def coach_bound(params: CoachParams, track: RandomTrack, defl_rms: float, force_rms: float | None = None, *,
                preview: bool = True) -> CoachBound:
    """The H2 bound with wheelbase preview (module docstring): the least (E[z̈_front²] + E[z̈_rear²])/2 over all
    causal controllers that know the coach's state and the track its leading wheelset has run over, on ``track`` at
    its speed, with each end's r.m.s. secondary deflection <= ``defl_rms`` [m] and, if given, each end's r.m.s.
    actuator force <= ``force_rms`` [N]; actuators at each end between body and bogie (``f_act_front``,
    ``f_act_rear``, those of :class:`railsusp_nb.Skyhook` on a coach). Returns a :class:`CoachBound` with the
    realisable law.

    ``preview=False`` gives the reference without memory of the track, against which preview is worth something:
    the LQ law that knows the coach's whole state now — its vehicle states and the rail height under every
    wheelset — designed as if the four rails were independent random walks: u = −K x − R⁻¹Bᵀ P_d d with the same
    Riccati gain K and, on the rail differences d_j, the optimal gain of a constant disturbance,
    A_cᵀ P_d + P a = 0 (the kernel's constant parts k̄_i alone: module docstring), its multipliers searched so that
    the real coach, every wheelset delayed exactly, meets the same budgets. Its :attr:`CoachBound.controller` has
    gains on the wheelsets' taps only. It is the quarter car's bound (:func:`railsusp_nb.h2_bound`) made on each
    wheelset's own rail — what a design that ignores the wheelbase does — and bounds nothing: the difference from
    the bound is what such a design leaves of the wheelbase's worth.

    ``defl_rms`` must lie between the larger end deflections of the bound at equal multipliers q = 1e8 and 1e−4 s⁻⁴
    (where the Riccati solution is reliable; with preview, for MK III at 31 m/s on the default track 9.5 µm to 37 mm).
    A budget that cannot bind — a force budget above the design's force without it, one end's deflection budget
    looser than its force budget allows — gives the design without it (:attr:`CoachBound.active` names those that
    bind). The multipliers are found by Newton's method on the binding budgets. Raises ``TypeError``/``ValueError`` naming a
    bad argument, its value and the valid range, ``ValueError`` if no design meets the budgets together.

    >>> import railsusp_nb as rs
    >>> track = rs.RandomTrack(2.5e-7, 31.0)
    >>> passive = rs.ride_quality(rs.MK3_COACH, None, track)
    >>> b = rs.coach_bound(rs.MK3_COACH, track, defl_rms=max(passive.defl_front, passive.defl_rear))
    >>> print(f"{b.acc_front_pct_g:.3f} / {b.acc_rear_pct_g:.3f} %g at {b.defl_front_mm:.2f} / {b.defl_rear_mm:.2f} mm")
    0.071 / 0.041 %g at 12.60 / 12.60 mm
    """
    __tracebackhide__ = True
    _arguments(params, track)
    preview = _checks.instance("preview", preview, bool, "True or False")
    defl = _checks.positive("defl_rms", defl_rms, "m")
    force = None if force_rms is None else _checks.positive("force_rms", force_rms, "N (or None: no budget)")
    plant = _plant(params, track.speed)
    W = track.intensity
    q0 = _start(plant, W, defl * defl, preview)
    limits = {0: defl * defl, 1: defl * defl}
    if force is not None:
        limits.update({2: force * force, 3: force * force})
    budgets = {0: limits[0], 1: limits[1]}
    lam = np.array([q0, q0, 0.0, 0.0])
    for _ in range(8):                  # the active set: each budget in or out a few times at most
        try:
            design = _solve(plant, W, budgets, lam, preview)
        except _Inactive as inactive:
            del budgets[inactive.index]
            lam[inactive.index] = 0.0
            continue
        except ValueError as error:
            if force is None:
                raise
            raise ValueError(f"force_rms = {force_rms!r} N with defl_rms = {defl_rms!r} m: no design meets both "
                             f"budgets at both ends ({error}); valid: a larger force_rms or a looser "
                             "defl_rms") from None
        lam = design.lam.copy()
        violated = [k for k in limits if k not in budgets and design.mean_squares[3 + k] > limits[k] * (1.0 + 1e-10)]
        if not violated:
            return _result(plant, design, params, W, tuple(_BUDGET_NAMES[k] for k in sorted(budgets)))
        for k in violated:
            budgets[k] = limits[k]
            lam[k] = q0 if k < 2 else 0.1 * design.J / limits[k]
    raise ValueError(f"force_rms = {force_rms!r} N with defl_rms = {defl_rms!r} m: the search for the budgets that "
                     "bind did not settle; valid: budgets that some controller meets together, e.g. a larger "
                     "force_rms")


@single_threaded
def sampled_preview_cost(params: CoachParams, track: RandomTrack, multipliers: dict[str, float], step: float
                         ) -> float:
    """The second method (module docstring): the least Lagrangian [(m/s²)²] at ``multipliers`` of the sampled
    shift-register LQ problem with time step ``step`` [s] — a divisor of every wheelset delay at ``track.speed``
    (:func:`railsusp_nb.delay_step` gives one), at most 10 ms. The leading rail velocity is held over each step
    (variance W/step), the state is the coach's relative to the leading rail plus the last τ_max/step samples (the
    rail differences d_j are sums of them), the cost over a step is integrated exactly (Van Loan 1978: the
    quadratic form of the state, the forces and the held samples, cross terms included) and the discrete Riccati
    equation of the augmented system is solved (:func:`scipy.linalg.solve_discrete_are`); the sample entering during
    the step is unknown to the controller. Converges to the bound's Lagrangian as the step falls, at first order.
    Its cost grows as (τ_max/step)³: 0.5 s at 6.5 ms, 10 s at 1.6 ms for MK III at 31 m/s."""
    __tracebackhide__ = True
    _arguments(params, track)
    lam = _multipliers(multipliers)
    h = _checks.within("step", step, 1e-5, 1e-2, "s")
    plant = _plant(params, track.speed)
    taus = plant.tau
    shifts = np.rint(taus / h).astype(int)
    if np.abs(taus - shifts * h).max() > 1e-9 * h:
        raise ValueError(f"step = {step!r} s does not divide the wheelset delays {taus.tolist()} s; valid: a divisor "
                         "of every delay, e.g. railsusp_nb.delay_step(railsusp_nb.coach(params), track.speed, 5e-3)")
    order = np.argsort(shifts)
    if shifts[order[0]] != 0 or np.any(shifts[order[1:]] == 0):
        raise ValueError("the leading wheelset must be the only one at delay 0")
    A, B, a, g, e = plant.A, plant.B, plant.a, plant.g, plant.e
    lead, rear = order[0], order[1:]
    n, nu, q = A.shape[0], B.shape[1], len(rear)
    N = int(shifts.max())
    # over one step: y = (x, u, w_k, ζ_j, d_j(kh), r_j) with r_j = ∫ (ζ_j − w_k) the ramp of d_j within the step
    iu, iw = n, n + nu
    iz, idd, ir = iw + 1, iw + 1 + q, iw + 1 + 2 * q
    ny = ir + q
    M = np.zeros((ny, ny))
    M[:n, :n], M[:n, iu:iw] = A, B
    M[:n, iw] = g[:, lead] - e
    M[:n, iz:idd] = g[:, rear]
    M[:n, idd:ir] = a[:, rear]
    M[:n, ir:] = a[:, rear]
    M[ir:, iz:idd] = np.eye(q)
    M[ir:, iw] = -1.0
    w = _weights(lam)
    Cy = np.zeros((plant.C.shape[0], ny))
    Cy[:, :n], Cy[:, iu:iw] = plant.C, plant.D
    van_loan = np.zeros((2 * ny, 2 * ny))
    van_loan[:ny, :ny], van_loan[:ny, ny:], van_loan[ny:, ny:] = -M.T, Cy.T @ (w[:, None] * Cy), M
    E = linalg.expm(van_loan * h)
    Phi = E[ny:, ny:]
    Qd = Phi.T @ E[:ny, ny:]
    Qd = 0.5 * (Qd + Qd.T)
    # the augmented state X = (x, w_{k−1}, …, w_{k−N}) and y at the start of a step from X, u_k and w_k
    T, Tu, Tw = np.zeros((ny, n + N)), np.zeros((ny, nu)), np.zeros(ny)
    T[:n, :n], Tu[iu:iw], Tw[iw] = np.eye(n), np.eye(nu), 1.0
    for j, wheelset in enumerate(rear):
        T[iz + j, n + shifts[wheelset] - 1] = 1.0
        T[idd + j, n:n + shifts[wheelset]] = -h
    Ad, Bd, Gd = np.zeros((n + N, n + N)), np.zeros((n + N, nu)), np.zeros(n + N)
    Ad[:n], Bd[:n], Gd[:n] = Phi[:n] @ T, Phi[:n] @ Tu, Phi[:n] @ Tw
    Ad[n + 1:, n:n + N - 1] = np.eye(N - 1)
    Gd[n] = 1.0
    P = linalg.solve_discrete_are(Ad, Bd, T.T @ Qd @ T, Tu.T @ Qd @ Tu, s=T.T @ Qd @ Tu)
    # per step: the new sample's variance W/h through the value function and through the step's own cost
    return float(track.intensity / h * (Gd @ P @ Gd + Tw @ Qd @ Tw) / h)
