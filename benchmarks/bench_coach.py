"""The whole coach in side view, each measurement against its baseline in the same run.

Run: .venv/bin/python benchmarks/bench_coach.py
Targets (issue 14): one side-view design point (all r.m.s. with exact delays) <= 5 ms; the coach panel's update
<= 100 ms; simulate with delays >= 50x scipy.signal.lsim on the same input.

Baselines:
* design point: the same r.m.s. values by the frequency-domain quadrature of the spectrum (the independent method of
  railsusp_nb.core.random.delayed_spectrum, the exact alternative to the closed form);
* panel: the same numbers and figure computed and re-plotted from scratch with pyplot, saved as PNG;
* simulate: scipy.signal.lsim(interp=False) on the closed loop with each wheelset's delayed input built by hand.

For simulate the script also times the blocked recursion's output product alone, on arrays of the same sizes, to
show where the time goes.
No thread variable is set: the package limits its own BLAS threads (railsusp_nb.core.threads); each of our timings
is printed beside the same forced single-threaded, and each baseline is timed at its best of one thread and the default.
"""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy import signal

import railsusp_nb as rs
from _timing import baseline_seconds, median_seconds, output_product_seconds, threads_row
from railsusp_nb.core.random import delayed_relative, spectral_variances
from railsusp_nb.core.systems import wheelset_delays, whole_sample_shifts
from railsusp_nb.present.coach_widgets import CoachPanel

TRACK = rs.RandomTrack(2.5e-7, 31.0)


def design_point() -> None:
    print("one design point: local practical skyhook (a new c_sky on every call), r.m.s. with exact delays")
    for name, params in (("MK3_COACH", rs.MK3_COACH), ("MANCHESTER_BENCHMARK", rs.MANCHESTER_BENCHMARK)):
        plant = rs.coach(params)
        gains = iter(np.linspace(20e3, 60e3, 100_000))
        print(f"  {name}:")
        ride = threads_row("  ride_quality (7 r.m.s.: 3 positions, 2 deflections, 2 forces)",
                           lambda: rs.ride_quality(params, rs.Skyhook(next(gains), 0.1, 0.7), TRACK),
                           repeats=401, warmup=10, width=66)

        def every_output():
            return rs.stationary_rms(rs.close_loop(plant, rs.Skyhook(next(gains), 0.1, 0.7)), TRACK)

        everything = median_seconds(every_output, repeats=401, warmup=10)
        count = len(every_output())

        def quadrature():
            system = rs.close_loop(plant, rs.Skyhook(next(gains), 0.1, 0.7))
            rows = np.array([system.output_index(n) for n in ("zdd_c", "zdd_front", "zdd_rear", "defl_front",
                                                              "defl_rear", "f_act_front", "f_act_rear")])
            return spectral_variances(delayed_relative(system), wheelset_delays(system, TRACK.speed), TRACK.intensity,
                                      rows)

        base = baseline_seconds(quadrature, repeats=7)
        print(f"    {'the design point target':64s} {'<= 5':>8s} ms")
        print(f"    close_loop + stationary_rms of all {count} finite outputs          {1e3 * everything:8.3f} ms")
        print(f"    the same 7 by quadrature of the spectrum                        {1e3 * base:8.1f} ms")
        print(f"    ratio quadrature / ride_quality                                 {base / ride:8.0f}")


def panel_update() -> None:
    panel = CoachPanel(rs.MK3_COACH, TRACK)
    values = iter(np.tile([40.0, 35.0, 45.0, 30.0], 20))
    print("coach panel update (compute with exact delays + redraw on Agg + PNG), medians")
    update = threads_row("c_bounce slider release, lines moved in place (target <= 100)",
                         lambda: setattr(panel.c_bounce, "value", next(values)), repeats=21, warmup=2, width=64)
    speeds = iter(np.tile([40.0, 31.0, 55.0, 25.0], 20))
    speed_update = median_seconds(lambda: setattr(panel.speed, "value", next(speeds)), repeats=11, warmup=1)
    f = panel.f

    def replot() -> None:
        controller = rs.ModalSkyhook(40e3, 2e6, fc=0.1, zeta=0.7)
        system = rs.close_loop(rs.coach(rs.MK3_COACH), controller)
        rs.ride_quality(rs.MK3_COACH, None, TRACK)
        rs.ride_quality(rs.MK3_COACH, controller, TRACK)
        fig, (ax_psd, ax_grad) = plt.subplots(2, 1, figsize=(8.4, 6.4), dpi=80, layout="constrained")
        for model in (rs.coach(rs.MK3_COACH), system):
            for output in ("zdd_c", "zdd_front", "zdd_rear"):
                ax_psd.loglog(f, rs.output_psd(model, TRACK, output, f))
        for c in (None, controller):
            run = rs.gradient_entry(rs.MK3_COACH, c, TRACK, transition=rs.GradientTransition(horizon=20.0))
            ax_grad.plot(run.t, run["defl_front"])
            ax_grad.plot(run.t, run["defl_rear"])
        fig.savefig(io.BytesIO(), format="png")
        plt.close(fig)

    base = baseline_seconds(replot, repeats=11)
    for label, seconds in (("speed slider release (the passive coach too)", speed_update),
                           ("the c_bounce update re-plotted from scratch with pyplot", base)):
        print(f"  {label:64s} {1e3 * seconds:8.1f} ms")
    print(f"  {'ratio baseline / ours':64s} {base / update:8.1f}")


def simulate_against_lsim() -> None:
    speed, dt = 40.0, 1e-3          # at 40 m/s every wheelset delay of both coaches is a whole number of 1 ms steps
    t = dt * np.arange(100_001)
    v = rs.RandomTrack(2.5e-7, speed).sample_velocity(t, seed=1)
    print(f"simulate with exact delays vs scipy.signal.lsim(interp=False), 100 s at 1 kHz, {speed:.0f} m/s")
    for name, params, controller in (("MK3_COACH, local skyhook 30 kN s/m", rs.MK3_COACH, rs.Skyhook(30e3)),
                                     ("MK3_COACH, passive", rs.MK3_COACH, None),
                                     ("MANCHESTER_BENCHMARK, local skyhook 30 kN s/m", rs.MANCHESTER_BENCHMARK,
                                      rs.Skyhook(30e3))):
        plant = rs.coach(params)
        system = plant if controller is None else rs.close_loop(plant, controller)
        shifts = whole_sample_shifts(wheelset_delays(system, speed), dt)
        U = np.zeros((t.size, len(shifts)))
        for j, n in enumerate(shifts):
            U[n:, j] = v[:t.size - n]
        model = signal.StateSpace(system.A, system.G, system.C, system.H)
        print(f"  {name}: {len(system.states)} states, {len(system.outputs)} outputs")
        ours = threads_row("  railsusp_nb.simulate", lambda: rs.simulate(system, t, v, speed=speed), repeats=21,
                           warmup=2, width=34)
        base = baseline_seconds(lambda: signal.lsim(model, U, t, interp=False), repeats=3)
        y, (_, y_ref, _) = rs.simulate(system, t, v, speed=speed), signal.lsim(model, U, t, interp=False)
        worst = max(np.abs(y[n] - y_ref[:, k]).max() / np.abs(y_ref[:, k]).max()
                    for k, n in enumerate(system.outputs) if np.abs(y_ref[:, k]).max() > 0)
        print(f"    scipy.signal.lsim               {1e3 * base:8.1f} ms (median of 3, at its best of 1 and default "
              "threads)")
        print(f"    speed-up                        {base / ours:8.1f} x  (target >= 50)")
        print(f"    largest difference / peak       {worst:8.1e}")
        rails = len(system.tracks)
        product = output_product_seconds(len(system.states), len(system.outputs), rails, t.size)
        print(f"    of which the output product     {1e3 * product:8.2f} ms (alone, on arrays of its sizes: the floor "
              "of the blocked recursion)")


def main() -> None:
    design_point()
    panel_update()
    simulate_against_lsim()


if __name__ == "__main__":
    main()
