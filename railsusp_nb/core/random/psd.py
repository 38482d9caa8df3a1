"""The response to the random track in frequency: the response of an output to the leading wheelset's track velocity
(every other wheelset's exactly delayed), and the output's spectrum, that response squared times the track-velocity
spectrum."""

from __future__ import annotations

import numpy as np

from .. import _checks
from ..systems import LinearModel, frequency_response, wheelset_delays
from ..threads import single_threaded
from ..vehicle import RandomTrack

__all__ = ["track_response", "output_psd"]

# frequencies per batched solve of track_response
_CHUNK = 2048


@single_threaded
def track_response(system: LinearModel, track: RandomTrack, output: str, f_hz: object) -> np.ndarray:
    """Complex frequency response of ``output`` to the leading wheelset's track velocity for a system on several
    wheelsets running front first at the speed V of ``track``: Σ_j H_j(j2πf) e^{−j2πfτ_j}, H_j the response to
    wheelset j's track velocity and τ_j = (x_1 − x_j)/V its delay (:func:`railsusp_nb.core.systems.wheelset_delays`),
    at ``f_hz`` [Hz] (finite, > 0; any shape). For one wheelset it is :func:`railsusp_nb.frequency_response`. Same
    shape as ``f_hz``; (unit of the output)·s/m."""
    __tracebackhide__ = True
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.coach(railsusp_nb.MK3_COACH)")
    f = _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, strict=True, unit="Hz")
    tau = wheelset_delays(system, track.speed)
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


@single_threaded
def output_psd(system: LinearModel, track: RandomTrack, output: str, f_hz: object) -> np.ndarray:
    """One-sided PSD of ``output`` on the random ``track`` at ``f_hz`` > 0 [Hz]: |H(j2πf)|² S_ż, in (unit)²/Hz, for
    a system driven by one track velocity; for a system on several wheelsets |T(j2πf)|² S_ż with T the response to
    the leading wheelset's track velocity at ``track.speed`` (:func:`track_response`)."""
    __tracebackhide__ = True
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    _checks.instance("system", system, LinearModel, "a LinearModel")
    if len(system.disturbances) == 0:
        raise ValueError(f"output_psd drives a track velocity; this system has none ({system.disturbances})")
    with np.errstate(over="ignore", invalid="ignore"):
        response = (frequency_response(system, output, system.disturbances[0], f_hz) if len(system.disturbances) == 1
                    else track_response(system, track, output, f_hz))
        psd = np.abs(response) ** 2 * track.velocity_psd
    if not np.all(np.isfinite(psd)):
        f = np.broadcast_to(np.asarray(f_hz, dtype=float), psd.shape)[~np.isfinite(psd)]
        raise ValueError(f"f_hz holds {float(f.max())!r} Hz, where the PSD of {output!r} overflows (an output that "
                         "follows the track's random walk grows without bound towards 0 Hz); valid: frequencies at "
                         "which it is finite, higher ones")
    return psd
