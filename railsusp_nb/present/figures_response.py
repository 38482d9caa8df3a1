"""Figures of a vehicle's response to the track in the frequency domain: the displacement transmissibility and the
spectrum of an output with its cumulative r.m.s. Arrays in SI units in, display units on the axes."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes

from ..core.systems import LinearModel
from ..core.units import in_pct_g
from .plots import mark_mode_lines, ratio_label

__all__ = ["plot_transmissibility", "plot_acceleration_spectrum"]


def plot_transmissibility(f_hz: np.ndarray, magnitude: np.ndarray, output: str = "z_v", source: str = "z_t",
                          ax: Axes | None = None, reference: tuple[float, str] | None = None) -> Axes:
    """|output/source| against frequency [Hz] on log-log axes: a dashed line at 1 (above it the suspension
    amplifies, below it isolates), the peak marked (drawn above the curve), and optionally a horizontal
    ``reference`` = (value, label), e.g. 1/(2ζ) of a single damped oscillator."""
    f = np.asarray(f_hz, dtype=float)
    magnitude = np.asarray(magnitude, dtype=float)
    if f.shape != magnitude.shape or f.ndim != 1:
        raise ValueError(f"f_hz and magnitude must be 1-D arrays of one shape; got {f.shape} and {magnitude.shape}")
    ax = ax or plt.figure().add_subplot()
    ax.loglog(f, magnitude, color="C0")
    ax.axhline(1.0, color="k", lw=0.8, ls="--", label="1: neither amplified nor isolated")
    if reference is not None:
        ax.axhline(reference[0], color="C1", lw=1.0, ls=":", label=reference[1])
    k = int(np.argmax(magnitude))
    ax.plot(f[k], magnitude[k], "o", color="C3", ms=6, zorder=4, label=f"peak {magnitude[k]:.2f} at {f[k]:.2f} Hz")
    ax.set_xlabel("frequency $f$ [Hz]")
    ax.set_ylabel(ratio_label(output, source, wrap=True))
    ax.set_ylim(bottom=1e-3)                          # the decades below say nothing more about isolation
    ax.legend(loc="lower left", fontsize=9)
    return ax


def plot_acceleration_spectrum(system: LinearModel, f_hz: np.ndarray, psd: np.ndarray, cumulative: np.ndarray,
                               total: float, title: str) -> tuple[Axes, Axes]:
    """Two panels over frequency [Hz]: the one-sided PSD of the body acceleration [(m/s²)²/Hz] and its cumulative
    r.m.s. below f [%g] rising to ``total`` [m/s²]; the oscillatory modes of ``system`` marked on both."""
    f = np.asarray(f_hz, dtype=float)
    fig, (ax_s, ax_c) = plt.subplots(2, 1, sharex=True, figsize=(7.0, 5.5))
    ax_s.loglog(f, psd, color="C0")
    ax_s.set_ylabel("PSD of body acceleration\n" r"$S_{\ddot z_v}$ [(m/s²)²/Hz]")
    ax_s.set_title(title)
    ax_c.semilogx(f, in_pct_g(np.asarray(cumulative)), color="C0")
    ax_c.axhline(in_pct_g(total), color="0.5", ls="--", lw=1.0,
                 label=f"total r.m.s. {in_pct_g(total):.3f} %g")
    ax_c.set_ylabel("r.m.s. of body acceleration\n" r"$\ddot z_v$ below $f$ [%g]")
    ax_c.set_xlabel("frequency $f$ [Hz]")
    ax_c.legend(loc="center right")                  # below the plateau, right of the body mode's rise
    mark_mode_lines(ax_s, system, text_y=0.05, axes=(ax_c,))
    return ax_s, ax_c
