"""Ride comfort: the EN 12299 and ISO 2631 weightings and Sperling's, exact on a model and on sampled signals at any
common rate, the gain-error table, recordings (CSV) and the continuous comfort of a recorded ride.

The room's public face: the rest of the package imports from here, never from its modules.
"""

from __future__ import annotations

from .rates import BAND_HIGH_HZ, BAND_LOW_HZ, F_TOP_RATIO, MIN_RATE_HZ, checked_rate, evaluated_band, sample_rate
from .recorded import EN12299_WEIGHTING, WINDOW_S, ComfortReport, MeanComfort, comfort_report, mean_comfort
from .recording import AXES, EXAMPLE_RIDE, UNITS, Recording, read_recording, recording_from_response, write_recording
from .sampled import CHOSEN_HOLD, ComfortSeries, check_blocks, comfort_series, held_weighting, samples_in, weight_signal
from .sperling import (SPERLING_FACTOR, sperling_index, sperling_index_from_psd, sperling_index_sampled,
                       wz_from_weighted_rms)
from .weighting_error import COMPARED, THIRD_OCTAVES_HZ, GainErrorTable, discrete_response, gain_error, gain_error_table
from .weightings import (ISO_2631_1_TABLE_3, ISO_8041_AT_100_RAD_S, WEIGHTINGS, Weighting, acceleration_output,
                         sperling_gain, weighted_rms, weighted_system, weighting_block, weighting_filter,
                         weighting_gain, weighting_name)

__all__ = [
    "MIN_RATE_HZ", "F_TOP_RATIO", "BAND_LOW_HZ", "BAND_HIGH_HZ", "evaluated_band", "sample_rate", "checked_rate",
    "Weighting", "WEIGHTINGS", "ISO_2631_1_TABLE_3", "ISO_8041_AT_100_RAD_S", "weighting_name", "weighting_gain",
    "sperling_gain", "weighting_block", "weighting_filter", "acceleration_output", "weighted_system", "weighted_rms",
    "CHOSEN_HOLD", "held_weighting", "weight_signal", "samples_in", "check_blocks", "ComfortSeries", "comfort_series",
    "SPERLING_FACTOR", "wz_from_weighted_rms", "sperling_index", "sperling_index_from_psd", "sperling_index_sampled",
    "COMPARED", "THIRD_OCTAVES_HZ", "discrete_response", "gain_error", "GainErrorTable", "gain_error_table", "AXES",
    "UNITS", "EXAMPLE_RIDE", "Recording", "read_recording", "write_recording", "recording_from_response",
    "EN12299_WEIGHTING", "WINDOW_S", "MeanComfort", "mean_comfort", "ComfortReport", "comfort_report",
]
