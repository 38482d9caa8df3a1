"""Delays between the wheelsets of a vehicle at a speed, and time grids on which they are whole samples.

A vehicle running front first at speed V over one rail sees at wheelset j, x_j [m] along it (front = +x,
:attr:`railsusp_nb.LinearModel.positions`), the leading wheelset's rail delayed by

    τ_j = (x_1 − x_j) / V,      x_1 = max_j x_j  (the leading wheelset, τ = 0).

A vehicle on one wheelset (the quarter car) has no positions and no delay.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _checks
from .model import LinearModel

__all__ = ["wheelset_delays", "whole_sample_shifts", "delay_step"]


def _positions(system: LinearModel) -> np.ndarray:
    """x [m] of each disturbance of ``system``, in the order of ``system.disturbances`` (a system on one wheelset,
    the quarter car, has no positions and no delay: 0); ``ValueError`` for a system on several wheelsets without
    positions."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.coach(railsusp_nb.MK3_COACH)")
    if not system.positions and len(system.disturbances) == 1:
        return np.zeros(1)
    if not system.positions:
        raise ValueError(f"system has disturbances {system.disturbances} but no wheelset positions (its positions "
                         "are empty): delays need the x [m] of each, e.g. railsusp_nb.coach(params)")
    return np.array([system.positions[d] for d in system.disturbances], dtype=float)


def wheelset_delays(system: LinearModel, speed: float) -> np.ndarray:
    """τ_j = (x_1 − x_j)/V [s] of each disturbance of ``system`` (in its order), the front one 0, running front
    first at ``speed`` [m/s] (0.1 to 150 m/s, like :class:`railsusp_nb.RandomTrack`).

    >>> import railsusp_nb as rs
    >>> from railsusp_nb.core.systems.delays import wheelset_delays
    >>> [round(tau, 4) for tau in wheelset_delays(rs.coach(rs.MK3_COACH), 31.0).tolist()]
    [0.0, 0.0839, 0.5161, 0.6]
    """
    __tracebackhide__ = True
    x = _positions(system)
    speed = _checks.speed("speed", speed)
    return (x.max() - x) / speed


def whole_sample_shifts(delays: np.ndarray, dt: float) -> np.ndarray:
    """The ``delays`` [s] as whole numbers of samples of ``dt`` [s]; ``ValueError`` naming the first delay that is
    not a whole multiple of dt (to 1e-9 of dt) and how to choose a grid on which it is."""
    __tracebackhide__ = True
    dt = _checks.positive("dt", dt, "s")
    tau = _checks.array("delays", delays, minimum=0.0, unit="s")
    n = np.rint(tau / dt)
    off = np.abs(tau - n * dt) > 1e-9 * dt
    if np.any(off):
        j = int(np.argmax(off))
        raise ValueError(f"dt = {dt!r} s does not divide the wheelset delay {tau[j]:.9g} s (it is {tau[j] / dt:.6g} "
                         "samples): each wheelset's input is the leading one's shifted by whole samples. Valid: a dt "
                         "that divides every delay, e.g. railsusp_nb.core.systems.delays.delay_step(system, speed, dt)")
    return n.astype(int)


def delay_step(system: LinearModel, speed: float, max_dt: float) -> float:
    """The largest time step [s] at most ``max_dt`` on which every wheelset delay of ``system`` at ``speed`` [m/s]
    is a whole number of samples: dt = ds/V with ds the largest length that divides every wheelset spacing and is at
    most V·max_dt. Spacings are resolved to 1 µm (a spacing given to more digits than that raises ``ValueError``).

    >>> import railsusp_nb as rs
    >>> from railsusp_nb.core.systems.delays import delay_step
    >>> dt = delay_step(rs.coach(rs.MK3_COACH), 31.0, 1e-3)    # the spacings 2.6, 16, 18.6 m share 0.2 m
    >>> print(f"dt = {1e3 * dt:.4f} ms, ds = {dt * 31.0:.5f} m = 0.2 m / {0.2 / (dt * 31.0):.0f}")
    dt = 0.9217 ms, ds = 0.02857 m = 0.2 m / 7
    """
    __tracebackhide__ = True
    x = _positions(system)
    speed = _checks.speed("speed", speed)
    max_dt = _checks.positive("max_dt", max_dt, "s")
    micro = (x.max() - x) * 1e6
    spacing = np.rint(micro).astype(np.int64)
    if np.abs(micro - spacing).max() > 1e-3:
        raise ValueError(f"system's wheelset spacings {(x.max() - x).tolist()} m (from its positions: a coach's l "
                         "and a) are not whole micrometres, so no time step divides every delay exactly; valid: "
                         "positions in whole micrometres (or simulate on a grid of your own whose step divides every "
                         "delay)")
    unit = math.gcd(*spacing.tolist()) * 1e-6 or math.inf       # one wheelset (or all at one x): no constraint
    ds = unit / math.ceil(unit / (speed * max_dt)) if math.isfinite(unit) else speed * max_dt
    return ds / speed
