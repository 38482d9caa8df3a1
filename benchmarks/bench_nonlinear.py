"""Exact nonlinear simulation speed and accuracy, against scipy.integrate.solve_ivp in the same run.

Run: .venv/bin/python benchmarks/bench_nonlinear.py
Targets: 100 s at 1 kHz of the clipped semi-active skyhook on the quarter car with a bump stop in <= 1 s; 32 seeds
of the coach for a confidence interval in <= 30 s; agreement with solve_ivp (DOP853, rtol 1e-12, events) on a
10 s seeded record to 1e-6 of each output's peak.

Baseline: ``tests/ivp_reference.py`` — the same law and stop from the package's plant matrices, integrated by
solve_ivp sample by sample with the track velocity held, each mode of the law run smooth and ended at a terminal
event. Which is more exact: ours, by construction — between switches the region's matrix exponential (round-off
only), each switch the root of the exact series to round-off; the reference carries DOP853's truncation and locates
each event on its interpolating dense output. The script prints each against itself (ours on a grid of half the
step, other instants to split the runs at; solve_ivp at a ten times tighter rtol) beside their difference.

No thread variable is set: the package limits its own BLAS threads (railsusp_nb.core.threads); each of our timings is
printed beside the same forced single-threaded.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

import railsusp_nb as rs
from _timing import median_seconds, threads_row

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from ivp_reference import clipped_with_bump_stop  # noqa: E402

TRACK = rs.RandomTrack(2.5e-7, 31.0)
LAW = rs.SemiActiveSkyhook(30e3, 1e3, 40e3)
LIMITS = rs.Limits(stroke=0.015, bump_stiffness=1e6)


def main() -> None:
    t = rs.time_grid(100.0, 1e-3)
    zd = TRACK.sample_velocity(t, 1)
    run = rs.nonlinear_run(rs.MK3, LAW, t, zd, LIMITS)
    contacts = sum(1 for s in run.switches if s.part == "bump" and s.after != 0)
    print(f"100 s at 1 kHz, clipped skyhook, bump stop: {len(run.switches)} switches, {contacts} contacts")
    long = threads_row("railsusp_nb.simulate_nonlinear", lambda: rs.simulate_nonlinear(rs.MK3, LAW, t, zd, LIMITS),
                       repeats=3)
    print(f"  target <= 1 s: {'met' if long <= 1.0 else 'NOT met'}")

    t10 = rs.time_grid(10.0, 1e-3)
    zd10 = TRACK.sample_velocity(t10, 1)
    ours = median_seconds(lambda: rs.simulate_nonlinear(rs.MK3, LAW, t10, zd10, LIMITS), repeats=5)
    start = time.perf_counter()
    reference, ref_contacts = clipped_with_bump_stop(rs.MK3, LAW, LIMITS, t10, zd10)
    baseline = time.perf_counter() - start
    run10 = rs.nonlinear_run(rs.MK3, LAW, t10, zd10, LIMITS)
    print(f"10 s record: {len(run10.switches)} switches, "
          f"{sum(1 for s in run10.switches if s.part == 'bump' and s.after != 0)} contacts (solve_ivp: "
          f"{ref_contacts})")
    print(f"  railsusp_nb.simulate_nonlinear           {1e3 * ours:8.1f} ms (median of 5)")
    print(f"  solve_ivp DOP853 rtol 1e-12, events      {1e3 * baseline:8.1f} ms (one run)")
    print(f"  ratio baseline / ours                    {baseline / ours:8.1f}")
    for name, values in reference.items():
        error = np.abs(run10.response[name] - values).max() / np.abs(values).max()
        print(f"  agreement {name:6s} {error:9.2e} of its peak   (target <= 1e-6)")
    # which is more exact: each against itself, ours on a grid of half the step (the same held track, other sample
    # instants to split the runs at), solve_ivp at a ten times tighter rtol
    fine_t = rs.time_grid(10.0, 5e-4)
    fine = rs.simulate_nonlinear(rs.MK3, LAW, fine_t, np.repeat(zd10, 2)[:fine_t.size], LIMITS)
    tighter, _ = clipped_with_bump_stop(rs.MK3, LAW, LIMITS, t10, zd10, rtol=1e-13)

    def worst(a, b) -> float:
        return max(float(np.abs(a[name] - b[name]).max() / np.abs(b[name]).max()) for name in reference)

    halved = worst({k: fine[k][::2] for k in reference}, run10.response)
    print(f"  ours at dt and dt/2 differ by            {halved:9.2e} of the peak")
    print(f"  solve_ivp at rtol 1e-12 and 1e-13 by     {worst(tighter, reference):9.2e} of the peak")

    print("coach: 32 seeds of the clipped skyhook with bump stops, r.m.s. with 95 % intervals")
    start = time.perf_counter()
    ride = rs.nonlinear_ride_quality(rs.MK3_COACH, rs.SemiActiveSkyhook(60e3, 2e3, 80e3), TRACK, 10.0, 32,
                                     rs.Limits(stroke=0.015, bump_stiffness=2e6), warm_up=5.0)
    coach_time = time.perf_counter() - start
    for name in ("zdd_front", "zdd_rear", "defl_front"):
        interval = ride[name]
        print(f"  {name:10s} {interval.value:.5g} ({interval.low:.5g} … {interval.high:.5g})")
    print(f"  32 seeds x (5 + 10) s                    {coach_time:8.1f} s   (target <= 30 s: "
          f"{'met' if coach_time <= 30.0 else 'NOT met'})")


if __name__ == "__main__":
    main()
