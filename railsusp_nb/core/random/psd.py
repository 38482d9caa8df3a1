"""The spectrum of an output on the random track: the response to the leading wheelset's track velocity, squared,
times the track-velocity spectrum."""

from __future__ import annotations

import numpy as np

from .. import _checks
from ..systems import LinearModel, frequency_response, track_response
from ..threads import single_threaded
from ..vehicle import RandomTrack

__all__ = ["output_psd"]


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
                    else track_response(system, output, f_hz, track.speed))
        psd = np.abs(response) ** 2 * track.velocity_psd
    if not np.all(np.isfinite(psd)):
        f = np.broadcast_to(np.asarray(f_hz, dtype=float), psd.shape)[~np.isfinite(psd)]
        raise ValueError(f"f_hz holds {float(f.max())!r} Hz, where the PSD of {output!r} overflows (an output that "
                         "follows the track's random walk grows without bound towards 0 Hz); valid: frequencies at "
                         "which it is finite, higher ones")
    return psd
