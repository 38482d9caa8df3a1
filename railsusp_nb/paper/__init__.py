"""The paper: its printed numbers (:mod:`.printed`), the hypotheses that try to explain the numbers our derived
model does not reproduce (:mod:`.hypotheses`), the experiments on its claims (:mod:`.experiments`) and the
ledger of every number and claim (:mod:`.ledger`). Built on the numeric core; nothing in the core imports it.
Notebook 06 reads it as ``from railsusp_nb import paper``."""

from .experiments import (GainOptimum, GradientResult, StepResult, budget_best_gain, gradient_test, optimum_gain,
                          step_test)
from .hypotheses import (Drift, MisSignedSkyhook, OpenLoopRide, PrintedSkyhook, lifted_equilibrium, open_loop,
                         open_loop_ride_quality, printed_eq1_drift, printed_eq1_model, speed_in_km_h)
from .ledger import LABELS, Claim, claims
from .printed import (PAPER_ACTIVE, PAPER_GAINS, PAPER_OPERATING_POINT, PAPER_PASSIVE, PAPER_ROUGHNESS_AS_PRINTED,
                      PAPER_TABLE4, OperatingPoint, PaperRow, TrendCheck, acc_defl_frequency_hz, table3_trend)

__all__ = [
    "Claim", "Drift", "GainOptimum", "GradientResult", "LABELS", "MisSignedSkyhook", "OpenLoopRide",
    "OperatingPoint", "PAPER_ACTIVE", "PAPER_GAINS", "PAPER_OPERATING_POINT", "PAPER_PASSIVE",
    "PAPER_ROUGHNESS_AS_PRINTED", "PAPER_TABLE4", "PaperRow", "PrintedSkyhook", "StepResult", "TrendCheck",
    "acc_defl_frequency_hz", "budget_best_gain", "claims", "gradient_test", "lifted_equilibrium", "open_loop", "open_loop_ride_quality",
    "optimum_gain", "printed_eq1_drift", "printed_eq1_model", "speed_in_km_h", "step_test", "table3_trend",
]
