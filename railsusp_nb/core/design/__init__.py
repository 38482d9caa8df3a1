"""Designing the skyhook: the ride quality of a design point (quarter car and coach), the gradient transition, maps
over gain and cut-off, the trade-off and the best gain by an explicit criterion (for a coach: by its worst end, over
the modal skyhook's two gains; for the preview law, its gain within a deflection budget), the stability limit.

The room's public face: the rest of the package imports from here, never from its modules.
"""

from __future__ import annotations

from .coach_preview import PreviewGain, preview_gain
from .coach_ride import POSITIONS, CoachRideQuality, coach_ride_quality, gradient_entry
from .coach_tradeoff import ModalGainSearch, WorstEnd, modal_gain_search, worst_end
from .maps import SweepResult, stable_points, sweep, sweep_points
from .ride import RIDE_OUTPUTS, RideQuality, SkyhookDesign, gradient_peak, ride_quality, skyhook_design
from .stability import stability_limit
from .tradeoff import DesignPoint, best_gain, design_point, join_cutoffs, least_cost, pareto_front

__all__ = [
    "RideQuality", "ride_quality", "gradient_peak", "SkyhookDesign", "skyhook_design", "RIDE_OUTPUTS",
    "CoachRideQuality", "coach_ride_quality", "gradient_entry", "POSITIONS", "SweepResult", "sweep", "sweep_points",
    "stable_points", "DesignPoint", "pareto_front", "design_point", "best_gain", "least_cost", "join_cutoffs",
    "WorstEnd", "worst_end", "ModalGainSearch", "modal_gain_search", "PreviewGain", "preview_gain", "stability_limit",
]
