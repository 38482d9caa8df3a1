"""What a nonlinear suspension is made of: the semi-active skyhook damper (:class:`SemiActiveSkyhook`) and the
limits of an actuator and of the suspension's travel (:class:`Limits`).

A semi-active damper only dissipates: its force is −c(t)(ż_v − ż_b) with c_min <= c(t) <= c_max, so it can push
the body in the skyhook's direction only while the suspension moves the right way. Two laws choose c(t):

* ``"on-off"`` (Karnopp): c_max when ż_v (ż_v − ż_b) > 0, c_min otherwise — the force jumps where ż_v = 0;
* ``"clipped"``: the skyhook force −c_sky ż_v where the damper can give it, else the nearest force it can give,
  i.e. the median of −c_sky ż_v, −c_min (ż_v − ż_b) and −c_max (ż_v − ż_b) — continuous.

ż_v is the ideal body velocity (``fc=None``) or the practical estimate of :class:`railsusp_nb.Skyhook` (the body
acceleration through an integrator and a second-order high pass, cut-off ``fc``, damping ratio ``zeta``). On a
coach the law is local at each end, ``c_sky``, ``c_min`` and ``c_max`` the vehicle's totals shared equally, as
:class:`railsusp_nb.Skyhook` shares its gain.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import _checks
from ..control import Skyhook

__all__ = ["SemiActiveSkyhook", "Limits", "SEMI_ACTIVE_LAWS", "MAX_DAMPING"]

#: The laws of a semi-active skyhook.
SEMI_ACTIVE_LAWS = ("clipped", "on-off")
#: The largest damping coefficient accepted [N·s/m] (the range of :class:`railsusp_nb.Skyhook`'s gain).
MAX_DAMPING = 1e8


@dataclass(frozen=True)
class SemiActiveSkyhook:
    """A semi-active damper in parallel with the air spring, between body and bogie, run by a skyhook law.

    ``c_sky`` [N·s/m] the skyhook gain the law tries to follow (> 0), ``c_min`` <= ``c_max`` [N·s/m] the range of
    the damper's coefficient (``c_min`` may be 0), ``law`` one of :data:`SEMI_ACTIVE_LAWS` (module docstring),
    ``fc`` [Hz] and ``zeta`` the practical velocity estimate as in :class:`railsusp_nb.Skyhook` (``fc=None``: the
    ideal body velocity). Valid ranges: 0 < c_sky <= 1e8, 0 <= c_min <= c_max <= 1e8 N·s/m, fc and zeta as
    :class:`railsusp_nb.Skyhook`'s. Simulated by :func:`railsusp_nb.simulate_nonlinear`."""

    c_sky: float
    c_min: float
    c_max: float
    law: str = "clipped"
    fc: float | None = None
    zeta: float = 0.7

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        unit = "N*s/m"
        object.__setattr__(self, "c_sky", _checks.within("c_sky", self.c_sky, 0.0, MAX_DAMPING, unit))
        if self.c_sky == 0.0:
            raise ValueError(f"c_sky = {self.c_sky!r} is out of range; valid range: 0 < c_sky <= {MAX_DAMPING:g} "
                             f"{unit} (a law without a skyhook gain asks for no force)")
        object.__setattr__(self, "c_min", _checks.within("c_min", self.c_min, 0.0, MAX_DAMPING, unit))
        object.__setattr__(self, "c_max", _checks.within("c_max", self.c_max, 0.0, MAX_DAMPING, unit))
        if self.c_min > self.c_max:
            raise ValueError(f"c_min = {self.c_min!r} is above c_max = {self.c_max!r}; valid range: 0 <= c_min <= "
                             f"c_max <= {MAX_DAMPING:g} {unit}")
        object.__setattr__(self, "law", _checks.choice("law", self.law, SEMI_ACTIVE_LAWS, "semi-active law"))
        estimate = Skyhook(self.c_sky, self.fc, self.zeta)        # the one check of fc and zeta
        object.__setattr__(self, "fc", estimate.fc)
        object.__setattr__(self, "zeta", estimate.zeta)

    @property
    def ideal(self) -> bool:
        """True if the law uses the ideal body velocity (``fc`` None)."""
        return self.fc is None

    @property
    def passive(self) -> bool:
        """True if the damper cannot vary (c_min = c_max): a passive damper whatever the law."""
        return self.c_min == self.c_max

    def estimator(self) -> Skyhook:
        """The skyhook whose velocity (ideal, or the practical estimate) the law reads, with its gain."""
        return Skyhook(self.c_sky, self.fc, self.zeta)


@dataclass(frozen=True)
class Limits:
    """The limits of a suspension: ``force`` [N] the actuator's force limit ±F_max (an active controller's force
    is clipped to it), ``stroke`` [m] the free travel ±s of the secondary suspension, beyond which a bump stop of
    stiffness ``bump_stiffness`` [N/m] acts between body and bogie. ``None``: no such limit. Valid ranges:
    0 < force <= 1e7 N, 0 < stroke <= 1 m, 0 < bump_stiffness <= 1e10 N/m; a stroke needs a stiffness and a
    stiffness a stroke."""

    force: float | None = None
    stroke: float | None = None
    bump_stiffness: float | None = None

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        for name, high, unit in (("force", 1e7, "N"), ("stroke", 1.0, "m"), ("bump_stiffness", 1e10, "N/m")):
            value = getattr(self, name)
            if value is not None:
                x = _checks.within(name, value, 0.0, high, unit + " (or None: no limit)")
                if x == 0.0:
                    raise ValueError(f"{name} = {value!r} is out of range; valid range: 0 < {name} <= {high:g} "
                                     f"{unit} (or None: no limit)")
                object.__setattr__(self, name, x)
        if (self.stroke is None) != (self.bump_stiffness is None):
            given, missing = ("stroke", "bump_stiffness") if self.bump_stiffness is None else ("bump_stiffness",
                                                                                                "stroke")
            raise ValueError(f"{given} = {getattr(self, given)!r} is given without {missing}; valid: both (a bump "
                             f"stop's free travel and its stiffness) or neither")
