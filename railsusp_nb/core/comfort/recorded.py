"""EN 12299 comfort of sampled accelerations (a recording, or a simulation's output): the continuous comfort C_c, the
mean-comfort index N_MV by the standard method, and Sperling's W_z per axis
(:func:`railsusp_nb.sperling_index_sampled`, :mod:`railsusp_nb.core.comfort.sperling`), collected in a
:class:`ComfortReport`.

**Continuous comfort** C_c: the frequency-weighted acceleration (W_d longitudinally and laterally, W_b vertically;
:func:`railsusp_nb.comfort_series` of :func:`railsusp_nb.weight_signal`, exact and without lag) and its plain r.m.s.
over consecutive 5 s blocks, C_c = √(1/τ ∫ a_w² dt) with τ = 5 s — the rectangular mean of the definition, one value
per block; those values are the ones whose percentiles the mean comfort takes. Two open implementations differ, and
we do not follow them:

* comfpy (github.com/tobias-bettinger/comfpy, ``comfpy/en12299.py``) slides a 5 s window with an overlap of 0.1 s:
  its windows step by 4.9 s, so consecutive values share 0.1 s and a 5-minute zone yields 61 of them, not 60;
* pyridy (github.com/ifs-rwth-aachen/PyRidy, ``pyridy/processing/comfort.py``) takes
  ``scipy.signal.spectrogram(a_w, f_s, nperseg=5*f_s, noverlap=0, mode='psd')`` and integrates the PSD with the
  trapezoidal rule: scipy's defaults taper each block (a Tukey window, α = 0.25) and remove its mean, and the
  trapezoid halves the zero-frequency and Nyquist bins — a tapered mean square of the block's fluctuation rather
  than its r.m.s.

We keep the definition: the rectangular window is EN 12299's 5 s r.m.s. value; a taper weights the middle of each
block (its scale is compensated only on average, so single values differ), and removing the block mean of a signal
already high-passed at 0.4 Hz changes little but is not in the definition. Consecutive, non-overlapping blocks give
exactly 12 values per minute.

**Mean comfort, standard method**: N_MV = 6 √((a_XP95^Wd)² + (a_YP95^Wd)² + (a_ZP95^Wb)²), a_P95 the 95th percentile
of an axis' 5 s values [m/s²]. Percentile: numpy's default linear interpolation between order statistics (Hyndman &
Fan type 7: the value at rank 0.95·(n − 1) of the sorted values, counted from 0), as pyridy (``np.percentile(cc,
95)``); comfpy computes no N_MV. EN 12299's own text was not available to us, so the method is a parameter (any
``numpy.percentile`` method) and the result records it. With 60 values (5 minutes) the type-7 P95 lies 5 % of the
way from the 57th to the 58th smallest value; the nearest-rank definition (``method="inverted_cdf"``) gives the
57th. The percentiles are taken over the values given (a :class:`ComfortReport`: the whole record); to evaluate
separate measuring zones, pass each zone's series; ``count`` says how many values a percentile rests on.

**Vertical-only input** (the quarter-car model) yields the vertical part 6·a_ZP95 alone: :class:`MeanComfort` then
refuses ``n_mv`` (a ``ValueError`` that says which axes are missing) and offers ``partial``, the index over the axes
it has, labelled as such.

Accelerations in m/s² (EN 12299's unit; ``ComfortSeries.rms_pct_g`` gives %g), times in s, N_MV and W_z
dimensionless.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from .. import _checks
from ..threads import single_threaded
from .rates import evaluated_band, sample_rate
from .recording import AXES, Recording
from .sampled import ComfortSeries, check_blocks, comfort_series, samples_in
from .sperling import SPERLING_FACTOR, sperling_index_sampled

__all__ = ["EN12299_WEIGHTING", "WINDOW_S", "MeanComfort", "mean_comfort", "ComfortReport", "comfort_report"]

#: EN 12299's weighting per axis.
EN12299_WEIGHTING = MappingProxyType({"x": "Wd", "y": "Wd", "z": "Wb"})
#: EN 12299's block length of the continuous comfort [s].
WINDOW_S = 5.0


@dataclass(frozen=True)
class MeanComfort:
    """EN 12299's mean comfort by the standard method over the axes given. ``p95``, ``p50``: axis → percentile of
    its 5 s values [m/s²]; ``count``: the number of 5 s values per axis; ``method``: the ``numpy.percentile``
    method. ``n_mv`` exists only when all three axes are present; ``partial`` is the index over the axes present.
    Checked on construction: the same axes in both, every value finite and >= 0, count >= 1."""

    p95: Mapping[str, float]
    p50: Mapping[str, float]
    count: int
    method: str

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        for name in ("p95", "p50"):
            values = _checks.instance(name, getattr(self, name), Mapping, "a mapping of axes (x, y, z) to m/s^2")
            if not values or any(axis not in AXES for axis in values):
                raise ValueError(f"{name} holds the axes {list(values)}; valid: one or more of {AXES}")
            checked = {axis: _checks.non_negative(f"{name}[{axis!r}]", values[axis], "m/s^2")
                       for axis in AXES if axis in values}
            object.__setattr__(self, name, MappingProxyType(checked))
        if tuple(self.p50) != tuple(self.p95):
            raise ValueError(f"p50 holds the axes {tuple(self.p50)} and p95 {tuple(self.p95)}; valid: the same axes")
        object.__setattr__(self, "count", _checks.integer("count", self.count, minimum=1))
        _checks.instance("method", self.method, str, "a numpy.percentile method name, e.g. 'linear'")

    @property
    def axes(self) -> tuple[str, ...]:
        """The axes present, in the order x, y, z."""
        return tuple(self.p95)

    @property
    def complete(self) -> bool:
        """True when x, y and z are all present (N_MV is defined)."""
        return self.axes == AXES

    @property
    def partial(self) -> float:
        """6 √(Σ a_P95²) over the axes present [dimensionless]: N_MV when complete, else only part of it
        (e.g. the vertical part 6·a_ZP95 of a vertical model)."""
        return 6.0 * math.sqrt(sum(v * v for v in self.p95.values()))

    @property
    def n_mv(self) -> float:
        """N_MV [dimensionless]. Raises ``ValueError`` unless x, y and z are all present: an index over fewer axes
        is not N_MV (use ``partial``)."""
        if not self.complete:
            missing = [a for a in AXES if a not in self.p95]
            raise ValueError(f"N_MV needs the axes x, y and z; this result has only {self.axes} (missing "
                             f"{missing}). Its part over {self.axes} is partial = {self.partial:.4g}, "
                             "not an N_MV")
        return self.partial

    def label(self) -> str:
        """``"N_MV"`` or, for fewer axes, e.g. ``"N_MV, z part only"``."""
        return "N_MV" if self.complete else f"N_MV, {'+'.join(self.axes)} part only"


def _percentile_method(method: object) -> None:
    __tracebackhide__ = True
    if not isinstance(method, str):
        raise TypeError(f"method = {method!r:.80} is not a numpy.percentile method name, e.g. 'linear'")
    try:
        np.percentile([0.0, 1.0], 95, method=method)
    except ValueError as error:
        raise ValueError(f"method = {method!r} is not a numpy.percentile method ({error})") from None


@single_threaded
def mean_comfort(x: ComfortSeries | None = None, y: ComfortSeries | None = None, z: ComfortSeries | None = None,
                 method: str = "linear") -> MeanComfort:
    """EN 12299's mean comfort (standard method) from the continuous-comfort series of the axes recorded: ``x`` and
    ``y`` weighted by W_d, ``z`` by W_b, 5 s blocks (:func:`railsusp_nb.comfort_series`), all simultaneous (the same
    block times). ``method`` is the
    ``numpy.percentile`` method (default ``"linear"``, module docstring). Returns a :class:`MeanComfort`; its
    ``n_mv`` requires all three axes.

    Raises ``TypeError`` for a series that is not a ComfortSeries, ``ValueError`` if no axis is given, an axis has
    the wrong weighting or window, the series are not simultaneous (block end times within 1e-6 of a window), or for
    an unknown method. A :class:`railsusp_nb.ComfortSeries` holds finite values by construction."""
    __tracebackhide__ = True
    given = {axis: s for axis, s in zip(AXES, (x, y, z)) if s is not None}
    if not given:
        raise ValueError("give the continuous-comfort series of at least one axis (x, y, z)")
    for axis, series in given.items():
        _checks.instance(axis, series, ComfortSeries, "a ComfortSeries, e.g. from railsusp_nb.comfort_series")
    first, reference = next(iter(given.items()))
    for axis, series in given.items():
        if series.weighting != EN12299_WEIGHTING[axis]:
            raise ValueError(f"{axis} is weighted by {series.weighting!r}; EN 12299 weights axis {axis} by "
                             f"{EN12299_WEIGHTING[axis]!r}")
        if abs(series.window - WINDOW_S) > 1e-9:
            raise ValueError(f"{axis} has {series.window:g} s blocks; valid: the mean comfort takes 5 s r.m.s. "
                             "values")
        if series.t.shape != reference.t.shape or np.max(np.abs(series.t - reference.t)) > 1e-6 * WINDOW_S:
            raise ValueError(f"{first} and {axis} are not simultaneous: {first} has {_blocks(reference)}, {axis} has "
                             f"{_blocks(series)}; valid: the series of one record, the same blocks (the same "
                             "settle) on every axis")
    _percentile_method(method)
    p95 = {a: float(np.percentile(s.rms, 95, method=method)) for a, s in given.items()}
    p50 = {a: float(np.percentile(s.rms, 50, method=method)) for a, s in given.items()}
    return MeanComfort(p95=MappingProxyType(p95), p50=MappingProxyType(p50), count=int(reference.rms.size),
                       method=method)


def _blocks(series: ComfortSeries) -> str:
    """The blocks of ``series`` in words: how many, and the first and last end times."""
    n = series.t.size
    return (f"1 block ending at {series.t[0]:.6g} s" if n == 1
            else f"{n} blocks ending at {series.t[0]:.6g} s … {series.t[-1]:.6g} s")


@dataclass(frozen=True)
class ComfortReport:
    """EN 12299 comfort of one recording. ``series``: axis → continuous comfort C_c (a
    :class:`railsusp_nb.ComfortSeries` [m/s²]); ``mean``: the :class:`MeanComfort` over all blocks (P50, P95 per
    axis; ``mean.n_mv`` only for three axes); ``sperling``: axis → W_z (y and z, those recorded); ``band_hz``: the
    band the weightings were evaluated over at this rate (:func:`railsusp_nb.evaluated_band`); ``fs`` [Hz],
    ``settle`` [s], ``source``."""

    series: Mapping[str, ComfortSeries]
    mean: MeanComfort
    sperling: Mapping[str, float]
    band_hz: tuple[float, float]
    fs: float
    settle: float
    source: str

    @property
    def axes(self) -> tuple[str, ...]:
        """The axes reported, in the order x, y, z."""
        return tuple(self.series)

    def summary(self) -> str:
        """A few lines of text: the percentiles per axis, N_MV (or its partial value, labelled), W_z, the band."""
        lines = [f"{self.source}: fs = {self.fs:g} Hz, band evaluated {self.band_hz[0]:g}-{self.band_hz[1]:g} Hz, "
                 f"{self.mean.count} blocks of 5 s after {self.settle:g} s"]
        for axis in self.axes:
            wz = f", W_z = {self.sperling[axis]:.3f}" if axis in self.sperling else ""
            lines.append(f"  {axis} ({EN12299_WEIGHTING[axis]}): P50 = {self.mean.p50[axis]:.4f} m/s^2, "
                         f"P95 = {self.mean.p95[axis]:.4f} m/s^2{wz}")
        lines.append(f"  {self.mean.label()} = {self.mean.partial:.3f}")
        return "\n".join(lines)


@single_threaded
def comfort_report(recording: Recording, settle: float = 0.0, method: str = "linear") -> ComfortReport:
    """The :class:`ComfortReport` of ``recording`` (any of the axes x, y, z), the first ``settle`` seconds left to
    the filters' start-up (the slowest transient, W_b's and W_d's 0.4 Hz high pass, decays as e^{−1.78 t}), the
    percentiles by ``method`` (:func:`mean_comfort`). Raises ``TypeError`` for a recording that is not a
    :class:`railsusp_nb.Recording`, ``ValueError`` for a rate below 100 Hz, a rate at which 5 s is not a whole
    number of samples, or a record shorter than ``settle`` plus 5 s (naming ``recording`` or ``settle`` and the valid
    range)."""
    __tracebackhide__ = True
    _checks.instance("recording", recording, Recording, "a Recording, e.g. from railsusp_nb.read_recording")
    _percentile_method(method)
    t = recording.t
    rate = sample_rate(recording.fs)
    start = samples_in("settle", settle, rate, minimum=0)
    steps = round(WINDOW_S * rate)
    if steps < 1 or abs(steps - WINDOW_S * rate) > 1e-6 * WINDOW_S * rate:
        raise ValueError(f"recording has fs = {recording.fs:.6g} Hz, at which EN 12299's 5 s block is "
                         f"{WINDOW_S * rate:.6g} samples; valid: a rate at which 5 s is a whole number of samples "
                         "(resample the record, e.g. to 200 Hz)")
    n = t.size
    if steps > n:
        raise ValueError(f"recording holds {n} samples ({n / rate:.6g} s at fs = {rate:.6g} Hz), shorter than one "
                         f"window of EN 12299's {WINDOW_S:g} s; valid: a recording of at least {steps} samples "
                         f"({WINDOW_S:g} s) after settle")
    check_blocks(n, rate, steps, start, WINDOW_S, settle)
    series = {axis: comfort_series(recording.acc[axis], t, EN12299_WEIGHTING[axis], WINDOW_S, settle=settle)
              for axis in recording.axes}
    sperling = {axis: sperling_index_sampled(recording.acc[axis], t, axis, settle)
                for axis in recording.axes if axis in SPERLING_FACTOR}
    return ComfortReport(series=MappingProxyType(series), mean=mean_comfort(**series, method=method),
                         sperling=MappingProxyType(sperling), band_hz=evaluated_band(recording.fs),
                         fs=recording.fs, settle=float(settle), source=recording.source)
