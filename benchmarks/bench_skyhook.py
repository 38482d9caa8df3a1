"""Skyhook design speed, each against its baseline measured in the same run.

Run: .venv/bin/python benchmarks/bench_skyhook.py
Targets (issue 10): one design point (three r.m.s. figures) faster than the plain-SciPy baseline a user would write
(aim 2x); the 100 x 40 (c_sky, fc) map at least 20x a loop of ride_quality + gradient_peak per point. Also the
widget update against a scipy + pyplot re-plot.

Baselines:
* design point: the closed loop assembled by hand from the package's own plant matrices (the model is built once, as
  a user would), reduced to track-relative coordinates, and the r.m.s. from ``scipy.linalg.solve_continuous_lyapunov``;
* map: ``railsusp_nb.ride_quality`` + ``railsusp_nb.gradient_peak`` at every point;
* widget: the figure redrawn from scratch with pyplot and saved as PNG.

No thread variable is set: the package limits its own BLAS threads (railsusp_nb.core.threads); each of our timings
is printed beside the same forced single-threaded, and each baseline is timed at its best of one thread and the default.
"""

from __future__ import annotations

import io
import math
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy import linalg, signal

import railsusp_nb as rs
from _timing import baseline_seconds, median_seconds, threads_row
from railsusp_nb.present.widgets import SkyhookPanel

TRACK = rs.RandomTrack(2.5e-7, 31.0)
P = rs.MK3
PLANT = rs.quarter_car(P)
ROWS = [PLANT.output_index(n) for n in ("zdd_v", "defl", "f_act")]
MEASURED = PLANT.output_index("zdd_v")
KEEP = np.arange(len(PLANT.states)) != PLANT.states.index("z_t")
LIFT = np.array([1.0, 0.0, 1.0, 1.0, 0.0, 1.0])   # z_v, zd_v, z_mp, z_b, zd_b, z_t lifted with the rail


def scipy_closed_loop(c_sky: float, fc: float, zeta: float = 0.7):
    """The practical skyhook loop, assembled by hand from the package's plant matrices, in track-relative
    coordinates: (A, g, C rows of zdd_v, defl, f_act)."""
    A, B, G, C, D = PLANT.A, PLANT.B, PLANT.G, PLANT.C, PLANT.D
    w = 2 * math.pi * fc
    Ak = np.array([[0.0, 1.0], [-w * w, -2 * zeta * w]])
    Bk = np.array([[0.0], [1.0]])
    Ck = np.array([[0.0, -c_sky]])
    Acl = np.block([[A, B @ Ck], [Bk @ C[[MEASURED]], Ak + Bk @ D[[MEASURED]] @ Ck]])
    Ccl = np.hstack([C[ROWS], D[ROWS] @ Ck])
    e = np.concatenate([LIFT, [0.0, 0.0]])
    keep = np.concatenate([KEEP, [True, True]])
    g = (np.vstack([G, Bk * 0.0])[:, 0] - e)[keep]
    return Acl[np.ix_(keep, keep)], g, Ccl[:, keep]


def scipy_design_point(c_sky: float, fc: float) -> np.ndarray:
    A, g, C = scipy_closed_loop(c_sky, fc)
    P_ = linalg.solve_continuous_lyapunov(A, -TRACK.intensity * np.outer(g, g))
    return np.sqrt(np.abs(np.einsum("ij,jk,ik->i", C, P_, C)))   # abs: a zero variance may round to -1e-20


def main() -> None:
    # the baseline's hand-built loop must agree with the package before its time means anything
    ours = rs.ride_quality(P, rs.Skyhook(30e3, 0.1, 0.7), TRACK)
    base = scipy_design_point(30e3, 0.1)
    assert np.allclose(base, [ours.acc, ours.defl, ours.force], rtol=1e-9), (base, ours)

    # a new gain on every call, as from a slider: nothing of the closed loop can come from a cache
    gains = iter(np.linspace(20e3, 60e3, 10_000))
    print("one design point (acc, defl, force r.m.s.), a new c_sky on each call")
    point = threads_row("railsusp_nb.ride_quality",
                        lambda: rs.ride_quality(P, rs.Skyhook(next(gains), 0.1, 0.7), TRACK), repeats=2001, warmup=50)
    base_gains = iter(np.linspace(20e3, 60e3, 10_000))
    point_base = baseline_seconds(lambda: scipy_design_point(next(base_gains), 0.1), repeats=2001, warmup=50)
    print(f"  hand-built loop + solve_continuous_lyap. {1e3 * point_base:8.3f} ms (median of 2001, at its best of 1 and "
          "default threads)")
    print(f"  ratio baseline / ours                    {point_base / point:8.2f}   (target > 1, aim 2)")

    c = np.linspace(0.0, 300e3, 100)
    f = np.logspace(np.log10(0.005), 0.0, 40)
    print("2-D map, 100 c_sky x 40 fc: random-track r.m.s. and gradient peak per point")
    grid = threads_row("railsusp_nb.sweep", lambda: rs.sweep(P, TRACK, c_sky=c, fc=f), repeats=5)
    result = rs.sweep(P, TRACK, c_sky=c, fc=f)
    sample = [i for i in range(c.size * f.size) if result.stable[i]][::40]          # 100 stable points

    def loop() -> None:
        for i in sample:
            controller = rs.Skyhook(float(result.c_sky[i]), float(result.fc[i]), 0.7)
            rs.ride_quality(P, controller, TRACK)
            rs.gradient_peak(P, controller, TRACK)

    per_point = median_seconds(loop, repeats=3, warmup=1) / len(sample)
    print(f"  ride_quality + gradient_peak per point   {c.size * f.size * per_point:8.3f} s "
          f"({len(sample)} stable points timed, scaled to {c.size * f.size})")
    print(f"  ratio baseline / ours                    {c.size * f.size * per_point / grid:8.1f}   (target >= 20)")

    panel = SkyhookPanel(P, TRACK, c_sky=30e3, fc=0.1)
    values = iter(np.tile([40.0, 35.0, 45.0, 30.0], 20))
    print("widget update: c_sky slider release (compute + redraw on Agg + PNG)")
    update = threads_row("SkyhookPanel, lines moved in place", lambda: setattr(panel.c_sky, "value", next(values)),
                         repeats=21, warmup=2)

    # freqresp converts the baseline's state space to a transfer function and warns that its coefficients are
    # ill-conditioned: the very problem the package avoids; the warning is expected here
    warnings.filterwarnings("ignore", category=signal.BadCoefficients)

    def replot() -> None:
        A, g, C = scipy_closed_loop(40e3, 0.1)
        system = signal.StateSpace(A, g[:, None], C, np.zeros((3, 1)))
        fr = np.logspace(-1, 1.5, 300)
        _, h = signal.freqresp(signal.StateSpace(A, g[:, None], C[[0]], np.zeros((1, 1))), w=2 * np.pi * fr)
        t = np.arange(4001) * 5e-3
        _, y, _ = signal.lsim(system, TRACK.sample_velocity(t, seed=1), t, interp=False)
        fig, axes = plt.subplots(3, 1, figsize=(8.0, 6.6), dpi=80, layout="constrained")
        axes[0].loglog(fr, np.abs(h) ** 2 * TRACK.velocity_psd)
        axes[1].plot(t, y[:, 0])
        axes[2].plot(t, y[:, 1])
        fig.savefig(io.BytesIO(), format="png")
        plt.close(fig)

    replot_time = baseline_seconds(replot, repeats=11)
    print(f"  scipy + pyplot re-plot from scratch      {1e3 * replot_time:8.1f} ms (median of 11, at its best of 1 and "
          "default threads)")
    print(f"  ratio baseline / ours                    {replot_time / update:8.1f}")


if __name__ == "__main__":
    main()
