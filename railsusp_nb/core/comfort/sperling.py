"""Sperling's ride index W_z: of a model exactly, by covariance analysis; of a one-sided acceleration spectrum; and of a
sampled acceleration, vertically and laterally.

**The index.** For one sinusoid of amplitude â [cm/s²] at f [Hz] Sperling's index is W_z = 0.896 (â³ F(f)/f)^(1/10)
with his frequency factor F(f); written as W_z = (â B(f))^0.3, B is the weighting ``"sperling"`` of
:mod:`railsusp_nb.core.comfort.weightings` (:func:`railsusp_nb.sperling_gain`, a fitted rational function, so a
filter). For a random response the components are combined quadratically (the "2nd power integration and 6.67th
root" algorithm, as opposed to 3rd power and 10th root; Proc. IMechE F, doi:10.1177/09544097251358061): with the
one-sided PSD S_a(f) of the acceleration in (cm/s²)²/Hz and â² = 2 × mean square,

    W_z = (2 ∫₀^∞ B(f)² S_a(f) df)^0.15 = (√2 · a_B)^0.3,   a_B the B-weighted r.m.s. [cm/s²],

which is 4.42 a_B^0.3 with a_B in m/s², the form of the same public implementations (comfpy's ``comfpy/filters.py``
``Bz``, a public ``SperlingComfortProfile``). A model's W_z is exact: covariance analysis with B as a filter
(:func:`sperling_index`); a measured spectrum's is a quadrature over the caller's grid
(:func:`sperling_index_from_psd`); a sampled signal's takes the r.m.s. of the signal weighted without lag
(:func:`sperling_index_sampled`, :mod:`railsusp_nb.core.comfort.sampled`).

**Per axis** (sampled signals): vertically with B, laterally with B_y = 1.25 B — the lateral factor of comfpy
(``comfpy/filters.py``, ``By``) and of a public ``SperlingComfortProfile`` implementation citing Gangadharan's eqs.
(7)–(8); so W_z,y = 1.25^0.3 × the vertical formula applied to the lateral signal (:data:`SPERLING_FACTOR`).
Sperling's method as found has no longitudinal weighting: no W_z for x.

W_z is dimensionless by Sperling's definition (cm/s² inside); accelerations are given in m/s².
"""

from __future__ import annotations

import math
from types import MappingProxyType

import numpy as np

from .. import _checks
from ..systems import LinearModel
from ..threads import single_threaded
from ..vehicle import RandomTrack
from .rates import sample_rate
from .sampled import samples_in, weight_signal
from .weightings import sperling_gain, weighted_rms

__all__ = ["SPERLING_FACTOR", "wz_from_weighted_rms", "sperling_index", "sperling_index_from_psd",
           "sperling_index_sampled"]

#: Sperling's frequency weighting per axis, as a factor on the vertical B(f); no longitudinal weighting.
SPERLING_FACTOR = MappingProxyType({"y": 1.25, "z": 1.0})


def wz_from_weighted_rms(weighted_rms_si: float) -> float:
    """Sperling's W_z from the B-weighted r.m.s. [m/s²]: (√2 · 100 a_B)^0.3 (module docstring)."""
    return float((math.sqrt(2.0) * 100.0 * weighted_rms_si) ** 0.3)


@single_threaded
def sperling_index(system: LinearModel, track: RandomTrack, output: str = "zdd_v") -> float:
    """Sperling's ride index W_z of the vertical acceleration ``output`` [m/s²] of ``system`` on ``track``, exactly:
    W_z = (√2 a_B)^0.3 with a_B the B-weighted r.m.s. in cm/s², by covariance analysis (module docstring).
    Passenger perception (Table 4 of doi:10.1007/s40864-015-0007-8): 1 just noticeable, 2 clearly noticeable,
    2.5 more pronounced but not unpleasant, 3 strong, irregular but still tolerable, 3.25 very irregular, 3.5
    extremely irregular, unpleasant, 4 extremely unpleasant, prolonged exposure harmful. ``ValueError`` for an output
    that is not a linear acceleration (``zdd_<point>``)."""
    return wz_from_weighted_rms(weighted_rms(system, track, "sperling", output))


def sperling_index_from_psd(f_hz: object, psd: object) -> float:
    """Sperling's W_z from a one-sided acceleration PSD ``psd`` [(m/s²)²/Hz] sampled at the increasing frequencies
    ``f_hz`` [Hz] (>= 0): W_z = (2 ∫ B² S_a df)^0.15 with S_a in (cm/s²)²/Hz, by the trapezoidal rule over the
    grid given (so the band and resolution are the caller's; e.g. 0.5–30 Hz for a measured spectrum)."""
    __tracebackhide__ = True
    f = _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, unit="Hz")
    s = _checks.array("psd", psd, ndim=None, minimum=0.0, unit="(m/s^2)^2/Hz")
    if f.ndim != 1 or f.size < 2 or np.any(np.diff(f) <= 0):
        raise ValueError(f"f_hz must be a 1-D increasing grid of at least 2 frequencies; got shape {f.shape}")
    if s.shape != f.shape:
        raise ValueError(f"psd must have the shape of f_hz {f.shape}; got shape {s.shape}")
    integrand = sperling_gain(f) ** 2 * s
    mean_square = float(np.sum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(f)))
    return wz_from_weighted_rms(math.sqrt(mean_square))


@single_threaded
def sperling_index_sampled(acc: object, t: object = None, axis: str = "z", settle: float = 0.0, *,
                           fs: float | None = None) -> float:
    """Sperling's W_z of the sampled acceleration ``acc`` [m/s²] on the grid ``t`` [s] (or at the rate ``fs`` [Hz])
    along ``axis`` (``"z"`` vertical or ``"y"`` lateral; module docstring), over the record after ``settle`` seconds:
    (√2 · 100 · f_a a_B)^0.3 with a_B the r.m.s. of the B-weighted signal (:func:`railsusp_nb.weight_signal`) and
    f_a = 1.25 laterally. Raises ``ValueError`` for x (no longitudinal weighting), a bad axis, or a settle that leaves
    no samples."""
    __tracebackhide__ = True
    _checks.instance("axis", axis, str, f"a vehicle axis with a Sperling weighting, one of {tuple(SPERLING_FACTOR)}")
    if axis not in SPERLING_FACTOR:
        raise ValueError(f"axis = {axis!r} has no Sperling weighting; valid: {tuple(SPERLING_FACTOR)} (Sperling's "
                         "method as sourced weights vertical and lateral motion only)")
    weighted = weight_signal(acc, t, "sperling", fs=fs)
    rate = sample_rate(fs, t)
    start = samples_in("settle", settle, rate, minimum=0)
    if start >= weighted.size:
        raise ValueError(f"settle = {settle!r} s leaves no samples of the record ({weighted.size} samples, "
                         f"{weighted.size / rate:.6g} s at fs = {rate:.6g} Hz); valid range: 0 to "
                         f"{(weighted.size - 1) / rate:.6g} s")
    return wz_from_weighted_rms(SPERLING_FACTOR[axis] * math.sqrt(float(np.mean(weighted[start:] ** 2))))
