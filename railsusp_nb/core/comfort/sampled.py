"""Comfort weightings applied to sampled signals (a recording, or a simulation's output), and EN 12299's continuous
comfort: the weighted signal sample for sample and without lag, the consecutive 5 s r.m.s. values of it
(:class:`ComfortSeries`), and the checks that a duration is a whole number of samples and that a record holds a block.

**The weighting of samples.** :func:`weight_signal` applies a weighting to the samples, and :func:`comfort_series`
takes EN 12299's 5 s r.m.s. values of the result. A sample is a *point* of a signal band-limited below fs/2, so the
weighting joins the samples by the interpolating quintic spline and solves the analog filter exactly under it
(:mod:`railsusp_nb.core.systems.hold`). Compared against the analog filter at 100, 200, 500 and 1000 Hz
(:func:`railsusp_nb.gain_error_table`; the tests pin what follows):

* the bilinear (Tustin) map warps the frequency axis: at 200 Hz, 32 Hz is evaluated at (fs/π)·tan(π·32/200) =
  35.0 Hz, a W_b gain error of −8.8 %; pre-warping makes it exact at one frequency only and moves every other;
* the zero-order hold (each sample held as a step, as :func:`railsusp_nb.simulate` holds its input) lags by half a
  sample at every rate and loses 2.4 % at 16 Hz at 100 Hz;
* the first-order hold removes the lag but doubles the gain error (its kernel's spectrum is sinc², the step's sinc):
  −8.8 % at 16 Hz at 100 Hz;
* a symmetric spline has no lag and converges to the ideal band-limited interpolation as its degree grows: the
  quintic spline is within 0.2 % of the analog gain up to 0.25·fs and within 1 % up to 0.3·fs for every weighting
  here, at any rate, with a phase error below 1e-3 samples. Degree 5 is the highest of
  ``scipy.ndimage.spline_filter1d``, and it already meets 1 % to 0.3·fs.

Rates from 100 Hz up are accepted, and the band evaluated within 1 % is 0.4 Hz … min(80 Hz, 0.3·fs)
(:mod:`railsusp_nb.core.comfort.rates` states the rule and why).

The weightings themselves (the analog filters, and Sperling's B) are in :mod:`railsusp_nb.core.comfort.weightings`.
Accelerations in m/s², times in s.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..systems import HOLDS, HeldFilter, Response, held_filter
from ..threads import single_threaded
from ..units import display_property
from .rates import sample_rate
from .weightings import acceleration_output, weighting_block, weighting_name

__all__ = ["CHOSEN_HOLD", "held_weighting", "weight_signal", "samples_in", "check_blocks", "ComfortSeries",
           "comfort_series"]


#: The hold :func:`weight_signal` uses unless told otherwise (module docstring).
CHOSEN_HOLD = "quintic spline"


@functools.lru_cache(maxsize=64)
def held_weighting(name: str, dt: float, hold: str) -> HeldFilter:
    """The weighting ``name`` (a name :func:`railsusp_nb.core.comfort.weighting_name` accepts; not checked here)
    discretised for samples ``dt`` [s] apart under ``hold`` (a name of :data:`railsusp_nb.core.systems.hold.HOLDS`),
    built once per (name, dt, hold)."""
    block = weighting_block(name, "a")
    return held_filter(block.A, block.B, block.C, block.D, dt, hold)


@single_threaded
def weight_signal(acc: object, t: object = None, weighting: str = "Wb", *, fs: float | None = None,
                  hold: str = CHOSEN_HOLD) -> np.ndarray:
    """The sampled acceleration ``acc`` [m/s²] (a 1-D array of finite samples, at least 8) weighted by ``weighting``
    (a name of :data:`railsusp_nb.WEIGHTINGS` or ``"sperling"``), sample for sample and without lag: the analog
    filter driven exactly by the interpolating quintic spline through the samples (module docstring). Give the
    uniform time grid ``t`` [s] of the samples or their rate ``fs`` [Hz], not both; fs >= 100 Hz
    (:mod:`railsusp_nb.core.comfort.rates`).
    The filter starts in the steady state of the first sample, so an offset (gravity on a vertical sensor) causes no
    start-up transient; the start of the signal itself still excites the filter (the 0.4 Hz high pass decays as
    e^{−1.78 t}: below 1e-4 after 5 s). ``hold`` selects another discretisation of
    :data:`railsusp_nb.core.systems.hold.HOLDS`, for comparison. Returns the weighted acceleration [m/s²] at the same
    instants.

    Raises ``TypeError``/``ValueError`` for a bad rate or grid, a non-finite or too short signal, or an unknown
    weighting or hold."""
    __tracebackhide__ = True
    name = weighting_name(weighting)
    rate = sample_rate(fs, t)
    a = _checks.array("acc", acc, unit="m/s^2")
    if t is not None and a.shape != np.shape(t):
        raise ValueError(f"acc must have the shape of t {np.shape(t)}; got shape {a.shape}")
    if a.size < 8:
        raise ValueError(f"acc has {a.size} samples; valid: at least 8 (the spline reaches 3 samples either side)")
    return held_weighting(name, 1.0 / rate, _checks.choice("hold", hold, tuple(HOLDS), "hold")).filter(a)


def samples_in(name: str, seconds: object, fs: float, minimum: int) -> int:
    """``seconds`` [s] as a whole number (>= ``minimum``) of samples at ``fs`` [Hz]; ``ValueError`` otherwise."""
    __tracebackhide__ = True
    x = _checks.non_negative(name, seconds, "s")
    n = round(x * fs)
    if n < minimum or abs(n - x * fs) > 1e-6 * max(1.0, x * fs):
        raise ValueError(f"{name} = {seconds!r} s is not a whole number (>= {minimum}) of samples at fs = "
                         f"{fs:.6g} Hz; valid: a multiple of {1 / fs:.6g} s")
    return n


def check_blocks(n: int, fs: float, steps: int, start: int, window: object, settle: object) -> None:
    """``ValueError`` unless ``n`` samples at ``fs`` [Hz] hold one block of ``steps`` samples (``window`` [s]) after
    ``start`` samples (``settle`` [s]), naming the parameter to change and its valid range for this record."""
    __tracebackhide__ = True
    if steps <= n - start:
        return
    record = f"the record holds {n} samples ({n / fs:.6g} s at fs = {fs:.6g} Hz)"
    room = n - start
    if start == 0 or steps > n:
        limit = f"{room / fs:.6g} s" if room >= 1 else f"{n / fs:.6g} s with settle = 0 (this settle leaves no sample)"
        raise ValueError(f"window = {window!r} s is too long: {record}, {max(0, room)} of them after settle = "
                         f"{settle!r} s, shorter than one window of {steps} samples; valid range: {1 / fs:.6g} s to "
                         f"{limit} (a whole number of samples)")
    raise ValueError(f"settle = {settle!r} s leaves {max(0, n - start)} samples, shorter than one window of "
                     f"{window!r} s ({steps} samples): {record}; valid range: 0 to {(n - steps) / fs:.6g} s")


@dataclass(frozen=True)
class ComfortSeries:
    """Consecutive ``window``-second r.m.s. values ``rms`` [m/s²] of an acceleration weighted by ``weighting``,
    each at the end time ``t`` [s] of its window: EN 12299's continuous comfort C_C(t), the 5 s running r.m.s. of the
    weighted acceleration, sampled once per window — the 5 s values from which the mean-comfort indices take their
    percentiles. Checked on construction: ``t`` increasing and finite, ``rms`` finite and >= 0, one value per time,
    at least one; ``weighting`` a name of :data:`railsusp_nb.WEIGHTINGS` or ``"sperling"``; ``window`` > 0. The
    arrays are copied and read-only."""

    t: np.ndarray
    rms: np.ndarray
    weighting: str
    window: float

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        t = _checks.array("t", self.t, unit="s").copy()
        rms = _checks.array("rms", self.rms, minimum=0.0, unit="m/s^2").copy()
        if rms.shape != t.shape:
            raise ValueError(f"rms holds {rms.size} values and t {t.size} times; valid: one r.m.s. value per block "
                             "end time")
        if np.any(np.diff(t) <= 0.0):
            k = int(np.flatnonzero(np.diff(t) <= 0.0)[0])
            raise ValueError(f"t[{k + 1}] = {float(t[k + 1])!r} s does not follow t[{k}] = {float(t[k])!r} s; valid: "
                             "increasing block end times")
        weighting_name(self.weighting)
        object.__setattr__(self, "window", _checks.positive("window", self.window, "s"))
        for a in (t, rms):
            a.setflags(write=False)
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "rms", rms)

    rms_pct_g = display_property("rms", "%g")


@single_threaded
def comfort_series(acc: Response | object, t: object = None, weighting: str = "Wb", window: float = 5.0,
                   output: str = "zdd_v", *, settle: float = 0.0, fs: float | None = None) -> ComfortSeries:
    """The continuous-comfort series of a sampled acceleration: weighted by ``weighting`` over the whole record
    (:func:`weight_signal`; EN 12299 uses W_b vertically, W_d longitudinally and laterally), then the plain r.m.s. over
    consecutive blocks of ``window`` seconds (EN 12299: 5 s) from ``settle`` seconds after the first sample (the
    filter runs through the settling time, which holds its start-up transient). ``acc`` is an array on the grid
    ``t`` [s] (or at the rate ``fs`` [Hz], its blocks then timed from 0) or a :class:`railsusp_nb.Response` (its ``t``
    and ``output``, default the body acceleration). A trailing part shorter than a block is dropped.

    Raises ``TypeError``/``ValueError`` for a bad signal, grid or rate, a Response's output that is not a linear
    acceleration (``zdd_<point>``), a window or settle that is not a whole number of samples, or a window longer
    than the record after settle (each message gives the valid range for this record)."""
    __tracebackhide__ = True
    if isinstance(acc, Response):
        if t is not None or fs is not None:
            raise ValueError("give either a Response or an acceleration array with its t or fs, not both")
        _checks.instance("output", output, str, "the name of an acceleration output of the response, e.g. 'zdd_v'")
        samples = acc[output]
        acceleration_output("output", output, tuple(acc.y))
        t, acc = acc.t, samples
    weighted = weight_signal(acc, t, weighting, fs=fs)
    rate = sample_rate(fs, t)
    steps = samples_in("window", window, rate, minimum=1)
    start = samples_in("settle", settle, rate, minimum=0)
    check_blocks(weighted.size, rate, steps, start, window, settle)
    count = (weighted.size - start) // steps
    blocks = weighted[start: start + count * steps].reshape(count, steps)
    t0 = 0.0 if t is None else float(np.asarray(t, dtype=float)[0])
    # block m spans samples start + m·steps … start + (m+1)·steps − 1 and ends with the last one's step
    ends = t0 + (start + steps * np.arange(1, count + 1)) / rate
    return ComfortSeries(t=ends, rms=np.sqrt(np.mean(blocks**2, axis=1)), weighting=weighting,
                         window=float(window))
