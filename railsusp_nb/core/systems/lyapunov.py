"""The one kernel of stability and Lyapunov solves, which every r.m.s., bound and limit of the package calls.

* **Stability.** An eigenvalue decays only if Re λ < −:data:`STABILITY_MARGIN` · max|A| (:func:`stable`): closer to
  the axis than the round-off of its computation, its sign is not known. A system that fails is refused with
  :class:`NotStableError`, naming the eigenvalue.
* **Schur form.** :func:`schur`: the real Schur form of A straight from LAPACK (dgees; the SciPy wrapper costs more
  than the decomposition of a matrix of a few dozen states), optionally balanced by powers of 2 first (dgebal, no
  permutation: exact, and it changes no eigenvalue and no variance, but keeps the digits that displacements [m]
  beside forces [N] and a filter's 100 Hz poles would cost).
* **Lyapunov equations** by Bartels–Stewart (dtrsyl) on that form: :func:`covariance`, :func:`observability_gramian`,
  and for the variances of a few outputs, without forming P, :func:`lyapunov_variances` with the round-off check
  of :func:`checked_variances`.
* **The rigid lift** with the rail is an equilibrium when ‖A e‖ <= :data:`LIFT_TOLERANCE` · max|A|
  (:func:`lifts_rigidly`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.linalg import lapack

__all__ = ["NotStableError", "STABILITY_MARGIN", "LIFT_TOLERANCE", "stable", "Schur", "schur", "stable_schur",
           "refuse_unstable", "schur_quadratic", "lyapunov_variances", "checked_variances", "covariance",
           "observability_gramian", "lifts_rigidly"]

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


#: How far from an equilibrium, relative to max|A|, the rigid lift may be: A e is a sum of terms of size max|A| that
#: cancel exactly in exact arithmetic, so 1e-9 leaves round-off of any sum of a few dozen terms far below it.
LIFT_TOLERANCE = 1e-9


def lifts_rigidly(A: np.ndarray, e: np.ndarray) -> bool:
    """Whether lifting the system along ``e`` (the rigid translation with the rail) is an equilibrium, A e = 0."""
    return bool(np.abs(A @ e).max(initial=0.0) <= LIFT_TOLERANCE * np.abs(A).max(initial=0.0))


def _no_sorting(*_: float) -> None:
    """dgees' eigenvalue-selection callback, unused (no reordering is asked for)."""


class Schur(NamedTuple):
    """``S⁻¹ A S = Z T Zᵀ`` with ``S = diag(scale)`` (ones when not balanced) and the eigenvalues ``real + i imag``."""

    T: np.ndarray
    Z: np.ndarray
    real: np.ndarray
    imag: np.ndarray
    scale: np.ndarray


def schur(A: np.ndarray, balance: bool = False, what: str = "the system matrix") -> Schur:
    """The real Schur form of ``A`` (module docstring), balanced by powers of 2 first if ``balance``."""
    __tracebackhide__ = True
    if balance:
        A, _, _, scale, info = lapack.dgebal(A, permute=0, scale=1)
        if info != 0:
            raise ValueError(f"balancing {what} failed (LAPACK dgebal info = {info})")
    else:
        scale = np.ones(A.shape[0])
    T, _, real, imag, Z, _, info = lapack.dgees(_no_sorting, A)
    if info != 0:
        raise ValueError(f"the Schur decomposition of {what} failed (LAPACK dgees info = {info})")
    return Schur(T, Z, real, imag, scale)


def refuse_unstable(real: np.ndarray, imag: np.ndarray, scale: float, what: str = "the system (track-relative)"
                    ) -> None:
    """:class:`NotStableError` naming the worst eigenvalue unless every one decays (the package's one rule)."""
    __tracebackhide__ = True
    if not stable(real, scale):
        k = int(np.argmax(real))
        raise NotStableError(f"{what} is not asymptotically stable: eigenvalue {complex(real[k], imag[k]):.6g} has a "
                             "real part >= 0, so no stationary response exists")


def stable_schur(A: np.ndarray, what: str = "the closed loop") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Real Schur form ``A = Z T Zᵀ`` (unbalanced) and the eigenvalues; :class:`NotStableError` unless every
    eigenvalue decays by the package's one rule."""
    __tracebackhide__ = True
    form = schur(A, what=what)
    refuse_unstable(form.real, form.imag, np.abs(A).max(), what)
    return form.T, form.Z, form.real + 1j * form.imag


def schur_quadratic(T: np.ndarray, Z: np.ndarray, rhs: np.ndarray, rows: np.ndarray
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
    variances, size = schur_quadratic(T, Z, -intensity * np.outer(h, h), rows)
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


def _sylvester(T: np.ndarray, Z: np.ndarray, M: np.ndarray, transpose: str) -> np.ndarray:
    options = {"tranb": "T"} if transpose == "b" else {"trana": "T"}
    Y, scale, info = lapack.dtrsyl(T, T, -(Z.T @ M @ Z), **options)
    if info < 0:
        raise ValueError(f"the Lyapunov solver rejected its input (LAPACK dtrsyl info = {info})")
    X = Z @ Y @ Z.T / scale
    return 0.5 * (X + X.T)


def covariance(T: np.ndarray, Z: np.ndarray, M: np.ndarray) -> np.ndarray:
    """X with A X + X Aᵀ + M = 0, A = Z T Zᵀ (Bartels–Stewart on the given Schur form)."""
    return _sylvester(T, Z, M, "b")


def observability_gramian(T: np.ndarray, Z: np.ndarray, M: np.ndarray) -> np.ndarray:
    """P with Aᵀ P + P A + M = 0, A = Z T Zᵀ."""
    return _sylvester(T, Z, M, "a")
