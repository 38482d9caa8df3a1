"""Display units, only at the edge: the one table of conversions from the SI values every result holds.

Results store SI values — accelerations [m/s²], deflections and travel [m], forces [N], scalars or arrays — and show
them in %g, mm and kN through read-only properties made by :func:`display_property` (:class:`RmsDisplay` and
:class:`GradientDisplay` gather the usual ones); figures and sentences convert with the same functions
(:func:`in_pct_g` …), so a display unit is defined once.
"""

from __future__ import annotations

from collections.abc import Callable
from types import MappingProxyType

import numpy as np

__all__ = ["G_STANDARD", "in_pct_g", "from_pct_g", "in_mm", "in_kN", "DISPLAY_UNITS", "display_property",
           "RmsDisplay", "GradientDisplay"]

#: Standard acceleration of gravity [m/s²] (3rd CGPM 1901; ISO 80000-3), the g of %g.
G_STANDARD = 9.80665


def _values(x: object) -> object:
    # a list or tuple of values (a figure's data) becomes an array; a number or an array stays what it is
    return np.asarray(x, dtype=float) if isinstance(x, (list, tuple)) else x


def in_pct_g(acc: object) -> object:
    """An acceleration [m/s²] in % of standard gravity (:data:`G_STANDARD`)."""
    return 100.0 * _values(acc) / G_STANDARD


def from_pct_g(pct: object) -> object:
    """An acceleration in % of standard gravity back in m/s² (the inverse of :func:`in_pct_g`)."""
    return _values(pct) * G_STANDARD / 100.0


def in_mm(length: object) -> object:
    """A length [m] in mm."""
    return 1e3 * _values(length)


def in_kN(force: object) -> object:
    """A force [N] in kN."""
    return 1e-3 * _values(force)


#: The display units and their conversions from SI.
DISPLAY_UNITS: MappingProxyType[str, Callable[[object], object]] = MappingProxyType(
    {"%g": in_pct_g, "mm": in_mm, "kN": in_kN})


def display_property(name: str, unit: str) -> property:
    """A read-only property: the SI field ``name`` of a result in the display ``unit`` (a key of
    :data:`DISPLAY_UNITS`)."""
    convert = DISPLAY_UNITS[unit]
    return property(lambda self: convert(getattr(self, name)), doc=f"``{name}`` in {unit}.")


class RmsDisplay:
    """``acc``, ``defl``, ``force`` in %g, mm and kN."""

    acc_pct_g = display_property("acc", "%g")
    defl_mm = display_property("defl", "mm")
    force_kN = display_property("force", "kN")


class GradientDisplay:
    """``gradient_peak`` and ``gradient_settled`` in mm."""

    gradient_peak_mm = display_property("gradient_peak", "mm")
    gradient_settled_mm = display_property("gradient_settled", "mm")
