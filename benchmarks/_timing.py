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
    """Median time [s] of the blocked recursion's output product alone (:mod:`railsusp_nb.core.blocked`) on random
    arrays of its sizes: every block's starting state and input windows (one window of L samples per input) times
    the matrix of every output at every sample of a block."""
    import numpy as np

    from railsusp_nb.core.blocked import BLOCK

    rng = np.random.default_rng(0)
    blocks = -(-samples // BLOCK)
    X = rng.normal(size=(blocks, states + inputs * BLOCK))
    W = rng.normal(size=(X.shape[1], BLOCK * outputs))
    Y = np.empty((blocks, BLOCK * outputs))
    return median_seconds(lambda: np.matmul(X, W, out=Y), repeats=21)
