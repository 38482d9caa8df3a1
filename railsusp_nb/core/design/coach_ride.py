"""Ride quality of a whole coach in side view: the body acceleration at its centre and on the floor above each bogie,
the secondary deflection and actuator force at each end, exact with the wheelbase delays; and the gradient entry,
which reaches the front bogie first.

A quarter car has one body point; a coach has a ride at every point of its floor, z̈_c + x θ̈, and its ends ride
worse than its centre (pitch adds to bounce there). :func:`coach_ride_quality` reports the three points and both
ends, by the closed form of :mod:`railsusp_nb.core.random.delayed` at the track's speed (no sampling, no Padé).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..comfort import weighted_rms, weighting_name as _weighting_name
from ..control import Controller, close_loop
from ..random import stationary_rms
from ..systems import LinearModel, Response, delay_step, max_time_step, simulate, wheelset_delays
from ..threads import single_threaded
from ..units import display_property
from ..vehicle import CoachParams, GradientTransition, RandomTrack, checked_transition, coach

__all__ = ["CoachRideQuality", "coach_ride_quality", "gradient_entry", "POSITIONS"]

#: Where a coach's ride is reported: the body acceleration output at each point of the floor.
POSITIONS = {"centre": "zdd_c", "front": "zdd_front", "rear": "zdd_rear"}
_ENDS = ("front", "rear")


@dataclass(frozen=True)
class CoachRideQuality:
    """Stationary r.m.s. of a coach on a random track, SI units: body acceleration at the centre and on the floor
    above each bogie (``acc_centre``, ``acc_front``, ``acc_rear`` [m/s²], weighted by ``weighting`` if it is not
    ``None``, e.g. ``"Wb"``, EN 12299), secondary deflection at each end (``defl_front``, ``defl_rear`` [m]: body
    point minus bogie centre) and actuator force at each end (``force_front``, ``force_rear`` [N], 0 for the
    passive coach). Display units: ``acc_centre_pct_g`` …, ``defl_front_mm`` …, ``force_front_kN`` …"""

    acc_centre: float
    acc_front: float
    acc_rear: float
    defl_front: float
    defl_rear: float
    force_front: float
    force_rear: float
    weighting: str | None = None

    acc_centre_pct_g = display_property("acc_centre", "%g")
    acc_front_pct_g = display_property("acc_front", "%g")
    acc_rear_pct_g = display_property("acc_rear", "%g")
    defl_front_mm = display_property("defl_front", "mm")
    defl_rear_mm = display_property("defl_rear", "mm")
    force_front_kN = display_property("force_front", "kN")
    force_rear_kN = display_property("force_rear", "kN")

    @property
    def worst(self) -> str:
        """The position (``"centre"``, ``"front"`` or ``"rear"``) with the largest acceleration."""
        return max(POSITIONS, key=lambda position: getattr(self, f"acc_{position}"))


def _system(params: CoachParams, controller: Controller | None) -> LinearModel:
    __tracebackhide__ = True
    _checks.instance("params", params, CoachParams, "a CoachParams, e.g. railsusp_nb.MK3_COACH")
    if controller is not None:
        _checks.instance("controller", controller, Controller, "None (passive) or a controller, e.g. "
                         "railsusp_nb.Skyhook(30e3) or railsusp_nb.ModalSkyhook(30e3, 2e6)")
    plant = coach(params)
    return plant if controller is None else close_loop(plant, controller)


@single_threaded
def coach_ride_quality(params: CoachParams, controller: Controller | None = None,
                       track: RandomTrack = RandomTrack(), weighting: str | None = None) -> CoachRideQuality:
    """Ride quality of the coach ``params`` under ``controller`` (``None`` = passive; e.g.
    :class:`railsusp_nb.Skyhook`, local at each bogie, or :class:`railsusp_nb.ModalSkyhook`) on ``track``, with the
    wheelbase delays of ``track.speed`` applied exactly (:func:`railsusp_nb.stationary_rms`). ``weighting`` as
    :func:`railsusp_nb.ride_quality`: the accelerations at the three points weighted, each exactly (the filter in
    series with that output), deflections and forces never. What :func:`railsusp_nb.ride_quality` returns for a
    :class:`railsusp_nb.CoachParams`."""
    __tracebackhide__ = True
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    system = _system(params, controller)
    names = tuple(POSITIONS.values()) + tuple(f"defl_{end}" for end in _ENDS) + tuple(f"f_act_{end}" for end in _ENDS)
    if weighting is None:
        rms = stationary_rms(system, track, names)
    else:
        weighting = _weighting_name(weighting)
        rms = stationary_rms(system, track, names[3:])
        rms.update({name: weighted_rms(system, track, weighting, name) for name in names[:3]})
    return CoachRideQuality(*(rms[name] for name in names), weighting=weighting)


@single_threaded
def gradient_entry(params: CoachParams, controller: Controller | None = None, track: RandomTrack = RandomTrack(),
                   transition: GradientTransition = GradientTransition()) -> Response:
    """The coach ``params`` under ``controller`` entering the gradient ``transition`` (from t = 0 at the leading
    wheelset) at the speed of ``track`` [m/s], from rest, for at least its horizon: every wheelset meets the
    transition its delay later, so the front bogie climbs first and the body pitches on the way. The horizon must
    let the last wheelset finish the transition, its delay plus the ramp time |gradient| V / accel_limit (a slow
    train reaches the gradient with its rear bogie long after the front:
    :meth:`railsusp_nb.GradientTransition.checked_horizon`). Simulated exactly (:func:`railsusp_nb.simulate`) on the
    largest step of at most :meth:`railsusp_nb.GradientTransition.step` on which every delay is whole."""
    __tracebackhide__ = True
    _checks.instance("track", track, RandomTrack, "a RandomTrack (its speed is the speed on the gradient)")
    system = _system(params, controller)
    horizon = checked_transition(transition).checked_horizon(
        track.speed, float(wheelset_delays(system, track.speed).max()))
    dt = delay_step(system, track.speed, transition.step(max_time_step(system)))
    # the grid covers the horizon: a step that divides every delay need not divide the horizon too
    t = dt * np.arange(math.ceil(horizon / dt - 1e-9) + 1)
    return simulate(system, t, transition.velocity(t, track.speed), speed=track.speed)
