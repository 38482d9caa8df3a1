"""Figures of the random track of notebook 03: its spectrum in space and as the vehicle meets it (displacement and
velocity on axes of their own: they have different units), and a seeded sample of it. SI arrays in; display units
(mm) on the axes."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes

from ..core.vehicle import RandomTrack
from .plots import axis_label

__all__ = ["plot_track_spectrum", "plot_track_sample"]


def plot_track_spectrum(track: RandomTrack, wavelengths: tuple[float, float] = (1.0, 100.0),
                        title: str | None = None) -> tuple[Axes, Axes, Axes]:
    """Three panels: the displacement PSD A_r/n² over wavelength 1/n [m]; then, over the temporal frequency f = V/λ
    the vehicle meets at ``track.speed``, the one-sided displacement PSD [m²/Hz] and the velocity PSD [(m/s)²/Hz].
    The band of ``wavelengths`` (shortest, longest) [m] is shaded in the frequency panels."""
    short, long = wavelengths
    if not 0 < short < long:
        raise ValueError(f"wavelengths = {wavelengths!r} must be (shortest, longest) with 0 < shortest < longest [m]")
    fig, (ax_n, ax_z, ax_v) = plt.subplots(1, 3, figsize=(11.0, 3.6))
    wavelength = np.geomspace(short, long, 200)
    ax_n.loglog(wavelength, track.A_r * wavelength**2, color="C0")
    ax_n.set_xlabel(r"wavelength $1/n$ [m]")
    ax_n.set_ylabel(r"track displacement PSD $A_r/n^2$ [m²/(cycle/m)]")
    ax_n.set_title("in space")
    f = np.geomspace(0.1 * track.speed / long, 10 * track.speed / short, 200)
    ax_z.loglog(f, track.displacement_psd(f), color="C0")
    ax_z.set_ylabel(r"track displacement PSD $S_z(f)$ [m²/Hz]")
    ax_v.loglog(f, np.full_like(f, track.velocity_psd), color="C1")
    ax_v.set_ylabel(r"track velocity PSD $S_{\dot z}(f)$ [(m/s)²/Hz]")
    ax_v.set_ylim(0.1 * track.velocity_psd, 10 * track.velocity_psd)     # a flat line: a decade either side
    for ax, what in ((ax_z, "displacement"), (ax_v, "velocity (white)")):
        ax.axvspan(track.speed / long, track.speed / short, color="0.9", zorder=0)
        ax.text(np.sqrt(track.speed**2 / (long * short)), 0.97, f"wavelengths\n{long:g} m to {short:g} m",
                transform=ax.get_xaxis_transform(), ha="center", va="top", fontsize=8, color="0.3")
        ax.set_xlabel(f"frequency $f$ at {track.speed:g} m/s [Hz]")
        ax.set_title(f"in time: {what}")
    if title:
        ax_n.set_title(title)
    return ax_n, ax_z, ax_v


def plot_track_sample(x: np.ndarray, zt_dot: np.ndarray, z_t: np.ndarray, spread: np.ndarray, length: float,
                      title: str) -> tuple[Axes, Axes]:
    """The first ``length`` metres of a track sample along the distance ``x`` [m]: the sampled velocity [m/s] over
    the displacement [mm], with the random walk's ±2σ band (``spread`` = σ [m] at each point)."""
    first = np.asarray(x) <= length
    fig, (ax_v, ax_z) = plt.subplots(2, 1, sharex=True, figsize=(7.0, 5.0))
    ax_v.plot(x[first], zt_dot[first], lw=0.5, color="C1")
    ax_v.set_ylabel(axis_label("zd_t"))
    ax_v.set_title(title)
    ax_z.fill_between(x[first], -2e3 * spread[first], 2e3 * spread[first], color="0.85",
                      label=r"$\pm 2\sqrt{W t}$ (random walk)")
    ax_z.plot(x[first], 1e3 * z_t[first], color="C0", label="track displacement")
    ax_z.set_xlabel(r"distance along the track $x = Vt$ [m]")
    ax_z.set_ylabel(axis_label("z_t", "mm"))
    ax_z.set_xlim(0.0, length)
    ax_z.legend(loc="upper left")
    return ax_v, ax_z
