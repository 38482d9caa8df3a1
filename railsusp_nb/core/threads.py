"""BLAS threads of the package's own kernels: one, and only while the package computes.

The package's matrices have a few dozen states and its long products are memory-bound: OpenBLAS threads there cost
more in hand-offs than they give (closed-loop ``simulate`` of 100 s at 1 kHz about three times slower with the
default threads on two cores). A user starting JupyterLab sets no ``OPENBLAS_NUM_THREADS``, so the package limits
the threads itself, with threadpoolctl, *only for the duration of its own calls*: each public entry point that does
linear algebra runs under :func:`single_threaded`, which sets every loaded BLAS library (NumPy's and SciPy's
OpenBLAS, or whatever BLAS they were built with) to one thread on entry and gives back the count it found on exit.
A user's own large products in the same kernel, before or after a call, keep all their threads.

An entry point calling another changes nothing more (the outermost call sets and restores). Calls from several
Python threads at once are counted under a lock: the first to enter sets the limit, the last to leave restores it,
once. BLAS thread counts are process-wide, so a user's BLAS call that runs in *another* Python thread while the
package computes is single-threaded for that time too; and whether a count set from a thread other than the main one
takes effect is the BLAS library's choice (NumPy's OpenBLAS does not always apply it), so the limit is certain only
for calls from the main thread — where a notebook, its widgets' callbacks and a script run.
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import TypeVar

from threadpoolctl import ThreadpoolController

__all__ = ["single_threaded", "is_single_threaded"]

F = TypeVar("F", bound=Callable)

_lock = threading.Lock()
_state: dict[str, object] = {"depth": 0, "limiter": None, "blas": None}


def _enter() -> None:
    with _lock:
        if _state["depth"] == 0:
            if _state["blas"] is None:
                # found on first use, when NumPy and SciPy have loaded their BLAS (scipy.linalg loads its own)
                _state["blas"] = ThreadpoolController().select(user_api="blas")
            _state["limiter"] = _state["blas"].limit(limits=1)
        _state["depth"] += 1


def _leave() -> None:
    with _lock:
        _state["depth"] -= 1
        if _state["depth"] == 0:
            _state["limiter"].restore_original_limits()
            _state["limiter"] = None


def single_threaded(function: F) -> F:
    """``function`` run with one BLAS thread, the caller's thread count restored when it returns or raises (module
    docstring)."""

    @functools.wraps(function)
    def run(*args, **kwargs):
        __tracebackhide__ = True
        _enter()
        try:
            return function(*args, **kwargs)
        finally:
            _leave()

    run.single_threaded = True
    return run  # type: ignore[return-value]


def is_single_threaded(function: object) -> bool:
    """True if ``function`` (or a class's ``__init__``) runs under :func:`single_threaded`."""
    return getattr(function, "single_threaded", False) is True
