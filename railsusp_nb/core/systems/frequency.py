"""The frequency response of a linear model to one of its inputs or disturbances."""

from __future__ import annotations

import numpy as np

from .. import _checks
from ..threads import single_threaded
from .model import LinearModel

__all__ = ["frequency_response"]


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
def frequency_response(system: LinearModel, output: str, source: str, f_hz: object) -> np.ndarray:
    """Complex frequency response of ``output`` to ``source`` (an input or a disturbance name) at ``f_hz`` [Hz]
    (finite, > 0; an array of any shape, or a scalar): ``H(jω) = C (jωI − A)⁻¹ b + d`` with ``b``, ``d`` the column
    of ``source`` in ``B|G`` and ``D|H``. Same shape as ``f_hz``."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    f = _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, strict=True, unit="Hz")
    b, d = _source_columns(system, source)
    row = system.output_index(output)
    s = 2j * np.pi * f.ravel()
    n = system.A.shape[0]
    if n == 0:
        return np.full(np.shape(f_hz), d[row], dtype=complex)
    resolvent = np.linalg.solve(s[:, None, None] * np.eye(n) - system.A, np.broadcast_to(b, (s.size, n))[..., None])
    response = resolvent[..., 0] @ system.C[row] + d[row]
    return response.reshape(np.shape(f_hz))
