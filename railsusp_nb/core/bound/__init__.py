"""How good it can get: the H2-optimal bound and its fronts, LQG with real sensors, margins, parameter errors and loop-
transfer recovery.

The room's public face: the rest of the package imports from here, never from its modules.
"""

from __future__ import annotations

from .optimal import (STATE_SIGNALS, StateFeedback, Bound, h2_bound, least_deflection, gradient_bound, gradient_settled,
                      h2_problem, Q_RANGE, deflection_range, check_deflection, bound_arguments, solve_bound,
                      checked_budgets)
from .fronts import (BoundFront, bound_front, SkyhookFront, skyhook_front, SKYHOOK_FAMILIES, skyhook_fronts, Headline,
                     headline, REFERENCE_SKYHOOK)
from .estimation import (SensorNoise, LQG, lqg_at_deflection, with_sensor_noise, noisy_rms, noisy_ride_quality,
                         simulate_with_noise, NoiseSweep, noise_sweep, MEASURES, RECOVERY_MAX)
from .robustness import Margins, loop_at_actuator, margins, ParameterCase, parameter_errors, RecoveryRow, recovery_sweep

__all__ = [
    "STATE_SIGNALS", "StateFeedback", "Bound", "h2_bound", "least_deflection", "gradient_bound", "gradient_settled",
    "h2_problem", "Q_RANGE", "deflection_range", "check_deflection", "bound_arguments", "solve_bound",
    "checked_budgets", "BoundFront", "bound_front", "SkyhookFront", "skyhook_front", "SKYHOOK_FAMILIES",
    "skyhook_fronts", "Headline", "headline", "REFERENCE_SKYHOOK", "SensorNoise", "LQG", "lqg_at_deflection",
    "with_sensor_noise", "noisy_rms", "noisy_ride_quality", "simulate_with_noise", "NoiseSweep", "noise_sweep",
    "MEASURES", "RECOVERY_MAX", "Margins", "loop_at_actuator", "margins", "ParameterCase", "parameter_errors",
    "RecoveryRow", "recovery_sweep",
]
