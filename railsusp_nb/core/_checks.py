"""Argument checks shared by every public function of the numeric core.

Each check raises :class:`TypeError` for a value of the wrong type and :class:`ValueError` for a value out of
range, naming the parameter, the value it got and what is valid, so that bad input never turns into a NaN, a
silent clamp, a bare ``AttributeError`` or a wrong plot further down. Every check sets ``__tracebackhide__``:
IPython and pytest leave its frame out of a traceback, so the first screen of an error shows its message.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from numbers import Real

import numpy as np


#: The highest vehicle speed of the workbook [m/s] (540 km/h: beyond any wheel-on-rail train), and the lowest.
MAX_SPEED = 150.0
MIN_SPEED = 0.1


def _short(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def real(name: str, value: object, valid: str) -> float:
    """``value`` as a finite float; ``TypeError`` if it is not a real number, ``ValueError`` if not finite."""
    __tracebackhide__ = True
    if isinstance(value, bool) or not isinstance(value, Real):
        raise TypeError(f"{name} = {_short(value)} is not a real number; valid: {valid}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{name} = {value!r} is not finite; valid range: {valid}")
    return x


def _bounded_below(name: str, value: object, unit: str, strict: bool) -> float:
    __tracebackhide__ = True
    valid = f"finite and {'>' if strict else '>='} 0{' ' + unit if unit else ''}"
    x = real(name, value, valid)
    if not (x > 0.0 if strict else x >= 0.0):
        raise ValueError(f"{name} = {value!r} is out of range; valid range: {valid}")
    return x


def positive(name: str, value: object, unit: str = "") -> float:
    """Return ``value`` as a float if it is finite and > 0, else raise."""
    __tracebackhide__ = True
    return _bounded_below(name, value, unit, strict=True)


def non_negative(name: str, value: object, unit: str = "") -> float:
    """Return ``value`` as a float if it is finite and >= 0, else raise."""
    __tracebackhide__ = True
    return _bounded_below(name, value, unit, strict=False)


def within(name: str, value: object, low: float, high: float, unit: str = "") -> float:
    """Return ``value`` as a float if ``low <= value <= high``, else raise."""
    __tracebackhide__ = True
    valid = f"{low:g} to {high:g}{' ' + unit if unit else ''}"
    x = real(name, value, valid)
    if not low <= x <= high:
        raise ValueError(f"{name} = {value!r} is out of range; valid range: {valid}")
    return x


def speed(name: str, value: object) -> float:
    """A vehicle speed [m/s], :data:`MIN_SPEED` to :data:`MAX_SPEED`."""
    __tracebackhide__ = True
    return within(name, value, MIN_SPEED, MAX_SPEED, "m/s")


def non_zero(name: str, value: object, limit: float, unit: str = "") -> float:
    """A signed magnitude (the sign is a direction): finite, not 0, and ``|value| <= limit``."""
    __tracebackhide__ = True
    valid = f"0 < |{name}| <= {limit:g}{' ' + unit if unit else ''} (the sign gives the direction)"
    x = real(name, value, valid)
    if x == 0.0 or abs(x) > limit:
        raise ValueError(f"{name} = {value!r} is out of range; valid range: {valid}")
    return x


def integer(name: str, value: object, minimum: int = 0) -> int:
    """An integer (not a bool) >= ``minimum``."""
    __tracebackhide__ = True
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} = {_short(value)} is not an integer; valid: integers >= {minimum}")
    if value < minimum:
        raise ValueError(f"{name} = {value!r} is out of range; valid range: integers >= {minimum}")
    return int(value)


def choice(name: str, value: object, valid: Sequence[str], kind: str) -> str:
    """``value`` if it is one of the names ``valid`` (a ``kind`` of the package: "weighting", "hold", …); else
    ``TypeError`` for a value that is not a string, ``ValueError`` for an unknown name."""
    __tracebackhide__ = True
    if not isinstance(value, str):
        raise TypeError(f"{name} = {_short(value)} is not a {kind} name; valid: {tuple(valid)}")
    if value not in valid:
        raise ValueError(f"{name} = {value!r} is not a known {kind}; valid: {tuple(valid)}")
    return value


def instance(name: str, value: object, kind: type | tuple[type, ...], hint: str) -> object:
    """``value`` if it is an instance of ``kind``, else ``TypeError`` with ``hint`` (what to pass instead)."""
    __tracebackhide__ = True
    if not isinstance(value, kind):
        raise TypeError(f"{name} = {_short(value)} is a {type(value).__name__}; valid: {hint}")
    return value


def names(name: str, value: object, valid: Sequence[str]) -> tuple[str, ...]:
    """A tuple of names from ``value``: one name (a ``str``) or a sequence of names, each in ``valid``."""
    __tracebackhide__ = True
    items = (value,) if isinstance(value, str) else value
    if not isinstance(items, Sequence) or not all(isinstance(v, str) for v in items):
        raise TypeError(f"{name} = {_short(value)} is not a name or a sequence of names; valid: {tuple(valid)}")
    unknown = [v for v in items if v not in valid]
    if unknown:
        raise ValueError(f"{name} holds {unknown[0]!r}, which is not valid here; valid: {tuple(valid)}")
    if not items:
        raise ValueError(f"{name} is empty; valid: one or more of {tuple(valid)}")
    return tuple(items)


def array(name: str, value: object, *, ndim: int | None = 1, minimum: float | None = None, strict: bool = False,
          unit: str = "", empty: bool = False, nan: bool = False) -> np.ndarray:
    """``value`` as a float array of ``ndim`` dimensions (``None``: any; a scalar counts as 1-D for ``ndim=1``),
    every entry finite (or NaN, if ``nan``: a row to ignore) and >= ``minimum`` (> if ``strict``), non-empty unless
    ``empty``. Strings, ``None``, booleans and objects are refused with ``TypeError``: a number typed as text or a
    missing value must not become a number or a NaN."""
    __tracebackhide__ = True
    bound = "" if minimum is None else f" {'>' if strict else '>='} {minimum:g}"
    shape = "an array" if ndim is None else f"a {ndim}-D array"
    valid = f"{shape} of finite values{bound}{' ' + unit if unit else ''}"
    raw = np.asarray(value) if not isinstance(value, (str, bytes)) and value is not None else None
    if raw is None or raw.dtype.kind not in "iuf":
        raise TypeError(f"{name} = {_short(value)} is not an array of real numbers; valid: {valid}")
    x = raw.astype(float)
    if ndim == 1 and x.ndim == 0:
        x = x.reshape(1)
    if ndim is not None and x.ndim != ndim:
        raise ValueError(f"{name} has shape {x.shape}; valid: {valid}")
    if x.size == 0 and not empty:
        raise ValueError(f"{name} is empty; valid: {valid}, not empty")
    if nan or minimum is not None or not np.isfinite(x).all():     # one pass over a long record that is all right
        bad = ~np.isfinite(x)
        if nan:
            bad &= ~np.isnan(x)
        if minimum is not None:
            with np.errstate(invalid="ignore"):
                bad |= (x <= minimum) if strict else (x < minimum)
        if bad.any():
            raise ValueError(f"{name} holds {float(x[bad].ravel()[0])!r}, out of range; valid: {valid}")
    return x


def sequence(name: str, value: object, hint: str) -> tuple:
    """``value`` as a tuple if it is a sequence (a list, tuple, …) and not a string; ``TypeError`` otherwise."""
    __tracebackhide__ = True
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
        raise TypeError(f"{name} = {_short(value)} is not a sequence; valid: {hint}")
    return tuple(value)


def replaced(value: object, changes: dict[str, object]) -> object:
    """A validated copy of the frozen dataclass ``value`` with ``changes``: ``ValueError`` naming any unknown field
    and the valid ones; the copy's own ``TypeError``/``ValueError`` (its ``__post_init__`` checks) raised again from
    here, the message being the whole story and dataclasses' frames noise."""
    __tracebackhide__ = True
    fields = [f.name for f in dataclasses.fields(value)]
    unknown = set(changes) - set(fields)
    if unknown:
        raise ValueError(f"unknown parameter(s) {sorted(unknown)}; valid names: {fields}")
    try:
        return dataclasses.replace(value, **changes)
    except (TypeError, ValueError) as exc:
        raise type(exc)(str(exc)) from None
