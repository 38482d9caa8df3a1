"""The Padé lesson: what a rational approximation of the wheelbase delays does to the r.m.s. and the spectrum of a
coach — the workaround users of control libraries without an exact delay reach for, and why this package does not.

The [n/n] Padé approximant of a delay,

    e^{−sτ} ≈ P_n(sτ) = N_n(−sτ) / N_n(sτ),   N_n(x) = Σ_k c_k x^k,   c_k = (2n − k)! n! / ((2n)! k! (n − k)!),

is an all-pass: its gain is exactly 1, its phase right only for ωτ ≲ n. Each wheelset's delay is replaced by it,
the finite-dimensional result solved exactly (one Lyapunov equation on the rational model in the track-relative
coordinates of :mod:`railsusp_nb.core.random.delayed`, where the rail difference d_j = (P_n − 1)/s · v has the stable
realisation (A_p, B_p, C_p A_p⁻¹, 0) because P_n(0) = 1), and compared with the exact delays.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from scipy import linalg

from .. import _checks
from ..systems import LinearModel, covariance, schur, wheelset_delays
from ..threads import single_threaded
from ..vehicle import RandomTrack
from .delayed import DelayedForm, delayed_relative
from .delayed_spectrum import exact_factors, spectrum, transfer
from .stationary import stationary_rms

__all__ = ["pade_coefficients", "pade_factors", "pade_realisation", "pade_variances", "PadeOrder", "PadeLesson",
           "pade_lesson"]


def pade_coefficients(order: int) -> np.ndarray:
    """c_0 … c_n of N_n(x) (c_0 = 1) of the [n/n] Padé approximant of e^{−x}, ``order`` n from 1 to 20."""
    __tracebackhide__ = True
    n = _checks.integer("order", order, minimum=1)
    if n > 20:
        raise ValueError(f"order = {order!r} is out of range; valid range: integers 1 to 20")
    return np.array([math.factorial(2 * n - k) * math.factorial(n)
                     / (math.factorial(2 * n) * math.factorial(k) * math.factorial(n - k)) for k in range(n + 1)])


def pade_factors(tau: np.ndarray, w: np.ndarray, order: int) -> tuple[np.ndarray, np.ndarray]:
    """The Padé replacements of E_j = e^{−jωτ_j} and D_j = (E_j − 1)/(jω), wheelsets x frequencies ``w`` [rad/s]:
    D_j = −2τ_j Σ_{k odd} c_k x^{k−1} / N_n(x), x = jωτ_j, which does not cancel at low ω."""
    c = pade_coefficients(order)
    x = 1j * np.outer(tau, w)
    powers = x[..., None] ** np.arange(c.size)
    plus = powers @ c
    odd = np.arange(1, c.size, 2)
    return (powers @ (c * (-1.0) ** np.arange(c.size))) / plus, \
        -2.0 * np.asarray(tau)[:, None] * ((x[..., None] ** (odd - 1)) @ c[odd]) / plus


def pade_realisation(tau: float, order: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """``(A, B, C, D)`` of P_n(sτ) for a delay ``tau`` > 0 [s], built in x = sτ (well scaled) and rescaled."""
    c = pade_coefficients(order)
    n = c.size - 1
    den = c[::-1] / c[-1]                                  # monic in x, highest power first
    num = (c * (-1.0) ** np.arange(n + 1))[::-1] / c[-1]
    D = num[0]                                             # (−1)^n
    A = np.zeros((n, n))
    A[0] = -den[1:]
    A[1:, :-1] = np.eye(n - 1)
    B = np.zeros(n)
    B[0] = 1.0
    return A / tau, B / tau, num[1:] - D * den[1:], float(D)


def pade_variances(form: DelayedForm, tau: np.ndarray, intensity: float, rows: np.ndarray, order: int
                   ) -> np.ndarray:
    """Stationary variances of output ``rows`` of ``form`` with every delay ``tau`` [s] replaced by its
    ``order``-n Padé approximant: the rational model [x_v; Padé states] solved by one Lyapunov equation (balanced
    first). Rows must be finite with the exact delays (:func:`railsusp_nb.core.random.delayed.refusals`)."""
    n = form.A.shape[0]
    blocks, inputs, couplings, outputs = [], [], [], []
    g = form.g[:, tau == 0.0].sum(axis=1) - form.e
    Ct = form.Ct[rows]
    for j in np.flatnonzero(tau > 0):
        A_p, B_p, C_p, D_p = pade_realisation(float(tau[j]), order)
        C_d = np.linalg.solve(A_p.T, C_p)                   # d_j = C_p A_p⁻¹ x_p
        blocks.append(A_p)
        inputs.append(B_p)
        couplings.append(np.outer(form.a[:, j], C_d) + np.outer(form.g[:, j], C_p))
        outputs.append(np.outer(Ct[:, j], C_d))
        g = g + form.g[:, j] * D_p
    size = sum(block.shape[0] for block in blocks)
    A = np.block([[form.A, np.hstack(couplings)], [np.zeros((size, n)), linalg.block_diag(*blocks)]])
    b = np.concatenate([g, *inputs])
    C = np.hstack([form.C[rows], *outputs])
    T, Z, _, _, scale = schur(A, balance=True, what="the Padé model")
    P = covariance(T, Z, intensity * np.outer(b / scale, b / scale))
    C = C * scale[None, :]
    return ((C @ P) * C).sum(axis=1)


@dataclass(frozen=True)
class PadeOrder:
    """One Padé order of a :class:`PadeLesson`: the r.m.s. of each output with the delays so approximated (SI
    units), its PSD over the lesson's frequencies [(unit)²/Hz], the largest error of that PSD relative to the exact
    PSD's peak (relative to the peak because the exact spectrum has zeros, where the wheelbase filters the track
    out), and ``band_error``, the relative error of the PSD's integral over the band above ``band_hz``."""

    order: int
    rms: Mapping[str, float]
    psd: Mapping[str, np.ndarray]
    psd_error: Mapping[str, float]
    band_error: Mapping[str, float]


@dataclass(frozen=True)
class PadeLesson:
    """The exact r.m.s. and PSD of each output at ``speed`` [m/s] over ``f_hz`` [Hz], and one :class:`PadeOrder`
    per order asked for (``orders``, in that order)."""

    speed: float
    f_hz: np.ndarray
    band_hz: float
    rms: Mapping[str, float]
    psd: Mapping[str, np.ndarray]
    orders: tuple[PadeOrder, ...]


@single_threaded
def pade_lesson(system: LinearModel, track: RandomTrack, orders: tuple[int, ...] = (1, 2, 3, 4, 6, 8),
                outputs: tuple[str, ...] = ("zdd_c", "zdd_front", "zdd_rear"), f_hz: object = None,
                band_hz: float = 4.0) -> PadeLesson:
    """The Padé lesson (module docstring) for ``system`` on several wheelsets on ``track``: for each order of
    ``orders``, the r.m.s. of ``outputs`` and their PSDs over ``f_hz`` [Hz] (default 0.1 to 20 Hz, 2000 points:
    finer than the ripple of the delays, of period 1/τ_max) with Padé delays, against the exact ones."""
    __tracebackhide__ = True
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    _checks.instance("system", system, LinearModel, "a LinearModel on several wheelsets, e.g. "
                     "railsusp_nb.coach(railsusp_nb.MK3_COACH)")
    if len(system.tracks) < 2:
        raise ValueError(f"system runs on {len(system.tracks)} wheelset(s): a Padé lesson needs delays between "
                         "several, e.g. railsusp_nb.coach(railsusp_nb.MK3_COACH)")
    orders = tuple(_checks.integer("orders", k, minimum=1) for k in _checks.sequence("orders", orders, "orders 1 to 20"))
    if not orders or max(orders) > 20 or len(set(orders)) != len(orders):
        raise ValueError(f"orders = {orders!r}; valid: one or more different Padé orders, each 1 to 20")
    outputs = _checks.names("outputs", outputs, system.outputs)
    f = np.linspace(0.1, 20.0, 2000) if f_hz is None else _checks.array("f_hz", f_hz, minimum=0.0, strict=True,
                                                                         unit="Hz")
    if f.size < 3 or np.any(np.diff(f) <= 0.0):
        raise ValueError(f"f_hz has {f.size} frequencies{'' if f.size < 3 else ' that do not increase'}; valid: "
                         "three or more increasing frequencies > 0 Hz")
    band_hz = _checks.within("band_hz", band_hz, f[0], f[-2], "Hz (the band above it is integrated over f_hz, so it "
                             "must leave two frequencies of f_hz above it)")
    exact_rms = stationary_rms(system, track, outputs)      # refuses outputs without a finite r.m.s.
    tau = wheelset_delays(system, track.speed)
    form = delayed_relative(system)
    rows = np.array([system.output_index(name) for name in outputs])
    sp = spectrum(form, tau, rows)
    w = 2 * np.pi * f
    exact = np.abs(transfer(sp, *exact_factors(tau, w), w)) ** 2 * track.velocity_psd
    band = f >= band_hz
    found = []
    for order in orders:
        psd = np.abs(transfer(sp, *pade_factors(tau, w, order), w)) ** 2 * track.velocity_psd
        variance = pade_variances(form, tau, track.intensity, rows, order)
        found.append(PadeOrder(
            order=order, rms=dict(zip(outputs, np.sqrt(variance).tolist())), psd=dict(zip(outputs, psd)),
            psd_error=dict(zip(outputs, (np.max(np.abs(psd - exact), axis=1) / np.max(exact, axis=1)).tolist())),
            band_error=dict(zip(outputs, (np.trapezoid(psd[:, band], f[band], axis=1)
                                          / np.trapezoid(exact[:, band], f[band], axis=1) - 1.0).tolist()))))
    return PadeLesson(speed=track.speed, f_hz=f, band_hz=band_hz, rms=exact_rms, psd=dict(zip(outputs, exact)),
                      orders=tuple(found))
