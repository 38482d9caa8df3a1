"""Linear systems, whatever they model: the one system type with its state roles and mirror, the one way systems are
joined, their modes and frequency responses, exact time responses (the discrete recursion in blocks, held inputs),
the delays between wheelsets.

The room's public face: the rest of the package imports from here, never from its modules.
"""

from __future__ import annotations

from .model import ROLES, LinearModel, pair_owner
from .joining import interconnect, series, feedback, rename, with_outputs
from .lyapunov import (NotStableError, STABILITY_MARGIN, LIFT_TOLERANCE, stable, Schur, schur, stable_schur,
                       refuse_unstable, schur_quadratic, lyapunov_variances, checked_variances, covariance,
                       observability_gramian, lifts_rigidly)
from .delays import wheelset_delays, whole_sample_shifts, delay_step
from .eigenmodes import Mode, modes
from .frequency import frequency_response, track_response
from .blocked import run
from .hold import PolynomialHold, HOLDS, HeldFilter, held_filter
from .response import Response, simulate, discretise, max_time_step, uniform_step, zoh_filter

__all__ = [
    "ROLES", "LinearModel", "pair_owner", "interconnect", "series", "feedback", "rename", "with_outputs",
    "NotStableError", "STABILITY_MARGIN", "LIFT_TOLERANCE", "stable", "Schur", "schur", "stable_schur",
    "refuse_unstable", "schur_quadratic", "lyapunov_variances", "checked_variances", "covariance",
    "observability_gramian", "lifts_rigidly", "wheelset_delays", "whole_sample_shifts", "delay_step", "Mode", "modes",
    "frequency_response", "track_response", "run", "PolynomialHold", "HOLDS", "HeldFilter", "held_filter", "Response",
    "simulate", "discretise", "max_time_step", "uniform_step", "zoh_filter",
]
