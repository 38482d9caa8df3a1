"""The stability limit of a family of controllers: the largest gain for which the closed loop still decays."""

from __future__ import annotations

import math
from collections.abc import Callable

from .. import _checks
from ..control import Controller, close_loop
from ..systems import NotStableError
from ..threads import single_threaded
from ..vehicle import VehicleParams, quarter_car

__all__ = ["stability_limit"]


@single_threaded
def stability_limit(params: VehicleParams, controller_of_gain: Callable[[float], Controller],
                    upper: float = 1e7, rtol: float = 1e-9) -> float:
    """Largest gain c [N·s/m] for which ``close_loop(quarter_car(params), controller_of_gain(c))`` is
    asymptotically stable, by bisection between 0 (which must be stable) and ``upper``; ``math.inf`` if the loop is
    still stable at ``upper``. Stability is :func:`railsusp_nb.close_loop`'s test (the package's one margin).
    Assumes one stability boundary in (0, upper): the loop is stable below it and unstable above.

    ``rtol`` is the relative width of the final bracket (1e-12 <= rtol <= 1e-2).

    >>> import railsusp_nb as rs
    >>> limit = rs.stability_limit(rs.MK3, lambda c: rs.Skyhook(c, fc=0.1, zeta=0.7), rtol=1e-6)
    >>> print(f"{limit / 1e3:.0f} kN s/m")
    803 kN s/m
    """
    __tracebackhide__ = True
    _checks.instance("params", params, VehicleParams, "a VehicleParams, e.g. railsusp_nb.MK3")
    if not callable(controller_of_gain):
        raise TypeError(f"controller_of_gain = {controller_of_gain!r:.80} is not callable; valid: a function of "
                        "the gain [N*s/m] returning a controller, e.g. lambda c: railsusp_nb.Skyhook(c)")
    upper = _checks.within("upper", upper, 0.0, 1e8, "N*s/m (the largest gain of railsusp_nb.Skyhook)")
    if upper == 0.0:
        raise ValueError("upper = 0.0 N*s/m is out of range; valid range: 0 < upper <= 1e8 N*s/m")
    rtol = _checks.within("rtol", rtol, 1e-12, 1e-2)
    plant = quarter_car(params)

    def controller(c: float) -> Controller:
        __tracebackhide__ = True
        made = controller_of_gain(c)
        if not isinstance(made, Controller):
            raise TypeError(f"controller_of_gain({c:g}) returned {made!r:.60}, a {type(made).__name__}; valid: a "
                            "controller, e.g. lambda c: railsusp_nb.Skyhook(c)")
        return made

    def stable(c: float) -> bool:
        try:
            close_loop(plant, controller(c))
        except NotStableError:
            return False
        return True

    if not stable(0.0):
        raise NotStableError(f"controller_of_gain(0) = {controller(0.0)!r:.120} is already unstable, so there is no "
                             "stability limit to find; valid: a family whose loop is stable at gain 0")
    if stable(upper):
        return math.inf
    lo, hi = 0.0, upper
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return lo
