"""H2-bound speed, against a baseline measured in the same run.

Run: .venv/bin/python benchmarks/bench_optimal.py
Targets (issue 11): one ``h2_bound`` with one budget <= 20 ms; the front of 50 deflection budgets <= 1 s.

Baseline: the same problem solved with library calls — python-control's ``lqr`` (with the cross term) and scipy's
``solve_continuous_lyapunov`` inside Brent's method on log q, to the same budget accuracy (1e-12 in log q) — what
one writes with the library calls. Ours: Newton on the exact derivatives of the Lagrangian's minimum
(core/lq.py). Also one evaluation (Riccati solution and covariance) on its own, which separates the cost per
evaluation from the number of evaluations. Medians of repeats.

No thread variable is set: the package limits its own BLAS threads (railsusp_nb.core.threads); each of our timings
is printed beside the same forced single-threaded, and each baseline is timed at its best of one thread and the default.
"""

from __future__ import annotations

import math

import control
import numpy as np
from scipy import linalg, optimize

import railsusp_nb as rs
from _timing import baseline_seconds, median_seconds, threads_row
from railsusp_nb.core.bound import h2_problem
from railsusp_nb.core.bound.optimal import _start
from railsusp_nb.core.control import evaluate
from railsusp_nb.core.threads import single_threaded

TRACK = rs.RandomTrack(2.5e-7, 31.0)
DEFL = rs.ride_quality(rs.MK3, rs.Skyhook(30e3), TRACK).defl
FRONT = np.geomspace(4e-3, 2e-2, 50)


def baseline_bound(defl_rms: float) -> float:
    """The bound's acceleration [m/s²] at ``defl_rms`` with library calls: control.lqr (cross term N) and scipy's
    Lyapunov solver in a Brent root find of the deflection budget on log q (1e-12 in log q)."""
    problem = h2_problem(rs.MK3, TRACK, None, False, False)
    A, B, g, W = problem.A, problem.b[:, None], problem.g, problem.W
    ca, da = problem.objective.c, problem.objective.d
    cd = problem.constraints[0].c
    GWG = W * np.outer(g, g)

    def solve(log_q: float) -> tuple[float, float]:
        Q = np.outer(ca, ca) + math.exp(log_q) * np.outer(cd, cd)
        K, _, _ = control.lqr(A, B, Q, np.array([[da * da]]), (ca * da)[:, None])
        X = linalg.solve_continuous_lyapunov(A - B @ K, -GWG)
        acc = ca - da * K[0]
        return float(acc @ X @ acc), float(cd @ X @ cd)

    q0 = math.log(_start(problem, {"defl": defl_rms ** 2})[0])
    root = optimize.brentq(lambda s: math.log(solve(s)[1] / defl_rms ** 2), q0 - 4.0, q0 + 4.0, xtol=1e-12,
                           rtol=1e-12)
    return math.sqrt(solve(root)[0])


def cold_bound() -> rs.Bound:
    h2_problem.cache_clear()          # the design plant assembled again (interconnect, coordinates)
    return rs.h2_bound(rs.MK3, TRACK, DEFL)


def main() -> None:
    ours = rs.h2_bound(rs.MK3, TRACK, DEFL).acc
    base = baseline_bound(DEFL)
    print(f"agreement: bound acceleration {ours:.12g} m/s^2, baseline {base:.12g} (relative {abs(ours / base - 1):.1e})")
    print("one h2_bound, one budget (target <= 20 ms)")
    one = threads_row("design plant cached", lambda: rs.h2_bound(rs.MK3, TRACK, DEFL), 101)
    cold = median_seconds(cold_bound, 51)
    one_base = baseline_seconds(lambda: baseline_bound(DEFL), 11)
    print(f"  {1e3 * cold:.2f} ms with the design plant assembled anew; baseline {1e3 * one_base:.1f} ms (at its best of "
          f"1 and default threads); ratio baseline/ours {one_base / one:.1f}")
    front = median_seconds(lambda: rs.bound_front(rs.MK3, TRACK, FRONT), 11)
    front_base = baseline_seconds(lambda: [baseline_bound(d) for d in FRONT], 3)
    print(f"front of {FRONT.size} budgets: {1e3 * front:.1f} ms (target <= 1000 ms); baseline {1e3 * front_base:.1f} "
          f"ms; ratio baseline/ours {front_base / front:.1f}")
    problem = h2_problem(rs.MK3, TRACK, None, False, False)
    lam = np.array([rs.h2_bound(rs.MK3, TRACK, DEFL).q])
    A, B, g = problem.A, problem.b[:, None], problem.g
    ca, da, cd = problem.objective.c, problem.objective.d, problem.constraints[0].c
    Q = np.outer(ca, ca) + lam[0] * np.outer(cd, cd)

    def library_evaluation() -> None:
        K, _, _ = control.lqr(A, B, Q, np.array([[da * da]]), (ca * da)[:, None])
        linalg.solve_continuous_lyapunov(A - B @ K, -problem.W * np.outer(g, g))

    single = median_seconds(single_threaded(lambda: evaluate(problem, lam)), 201)   # as h2_bound runs it
    single_base = baseline_seconds(library_evaluation, 51)
    print(f"one evaluation (Riccati + covariance; ours also the Hessian): {1e6 * single:.0f} us; control.lqr + "
          f"scipy Lyapunov {1e6 * single_base:.0f} us; ratio {single_base / single:.1f}")
    weighted = median_seconds(lambda: rs.h2_bound(rs.MK3, TRACK, DEFL, 3e3, "Wb"), 11)
    print(f"(for information) one Wb-weighted h2_bound with deflection and force budgets: {1e3 * weighted:.1f} ms")


if __name__ == "__main__":
    main()
