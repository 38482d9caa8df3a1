"""Print, at the precision the chapters print, the results that depend most on round-off: mode names and shares
(eigenvectors), the stationary r.m.s. tables of both vehicles (Schur forms), a gain chosen from a map (an argmin),
a stability limit (a root) and the H2 bound (a Riccati solution). tests/test_kernels.py runs this script under two
BLAS kernels and requires the same text.

Run: .venv/bin/python tests/kernel_texts.py
"""

from __future__ import annotations

import numpy as np

import railsusp_nb as rs

TRACK = rs.RandomTrack(2.5e-7, 31.0)


def _modes(title: str, system: rs.LinearModel) -> None:
    print(title)
    for mode in rs.modes(system):
        shares = ", ".join(f"{owner} {share:.3f}" for owner, share in mode.participation.items() if share >= 5e-4)
        print(f"  [{mode.owner}] {mode}; {shares}")


def main() -> None:
    quarter = rs.quarter_car(rs.MK3)
    _modes("quarter car", quarter)
    _modes("quarter car, skyhook 300 kN s/m with a 5 Hz actuator",
           rs.close_loop(quarter, rs.Skyhook(300e3, 0.1, 0.7, actuator_hz=5.0)))
    for name, params in (("MK III coach", rs.MK3_COACH), ("Manchester coach", rs.MANCHESTER_BENCHMARK)):
        plant = rs.coach(params)
        _modes(name, plant)
        _modes(f"{name}, local skyhook", rs.close_loop(plant, rs.Skyhook(30e3)))
        _modes(f"{name}, modal skyhook", rs.close_loop(plant, rs.ModalSkyhook(30e3, 30e3 * params.l ** 2,
                                                                              actuator_hz=5.0)))
        for speed in (31.0, 55.0):
            track = rs.RandomTrack(2.5e-7, speed)
            for label, controller in (("passive", None), ("local skyhook", rs.Skyhook(30e3))):
                ride = rs.ride_quality(params, controller, track)
                comfort = rs.ride_quality(params, controller, track, weighting="Wb")
                print(f"{name} {speed:.0f} m/s {label}: {ride.acc_centre_pct_g:.3f} / {ride.acc_front_pct_g:.3f} / "
                      f"{ride.acc_rear_pct_g:.3f} %g, {ride.defl_front_mm:.2f} / {ride.defl_rear_mm:.2f} mm, W_b "
                      f"{comfort.acc_centre_pct_g:.3f} / {comfort.acc_rear_pct_g:.3f} %g")
    for label, controller in (("passive", None), ("skyhook", rs.Skyhook(30e3)),
                              ("skyhook, 5 Hz actuator", rs.Skyhook(30e3, actuator_hz=5.0))):
        ride = rs.ride_quality(rs.MK3, controller, TRACK)
        comfort = rs.ride_quality(rs.MK3, controller, TRACK, weighting="Wb")
        print(f"quarter car {label}: {ride.acc_pct_g:.4f} %g, {ride.defl_mm:.3f} mm, {ride.force_kN:.4f} kN, "
              f"W_b {comfort.acc_pct_g:.4f} %g")
    passive = rs.design_point(rs.sweep(rs.MK3, TRACK, c_sky=[0.0], fc=[0.1]), 0)
    local = rs.sweep(rs.MK3, TRACK, c_sky=np.arange(15e3, 40.01e3, 0.5e3),
                     fc=np.logspace(np.log10(0.05), np.log10(0.15), 41))
    best = rs.best_gain(local, max_defl=passive.defl, max_travel=passive.travel(3.0), sigmas=3.0)
    print(f"best gain: {best.c_sky_kNs:.1f} kN s/m at {best.fc:.4f} Hz, {best.acc_pct_g:.4f} %g")
    limit = rs.stability_limit(rs.MK3, lambda c: rs.Skyhook(c, fc=1.0, zeta=0.7))
    print(f"stability limit at 1 Hz: {limit / 1e3:.2f} kN s/m")
    for h in rs.headline(rs.MK3, TRACK):
        print(f"headline at the {h.name}'s deflection: {h.acc_pct_g:.4f} %g against the bound's "
              f"{h.bound.acc_pct_g:.4f} %g, {h.ratio:.3f} times")
    bound = rs.h2_bound(rs.MK3, TRACK, rs.ride_quality(rs.MK3, rs.Skyhook(30e3), TRACK).defl)
    print(f"bound: {bound.acc_pct_g:.4f} %g, {bound.defl_mm:.3f} mm, {bound.force_kN:.4f} kN, gains "
          + " ".join(f"{k:.4g}" for k in bound.controller.K))
    _modes("bound's closed loop", rs.close_loop(quarter, bound.controller))


if __name__ == "__main__":
    main()
