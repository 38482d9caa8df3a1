"""The gain of the practical preview law (:class:`railsusp_nb.PreviewSkyhook`) by an explicit criterion: the least
ride objective (E[z̈_front²] + E[z̈_rear²])/2 — the one :func:`railsusp_nb.coach_bound` bounds — such that each end's
r.m.s. secondary deflection stays within a budget, by default the local skyhook's own larger one, so that the preview
costs no travel the local skyhook does not already use.

**Exact, without a search.** The feed-forward is open loop (it measures the track only), so every signal of the loop
is the local skyhook's response plus ``gain`` times the response to the feed-forward: each mean square is exactly a
quadratic in the gain, convex. Three exact evaluations (:func:`railsusp_nb.ride_quality`, every wheelbase delay exact)
at g = 0, 1, 2 give the three quadratics; the budgets then hold on an interval of gains (the intersection of the two
ends' intervals below the budget, within the law's range 0 <= g <= 2), and the answer is the objective's minimiser
clipped to that interval — deterministic, with no tolerance but round-off. A fourth evaluation at the chosen gain is
the reported ride.

**The gradient entry.** The feed-forward cancels the force of the rear bogie's predicted motion, and on a gradient the
bogie climbs: the estimate's high-pass lets the climb through for a few seconds (a ramp at w_0 = gradient·V gives a
height estimate of order w_0/ω_c, some 0.2 m at 1 %, 31 m/s and 0.1 Hz), and the rear end lags its bogie by g times
that before the coach settles as under the local skyhook (at the criterion's gain for MK III at 31 m/s, a peak of
160 mm against the local skyhook's 46 mm). The peak deflection entering the gradient
(:func:`railsusp_nb.gradient_entry`) is therefore reported, and may be budgeted (``gradient_defl``): the deflection
at every instant is affine in the gain too, so two exact simulations (g = 0 and 1) give its peak at every gain and
the gains within that budget, again an interval. SI units throughout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..control import PreviewSkyhook
from ..threads import single_threaded
from ..units import display_property
from ..vehicle import CoachParams, GradientTransition, RandomTrack
from .coach_ride import CoachRideQuality, coach_ride_quality, gradient_entry

__all__ = ["PreviewGain", "preview_gain"]

_GAINS = (0.0, 1.0, 2.0)          # where the quadratics are read: the ends and the middle of the law's range
_ENDS = ("front", "rear")


@dataclass(frozen=True)
class PreviewGain:
    """The criterion's choice (module docstring), SI units: ``law``, the :class:`railsusp_nb.PreviewSkyhook` at the
    chosen gain; ``ride``, its :class:`railsusp_nb.CoachRideQuality`; ``local``, the same of the local skyhook alone
    (gain 0); ``budget`` [m], the deflection budget of each end; ``binding``, the budgets that hold with equality
    (``"defl_front"``, ``"defl_rear"``, ``"gradient_defl"``; empty when the objective's own minimum lies within
    them); ``acc`` [m/s²] = √((E[z̈_front²] + E[z̈_rear²])/2) of the chosen law (``acc_pct_g``);
    ``gradient_defl`` and ``local_gradient_defl`` [m], the peak |secondary deflection| of either end entering the
    gradient transition under the chosen law and the local skyhook (``gradient_defl_mm`` …); ``gradient_budget`` [m],
    the budget on it (``None``: none)."""

    law: PreviewSkyhook
    ride: CoachRideQuality
    local: CoachRideQuality
    budget: float
    binding: tuple[str, ...]
    acc: float
    gradient_defl: float
    local_gradient_defl: float
    gradient_budget: float | None

    acc_pct_g = display_property("acc", "%g")
    gradient_defl_mm = display_property("gradient_defl", "mm")
    local_gradient_defl_mm = display_property("local_gradient_defl", "mm")


def _quadratic(values: list[float]) -> tuple[float, float, float]:
    """(a, b, c) of a + b g + c g² through ``values`` at :data:`_GAINS`."""
    f0, f1, f2 = values
    c = 0.5 * (f0 - 2.0 * f1 + f2)
    return f0, f1 - f0 - c, c


def _below(a: float, b: float, c: float, level: float) -> tuple[float, float] | None:
    """The interval of g where a + b g + c g² <= ``level`` (c >= 0: a mean square of y_0 + g y_1), or None."""
    if c <= 0.0:                       # round-off of a signal the feed-forward does not reach: a line
        if b == 0.0:
            return (-math.inf, math.inf) if a <= level else None
        root = (level - a) / b
        return (-math.inf, root) if b > 0.0 else (root, math.inf)
    disc = b * b - 4.0 * c * (a - level)
    if disc < 0.0:
        return None
    # the root of larger magnitude from the formula, the other from the product of the roots (no cancellation)
    big = -(b + math.copysign(math.sqrt(disc), b)) / (2.0 * c)
    small = (a - level) / (c * big) if big != 0.0 else 0.0
    return min(big, small), max(big, small)


def _within_peak(base: np.ndarray, slope: np.ndarray, limit: float) -> tuple[float, float] | None:
    """The interval of g where |base + g slope| <= ``limit`` at every sample, or None."""
    flat = slope == 0.0
    if np.any(np.abs(base[flat]) > limit):
        return None
    moving = ~flat
    ends = np.sort(np.stack([(-limit - base[moving]) / slope[moving], (limit - base[moving]) / slope[moving]]), axis=0)
    return (float(ends[0].max(initial=-math.inf)), float(ends[1].min(initial=math.inf)))


@single_threaded
def preview_gain(params: CoachParams, track: RandomTrack, c_sky: float = 30e3, defl_rms: float | None = None,
                 fc: float = 0.1, zeta: float = 0.7, gradient_defl: float | None = None,
                 transition: GradientTransition = GradientTransition()) -> PreviewGain:
    """The gain of :class:`railsusp_nb.PreviewSkyhook` (``c_sky`` [N·s/m], ``fc`` [Hz], ``zeta`` as there; no delay
    error) on the coach ``params`` on ``track`` that minimises (E[z̈_front²] + E[z̈_rear²])/2 with each end's r.m.s.
    secondary deflection <= ``defl_rms`` [m] (default ``None``: the local skyhook's larger end deflection) and, if
    ``gradient_defl`` [m] is given, each end's peak |deflection| entering ``transition`` at the track's speed at most
    that, exactly (module docstring). Returns a :class:`PreviewGain`. Raises ``TypeError``/``ValueError`` naming a bad
    argument, ``ValueError`` if no gain in 0 to 2 meets the budgets (naming the least budgets that some gain meets,
    each alone), and :class:`railsusp_nb.NotStableError` if the local skyhook does not stabilise the coach.

    >>> import railsusp_nb as rs
    >>> choice = rs.preview_gain(rs.MK3_COACH, rs.RandomTrack(2.5e-7, 31.0))
    >>> print(f"g = {choice.law.gain:.3f}: rear {choice.ride.acc_rear_pct_g:.3f} %g (local skyhook "
    ...       f"{choice.local.acc_rear_pct_g:.3f}) at {choice.ride.defl_rear_mm:.2f} mm, binding {choice.binding}")
    g = 0.746: rear 0.490 %g (local skyhook 1.009) at 8.52 mm, binding ('defl_rear',)
    """
    __tracebackhide__ = True
    _checks.instance("params", params, CoachParams, "a CoachParams, e.g. railsusp_nb.MK3_COACH")
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    if gradient_defl is not None:
        gradient_defl = _checks.positive("gradient_defl", gradient_defl, "m (or None: no budget on the gradient)")
    laws = [PreviewSkyhook(c_sky, g, fc, zeta) for g in _GAINS]
    rides = [coach_ride_quality(params, law, track) for law in laws]
    local = rides[0]
    if defl_rms is None:
        budget = max(local.defl_front, local.defl_rear)
    else:
        budget = _checks.positive("defl_rms", defl_rms, "m (or None: the local skyhook's larger end deflection)")
    # the deflections entering the gradient at g = 0 and their change per unit gain, both ends one after the other
    entries = [gradient_entry(params, law, track, transition) for law in laws[:2]]
    base, slope = (np.concatenate([e[f"defl_{end}"] for end in _ENDS]) for e in entries)
    slope = slope - base
    objective = _quadratic([0.5 * (r.acc_front ** 2 + r.acc_rear ** 2) for r in rides])
    deflections = {f"defl_{end}": _quadratic([getattr(r, f"defl_{end}") ** 2 for r in rides]) for end in _ENDS}
    intervals = {name: _below(*q, budget * budget) for name, q in deflections.items()}
    if gradient_defl is not None:
        intervals["gradient_defl"] = _within_peak(base, slope, gradient_defl)
    lo, hi, edges = _GAINS[0], _GAINS[-1], {}
    for name, interval in intervals.items():
        interval = interval or (math.inf, -math.inf)
        if interval[0] > lo:
            lo, edges["low"] = interval[0], name
        if interval[1] < hi:
            hi, edges["high"] = interval[1], name
    if lo > hi:
        gains = np.linspace(*_GAINS[::2], 201)
        rms = math.sqrt(max(min(max(_value(q, g) for q in deflections.values()) for g in gains), 0.0))
        peak = min(np.abs(base + g * slope).max() for g in gains)
        raise ValueError(f"defl_rms = {budget!r} m with gradient_defl = {gradient_defl!r} m: no preview gain from 0 "
                         f"to 2 keeps both ends within them; valid: defl_rms >= about {rms:.4g} m and gradient_defl "
                         f">= about {peak:.4g} m (the least over those gains)")
    a, b, c = objective
    best = -b / (2.0 * c) if c > 0.0 else (hi if b < 0.0 else lo)
    binding: tuple[str, ...] = ()
    if best <= lo:
        best, binding = lo, (edges["low"],) if "low" in edges else ()
    elif best >= hi:
        best, binding = hi, (edges["high"],) if "high" in edges else ()
    best = min(max(0.0, float(best)), _GAINS[-1])        # 0.0 first: an edge at −0.0 is the local skyhook
    law = PreviewSkyhook(c_sky, best, fc, zeta)
    ride = coach_ride_quality(params, law, track)
    return PreviewGain(law=law, ride=ride, local=local, budget=budget, binding=binding,
                       acc=math.sqrt(0.5 * (ride.acc_front ** 2 + ride.acc_rear ** 2)),
                       gradient_defl=float(np.abs(base + best * slope).max()),
                       local_gradient_defl=float(np.abs(base).max()), gradient_budget=gradient_defl)


def _value(quadratic: tuple[float, float, float], g: float) -> float:
    a, b, c = quadratic
    return a + b * g + c * g * g
