"""Parameters of the whole coach in side view (a rigid body in bounce and pitch, two bogies, four wheelsets), SI
units, and the two coaches of the workbook.

* :data:`MK3_COACH` — the paper's Table 4 (British Rail MK III coach, after Md Yusof 2010) read as **whole-vehicle
  totals**: the body mass is the body's (38 000 kg); the bogie mass, the air spring and the primary suspension are
  totals over the vehicle, shared equally by the two bogies and the four wheelsets (per bogie m_t/2 and k_az/2,
  k_sz/2, k_rz/2, c_rz/2; per wheelset k_pz/4, c_pz/4). This reading makes the rigid bounce of the side view (all
  rails moving together, no delay) *exactly* the paper's quarter car: the body rides on two air springs whose sum
  is the paper's, the two bogies of half the mass move together, and the four primaries add up to the paper's. The
  light bogie it implies (1 250 kg per bogie) is therefore the paper's, not a real MK III bogie. **Assumptions**
  (the paper gives no geometry): the MK III's bogie centres 16.0 m apart (l = 8.0 m), bogie wheelbase 2.6 m
  (a = 1.3 m); the body's pitch inertia that of a uniform 23.0 m body, m_b·L²/12; a bogie's that of a uniform bar
  over its wheelbase, (m_t/2)·(2a)²/12.
* :data:`MANCHESTER_BENCHMARK` — the Manchester benchmark passenger coach (Iwnicki 1998, "Manchester benchmarks for
  rail vehicle simulation", Vehicle System Dynamics 30(3–4), 295–313), reduced to the side view by doubling its
  per-side values: body 32 000 kg and 1.97e6 kg·m², bogie centres 19.0 m apart (l = 9.5 m), bogie 2 615 kg and
  1 476 kg·m², wheelbase 2.56 m (a = 1.28 m), a simple secondary per bogie of 0.86e6 N/m and 40e3 N·s/m, a primary
  per wheelset of 2.4e6 N/m and 8e3 N·s/m — the same numbers as the side-view set of the benchmark kept by the
  TTB-2D project (DanielCanteroNTNU/TTB-2D, ``TrainProp_Manchester_BenchMark.m``). **Assumptions**: rigid wheelsets
  on rigid rails follow the rail, so the benchmark's wheelset mass (1 813 kg) does not enter; its secondary is a
  plain spring ∥ damper (no air-spring volume dynamics); vertical values only (the benchmark is a 3-D vehicle).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from .. import _checks
from .params import MK3, RANGES as _VEHICLE_RANGES, VehicleParams

__all__ = ["CoachParams", "coach_from_quarter_car", "MK3_COACH", "MANCHESTER_BENCHMARK", "COACH_RANGES", "AIR_SPRING",
           "SIMPLE_SECONDARY"]

#: The parameters of each kind of secondary suspension (per bogie).
AIR_SPRING = ("k_az", "k_sz", "k_rz", "c_rz")
SIMPLE_SECONDARY = ("k_s", "c_s")

#: Valid range and unit of each parameter: the quarter car's ranges for the names they share, and as wide a range for
#: the rest (a pitch inertia from a small bogie to a long locomotive body; lever arms of any rail vehicle).
COACH_RANGES: dict[str, tuple[float, float, str]] = {
    **{name: _VEHICLE_RANGES[name] for name in ("m_b", "m_t", "k_az", "k_sz", "k_rz", "c_rz", "k_pz", "c_pz")},
    "J_b": (1.0, 1e9, "kg*m^2"), "J_t": (1.0, 1e7, "kg*m^2"), "l": (0.5, 50.0, "m"), "a": (0.2, 10.0, "m"),
    "k_s": (1.0, 1e10, "N/m"), "c_s": (1.0, 1e9, "N*s/m"),
}


@dataclass(frozen=True)
class CoachParams:
    """A coach in side view: rigid body, two identical bogies, four wheelsets on rigid rails, SI units; values are
    **per element** (per bogie for the secondary, per wheelset for the primary), each within :data:`COACH_RANGES`.

    Give either the four air-spring values (Oda–Nishimura air spring with a massless mid-point, as
    :class:`railsusp_nb.VehicleParams`; ``k_az`` may be 0) or the two simple-secondary values, not both.

    Attributes
    ----------
    m_b, J_b : float
        Body mass [kg] and pitch inertia about its centre [kg·m²].
    m_t, J_t : float
        Mass [kg] and pitch inertia [kg·m²] of one bogie.
    k_pz, c_pz : float
        Primary stiffness [N/m] and damping [N·s/m] of one wheelset.
    l : float
        Half the distance between the bogie centres [m]: bogies at x = ±l, front = +x.
    a : float
        Half the bogie wheelbase [m], a < l: wheelsets at x = l + a, l − a, −l + a, −l − a.
    k_az, k_sz, k_rz, c_rz : float or None
        Air spring of one bogie [N/m, N/m, N/m, N·s/m].
    k_s, c_s : float or None
        Simple secondary of one bogie [N/m, N·s/m].
    """

    m_b: float
    J_b: float
    m_t: float
    J_t: float
    k_pz: float
    c_pz: float
    l: float
    a: float
    k_az: float | None = None
    k_sz: float | None = None
    k_rz: float | None = None
    c_rz: float | None = None
    k_s: float | None = None
    c_s: float | None = None

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        given = {name for name in AIR_SPRING + SIMPLE_SECONDARY if getattr(self, name) is not None}
        if given not in (set(AIR_SPRING), set(SIMPLE_SECONDARY)):
            raise ValueError(f"secondary suspension: values given for {sorted(given)}; valid: all of "
                             f"{list(AIR_SPRING)} (air spring) or all of {list(SIMPLE_SECONDARY)} (simple secondary), "
                             "not a mix")
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            low, high, unit = COACH_RANGES[field.name]
            if value is None:
                if field.name in AIR_SPRING + SIMPLE_SECONDARY:   # the other kind of secondary: absent
                    continue
                raise TypeError(f"{field.name} = None is not a real number; valid range: {low:g} to {high:g} {unit} "
                                "(every coach has it; only the secondary's values of the other kind may be None)")
            # frozen: validated floats are written back through object.__setattr__
            object.__setattr__(self, field.name, _checks.within(field.name, value, low, high, unit))
        if not self.a < self.l:
            raise ValueError(f"a = {self.a!r} m is out of range; valid range: a < l = {self.l!r} m (a bogie's "
                             "wheelsets must not reach past the coach's centre)")

    @property
    def secondary(self) -> str:
        """``"air spring"`` (Oda–Nishimura) or ``"simple"`` (spring ∥ damper)."""
        return "air spring" if self.k_sz is not None else "simple"

    @property
    def wheelset_positions(self) -> tuple[float, float, float, float]:
        """x of the four wheelsets [m], front first: l + a, l − a, −l + a, −l − a."""
        return (self.l + self.a, self.l - self.a, -self.l + self.a, -self.l - self.a)

    def replace(self, **changes: float | None) -> "CoachParams":
        """A validated copy with some parameters changed, e.g. ``MK3_COACH.replace(c_rz=3e4)``."""
        __tracebackhide__ = True
        return _checks.replaced(self, changes)

    def as_dict(self) -> dict[str, float]:
        """The parameters that are set, as ``{name: value}`` in field order."""
        return {k: v for k, v in dataclasses.asdict(self).items() if v is not None}


def coach_from_quarter_car(params: VehicleParams, l: float, a: float, body_length: float) -> CoachParams:
    """The side-view coach whose rigid bounce is the quarter car ``params``, read as whole-vehicle totals (module
    docstring): body mass ``m_b``; per bogie ``m_t/2`` and the air spring halved; per wheelset the primary
    quartered; pitch inertias of a uniform body of ``body_length`` [m], m_b·L²/12, and of a uniform bar over the
    wheelbase 2a, (m_t/2)·(2a)²/12. ``l``, ``a`` [m] as in :class:`CoachParams`; the body must cover its
    wheelsets, ``body_length >= 2 (l + a)``."""
    __tracebackhide__ = True
    _checks.instance("params", params, VehicleParams, "a VehicleParams, e.g. railsusp_nb.MK3")
    l = _checks.within("l", l, *COACH_RANGES["l"])
    a = _checks.within("a", a, *COACH_RANGES["a"])
    body_length = _checks.positive("body_length", body_length, "m")
    if body_length < 2 * (l + a):
        raise ValueError(f"body_length = {body_length!r} m is out of range; valid range: >= 2 (l + a) = "
                         f"{2 * (l + a):g} m (the body covers its wheelsets)")
    m_t = params.m_t / 2
    return CoachParams(m_b=params.m_b, J_b=params.m_b * body_length**2 / 12, m_t=m_t, J_t=m_t * (2 * a) ** 2 / 12,
                       k_pz=params.k_pz / 4, c_pz=params.c_pz / 4, l=l, a=a, k_az=params.k_az / 2,
                       k_sz=params.k_sz / 2, k_rz=params.k_rz / 2, c_rz=params.c_rz / 2)


#: The paper's Table 4 as whole-vehicle totals on the MK III geometry (module docstring).
MK3_COACH = coach_from_quarter_car(MK3, l=8.0, a=1.3, body_length=23.0)

#: The Manchester benchmark passenger coach (Iwnicki 1998), side view (module docstring).
MANCHESTER_BENCHMARK = CoachParams(m_b=32000.0, J_b=1.97e6, m_t=2615.0, J_t=1476.0, k_pz=2.4e6, c_pz=8.0e3,
                                   l=9.5, a=1.28, k_s=0.86e6, c_s=40.0e3)
