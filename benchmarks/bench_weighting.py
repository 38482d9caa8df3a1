"""weight_signal (quintic spline, no lag) vs its former method, the exact zero-order hold
(railsusp_nb.core.systems.zoh_filter, the engine of simulate), on 600 s of a seeded signal at 1 kHz (the only rate
the former method accepted), W_b, in one process; and weight_signal alone at the recording rates.

Run: .venv/bin/python benchmarks/bench_weighting.py   (prints both medians and the ratio)
Both run the analog filter's exact recursion in blocks of samples as matrix products (railsusp_nb.core.systems.blocked); the
spline reads six taps of its B-spline coefficients per step (six input windows) after the spline prefilter, the
zero-order hold one sample: the spline is expected to be several times slower, and both weight an hour of 1 kHz
samples in well under a second. No thread variable is set: the package limits its own BLAS threads; the former
method, a private kernel, is timed at its best of one thread and the default.
"""

from __future__ import annotations

import numpy as np

import railsusp_nb as rs
from _timing import baseline_seconds, median_seconds
from railsusp_nb.core.systems import zoh_filter


def main() -> None:
    t = rs.time_grid(600.0, 1e-3)
    a = np.random.default_rng(1).normal(size=t.size)
    a[0] = 0.0
    A, B, C, _ = rs.weighting_filter("Wb")
    ours = median_seconds(lambda: rs.weight_signal(a, t, "Wb"), repeats=7)
    baseline = baseline_seconds(lambda: zoh_filter(A, B[:, 0], C, a, 1e-3), repeats=7)
    print(f"600 s at 1 kHz ({t.size} samples), W_b")
    print(f"  weight_signal (quintic spline)        {1e3 * ours:8.1f} ms (median of 7)")
    print(f"  former method (zero-order hold)       {1e3 * baseline:8.1f} ms (median of 7)")
    print(f"  ratio (slower by)                     {ours / baseline:8.2f} x")
    for fs in (100.0, 200.0, 500.0):
        samples = a[: round(600.0 * fs)]
        seconds = median_seconds(lambda: rs.weight_signal(samples, fs=fs, weighting="Wb"), repeats=7)
        print(f"  weight_signal, 600 s at {fs:g} Hz      {1e3 * seconds:8.1f} ms")


if __name__ == "__main__":
    main()
