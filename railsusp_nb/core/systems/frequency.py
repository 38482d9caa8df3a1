"""Frequency responses of a linear model: to one input or disturbance, and, for a vehicle on several wheelsets, to
the leading wheelset's track velocity with every other wheelset's exactly delayed."""

from __future__ import annotations

import numpy as np

from .. import _checks
from ..threads import single_threaded
from .delays import wheelset_delays
from .model import LinearModel

__all__ = ["frequency_response", "track_response"]

# frequencies per batched solve of track_response
_CHUNK = 2048


def _source_columns(model: LinearModel, source: str) -> tuple[np.ndarray, np.ndarray]:
    __tracebackhide__ = True
    if source in model.inputs:
        col = model.inputs.index(source)
        return model.B[:, col], model.D[:, col]
    if source in model.disturbances:
        col = model.disturbances.index(source)
        return model.G[:, col], model.H[:, col]
    raise ValueError(f"source = {source!r} is not an input or disturbance of this model; valid: "
                     f"{model.inputs + model.disturbances}")


@single_threaded
def frequency_response(model: LinearModel, output: str, source: str, f_hz: object) -> np.ndarray:
    """Complex frequency response of ``output`` to ``source`` (an input or a disturbance name) at ``f_hz`` [Hz]
    (finite, > 0; an array of any shape, or a scalar): ``H(jω) = C (jωI − A)⁻¹ b + d`` with ``b``, ``d`` the column
    of ``source`` in ``B|G`` and ``D|H``. Same shape as ``f_hz``."""
    __tracebackhide__ = True
    _checks.instance("model", model, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    f = _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, strict=True, unit="Hz")
    b, d = _source_columns(model, source)
    row = model.output_index(output)
    s = 2j * np.pi * f.ravel()
    n = model.A.shape[0]
    if n == 0:
        return np.full(np.shape(f_hz), d[row], dtype=complex)
    resolvent = np.linalg.solve(s[:, None, None] * np.eye(n) - model.A, np.broadcast_to(b, (s.size, n))[..., None])
    response = resolvent[..., 0] @ model.C[row] + d[row]
    return response.reshape(np.shape(f_hz))


@single_threaded
def track_response(system: LinearModel, output: str, f_hz: object, speed: float) -> np.ndarray:
    """Complex frequency response of ``output`` to the leading wheelset's track velocity for a system on several
    wheelsets running front first at ``speed`` [m/s]: Σ_j H_j(j2πf) e^{−j2πfτ_j}, H_j the response to wheelset j's
    track velocity and τ_j = (x_1 − x_j)/V its delay (:func:`railsusp_nb.core.systems.delays.wheelset_delays`), at
    ``f_hz`` [Hz] (finite, > 0; any shape). For one wheelset it is :func:`frequency_response`. Same shape as
    ``f_hz``."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.side_view(railsusp_nb.MK3_COACH)")
    f = _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, strict=True, unit="Hz")
    tau = wheelset_delays(system, speed)
    row = system.output_index(output)
    s = 2j * np.pi * f.ravel()
    n = system.A.shape[0]
    response = np.empty(s.size, dtype=complex)
    for start in range(0, s.size, _CHUNK):       # n x n complex per frequency: bounded work arrays
        chunk = s[start:start + _CHUNK]
        resolvent = np.linalg.solve(chunk[:, None, None] * np.eye(n) - system.A,
                                    np.broadcast_to(system.G, (chunk.size,) + system.G.shape))
        per_wheelset = np.einsum("k,fkj->fj", system.C[row], resolvent) + system.H[row]
        response[start:start + _CHUNK] = (per_wheelset * np.exp(-chunk[:, None] * tau[None, :])).sum(axis=1)
    return response.reshape(np.shape(f_hz))
