"""The response to the random track: exact stationary r.m.s. by covariance analysis in track-relative coordinates, with
a coach's wheelbase delays in closed form; output spectra; the delayed spectrum by quadrature; the Padé lesson; the
cross-checks by quadrature and by simulation.

The room's public face: the rest of the package imports from here, never from its modules.
"""

from __future__ import annotations

from .stationary import (NotStableError, TrackRelative, track_relative, delayed_relative, stationary_rms, stable,
                         STABILITY_MARGIN, balanced_schur, lyapunov_variances, checked_variances)
from .delayed import DelayedForm, delayed_form, refusals, impulse_terms
from .delayed_spectrum import Spectrum, spectrum, exact_factors, transfer, spectral_variances
from .psd import output_psd
from .pade import pade_coefficients, pade_factors, pade_realisation, pade_variances, PadeOrder, PadeLesson, pade_lesson
from .crosscheck import rms_from_psd, SimulatedRms, rms_from_simulation

__all__ = [
    "NotStableError", "TrackRelative", "track_relative", "delayed_relative", "stationary_rms", "stable",
    "STABILITY_MARGIN", "balanced_schur", "lyapunov_variances", "checked_variances", "DelayedForm", "delayed_form",
    "refusals", "impulse_terms", "Spectrum", "spectrum", "exact_factors", "transfer", "spectral_variances",
    "output_psd", "pade_coefficients", "pade_factors", "pade_realisation", "pade_variances", "PadeOrder",
    "PadeLesson", "pade_lesson", "rms_from_psd", "SimulatedRms", "rms_from_simulation",
]
