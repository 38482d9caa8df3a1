"""Figures of notebook 10 (wheelbase preview): the bound's feed-forward kernel over the stored track, and the floor
responses above each bogie of the designs with and without preview. They take the SI results of the core and
convert at the edge."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ..core.bound import CoachBound
from ..core.control import Controller, close_loop
from ..core.random import track_response
from ..core.systems import wheelset_delays
from ..core.vehicle import CoachParams, RandomTrack, coach

__all__ = ["plot_preview_kernel", "plot_floor_responses"]

_ENDS = ("front", "rear")
_STYLES = ({"lw": 2.2, "color": "k"}, {"lw": 1.6, "color": "C0", "ls": "--"}, {"lw": 1.4, "color": "C1", "ls": "-."},
           {"lw": 1.4, "color": "C2", "ls": ":"}, {"lw": 1.2, "color": "C3", "ls": (0, (6, 2, 1, 2))})


def plot_preview_kernel(params: CoachParams, bound: CoachBound) -> Figure:
    """The realised feed-forward of ``bound`` (:class:`railsusp_nb.PreviewFeedback`): each actuator's force per metre
    of rail rise over each stored cell, against the lag r = distance behind the leading wheelset / V [s] — the
    kernel −R⁻¹Bᵀk(r) averaged over the cell — with the wheelsets' delays marked. The tap gains act on rail heights;
    their running sum is the gain on the rise across each cell."""
    law = bound.controller
    kernel = np.cumsum(law.tap_gains, axis=1)[:, :-1]            # N/m on the rise across each cell
    lag = (np.arange(kernel.shape[1]) + 0.5) * law.spacing / law.speed
    fig, ax = plt.subplots(figsize=(8.0, 3.8))
    for k, end in enumerate(_ENDS):
        ax.step(lag, kernel[k] / 1e3, where="mid", label=f"{end} actuator", **_STYLES[k])
    for j, tau in enumerate(np.sort(wheelset_delays(coach(params), law.speed))):
        ax.axvline(tau, color="0.6", lw=0.8, ls=":", zorder=0)
        ax.annotate(f"wheelset {j + 1}", (tau, 1.0), xycoords=("data", "axes fraction"), rotation=90, va="top",
                    ha="right", fontsize=8, color="0.35")
    ax.axhline(0.0, color="0.8", lw=0.8, zorder=0)
    ax.set_xlabel("lag behind the leading wheelset $r$ [s]")
    ax.set_ylabel("feed-forward gain on the rail's rise\n$-R^{-1}B^\\mathsf{T}k(r)$ [kN/m]")
    ax.set_title(f"The bound's memory of the track at {law.speed:g} m/s (stored every {law.spacing:g} m)")
    ax.legend(fontsize=8, loc="lower right")
    return fig


def plot_floor_responses(params: CoachParams, designs: Sequence[tuple[str, Controller | None]], track: RandomTrack,
                         f_hz: np.ndarray | None = None) -> Figure:
    """|z̈ / ż_t| of the floor above each bogie (one panel per end) for each design (``None``: passive) on
    ``params`` at ``track.speed``, per unit leading-rail velocity, every wheelset delayed exactly
    (:func:`railsusp_nb.track_response`)."""
    f = np.geomspace(0.1, 20.0, 240) if f_hz is None else np.asarray(f_hz, dtype=float)
    plant = coach(params)
    fig, axes = plt.subplots(2, 1, figsize=(8.0, 6.4), sharex=True, layout="constrained")
    for k, (label, controller) in enumerate(designs):
        loop = plant if controller is None else close_loop(plant, controller)
        for ax, end in zip(axes, _ENDS):
            ax.loglog(f, np.abs(track_response(loop, track, f"zdd_{end}", f)), label=label, **_STYLES[k])
    for ax, end in zip(axes, _ENDS):
        ax.set_ylabel(f"floor above the {end} bogie\n$|\\ddot z_{{{end}}} / \\dot z_t|$ [(m/s²)/(m/s)]")
        ax.grid(True, which="major", alpha=0.3)
    axes[-1].set_xlabel("frequency $f$ [Hz]")
    axes[0].set_title(f"Floor acceleration per unit track velocity at {track.speed:g} m/s, every wheelset delayed")
    axes[0].legend(fontsize=8, loc="lower left")
    return fig
