"""The geometric filters of a coach: how much of a track wave reaches the body's bounce and pitch through its
rigid bogies and body, before any suspension.

A rigid bogie of wheelbase 2a averages its two wheelsets' rails, and a rigid body on two bogies at ±l averages
(bounce) or differences (pitch) its bogies'; for a track wave of frequency f at speed V, ω = 2πf, the body's bounce
is fed through |cos(ωa/V) cos(ωl/V)| and its pitch, as the difference of the bogie ends over 2l, through
|cos(ωa/V) sin(ωl/V)| (per unit of l·θ). Each vanishes where a whole number of wavelengths fits the span: the bounce
at f = (2k + 1)V/(4l) and (2k + 1)V/(4a), the pitch at f = kV/(2l) — frequencies that move with the speed.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _checks
from .coach_params import CoachParams

__all__ = ["geometric_filters"]


def geometric_filters(params: CoachParams, f_hz: object, speed: float) -> tuple[np.ndarray, np.ndarray]:
    """The geometric filters of the coach ``params`` at ``speed`` [m/s] and frequencies ``f_hz`` [Hz] (>= 0):
    ``(bounce, pitch)`` = (|cos(ωa/V) cos(ωl/V)|, |cos(ωa/V) sin(ωl/V)|), ω = 2πf (module docstring) — how much of a
    track wave reaches the body's bounce and pitch through the rigid bogies and body, before any suspension."""
    __tracebackhide__ = True
    _checks.instance("params", params, CoachParams, "a CoachParams, e.g. railsusp_nb.MK3_COACH")
    f = _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, unit="Hz")
    speed = _checks.speed("speed", speed)
    w = 2 * math.pi * f.reshape(np.shape(f_hz)) / speed
    bogie = np.abs(np.cos(w * params.a))
    return bogie * np.abs(np.cos(w * params.l)), bogie * np.abs(np.sin(w * params.l))
