"""Trade-off fronts on the (r.m.s. deflection, r.m.s. acceleration) plane — the H2 bound and the skyhook families —
and the headline: how many times lower the bound's acceleration is than a reference design's at its deflection.

**The bound's front** is the set of :func:`railsusp_nb.h2_bound` designs over a range of deflection budgets. It is
strictly decreasing and convex in mean-square coordinates (E[z̈²] against E[defl²] has slope −q, and q falls as
the budget grows: :mod:`railsusp_nb.core.control.lq`), so a chord between two of its points lies above it: linear
interpolation in mean squares is a *conservative* estimate of the bound between computed points.

**Skyhook fronts** are the curves one skyhook family traces as c_sky varies (:func:`railsusp_nb.sweep`; point by
point with :func:`railsusp_nb.ride_quality` for a weighted acceleration). SI units; no plotting here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..control import Skyhook
from ..design import ride_quality, stable_points, sweep
from ..systems import NotStableError
from ..threads import single_threaded
from ..units import RmsDisplay
from ..vehicle import RandomTrack, VehicleParams
from .optimal import Bound, bound_arguments, checked_budgets, h2_bound, solve_bound

__all__ = ["BoundFront", "bound_front", "SkyhookFront", "skyhook_front", "SKYHOOK_FAMILIES", "skyhook_fronts",
           "Headline", "headline", "REFERENCE_SKYHOOK"]

#: The paper's design point: practical skyhook, 30 kN·s/m, f_c = 0.1 Hz, ζ = 0.7.
REFERENCE_SKYHOOK = Skyhook(30e3, 0.1, 0.7)

#: Skyhook families drawn beside the bound: (label, f_c [Hz] or None for the ideal law, actuator bandwidth [Hz] or
#: None for an ideal actuator).
SKYHOOK_FAMILIES = (
    ("ideal skyhook", None, None),
    ("practical, f_c = 0.05 Hz", 0.05, None),
    ("practical, f_c = 0.1 Hz", 0.1, None),
    ("practical, f_c = 0.2 Hz", 0.2, None),
    ("practical, f_c = 0.5 Hz", 0.5, None),
    ("practical 0.1 Hz, actuator lag 10 Hz", 0.1, 10.0),
    ("practical 0.1 Hz, actuator lag 3 Hz", 0.1, 3.0),
)


@dataclass(frozen=True, eq=False)
class BoundFront(RmsDisplay):
    """The bound at each deflection budget ``budget`` [m]: r.m.s. ``defl`` [m] (the budget where it binds, below it
    where the force budget binds alone), ``acc`` [m/s²] (weighted by ``weighting`` if set), ``acc_unweighted``,
    ``force`` [N], multipliers ``q``, ``r``; ``force_rms`` the force budget [N] or None; ``active`` the budgets that
    bind at each point (:attr:`railsusp_nb.Bound.active`: a budget not named does not bind there)."""

    budget: np.ndarray
    defl: np.ndarray
    acc: np.ndarray
    acc_unweighted: np.ndarray
    force: np.ndarray
    q: np.ndarray
    r: np.ndarray
    weighting: str | None
    force_rms: float | None
    active: tuple[tuple[str, ...], ...] = ()


@single_threaded
def bound_front(params: VehicleParams, track: RandomTrack, defl_rms: object, force_rms: float | None = None,
                weighting: str | None = None) -> BoundFront:
    """:func:`railsusp_nb.h2_bound` at every deflection budget of ``defl_rms`` [m] (a 1-D array of finite values
    > 0 in :func:`railsusp_nb.h2_bound`'s range; a scalar counts as one budget, as everywhere in the package), each
    solve started from the previous point's multipliers. Every budget is checked before the first solve."""
    __tracebackhide__ = True
    weighting = bound_arguments(params, track, weighting)
    d = _checks.array("defl_rms", defl_rms, minimum=0.0, strict=True, unit="m")
    checked = [checked_budgets(params, track, float(value), force_rms, weighting) for value in d]
    rows, active, start = [], [], None
    for budgets in checked:
        b = solve_bound(params, track, budgets, weighting, start)
        start = np.array([b.q] + ([b.r] if "force" in budgets else []))
        rows.append((b.defl, b.acc, b.acc_unweighted, b.force, b.q, b.r))
        active.append(b.active)
    t = np.array(rows)
    return BoundFront(budget=d, defl=t[:, 0], acc=t[:, 1], acc_unweighted=t[:, 2], force=t[:, 3], q=t[:, 4],
                      r=t[:, 5], weighting=weighting, force_rms=None if force_rms is None else float(force_rms),
                      active=tuple(active))


@dataclass(frozen=True, eq=False)
class SkyhookFront(RmsDisplay):
    """One skyhook family over ``c_sky`` [N·s/m]: r.m.s. ``acc`` [m/s², weighted by ``weighting`` if set], ``defl``
    [m], ``force`` [N]; ``stable`` False (and NaN values) where the loop is unstable."""

    label: str
    fc: float | None
    actuator_hz: float | None
    c_sky: np.ndarray
    acc: np.ndarray
    defl: np.ndarray
    force: np.ndarray
    stable: np.ndarray
    weighting: str | None


@single_threaded
def skyhook_front(params: VehicleParams, track: RandomTrack, c_sky: object, fc: float | None = None,
                  zeta: float = 0.7, actuator_hz: float | None = None, weighting: str | None = None,
                  label: str = "") -> SkyhookFront:
    """The family ``Skyhook(c, fc, zeta, actuator_hz)`` for every c in ``c_sky`` [N·s/m], named ``label`` (a string,
    for a legend)."""
    __tracebackhide__ = True
    weighting = bound_arguments(params, track, weighting)
    _checks.instance("label", label, str, "a string, e.g. 'practical, f_c = 0.1 Hz'")
    if weighting is None:
        s = sweep(params, track, c_sky, None if fc is None else [fc], zeta, actuator_hz=actuator_hz)
        return SkyhookFront(label=label, fc=fc, actuator_hz=actuator_hz, c_sky=s.c_sky, acc=s.acc, defl=s.defl,
                            force=s.force, stable=s.stable, weighting=None)
    gains = _checks.array("c_sky", c_sky, minimum=0.0, unit="N*s/m")

    def figures(c: float) -> tuple[float, float, float]:
        rq = ride_quality(params, Skyhook(float(c), fc, zeta, actuator_hz), track, weighting)
        return rq.acc, rq.defl, rq.force

    stable, t = stable_points(gains, figures, 3)
    return SkyhookFront(label=label, fc=fc, actuator_hz=actuator_hz, c_sky=gains, acc=t[:, 0], defl=t[:, 1],
                        force=t[:, 2], stable=stable, weighting=weighting)


@single_threaded
def skyhook_fronts(params: VehicleParams, track: RandomTrack, c_sky: object = np.linspace(0.0, 200e3, 41),
                   weighting: str | None = None) -> list[SkyhookFront]:
    """Every family of :data:`SKYHOOK_FAMILIES` over ``c_sky`` [N·s/m] (ζ = 0.7)."""
    return [skyhook_front(params, track, c_sky, fc, 0.7, lag, weighting, label) for label, fc, lag in SKYHOOK_FAMILIES]


@dataclass(frozen=True, eq=False)
class Headline(RmsDisplay):
    """The bound at a reference design's deflection: the reference ``name`` and its r.m.s. ``acc`` [m/s²], ``defl``
    [m], ``force`` [N]; ``bound`` (no force budget; for a weighted acceleration the unweighted bound's force as
    budget), ``ratio`` = reference acc / bound acc; ``bound_equal_force``, ``ratio_equal_force``: the same with the
    reference's force as the budget (None for the passive vehicle, which uses none)."""

    name: str
    weighting: str | None
    acc: float
    defl: float
    force: float
    bound: Bound
    ratio: float
    bound_equal_force: Bound | None
    ratio_equal_force: float | None


@single_threaded
def headline(params: VehicleParams, track: RandomTrack, weighting: str | None = None,
             skyhook: Skyhook = REFERENCE_SKYHOOK) -> tuple[Headline, Headline]:
    """The headline at the passive vehicle's deflection and at ``skyhook``'s: how many times lower the bound's
    acceleration is than the reference's at the same deflection. With ``weighting`` (e.g. "Wb") the weighted
    accelerations are compared, and the weighted bound — singular without a force budget — gets the force the
    unweighted bound uses at that deflection. ``skyhook`` must use force (c_sky > 0) and stabilise the loop;
    ``ValueError`` (:class:`railsusp_nb.NotStableError`) naming it otherwise."""
    __tracebackhide__ = True
    weighting = bound_arguments(params, track, weighting)
    _checks.instance("skyhook", skyhook, Skyhook, "a Skyhook, e.g. railsusp_nb.Skyhook(30e3)")
    if skyhook.c_sky == 0.0:
        raise ValueError(f"skyhook = {skyhook!r} has c_sky = 0: the reference skyhook then uses no force and is the "
                         "passive vehicle, with no force to hold the bound to; valid: a skyhook with c_sky > 0 N*s/m, "
                         "e.g. railsusp_nb.Skyhook(30e3)")
    rows = []
    for name, controller in (("passive", None), (f"skyhook {skyhook.c_sky / 1e3:g} kN·s/m", skyhook)):
        try:
            ref = ride_quality(params, controller, track, weighting)
        except NotStableError as error:
            if controller is None:
                raise
            raise NotStableError(f"skyhook = {skyhook!r:.200} is no stabilising reference: {error}") from None
        plain = h2_bound(params, track, ref.defl)
        b = plain if weighting is None else h2_bound(params, track, ref.defl, plain.force, weighting)
        equal = None if controller is None else h2_bound(params, track, ref.defl, ref.force, weighting)
        rows.append(Headline(name=name, weighting=weighting, acc=ref.acc, defl=ref.defl, force=ref.force, bound=b,
                             ratio=ref.acc / b.acc, bound_equal_force=equal,
                             ratio_equal_force=None if equal is None else ref.acc / equal.acc))
    return rows[0], rows[1]
