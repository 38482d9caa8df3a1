"""Timing helper shared by the benchmark scripts: medians of repeated calls, in one process."""

from __future__ import annotations

import time
from collections.abc import Callable


def median_seconds(call: Callable[[], object], repeats: int, warmup: int = 1) -> float:
    """Median wall time [s] of ``call`` over ``repeats`` runs after ``warmup`` runs (caches, imports)."""
    for _ in range(warmup):
        call()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    times.sort()
    return times[len(times) // 2]


def output_product_seconds(states: int, outputs: int, inputs: int, samples: int) -> float:
    """Median time [s] of the blocked recursion's output product alone (:mod:`railsusp_nb.core.systems.blocked`) on random
    arrays of its sizes: every block's starting state and input windows (one window of L samples per input) times
    the matrix of every output at every sample of a block; one BLAS thread, as the package runs it."""
    import numpy as np
    from threadpoolctl import threadpool_limits

    from railsusp_nb.core.systems.blocked import BLOCK

    rng = np.random.default_rng(0)
    blocks = -(-samples // BLOCK)
    X = rng.normal(size=(blocks, states + inputs * BLOCK))
    W = rng.normal(size=(X.shape[1], BLOCK * outputs))
    Y = np.empty((blocks, BLOCK * outputs))
    with threadpool_limits(limits=1, user_api="blas"):       # as the package runs it
        return median_seconds(lambda: np.matmul(X, W, out=Y), repeats=21)


def baseline_seconds(call: Callable[[], object], repeats: int, warmup: int = 1) -> float:
    """Median wall time [s] of a baseline ``call`` at its best: the lesser of its median with the BLAS threads as
    they are and with one thread (threadpoolctl), so that no ratio is flattered by the baseline's thread count."""
    from threadpoolctl import threadpool_limits

    default = median_seconds(call, repeats, warmup)
    with threadpool_limits(limits=1, user_api="blas"):
        single = median_seconds(call, repeats, warmup)
    return min(default, single)


def threads_row(label: str, call: Callable[[], object], repeats: int, warmup: int = 1, width: int = 40) -> float:
    """Times ``call`` as a user runs it (no thread variable set: the package limits its own BLAS threads) and forced
    onto one BLAS thread from outside (threadpoolctl, what ``OPENBLAS_NUM_THREADS=1`` gave); prints both and their
    ratio (target <= 1.3) and returns the first [s]."""
    from threadpoolctl import threadpool_limits

    default = median_seconds(call, repeats, warmup)
    with threadpool_limits(limits=1, user_api="blas"):
        single = median_seconds(call, repeats, warmup)
    print(f"  {label:{width}s} {1e3 * default:8.3f} ms (median of {repeats}, no thread variable)")
    print(f"  {'  the same forced single-threaded':{width}s} {1e3 * single:8.3f} ms   ratio {default / single:5.2f} "
          "(target <= 1.3)")
    return default
