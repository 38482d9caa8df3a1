"""The comfort weightings discretised for sampled signals, against the analog filters: their frequency responses, the
gain error tabulated over frequency at the common sample rates, and the phase error as a delay in samples.

The discretisations compared (:data:`COMPARED`) are the holds of :mod:`railsusp_nb.core.systems.hold` (the analog filter
solved exactly for a stated signal between the samples: zero-order hold, first-order hold, cubic and quintic
splines) and the bilinear (Tustin) map, an exact frequency map H_d(e^{jθ}) = W(j·2fs·tan(θ/2)). Why the quintic
spline is the one :func:`railsusp_nb.weight_signal` uses is in :mod:`railsusp_nb.core.comfort.sampled`; this module
gives the numbers behind it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from .. import _checks
from ..systems import HOLDS, frequency_response
from ..threads import single_threaded
from .rates import checked_rate, evaluated_band
from .sampled import CHOSEN_HOLD, held_weighting
from .weightings import weighting_block, weighting_name

__all__ = ["COMPARED", "THIRD_OCTAVES_HZ", "discrete_response", "gain_error", "GainErrorTable", "gain_error_table"]

#: Every discretisation :func:`discrete_response` knows: the holds and the bilinear (Tustin) map.
COMPARED = (*HOLDS, "bilinear")
#: The nominal one-third-octave centre frequencies 0.5 … 80 Hz [Hz] (those of ISO 2631-1's tables).
THIRD_OCTAVES_HZ = (0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0,
                    25.0, 31.5, 40.0, 50.0, 63.0, 80.0)


def _analog(weighting: str, f: np.ndarray) -> np.ndarray:
    return frequency_response(weighting_block(weighting, "a"), f"a_{weighting}", "a", f)


def discrete_response(weighting: str, f_hz: object, fs: float, method: str = CHOSEN_HOLD) -> np.ndarray:
    """The frequency response (complex, dimensionless) of ``weighting`` discretised by ``method`` (a name of
    :data:`COMPARED`) at the sample rate ``fs`` [Hz] (>= 100 Hz), at ``f_hz`` [Hz] (a 1-D array, 0 < f <= fs/2).
    Exact, no simulation: for a hold :meth:`railsusp_nb.core.systems.hold.HeldFilter.response`, for the bilinear map
    W(j·2fs·tan(πf/fs)). Compare with the analog filter, :func:`railsusp_nb.weighting_gain`."""
    __tracebackhide__ = True
    name = weighting_name(weighting)
    fs = checked_rate(fs)
    f = _checks.array("f_hz", f_hz, minimum=0.0, strict=True, unit="Hz")
    if np.any(f > fs / 2):
        raise ValueError(f"f_hz holds {float(f[f > fs / 2][0])!r}, above fs/2; valid range: 0 < f_hz <= fs/2 = "
                         f"{fs / 2:g} Hz")
    if _checks.choice("method", method, COMPARED, "discretisation") == "bilinear":
        return _analog(name, fs / math.pi * np.tan(np.pi * f / fs))
    return held_weighting(name, 1.0 / fs, method).response(f)


def gain_error(weighting: str, f_hz: object, fs: float, method: str = CHOSEN_HOLD) -> np.ndarray:
    """The relative gain error |H_d| / |W| − 1 of ``weighting`` discretised by ``method`` at the sample rate ``fs``
    [Hz] against the analog filter W, at ``f_hz`` [Hz] (0 < f <= fs/2): e.g. −0.0876 for the bilinear map of W_b at
    32 Hz sampled at 200 Hz. Arguments as :func:`discrete_response`."""
    __tracebackhide__ = True
    response = discrete_response(weighting, f_hz, fs, method)
    return np.abs(response) / np.abs(_analog(weighting_name(weighting), np.asarray(f_hz, dtype=float).reshape(-1))) - 1.0


@dataclass(frozen=True)
class GainErrorTable:
    """The gain error of one discretisation against the analog filter, tabulated over frequency at several rates.
    ``f_hz``: the frequencies [Hz]; ``rates``: the sample rates [Hz]; ``error``: rate → the relative gain error
    |H_d|/|W| − 1 at the frequencies of ``f_hz`` below that rate's fs/2 (a prefix of ``f_hz``); ``delay``: rate →
    the phase error as a delay in samples, −arg(H_d/W)/(2πf/fs), at the same frequencies (positive: a lag);
    ``band_top``: rate → the top of :func:`railsusp_nb.evaluated_band` [Hz]."""

    weighting: str
    method: str
    f_hz: np.ndarray
    rates: tuple[float, ...]
    error: Mapping[float, np.ndarray]
    delay: Mapping[float, np.ndarray]
    band_top: Mapping[float, float]

    def worst_in_band(self, fs: float) -> float:
        """The largest |gain error| at the table's frequencies inside the band evaluated at the rate ``fs`` (one of
        ``rates``)."""
        __tracebackhide__ = True
        if fs not in self.error:
            raise ValueError(f"fs = {fs!r} is not a rate of this table; valid: {self.rates}")
        inside = self.f_hz[: self.error[fs].size] <= self.band_top[fs]
        return float(np.max(np.abs(self.error[fs][inside])))


@single_threaded
def gain_error_table(weighting: str = "Wb", rates: object = (100.0, 200.0, 500.0, 1000.0), method: str = CHOSEN_HOLD,
                     f_hz: object = THIRD_OCTAVES_HZ) -> GainErrorTable:
    """The :class:`GainErrorTable` of ``weighting`` discretised by ``method`` (a name of :data:`COMPARED`) at the
    sample ``rates`` [Hz] (each >= 100 Hz), at the increasing frequencies ``f_hz`` [Hz] (default the one-third-octave
    centres 0.5 … 80 Hz); each rate's entries stop below its fs/2."""
    __tracebackhide__ = True
    name = weighting_name(weighting)
    _checks.choice("method", method, COMPARED, "discretisation")
    f = _checks.array("f_hz", f_hz, minimum=0.0, strict=True, unit="Hz")
    if np.any(np.diff(f) <= 0):
        raise ValueError(f"f_hz must increase; got {f.tolist()!r:.80}")
    fs_all = tuple(checked_rate(fs, f"rates[{k}]")
                   for k, fs in enumerate(_checks.sequence("rates", rates, "a sequence of sample rates >= 100 Hz")))
    if not fs_all:
        raise ValueError("rates is empty; valid: one or more sample rates >= 100 Hz")
    error, delay, top = {}, {}, {}
    for fs in fs_all:
        below = f[f < fs / 2]
        ratio = discrete_response(name, below, fs, method) / _analog(name, below)
        error[fs], delay[fs] = np.abs(ratio) - 1.0, -np.angle(ratio) / (2 * np.pi * below / fs)
        top[fs] = evaluated_band(fs)[1]
        error[fs].setflags(write=False)
        delay[fs].setflags(write=False)
    f.setflags(write=False)
    return GainErrorTable(weighting=name, method=method, f_hz=f, rates=fs_all, error=MappingProxyType(error),
                          delay=MappingProxyType(delay), band_top=MappingProxyType(top))
