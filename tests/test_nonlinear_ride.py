"""Ride quality of a nonlinear suspension over seeded records (railsusp_nb.nonlinear_ride_quality): its interval
holds the exact r.m.s. where the suspension is linear, and narrows as 1/√duration."""

from __future__ import annotations

import numpy as np

import railsusp_nb as rs

TRACK = rs.RandomTrack(2.5e-7, 31.0)


def _damper(c: float) -> rs.LinearModel:
    return rs.LinearModel(A=np.zeros((0, 0)), B=np.zeros((0, 2)), G=np.zeros((0, 0)), C=np.zeros((1, 0)),
                          D=[[-c, c]], H=np.zeros((1, 0)), states=(), inputs=("zd_v", "zd_b"), disturbances=(),
                          outputs=("f_act",), roles=(), owners=(), lift=np.zeros(0))


def test_the_interval_of_a_damper_that_cannot_vary_holds_the_exact_rms():
    """c_min = c_max is the passive vehicle with that damper: its covariance r.m.s. is exact. The seeds are fixed, so
    the check is deterministic; at 99 % each of the three intervals misses with probability 1 %. The track's held
    samples have the white noise's variance to first order in dt (RandomTrack.sample_velocity): a bias of ~1e-3,
    far inside the intervals (~10 %)."""
    c = 8e3
    exact = rs.stationary_rms(rs.feedback(rs.quarter_car(rs.MK3), _damper(c)), TRACK, ("zdd_v", "defl", "f_act"))
    ride = rs.nonlinear_ride_quality(rs.MK3, rs.SemiActiveSkyhook(30e3, c, c), TRACK, 20.0, 8, confidence=0.99)
    for name in ("zdd_v", "defl", "f_act"):
        assert ride[name].low <= exact[name] <= ride[name].high, (name, ride[name], exact[name])
        assert ride[name].half_width < 0.15 * exact[name]
    assert ride.contacts == 0 and ride.switches == 0


def test_the_interval_narrows_as_one_over_the_root_of_the_duration():
    """Four times the duration halves the half width (the seeds' mean squares scatter as 1/√duration). With 16 seeds
    each half width is a sample standard deviation, itself uncertain by 1/√30 ≈ 18 %, so their ratio by ~26 %: the
    ratio is asked to lie within a factor 1.6 (2.5 of those) of 2, 1.25 … 3.2 (the seeds are fixed: deterministic)."""
    law = rs.SemiActiveSkyhook(30e3, 1e3, 40e3)
    short = rs.nonlinear_ride_quality(rs.MK3, law, TRACK, 5.0, 16, warm_up=5.0)
    long = rs.nonlinear_ride_quality(rs.MK3, law, TRACK, 20.0, 16, warm_up=5.0)
    for name in ("zdd_v", "defl", "f_act"):
        assert 1.25 < short[name].half_width / long[name].half_width < 3.2, name


def test_the_coach_reports_each_end_and_its_contacts():
    ride = rs.nonlinear_ride_quality(rs.MK3_COACH, rs.SemiActiveSkyhook(60e3, 2e3, 80e3), TRACK, 2.0, 2,
                                     rs.Limits(stroke=0.01, bump_stiffness=2e6), warm_up=1.0)
    assert set(ride.rms) == {"zdd_c", "zdd_front", "zdd_rear", "defl_front", "defl_rear", "f_act_front", "f_act_rear"}
    assert ride.contacts > 0 and ride.switches > 0
    assert all(v.low <= v.value <= v.high for v in ride.rms.values())
