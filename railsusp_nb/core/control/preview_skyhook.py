"""A practical wheelbase-preview law for a whole coach: the local skyhook at both ends plus, at the rear end, a
feed-forward of the track that the front bogie's axlebox accelerometers measured 2l/V earlier.

**The signal.** The wheelsets follow the rails, so an accelerometer on a front axlebox measures the rail's
acceleration there and nothing of the coach's response: delayed by the bogie spacing over the speed, 2l/V, it is the
rear wheelset's input. The feed-forward is therefore open loop: it adds a response to the track and cannot make the
loop unstable, whatever its gain (the loop's poles are the local skyhook's and the feed-forward's own, its filters'
and its predicted bogie's, all stable). A signal from the bogie frame or the body, delayed ~0.5 s in a loop through
the body, could.

**The estimate.** Each accelerometer's signal goes through the practical skyhook's integrator and second-order
high-pass filter (:class:`railsusp_nb.Skyhook`, the same ``fc`` and ``zeta``), whose two states are a band-limited
rail height ẑ = a/(s² + 2ζω_c s + ω_c²) and velocity ż̂ = s ẑ. Both vanish on a constant rail velocity: on a gradient
the feed-forward dies out and the coach settles as under the local skyhook alone. Filtering and delaying commute (both
linear and time-invariant), so the law is realised as the filter acting on the rail velocity at the place the signal
applies to — a tap (1 + e)·2l behind each front wheelset, e the relative delay error — which is how the package's
exact delayed machinery (:func:`railsusp_nb.ride_quality`, :func:`railsusp_nb.simulate`, …) takes it; with e = 0 the
taps are the rear wheelsets and share their names. The accelerometer signal itself, the derivative of a white
velocity, never appears: the filter's second state is written as η = ż̂ − w on the rail velocity w.

**The feed-forward.** From the two estimated rails, a model of the rear bogie predicts its bounce — the coach's own
equations of the rear bogie's bounce and (air spring) its mid-point on its primary and secondary suspension, with the
body held still — and with it the force f̂ the rear secondary transmits to the body from the bogie's motion. The
rear actuator cancels the fraction ``gain`` of it: f_rear = f_skyhook,rear − g f̂. At g = 1 the rear end no longer
feels its bogie above f_c (as if its secondary hung from the sky), at the price of following the track less; g = 2
leaves the same force reversed, so 0 <= g <= 2 spans the useful laws. The forces and rows are in SI units (N, m, m/s).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..systems import LinearModel, interconnect, rename
from ..vehicle import CoachParams
from .skyhook import Skyhook, actuator_stations

__all__ = ["PreviewSkyhook", "DELAY_ERRORS"]

#: The range of relative delay errors e accepted, (−0.5, 0.5): taps from half to one and a half bogie spacings behind
#: the front bogie's wheelsets, always behind the leading wheelset (a speed error ε gives e = 1/(1 + ε) − 1, so
#: speeds from −33 % to +100 % off).
DELAY_ERRORS = (-0.5, 0.5)
_FRONT, _REAR = ("zd_t1", "zd_t2"), ("zd_t3", "zd_t4")     # the signal's wheelsets and the ones it predicts
_PREDICTED = ("z_b2", "z_m2")        # the owners of the rear bogie's bounce and its air-spring mid-point


@dataclass(frozen=True)
class PreviewSkyhook:
    """The local skyhook (:class:`railsusp_nb.Skyhook` with ``c_sky`` [N·s/m], ``fc`` [Hz], ``zeta``: c_sky/2 at each
    end of a coach) plus, at the rear end, the feed-forward of the module docstring with ``gain`` (dimensionless, the
    fraction of the rear secondary's predicted bogie-side force cancelled), from the front bogie's axlebox
    accelerometers delayed by 2l/V·(1 + ``delay_error``): a controller estimating the speed with a relative error ε
    has ``delay_error`` = 1/(1 + ε) − 1 (:meth:`with_speed_error`). ``gain = 0`` is the local skyhook.

    Valid ranges: ``c_sky``, ``fc``, ``zeta`` as :class:`railsusp_nb.Skyhook` (fc not None: the estimate needs its
    filter); 0 <= gain <= 2; ``delay_error`` within :data:`DELAY_ERRORS`. Closed with :func:`railsusp_nb.close_loop`
    around a coach, :func:`railsusp_nb.coach`, whose wheelset positions and bogie equations it needs. Every
    stationary figure is exact at any delay error; a time simulation (:func:`railsusp_nb.simulate`,
    :func:`railsusp_nb.gradient_entry`) needs a grid on which every delay is whole, so taps whose distances are whole
    micrometres (a ``delay_error`` of 0.02, not 1/1.02 − 1)."""

    c_sky: float
    gain: float
    fc: float = 0.1
    zeta: float = 0.7
    delay_error: float = 0.0

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        if self.fc is None:
            raise ValueError("fc = None is not a filter; valid range: 1e-4 to 100 Hz (the preview estimates the rail "
                             "from its acceleration through the practical skyhook's filter)")
        local = Skyhook(self.c_sky, self.fc, self.zeta)           # c_sky, fc and zeta checked as the skyhook's
        for name in ("c_sky", "fc", "zeta"):
            object.__setattr__(self, name, getattr(local, name))
        object.__setattr__(self, "gain", _checks.within("gain", self.gain, 0.0, 2.0, "(the fraction cancelled)"))
        low, high = DELAY_ERRORS
        valid = f"{low:g} < delay_error < {high:g} (the taps stay well behind the leading wheelset)"
        error = _checks.real("delay_error", self.delay_error, valid)
        if not low < error < high:
            raise ValueError(f"delay_error = {self.delay_error!r} is out of range; valid range: {valid}")
        object.__setattr__(self, "delay_error", error)

    def with_speed_error(self, speed_error: float) -> "PreviewSkyhook":
        """This law run with a speed estimate ``speed_error`` (relative, e.g. 0.02 for 2 % fast) off: its delay
        2l/(V(1 + ε)) is 2l/V·(1 + e) with e = 1/(1 + ε) − 1, which must lie within :data:`DELAY_ERRORS`."""
        __tracebackhide__ = True
        valid = "-1/3 < speed_error < 1 (relative), the speed errors whose delay error is within DELAY_ERRORS"
        eps = _checks.real("speed_error", speed_error, valid)
        if not -1.0 / 3.0 < eps < 1.0:
            raise ValueError(f"speed_error = {speed_error!r} is out of range; valid range: {valid}")
        return dataclasses.replace(self, delay_error=1.0 / (1.0 + eps) - 1.0)

    def realisation(self) -> LinearModel:
        """Refused: the feed-forward needs the coach's wheelset positions and rear bogie; :func:`railsusp_nb.close_loop`
        uses :meth:`realisation_for` with the plant."""
        raise ValueError("a preview skyhook predicts the rear bogie from the front's track: close it around a coach, "
                         "railsusp_nb.close_loop(railsusp_nb.coach(params), controller)")

    def realisation_for(self, system: LinearModel) -> LinearModel:
        """The block for the coach ``system``: the local skyhook measuring ``zdd_front``, ``zdd_rear`` and driving
        ``f_act_front``, ``f_act_rear`` (its rear force also an output, ``f_skyhook_rear``), with the feed-forward
        ``f_preview_rear`` [N] added at the rear; disturbances the rail velocities at the two taps (module docstring),
        each integrated by a track state (the coach's own ``z_t3``, ``z_t4`` when ``delay_error`` is 0)."""
        __tracebackhide__ = True
        _checks.instance("system", system, LinearModel, "a coach, railsusp_nb.coach(params)")
        if not isinstance(system.params, CoachParams) or \
                tuple(force for force, _ in actuator_stations(system)) != ("f_act_front", "f_act_rear") or \
                not set(_FRONT + _REAR) <= set(system.disturbances):
            raise ValueError(f"controller = {self!r} is a preview law of a coach, but the model given has inputs "
                             f"{system.inputs}, disturbances {system.disturbances} and "
                             f"{type(system.params).__name__}; valid: a coach in side view, railsusp_nb.coach(params)")
        return _block(self.c_sky, self.gain, self.fc, self.zeta, self.delay_error, system)


@functools.lru_cache(maxsize=1024)   # immutable blocks; the gain criterion and tables ask for the same law again
def _block(c_sky: float, gain: float, fc: float, zeta: float, delay_error: float, system: LinearModel
           ) -> LinearModel:
    local = rename(Skyhook(c_sky, fc, zeta).realisation_for(system), outputs={"f_act_rear": "f_skyhook_rear"})
    # the law is not front-rear symmetric: its states keep no mirror image
    return interconnect(dataclasses.replace(local, mirror={}), _feed_forward(gain, fc, zeta, delay_error, system))


def _feed_forward(gain: float, fc: float, zeta: float, delay_error: float, system: LinearModel) -> LinearModel:
    """The rear feed-forward as a block (module docstring): states the filter (ẑ, η) of each tap, the predicted rear
    bogie and the taps' track states; input ``f_skyhook_rear``, outputs ``f_act_rear`` and ``f_preview_rear``."""
    w = 2.0 * math.pi * fc
    predicted = [i for i, owner in enumerate(system.owners) if owner in _PREDICTED]
    rails = [system.state_index(system.tracks[d]) for d in _REAR]
    columns = [system.disturbances.index(d) for d in _REAR]
    body, actuator = system.state_index("zd_c"), system.inputs.index("f_act_rear")
    # the predicted states' force on the body in units of the rear actuator's (collocated with the secondary)
    force = system.A[body, predicted] / system.B[body, actuator]
    x = system.positions
    if delay_error == 0.0:            # the taps are the rear wheelsets: their names, so that the joining merges them
        disturbances, tracks = _REAR, tuple(system.tracks[d] for d in _REAR)
        taps, tap_owners = tuple(x[d] for d in _REAR), tuple(system.owners[i] for i in rails)
    else:
        disturbances, tracks = ("zd_tap1", "zd_tap2"), ("z_tap1", "z_tap2")
        taps = tuple(x[rear] - delay_error * (x[front] - x[rear]) for front, rear in zip(_FRONT, _REAR))
        tap_owners = ("preview tap 1", "preview tap 2")
    m, n = len(predicted), 4 + len(predicted) + 2
    A, G = np.zeros((n, n)), np.zeros((n, 2))
    p = slice(4, 4 + m)
    A[p, p] = system.A[np.ix_(predicted, predicted)]
    for k in range(2):
        z, eta = 2 * k, 2 * k + 1
        # ẑ' = η + w, η' = −ω² ẑ − 2ζω (η + w): the skyhook's filter of the integrated acceleration
        A[z, eta], G[z, k] = 1.0, 1.0
        A[eta, z], A[eta, eta], G[eta, k] = -w * w, -2.0 * zeta * w, -2.0 * zeta * w
        # the predicted bogie on the estimated rail: its height through the primary spring, ż̂ = η + w its damper
        A[p, z] += system.A[predicted, rails[k]]
        A[p, eta] += system.G[predicted, columns[k]]
        G[p, k] += system.G[predicted, columns[k]]
    G[4 + m:] = np.eye(2)
    C = np.zeros((2, n))
    C[:, p] = -gain * force
    names = tuple(f"{a}_preview_{k + 1}" for k in range(2) for a in ("z_rail", "eta"))
    return LinearModel(
        A=A, B=np.zeros((n, 1)), G=G, C=C, D=np.array([[1.0], [0.0]]), H=np.zeros((2, 2)),
        states=names + tuple(f"{system.states[i]}_preview" for i in predicted) + tracks,
        inputs=("f_skyhook_rear",), disturbances=disturbances, outputs=("f_act_rear", "f_preview_rear"),
        roles=("controller",) * (n - 2) + ("track", "track"),
        owners=("preview filter",) * 4 + ("preview bogie",) * m + tap_owners,
        lift=np.concatenate([np.zeros(n - 2), np.ones(2)]), tracks=dict(zip(disturbances, tracks)),
        labels={"preview filter": "the preview's estimate of the rear rails",
                "preview bogie": "the preview's predicted rear bogie"},
        positions=dict(zip(disturbances, taps)))
