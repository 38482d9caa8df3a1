"""The response to the random track: exact stationary r.m.s. by covariance analysis in track-relative coordinates, with
a coach's wheelbase delays in closed form; output spectra; the delayed spectrum by quadrature; the Padé lesson; the
cross-checks by quadrature and by simulation.

The room's public face: the rest of the package imports from here, never from its modules.
"""

from __future__ import annotations

from .crosscheck import SimulatedRms, rms_from_psd, rms_from_simulation
from .delayed import DelayedForm, delayed_form, delayed_relative, delayed_rms, impulse_terms, refusals
from .delayed_spectrum import Spectrum, exact_factors, spectral_variances, spectrum, transfer
from .pade import PadeLesson, PadeOrder, pade_coefficients, pade_factors, pade_lesson, pade_realisation, pade_variances
from .psd import output_psd, track_response
from .stationary import TrackRelative, stationary_rms, track_relative

__all__ = [
    "TrackRelative", "track_relative", "stationary_rms", "DelayedForm", "delayed_form", "delayed_relative",
    "refusals", "impulse_terms", "delayed_rms", "Spectrum", "spectrum", "exact_factors", "transfer",
    "spectral_variances", "track_response", "output_psd", "pade_coefficients", "pade_factors", "pade_realisation",
    "pade_variances", "PadeOrder", "PadeLesson", "pade_lesson", "rms_from_psd", "SimulatedRms", "rms_from_simulation",
]
