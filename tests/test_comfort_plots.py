"""Figures of comfort from sampled accelerations (railsusp_nb.present.comfort_plots): labels in words, symbol and
unit, the index in the title, the model's level drawn, and refusals."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import railsusp_nb as rs  # noqa: E402
from railsusp_nb.present.comfort_plots import plot_comfort_report, plot_gain_errors

REPORT = rs.comfort_report(rs.read_recording(rs.EXAMPLE_RIDE, units="m/s^2"))


def test_comfort_report_figure_labels_title_and_levels():
    fig = plot_comfort_report(REPORT, expected={"z": 0.055})
    labels = [ax.get_ylabel() for ax in fig.axes]
    assert len(labels) == 3 and all("[m/s²]" in label for label in labels)
    assert labels[0].startswith("longitudinal $C_{cx}$") and "$W_d$-weighted" in labels[0]
    assert labels[2].startswith("vertical $C_{cz}$") and "$W_b$-weighted" in labels[2]
    assert fig.axes[2].get_xlabel() == "time $t$ [s]"
    assert f"$N_{{MV}}$ = {REPORT.mean.n_mv:.2f}" in fig.axes[0].get_title()
    levels = {line.get_label(): line.get_ydata()[0] for line in fig.axes[2].get_lines()}
    assert levels["model, exact r.m.s."] == 0.055 and levels["P95"] == REPORT.mean.p95["z"]
    assert "model, exact r.m.s." not in [line.get_label() for line in fig.axes[0].get_lines()]
    plt.close(fig)


def test_a_vertical_only_report_says_so_in_the_title():
    vertical = rs.comfort_report(rs.Recording(t0=0.0, fs=200.0, acc={"z": REPORT.series["z"].rms.repeat(1000)},
                                              source="z only"))
    fig = plot_comfort_report(vertical)
    assert len(fig.axes) == 1 and "z part only" in fig.axes[0].get_title()
    plt.close(fig)


def test_gain_error_figure():
    fig = plot_gain_errors("Wb", rates=(100.0, 200.0), methods=("zero-order hold", "quintic spline"))
    assert len(fig.axes) == 2 and fig.axes[0].get_xlabel() == "frequency $f$ [Hz]"
    assert "[%]" in fig.axes[0].get_ylabel() and "100 Hz" in fig.axes[0].get_title()
    quintic = next(line for line in fig.axes[0].get_lines() if line.get_label() == "quintic spline")
    f, error = quintic.get_xdata(), quintic.get_ydata()
    assert f[-1] < 50.0 and np.all(error[f <= 30.0] < 1.0)        # within 1 % up to 0.3 fs
    plt.close(fig)


@pytest.mark.parametrize("call, error, match", [
    (lambda: plot_comfort_report("report"), TypeError, "report = "),
    (lambda: plot_comfort_report(REPORT, expected={"w": 1.0}), ValueError, r"expected holds the axes \['w'\]"),
    (lambda: plot_gain_errors(rates=(50.0,)), ValueError, "fs = 50.0 Hz is below"),
    (lambda: plot_gain_errors(methods=("tustin",)), ValueError, "methods holds 'tustin'"),
    (lambda: plot_gain_errors(rates=100.0), TypeError, "rates"),
])
def test_bad_input_to_the_figures_is_refused(call, error, match):
    with pytest.raises(error, match=match):
        call()
    plt.close("all")
