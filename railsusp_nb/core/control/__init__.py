"""Controllers and closing the loop: skyhook damping (ideal, practical, with an actuator lag; local at each end of a
coach), the modal skyhook of a coach, a practical wheelbase-preview law (the local skyhook plus a feed-forward at the
rear from the front bogie's axleboxes), and the linear-quadratic regulator with a cross term.

The room's public face: the rest of the package imports from here, never from its modules.
"""

from __future__ import annotations

from .lq import Evaluation, InactiveConstraint, LQProblem, Signal, evaluate, kalman_gain, lqr_gain, solve_multipliers
from .modal import ModalSkyhook
from .preview_skyhook import DELAY_ERRORS, PreviewSkyhook
from .skyhook import (Controller, Skyhook, actuator_stations, close_loop, first_order_lag, mirrored_stations,
                      skyhook_law, station_law, unstable_loop)

__all__ = [
    "Controller", "Skyhook", "close_loop", "unstable_loop", "first_order_lag", "actuator_stations", "station_law",
    "mirrored_stations", "skyhook_law", "ModalSkyhook", "PreviewSkyhook", "DELAY_ERRORS", "Signal", "LQProblem",
    "Evaluation", "InactiveConstraint", "lqr_gain", "evaluate", "solve_multipliers", "kalman_gain",
]
