"""The checked exercises of notebook 02: each expected answer against an independent value — the static formula the
chapter derives, or the force balances of tests/exercise_references.py (their roots, and their exact response to
the pulse) — and a wrong answer gets "not yet" with the hint."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import brentq

import exercise_references as ref
import railsusp_nb as rs
from railsusp_nb.exercises import EXERCISES, ch02
from railsusp_nb.paper import PAPER_OPERATING_POINT as OP
from exercise_support import cell, check_verdicts

NOTEBOOK = "02_step_verification.ipynb"
HAND = ref.quarter_car(rs.MK3)
#: The exercises' runs: 60 s, the last 2 s averaged as "settled", the input starting at 1 s.
RUN, TAIL, START = 60.0, 2.0, 1.0


def test_02_1_a_step_down_settles_at_minus_the_rise():
    rise = OP.step_height * OP.step_duration
    # static consistency: at rest no spring is strained, so the body sits where the track went. What is left of the
    # ringing when the average begins is at most about the rise times e^{-σ t}, σ the slowest decay among the
    # force balances' roots, t from the pulse's end; the zero-order hold is exact for a pulse on the grid
    left = 1e3 * rise * math.exp(-ref.slowest_decay(HAND.eigenvalues()) * (RUN - TAIL - START - OP.step_duration))
    assert left < 1e-5
    assert ch02.settled_after_step_down() == pytest.approx(-1e3 * rise, abs=10 * left + 1e-9)


def test_02_2_the_downhill_standing_deflection_is_the_static_formula():
    p = rs.MK3
    # the actuator's steady force −c_sky·γV is carried by the air spring at rest: k_az beside k_sz and k_rz in series
    k_static = p.k_az + 1.0 / (1.0 / p.k_sz + 1.0 / p.k_rz)
    climb = ch02.DOWNHILL * OP.speed
    formula = -1e3 * OP.best_c_sky * climb / k_static
    # the transition ends after |γV|/a; the ringing left at the window is at most the deflection times e^{-σ t},
    # σ the slowest decay of the closed loop's roots (the ideal skyhook: Φ = c_sky s)
    loop = ref.quarter_car(p, ref.skyhook(OP.best_c_sky))
    settle = RUN - TAIL - START - abs(climb) / OP.accel_limit
    left = abs(formula) * math.exp(-ref.slowest_decay(loop.eigenvalues()) * settle)
    assert left < 1e-5
    assert ch02.standing_deflection_downhill() == pytest.approx(formula, abs=10 * left + 1e-9)
    assert ch02.standing_deflection_downhill() > 0       # downhill: the sign of the climb's deflection turned


def test_02_3_the_ringing_decay_from_the_roots_and_from_the_exact_response():
    expected = EXERCISES["02.3"].expected()
    body = ref.lowest_pair(HAND.eigenvalues())
    # exp(-ζ ω_n T_d) = exp(2π Re λ / Im λ) from the force balances' root (no mode naming): round-off of the roots
    assert expected == pytest.approx(math.exp(2 * math.pi * body.real / body.imag), rel=ref.ROOT_RTOL)

    # a second method: the ratio of successive maxima of z_v after the paper's pulse, from the exact response of the
    # force balances (partial fractions), each maximum where the velocity changes sign (root-found)
    def response(num, t):
        return ref.ramp_hold_response(HAND.per_displacement(num), np.atleast_1d(t), OP.step_height,
                                      OP.step_duration, START)

    def velocity(t):
        return float(response(ref.S * HAND.body, t)[0])

    t = np.arange(4.0, 20.0, 0.05)       # from 4 s the bogie and the node (decay >= 12/s) are below 1e-13 of it
    v = response(ref.S * HAND.body, t)
    tops = [brentq(velocity, a, b, xtol=1e-12) for a, b, va, vb in zip(t, t[1:], v, v[1:]) if va > 0 >= vb]
    ringing = response(HAND.body, np.array(tops)) - OP.step_height * OP.step_duration
    ratios = ringing[1:] / ringing[:-1]
    assert len(ratios) >= 5
    # a pure damped sinusoid: every ratio is exp(σ T_d); the maxima are stationary, so the time's root-finding
    # error enters squared; the differences z_v − rise lose ~3 digits to cancellation by the last maximum
    assert ratios == pytest.approx(np.full(len(ratios), expected), rel=1e-9)


@pytest.mark.parametrize("key, wrong", [("02.1", 60.0), ("02.2", -26.3), ("02.3", 0.95)])
def test_right_unanswered_and_wrong_with_the_hint(key, wrong):
    check_verdicts(key, wrong)


def test_a_chapter_imported_alone_does_not_hide_the_others():
    # a fresh interpreter: importing one chapter's module must not keep grade() from loading the rest
    code = "from railsusp_nb.exercises import ch01, grade; print(grade('02.3', None).status)"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert run.stdout.strip() == "unanswered"


def test_the_questions_name_the_inputs_the_checks_use():
    assert ch02.STEP_DOWN == -OP.step_height and "height=-OP.step_height" in cell(NOTEBOOK, "ex-2-1").source
    assert ch02.DOWNHILL == -2 * OP.gradient and "gradient=-2 * OP.gradient" in cell(NOTEBOOK, "ex-2-2").source
    assert f"{-100 * ch02.DOWNHILL:g} % downhill" in cell(NOTEBOOK, "ex-2-2").source
