"""Experiments on the paper's own claims, run on our derived model: the step test (§2, Figures 3–6), the
gradient transition (§2, §3), and the best gain (§3, "30 kN·s/m gives the best outcome") read two ways — the gain
that minimises one r.m.s. figure, and the workbook's one design rule, the least acceleration within the passive
vehicle's budgets (:func:`budget_best_gain`, which chapters 05, 06 and 07 all quote)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from ..core import _checks
from ..core.control import Skyhook, close_loop
from ..core.design import DesignPoint, RideQuality, best_gain, design_point, ride_quality, stability_limit, sweep
from ..core.systems import NotStableError, simulate
from ..core.vehicle import MK3, RandomTrack, VehicleParams, gradient_velocity, quarter_car, step_velocity, time_grid
from .printed import PAPER_OPERATING_POINT as P

__all__ = ["GainOptimum", "optimum_gain", "budget_best_gain", "StepResult", "step_test", "GradientResult",
           "gradient_test"]


def _track(track: object) -> RandomTrack:
    __tracebackhide__ = True
    return _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")


def budget_best_gain(params: VehicleParams = MK3, track: RandomTrack = RandomTrack(), fc: float | None = 0.1,
                     zeta: float = 0.7, c_max: float = 300e3, sigmas: float = 3.0) -> DesignPoint:
    """The best skyhook gain by the workbook's one design rule (:func:`railsusp_nb.best_gain`): the least r.m.s.
    body acceleration on the 1 kN·s/m grid from 0 to ``c_max`` [N·s/m] at the cut-off ``fc`` [Hz], with the r.m.s.
    secondary deflection and the worst excursion (gradient peak + ``sigmas`` σ) no larger than the passive
    vehicle's — the active suspension needs no more travel than the passive one it replaces. Chapter 05 derives
    the rule, chapter 07 applies it to slow actuators and the audit (chapter 06) judges the paper's claim by it."""
    __tracebackhide__ = True
    track = _track(track)
    c_max = _checks.within("c_max", c_max, 1e3, 1e7, "N*s/m")
    passive = design_point(sweep(params, track, c_sky=[0.0], fc=[fc], zeta=zeta), 0)
    result = sweep(params, track, c_sky=np.arange(0.0, c_max + 0.5e3, 1e3), fc=[fc], zeta=zeta)
    return best_gain(result, max_defl=passive.defl, max_travel=passive.travel(sigmas), sigmas=sigmas)


@dataclass(frozen=True)
class GainOptimum:
    """The skyhook gain ``c_sky`` [N·s/m] that minimises ``criterion`` over the searched range, its ``ride``, and
    the stability ``limit`` [N·s/m] of the law (``math.inf`` if stable over the whole range)."""

    criterion: str
    c_sky: float
    ride: RideQuality
    limit: float


def optimum_gain(params: VehicleParams = MK3, track: RandomTrack = RandomTrack(), fc: float | None = 0.1,
                 zeta: float = 0.7, criterion: str = "acc", c_range: tuple[float, float] = (1e3, 5e6)) -> GainOptimum:
    """The closed-loop skyhook gain in ``c_range`` [N·s/m] that minimises the r.m.s. ``criterion`` (``"acc"`` body
    acceleration or ``"defl"`` secondary deflection) of :func:`railsusp_nb.ride_quality`, by a bounded scalar
    search in log c_sky. The range is cut at 99.9 % of the :func:`railsusp_nb.stability_limit` of the law (the practical
    filter destabilises the body at high gain; near the limit every r.m.s. grows without bound).

    Checks the paper's claim that 30 kN·s/m "gives the best outcome". Assumes one minimum in the range (the sweep
    in notebook 06 shows it). (For the best gain by an explicit criterion over a sweep, with limits on deflection
    and travel, see :func:`railsusp_nb.best_gain`.)"""
    __tracebackhide__ = True
    track = _track(track)
    if criterion not in ("acc", "defl"):
        raise ValueError(f"criterion = {criterion!r} is not valid; valid: 'acc', 'defl'")
    c_range = _checks.sequence("c_range", c_range, "two gains (low, high) in N*s/m")
    if len(c_range) != 2:
        raise ValueError(f"c_range = {c_range!r} must hold two gains (low, high) in N*s/m")
    lo = _checks.positive("c_range[0]", c_range[0], "N*s/m")
    hi = _checks.positive("c_range[1]", c_range[1], "N*s/m")
    if not hi > lo:
        raise ValueError(f"c_range = {c_range!r} must be increasing")
    limit = stability_limit(params, lambda c: Skyhook(c, fc=fc, zeta=zeta), upper=hi)
    if limit <= lo:
        raise NotStableError(f"the loop is unstable from c = {limit:.6g} N*s/m, below c_range[0] = {lo!r}: no "
                             "stable gain to search")
    top = min(hi, 0.999 * limit)

    def cost(log_c: float) -> float:
        return getattr(ride_quality(params, Skyhook(10.0 ** log_c, fc=fc, zeta=zeta), track), criterion)

    found = optimize.minimize_scalar(cost, bounds=(math.log10(lo), math.log10(top)), method="bounded",
                                     options={"xatol": 1e-6})
    c = float(10.0 ** found.x)
    return GainOptimum(criterion=criterion, c_sky=c, ride=ride_quality(params, Skyhook(c, fc=fc, zeta=zeta), track),
                       limit=limit)


# --- deterministic tests of the paper's §2 and §3 ------------------------------------------------------------------

@dataclass(frozen=True)
class StepResult:
    """The paper's step test (Figures 3–6), simulated: the track ``rise`` [m], the settled (mean over the last 2 s)
    body and bogie displacements ``z_v``, ``z_b`` [m], the peak body displacement ``peak_z_v`` [m], and the largest
    |body acceleration| [m/s²] over the whole run (``peak_acc``) and over its last 2 s (``late_acc``)."""

    rise: float
    z_v: float
    z_b: float
    peak_z_v: float
    peak_acc: float
    late_acc: float


def step_test(params: VehicleParams = MK3, duration: float = 20.0, dt: float = 1e-3) -> StepResult:
    """The passive vehicle's response to the paper's track-velocity pulse, 0.2 m/s for 0.3 s from t = 1 s, over
    ``duration`` [s] at step ``dt`` [s] (exact zero-order hold)."""
    __tracebackhide__ = True
    duration = _checks.positive("duration", duration, "s")
    if duration < 10.0:
        raise ValueError(f"duration = {duration!r} s is out of range; valid range: >= 10 s (the body must settle)")
    t = time_grid(duration, dt)
    zd_t = step_velocity(t, height=P.step_height, duration=P.step_duration, start=1.0)
    r = simulate(quarter_car(params), t, zd_t)
    last = t >= t[-1] - 2.0
    return StepResult(rise=float(np.sum(zd_t[:-1]) * dt), z_v=float(r["z_v"][last].mean()),
                      z_b=float(r["z_b"][last].mean()), peak_z_v=float(r["z_v"].max()),
                      peak_acc=float(np.abs(r["zdd_v"]).max()), late_acc=float(np.abs(r["zdd_v"][last]).max()))


@dataclass(frozen=True)
class GradientResult:
    """Entering a gradient (paper §2, 1 % at 31 m/s, 0.2 m/s²): the settled (mean over the last 2 s) secondary
    deflection ``defl`` [m] and actuator force ``force`` [N], and the time ``ramp`` [s] the track's vertical
    velocity takes to reach gradient × speed."""

    defl: float
    force: float
    ramp: float


def gradient_test(params: VehicleParams = MK3, controller: object | None = None, duration: float = 60.0,
                  dt: float = 1e-3) -> GradientResult:
    """Simulated gradient transition of the quarter car under ``controller`` (``None`` = passive), with the
    paper's 1 % gradient, 31 m/s and acceleration limit 0.2 m/s² (:func:`railsusp_nb.gradient_velocity`). Checks
    the claim that the high-pass filter "minimise[s] the suspension deflection in deterministic input"."""
    __tracebackhide__ = True
    duration = _checks.positive("duration", duration, "s")
    if duration < 30.0:
        raise ValueError(f"duration = {duration!r} s is out of range; valid range: >= 30 s (the filter must settle)")
    t = time_grid(duration, dt)
    zd_t = gradient_velocity(t, gradient=P.gradient, speed=P.speed, accel_limit=P.accel_limit, start=1.0)
    plant = quarter_car(params)
    system = plant if controller is None else close_loop(plant, controller)
    r = simulate(system, t, zd_t)
    last = t >= t[-1] - 2.0
    return GradientResult(defl=float(r["defl"][last].mean()), force=float(r["f_act"][last].mean()),
                          ramp=P.gradient * P.speed / P.accel_limit)
