"""The spectrum of a vehicle on delayed wheelsets, and its variance by quadrature with a bounded error: the
frequency-domain check of the closed form of :mod:`railsusp_nb.core.random.delayed`.

In the track-relative form (:class:`railsusp_nb.core.random.delayed.DelayedForm`), with E_j = e^{−jωτ_j} and the rail
difference D_j = (E_j − 1)/(jω) (the transfer function of d_j = −∫_{t−τ_j}^t v), the transfer function from the
leading rail velocity to an output is

    T(jω) = C_v (jωI − A_v)⁻¹ (Σ_j a_j D_j + Σ_j g_j E_j − e_v) + Σ_j c_j D_j,

evaluated in the eigenbasis of A_v, with D_j computed from sines, −(2 sin²(ωτ/2) + j sin ωτ)/(jω), so that the
wheelsets' 1/ω terms never cancel numerically at low frequency. The variance is σ² = (W/π) ∫_0^∞ |T(jω)|² dω
(= ∫_0^∞ |T|² S df with the one-sided S = 2W):

* on [0, Ω] (Ω = 60 times the fastest pole), Gauss–Legendre panels no wider than their distance to the nearest pole
  and than 1.5/τ_max (the delays' oscillation): 16 points per panel for the value, 11 on the same panels for an
  error estimate (for an integrand analytic about each panel both converge geometrically, the 16-point rule far
  faster);
* on [Ω, ∞), T = Σ_k e^{−jωs_k} R_k(ω) over the distinct delays s_k exactly: Σ_k |R_k|² (smooth, no oscillation)
  by 48-point Gauss–Legendre in u = Ω/ω, and the cross terms Σ_{k≠l} e^{−jω(s_k−s_l)} R_k R̄_l by two terms of their
  asymptotic series, ∫_Ω^∞ e^{−jωΔ} g dω = e^{−jΩΔ}[g/(jΔ) + g'/(jΔ)²] + O(g''/Δ³); the neglected term, 3|g'(Ω)|/(Ω|Δ|³)
  (its size for g ∝ ω⁻²), is added to the error estimate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .delayed import DelayedForm

__all__ = ["Spectrum", "spectrum", "exact_factors", "transfer", "spectral_variances"]


@dataclass(frozen=True)
class Spectrum:
    """The transfer function of some output rows of a :class:`~railsusp_nb.core.random.delayed.DelayedForm` in the
    eigenbasis of A_v = V diag(λ) V⁻¹, and its split by distinct delay s_k, T = Σ_k e^{−jωs_k} R_k with
    R_k = out·[(β_k + α_k/(jω))/(jω − λ)] + γ_k/(jω) (the s = 0 group also carries −e and the windows' −1)."""

    lam: np.ndarray
    out: np.ndarray        # rows x modes
    a: np.ndarray          # modes x wheelsets
    g: np.ndarray
    e: np.ndarray
    Ct: np.ndarray         # rows x wheelsets
    s: np.ndarray          # distinct delays
    beta: np.ndarray       # modes x groups
    alpha: np.ndarray
    gamma: np.ndarray      # rows x groups


def spectrum(form: DelayedForm, tau: np.ndarray, rows: np.ndarray) -> Spectrum:
    """The :class:`Spectrum` of output ``rows`` of ``form`` at the delays ``tau`` [s]. ``ValueError`` if the
    eigenvectors of A_v are too ill-conditioned to trust (repeated poles)."""
    __tracebackhide__ = True
    lam, V = np.linalg.eig(form.A)
    if np.linalg.cond(V) > 1e8:
        raise ValueError("the eigenvectors of the track-relative system are ill-conditioned (nearly repeated poles): "
                         "its spectrum in the eigenbasis is not reliable here; use the closed form")
    Vinv = np.linalg.inv(V)
    a, g, e, Ct = Vinv @ form.a, Vinv @ form.g, Vinv @ form.e, form.Ct[rows]
    s = np.unique(tau)
    member = (tau[:, None] == s[None, :]).astype(float)        # wheelsets x groups
    beta, alpha, gamma = g @ member, a @ member, Ct @ member
    beta[:, 0] -= e
    alpha[:, 0] -= a.sum(axis=1)
    gamma[:, 0] -= Ct.sum(axis=1)
    return Spectrum(lam=lam, out=form.C[rows] @ V, a=a, g=g, e=e, Ct=Ct, s=s, beta=beta, alpha=alpha, gamma=gamma)


def exact_factors(tau: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """E_j = e^{−jωτ_j} and D_j = (E_j − 1)/(jω), wheelsets x frequencies ``w`` [rad/s] > 0, D from sines."""
    x = np.outer(tau, w)
    return np.cos(x) - 1j * np.sin(x), (-2.0 * np.sin(x / 2) ** 2 - 1j * np.sin(x)) / (1j * w)


def transfer(sp: Spectrum, E: np.ndarray, D: np.ndarray, w: np.ndarray) -> np.ndarray:
    """T(jω), rows x frequencies ``w`` [rad/s], for delay factors ``E`` and rail-difference factors ``D``
    (wheelsets x frequencies): the exact ones (:func:`exact_factors`) or an approximation's (a Padé lesson)."""
    F = sp.a @ D + sp.g @ E - sp.e[:, None]
    return sp.out @ (F / (1j * w[None, :] - sp.lam[:, None])) + sp.Ct @ D


def _parts(sp: Spectrum, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """R_k(ω) and dR_k/dω, groups x rows x frequencies."""
    iw = 1j * w
    pole = 1.0 / (iw[None, :] - sp.lam[:, None])                          # modes x frequencies
    inner = sp.beta[:, :, None] + sp.alpha[:, :, None] / iw                # modes x groups x frequencies
    R = np.einsum("rm,mkf,mf->krf", sp.out, inner, pole) + sp.gamma.T[:, :, None] / iw
    d_inner = sp.alpha[:, :, None] * (1j / w**2)                           # d/dω 1/(jω) = j/ω²
    dR = (np.einsum("rm,mkf,mf->krf", sp.out, inner, -1j * pole**2)
          + np.einsum("rm,mkf,mf->krf", sp.out, d_inner, pole) + sp.gamma.T[:, :, None] * (1j / w**2))
    return R, dR


def _panels(lam: np.ndarray, tau_max: float, omega_max: float) -> np.ndarray:
    """Panel edges on [0, Ω]: each panel no wider than its distance to the nearest pole of T(jω) (at
    ω = Im λ − j Re λ; then the Bernstein ellipse of ratio 2 + √5 about it is analytic and the 16-point rule's error
    is ~4.2^-32) and than 1.5/τ_max (the delays' factors e^{±jωτ} grow at most e^2 on that ellipse)."""
    cap = 1.5 / tau_max if tau_max > 0 else omega_max / 64
    centre, depth = lam.imag, np.abs(lam.real)

    def clearance(w: float, h: float) -> float:
        gap = np.maximum(0.0, np.maximum(w - centre, centre - (w + h)))
        return float(np.min(np.hypot(depth, gap)))

    edges = [0.0]
    while edges[-1] < omega_max:
        w = edges[-1]
        h = min(cap, clearance(w, 0.0))
        while clearance(w, h) < h:
            h *= 0.8
        edges.append(min(w + h, omega_max))
    return np.array(edges)


def _gauss(n: int) -> tuple[np.ndarray, np.ndarray]:
    nodes, weights = np.polynomial.legendre.leggauss(n)
    return (nodes + 1.0) / 2.0, weights / 2.0        # on [0, 1]


_FINE, _COARSE, _TAIL = _gauss(16), _gauss(11), _gauss(48)
_CHUNK = 4096           # frequencies per evaluation of T: bounded work arrays


def spectral_variances(form: DelayedForm, tau: np.ndarray, intensity: float, rows: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray]:
    """Variances of output ``rows`` of ``form`` at the delays ``tau`` [s] for a leading rail velocity of
    ``intensity`` W [m²/s], by quadrature of the spectrum (module docstring), and an estimate of their error
    (both in the outputs' unit squared). Rows must have a finite variance
    (:func:`railsusp_nb.core.random.delayed.refusals`)."""
    sp = spectrum(form, tau, rows)
    fastest = float(np.abs(sp.lam).max())
    omega = 60.0 * fastest
    edges = _panels(sp.lam, float(tau.max()), omega)
    left, width = edges[:-1], np.diff(edges)
    totals = []
    for nodes, weights in (_FINE, _COARSE):
        w = (left[:, None] + width[:, None] * nodes[None, :]).ravel()
        q = (width[:, None] * weights[None, :]).ravel()
        total = np.zeros(len(rows))
        for start in range(0, w.size, _CHUNK):
            chunk = w[start:start + _CHUNK]
            total += np.abs(transfer(sp, *exact_factors(tau, chunk), chunk)) ** 2 @ q[start:start + _CHUNK]
        totals.append(total)
    fine, coarse = totals
    u, qu = _TAIL
    R, _ = _parts(sp, omega / u)
    diagonal = (np.abs(R) ** 2).sum(axis=0) @ (qu * omega / u**2)
    R, dR = _parts(sp, np.array([omega]))
    cross = np.zeros(len(rows))
    neglected = np.zeros(len(rows))
    for k in range(len(sp.s)):
        for m in range(k + 1, len(sp.s)):
            delta = sp.s[k] - sp.s[m]
            g = R[k, :, 0] * np.conj(R[m, :, 0])
            dg = dR[k, :, 0] * np.conj(R[m, :, 0]) + R[k, :, 0] * np.conj(dR[m, :, 0])
            cross += 2.0 * (np.exp(-1j * omega * delta) * (g / (1j * delta) + dg / (1j * delta) ** 2)).real
            neglected += 2.0 * 3.0 * np.abs(dg) / (omega * abs(delta) ** 3)
    return (intensity / math.pi * (fine + diagonal + cross),
            intensity / math.pi * (np.abs(fine - coarse) + neglected))
