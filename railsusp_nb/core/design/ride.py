"""Ride quality of a design point: the three r.m.s. figures the paper reports (Tables 2 and 3), optionally with the
body acceleration frequency-weighted for comfort (EN 12299, :mod:`railsusp_nb.core.comfort.weightings`), and the peak
deflection on the gradient transition.

**Why a design point is fast.** A skyhook loop is affine in its gain: the law's output scales with c_sky and no
law has an algebraic loop (the ideal law measures ż_v, which has no feedthrough; the practical filter and the
actuator lag are strictly proper), so in track-relative coordinates A(c) = A₀ + c·(A₁ − A₀), and likewise g and
the output rows. The two loops at c = 0 and c = 1 are built once per (vehicle, f_c, ζ, actuator) by the general
interconnection; a new gain then costs two small matrix sums, one balanced real Schur decomposition
(:func:`railsusp_nb.core.systems.lyapunov.schur`) and one triangular Sylvester solve
(:func:`railsusp_nb.core.systems.lyapunov.lyapunov_variances`) — no model assembly, no validation of
matrices already checked.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..comfort import weighted_system, weighting_name as _weighting_name
from ..control import Controller, Skyhook, close_loop, unstable_loop
from ..random import stationary_rms, track_relative
from ..systems import (LinearModel, NotStableError, lyapunov_variances, max_time_step, refuse_unstable, schur,
                       simulate)
from ..threads import single_threaded
from ..units import RmsDisplay
from ..vehicle import CoachParams, GradientTransition, RandomTrack, VehicleParams, checked_transition, quarter_car
from .coach_ride import CoachRideQuality, coach_ride_quality, gradient_entry

__all__ = ["RideQuality", "ride_quality", "gradient_peak", "SkyhookDesign", "skyhook_design", "RIDE_OUTPUTS"]

#: The outputs of a ride-quality figure: body acceleration, secondary deflection, actuator force.
RIDE_OUTPUTS = ("zdd_v", "defl", "f_act")


@dataclass(frozen=True)
class RideQuality(RmsDisplay):
    """Stationary r.m.s. on a random track: body acceleration ``acc`` [m/s²], secondary suspension deflection
    ``defl`` = z_v − z_b [m] and actuator force ``force`` [N] (0 for the passive vehicle). ``weighting`` names the
    frequency weighting of ``acc`` (``None``: unweighted, as in the paper; e.g. ``"Wb"``, EN 12299); the deflection
    and the force are never weighted."""

    acc: float
    defl: float
    force: float
    weighting: str | None = None


@dataclass(frozen=True)
class SkyhookDesign:
    """A skyhook loop around one vehicle as an affine function of the gain, in track-relative coordinates:
    ``A(c) = A0 + c dA``, ``g(c) = g0 + c dg``, rows ``C(c) = C0 + c dC`` of ``outputs`` (:data:`RIDE_OUTPUTS`)."""

    A0: np.ndarray
    dA: np.ndarray
    g0: np.ndarray
    dg: np.ndarray
    C0: np.ndarray
    dC: np.ndarray
    outputs: tuple[str, ...]


def _relative_rows(system: LinearModel, outputs: tuple[str, ...]) -> tuple[np.ndarray, ...]:
    rel = track_relative(system)
    return rel.A, rel.g, rel.C[[rel.outputs.index(n) for n in outputs]]


@single_threaded
@functools.lru_cache(maxsize=256)
def skyhook_design(params: VehicleParams, fc: float | None, zeta: float, actuator_hz: float | None
                   ) -> SkyhookDesign:
    """The affine form of ``close_loop(quarter_car(params), Skyhook(c, fc, zeta, actuator_hz))`` in c (module
    docstring), from the loops at c = 0 and c = 1. Cached: a slider or a sweep asks for the same structure again."""
    plant = quarter_car(params)
    (A0, g0, C0), (A1, g1, C1) = (_relative_rows(close_loop(plant, Skyhook(c, fc, zeta, actuator_hz)), RIDE_OUTPUTS)
                                  for c in (0.0, 1.0))
    arrays = [A0, A1 - A0, g0, g1 - g0, C0, C1 - C0]
    for array in arrays:
        array.setflags(write=False)
    return SkyhookDesign(*arrays, outputs=RIDE_OUTPUTS)


def _skyhook_rms(params: VehicleParams, controller: Skyhook, track: RandomTrack) -> np.ndarray:
    design = skyhook_design(params, controller.fc, controller.zeta, controller.actuator_hz)
    c = controller.c_sky
    A = design.A0 + c * design.dA
    T, Z, real, imag, balance = schur(A, balance=True)
    try:
        refuse_unstable(real, imag, np.abs(A).max())
    except NotStableError as exc:
        raise unstable_loop(controller, exc) from None
    return lyapunov_variances(T, Z, (design.g0 + c * design.dg) / balance, (design.C0 + c * design.dC) * balance,
                              track.intensity)


@single_threaded
def ride_quality(params: VehicleParams | CoachParams, controller: Controller | None = None,
                 track: RandomTrack = RandomTrack(), weighting: str | None = None
                 ) -> RideQuality | CoachRideQuality:
    """Ride quality of the quarter car with ``params`` under ``controller`` (``None`` = passive; any controller
    that :func:`railsusp_nb.close_loop` accepts) on ``track``, by covariance analysis: exact, no sampling. For a
    whole coach (:class:`railsusp_nb.CoachParams`) it is every position's, a :class:`railsusp_nb.CoachRideQuality`
    (:func:`railsusp_nb.core.design.coach_ride.coach_ride_quality`: the centre and both ends, exact wheelbase delays).

    ``weighting=None`` gives the paper's unweighted body acceleration. A weighting name (``"Wb"``: EN 12299
    vertical comfort; see :data:`railsusp_nb.WEIGHTINGS`, or ``"sperling"`` for Sperling's B) gives the r.m.s. of
    the **weighted** body acceleration in ``acc``, exactly: the weighting filter is connected in series to the
    output z̈_v (:func:`railsusp_nb.weighted_system`) and the enlarged system is solved like any other.
    Raises ``TypeError`` for a wrong kind of argument, ``ValueError`` for a bad weighting name and
    :class:`railsusp_nb.NotStableError` for an unstable loop.

    >>> import railsusp_nb as rs
    >>> ride = rs.ride_quality(rs.MK3, rs.Skyhook(30e3), rs.RandomTrack(2.5e-7, 31.0))
    >>> print(f"{ride.acc_pct_g:.3f} %g, {ride.defl_mm:.2f} mm, {ride.force_kN:.3f} kN")
    0.878 %g, 8.29 mm, 0.718 kN
    """
    __tracebackhide__ = True
    if isinstance(params, CoachParams):
        return coach_ride_quality(params, controller, track, weighting)
    _checks.instance("params", params, VehicleParams, "a VehicleParams, e.g. railsusp_nb.MK3 (or a CoachParams, "
                     "e.g. railsusp_nb.MK3_COACH)")
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    if controller is not None:
        _checks.instance("controller", controller, Controller, "None (passive) or a controller, e.g. "
                         "railsusp_nb.Skyhook(30e3)")
    if weighting is None and type(controller) is Skyhook:   # the hot path of sliders: affine in the gain
        acc, defl, force = np.sqrt(_skyhook_rms(params, controller, track)).tolist()
        return RideQuality(acc=acc, defl=defl, force=force)
    plant = quarter_car(params)
    system = plant if controller is None else close_loop(plant, controller)
    if weighting is None:
        rms = stationary_rms(system, track, RIDE_OUTPUTS)
        return RideQuality(acc=rms["zdd_v"], defl=rms["defl"], force=rms["f_act"])
    weighting = _weighting_name(weighting)
    weighted = weighted_system(system, weighting, "zdd_v")
    acc = weighted.outputs[-1]
    # deflection and force from the unweighted system (the enlarged solve agrees only to its round-off, ~1e-8
    # relative with an actuator's force state beside the filter's 100 Hz poles); equal to weighting=None to ~1e-13
    rms = stationary_rms(system, track, ("defl", "f_act"))
    return RideQuality(acc=stationary_rms(weighted, track, acc)[acc], defl=rms["defl"], force=rms["f_act"],
                       weighting=weighting)


@single_threaded
def gradient_peak(params: VehicleParams | CoachParams, controller: Controller | None = None,
                  track: RandomTrack = RandomTrack(), transition: GradientTransition = GradientTransition()) -> float:
    """Largest |z_v − z_b| [m] on the gradient ``transition`` at the speed of ``track`` [m/s], from rest, on the
    run's grid (:meth:`railsusp_nb.GradientTransition.grid` of the system's
    :func:`railsusp_nb.core.systems.max_time_step`) — the figure :func:`railsusp_nb.sweep` reports as
    ``gradient_peak``, on the same grid, so that the two agree to round-off. Takes any controller. For a whole
    coach (:class:`railsusp_nb.CoachParams`) the larger of its two ends' secondary deflections on the entry, which
    reaches the front bogie first (:func:`railsusp_nb.gradient_entry` has both ends' time histories). Raises
    ``TypeError``/``ValueError`` for a bad argument (a horizon that ends on the ramp included) and
    :class:`railsusp_nb.NotStableError` for an unstable closed loop."""
    __tracebackhide__ = True
    if isinstance(params, CoachParams):
        entry = gradient_entry(params, controller, track, transition)
        return float(max(np.abs(entry["defl_front"]).max(), np.abs(entry["defl_rear"]).max()))
    _checks.instance("params", params, VehicleParams, "a VehicleParams, e.g. railsusp_nb.MK3")
    _checks.instance("track", track, RandomTrack, "a RandomTrack (its speed is the speed on the gradient)")
    checked_transition(transition).checked_horizon(track.speed)
    plant = quarter_car(params)
    system = plant if controller is None else close_loop(plant, controller)
    t = transition.grid(max_time_step(system))
    return float(np.abs(simulate(system, t, transition.velocity(t, track.speed))["defl"]).max())
