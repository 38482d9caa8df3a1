"""Robustness of a controller on the quarter car: stability margins with the loop broken at the actuator, and the
random-track r.m.s. when the plant's parameters are off while the controller is not.

**Margins.** With the loop cut at the actuator force the return ratio is L(s) = −G(s), G the transfer from the force
that acts on the plant to the force the controller then demands (negative-feedback convention: the closed loop is
stable and 1 + L has no zeros in the right half plane). The *gain margins* are the exact interval
(k_down, k_up) around 1 of gains k in series with the actuator for which the closed loop stays asymptotically
stable — found from the closed-loop eigenvalues (a scan over 1e−4 … 1e4, edges by bisection), so they hold for
open-loop-unstable controllers too (an LQG controller can be). The *phase margin* is the least phase change, lag
or lead, that puts L(jω_c) on −1 at a gain crossover |L(jω_c)| = 1: 180° − |∠L(jω_c)|, the least over the
crossovers; the *delay margin* is the least pure delay at the actuator that destabilises: the lag
(∠L + 180°) mod 360° needed at a crossover over its frequency, the least over the crossovers.

The broken loop is built by the one interconnection helper (the controller's force renamed ``f_ctrl``, so the
plant's ``f_act`` stays an input) and analysed in track-relative coordinates (the track state is not moved by
the actuator).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from . import _checks
from .control import Controller
from .estimation import SensorNoise, lqg_at_deflection, noisy_ride_quality
from .interconnect import interconnect, rename
from .model import LinearModel, quarter_car
from .params import VehicleParams
from .ride import ride_quality
from .stationary import NotStableError, stable
from .threads import single_threaded
from .track import RandomTrack
from .units import RmsDisplay

__all__ = ["Margins", "loop_at_actuator", "margins", "ParameterCase", "parameter_errors", "RecoveryRow",
           "recovery_sweep"]

_K_RANGE = (1e-4, 1e4)


def loop_at_actuator(model: LinearModel, controller: Controller) -> tuple[np.ndarray, ...]:
    """``(A, B, C, D)`` of G(s), the transfer from the force acting on ``model`` (``f_act`` [N]) to the force
    ``controller`` demands [N], with the loop cut at the actuator, in track-relative coordinates; L = −G."""
    __tracebackhide__ = True
    _checks.instance("model", model, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    _checks.instance("controller", controller, Controller, "a controller with realisation()")
    block = controller.realisation()
    if "f_act" not in block.outputs:
        raise ValueError(f"the controller's outputs are {block.outputs}; valid: a block that drives 'f_act'")
    broken = interconnect(model, rename(block, outputs={"f_act": "f_ctrl"}))
    keep = np.array([s not in broken.tracks.values() for s in broken.states])
    if np.abs(broken.A @ broken.lift).max() > 1e-9 * np.abs(broken.A).max():
        raise ValueError("lifting the loop with the track is not an equilibrium: the controller feeds back an "
                         "absolute displacement")
    y, u = broken.output_index("f_ctrl"), broken.inputs.index("f_act")
    return (broken.A[keep][:, keep], broken.B[keep][:, [u]], broken.C[[y]][:, keep], broken.D[[y]][:, [u]])


@dataclass(frozen=True)
class Margins:
    """Gain margins ``gain_down`` < 1 < ``gain_up`` (factors on the actuator gain; 0 or inf: stable over the whole
    scan 1e−4 … 1e4), the phase margin ``phase_deg`` [°, 0 … 180] at the crossover ``crossover_hz`` [Hz] and
    ``delay_s`` [s], the least actuator delay that destabilises (both ``inf`` if |L| never crosses 1)."""

    gain_down: float
    gain_up: float
    phase_deg: float
    crossover_hz: float
    delay_s: float

    @property
    def gain_up_db(self) -> float:
        """``gain_up`` in dB."""
        return 20.0 * math.log10(self.gain_up) if math.isfinite(self.gain_up) else math.inf


def _stable(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, k: float) -> bool:
    loop = 1.0 - k * float(D[0, 0])          # u = k (C x + D u)
    if abs(loop) < 1e-12:
        return False
    closed = A + k * B @ C / loop
    return bool(stable(np.linalg.eigvals(closed).real, np.abs(closed).max()))


def _edge(A, B, C, D, inside: float, outside: float) -> float:
    for _ in range(60):
        mid = math.sqrt(inside * outside)
        if _stable(A, B, C, D, mid):
            inside = mid
        else:
            outside = mid
    return math.sqrt(inside * outside)


@single_threaded
def margins(model: LinearModel, controller: Controller) -> Margins:
    """Gain, phase and delay margins of ``controller`` on ``model`` with the loop cut at the actuator (module
    docstring). Raises :class:`railsusp_nb.NotStableError` if the nominal closed loop is not asymptotically
    stable."""
    __tracebackhide__ = True
    A, B, C, D = loop_at_actuator(model, controller)
    if not _stable(A, B, C, D, 1.0):
        raise NotStableError("the nominal closed loop is not asymptotically stable: no margins")
    grid = np.geomspace(*_K_RANGE, 801)
    ok = np.array([_stable(A, B, C, D, k) for k in grid])
    i1 = int(np.searchsorted(grid, 1.0))
    up = np.flatnonzero(~ok[i1:])
    down = np.flatnonzero(~ok[:i1][::-1])
    gain_up = math.inf if up.size == 0 else _edge(A, B, C, D, max(1.0, grid[i1 + up[0] - 1]), grid[i1 + up[0]])
    gain_down = 0.0 if down.size == 0 else _edge(A, B, C, D, min(1.0, grid[i1 - down[0]]), grid[i1 - 1 - down[0]])

    def loop_gain(w: float) -> complex:
        return -complex((C @ np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, B))[0, 0] + D[0, 0])

    w = np.geomspace(1e-3, 1e5, 4001)
    magnitude = np.log(np.abs([loop_gain(x) for x in w]))
    phase, crossover, delay = math.inf, math.inf, math.inf
    for j in np.flatnonzero(np.sign(magnitude[:-1]) != np.sign(magnitude[1:])):
        wc = math.exp(optimize.brentq(lambda x: math.log(abs(loop_gain(math.exp(x)))), math.log(w[j]),
                                      math.log(w[j + 1]), xtol=1e-12))
        angle = math.degrees(np.angle(loop_gain(wc)))          # in (−180°, 180°]
        if 180.0 - abs(angle) < phase:
            phase, crossover = 180.0 - abs(angle), wc / (2 * math.pi)
        lag = (angle + 180.0) % 360.0 or 360.0                  # the lag a delay must add to reach −1
        delay = min(delay, math.radians(lag) / wc)
    return Margins(gain_down=gain_down, gain_up=gain_up, phase_deg=phase, crossover_hz=crossover, delay_s=delay)


@dataclass(frozen=True)
class ParameterCase(RmsDisplay):
    """The nominal controller on a plant with body mass ``m_b_factor`` × nominal and air-spring volume stiffness
    ``k_sz_factor`` × nominal: ``stable`` and the random-track r.m.s. ``acc`` [m/s²], ``defl`` [m], ``force`` [N]
    (NaN where unstable: read ``stable``)."""

    m_b_factor: float
    k_sz_factor: float
    stable: bool
    acc: float
    defl: float
    force: float


@single_threaded
def parameter_errors(params: VehicleParams, controller: Controller, track: RandomTrack,
                     factors: object = (0.8, 1.0, 1.2), noise: SensorNoise | None = None) -> list[ParameterCase]:
    """``controller`` (designed for ``params``) on the quarter car with m_b and k_sz each scaled by every one of
    ``factors`` (> 0), the controller unchanged; with the sensor ``noise`` if given
    (:func:`railsusp_nb.core.estimation.noisy_ride_quality`)."""
    __tracebackhide__ = True
    _checks.instance("params", params, VehicleParams, "a VehicleParams, e.g. railsusp_nb.MK3")
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    f = _checks.array("factors", factors, minimum=0.0, strict=True)
    cases = []
    for fm in f:
        for fk in f:
            plant = params.replace(m_b=params.m_b * fm, k_sz=params.k_sz * fk)
            try:
                rq = (ride_quality(plant, controller, track) if noise is None
                      else noisy_ride_quality(plant, controller, track, noise))
            except NotStableError:
                cases.append(ParameterCase(float(fm), float(fk), False, math.nan, math.nan, math.nan))
                continue
            cases.append(ParameterCase(float(fm), float(fk), True, rq.acc, rq.defl, rq.force))
    return cases


@dataclass(frozen=True)
class RecoveryRow(RmsDisplay):
    """An LQG design at one deflection budget with fictitious actuator-noise intensity ``recovery`` [N²·s] in its
    Kalman filter: multiplier ``q``, nominal r.m.s. ``acc`` [m/s²], ``defl`` [m], ``force`` [N] (sensor noise
    included), its ``margins``, and over the ±20 % m_b/k_sz grid of :func:`parameter_errors` the number of
    ``unstable`` cases and the largest r.m.s. acceleration ``worst_acc`` [m/s²] of the stable ones."""

    recovery: float
    q: float
    acc: float
    defl: float
    force: float
    margins: Margins
    unstable: int
    worst_acc: float

    @property
    def worst_acc_pct_g(self) -> float:
        """``worst_acc`` in % of standard gravity."""
        return 100.0 * self.worst_acc / 9.80665


@single_threaded
def recovery_sweep(params: VehicleParams, track: RandomTrack, defl_rms: float, recoveries: object,
                   noise: SensorNoise = SensorNoise()) -> list[RecoveryRow]:
    """Loop-transfer recovery at the plant input (Doyle & Stein 1979): the LQG at ``defl_rms`` [m] for each
    fictitious actuator-noise intensity of ``recoveries`` (>= 0, N²·s), its margins and its r.m.s. under ±20 %
    parameter errors — robustness bought with acceleration."""
    __tracebackhide__ = True
    model = quarter_car(params)
    rows = []
    for recovery in _checks.array("recoveries", recoveries, minimum=0.0):
        controller = lqg_at_deflection(params, track, defl_rms, noise, float(recovery))
        rq = noisy_ride_quality(params, controller, track, noise)
        cases = parameter_errors(params, controller, track, (0.8, 1.0, 1.2), noise)
        rows.append(RecoveryRow(recovery=float(recovery), q=controller.q, acc=rq.acc, defl=rq.defl, force=rq.force,
                                margins=margins(model, controller), unstable=sum(not c.stable for c in cases),
                                worst_acc=max(c.acc for c in cases if c.stable)))
    return rows
