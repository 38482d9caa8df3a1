"""Linear analysis of a model: its modes, frequency responses and output spectra.

**Naming a mode by where it lives.** The largest entry of an eigenvector depends on the units of the states (a
displacement in m beside a velocity in m/s) and misnames modes when two coordinates are stiffly coupled. Instead,
each eigenvalue λᵢ gets the *participation factor* of every state k, pₖᵢ = |vₖᵢ wᵢₖ| / Σₖ |vₖᵢ wᵢₖ| (v right,
w left eigenvectors, W = V⁻¹; Pérez-Arriaga, Verghese & Schweppe 1982), which does not depend on how the states
are scaled and sums to 1; summed over the states of one owner (a body's displacement and velocity, a node, a
controller's states) it says how much of the mode lives there. Modes are then assigned to owners, each owner taking
at most as many eigenvalues as it has states (a complex pair two of one owner), by the assignment with the largest
total participation (a small integer program, solved exactly) — so that for the passive vehicle every coordinate's
mode appears exactly once, and in a strongly mixed closed loop no mode is pushed onto an owner it hardly lives in
because a stronger claim came first. Where the state count still forces a mode onto an owner with under half of the
mode's largest share, the mode says where it mostly lives (:attr:`Mode.mostly`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from collections.abc import Mapping
from types import MappingProxyType

import numpy as np
from scipy import optimize

from . import _checks
from .model import LinearModel
from .threads import single_threaded
from .track import RandomTrack
from .wheelbase import wheelset_delays

__all__ = ["Mode", "modes", "frequency_response", "track_response", "output_psd"]

# an eigenvalue of magnitude below this fraction of the largest is a rigid-body (integrator) mode: its computed
# value is round-off of either sign
_RIGID = 1e-12
# frequencies per batched solve of track_response
_CHUNK = 2048


@dataclass(frozen=True)
class Mode:
    """One eigenvalue (or complex-conjugate pair) of a model's ``A``.

    ``kind``: ``"oscillatory"`` (a complex pair: ``natural_hz`` = |λ|/2π, ``damping`` = −Re λ/|λ|, ``damped_hz`` =
    |Im λ|/2π), ``"real"`` (a real pole: ``time_constant`` = −1/λ [s], negative if it grows, and ``natural_hz`` =
    |λ|/2π its corner frequency) or ``"rigid"`` (λ = 0: a rigid translation with the rail, an integrator, not a
    vibration). ``damping``, ``damped_hz`` and ``time_constant`` are ``None`` where they do not apply — never NaN.
    ``owner`` is where the mode lives (see the module docstring), ``label`` its description, ``participation``
    the share of each owner (summing to 1); ``mostly`` the label of the owner with the largest share when the mode's
    own owner has under half of that (a strongly mixed mode, named after an owner it shares: ``describe`` says so),
    else ``None``."""

    eigenvalue: complex
    kind: str
    owner: str
    label: str
    participation: Mapping[str, float]
    mostly: str | None = None

    @property
    def natural_hz(self) -> float:
        """|λ|/2π [Hz]: the natural frequency of an oscillatory mode, the corner frequency of a real pole, 0 for a
        rigid mode."""
        return 0.0 if self.kind == "rigid" else abs(self.eigenvalue) / (2 * math.pi)

    @property
    def damping(self) -> float | None:
        """Damping ratio −Re λ/|λ| of an oscillatory mode (negative if it grows); ``None`` otherwise."""
        return -self.eigenvalue.real / abs(self.eigenvalue) if self.kind == "oscillatory" else None

    @property
    def damped_hz(self) -> float | None:
        """Damped frequency |Im λ|/2π [Hz] of an oscillatory mode; ``None`` otherwise."""
        return abs(self.eigenvalue.imag) / (2 * math.pi) if self.kind == "oscillatory" else None

    @property
    def time_constant(self) -> float | None:
        """−1/λ [s] of a real pole (negative: the mode grows); ``None`` otherwise."""
        return -1.0 / self.eigenvalue.real if self.kind == "real" else None

    @property
    def oscillatory(self) -> bool:
        return self.kind == "oscillatory"

    @property
    def stable(self) -> bool:
        """True if the mode decays (a rigid mode neither decays nor grows: False)."""
        return self.kind != "rigid" and self.eigenvalue.real < 0

    def describe(self) -> str:
        """One line: what the mode is, in words and numbers (fixed precision)."""
        if self.kind == "rigid":
            return f"{self.label}: rigid translation with the rail (eigenvalue 0, an integrator)"
        mixed = "" if self.mostly is None else f"; lives mostly in the {self.mostly} ({self._largest:.0%})"
        if self.kind == "real":
            tau = self.time_constant
            growth = "decays" if tau > 0 else "GROWS"
            span = f"{abs(tau):.2f} s" if abs(tau) >= 1.0 else f"{1e3 * abs(tau):.1f} ms"
            return (f"{self.label}: real pole, {growth} with time constant {span} "
                    f"(corner frequency {self.natural_hz:.3f} Hz){mixed}")
        growth = "" if self.damping > 0 else " (GROWS)"
        return f"{self.label}: oscillatory, {self.natural_hz:.3f} Hz, damping ratio {self.damping:.3f}{growth}{mixed}"

    @property
    def _largest(self) -> float:
        return max(self.participation.values())

    def __str__(self) -> str:
        return self.describe()


def _owners(model: LinearModel) -> list[str]:
    return list(dict.fromkeys(model.owners))


def _assign(share: np.ndarray, demand: np.ndarray, capacity: np.ndarray) -> np.ndarray:
    """The owner of each entry (column of ``share``, owners x entries): the assignment with the largest total
    Σ demand · share, each owner holding entries of at most ``capacity`` states in all (a pair takes two states of one
    owner). A small integer program, solved exactly (HiGHS). An owner may hold more only at a cost above any gain in
    share (a pair among owners of one state each: then it goes where it lives most)."""
    n_owners, n_entries = share.shape
    most = share.argmax(axis=0)
    if np.all(np.bincount(most, weights=demand, minlength=n_owners) <= capacity):
        return most                                            # each entry where it lives most, and it fits
    x = n_owners * n_entries                                   # x[e, o] at e * n_owners + o, then one overflow per owner
    cost = np.concatenate([-(share * demand).T.ravel(), np.full(n_owners, demand.sum() + 1.0)])
    one_owner = np.hstack([np.kron(np.eye(n_entries), np.ones(n_owners)), np.zeros((n_entries, n_owners))])
    room = np.hstack([np.kron(demand, np.eye(n_owners)), -np.eye(n_owners)])
    result = optimize.milp(cost, integrality=np.r_[np.ones(x), np.zeros(n_owners)],
                           bounds=optimize.Bounds(0.0, np.r_[np.ones(x), np.full(n_owners, np.inf)]),
                           constraints=[optimize.LinearConstraint(one_owner, 1.0, 1.0),
                                        optimize.LinearConstraint(room, -np.inf, capacity)])
    if not result.success:                                     # always feasible (overflow); a solver failure
        raise RuntimeError(f"assigning modes to owners failed: {result.message}")
    return result.x[:x].reshape(n_entries, n_owners).argmax(axis=1)


@single_threaded
def modes(model: LinearModel) -> list[Mode]:
    """Modes of ``model`` sorted by natural frequency (rigid modes first); one entry per complex-conjugate pair,
    each named after the owner it lives in (module docstring).

    >>> import railsusp_nb as rs
    >>> for mode in rs.modes(rs.quarter_car(rs.MK3)):
    ...     print(mode)
    track: rigid translation with the rail (eigenvalue 0, an integrator)
    vehicle body: oscillatory, 0.473 Hz, damping ratio 0.095
    air-spring mid-point: real pole, decays with time constant 34.7 ms (corner frequency 4.580 Hz)
    bogie: oscillatory, 7.809 Hz, damping ratio 0.248
    """
    __tracebackhide__ = True
    _checks.instance("model", model, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    n = len(model.states)
    if n == 0:
        return []
    values, V = np.linalg.eig(model.A)
    try:
        W = np.linalg.inv(V)
    except np.linalg.LinAlgError:
        raise ValueError("the model's A is defective (no basis of eigenvectors): its modes are not separable"
                         ) from None
    scale = np.abs(values).max()
    share = np.abs(V * W.T)                               # share[k, i]: state k in eigenvalue i
    share /= share.sum(axis=0, keepdims=True)
    owners = _owners(model)
    member = np.array([[model.owners[k] == o for k in range(n)] for o in owners], dtype=float)
    by_owner = member @ share                             # owner x eigenvalue
    # one entry per real eigenvalue or conjugate pair (LAPACK returns exact pairs: keep the member with Im > 0)
    entries = [i for i, lam in enumerate(values) if lam.imag >= 0]
    demand = np.array([2.0 if values[i].imag > 0 else 1.0 for i in entries])
    capacity = np.array([model.owners.count(o) for o in owners], dtype=float)
    assigned = {i: owners[o] for i, o in zip(entries, _assign(by_owner[:, entries], demand, capacity))}
    # a rigid mode per track state at most (the derivation says how many rails the model stands on): an eigenvalue
    # that is merely small beside a very stiff one stays a mode
    small = sorted((i for i in entries if abs(values[i]) <= _RIGID * scale), key=lambda i: abs(values[i]))
    rigid = set(small[:len(model.tracks)])
    found = []
    for i in entries:
        lam = complex(values[i])
        if i in rigid:
            kind, lam = "rigid", 0j
        elif lam.imag > 0:
            kind = "oscillatory"
        else:
            kind, lam = "real", complex(lam.real, 0.0)
        owner = assigned[i]
        best = owners[int(by_owner[:, i].argmax())]
        mostly = model.label(best) if by_owner[owners.index(owner), i] < 0.5 * by_owner[:, i].max() else None
        found.append(Mode(eigenvalue=lam, kind=kind, owner=owner, label=model.label(owner), mostly=mostly,
                          participation=MappingProxyType({o: float(by_owner[j, i]) for j, o in enumerate(owners)})))
    return sorted(found, key=lambda m: (m.kind != "rigid", m.natural_hz))


def _source_columns(model: LinearModel, source: str) -> tuple[np.ndarray, np.ndarray]:
    __tracebackhide__ = True
    if source in model.inputs:
        col = model.inputs.index(source)
        return model.B[:, col], model.D[:, col]
    if source in model.disturbances:
        col = model.disturbances.index(source)
        return model.G[:, col], model.H[:, col]
    raise ValueError(f"source = {source!r} is not an input or disturbance of this model; valid: "
                     f"{model.inputs + model.disturbances}")


@single_threaded
def frequency_response(model: LinearModel, output: str, source: str, f_hz: object) -> np.ndarray:
    """Complex frequency response of ``output`` to ``source`` (an input or a disturbance name) at ``f_hz`` [Hz]
    (finite, > 0; an array of any shape, or a scalar): ``H(jω) = C (jωI − A)⁻¹ b + d`` with ``b``, ``d`` the column
    of ``source`` in ``B|G`` and ``D|H``. Same shape as ``f_hz``."""
    __tracebackhide__ = True
    _checks.instance("model", model, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    f = _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, strict=True, unit="Hz")
    b, d = _source_columns(model, source)
    row = model.output_index(output)
    s = 2j * np.pi * f.ravel()
    n = model.A.shape[0]
    if n == 0:
        return np.full(np.shape(f_hz), d[row], dtype=complex)
    resolvent = np.linalg.solve(s[:, None, None] * np.eye(n) - model.A, np.broadcast_to(b, (s.size, n))[..., None])
    response = resolvent[..., 0] @ model.C[row] + d[row]
    return response.reshape(np.shape(f_hz))


@single_threaded
def track_response(system: LinearModel, output: str, f_hz: object, speed: float) -> np.ndarray:
    """Complex frequency response of ``output`` to the leading wheelset's track velocity for a system on several
    wheelsets running front first at ``speed`` [m/s]: Σ_j H_j(j2πf) e^{−j2πfτ_j}, H_j the response to wheelset j's
    track velocity and τ_j = (x_1 − x_j)/V its delay (:func:`railsusp_nb.core.wheelbase.wheelset_delays`), at
    ``f_hz`` [Hz] (finite, > 0; any shape). For one wheelset it is :func:`frequency_response`. Same shape as
    ``f_hz``."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.side_view(railsusp_nb.MK3_COACH)")
    f = _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, strict=True, unit="Hz")
    tau = wheelset_delays(system, speed)
    row = system.output_index(output)
    s = 2j * np.pi * f.ravel()
    n = system.A.shape[0]
    response = np.empty(s.size, dtype=complex)
    for start in range(0, s.size, _CHUNK):       # n x n complex per frequency: bounded work arrays
        chunk = s[start:start + _CHUNK]
        resolvent = np.linalg.solve(chunk[:, None, None] * np.eye(n) - system.A,
                                    np.broadcast_to(system.G, (chunk.size,) + system.G.shape))
        per_wheelset = np.einsum("k,fkj->fj", system.C[row], resolvent) + system.H[row]
        response[start:start + _CHUNK] = (per_wheelset * np.exp(-chunk[:, None] * tau[None, :])).sum(axis=1)
    return response.reshape(np.shape(f_hz))


@single_threaded
def output_psd(system: LinearModel, track: RandomTrack, output: str, f_hz: object) -> np.ndarray:
    """One-sided PSD of ``output`` on the random ``track`` at ``f_hz`` > 0 [Hz]: |H(j2πf)|² S_ż, in (unit)²/Hz, for
    a system driven by one track velocity; for a system on several wheelsets |T(j2πf)|² S_ż with T the response to
    the leading wheelset's track velocity at ``track.speed`` (:func:`track_response`)."""
    __tracebackhide__ = True
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    _checks.instance("system", system, LinearModel, "a LinearModel")
    if len(system.disturbances) > 1:
        return np.abs(track_response(system, output, f_hz, track.speed)) ** 2 * track.velocity_psd
    if len(system.disturbances) != 1:
        raise ValueError(f"output_psd drives one track velocity; this system has {system.disturbances}")
    return np.abs(frequency_response(system, output, system.disturbances[0], f_hz)) ** 2 * track.velocity_psd
