"""Notebook 10's exercises: each expected answer against an independent value — the floor's zero in the PSD terms
of the coach's halves (tests/exercise_references.py) and in the package's delayed response of the design without
memory, the worth of preview against the package's exact loops of the realised controllers, the modal design
against a scan of its own — and a wrong answer gets "not yet" with its hint."""

import math

import numpy as np
import pytest
from scipy import optimize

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


def test_10_4_the_preview_gain_by_search():
    check_verdicts("10.4", 1.0)                          # full cancellation, beyond the budget
    params, track = rs.MK3_COACH, ch10.FAST

    def ride(g):
        return rs.ride_quality(params, rs.PreviewSkyhook(30e3, g), track)

    local = ride(0.0)
    budget = max(local.defl_front, local.defl_rear)
    # an independent route to the criterion's gain: no quadratics, a bounded search on the exact evaluations — the
    # objective's minimiser, and the largest gain within each end's budget by root-finding (both to 1e-10 in g)
    best = optimize.minimize_scalar(lambda g: 0.5 * (ride(g).acc_front ** 2 + ride(g).acc_rear ** 2),
                                    bounds=(0.0, 2.0), method="bounded", options={"xatol": 1e-10}).x
    edges = [optimize.brentq(lambda g, end=end: getattr(ride(g), f"defl_{end}") - budget, 1e-6, 2.0, xtol=1e-12)
             for end in ("front", "rear") if getattr(ride(2.0), f"defl_{end}") > budget
             and getattr(ride(1e-6), f"defl_{end}") < budget]
    found = min([best, *edges])
    # near a smooth minimum the objective's round-off (~1e-16 relative) leaves the minimiser known to about
    # √1e-16 = 1e-8 in g whatever the search's xatol; the root of a deflection is known to ~1e-12: 1e-6 in g is
    # generous and far inside 3 significant figures
    assert EXERCISES["10.4"].expected() == pytest.approx(found, abs=1e-6)
    assert grade("10.4", found).right
