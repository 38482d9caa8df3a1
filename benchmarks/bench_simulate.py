"""simulate vs scipy.signal.lsim(interp=False) on 100 s of random track at 1 kHz, in one process.

Run: .venv/bin/python benchmarks/bench_simulate.py   (prints both medians, the ratio, and the agreement)
Target (issue 10): the closed loop at least 100x faster than lsim, and exact to 1e-10 of each output's peak.
No thread variable is set: the package limits its own BLAS threads (railsusp_nb.core.threads); each of our timings
is printed beside the same forced single-threaded, and each baseline is timed at its best of one thread and the default.
"""

from __future__ import annotations

import numpy as np
from scipy import signal

import railsusp_nb as rs
from _timing import baseline_seconds, output_product_seconds, threads_row


def main() -> None:
    t = rs.time_grid(100.0, 1e-3)
    zeta = rs.RandomTrack(2.5e-7, 31.0).sample_velocity(t, seed=1)
    for label, system in (("passive", rs.quarter_car(rs.MK3)),
                          ("skyhook 30 kN s/m, fc 0.1 Hz", rs.close_loop(rs.quarter_car(rs.MK3), rs.Skyhook(30e3)))):
        reference = signal.StateSpace(system.A, system.G, system.C, system.H)
        print(f"{label}: 100 s at 1 kHz ({t.size} samples, {len(system.states)} states)")
        ours = threads_row("railsusp_nb.simulate", lambda: rs.simulate(system, t, zeta), repeats=21, width=34)
        baseline = baseline_seconds(lambda: signal.lsim(reference, zeta, t, interp=False), repeats=3)
        y = rs.simulate(system, t, zeta)
        _, y_ref, _ = signal.lsim(reference, zeta, t, interp=False)
        worst = max(np.abs(y[name] - y_ref[:, k]).max() / max(np.abs(y_ref[:, k]).max(), 1e-300)
                    for k, name in enumerate(system.outputs))
        print(f"  scipy.signal.lsim ZOH              {1e3 * baseline:8.2f} ms (median of 3, at its best of 1 and default threads)")
        print(f"  speed-up                           {baseline / ours:8.1f} x")
        print(f"  largest difference / peak          {worst:8.1e}")
        product = output_product_seconds(len(system.states), len(system.outputs), 1, t.size)
        print(f"  of which the output product        {1e3 * product:8.2f} ms (alone, single-threaded, on arrays of its sizes: "
              "the floor of the blocked recursion)")


if __name__ == "__main__":
    main()
