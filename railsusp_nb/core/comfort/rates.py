"""Which sample rates the comfort weightings accept for sampled signals, and the band they evaluate there.

**The rule** (ours, not a clause of EN 12299, whose text was not available to us). The weightings are band-limited to
0.4–100 Hz (their f₁, f₂), and ISO 2631-1 considers 0.5–80 Hz for comfort. A signal sampled at fs holds nothing above
fs/2, and the weighting's discretisation (the quintic-spline hold, :mod:`railsusp_nb.core.comfort.sampled`) is
within 1 % of the analog gain up to 0.3·fs (:data:`F_TOP_RATIO`; tests), so the band evaluated is 0.4 Hz …
min(80 Hz, 0.3·fs) (:func:`evaluated_band`): all of it from fs ≈ 267 Hz. The band must reach 30 Hz, nearly an octave
above W_b's upper corner (f₃ = f₄ = 16 Hz, where it turns from acceleration- to velocity-proportional; W_d's is at
2 Hz), so that the corner and the first part of the band above it are evaluated within 1 %: with 0.3·fs that is
fs ≥ 100 Hz (:data:`MIN_RATE_HZ`), the lowest of the common recording rates (phone apps; comfpy's example is at
200 Hz). For the MK III quarter car 99.99 % of the W_b-weighted mean square of the body acceleration lies below
30 Hz; a real car body with flexible modes may carry more above, which is what a higher rate buys.
"""

from __future__ import annotations

from .. import _checks
from ..systems import uniform_step

__all__ = ["MIN_RATE_HZ", "F_TOP_RATIO", "BAND_LOW_HZ", "BAND_HIGH_HZ", "evaluated_band", "sample_rate", "checked_rate"]

#: Lowest accepted sample rate [Hz] (module docstring).
MIN_RATE_HZ = 100.0
#: The quintic-spline weighting's gain is within 1 % of the analog filter up to F_TOP_RATIO·fs (tests).
F_TOP_RATIO = 0.3
#: The comfort band: EN 12299's band limit f₁ = 0.4 Hz below, ISO 2631-1's 80 Hz above.
BAND_LOW_HZ = 0.4
BAND_HIGH_HZ = 80.0


def checked_rate(fs: object, name: str = "fs") -> float:
    __tracebackhide__ = True
    x = _checks.real(name, fs, f">= {MIN_RATE_HZ:g} Hz")
    if x < MIN_RATE_HZ:
        raise ValueError(f"{name} = {fs!r} Hz is below the accepted sample rates; valid range: >= {MIN_RATE_HZ:g} Hz "
                         f"(the weighting must be evaluated within 1 % up to {F_TOP_RATIO * MIN_RATE_HZ:g} Hz, "
                         "nearly an octave above W_b's upper corner at 16 Hz)")
    return x


def evaluated_band(fs: float) -> tuple[float, float]:
    """The band [Hz] that weighting a signal sampled at ``fs`` [Hz] (>= 100 Hz) evaluates within 1 % of the analog
    gain: 0.4 Hz … min(80 Hz, 0.3·fs) (module docstring)."""
    __tracebackhide__ = True
    return BAND_LOW_HZ, min(BAND_HIGH_HZ, F_TOP_RATIO * checked_rate(fs))


def sample_rate(fs: object = None, t: object = None) -> float:
    """The sample rate [Hz] given as ``fs`` [Hz] or by the uniform time grid ``t`` [s] (exactly one of them),
    >= 100 Hz. ``TypeError`` if neither is given, ``ValueError`` if both are, or for a bad rate or grid."""
    __tracebackhide__ = True
    if fs is None and t is None:
        raise TypeError("fs or t is required: the sample rate [Hz] or the uniform time grid [s] of the samples")
    if fs is not None and t is not None:
        raise ValueError("give either fs (the sample rate [Hz]) or t (the uniform time grid [s]), not both")
    if t is None:
        return checked_rate(fs)
    dt = uniform_step(t)
    if 1.0 / dt < MIN_RATE_HZ:
        raise ValueError(f"t has the step dt = {dt:.6g} s, a sample rate of {1.0 / dt:.6g} Hz; valid: dt <= "
                         f"{1.0 / MIN_RATE_HZ:g} s (fs >= {MIN_RATE_HZ:g} Hz, see evaluated_band)")
    return 1.0 / dt
