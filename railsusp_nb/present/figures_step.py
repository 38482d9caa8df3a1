"""Figures of the deterministic track tests of notebook 02: the step input, the responses to it with the input in a
panel of its own (drawn on the same axes, the bogie's curve hid it), the gradient transition and the body's ringing.
Arrays in SI units in; display units (mm, %g) on the axes."""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes

from ..core.units import from_pct_g, in_pct_g
from .plots import axis_label

__all__ = ["plot_step_input", "plot_body_acceleration", "plot_input_and_response", "plot_gradient_transition",
           "plot_body_ringing"]

#: Colours of the coordinates, the same in every figure of the chapter.
_COLOURS = {"body": "C0", "bogie": "C1", "track": "0.35"}


def plot_step_input(t: np.ndarray, zt_dot: np.ndarray, z_t: np.ndarray, rise: float, title: str,
                    shown: float = 5.0) -> tuple[Axes, Axes]:
    """The track-velocity pulse [m/s] over the track height [mm] it makes, with the expected ``rise`` [m] marked;
    the first ``shown`` seconds."""
    fig, (ax_v, ax_z) = plt.subplots(2, 1, sharex=True, figsize=(7.0, 5.0))
    ax_v.plot(t, zt_dot, color=_COLOURS["track"])
    ax_v.set_ylabel(axis_label("zd_t"))
    ax_v.set_title(title)
    ax_z.plot(t, 1e3 * z_t, color=_COLOURS["track"], label="track height (held samples summed)")
    ax_z.axhline(1e3 * rise, color="C3", ls="--", lw=1.0, label=f"expected rise, {1e3 * rise:.0f} mm")
    ax_z.set_ylabel(axis_label("z_t", "mm"))
    ax_z.set_xlabel("time $t$ [s]")
    ax_z.set_xlim(0.0, shown)
    ax_z.legend(loc="lower right")
    return ax_v, ax_z


def plot_body_acceleration(t: np.ndarray, acc: np.ndarray, title: str) -> Axes:
    """Body acceleration [m/s²] against time, with the same scale in %g on the right-hand axis."""
    fig, ax = plt.subplots()
    ax.plot(t, acc, color=_COLOURS["body"])
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("time $t$ [s]")
    ax.set_ylabel(axis_label("zdd_v"))
    ax.set_title(title)
    pct_g = ax.secondary_yaxis("right", functions=(in_pct_g, from_pct_g))
    pct_g.set_ylabel(axis_label("zdd_v", "%g"))
    return ax


def plot_input_and_response(t: np.ndarray, track: np.ndarray, track_name: str, responses: Mapping[str, np.ndarray],
                            ylabel: str, title: str, scale: float = 1.0, level: tuple[float, str] | None = None,
                            track_scale: float = 1.0, track_unit: str | None = None) -> tuple[Axes, Axes]:
    """The track input (``track_name``: ``"zd_t"`` or ``"z_t"``, times ``track_scale``, in ``track_unit``) in a
    small panel above the ``responses`` ({"body": array, "bogie": array}, times ``scale``), which share its time
    axis; ``level`` = (value, label) draws a horizontal reference line in the response panel."""
    fig, (ax_in, ax_out) = plt.subplots(2, 1, sharex=True, figsize=(7.0, 5.0), height_ratios=[1, 3])
    ax_in.plot(t, track_scale * np.asarray(track), color=_COLOURS["track"])
    ax_in.set_ylabel(axis_label(track_name, track_unit).replace(" [", "\n["))
    ax_in.set_title(title)
    for name, values in responses.items():
        ax_out.plot(t, scale * np.asarray(values), color=_COLOURS[name], label=name)
    if level is not None:
        ax_out.axhline(level[0], color="k", lw=0.8, ls=":", label=level[1])
    ax_out.set_ylabel(ylabel)
    ax_out.set_xlabel("time $t$ [s]")
    ax_out.legend(loc="upper right")
    return ax_in, ax_out


def plot_gradient_transition(t: np.ndarray, grade: np.ndarray, deflections: Mapping[str, np.ndarray],
                             standing: tuple[float, str], title: str, shown: float = 30.0) -> tuple[Axes, Axes]:
    """Entering a gradient: the track's vertical velocity [m/s] over the secondary deflection [mm] of each design in
    ``deflections`` (name → z_v − z_b [m]); ``standing`` = (value [m], label) marks the predicted standing
    deflection of the ideal skyhook."""
    fig, (ax_v, ax_d) = plt.subplots(2, 1, sharex=True, figsize=(7.0, 5.5), height_ratios=[1, 2])
    ax_v.plot(t, grade, color=_COLOURS["track"])
    ax_v.set_ylabel(axis_label("zd_t").replace(" [", "\n["))
    ax_v.set_title(title)
    for name, deflection in deflections.items():
        ax_d.plot(t, 1e3 * np.asarray(deflection), label=name)
    ax_d.axhline(1e3 * standing[0], color="C1", ls=":", lw=1.0, label=standing[1])
    ax_d.axhline(0.0, color="0.5", lw=0.8)
    ax_d.set_xlabel("time $t$ [s]")
    ax_d.set_ylabel(axis_label("defl", "mm"))
    ax_d.set_xlim(0.0, shown)
    ax_d.legend(loc="lower right")
    return ax_v, ax_d


def plot_body_ringing(t: np.ndarray, oscillation: np.ndarray, decay_rate: float, settle_from: float,
                      zt_dot: np.ndarray, zd_v: np.ndarray, zd_b: np.ndarray, zoom: tuple[float, float],
                      titles: tuple[str, str]) -> tuple[Axes, Axes]:
    """Top: the body's oscillation about its new level [m → mm] from ``settle_from`` [s], with the envelope
    ±A e^(−σ t) of decay rate ``decay_rate`` = ζω_n [1/s] drawn through its first maximum. Bottom: the track,
    bogie and body velocities [m/s] over the ``zoom`` window (start, end) [s]."""
    fig, (ax_env, ax_zoom) = plt.subplots(2, 1, figsize=(7.0, 6.0))
    first = int(np.argmax(oscillation))
    envelope = 1e3 * oscillation[first] * np.exp(-decay_rate * (t - t[first]))
    after, settling = t >= t[first], t >= settle_from
    ax_env.plot(t[settling], 1e3 * oscillation[settling], color=_COLOURS["body"], label="body about its new level")
    ax_env.plot(t[after], envelope[after], "k--", lw=1.0, label=r"envelope $\pm A\,e^{-\zeta\omega_n t}$ of the body mode")
    ax_env.plot(t[after], -envelope[after], "k--", lw=1.0)
    ax_env.set_xlabel("time $t$ [s]")
    ax_env.set_ylabel("body displacement about\nits new level $z_v - \\Delta z_t$ [mm]")
    ax_env.set_title(titles[0])
    ax_env.legend(loc="upper right")
    window = (t >= zoom[0]) & (t <= zoom[1])
    ax_zoom.plot(t[window], zt_dot[window], color=_COLOURS["track"], lw=0.8, ls="--", label="track (input)")
    ax_zoom.plot(t[window], zd_b[window], color=_COLOURS["bogie"], label="bogie")
    ax_zoom.plot(t[window], zd_v[window], color=_COLOURS["body"], label="body")
    ax_zoom.set_xlabel("time $t$ [s]")
    ax_zoom.set_ylabel("track, bogie and body velocity\n" r"$\dot z_t$, $\dot z_b$, $\dot z_v$ [m/s]")
    ax_zoom.set_title(titles[1])
    ax_zoom.legend(loc="upper right")                 # above the body's slow peak
    return ax_env, ax_zoom
