"""Controllers and closing the loop: skyhook damping, ideal and practical (paper §3, Figures 7–9).

A controller is anything with a ``realisation()`` that returns a :class:`~railsusp_nb.LinearModel` block: its
inputs are named after the plant outputs it measures, its outputs after the plant inputs it drives (``f_act``),
its states have the roles ``"controller"`` or ``"actuator"``. :func:`close_loop` joins block and plant through the
one interconnection helper (:func:`railsusp_nb.core.systems.feedback`), so an actuator lag, a weighting filter
or another law is just another block. A controller whose block depends on the plant — on how many actuators it
has and where (a whole coach, :func:`railsusp_nb.coach`) — also has ``realisation_for(system)``, which
:func:`close_loop` then uses.

**Actuator stations.** Each actuator input ``f_act…`` of a plant acts on a body point whose absolute velocity and
acceleration are outputs: the quarter car's ``f_act`` on ``zd_v``/``zdd_v``, a side view's ``f_act_front`` and
``f_act_rear`` on ``zd_front``/``zdd_front`` and ``zd_rear``/``zdd_rear`` (the floor above each bogie). On a plant
with several stations a :class:`Skyhook` is **local**: the same law at every station on its own body point, its
``c_sky`` the vehicle's total, shared equally — so that with the ends moving together it is the quarter car's.
Where the plant is mirror-symmetric (:attr:`railsusp_nb.LinearModel.mirror`: a side view's front and rear), the
laws at mirrored stations are mirror images too, and the block says so (:func:`mirrored_stations`), so that the
closed loop keeps the symmetry its modes are named by.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from .. import _checks
from ..random import delayed_relative, track_relative
from ..systems import LinearModel, NotStableError, feedback, interconnect, rename, series
from ..threads import single_threaded

__all__ = ["Controller", "Skyhook", "close_loop", "unstable_loop", "first_order_lag", "actuator_stations", "station_law",
           "mirrored_stations", "skyhook_law"]


@runtime_checkable
class Controller(Protocol):
    """What :func:`close_loop` accepts: an object whose ``realisation()`` is the controller as a LinearModel."""

    def realisation(self) -> LinearModel: ...


def _readonly(rows: list) -> np.ndarray:
    array = np.array(rows, dtype=float)
    array.setflags(write=False)
    return array


def first_order_lag(bandwidth_hz: float, signal: str = "f_demand", output: str = "f_act") -> LinearModel:
    """An actuator as a first-order lag ``ω_a/(s + ω_a)``, ω_a = 2π ``bandwidth_hz``, from the demand ``signal``
    to the delivered ``output`` [N]; one state (``f_act_lag``, the delivered force), role ``"actuator"``."""
    __tracebackhide__ = True
    w = 2 * math.pi * _checks.positive("bandwidth_hz", bandwidth_hz, "Hz")
    return LinearModel(A=[[-w]], B=[[w]], G=np.zeros((1, 0)), C=[[1.0]], D=[[0.0]], H=np.zeros((1, 0)),
                       states=("f_act_lag",), inputs=(signal,), disturbances=(), outputs=(output,),
                       roles=("actuator",), owners=("actuator",), lift=[0.0], labels={"actuator": "actuator lag"})


@dataclass(frozen=True)
class Skyhook:
    """Skyhook damping of the body: an imaginary damper ``c_sky`` [N·s/m] between the body and the sky.

    ``fc=None`` is the **ideal** law f_act = −c_sky ż_v (body absolute velocity; the paper prints ż_b, a misprint,
    see notebook 01). With ``fc`` [Hz] set (default 0.1 Hz) it is the **practical** law of Figure 8: the body
    accelerometer signal z̈_v through an integrator and a second-order high-pass filter with cut-off ``fc`` and
    damping ratio ``zeta`` (Butterworth for ζ = 1/√2; the paper uses fc = 0.1 Hz, ζ = 0.7) gives the velocity
    estimate

        v̂(s) = (1/s) · s² / (s² + 2ζω_c s + ω_c²) · z̈_v(s) = s / (s² + 2ζω_c s + ω_c²) · z̈_v(s),   ω_c = 2π fc,

    and f_act = −c_sky v̂. As fc → 0 the estimate becomes the exact integral of the acceleration (ideal skyhook);
    the high-pass "self-zeroing" removes the steady velocity on a gradient, which the ideal law would fight with a
    steady force and a large suspension deflection.

    ``actuator_hz=None`` is the paper's **ideal actuator**: the force delivered is the force demanded. With
    ``actuator_hz`` [Hz] set, the actuator is a first-order lag of bandwidth f_a between the demand and the force
    that acts on body and bogie (:func:`first_order_lag`), one more state in series after the gain. Being linear
    and after the gain, the lag keeps the closed loop affine in c_sky (what :func:`railsusp_nb.sweep` relies on);
    as f_a → ∞ it tends to the ideal actuator, the error falling like 1/f_a.

    Valid ranges: 0 <= c_sky <= 1e8 N·s/m, 1e-4 Hz <= fc <= 100 Hz, 0.05 <= zeta <= 10, 0.01 Hz <= actuator_hz
    <= 1e4 Hz."""

    c_sky: float
    fc: float | None = 0.1
    zeta: float = 0.7
    actuator_hz: float | None = None

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        object.__setattr__(self, "c_sky", _checks.within("c_sky", self.c_sky, 0.0, 1e8, "N*s/m"))
        if self.fc is not None:
            object.__setattr__(self, "fc", _checks.within("fc", self.fc, 1e-4, 100.0, "Hz (or None for the ideal "
                                                                                      "law)"))
        object.__setattr__(self, "zeta", _checks.within("zeta", self.zeta, 0.05, 10.0))
        if self.actuator_hz is not None:
            object.__setattr__(self, "actuator_hz", _checks.within(
                "actuator_hz", self.actuator_hz, 0.01, 1e4, "Hz (or None for an ideal actuator)"))

    @property
    def ideal(self) -> bool:
        """True for the ideal law (absolute body velocity measured, no filter)."""
        return self.fc is None

    @property
    def ideal_actuator(self) -> bool:
        """True if the force delivered is the force demanded (``actuator_hz`` None)."""
        return self.actuator_hz is None

    def realisation(self) -> LinearModel:
        """The controller as a block from its measurement (``zd_v`` or ``zdd_v``) to the force it applies,
        ``f_act`` [N] — the demand, or with ``actuator_hz`` set the actuator's lagged output — and, for the
        practical law, the velocity estimate ``zd_v_est`` [m/s]. Built once: the controller is immutable."""
        return _realise(self.c_sky, self.fc, self.zeta, self.actuator_hz)

    def realisation_for(self, system: LinearModel) -> LinearModel:
        """The block for ``system``: :meth:`realisation` for the quarter car; for a system with several actuator
        stations (module docstring) the local law at each, with ``c_sky`` shared equally (``c_sky/k`` at each of
        k stations), measuring that station's body point and driving its actuator."""
        __tracebackhide__ = True
        stations = actuator_stations(system)
        if stations == (("f_act", "zd_v"),):
            return self.realisation()
        ends = {force.removeprefix("f_act_"): velocity for force, velocity in stations}
        images = _station_images(system, {end: (f"f_act_{end}", velocity) for end, velocity in ends.items()})
        return _local(self.c_sky / len(stations), self.fc, self.zeta, self.actuator_hz, stations, images)


def _station_images(plant: LinearModel, stations: Mapping[str, tuple[str, str]]) -> tuple[tuple[str, str, int], ...]:
    """``(station, image station, sign)`` for laws at ``stations`` (name → (the force it drives, the signal it
    measures)) on a mirror-symmetric ``plant``: the image station drives the image force and measures the image
    signal, and the law's states change by the sign of the measured signal, which must be the force's (a law that
    turned a mirrored measurement into an unmirrored force would break the symmetry). Empty if any is missing."""
    by_signals = {signals: name for name, signals in stations.items()}
    images = []
    for name, (force, measured) in stations.items():
        (force_image, force_sign), (measured_image, sign) = (plant.mirror.get(force, (None, 0)),
                                                             plant.mirror.get(measured, (None, 0)))
        image = by_signals.get((force_image, measured_image))
        if image is None or sign != force_sign:
            return ()
        images.append((name, image, sign))
    return tuple(images)


def mirrored_stations(block: LinearModel, images: tuple[tuple[str, str, int], ...]) -> LinearModel:
    """``block``, laws side by side whose states :func:`station_law` suffixed with their station, with the mirror
    that maps each state ``<name>_<station>`` to ``<name>_<image>`` times the sign, for ``images`` = ``(station,
    image station, sign)``. ``block`` as it is if ``images`` is empty or leaves a state out."""
    image_of = {station: (image, sign) for station, image, sign in images}
    mirror = {}
    for state in block.states:
        base, _, station = state.rpartition("_")
        if station in image_of:
            image, sign = image_of[station]
            mirror[state] = (f"{base}_{image}", sign)
    if not images or len(mirror) != len(block.states):
        return block
    return dataclasses.replace(block, mirror=mirror)


def actuator_stations(system: LinearModel) -> tuple[tuple[str, str], ...]:
    """The actuator stations of ``system`` (module docstring): ``(force input, body-point velocity output)`` per
    actuator, in input order. ``ValueError`` if an actuator has no collocated velocity and acceleration outputs."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.coach(railsusp_nb.MK3_COACH)")
    stations = []
    for force in system.inputs:
        head, _, end = force.partition("f_act")
        velocity = "zd_v" if force == "f_act" else f"zd{end}"
        acceleration = f"{velocity[:2]}d{velocity[2:]}"
        if head or not (end == "" or end.startswith("_")) or velocity not in system.outputs \
                or acceleration not in system.outputs:
            raise ValueError(f"input {force!r} is not an actuator with a body point this controller knows: an "
                             "actuator input is f_act (on zd_v, zdd_v) or f_act_<end> (on zd_<end>, zdd_<end>); "
                             f"the system's outputs: {system.outputs}")
        stations.append((force, velocity))
    if not stations:
        raise ValueError("the system has no actuator input to drive")
    return tuple(stations)


def station_law(law: LinearModel, station: str) -> LinearModel:
    """``law`` with its states and owners suffixed ``_<station>``, so that one law can run at several stations
    of one plant side by side."""
    return rename(law, states={name: f"{name}_{station}" for name in law.states},
                  owners={owner: f"{owner}_{station}" for owner in set(law.owners)})


@functools.lru_cache(maxsize=4096)
def _local(c_sky: float, fc: float | None, zeta: float, actuator_hz: float | None,
           stations: tuple[tuple[str, str], ...], images: tuple[tuple[str, str, int], ...]) -> LinearModel:
    blocks = []
    for force, velocity in stations:
        end = force.removeprefix("f_act_")
        if actuator_hz is None:
            law = skyhook_law(c_sky, fc, zeta, measures=velocity, force=force)
        else:
            law = series(skyhook_law(c_sky, fc, zeta, measures=velocity, force=f"f_demand_{end}"),
                         first_order_lag(actuator_hz, signal=f"f_demand_{end}", output=force))
        blocks.append(station_law(law, end))
    return mirrored_stations(interconnect(*blocks), images)


def skyhook_law(c_sky: float, fc: float | None, zeta: float, measures: str = "zd_v", force: str = "f_act"
                ) -> LinearModel:
    """The skyhook law as a block from its measurement to the demanded ``force``: ``−c_sky`` times the measured
    velocity (``fc=None``; ``measures`` names it) or, practical, times the filtered integral of the measured
    acceleration (``measures`` then names an acceleration: ``zd_v`` → ``zdd_v``), with the estimate as a second
    output ``<velocity>_est``. Shared by :class:`Skyhook` and the paper's variants (they differ in what they
    measure and in sign)."""
    empty = np.zeros((0, 0))
    if fc is None:
        return LinearModel(A=empty, B=np.zeros((0, 1)), G=np.zeros((0, 0)), C=np.zeros((1, 0)), D=[[-c_sky]],
                           H=np.zeros((1, 0)), states=(), inputs=(measures,), disturbances=(), outputs=(force,),
                           roles=(), owners=(), lift=np.zeros(0))
    w = 2 * math.pi * fc
    head, _, tail = measures.partition("_")
    # controllable canonical form of s / (s² + 2ζω s + ω²): xi_1' = xi_2, xi_2' = −ω² xi_1 − 2ζω xi_2 + a,
    # v̂ = xi_2 (xi_1 is the estimate of the displacement, high-passed alike)
    return LinearModel(A=[[0.0, 1.0], [-w * w, -2.0 * zeta * w]], B=[[0.0], [1.0]], G=np.zeros((2, 0)),
                       C=[[0.0, -c_sky], [0.0, 1.0]], D=[[0.0], [0.0]], H=np.zeros((2, 0)),
                       states=("xi_1", "xi_2"), inputs=(f"{head}d_{tail}",), disturbances=(),
                       outputs=(force, f"{measures}_est"), roles=("controller", "controller"),
                       owners=("skyhook", "skyhook"), lift=np.zeros(2), labels={"skyhook": "skyhook filter"})


@functools.lru_cache(maxsize=4096)   # immutable blocks; sliders and sweeps ask for the same design again
def _realise(c_sky: float, fc: float | None, zeta: float, actuator_hz: float | None) -> LinearModel:
    if actuator_hz is None:
        return skyhook_law(c_sky, fc, zeta)
    return series(skyhook_law(c_sky, fc, zeta, force="f_demand"), first_order_lag(actuator_hz))


@single_threaded
def close_loop(system: LinearModel, controller: Controller) -> LinearModel:
    """The plant ``system`` with ``controller`` closing the loop from the plant outputs it measures to the plant
    inputs it drives. The result has no inputs left, the plant's disturbances, the plant's states then the
    controller's, and the plant's outputs (``f_act`` is now the delivered force) plus the controller's others.

    Raises ``TypeError`` for a wrong kind of argument and :class:`NotStableError` (a ``ValueError``) if the closed
    loop is not asymptotically stable (track-relative, with the package's one stability margin): such a design
    has no stationary response and its time response grows without bound."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    _checks.instance("controller", controller, Controller, "a controller with realisation(), e.g. "
                     "railsusp_nb.Skyhook(30e3)")
    for_plant = getattr(controller, "realisation_for", None)
    block = controller.realisation() if for_plant is None else for_plant(system)
    _checks.instance("controller.realisation()", block, LinearModel, "a LinearModel block")
    closed = feedback(system, block)
    try:
        (delayed_relative if len(closed.tracks) > 1 else track_relative)(closed)
    except NotStableError as exc:
        raise unstable_loop(controller, exc) from None
    return closed


def unstable_loop(controller: object, reason: object) -> NotStableError:
    """The one refusal of a loop that ``controller`` does not stabilise, whichever computation finds it: the
    controller, then ``reason`` (the eigenvalue that does not decay, as the Lyapunov kernel words it)."""
    return NotStableError(f"controller = {controller!r:.200} makes the loop unstable: {reason}; valid: a stabilising "
                          "controller, e.g. a lower gain")
