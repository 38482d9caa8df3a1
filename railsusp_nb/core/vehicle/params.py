"""Vehicle parameters of the quarter-car ("unicycle") railway model, in SI units.

Source of the numbers: the paper's Table 4 (British Rail MK III coach, after Md Yusof 2010).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from .. import _checks

__all__ = ["VehicleParams", "MK3", "RANGES"]


#: Valid range and unit of each parameter. Wide enough for any road or rail vehicle and its variations (a
#: 300 kg automotive quarter car, a 60 t locomotive body, a tenfold stiffer spring); outside them a number is a
#: typing slip, not a vehicle, and the model's matrices (1/mass, k/c) would lose all precision or overflow.
RANGES: dict[str, tuple[float, float, str]] = {
    "m_b": (1.0, 1e6, "kg"), "m_t": (1.0, 1e6, "kg"),
    "k_az": (0.0, 1e10, "N/m"), "k_sz": (1.0, 1e10, "N/m"), "k_rz": (1.0, 1e10, "N/m"),
    "c_rz": (1.0, 1e9, "N*s/m"), "k_pz": (1.0, 1e10, "N/m"), "c_pz": (1.0, 1e9, "N*s/m"),
}


@dataclass(frozen=True)
class VehicleParams:
    """Parameters of the quarter-car railway vehicle with an Oda–Nishimura air spring.

    All values in SI units, each within :data:`RANGES` (``ValueError`` otherwise). The air-spring mid-point mass ``m_mp`` (5 kg in Table 4) is neglected, as in the
    paper: the mid-point is a massless node, which is what makes ``z_mp`` a first-order state.

    Attributes
    ----------
    m_b : float
        Vehicle body mass (a quarter of the coach), kg.
    m_t : float
        Bogie mass, kg.
    k_az : float
        Air-spring change-of-area stiffness, N/m (may be 0), acting directly between body and bogie.
    k_sz : float
        Air-spring volume stiffness, N/m, between body and the air-spring mid-point.
    k_rz : float
        Secondary reservoir stiffness, N/m, between mid-point and bogie.
    c_rz : float
        Secondary (orifice) damping, N·s/m, between mid-point and bogie, in parallel with ``k_rz``.
    k_pz : float
        Primary spring stiffness, N/m, between bogie and track.
    c_pz : float
        Primary damping, N·s/m, between bogie and track.
    """

    m_b: float
    m_t: float
    k_az: float
    k_sz: float
    k_rz: float
    c_rz: float
    k_pz: float
    c_pz: float

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            low, high, unit = RANGES[field.name]
            # frozen: validated floats are written back through object.__setattr__
            object.__setattr__(self, field.name, _checks.within(field.name, getattr(self, field.name), low, high,
                                                                unit))

    def replace(self, **changes: float) -> "VehicleParams":
        """Return a validated copy with some parameters changed, e.g. ``MK3.replace(c_rz=6e4)``."""
        __tracebackhide__ = True
        return _checks.replaced(self, changes)

    def as_dict(self) -> dict[str, float]:
        """The parameters as a plain ``{name: value}`` dict, in field order."""
        return dataclasses.asdict(self)


#: British Rail MK III coach, the paper's Table 4 (m_mp = 5 kg neglected; see :class:`VehicleParams`).
MK3 = VehicleParams(
    m_b=38000.0,
    m_t=2500.0,
    k_az=0.0,
    k_sz=1.16e6,
    k_rz=5.08e5,
    c_rz=5.0e4,
    k_pz=4.935e6,
    c_pz=50740.0,
)
