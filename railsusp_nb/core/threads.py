"""BLAS threads of the package's own kernels: one, and only while the package computes.

The package's matrices have a few dozen states and its long products are memory-bound: OpenBLAS threads there cost
more in hand-offs than they give (closed-loop ``simulate`` of 100 s at 1 kHz about three times slower with the
default threads on two cores). A user starting JupyterLab sets no ``OPENBLAS_NUM_THREADS``, so the package limits
the threads itself, with threadpoolctl, *only for the duration of its own calls*: each public entry point that does
linear algebra runs under :func:`single_threaded`, which sets every loaded BLAS library (NumPy's and SciPy's
OpenBLAS, or whatever BLAS they were built with) to one thread on entry and gives back the count it found on exit.
A user's own large products in the same kernel, before or after a call, keep all their threads.

An entry point calling another changes nothing more (the outermost call sets and restores), and a library already
on one thread is not touched: the cost is a few calls into each library (about 10 µs, beside a design point's
150 µs). Calls from several Python threads at once are counted under a lock: the first to enter sets the limit, the
last to leave restores it, once. OpenBLAS's pool is process-wide, so a user's BLAS call that runs in *another*
Python thread while the package computes is single-threaded for that time too; and threadpoolctl lets only one
Python thread (the first to set a limit) control that pool, so the limit is certain for calls from that thread —
the main one, where a notebook, its widgets' callbacks and a script run.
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
_state: dict[str, object] = {"depth": 0, "saved": None, "blas": None}


def _libraries() -> list:
    """threadpoolctl's controller of each loaded BLAS library, found on first use (when NumPy and SciPy have
    loaded theirs: scipy.linalg brings its own)."""
    if _state["blas"] is None:
        _state["blas"] = ThreadpoolController().select(user_api="blas").lib_controllers
    return _state["blas"]


def _enter() -> None:
    with _lock:
        if _state["depth"] == 0:
            saved = [(lib, lib.get_num_threads()) for lib in _libraries()]
            for lib, count in saved:
                if count != 1:
                    lib.set_num_threads(1)
            _state["saved"] = saved
        _state["depth"] += 1


def _leave() -> None:
    with _lock:
        _state["depth"] -= 1
        if _state["depth"] == 0:
            for lib, count in _state["saved"]:
                if count != 1:
                    lib.set_num_threads(count)
            _state["saved"] = None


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
