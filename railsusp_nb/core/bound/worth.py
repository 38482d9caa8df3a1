"""What wheelbase preview is worth on a coach at one deflection budget: the bound with preview
(:func:`railsusp_nb.coach_bound`), the same LQ design without memory of the track (``preview=False``), and the
skyhook laws without any model — local, and modal with its pitch gain chosen within the budget — each evaluated
exactly with the wheelbase delays, at the same budget.

The objective throughout is the bound's, the mean of the two ends' mean-square floor accelerations
(E[z̈_front²] + E[z̈_rear²])/2; a design meets the budget when each end's r.m.s. secondary deflection is within it.
SI units inside; the results carry the display units of :class:`railsusp_nb.CoachRideQuality`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import _checks
from ..control import ModalSkyhook, Skyhook
from ..design import CoachRideQuality, ride_quality
from ..systems import NotStableError
from ..threads import single_threaded
from ..vehicle import CoachParams, RandomTrack
from .preview import CoachBound, coach_bound

__all__ = ["MODAL_PITCH_RATIOS", "PreviewWorth", "floor_rms", "preview_worth"]

#: The pitch-to-bounce ratios c_pitch / (c_bounce l²) scanned for the modal skyhook, 1/4 to 64 in steps of √2: ratio
#: 1 is the local pair exactly (:class:`railsusp_nb.ModalSkyhook`'s docstring), so the scan always holds a design the
#: local skyhook's budget admits; beyond 64 neither coach's loop is stable with the practical velocity estimate.
MODAL_PITCH_RATIOS = tuple(2.0 ** (k / 2) for k in range(-4, 13))


def floor_rms(ride: CoachRideQuality) -> float:
    """The bound's objective as an r.m.s. [m/s²]: √((E[z̈_front²] + E[z̈_rear²])/2), over the two ends' floors of
    ``ride`` (a :class:`railsusp_nb.CoachRideQuality`, or a :class:`railsusp_nb.CoachBound`)."""
    __tracebackhide__ = True
    _checks.instance("ride", ride, CoachRideQuality, "a CoachRideQuality, e.g. railsusp_nb.ride_quality(railsusp_nb."
                     "MK3_COACH, None, railsusp_nb.RandomTrack())")
    return math.sqrt(0.5 * (ride.acc_front ** 2 + ride.acc_rear ** 2))


@dataclass(frozen=True)
class PreviewWorth:
    """The designs of :func:`preview_worth` at one ``budget`` [m] (each end's r.m.s. secondary deflection): the
    ``bound`` with preview, the ``blind`` LQ design without memory, the ``local`` skyhook ``c_sky`` [N·s/m] at each
    end (its own deflection, reported whatever the budget) and the ``modal`` skyhook of least objective within the
    budget (``modal_controller``). ``worth`` is the blind design's objective over the bound's: how many times the
    memory of the track lowers the best LQ design's floor acceleration."""

    budget: float
    bound: CoachBound
    blind: CoachBound
    local: CoachRideQuality
    modal: CoachRideQuality
    modal_controller: ModalSkyhook

    @property
    def worth(self) -> float:
        return floor_rms(self.blind) / floor_rms(self.bound)


def _within(ride: CoachRideQuality, budget: float) -> bool:
    # the local pair's own deflection as the budget is met with equality: a relative 1e-12 absorbs the round-off of
    # the modal route to the same loop
    return max(ride.defl_front, ride.defl_rear) <= budget * (1.0 + 1e-12)


def _modal(params: CoachParams, track: RandomTrack, budget: float, c_sky: float, fc: float | None, zeta: float
           ) -> tuple[ModalSkyhook, CoachRideQuality]:
    """The modal skyhook with the local pair's bounce gain c_sky and the pitch ratio of :data:`MODAL_PITCH_RATIOS`
    of least objective among the stable designs within ``budget``; ``ValueError`` if none is."""
    best = None
    for ratio in MODAL_PITCH_RATIOS:
        law = ModalSkyhook(c_sky, ratio * c_sky * params.l ** 2, fc=fc, zeta=zeta)
        try:
            ride = ride_quality(params, law, track)
        except NotStableError:
            continue
        if _within(ride, budget) and (best is None or floor_rms(ride) < floor_rms(best[1])):
            best = (law, ride)
    if best is None:
        raise ValueError(f"budget = {budget!r} m: no modal skyhook with bounce gain {c_sky:g} N*s/m and pitch "
                         f"ratio {MODAL_PITCH_RATIOS[0]:g} to {MODAL_PITCH_RATIOS[-1]:g} is stable within it; valid: a "
                         "budget at least the local skyhook's own larger end deflection")
    return best


@single_threaded
def preview_worth(params: CoachParams, track: RandomTrack, budget: float, *, c_sky: float = 30e3,
                  fc: float | None = 0.1, zeta: float = 0.7) -> PreviewWorth:
    """The designs of the module docstring for the coach ``params`` on ``track`` at ``budget`` [m]; the skyhooks'
    gain ``c_sky`` [N·s/m] per end and their velocity estimate ``fc`` [Hz], ``zeta`` as :class:`railsusp_nb.Skyhook`.
    ``budget`` must admit the local skyhook (be at least its larger end deflection), or ``ValueError`` says so with
    that deflection; ``coach_bound``'s range applies too."""
    __tracebackhide__ = True
    _checks.instance("params", params, CoachParams, "a CoachParams, e.g. railsusp_nb.MK3_COACH")
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    budget = _checks.positive("budget", budget, "m")
    local = ride_quality(params, Skyhook(c_sky, fc=fc, zeta=zeta), track)
    if not _within(local, budget):
        larger = max(local.defl_front, local.defl_rear)
        raise ValueError(f"budget = {budget!r} m is below the local skyhook's own larger end deflection; valid: "
                         f"budget >= {larger:.6g} m (c_sky = {c_sky:g} N*s/m)")
    law, modal = _modal(params, track, budget, c_sky, fc, zeta)
    return PreviewWorth(budget=budget, bound=coach_bound(params, track, budget),
                        blind=coach_bound(params, track, budget, preview=False), local=local, modal=modal,
                        modal_controller=law)
