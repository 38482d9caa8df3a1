"""How a vehicle is named and tabulated on a page: "MK III" for the paper's Table 4, otherwise the MK III with what
was changed — so that a title or a sentence never claims the MK III for a vehicle a student has edited."""

from __future__ import annotations

import dataclasses

from ..core import _checks
from ..core.vehicle import MK3, RANGES, VehicleParams
from .report import text_table

__all__ = ["vehicle_name", "parameter_table"]

#: SI unit of a parameter (as in :data:`railsusp_nb.core.vehicle.params.RANGES`) → (factor, display unit) for a name.
_DISPLAY = {"kg": (1.0, "kg"), "N/m": (1e-3, "kN/m"), "N*s/m": (1e-3, "kN·s/m")}
#: SI unit → how the parameter table prints it.
_TABLE_UNIT = {"kg": "kg", "N/m": "N/m", "N*s/m": "N·s/m"}


def vehicle_name(params: VehicleParams) -> str:
    """``"MK III"`` for :data:`railsusp_nb.MK3`; otherwise ``"MK III with c_rz = 200 kN·s/m"``, naming every
    parameter that differs from Table 4, in display units.

    >>> vehicle_name(MK3.replace(c_rz=2e5, m_b=30e3))
    'MK III with m_b = 30000 kg, c_rz = 200 kN·s/m'
    """
    _checks.instance("params", params, VehicleParams, "a VehicleParams, e.g. railsusp_nb.MK3.replace(c_rz=2e5)")
    changed = []
    for field in dataclasses.fields(params):
        value = getattr(params, field.name)
        if value != getattr(MK3, field.name):
            factor, unit = _DISPLAY[RANGES[field.name][2]]
            changed.append(f"{field.name} = {factor * value:.6g} {unit}")
    return "MK III" if not changed else "MK III with " + ", ".join(changed)


def parameter_table(params: VehicleParams) -> str:
    """The parameters as a plain-text table (name, value, SI unit), in Table 4's order."""
    _checks.instance("params", params, VehicleParams, "a VehicleParams, e.g. railsusp_nb.MK3")
    rows = [[name, value, _TABLE_UNIT[RANGES[name][2]]] for name, value in params.as_dict().items()]
    return text_table(["parameter", "value", "unit"], rows, ["", ".6g", ""])
