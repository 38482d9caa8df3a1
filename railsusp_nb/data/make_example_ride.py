"""Write the small synthetic 3-axis recording shipped with the package, ``example_ride_3axis.csv``
(:data:`railsusp_nb.EXAMPLE_RIDE`), and print its EN 12299 comfort report.

Content (60 s at 200 Hz, accelerations in m/s² to 1 mm/s², deterministic):

* **z, vertical**: the quarter car's body acceleration z̈_v, passive MK III on RandomTrack(A_r = 2.5e-7 m,
  V = 31 m/s), :func:`railsusp_nb.simulate` at 1 kHz on the seeded track velocity (seed :data:`SEED_TRACK`); the
  first 20 s (the vehicle's start from rest) are dropped and every 5th sample kept (1.8e-6 of the body
  acceleration's mean square lies above the new Nyquist frequency of 100 Hz, so the decimation aliases nothing of
  note);
* **y, lateral** and **x, longitudinal**: synthetic and illustrative, not from a model or a measurement — stationary
  Gaussian noise with the PSD of a second-order resonance, |1 / (1 − (f/f₀)² + 2jζ f/f₀)|², lateral f₀ = 1.0 Hz,
  ζ = 0.15, r.m.s. 0.10 m/s² (a lateral body mode on a secondary suspension), longitudinal f₀ = 3.0 Hz, ζ = 0.3,
  r.m.s. 0.04 m/s²; drawn by random-phase Fourier synthesis over the 60 s (seed :data:`SEED_HORIZONTAL`) and
  scaled to the r.m.s. exactly.

The 1 mm/s² rounding adds white noise of r.m.s. 0.29 mm/s² (1 mm/s² / √12), under 1 % of the smallest axis'
r.m.s.; it changes an r.m.s. by its square, under 1e-4 relatively.

Run:  python -m railsusp_nb.data.make_example_ride   (rewrites the file; the tests check it is unchanged)
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..core.comfort import EXAMPLE_RIDE, Recording, comfort_report, read_recording, write_recording
from ..core.systems import simulate
from ..core.vehicle import MK3, RandomTrack, quarter_car, time_grid

__all__ = ["FS", "DURATION", "SEED_TRACK", "SEED_HORIZONTAL", "TRACK", "HORIZONTAL", "example", "write", "main"]

FS = 200.0
DURATION = 60.0
SEED_TRACK = 2013
SEED_HORIZONTAL = 2014
TRACK = RandomTrack(2.5e-7, 31.0)
#: axis → (f₀ [Hz], ζ, r.m.s. [m/s²]) of the synthetic horizontal axes
HORIZONTAL = {"y": (1.0, 0.15, 0.10), "x": (3.0, 0.3, 0.04)}
_FORMAT = "%.3f"
_COMMENT = (f"synthetic 3-axis ride for railsusp (python -m railsusp_nb.data.make_example_ride): {DURATION:g} s at "
            f"{FS:g} Hz, m/s^2 to 1 mm/s^2\n"
            f"z: quarter car MK III body acceleration, passive, RandomTrack(2.5e-7 m, 31 m/s), track seed {SEED_TRACK}\n"
            f"y, x: synthetic Gaussian noise with a resonance PSD (y: 1.0 Hz, zeta 0.15, 0.10 m/s^2 rms; "
            f"x: 3.0 Hz, zeta 0.3, 0.04 m/s^2 rms), seed {SEED_HORIZONTAL}")


def _vertical() -> np.ndarray:
    """60 s of the MK III body acceleration [m/s²] at 200 Hz (module docstring)."""
    preroll, dt = 20.0, 1e-3
    t = time_grid(preroll + DURATION, dt)
    ride = simulate(quarter_car(MK3), t, TRACK.sample_velocity(t, seed=SEED_TRACK))
    keep = round(preroll / dt)
    return ride["zdd_v"][keep:][::round(1.0 / (FS * dt))][: round(DURATION * FS)]


def _resonant_noise(f0: float, zeta: float, rms: float, rng: np.random.Generator) -> np.ndarray:
    """Gaussian noise [m/s²] on the 200 Hz grid with a second-order resonance's PSD shape, scaled to ``rms``."""
    n = round(DURATION * FS)
    f = np.fft.rfftfreq(n, 1.0 / FS)
    r = f / f0
    amplitude = 1.0 / np.abs(1.0 - r**2 + 2j * zeta * r)
    amplitude[0] = amplitude[-1] = 0.0            # no mean, no Nyquist term
    x = np.fft.irfft(amplitude * (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)), n)
    return rms * x / math.sqrt(np.mean(x**2))


def example() -> Recording:
    """The example recording, before rounding to 1 mm/s²."""
    rng = np.random.default_rng(SEED_HORIZONTAL)
    acc = {axis: _resonant_noise(*HORIZONTAL[axis], rng) for axis in ("y", "x")}
    acc["z"] = _vertical()
    return Recording(t0=0.0, fs=FS, acc=acc, source=EXAMPLE_RIDE.name)


def write(path: Path = EXAMPLE_RIDE) -> Recording:
    """Write the example to ``path``; returns the recording as read back from it."""
    write_recording(path, example(), units="m/s^2", acc_format=_FORMAT, comment=_COMMENT)
    return read_recording(path, units="m/s^2")


def main(path: Path = EXAMPLE_RIDE) -> None:
    """Write the example to ``path`` (default: the shipped file) and print its report."""
    report = comfort_report(write(path))
    print(f"wrote {path} ({path.stat().st_size / 1024:.0f} kB)")
    print(report.summary())


if __name__ == "__main__":
    main()
