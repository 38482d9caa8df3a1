"""Figures of skyhook control (notebook 04): random-track time histories, passive against active (the paper's
Figures 12 and 13), and the fine sweep of the gain."""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ..core.design import SweepResult
from ..core.systems import Response
from ..core.units import in_pct_g
from .figure_marks import acc_label, mark_paper_gains, mark_passive, plain_log_axis

__all__ = ["plot_time_histories", "plot_gain_sweep"]

_GREYS = ("0.55", "C0", "C3", "C2")


def plot_time_histories(t: np.ndarray, runs: Mapping[str, Response], window: tuple[float, float], seed: int
                        ) -> Figure:
    """Body acceleration [%g] and the body's displacement relative to the rail, z_v − z_t [mm], of each run (label
    → response to the same track sample of seed ``seed``) over the time ``window`` [s]: the paper's Figures 12 and
    13. Relative to the rail, because the rail itself wanders as a random walk (notebook 03); the legend sits above
    the axes."""
    keep = (t >= window[0]) & (t <= window[1])
    fig, (ax_a, ax_z) = plt.subplots(2, 1, sharex=True, figsize=(8.0, 5.8))
    for (label, run), colour in zip(runs.items(), _GREYS):
        width = 0.8 if colour == _GREYS[0] else 0.9
        ax_a.plot(t[keep], in_pct_g(run["zdd_v"][keep]), lw=width, color=colour, label=label)
        ax_z.plot(t[keep], 1e3 * run["z_vt"][keep], lw=1.2, color=colour)
    ax_a.set_ylabel(acc_label("body acceleration"))
    ax_a.set_title(f"random track, seed {seed}: body acceleration (paper, Figure 12)", fontsize=10)
    ax_z.axhline(0.0, color="k", lw=0.6)
    ax_z.set_ylabel("body relative to the rail\n$z_v - z_t$ [mm]")
    ax_z.set_xlabel("time $t$ [s]")
    ax_z.set_title("body displacement relative to the rail (paper, Figure 13)", fontsize=10)
    fig.legend(*ax_a.get_legend_handles_labels(), loc="outside upper center", ncols=len(runs), fontsize=9)
    return fig


def plot_gain_sweep(practical: SweepResult, ideal: SweepResult, passive: SweepResult, practical_label: str
                    ) -> Figure:
    """Random-track r.m.s. acceleration, deflection and force, and the gradient transition's peak deflection, over
    the gain (log axis, kN·s/m, so that the paper's gains sit mid-axis), for the practical law (``practical``,
    one cut-off) and the ideal law (``ideal``); ``passive`` is the one-point sweep of the passive vehicle (its
    levels, dotted). The paper's four gains are thin grey lines; one legend above the four axes."""
    fig, axes = plt.subplots(2, 2, sharex=True, figsize=(9.0, 6.2))
    gains = practical.c_sky / 1e3
    series = [("acc_pct_g", acc_label()), ("defl_mm", "r.m.s. secondary deflection\n$z_v - z_b$ [mm]"),
              ("force_kN", "r.m.s. actuator force $f_{act}$ [kN]"),
              ("gradient_peak_mm", "gradient transition: peak\n$|z_v - z_b|$ [mm]")]
    for k, (ax, (name, label)) in enumerate(zip(axes.flat, series)):
        ax.plot(gains, getattr(practical, name), label=practical_label)
        ax.plot(ideal.c_sky / 1e3, getattr(ideal, name), ls="--", label="ideal law")
        if name != "force_kN":
            mark_passive(ax, float(getattr(passive, name)[0]), label="passive" if k == 0 else None)
        mark_paper_gains(ax, label=k == 0)
        ax.set_xscale("log")
        plain_log_axis(ax.xaxis, [3, 10, 30, 100, 300])
        ax.set_ylabel(label)
    for ax in axes[1]:
        ax.set_xlabel("skyhook gain $c_{sky}$ [kN·s/m]")
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside upper center", ncols=4, fontsize=9)
    return fig
