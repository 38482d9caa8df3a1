"""Notebook 10's exercises: each expected answer against an independent value — the floor's zero in the PSD terms
of the coach's halves (tests/exercise_references.py) and in the package's delayed response of the design without
memory, the worth of preview against the package's exact loops of the realised controllers, the modal design
against a scan of its own — and a wrong answer gets "not yet" with its hint."""

import math

import numpy as np
import pytest

import exercise_references as ref
import railsusp_nb as rs
from exercise_support import check_verdicts
from railsusp_nb.exercises import EXERCISES, ch10, grade

COACH = rs.MANCHESTER_BENCHMARK


def _budget(track):
    ride = rs.ride_quality(COACH, rs.Skyhook(30e3), track)
    return max(ride.defl_front, ride.defl_rear)


def test_10_3_the_bogie_wheelbase_zero():
    check_verdicts("10.3", ch10.FAST.speed / (2.0 * COACH.a))          # the half-period slip: V/(2a), not V/(4a)
    f = EXERCISES["10.3"].expected()
    # the passive floor from the coach's halves written here, H = Σ c_i e^{−j2πfτ_i}: at the zero the two wheelsets
    # of each bogie cancel exactly, so |H| is round-off (1e-12 of its size a tenth of a hertz away is generous)
    terms = ref.coach_floor(COACH, ch10.FAST.speed, "front")

    def h(x):
        return abs(sum(c(x) * np.exp(-2j * math.pi * x * tau) for c, tau in terms))

    assert h(f) < 1e-12 * h(f - 0.1)
    # the package's design without memory has the same zero (its feed-forward acts on the rail heights under the
    # wheelsets, summed by bogie as the secondary sees them): exact delayed response, round-off relative to its size
    blind = rs.coach_bound(COACH, ch10.FAST, _budget(ch10.FAST), preview=False)
    loop = rs.close_loop(rs.coach(COACH), blind.controller)
    at, near = np.abs(rs.track_response(loop, ch10.FAST, "zdd_front", [f, f - 0.1]))
    assert at < 1e-9 * near


def test_10_1_the_worth_of_preview():
    check_verdicts("10.1", 1.0 / EXERCISES["10.1"].expected())          # the ratio upside down
    budget = _budget(ch10.FAST)
    bound = rs.coach_bound(COACH, ch10.FAST, budget)
    blind = rs.coach_bound(COACH, ch10.FAST, budget, preview=False)
    # each design's floors from the package's delayed closed form of its realised controller (the bound's within
    # its excess: |Δ ms| <= excess × Lagrangian, ~1e-7 relative here; the blind design's exact): 1e-5 is ample
    exact = rs.floor_rms(rs.ride_quality(COACH, blind.controller, ch10.FAST)) / rs.floor_rms(
        rs.ride_quality(COACH, bound.controller, ch10.FAST))
    assert EXERCISES["10.1"].expected() == pytest.approx(exact, rel=1e-5)
    assert exact > 1.0


def test_10_2_the_modal_design():
    check_verdicts("10.2", 1.0)                          # the local pair itself
    # the grid the question names is the one the expected answer scans
    low, high = -4, 12
    assert f"k = −{-low} … {high}" in EXERCISES["10.2"].question
    assert rs.core.bound.MODAL_PITCH_RATIOS == tuple(2.0 ** (k / 2) for k in range(low, high + 1))
    budget = _budget(ch10.SLOW)
    found = {}
    for k in range(low, high + 1):
        law = rs.ModalSkyhook(30e3, 2.0 ** (k / 2) * 30e3 * COACH.l ** 2)
        try:
            ride = rs.ride_quality(COACH, law, ch10.SLOW)
        except rs.NotStableError:
            continue
        if max(ride.defl_front, ride.defl_rear) <= budget:
            found[2.0 ** (k / 2)] = rs.floor_rms(ride)
    best = min(found, key=found.get)
    assert EXERCISES["10.2"].expected() == pytest.approx(best, rel=1e-12)
    # not a tie: the runner-up is at least 1 % worse, far beyond the evaluations' round-off
    assert sorted(found.values())[1] > 1.01 * found[best]
    assert grade("10.2", best).right
