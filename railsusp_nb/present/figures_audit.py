"""The figures of the audit of the paper (notebook 06): the printed eq. (1)'s drifting deflection, Table 3 against
the gain beside our closed loop and the open-loop hypothesis, and the practical skyhook's r.m.s. against the gain
up to its stability limit.

Each function takes computed results (SI units) and draws them, converting to display units here, at the edge.
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ..core.design import RideQuality
from ..paper import Drift, GainOptimum, OpenLoopRide, PaperRow
from .figure_marks import acc_label, mark_paper_choice

__all__ = ["draw_printed_eq1_drift", "draw_table3_against_gain", "draw_gain_optimum"]

#: The three r.m.s. of Tables 2-3: attribute of RideQuality / PaperRow and its axis label.
_COLUMNS = (("acc_pct_g", acc_label()),
            ("defl_mm", r"r.m.s. secondary deflection $z_v - z_b$ [mm]"),
            ("force_kN", r"r.m.s. actuator force $f_{act}$ [kN]"))
_GAIN_LABEL = r"skyhook gain $c_{sky}$ [kN·s/m]"


def draw_printed_eq1_drift(t: np.ndarray, printed: np.ndarray, derived: np.ndarray, drift: Sequence[Drift],
                           K: float, intensity: float, passive_defl: float, paper_defl: float, seed: int,
                           every: int = 50) -> Figure:
    """Left: the secondary deflection z_v − z_b [m] of the printed eq. (1) model (``printed``) and of the derived
    model (``derived``) on the track of ``seed``, sampled at times ``t`` [s] (every ``every``-th sample drawn).
    Right: the printed model's r.m.s. over runs of growing length (``drift``, each seed and the ensemble) against its
    leading term |K| √(W T/2) (``K`` the static deflection per metre of rail lift, ``intensity`` W [m²/s] of the
    track velocity), the derived model's stationary r.m.s. ``passive_defl`` [m] and the paper's ``paper_defl`` [m]."""
    fig, (ax_t, ax_r) = plt.subplots(1, 2, figsize=(11.0, 4.6), width_ratios=[1.4, 1.0])
    step = slice(None, None, every)
    ax_t.plot(t[step], 1e3 * np.asarray(printed)[step], lw=0.6, color="C3", label="printed eq. (1)")
    ax_t.plot(t[step], 1e3 * np.asarray(derived)[step], lw=0.6, color="C0", label="derived model")
    ax_t.set_xlabel("time $t$ [s]")
    ax_t.set_ylabel("secondary deflection $z_v - z_b$ [mm]")
    ax_t.set_title(f"one seeded track (seed {seed}): the printed model wanders off")
    ax_t.legend(loc="lower left")

    T = np.array([d.duration for d in drift])
    for i in range(len(drift[0].per_seed)):
        ax_r.plot(T, [1e3 * d.per_seed[i] for d in drift], "o", color="C3", ms=3, alpha=0.35, zorder=3,
                  label="printed eq. (1), each seed" if i == 0 else None)
    ax_r.plot(T, [1e3 * d.rms for d in drift], "o-", color="C3", zorder=4,
              label=f"printed eq. (1), {len(drift[0].per_seed)} seeds")
    T_line = np.geomspace(0.2 * T[0], 1.25 * T[-1], 50)
    ax_r.plot(T_line, 1e3 * abs(K) * np.sqrt(intensity * T_line / 2), "k--", lw=1.0, label=r"$|K|\sqrt{WT/2}$")
    ax_r.axhline(1e3 * passive_defl, color="C0", label=f"derived model, stationary ({1e3 * passive_defl:.2f} mm)")
    ax_r.axhline(1e3 * paper_defl, color="0.4", ls=":", label=f"paper, Table 2 ({1e3 * paper_defl:.1f} mm)")
    ax_r.set_xscale("log")
    ax_r.set_yscale("log")
    ax_r.set_ylim(0.5 * 1e3 * min(passive_defl, paper_defl), 2.0 * 1e3 * max(max(d.per_seed) for d in drift))
    ax_r.set_xlabel("run length $T$ [s]")
    ax_r.set_ylabel("r.m.s. of $z_v - z_b$ over the run [mm]")
    ax_r.set_title(r"its r.m.s. grows like $\sqrt{T}$")
    ax_r.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncols=2, fontsize=8)
    return fig


def draw_table3_against_gain(gains: np.ndarray, closed: Sequence[RideQuality], closed_fast: Sequence[RideQuality],
                             opened: Sequence[OpenLoopRide], paper_rows: Sequence[PaperRow], speed: float,
                             fast_speed: float, off_trend: float) -> Figure:
    """Three panels (acceleration, deflection, force r.m.s.) against the skyhook gain ``gains`` [N·s/m]: our closed
    loop on the track at ``speed`` (``closed``) and at ``fast_speed`` [m/s] (``closed_fast``), the open-loop
    hypothesis at ``fast_speed`` (``opened``: the force alone and the total), and the paper's ``paper_rows``, the
    row at gain ``off_trend`` [N·s/m] drawn open (it is off the trend of the others)."""
    fig, axes = plt.subplots(1, 3, figsize=(12.0, 4.6))
    x = np.asarray(gains) / 1e3
    for ax, (attr, ylabel) in zip(axes, _COLUMNS):
        ax.plot(x, [getattr(q, attr) for q in closed], color="C0", label=f"ours: closed loop, V = {speed:g} m/s")
        ax.plot(x, [getattr(q, attr) for q in closed_fast], color="C0", ls="--",
                label=f"closed loop, V = {fast_speed:g} m/s")
        ax.plot(x, [getattr(o.force_only, attr) for o in opened], color="C1",
                label=f"open loop, V = {fast_speed:g} m/s: force alone")
        ax.plot(x, [getattr(o.total, attr) for o in opened], color="C1", ls="--",
                label=f"open loop, V = {fast_speed:g} m/s: total")
        points = [(r.c_sky / 1e3, getattr(r, attr), r.c_sky == off_trend) for r in paper_rows
                  if getattr(r, attr) is not None]
        on = [(c, v) for c, v, off in points if not off]
        off = [(c, v) for c, v, o in points if o]
        ax.plot(*zip(*on), "ks", ms=6, zorder=4, label="paper, Tables 2-3")
        if off:
            ax.plot(*zip(*off), "ks", mfc="white", ms=6, zorder=4,
                    label=f"paper, row {off_trend / 1e3:.0f} (off its trend)")
        ax.set_xlabel(_GAIN_LABEL)
        ax.set_ylabel(ylabel)
        ax.set_xlim(x[0] - 0.03 * (x[-1] - x[0]), x[-1] + 0.03 * (x[-1] - x[0]))
        ax.set_ylim(bottom=0)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=3)
    fig.suptitle("Table 3 against the gain: our closed loop, the open-loop hypothesis and the paper")
    return fig


def draw_gain_optimum(gains: np.ndarray, rides: Sequence[RideQuality], best_acc: GainOptimum,
                      best_defl: GainOptimum, paper_gain: float, title: str) -> Figure:
    """Two panels sharing a logarithmic gain axis: the r.m.s. body acceleration and secondary deflection of the
    closed loop for ``gains`` [N·s/m] (``rides``), each with its minimum (``best_acc``, ``best_defl``) marked, the
    paper's chosen gain ``paper_gain`` [N·s/m] and the stability limit of the law (``best_acc.limit``). The
    deflection grows without bound near the limit: its axis is logarithmic, so the whole curve stays in view."""
    fig, (ax_a, ax_d) = plt.subplots(2, 1, figsize=(7.0, 6.0), sharex=True)
    x = np.asarray(gains) / 1e3
    acc = [q.acc_pct_g for q in rides]
    defl = [q.defl_mm for q in rides]
    ax_a.semilogx(x, acc, color="C0")
    ax_a.plot(best_acc.c_sky / 1e3, best_acc.ride.acc_pct_g, "o", color="C0", zorder=4)
    ax_a.annotate(f"least: {best_acc.c_sky / 1e3:.0f} kN·s/m", (best_acc.c_sky / 1e3, best_acc.ride.acc_pct_g),
                  xytext=(-10, -4), textcoords="offset points", ha="right", va="top", fontsize=8, color="C0")
    ax_a.set_ylim(0, 1.08 * max(acc))
    ax_a.set_ylabel(_COLUMNS[0][1])
    ax_d.loglog(x, defl, color="C3")
    ax_d.plot(best_defl.c_sky / 1e3, best_defl.ride.defl_mm, "o", color="C3", zorder=4)
    ax_d.annotate(f"least: {best_defl.c_sky / 1e3:.0f} kN·s/m", (best_defl.c_sky / 1e3, best_defl.ride.defl_mm),
                  xytext=(0, -8), textcoords="offset points", ha="center", va="top", fontsize=8, color="C3")
    ax_d.set_ylim(0.6 * min(defl), 1.6 * max(defl))
    ax_d.set_ylabel(_COLUMNS[1][1])
    ax_d.set_xlabel(_GAIN_LABEL)
    for ax in (ax_a, ax_d):
        mark_paper_choice(ax, paper_gain / 1e3)
        ax.axvline(best_acc.limit / 1e3, color="k", lw=0.8)
    ax_a.text(paper_gain / 1e3 * 1.06, 0.05, f"paper's choice\n{paper_gain / 1e3:.0f} kN·s/m", fontsize=8,
              color="0.3", transform=ax_a.get_xaxis_transform())
    ax_a.text(best_acc.limit / 1e3 * 0.94, 0.05, f"stability limit\n{best_acc.limit / 1e3:.0f} kN·s/m", fontsize=8,
              ha="right", transform=ax_a.get_xaxis_transform())
    ax_a.set_title(title)
    return fig
