"""Ride comfort: the EN 12299 and ISO 2631 weightings and Sperling's, exact on a model and on sampled signals at any
common rate, the gain-error table, recordings (CSV) and the continuous comfort of a recorded ride.

The room's public face: the rest of the package imports from here, never from its modules.
"""

from __future__ import annotations

from .rates import BAND_HIGH_HZ, BAND_LOW_HZ, F_TOP_RATIO, MIN_RATE_HZ, checked_rate, evaluated_band, sample_rate
from .recorded import (EN12299_WEIGHTING, SPERLING_FACTOR, WINDOW_S, ComfortReport, MeanComfort, comfort_report,
                       mean_comfort, sperling_index_sampled)
from .recording import AXES, EXAMPLE_RIDE, UNITS, Recording, read_recording, recording_from_response, write_recording
from .weighting import (CHOSEN_HOLD, ISO_2631_1_TABLE_3, ISO_8041_AT_100_RAD_S, WEIGHTINGS, ComfortSeries, Weighting,
                        acceleration_output, check_blocks, comfort_series, held_weighting, samples_in, sperling_gain,
                        sperling_index, sperling_index_from_psd, weight_signal, weighted_rms, weighted_system,
                        weighting_block, weighting_filter, weighting_gain, weighting_name, wz_from_weighted_rms)
from .weighting_error import COMPARED, THIRD_OCTAVES_HZ, GainErrorTable, discrete_response, gain_error, gain_error_table

__all__ = [
    "MIN_RATE_HZ", "F_TOP_RATIO", "BAND_LOW_HZ", "BAND_HIGH_HZ", "evaluated_band", "sample_rate", "checked_rate",
    "Weighting", "WEIGHTINGS", "ISO_2631_1_TABLE_3", "ISO_8041_AT_100_RAD_S", "weighting_gain", "weighting_filter",
    "weighted_system", "weighted_rms", "sperling_gain", "sperling_index", "sperling_index_from_psd", "CHOSEN_HOLD",
    "weight_signal", "ComfortSeries", "comfort_series", "acceleration_output", "check_blocks", "weighting_name",
    "samples_in", "wz_from_weighted_rms", "weighting_block", "held_weighting", "COMPARED", "THIRD_OCTAVES_HZ",
    "discrete_response", "gain_error", "GainErrorTable", "gain_error_table", "AXES", "UNITS", "EXAMPLE_RIDE",
    "Recording", "read_recording", "write_recording", "recording_from_response", "EN12299_WEIGHTING",
    "SPERLING_FACTOR", "WINDOW_S", "MeanComfort", "mean_comfort", "sperling_index_sampled", "ComfortReport",
    "comfort_report",
]
