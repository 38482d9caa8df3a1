"""Modal skyhook for a whole coach: bounce and pitch of the body damped each by its own skyhook law, the force and
moment shared to the two actuators.

Local skyhook (:class:`railsusp_nb.Skyhook` on a side view) damps the floor above each bogie. A modal law measures
the body's bounce velocity ż_c and pitch rate θ̇ instead (from accelerometers: the integrator and high-pass filter of
the practical skyhook, or ideal with ``fc=None``) and commands a force F = −c_bounce ż̂_c and a moment
M = −c_pitch θ̂̇, which the actuators at x = ±l deliver as f_front = F/2 + M/(2l), f_rear = F/2 − M/(2l). The two
modes are then tuned apart: the same local gains give c_bounce = c_sky and c_pitch = c_sky l², and any other pair
weighs the body's ends differently from its centre.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..systems import LinearModel, interconnect
from ..vehicle import CoachParams
from .skyhook import Skyhook, actuator_stations, first_order_lag, mirrored_stations, skyhook_law, station_law

__all__ = ["ModalSkyhook"]


@dataclass(frozen=True)
class ModalSkyhook:
    """Modal skyhook of a coach's body (module docstring): bounce gain ``c_bounce`` [N·s/m] on the body's centre,
    pitch gain ``c_pitch`` [N·m·s/rad], each through the practical skyhook's integrator and high-pass filter of
    cut-off ``fc`` [Hz] and damping ratio ``zeta`` (``fc=None``: ideal, on the measured velocities), and an
    actuator lag of bandwidth ``actuator_hz`` [Hz] at each end (``None``: ideal actuators), as
    :class:`railsusp_nb.Skyhook`.

    Valid ranges: 0 <= c_bounce <= 1e8 N·s/m, 0 <= c_pitch <= 1e10 N·m·s/rad; ``fc``, ``zeta`` and
    ``actuator_hz`` as :class:`railsusp_nb.Skyhook`. Closed with :func:`railsusp_nb.close_loop` around a side view
    (:func:`railsusp_nb.coach`), whose bogie spacing it needs."""

    c_bounce: float
    c_pitch: float
    fc: float | None = 0.1
    zeta: float = 0.7
    actuator_hz: float | None = None

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        object.__setattr__(self, "c_bounce", _checks.within("c_bounce", self.c_bounce, 0.0, 1e8, "N*s/m"))
        object.__setattr__(self, "c_pitch", _checks.within("c_pitch", self.c_pitch, 0.0, 1e10, "N*m*s/rad"))
        law = Skyhook(0.0, self.fc, self.zeta, self.actuator_hz)     # the filter and the lag, checked alike
        for name in ("fc", "zeta", "actuator_hz"):
            object.__setattr__(self, name, getattr(law, name))

    def realisation(self) -> LinearModel:
        """Refused: the forces depend on the coach's bogie spacing; :func:`railsusp_nb.close_loop` uses
        :meth:`realisation_for` with the plant."""
        raise ValueError("a modal skyhook shares its force and moment by the coach's bogie spacing: close it around "
                         "a coach, railsusp_nb.close_loop(railsusp_nb.coach(params), controller)")

    def realisation_for(self, system: LinearModel) -> LinearModel:
        """The block for the side view ``system``: from ``zd_c``, ``thd_c`` (ideal) or ``zdd_c``, ``thdd_c``
        (practical) to ``f_act_front``, ``f_act_rear`` [N], with the force ``F_bounce`` [N], the moment
        ``M_pitch`` [N·m] and, practical, the estimates ``zd_c_est``, ``thd_c_est`` as further outputs."""
        __tracebackhide__ = True
        _checks.instance("system", system, LinearModel, "a side view, railsusp_nb.coach(params)")
        if not isinstance(system.params, CoachParams) or \
                tuple(force for force, _ in actuator_stations(system)) != ("f_act_front", "f_act_rear"):
            raise ValueError(f"controller = {self!r} is a modal skyhook of a coach's bounce and pitch, but the model "
                             f"given has inputs {system.inputs} and {type(system.params).__name__}; valid: a coach in "
                             "side view with actuators f_act_front and f_act_rear, railsusp_nb.coach(params)")
        # front <-> rear leaves the bounce and reverses the pitch: the laws' states keep or change sign, the lags
        # at the ends change places
        symmetric = (system.mirror.get("zd_c") == ("zd_c", 1) and system.mirror.get("thd_c") == ("thd_c", -1)
                     and system.mirror.get("f_act_front") == ("f_act_rear", 1))
        images = (("bounce", "bounce", 1), ("pitch", "pitch", -1), ("front", "rear", 1),
                  ("rear", "front", 1)) if symmetric else ()
        return _modal(self.c_bounce, self.c_pitch, self.fc, self.zeta, self.actuator_hz, system.params.l, images)


@functools.lru_cache(maxsize=4096)   # immutable blocks; maps and sliders ask for the same design again
def _modal(c_bounce: float, c_pitch: float, fc: float | None, zeta: float, actuator_hz: float | None, l: float,
           images: tuple[tuple[str, str, int], ...]) -> LinearModel:
    laws = [station_law(skyhook_law(c_bounce, fc, zeta, measures="zd_c", force="F_bounce"), "bounce"),
            station_law(skyhook_law(c_pitch, fc, zeta, measures="thd_c", force="M_pitch"), "pitch")]
    demands = ("f_act_front", "f_act_rear") if actuator_hz is None else ("f_demand_front", "f_demand_rear")
    share = LinearModel(A=np.zeros((0, 0)), B=np.zeros((0, 2)), G=np.zeros((0, 0)), C=np.zeros((2, 0)),
                        D=[[0.5, 0.5 / l], [0.5, -0.5 / l]], H=np.zeros((2, 0)), states=(),
                        inputs=("F_bounce", "M_pitch"), disturbances=(), outputs=demands, roles=(), owners=(),
                        lift=np.zeros(0))
    lags = [] if actuator_hz is None else [
        station_law(first_order_lag(actuator_hz, signal=f"f_demand_{end}", output=f"f_act_{end}"), end)
        for end in ("front", "rear")]
    return mirrored_stations(interconnect(*laws, share, *lags), images)
