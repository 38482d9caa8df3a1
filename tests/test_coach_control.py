"""Control of the whole coach: local skyhook at each bogie, modal skyhook, actuator lags and comfort weighting on the
side view, and the ride quality at every position."""

import dataclasses

import numpy as np
import pytest

import railsusp_nb as rs
from railsusp_nb.core.control import actuator_stations

TRACK = rs.RandomTrack(2.5e-7, 31.0)
RIDE = ("zdd_c", "zdd_front", "zdd_rear", "defl_front", "defl_rear", "f_act_front", "f_act_rear")


def _level(system):
    """``system`` with every wheelset at one x: no delays."""
    return dataclasses.replace(system, positions={d: 0.0 for d in system.disturbances})


def test_the_quarter_cars_skyhook_block_is_unchanged():
    law = rs.Skyhook(30e3)
    assert law.realisation_for(rs.quarter_car(rs.MK3)) is law.realisation()
    assert actuator_stations(rs.quarter_car(rs.MK3)) == (("f_act", "zd_v"),)
    assert actuator_stations(rs.coach(rs.MK3_COACH)) == (("f_act_front", "zd_front"), ("f_act_rear", "zd_rear"))


def test_local_skyhook_shares_the_total_gain_equally_between_the_ends():
    block = rs.Skyhook(30e3, fc=None).realisation_for(rs.coach(rs.MK3_COACH))
    assert block.inputs == ("zd_front", "zd_rear") and block.outputs == ("f_act_front", "f_act_rear")
    np.testing.assert_array_equal(block.D, [[-15e3, 0.0], [0.0, -15e3]])
    lagged = rs.Skyhook(30e3, actuator_hz=5.0).realisation_for(rs.coach(rs.MK3_COACH))
    assert lagged.states == ("xi_1_front", "xi_2_front", "f_act_lag_front", "xi_1_rear", "xi_2_rear",
                             "f_act_lag_rear")
    assert set(lagged.roles) == {"controller", "actuator"} and lagged.inputs == ("zdd_front", "zdd_rear")


@pytest.mark.parametrize("fc, actuator_hz", [(None, None), (0.1, None), (0.1, 5.0)],
                         ids=["ideal", "practical", "practical-lag"])
def test_modal_skyhook_with_c_pitch_equal_to_c_l_squared_is_the_local_skyhook(fc, actuator_hz):
    """Local c/2 at x = ±l gives the force −c ż_c and the moment −c l² θ̇: the modal law with those gains."""
    plant = rs.coach(rs.MK3_COACH)
    c, l = 30e3, rs.MK3_COACH.l
    local = rs.stationary_rms(rs.close_loop(plant, rs.Skyhook(c, fc=fc, actuator_hz=actuator_hz)), TRACK, RIDE)
    modal = rs.stationary_rms(rs.close_loop(plant, rs.ModalSkyhook(c, c * l**2, fc=fc, actuator_hz=actuator_hz)),
                              TRACK, RIDE)
    for name in RIDE:
        # the same loop reached by two different blocks: round-off apart (measured 1e-14)
        assert modal[name] == pytest.approx(local[name], rel=1e-10), name


def test_modal_skyhook_tunes_pitch_apart_from_bounce():
    plant = rs.coach(rs.MANCHESTER_BENCHMARK)
    none = rs.stationary_rms(rs.close_loop(plant, rs.ModalSkyhook(30e3, 0.0, fc=None)), TRACK, ("thdd_c", "zdd_c"))
    pitch = rs.stationary_rms(rs.close_loop(plant, rs.ModalSkyhook(30e3, 5e6, fc=None)), TRACK, ("thdd_c", "zdd_c"))
    assert pitch["thdd_c"] < 0.8 * none["thdd_c"]
    # on level rails pitch is not excited at all: the pitch gain changes nothing
    a = rs.stationary_rms(_level(rs.close_loop(plant, rs.ModalSkyhook(30e3, 0.0, fc=None))), TRACK, "zdd_c")
    b = rs.stationary_rms(_level(rs.close_loop(plant, rs.ModalSkyhook(30e3, 5e6, fc=None))), TRACK, "zdd_c")
    assert a["zdd_c"] == pytest.approx(b["zdd_c"], rel=1e-9)


def test_modal_skyhook_needs_a_coach():
    with pytest.raises(ValueError, match="side view"):
        rs.close_loop(rs.quarter_car(rs.MK3), rs.ModalSkyhook(3e4, 1e6))
    with pytest.raises(ValueError, match="bogie spacing"):
        rs.ModalSkyhook(3e4, 1e6).realisation()
    assert rs.ModalSkyhook(3e4, 1e6, fc=0.2, zeta=0.5, actuator_hz=3.0).fc == 0.2


def test_an_actuator_without_its_body_point_is_refused():
    plant = rs.core.systems.rename(rs.coach(rs.MK3_COACH), outputs={"zd_front": "v_front"})
    with pytest.raises(ValueError, match="f_act_front"):
        rs.close_loop(plant, rs.Skyhook(30e3, fc=None))


def test_a_high_gain_with_a_high_cut_off_is_refused_as_on_the_quarter_car():
    with pytest.raises(rs.NotStableError, match="not asymptotically stable"):
        rs.close_loop(rs.coach(rs.MK3_COACH), rs.Skyhook(3e6, fc=1.0))


@pytest.mark.parametrize("weighting", ["Wb", "Wb_ISO", "sperling"])
def test_comfort_weighting_on_the_coach_reduces_to_the_quarter_cars_without_delays(weighting):
    controller = rs.Skyhook(30e3, fc=0.1, zeta=0.7, actuator_hz=5.0)
    coach = _level(rs.close_loop(rs.coach(rs.MK3_COACH), controller))
    quarter = rs.close_loop(rs.quarter_car(rs.MK3), controller)
    ref = rs.weighted_rms(quarter, TRACK, weighting, "zdd_v")
    for name in ("zdd_c", "zdd_front", "zdd_rear"):
        # Equal in exact arithmetic. Each side is a backward-stable (balanced) Lyapunov solution of condition
        # max|λ|/min|Re λ| <= 1.4e3 (the W_b filter's 100 Hz poles beside the skyhook filter's 0.07 Hz decay): a
        # relative error of order κ·eps = 3e-13 per side, times the dimension (up to 26 states) for its accumulation
        # in c P cᵀ, about 1e-11; 1e-10 leaves a factor 10. Measured under the Haswell, Sandybridge and Prescott
        # kernels: at most 1.8e-12.
        assert rs.weighted_rms(coach, TRACK, weighting, name) == pytest.approx(ref, rel=1e-10), name


def test_weighted_comfort_at_the_ends_agrees_with_the_quadrature():
    system = rs.weighted_system(rs.close_loop(rs.coach(rs.MANCHESTER_BENCHMARK), rs.Skyhook(30e3)), "Wb",
                                "zdd_rear")
    exact = rs.stationary_rms(system, TRACK, "zdd_rear_Wb")["zdd_rear_Wb"]
    assert rs.rms_from_psd(system, TRACK, "zdd_rear_Wb")["zdd_rear_Wb"] == pytest.approx(exact, rel=1e-6)


@pytest.mark.parametrize("params", [rs.MK3_COACH, rs.MANCHESTER_BENCHMARK], ids=["MK3", "Manchester"])
def test_ride_quality_of_a_coach_reports_every_position(params):
    controller = rs.Skyhook(30e3, fc=None)
    ride = rs.ride_quality(params, controller, TRACK)
    assert isinstance(ride, rs.CoachRideQuality) and ride.weighting is None
    rms = rs.stationary_rms(rs.close_loop(rs.coach(params), controller), TRACK, RIDE)
    assert (ride.acc_centre, ride.acc_front, ride.acc_rear, ride.defl_front, ride.defl_rear, ride.force_front,
            ride.force_rear) == tuple(rms[name] for name in RIDE)
    assert ride.acc_rear_pct_g == 100 * ride.acc_rear / rs.G_STANDARD and ride.defl_front_mm == 1e3 * ride.defl_front
    assert ride.force_rear_kN == 1e-3 * ride.force_rear
    assert ride.worst in ("front", "rear") and ride.acc_centre < min(ride.acc_front, ride.acc_rear)
    passive = rs.ride_quality(params, None, TRACK)
    assert passive.force_front == passive.force_rear == 0.0
    weighted = rs.ride_quality(params, controller, TRACK, weighting="Wb")
    assert weighted.weighting == "Wb" and weighted.defl_rear == ride.defl_rear
    assert weighted.acc_front == rs.weighted_rms(rs.close_loop(rs.coach(params), controller), TRACK, "Wb",
                                                 "zdd_front")
    # the quarter car's ride quality is the unchanged RideQuality
    assert type(rs.ride_quality(rs.MK3, controller, TRACK)) is rs.RideQuality
