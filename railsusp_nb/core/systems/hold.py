"""Holds: how a sampled signal runs between its samples, and the exact discretisation of a linear filter driven by it.

A *hold* fixes the signal between the samples u[k] = u(k·dt): on step k (τ from 0 to dt) it is a polynomial in τ of
neighbouring samples (a local hold) or of the B-spline coefficients of the spline through them (a spline hold). The
filter x' = A x + B u, y = C x + D u is then solved exactly over each step (matrix exponential): it is the analog
filter, unchanged, driven by the interpolated signal, and its only error is the interpolation's. Holds offered
(:data:`HOLDS`): the zero-order hold (each sample held as a step), the first-order hold (straight lines), and the
interpolating cubic and quintic splines (uniform knots at the samples, mirror-symmetric ends).

With c[k] the coefficients a hold reads (the samples, or the spline's B-spline coefficients: the samples through the
spline prefilter, a stable recursive filter run forwards and backwards, ``scipy.ndimage.spline_filter1d``), the
signal on step k is u(k·dt + τ) = Σᵢ (τ/dt)ⁱ Σⱼ M[i, j] c[k + j] and the exact update is

    x[k+1] = Φ x[k] + Σⱼ Γⱼ c[k + j],      Φ = e^{A dt},  Γ = [G₀ … G_d] M,  Gᵢ = ∫₀^dt e^{A(dt−τ)} B (τ/dt)ⁱ dτ,

the Gᵢ from one matrix exponential of A augmented by a chain of integrators (Van Loan, 1978). The recursion runs in
blocks of samples as matrix products (:mod:`railsusp_nb.core.systems.blocked`), each tap one window of the padded
coefficients; its rounding is that of the one-step recursion, also for poles near z = 1 (a 0.4 Hz high pass at
1 kHz: z = 0.998), where the coefficients of a second-order direct form would lose digits.

A symmetric hold (the first-order hold, the splines) has no lag; the zero-order hold lags by half a sample. Which
hold the comfort weightings use, and why, is in :mod:`railsusp_nb.core.comfort.sampled`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from types import MappingProxyType

import numpy as np
from scipy import linalg, ndimage

from .. import _checks
from . import blocked

__all__ = ["PolynomialHold", "HOLDS", "HeldFilter", "held_filter"]


@dataclass(frozen=True, eq=False)  # compared and hashed by identity: the holds are module constants
class PolynomialHold:
    """How a discretisation runs the signal between samples: on step k (τ from 0 to dt) the signal is the polynomial
    Σᵢ (τ/dt)ⁱ Σⱼ ``matrix[i, j]`` v[k + ``taps[j]``]. For a local hold v are the samples; for a spline hold
    (``spline_degree`` set) v are the B-spline coefficients of the interpolating spline of that degree, whose
    sampled B-spline values are ``basis_at_knots`` at the offsets ``knot_offsets``."""

    name: str
    matrix: np.ndarray
    taps: tuple[int, ...]
    spline_degree: int | None = None
    basis_at_knots: np.ndarray | None = None
    knot_offsets: tuple[int, ...] = ()

    @property
    def degree(self) -> int:
        """The degree of the polynomial on each step."""
        return self.matrix.shape[0] - 1


def _bspline_piece(p: int, j: int) -> list[Fraction]:
    """Coefficients (lowest power first) of the centred B-spline β_p(τ − j) on 0 <= τ < 1, exactly, from the
    truncated-power form β_p(x) = (1/p!) Σₖ (−1)ᵏ C(p+1, k) (x + (p+1)/2 − k)₊ᵖ (p odd)."""
    coefficients = [Fraction(0)] * (p + 1)
    for k in range(p + 2):
        a = Fraction(p + 1, 2) - k - j           # the term is (τ + a)₊ᵖ: on 0 <= τ < 1 present iff a >= 0
        if a < 0:
            continue
        weight = Fraction((-1) ** k * math.comb(p + 1, k), math.factorial(p))
        for i in range(p + 1):
            coefficients[i] += weight * math.comb(p, i) * a ** (p - i)
    return coefficients


def _spline_hold(name: str, p: int) -> PolynomialHold:
    taps = tuple(range(-(p - 1) // 2, (p + 1) // 2 + 1))
    matrix = np.array([[float(c) for c in _bspline_piece(p, j)] for j in taps]).T
    offsets = tuple(range(-(p - 1) // 2, (p - 1) // 2 + 1))
    at_knots = np.array([float(_bspline_piece(p, m)[0]) for m in offsets])     # β_p(m): the piece's value at τ = 0
    return PolynomialHold(name, matrix, taps, p, at_knots, offsets)


#: The holds by name: the zero-order hold (the samples held over each step: lags by half a sample), the first-order
#: hold (straight lines), the interpolating cubic and quintic splines.
HOLDS = MappingProxyType({h.name: h for h in (
    PolynomialHold("zero-order hold", np.array([[1.0]]), (0,)),
    PolynomialHold("first-order hold", np.array([[1.0, 0.0], [-1.0, 1.0]]), (0, 1)),
    _spline_hold("cubic spline", 3),
    _spline_hold("quintic spline", 5),
)})


@dataclass(frozen=True, eq=False)
class HeldFilter:
    """The single-input, single-output filter (``A``, ``B``, ``C``, ``D``) discretised exactly for the step ``dt``
    [s] with the signal between samples given by ``hold``: x[k+1] = ``phi`` x[k] + Σⱼ ``gamma``[:, j] c[k + taps[j]]
    (module docstring). Build it with :func:`held_filter`."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    dt: float
    hold: PolynomialHold
    phi: np.ndarray
    gamma: np.ndarray

    def _coefficients(self, u: np.ndarray) -> np.ndarray:
        """The sequence the hold's taps read, its ends extended mirror-symmetrically (u[−k] = u[k]): the samples for
        a local hold, the B-spline coefficients of the interpolating spline with mirror ends for a spline hold."""
        hold = self.hold
        v = u if hold.spline_degree is None else ndimage.spline_filter1d(u, order=hold.spline_degree, mode="mirror")
        before, after = -min(hold.taps), max(hold.taps)
        return np.concatenate([v[before:0:-1], v, v[-2:-2 - after:-1]])

    def filter(self, u: np.ndarray) -> np.ndarray:
        """The output y[k] at the sample instants of the input samples ``u`` (a 1-D float array of more than 3
        samples), the filter starting in the steady state of a constant input equal to ``u[0]`` (so that an offset
        causes no start-up transient; A must be invertible)."""
        steady = -np.linalg.solve(self.A, self.B[:, 0]) * u[0]
        taps = np.asarray(self.hold.taps) - min(self.hold.taps)       # the padded sequence starts at the first tap
        y = blocked.run(self.phi, self.gamma, self.C, np.zeros((1, taps.size)), self._coefficients(u), taps, u.size,
                        steady)
        return y[0] + self.D[0, 0] * u

    def response(self, f_hz: np.ndarray) -> np.ndarray:
        """The discrete frequency response (complex) at ``f_hz`` [Hz] (0 < f <= fs/2, fs = 1/dt): C (zI − Φ)⁻¹
        Σⱼ Γⱼ z^{taps[j]} · P(z) + D at z = e^{j2πf·dt}, P the spline prefilter (1 for a local hold)."""
        theta = 2 * np.pi * np.asarray(f_hz, dtype=float) * self.dt
        z = np.exp(1j * theta)
        drive = np.exp(1j * np.outer(theta, self.hold.taps)) @ self.gamma.T                  # (len f, n)
        states = np.linalg.solve(z[:, None, None] * np.eye(self.A.shape[0]) - self.phi, drive[:, :, None])[:, :, 0]
        if self.hold.spline_degree is None:
            prefilter = 1.0
        else:
            prefilter = 1.0 / (np.exp(-1j * np.outer(theta, self.hold.knot_offsets)) @ self.hold.basis_at_knots)
        return (states @ self.C[0]) * prefilter + self.D[0, 0]


def held_filter(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, dt: float, hold: str) -> HeldFilter:
    """The :class:`HeldFilter` of x' = A x + B u, y = C x + D u (one input, one output) for the step ``dt`` [s] and
    the hold named ``hold`` (a name of :data:`HOLDS`). Φ and Γ come from one matrix exponential: with w₀ = u and
    wᵢ' = (i+1)/dt · wᵢ₊₁ the hold's polynomial and its scaled derivatives, the augmented system [x; w] is linear and
    autonomous over the step."""
    __tracebackhide__ = True
    shape = HOLDS[_checks.choice("hold", hold, tuple(HOLDS), "hold")]
    dt = _checks.positive("dt", dt, "s")
    A, B = np.asarray(A, dtype=float), np.asarray(B, dtype=float)
    n, d = A.shape[0], shape.degree + 1
    block = np.zeros((n + d, n + d))
    block[:n, :n] = A
    block[:n, n] = B.reshape(n)
    for i in range(d - 1):
        block[n + i, n + i + 1] = (i + 1) / dt
    exp = linalg.expm(block * dt)
    return HeldFilter(A=A, B=B.reshape(n, 1), C=np.asarray(C, dtype=float), D=np.asarray(D, dtype=float), dt=dt,
                      hold=shape, phi=exp[:n, :n], gamma=exp[:n, n:] @ shape.matrix)
