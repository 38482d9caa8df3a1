"""How good it can get: the H2-optimal bound and its fronts, LQG with real sensors, margins, parameter errors and loop-
transfer recovery.

The room's public face: the rest of the package imports from here, never from its modules.
"""

from __future__ import annotations

from .estimation import (LQG, MEASURES, RECOVERY_MAX, NoiseSweep, SensorNoise, lqg_at_deflection, noise_sweep,
                         noisy_ride_quality, noisy_rms, simulate_with_noise, with_sensor_noise)
from .fronts import (REFERENCE_SKYHOOK, SKYHOOK_FAMILIES, BoundFront, Headline, SkyhookFront, bound_front, headline,
                     skyhook_front, skyhook_fronts)
from .optimal import (Q_RANGE, STATE_SIGNALS, Bound, StateFeedback, bound_arguments, check_deflection, checked_budgets,
                      deflection_range, gradient_bound, gradient_settled, h2_bound, h2_problem, least_deflection,
                      solve_bound, track_problem)
from .preview import (PREVIEW_MULTIPLIERS, PREVIEW_SIGNALS, TAP_SPACING, CoachBound, PreviewFeedback, coach_bound,
                      preview_design, sampled_preview_cost)
from .robustness import (Crossover, Margins, ParameterErrors, RecoverySweep, crossovers, loop_at_actuator,
                         loop_response, margins, parameter_errors, recovery_sweep)
from .worth import MODAL_PITCH_RATIOS, PreviewWorth, floor_rms, preview_worth

__all__ = [
    "STATE_SIGNALS", "StateFeedback", "Bound", "h2_bound", "least_deflection", "gradient_bound", "gradient_settled",
    "track_problem", "h2_problem", "Q_RANGE", "deflection_range", "check_deflection", "bound_arguments",
    "solve_bound", "checked_budgets", "BoundFront", "bound_front", "SkyhookFront", "skyhook_front",
    "SKYHOOK_FAMILIES", "skyhook_fronts", "Headline", "headline", "REFERENCE_SKYHOOK", "SensorNoise", "LQG",
    "lqg_at_deflection", "with_sensor_noise", "noisy_rms", "noisy_ride_quality", "simulate_with_noise", "NoiseSweep",
    "noise_sweep", "MEASURES", "RECOVERY_MAX", "Margins", "loop_at_actuator", "margins", "Crossover", "loop_response",
    "crossovers", "ParameterErrors", "parameter_errors", "RecoverySweep", "recovery_sweep", "PREVIEW_SIGNALS",
    "PREVIEW_MULTIPLIERS", "TAP_SPACING", "PreviewFeedback", "CoachBound", "coach_bound", "preview_design",
    "sampled_preview_cost", "MODAL_PITCH_RATIOS", "PreviewWorth", "floor_rms", "preview_worth",
]
