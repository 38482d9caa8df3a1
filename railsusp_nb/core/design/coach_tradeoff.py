"""The best skyhook of a whole coach by an explicit worst-end criterion, and the map of the modal skyhook's two gains.

A coach's passengers ride worst at its ends (:mod:`railsusp_nb.core.design.coach_ride`), so the criterion is
notebook 05's rule of the quarter car (:func:`railsusp_nb.best_gain`) applied to the ends: choose the design of least
**worst-end** r.m.s. floor acceleration, max(z̈_front, z̈_rear), such that

1. the r.m.s. secondary deflection at each end is no larger than the passive coach's larger one, and
2. the worst excursion at either end — the peak |deflection| on the gradient entry (:func:`railsusp_nb.gradient_entry`)
   plus ``sigmas`` standard deviations of the random deflection there — is no larger than the passive coach's worst:
   the active suspension needs no more travel than the passive one it replaces.

:func:`worst_end` gives one design's figures of the criterion (:class:`WorstEnd`); :func:`modal_gain_search`
evaluates every :class:`railsusp_nb.ModalSkyhook` of a grid over its bounce and pitch gains and returns the map and
the chosen point (:class:`ModalGainSearch`), whose :meth:`ModalGainSearch.meets` judges any other design (a local
skyhook, say) by the same budgets. The search is exhaustive over the grid and does not refine: the answer is resolved
to the grid's spacing. SI units throughout.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..control import Controller, ModalSkyhook
from ..systems import NotStableError
from ..threads import single_threaded
from ..vehicle import CoachParams, GradientTransition, RandomTrack
from .coach_ride import CoachRideQuality, coach_ride_quality, gradient_entry

__all__ = ["WorstEnd", "worst_end", "ModalGainSearch", "modal_gain_search"]

#: The most designs one :func:`modal_gain_search` evaluates: each is a stationary analysis and a simulated gradient
#: entry, about 50 ms on the MK III coach, so 10⁴ designs take some 8 minutes.
MAX_DESIGNS = 10_000
_ENDS = ("front", "rear")


@dataclass(frozen=True)
class WorstEnd:
    """One design's figures of the worst-end criterion (module docstring): ``acc`` [m/s²], the larger of the two ends'
    r.m.s. floor accelerations; ``defl`` [m], the larger of their r.m.s. secondary deflections; ``excursion`` [m], the
    larger of their worst excursions (gradient-entry peak |deflection| + ``sigmas`` × r.m.s. deflection); ``ride``,
    the whole :class:`railsusp_nb.CoachRideQuality`."""

    acc: float
    defl: float
    excursion: float
    ride: CoachRideQuality


@single_threaded
def worst_end(params: CoachParams, controller: Controller | None = None, track: RandomTrack = RandomTrack(),
              transition: GradientTransition = GradientTransition(), *, sigmas: float = 3.0) -> WorstEnd:
    """The worst-end figures (:class:`WorstEnd`) of the coach ``params`` under ``controller`` (``None``: passive) on
    ``track``: the random-track r.m.s. values of :func:`railsusp_nb.coach_ride_quality` and the gradient entry of
    :func:`railsusp_nb.gradient_entry` into ``transition`` at the track's speed, the random deflection taken at ``sigmas`` (>= 0) standard deviations. Raises as those two functions do
    (``NotStableError`` for a loop that is not stable) and ``ValueError`` for a bad ``sigmas``."""
    __tracebackhide__ = True
    sigmas = _checks.non_negative("sigmas", sigmas)
    ride = coach_ride_quality(params, controller, track)
    entry = gradient_entry(params, controller, track, transition)
    excursion = max(np.abs(entry[f"defl_{end}"]).max() + sigmas * getattr(ride, f"defl_{end}") for end in _ENDS)
    return WorstEnd(acc=max(ride.acc_front, ride.acc_rear), defl=max(ride.defl_front, ride.defl_rear),
                    excursion=float(excursion), ride=ride)


@dataclass(frozen=True)
class ModalGainSearch:
    """The modal skyhook's gain map under the worst-end criterion (module docstring), SI units, as read-only arrays.

    ``c_bounce`` [N·s/m] (n_bounce,) and ``c_pitch`` [N·m·s/rad] (n_pitch,): the gains along each axis. Grids of shape
    (n_pitch, n_bounce), row i at ``c_pitch[i]``, column j at ``c_bounce[j]``: ``acc`` [m/s²], ``defl`` [m] and
    ``excursion`` [m], the :class:`WorstEnd` figures (NaN where the loop is not stable); ``stable``; ``feasible``,
    stable and within both budgets. ``defl_budget`` and ``travel_budget`` [m]: the passive coach's larger r.m.s.
    deflection and worst excursion. ``best`` = (i, j): the feasible point of least ``acc`` (of equal values the first
    in row-major order). ``fc``, ``zeta``, ``actuator_hz``: the modal skyhook's filter and lag at every point;
    ``sigmas``: the standard deviations of the excursion."""

    c_bounce: np.ndarray
    c_pitch: np.ndarray
    acc: np.ndarray
    defl: np.ndarray
    excursion: np.ndarray
    stable: np.ndarray
    feasible: np.ndarray
    defl_budget: float
    travel_budget: float
    best: tuple[int, int]
    fc: float | None
    zeta: float
    actuator_hz: float | None
    sigmas: float

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        shape = (np.size(self.c_pitch), np.size(self.c_bounce))
        for name in ("c_bounce", "c_pitch", "acc", "defl", "excursion", "stable", "feasible"):
            values = np.array(getattr(self, name), dtype=bool if name in ("stable", "feasible") else float)
            expected = {"c_bounce": shape[1:], "c_pitch": shape[:1]}.get(name, shape)
            if values.shape != expected:
                raise ValueError(f"{name} has shape {values.shape}; valid: {expected} (c_pitch by c_bounce)")
            values.setflags(write=False)
            object.__setattr__(self, name, values)
        valid = f"(i, j) of the {shape} grid with feasible[i, j] True"
        best = _checks.sequence("best", self.best, valid)
        if len(best) != 2:
            raise ValueError(f"best = {self.best!r} holds {len(best)} indices; valid: {valid}")
        i, j = (_checks.integer(f"best[{k}]", v) for k, v in enumerate(best))
        if not (i < shape[0] and j < shape[1] and self.feasible[i, j]):
            raise ValueError(f"best = {self.best!r} is not a feasible point; valid: {valid}")
        object.__setattr__(self, "best", (i, j))

    @property
    def best_c_bounce(self) -> float:
        """The chosen bounce gain [N·s/m]."""
        return float(self.c_bounce[self.best[1]])

    @property
    def best_c_pitch(self) -> float:
        """The chosen pitch gain [N·m·s/rad]."""
        return float(self.c_pitch[self.best[0]])

    @property
    def controller(self) -> ModalSkyhook:
        """The chosen design as a :class:`railsusp_nb.ModalSkyhook`."""
        return ModalSkyhook(self.best_c_bounce, self.best_c_pitch, fc=self.fc, zeta=self.zeta,
                            actuator_hz=self.actuator_hz)

    def meets(self, point: WorstEnd) -> bool:
        """True if the design of ``point`` (:func:`worst_end`, same coach, track and ``sigmas``) is within both
        budgets of this search."""
        __tracebackhide__ = True
        _checks.instance("point", point, WorstEnd, "a WorstEnd, from railsusp_nb.worst_end")
        return _within(point, self.defl_budget, self.travel_budget)


def _within(point: WorstEnd, defl_budget: float, travel_budget: float) -> bool:
    """The criterion's constraints: ``point`` within the r.m.s. deflection and the travel budget [m]."""
    return bool(point.defl <= defl_budget and point.excursion <= travel_budget)


def _gain_range(name: str, value: object, unit: str) -> tuple[float, float]:
    """(low, high) with 0 <= low < high [unit]; the upper limit is the controller's (checked by ModalSkyhook)."""
    __tracebackhide__ = True
    valid = f"(low, high) with 0 <= low < high [{unit}]"
    pair = _checks.sequence(name, value, valid)
    if len(pair) != 2:
        raise ValueError(f"{name} = {value!r} holds {len(pair)} values; valid: {valid}")
    low, high = (_checks.real(f"{name}[{k}]", v, valid) for k, v in enumerate(pair))
    if not 0.0 <= low < high:
        raise ValueError(f"{name} = {value!r} is out of range; valid: {valid}")
    return low, high


@single_threaded
def modal_gain_search(params: CoachParams, track: RandomTrack, c_bounce: tuple[float, float],
                      c_pitch: tuple[float, float], *, n_bounce: int = 25, n_pitch: int = 25, fc: float | None = 0.1,
                      zeta: float = 0.7, actuator_hz: float | None = None, sigmas: float = 3.0,
                      transition: GradientTransition = GradientTransition()) -> ModalGainSearch:
    """The modal skyhook of least worst-end acceleration within the passive coach's budgets (module docstring), over
    ``n_bounce`` bounce gains evenly spaced over the range ``c_bounce`` = (low, high) [N·s/m] by ``n_pitch`` pitch
    gains over ``c_pitch`` [N·m·s/rad], each design ``ModalSkyhook(c_b, c_p, fc, zeta, actuator_hz)`` on the coach
    ``params`` and ``track``; ``sigmas`` and ``transition`` as :func:`worst_end`. Designs whose loop is not stable
    are kept in the map (``stable`` False, NaN figures) and never chosen. Returns a :class:`ModalGainSearch`.

    Raises ``TypeError`` for a range that is not a pair of numbers or a grid size that is not an integer;
    ``ValueError`` for a range not 0 <= low < high (or above the controller's limits), a grid size below 2, more than
    :data:`MAX_DESIGNS` designs, a bad ``fc``, ``zeta``, ``actuator_hz``, ``sigmas`` or ``transition``, and when no
    design of the grid is stable and within the budgets (naming the least of each figure the grid reaches)."""
    __tracebackhide__ = True
    _checks.instance("params", params, CoachParams, "a CoachParams, e.g. railsusp_nb.MK3_COACH")
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    bounce, pitch = _gain_range("c_bounce", c_bounce, "N*s/m"), _gain_range("c_pitch", c_pitch, "N*m*s/rad")
    n_bounce, n_pitch = _checks.integer("n_bounce", n_bounce, minimum=2), _checks.integer("n_pitch", n_pitch, minimum=2)
    if n_bounce * n_pitch > MAX_DESIGNS:
        raise ValueError(f"n_bounce = {n_bounce} by n_pitch = {n_pitch} makes {n_bounce * n_pitch} designs; valid: "
                         f"n_bounce * n_pitch <= {MAX_DESIGNS} (each design is simulated)")
    sigmas = _checks.non_negative("sigmas", sigmas)
    # the largest gains and the filter are checked by the controller itself, before any design is evaluated
    law = ModalSkyhook(bounce[1], pitch[1], fc=fc, zeta=zeta, actuator_hz=actuator_hz)
    passive = worst_end(params, None, track, transition, sigmas=sigmas)
    gains_b, gains_p = np.linspace(*bounce, n_bounce), np.linspace(*pitch, n_pitch)
    figures = np.full((3, n_pitch, n_bounce), np.nan)
    stable = np.zeros((n_pitch, n_bounce), dtype=bool)
    feasible = np.zeros((n_pitch, n_bounce), dtype=bool)
    for i, cp in enumerate(gains_p):
        for j, cb in enumerate(gains_b):
            design = ModalSkyhook(cb, cp, fc=law.fc, zeta=law.zeta, actuator_hz=law.actuator_hz)
            try:
                point = worst_end(params, design, track, transition, sigmas=sigmas)
            except NotStableError:
                continue
            figures[:, i, j] = point.acc, point.defl, point.excursion
            stable[i, j] = True
            feasible[i, j] = _within(point, passive.defl, passive.excursion)
    acc, defl, excursion = figures
    if not feasible.any():
        reach = ("no design is stable" if not stable.any() else
                 f"least r.m.s. deflection {np.nanmin(defl):.6g} m, least excursion {np.nanmin(excursion):.6g} m")
        raise ValueError(f"no design of the grid c_bounce = {c_bounce!r} N*s/m by c_pitch = {c_pitch!r} N*m*s/rad "
                         f"is stable within the passive coach's budgets (r.m.s. deflection <= {passive.defl:.6g} m, "
                         f"excursion <= {passive.excursion:.6g} m; the grid reaches: {reach}); valid: ranges that "
                         "include a design within them, e.g. low gains")
    i, j = np.unravel_index(np.argmin(np.where(feasible, acc, np.inf)), acc.shape)     # argmin: first of equal minima
    return ModalGainSearch(c_bounce=gains_b, c_pitch=gains_p, acc=acc, defl=defl, excursion=excursion, stable=stable,
                           feasible=feasible, defl_budget=passive.defl, travel_budget=passive.excursion,
                           best=(int(i), int(j)), fc=law.fc, zeta=law.zeta, actuator_hz=law.actuator_hz,
                           sigmas=sigmas)
