"""Independent estimates of a stationary r.m.s., to check the covariance analysis of
:func:`railsusp_nb.stationary_rms`: the integral of the output PSD, and a long seeded time simulation. For a
vehicle on several wheelsets the PSD integral is the quadrature of :mod:`railsusp_nb.core.random.delayed_spectrum` (the
wheelsets' delays oscillate in the integrand; a general-purpose adaptive rule does not reach 1e-6 there), the
simulation applies the exact delays (:func:`railsusp_nb.simulate` with the track's speed)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import integrate

from .. import _checks
from ..systems import LinearModel, modes, simulate, wheelset_delays
from ..threads import single_threaded
from ..vehicle import RandomTrack, time_grid
from .delayed import delayed_relative, refusals
from .delayed_spectrum import spectral_variances
from .psd import output_psd
from .stationary import track_relative

__all__ = ["rms_from_psd", "SimulatedRms", "rms_from_simulation"]


def _stationary(system: LinearModel, outputs: tuple[str, ...], lift: np.ndarray | None, track: RandomTrack
                ) -> tuple[str, ...]:
    """``outputs``, if each has a stationary r.m.s. (about ``lift``, as in :func:`railsusp_nb.stationary_rms`; at
    the track's speed for a system on several wheelsets) the estimate can converge to; otherwise the refusal of
    ``stationary_rms`` (an unstable system raises :class:`railsusp_nb.NotStableError`): a cross-check of a number
    that does not exist would return one all the same."""
    __tracebackhide__ = True
    if len(system.tracks) > 1:
        refused = refusals(delayed_relative(system), wheelset_delays(system, track.speed))
    else:
        refused = track_relative(system, lift).refused
    for name in outputs:
        system.output_index(name)
        if name in refused:
            raise ValueError(f"output {name!r} has no finite stationary r.m.s. to estimate: {refused[name]}")
    return outputs


@single_threaded
def rms_from_psd(system: LinearModel, track: RandomTrack, outputs: str | tuple[str, ...],
                 lift: np.ndarray | None = None) -> dict[str, float]:
    """r.m.s. of ``outputs`` (a name or a sequence of names) of ``system`` on ``track``, SI units, as
    sqrt(∫₀^∞ S_y(f) df) by adaptive quadrature (scipy ``quad``), split at the natural frequency of every mode so
    that no resonance peak is stepped over, with the tail above the last split integrated to infinity; for a system
    on several wheelsets by the quadrature of :func:`railsusp_nb.core.random.delayed_spectrum.spectral_variances`
    at the track's speed. Refuses what :func:`railsusp_nb.stationary_rms` refuses (``lift`` as there)."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel")
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    outputs = _stationary(system, _checks.names("outputs", outputs, system.outputs), lift, track)
    if len(system.tracks) > 1:
        variance, _ = spectral_variances(delayed_relative(system), wheelset_delays(system, track.speed),
                                         track.intensity, np.array([system.output_index(name) for name in outputs]))
        return {name: float(np.sqrt(v)) for name, v in zip(outputs, variance)}
    splits = sorted({0.0, *(m.natural_hz for m in modes(system) if m.natural_hz > 0)})
    splits.append(10.0 * splits[-1])
    return {name: _psd_rms(system, track, name, splits) for name in outputs}


def _psd_rms(system: LinearModel, track: RandomTrack, output: str, splits: list[float]) -> float:
    def psd(f: float) -> float:
        return float(output_psd(system, track, output, np.array([max(f, 1e-12)]))[0])

    total = sum(integrate.quad(psd, a, b, limit=400, epsabs=0.0, epsrel=1e-10)[0]
                for a, b in zip(splits, splits[1:]))
    total += integrate.quad(psd, splits[-1], np.inf, limit=400, epsabs=0.0, epsrel=1e-10)[0]
    return float(np.sqrt(total))


@dataclass(frozen=True)
class SimulatedRms:
    """r.m.s. of a simulated output and its standard error (from batch means), SI units."""

    rms: float
    stderr: float


@single_threaded
def rms_from_simulation(system: LinearModel, track: RandomTrack, outputs: str | tuple[str, ...],
                        duration: float = 2200.0, dt: float = 1e-3, seed: int = 2024, discard: float = 200.0,
                        batches: int = 40, lift: np.ndarray | None = None) -> dict[str, SimulatedRms]:
    """r.m.s. of ``outputs`` over a seeded simulation of ``duration`` [s] at step ``dt`` [s] on ``track``, after
    discarding the start-up transient (``discard`` [s], the system starts at rest).

    The standard error comes from ``batches`` consecutive batches: each much longer than the correlation time of
    the response (seconds, for the body mode), so their mean squares are nearly independent. A system on several
    wheelsets runs at the track's speed with exact delays: ``dt`` must divide each of them
    (:func:`railsusp_nb.core.systems.delays.delay_step`) and ``duration`` must be a whole number of steps."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel")
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    outputs = _stationary(system, _checks.names("outputs", outputs, system.outputs), lift, track)
    t = time_grid(duration, dt)
    discard = _checks.non_negative("discard", discard, "s")
    batches = _checks.integer("batches", batches, minimum=2)
    if not discard < duration:
        raise ValueError(f"discard = {discard!r} s must be shorter than duration = {duration!r} s")
    _checks.integer("seed", seed)
    if np.count_nonzero(t >= discard) < 10 * batches:
        raise ValueError(f"batches = {batches} needs at least {10 * batches} samples after the discarded start; "
                         "lengthen the run or use fewer batches")
    response = simulate(system, t, track.sample_velocity(t, seed=seed), speed=track.speed)
    found = {}
    for name in outputs:
        y = response[name][t >= discard]
        mean_squares = (y[: y.size // batches * batches] ** 2).reshape(batches, -1).mean(axis=1)
        rms = float(np.sqrt(mean_squares.mean()))
        # error propagation: d(rms) = d(ms) / (2 rms)
        stderr = float(mean_squares.std(ddof=1) / np.sqrt(batches) / (2.0 * rms)) if rms > 0 else 0.0
        found[name] = SimulatedRms(rms=rms, stderr=stderr)
    return found
