"""Track inputs: the deterministic step and gradient transition, and the random track.

Every input is a track *vertical velocity* ż_t [m/s], the disturbance ζ of the model (paper, eq. (7)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _checks
from .._checks import MAX_SPEED

__all__ = ["step_velocity", "gradient_velocity", "GradientTransition", "RandomTrack", "time_grid", "MAX_SPEED",
           "MAX_SAMPLES", "checked_transition", "MAX_GRADIENT", "MAX_ACCEL_LIMIT", "HORIZON_RANGE",
           "MAX_TRANSITION_STEP"]

#: The most samples a time grid may have (10⁸: 800 MB per array of doubles).
MAX_SAMPLES = 100_000_000
#: The steepest gradient (10 %): the small-angle track model needs a small slope.
MAX_GRADIENT = 0.1
#: The largest vertical acceleration of a gradient transition [m/s²]: a vertical curve felt as 1 g is no track.
MAX_ACCEL_LIMIT = 10.0
#: The range of a gradient-transition run's horizon [s]: from 1 s to 1 h.
HORIZON_RANGE = (1.0, 3600.0)
#: The largest time step of a gradient-transition run [s] (10 ms), below a tenth of the fastest mode's period.
MAX_TRANSITION_STEP = 0.01


def time_grid(duration: float, dt: float) -> np.ndarray:
    """Uniform time grid ``0, dt, 2 dt, …, duration`` [s]: ``duration/dt + 1`` samples, so ``duration`` must be a
    whole number of steps (to 1e-9 relative: decimal steps such as 1e-3 are not exact in binary).

    >>> time_grid(1.0, 0.25).tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    """
    __tracebackhide__ = True
    duration = _checks.positive("duration", duration, "s")
    dt = _checks.positive("dt", dt, "s")
    n = round(duration / dt)
    if n + 1 > MAX_SAMPLES:
        raise ValueError(f"dt = {dt!r} s over duration = {duration!r} s makes {n + 1:.3g} samples; valid: at most "
                         f"{MAX_SAMPLES:.0e} samples (dt >= {duration / (MAX_SAMPLES - 1):.3g} s)")
    if n < 1:
        raise ValueError(f"dt = {dt!r} s is longer than duration = {duration!r} s; valid range: 0 < dt <= duration")
    if abs(n * dt - duration) > 1e-9 * duration:
        near = sorted({duration / max(1, math.floor(duration / dt)), duration / math.ceil(duration / dt)})
        raise ValueError(f"duration = {duration!r} s is not a whole number of steps dt = {dt!r} s (it would end at "
                         f"{n * dt:.6g} s); valid: a dt that divides it, e.g. "
                         + " or ".join(f"{v:.6g}" for v in near) + " s")
    return dt * np.arange(n + 1)


def _times(t: object) -> np.ndarray:
    __tracebackhide__ = True
    t = _checks.array("t", t, unit="s")
    if t.size < 2 or np.any(np.diff(t) <= 0):
        raise ValueError(f"t must hold at least 2 increasing times [s]; got {t.size} sample(s)"
                         + ("" if t.size < 2 else " that do not increase"))
    return t


def step_velocity(t: np.ndarray, height: float = 0.2, duration: float = 0.3, start: float = 1.0) -> np.ndarray:
    """The paper's "step" (Figure 3): a track-velocity pulse of ``height`` [m/s] for ``duration`` [s] from
    ``start`` [s]. The track rises ``height × duration`` (0.2 m/s × 0.3 s = 6 cm); a negative ``height`` is a
    step down. ``0 < |height| <= 10`` m/s (faster is no track).

    Sampled as ``height`` where ``start <= t < start + duration``: on a zero-order-hold grid whose step divides
    ``start`` and ``duration`` the rise is exact. The whole pulse must lie on the grid, ``t[0] <= start`` and
    ``start + duration <= t[-1]``: a pulse cut off by the grid's end would be a smaller step than the one asked
    for, and one after it no step at all."""
    __tracebackhide__ = True
    t = _times(t)
    height = _checks.non_zero("height", height, 10.0, "m/s")
    duration = _checks.positive("duration", duration, "s")
    start = _checks.non_negative("start", start, "s")
    if not t[0] <= start < t[-1]:
        raise ValueError(f"start = {start!r} s is off the time grid; valid range: {t[0]:g} to {t[-1]:g} s (t)")
    if start + duration > t[-1] * (1 + 1e-12):
        raise ValueError(f"duration = {duration!r} s runs past the end of the time grid; valid range: 0 < duration "
                         f"<= {t[-1] - start:g} s (t ends at {t[-1]:g} s, the pulse starts at {start:g} s)")
    # a relative guard so that grid points that are start + k dt in exact arithmetic fall on the intended side
    eps = 1e-9 * float(np.max(np.abs(t)))
    return np.where((t >= start - eps) & (t < start + duration - eps), height, 0.0)


def _gradient(gradient: object) -> float:
    __tracebackhide__ = True
    return _checks.non_zero("gradient", gradient, MAX_GRADIENT)


def _accel_limit(accel_limit: object) -> float:
    __tracebackhide__ = True
    accel_limit = _checks.positive("accel_limit", accel_limit, "m/s^2")
    if accel_limit > MAX_ACCEL_LIMIT:
        raise ValueError(f"accel_limit = {accel_limit!r} m/s^2 is out of range; valid range: 0 < accel_limit <= "
                         f"{MAX_ACCEL_LIMIT:g} m/s^2")
    return accel_limit


@dataclass(frozen=True)
class GradientTransition:
    """The gradient-transition run (the paper's §2): from level track onto ``gradient`` (1 % = 0.01; negative:
    downhill) with the vertical acceleration held at ``accel_limit`` [m/s²] (:func:`gradient_velocity`, from
    t = 0), simulated from rest for ``horizon`` [s]. The defaults are the paper's 1 % and 0.2 m/s², run for 30 s.

    Valid ranges: ``0 < |gradient| <=`` :data:`MAX_GRADIENT`, ``0 < accel_limit <=`` :data:`MAX_ACCEL_LIMIT` m/s²,
    ``horizon`` in :data:`HORIZON_RANGE` s; at a given speed the horizon must also outlast the ramp
    (:meth:`checked_horizon`)."""

    gradient: float = 0.01
    accel_limit: float = 0.2
    horizon: float = 30.0

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        object.__setattr__(self, "gradient", _gradient(self.gradient))
        object.__setattr__(self, "accel_limit", _accel_limit(self.accel_limit))
        object.__setattr__(self, "horizon", _checks.within("horizon", self.horizon, *HORIZON_RANGE, "s"))

    def climb(self, speed: float) -> float:
        """The vertical velocity on the gradient at ``speed`` [m/s]: gradient × speed [m/s]."""
        return self.gradient * speed

    def ramp(self, speed: float) -> float:
        """How long the transition lasts at ``speed`` [m/s]: |gradient| · speed / accel_limit [s]."""
        return abs(self.gradient) * speed / self.accel_limit

    def velocity(self, t: np.ndarray, speed: float, start: float = 0.0) -> np.ndarray:
        """The track velocity [m/s] of this transition at ``speed`` [m/s] on the grid ``t`` [s], from ``start``
        [s]: :func:`gradient_velocity`."""
        __tracebackhide__ = True
        return gradient_velocity(t, self.gradient, speed, self.accel_limit, start)

    def checked_horizon(self, speed: float, delay: float = 0.0) -> float:
        """The horizon [s], checked to let the transition end at the last wheelset, ``delay`` [s] behind the first,
        at ``speed`` [m/s]: a run that ends on the ramp reports a peak the vehicle has not reached yet."""
        __tracebackhide__ = True
        needed = delay + self.ramp(speed)
        if self.horizon < needed:
            where = "the rear wheelset has" if delay > 0.0 else "the vehicle has"
            raise ValueError(f"horizon = {self.horizon!r} s ends before {where} finished the gradient transition at "
                             f"{needed:.3g} s (speed {speed:g} m/s); valid range: {max(needed, HORIZON_RANGE[0]):.3g} "
                             f"to {HORIZON_RANGE[1]:g} s")
        return self.horizon

    def step(self, max_dt: float) -> float:
        """The largest step [s] a run may take on a system whose own limit is ``max_dt`` [s]: at most
        :data:`MAX_TRANSITION_STEP`."""
        return min(MAX_TRANSITION_STEP, max_dt)

    def grid(self, max_dt: float) -> np.ndarray:
        """The run's time grid [s]: the largest step of at most :meth:`step` (``max_dt``) that divides the
        horizon, so that every system the same limit allows is simulated on the same samples."""
        return time_grid(self.horizon, self.horizon / math.ceil(self.horizon / self.step(max_dt)))


def checked_transition(transition: object) -> GradientTransition:
    """``transition``, checked to be a :class:`GradientTransition` (``TypeError`` naming it otherwise)."""
    __tracebackhide__ = True
    return _checks.instance("transition", transition, GradientTransition,
                            "a GradientTransition, e.g. railsusp_nb.GradientTransition(gradient=0.02, horizon=20.0)")


@dataclass(frozen=True)
class RandomTrack:
    """Random vertical track irregularity at vehicle speed ``speed`` [m/s] with roughness factor ``A_r`` [m].

    Convention (Goodall and co-workers' line of work; **an assumption of ours: the paper does not print the
    formula**): the track displacement PSD is ``A_r / n²`` over spatial frequency ``n`` [cycle/m]. At speed V the
    temporal frequency is f = nV, so the displacement PSD is ``A_r V / f²`` and the track *velocity* PSD is white:

        S_ż(f) = (2π)² A_r V      one-sided, (m/s)²/Hz, 0 < f < ∞.

    The paper's roughness factor 2.5×10⁷ is a misprint of 2.5×10⁻⁷ m (notebook 01). Valid ranges: 1e-12 m <= A_r
    <= 1e-3 m (from glass-smooth to far rougher than any track: 2.5e-7 is a good main line) and 0.1 m/s <= speed
    <= 150 m/s (540 km/h)."""

    A_r: float = 2.5e-7
    speed: float = 31.0

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        object.__setattr__(self, "A_r", _checks.within("A_r", self.A_r, 1e-12, 1e-3, "m"))
        object.__setattr__(self, "speed", _checks.speed("speed", self.speed))

    @property
    def velocity_psd(self) -> float:
        """One-sided PSD of the track velocity, (m/s)²/Hz (white)."""
        return (2 * math.pi) ** 2 * self.A_r * self.speed

    @property
    def intensity(self) -> float:
        """Intensity W of the white track velocity, E[ζ(t)ζ(s)] = W δ(t−s), in m²/s: half the one-sided PSD.
        This is the W of the Lyapunov equation A P + P Aᵀ + G W Gᵀ = 0."""
        return 0.5 * self.velocity_psd

    def displacement_psd(self, f_hz: np.ndarray) -> np.ndarray:
        """One-sided PSD of the track displacement at temporal frequency ``f_hz`` > 0 [Hz], m²/Hz."""
        __tracebackhide__ = True
        f = _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, strict=True,
                          unit="Hz (the displacement PSD is infinite at 0)")
        return (self.A_r * self.speed / f**2).reshape(np.shape(f_hz))

    def sample_velocity(self, t: np.ndarray, seed: int) -> np.ndarray:
        """A seeded sample of the track velocity on the uniform grid ``t`` [s]: band-limited white noise, each
        sample held for dt, variance ``S_ż / (2 dt)`` — the zero-order-hold equivalent of intensity W, exact for
        the discretised model of :func:`railsusp_nb.simulate` to first order in dt."""
        __tracebackhide__ = True
        t = _times(t)
        steps = np.diff(t)
        dt = float(steps.mean())
        if np.max(np.abs(steps - dt)) > 1e-9 * dt:
            raise ValueError("t must be a uniform grid: the white-noise variance S/(2 dt) needs one dt")
        rng = np.random.default_rng(_checks.integer("seed", seed))
        return rng.normal(0.0, math.sqrt(self.velocity_psd / (2 * dt)), t.size)


def gradient_velocity(t: np.ndarray, gradient: float = GradientTransition.gradient, speed: float = RandomTrack.speed,
                      accel_limit: float = GradientTransition.accel_limit, start: float = 1.0) -> np.ndarray:
    """The deterministic gradient transition: from level track onto a ``gradient`` (1 % = 0.01; negative:
    downhill) at ``speed`` [m/s], the vertical velocity moving to ``gradient × speed`` with the vertical acceleration
    held at ``accel_limit`` [m/s²], from ``start`` [s], which must lie on the grid ``t``. ``0 < |gradient| <=``
    :data:`MAX_GRADIENT`; ``0.1 <= speed <= 150`` m/s as :class:`RandomTrack`; ``0 < accel_limit <=``
    :data:`MAX_ACCEL_LIMIT` m/s². :class:`GradientTransition` holds a run's gradient, limit and horizon."""
    __tracebackhide__ = True
    t = _times(t)
    gradient = _gradient(gradient)
    speed = _checks.speed("speed", speed)
    accel_limit = _accel_limit(accel_limit)
    start = _checks.non_negative("start", start, "s")
    if not t[0] <= start < t[-1]:
        raise ValueError(f"start = {start!r} s is off the time grid; valid range: {t[0]:g} to {t[-1]:g} s (t)")
    climb = gradient * speed
    return math.copysign(1.0, climb) * np.clip(accel_limit * (t - start), 0.0, abs(climb))
