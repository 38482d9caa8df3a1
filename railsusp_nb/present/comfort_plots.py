"""Figures of EN 12299 comfort from sampled accelerations: the continuous comfort of a
:class:`railsusp_nb.ComfortReport` per axis, and the gain error of the weighting's discretisations over frequency.

Values arrive in SI and are drawn in m/s², the unit of EN 12299's comfort scales, and in per cent.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ..core import _checks
from ..core.comfort import COMPARED, EN12299_WEIGHTING, ComfortReport, evaluated_band, gain_error

__all__ = ["plot_comfort_report", "plot_gain_errors"]

_AXIS_WORDS = {"x": "longitudinal", "y": "lateral", "z": "vertical"}
_COLOURS = {"x": "C2", "y": "C1", "z": "C0"}
_METHOD_STYLES = {"zero-order hold": ("C3", "-"), "first-order hold": ("C1", "-"), "cubic spline": ("C2", "--"),
                  "quintic spline": ("C0", "-"), "bilinear": ("0.4", ":")}


def plot_comfort_report(report: ComfortReport, title: str | None = None,
                        expected: Mapping[str, float] | None = None) -> Figure:
    """One panel per recorded axis: C_c as a step over each 5 s block, its P50 (dashed) and P95 (dotted) levels,
    and, for the axes of ``expected`` (axis → a weighted r.m.s. [m/s²], e.g. a model's exact value), that level
    (solid grey); the title gives N_MV (or its partial value, labelled) and Sperling's W_z. Returns the figure."""
    _checks.instance("report", report, ComfortReport, "a ComfortReport, e.g. from railsusp_nb.comfort_report")
    expected = {} if expected is None else dict(expected)
    stray = [axis for axis in expected if axis not in report.axes]
    if stray:
        raise ValueError(f"expected holds the axes {stray}, which the report lacks; valid: {report.axes}")
    fig, panels = plt.subplots(len(report.axes), 1, figsize=(8.5, 1.9 + 1.6 * len(report.axes)), sharex=True,
                               squeeze=False)
    for ax, axis in zip(panels[:, 0], report.axes):
        s = report.series[axis]
        colour = _COLOURS[axis]
        # each value drawn over its own block (t − 5 s, t]
        ax.step(np.r_[s.t[0] - s.window, s.t], np.r_[s.rms[:1], s.rms], where="pre", color=colour, lw=1.3,
                label="$C_c$, 5 s r.m.s.", zorder=3)
        ax.axhline(report.mean.p50[axis], color=colour, ls="--", lw=1.0, label="P50")
        ax.axhline(report.mean.p95[axis], color=colour, ls=":", lw=1.6, label="P95")
        if axis in expected:
            ax.axhline(expected[axis], color="0.45", lw=1.0, label="model, exact r.m.s.", zorder=2)
        weighting = EN12299_WEIGHTING[axis].replace("W", "W_")
        ax.set_ylabel(f"{_AXIS_WORDS[axis]} $C_{{c{axis}}}$\n(${weighting}$-weighted) [m/s²]")
        ax.set_ylim(bottom=0.0)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    panels[-1, 0].set_xlabel("time $t$ [s]")
    wz = ", ".join(f"$W_{{z,{a}}}$ = {v:.2f}" for a, v in report.sperling.items())
    label = report.mean.label().replace("N_MV", "$N_{MV}$")
    head = title if title is not None else f"EN 12299 continuous comfort of {report.source}"
    panels[0, 0].set_title(f"{head}\n{label} = {report.mean.partial:.2f}" + (f";  Sperling {wz}" if wz else ""),
                           fontsize=9)
    return fig


def plot_gain_errors(weighting: str = "Wb", rates: Sequence[float] = (100.0, 200.0),
                     methods: Sequence[str] = COMPARED) -> Figure:
    """One panel per sample rate: |gain error| [%] of ``weighting`` discretised by each of ``methods`` against the
    analog filter, from 0.4 Hz to just below fs/2 (log scales), with the 1 % line and the top of the band evaluated
    (:func:`railsusp_nb.evaluated_band`). Returns the figure."""
    rates = _checks.sequence("rates", rates, "a sequence of sample rates >= 100 Hz")
    methods = _checks.names("methods", methods, COMPARED)
    fig, panels = plt.subplots(1, len(rates), figsize=(4.6 * len(rates) + 1.6, 3.9), sharey=True, squeeze=False)
    for ax, fs in zip(panels[0], rates):
        top = evaluated_band(fs)[1]
        f = np.geomspace(0.4, 0.49 * fs, 400)
        for method in methods:
            colour, ls = _METHOD_STYLES[method]
            error = np.maximum(100 * np.abs(gain_error(weighting, f, fs, method)), 1e-6)
            ax.loglog(f, error, color=colour, ls=ls, lw=1.4, label=method)
        ax.axhline(1.0, color="k", lw=0.8, ls="--", label="1 %")
        ax.axvline(top, color="k", lw=0.8, ls="-.", label="top of the band evaluated")
        ax.set_ylim(1e-5, 100.0)
        ax.set_xlabel("frequency $f$ [Hz]")
        ax.set_title(f"{weighting.replace('W', '$W_')}$ sampled at $f_s$ = {fs:g} Hz", fontsize=9)
    panels[0, 0].set_ylabel("gain error $|\\,|H_d|/|W| - 1\\,|$ [%]")
    panels[0, -1].legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)
    return fig
