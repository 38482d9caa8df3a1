"""Checked exercises of notebook 10 (wheelbase preview: the coach's bound, what memory of the track is worth)."""

from __future__ import annotations

from ..core.bound import coach_bound, floor_rms, preview_worth
from ..core.control import Skyhook
from ..core.design import preview_gain, ride_quality
from ..core.vehicle import MANCHESTER_BENCHMARK, MK3_COACH, RandomTrack
from ._framework import Exercise, register

SLOW, FAST = RandomTrack(2.5e-7, 31.0), RandomTrack(2.5e-7, 55.0)


def _skyhook_budget(track: RandomTrack) -> float:
    ride = ride_quality(MANCHESTER_BENCHMARK, Skyhook(30e3), track)
    return max(ride.defl_front, ride.defl_rear)


def _worth() -> float:
    budget = _skyhook_budget(FAST)
    blind = coach_bound(MANCHESTER_BENCHMARK, FAST, budget, preview=False)
    return floor_rms(blind) / floor_rms(coach_bound(MANCHESTER_BENCHMARK, FAST, budget))


def _modal_ratio() -> float:
    law = preview_worth(MANCHESTER_BENCHMARK, SLOW, _skyhook_budget(SLOW)).modal_controller
    return law.c_pitch / (law.c_bounce * MANCHESTER_BENCHMARK.l ** 2)


register(Exercise(
    key="10.1", question="How many times lower the bound's floor r.m.s. is than the LQ design's without memory, for "
                         "the Manchester coach at 55 m/s at the local skyhook's (30 kN·s/m) larger end deflection, to "
                         "3 significant figures",
    expected=_worth, rtol=0.005,
    kind="compute",
    hint="The budget is `max(r.defl_front, r.defl_rear)` of `rs.ride_quality(rs.MANCHESTER_BENCHMARK, "
         "rs.Skyhook(30e3), FAST)`; pass it to `rs.coach_bound` with and without `preview=False` and compare "
         "`rs.floor_rms` of the two."))

register(Exercise(
    key="10.2", question="The pitch ratio c_pitch/(c_bounce l²), among 2^(k/2) for k = −4 … 12, of the modal skyhook "
                         "with c_bounce = 30 kN·s/m (f_c = 0.1 Hz) whose floor r.m.s. is least with both ends' r.m.s. "
                         "deflection within the local skyhook's larger end deflection, Manchester coach at 31 m/s, to "
                         "3 significant figures",
    expected=_modal_ratio, rtol=0.005,
    kind="design",
    hint="For each ratio r, `rs.ride_quality(rs.MANCHESTER_BENCHMARK, rs.ModalSkyhook(30e3, r * 30e3 * "
         "rs.MANCHESTER_BENCHMARK.l ** 2), SLOW)`; skip a design that raises `rs.NotStableError`, keep those whose "
         "`defl_front` and `defl_rear` are within the budget and pick the least `rs.floor_rms`."))

register(Exercise(
    key="10.3", question="The lowest frequency [Hz] at which the floor of the Manchester coach at 55 m/s does not "
                         "respond to the track at all under any design without memory of the track — from its bogie's "
                         "wheelbase 2a — to 3 significant figures",
    expected=lambda: FAST.speed / (4.0 * MANCHESTER_BENCHMARK.a), unit="Hz", rtol=0.005,
    kind="derive",
    hint="A bogie's two wheelsets meet the same track 2a/V apart and the secondary acts at the bogie's centre, so the "
         "body sees their sum, 1 + e^{−jω 2a/V}: find its first zero. The semi-wheelbase is "
         "`rs.MANCHESTER_BENCHMARK.a` [m]."))

register(Exercise(
    key="10.4", question="The gain g of rs.PreviewSkyhook(30e3, g) of least floor r.m.s. with each end's r.m.s. "
                         "deflection within the local skyhook's larger end deflection, MK III coach at 55 m/s, from "
                         "three evaluations at g = 0, 1, 2, to 3 significant figures",
    expected=lambda: preview_gain(MK3_COACH, FAST).law.gain, rtol=0.005,
    kind="design",
    hint="Every mean square is a + b g + c g²: with m0, m1, m2 its values at g = 0, 1, 2, c = (m0 − 2 m1 + m2)/2, "
         "b = m1 − m0 − c, a = m0. The budget is `max(r.defl_front, r.defl_rear) ** 2` of `rs.ride_quality("
         "rs.MK3_COACH, rs.PreviewSkyhook(30e3, 0.0), FAST)`; the objective is `0.5 * (r.acc_front ** 2 + "
         "r.acc_rear ** 2)`: its minimum −b/(2c), unless a deflection's quadratic crosses the budget first."))
