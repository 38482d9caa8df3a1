"""The vehicle with its actuator forces left open: the linear part of a nonlinear suspension.

A semi-active damper, a force limit and a bump stop are nonlinear laws of a few linear signals; everything else is
linear. The vehicle (:func:`railsusp_nb.quarter_car` or :func:`railsusp_nb.coach`) and the linear part of the
controller (the skyhook's velocity estimate, an active law's demanded force) are therefore joined by the package's
one interconnection with the actuator inputs ``f_act…`` *not* connected: ``x' = A x + B u + G ζ``, ``y = C x + D u +
H ζ``, with ``u`` the force of each station (the law's plus the bump stop's) and the law's signals rows of the same
state. Over one sample the inputs are ``w = [ζ (held), 1, h]``: the track velocities held over the step, a constant
(the offsets of a limit or a stop) and, for a digital law, the force each station holds.

Each signal is a row over ``[x; w]``:

* ``law``: the skyhook force −c_sky ż_v (ideal or estimated) of a semi-active law, the demanded force of an active
  one (the controller's output, renamed so that it drives nothing);
* ``defl``: the secondary deflection of the station, the model's own output (body point above the bogie minus
  bogie centre);
* ``vrel``: its rate ż_v − ż_b, the deflection row times the dynamics (the deflection has no path from force or
  track velocity, checked, so its rate is C A x + C G ζ).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..control import Controller, actuator_stations
from ..systems import LinearModel, interconnect, rename, wheelset_delays, whole_sample_shifts
from ..vehicle import CoachParams, VehicleParams, coach, quarter_car

__all__ = ["OpenLoop", "open_loop", "input_samples"]

#: prefix of a law's force output once it no longer drives the actuator input of the same name
_LAW = "f_law"


@dataclass(frozen=True, eq=False)
class OpenLoop:
    """The linear part (module docstring): ``A`` (n x n), ``B`` (n x stations), ``Gw`` (n x inputs w), output rows
    ``Cw`` (over [x; w]) and ``D``, the ``outputs`` and ``stations`` by name, each station's signal rows ``law``,
    ``defl`` and ``vrel`` (stations x (n + inputs w); ``law`` None without a law), the track states ``rails`` and
    the disturbance each integrates, and ``shifts``: the samples by which each disturbance lags the leading one."""

    model: LinearModel
    A: np.ndarray
    B: np.ndarray
    Gw: np.ndarray
    Cw: np.ndarray
    D: np.ndarray
    outputs: tuple[str, ...]
    stations: tuple[str, ...]
    law: np.ndarray | None
    defl: np.ndarray
    vrel: np.ndarray
    rails: np.ndarray
    rail_inputs: np.ndarray
    shifts: np.ndarray

    @property
    def n(self) -> int:
        """States."""
        return self.A.shape[0]

    @property
    def constant(self) -> int:
        """The column of w that is 1."""
        return self.model.G.shape[1]

    @property
    def held(self) -> slice:
        """The columns of w that hold each station's digital force."""
        return slice(self.constant + 1, self.constant + 1 + len(self.stations))


def _plant(params: object) -> LinearModel:
    __tracebackhide__ = True
    if isinstance(params, CoachParams):
        return coach(params)
    _checks.instance("params", params, VehicleParams, "a VehicleParams (the quarter car, e.g. railsusp_nb.MK3) or a "
                     "CoachParams (the coach, e.g. railsusp_nb.MK3_COACH)")
    return quarter_car(params)


def _block(plant: LinearModel, controller: Controller) -> LinearModel:
    __tracebackhide__ = True
    for_plant = getattr(controller, "realisation_for", None)
    block = controller.realisation() if for_plant is None else for_plant(plant)
    _checks.instance("controller.realisation()", block, LinearModel, "a LinearModel block")
    undriven = [name for name in plant.inputs if name not in block.outputs]
    if undriven:
        raise ValueError(f"controller = {controller!r:.120} does not drive the actuator input(s) {undriven}; valid: a "
                         f"controller whose block outputs {plant.inputs}")
    unmeasured = [name for name in block.inputs if name not in plant.outputs]
    if unmeasured:
        raise ValueError(f"controller = {controller!r:.120} measures {unmeasured}, which the vehicle does not output; "
                         f"valid: {plant.outputs}")
    return rename(block, outputs={name: name.replace("f_act", _LAW, 1) for name in plant.inputs})


def _rows(open_: LinearModel, names: list[str], extra: int) -> np.ndarray:
    idx = [open_.output_index(name) for name in names]
    return np.hstack([open_.C[idx], open_.H[idx], np.zeros((len(idx), extra))])


@functools.lru_cache(maxsize=64)
def _open_loop(params: object, law: Controller | None, speed: float | None, dt: float) -> OpenLoop:
    __tracebackhide__ = True
    plant = _plant(params)
    stations = actuator_stations(plant)
    ends = tuple(force.removeprefix("f_act").removeprefix("_") for force, _ in stations)
    model = plant if law is None else interconnect(plant, _block(plant, law))
    if model.inputs != plant.inputs:
        raise ValueError(f"controller = {law!r:.120} leaves the inputs {model.inputs} open; valid: a controller "
                         "that measures the vehicle's outputs only")
    S, p = len(stations), model.G.shape[1]
    extra = 1 + S                                              # the constant and the held forces
    Gw = np.hstack([model.G, np.zeros((model.A.shape[0], extra))])
    Cw = np.hstack([model.C, model.H, np.zeros((model.C.shape[0], extra))])
    defl_names = ["defl" if not end else f"defl_{end}" for end in ends]
    defl = _rows(model, defl_names, extra)
    through = np.abs(model.C[[model.output_index(n) for n in defl_names]] @ model.B).max()
    if through > 1e-12 * np.abs(model.B).max() or np.abs(defl[:, model.A.shape[0]:]).max() > 0.0:
        raise ValueError("the vehicle's deflection has a path from force or track velocity; its rate is not a state "
                         "row")
    vrel = np.hstack([defl[:, :model.A.shape[0]] @ model.A, defl[:, :model.A.shape[0]] @ Gw])
    law_rows = None
    if law is not None:
        names = [force.replace("f_act", _LAW, 1) for force, _ in stations]
        if np.abs(model.D[[model.output_index(n) for n in names]]).max() > 0.0:
            raise ValueError(f"controller = {law!r:.120} has a direct path from the force it drives to its force "
                             "(an algebraic loop through the limit); valid: a strictly proper law")
        law_rows = _rows(model, names, extra)
    rails = np.array([model.state_index(model.tracks[d]) for d in model.disturbances], dtype=int)
    if p > 1:
        if speed is None:
            raise ValueError(f"speed is required: the vehicle runs on {p} wheelsets and zd_t is the leading one's "
                             "track velocity; give speed= [m/s], e.g. track.speed")
        shifts = whole_sample_shifts(wheelset_delays(model, speed), dt)
    else:
        shifts = np.zeros(1, dtype=int)
    for array in (Gw, Cw, defl, vrel, shifts) + (() if law_rows is None else (law_rows,)):
        array.setflags(write=False)
    return OpenLoop(model=model, A=model.A, B=model.B, Gw=Gw, Cw=Cw, D=model.D, outputs=model.outputs,
                    stations=ends, law=law_rows, defl=defl, vrel=vrel, rails=rails,
                    rail_inputs=np.arange(p), shifts=shifts)


def open_loop(params: VehicleParams | CoachParams, law: Controller | None, speed: float | None,
              dt: float) -> OpenLoop:
    """The :class:`OpenLoop` of the vehicle of ``params`` with the linear part of ``law`` (a skyhook whose force
    is the semi-active law's target, an active controller, or ``None``), its wheelset delays at ``speed`` [m/s] as
    whole samples of ``dt`` [s]. Cached: immutable."""
    __tracebackhide__ = True
    try:
        return _open_loop(params, law, speed, dt)
    except TypeError as exc:
        if "unhashable" not in str(exc):
            raise
    return _open_loop.__wrapped__(params, law, speed, dt)   # a controller holding arrays is not hashable


def input_samples(loop: OpenLoop, zd_t: np.ndarray) -> np.ndarray:
    """The step inputs ``w[k]`` (samples x inputs): each wheelset's track velocity (the leading one's ``zd_t``
    [m/s] shifted by its delay, 0 before the vehicle reaches the record), the constant 1 and zero held forces."""
    N = zd_t.size
    W = np.zeros((N, loop.Gw.shape[1]))
    for j, shift in enumerate(loop.shifts):
        W[shift:, j] = zd_t[:N - shift]
    W[:, loop.constant] = 1.0
    return W
