"""EN 12299 comfort of sampled accelerations (railsusp_nb.core.comfort.recorded, comfort_series): the mean-comfort
index against hand computations, the percentile convention, vertical-only input, a simulated ride written to CSV
against the model's exact covariance value, and how far the 5 s values moved from the zero-order hold."""

from __future__ import annotations

import math

import numpy as np
import pytest

import railsusp_nb as rs
from railsusp_nb.core.systems import zoh_filter

TRACK = rs.RandomTrack(2.5e-7, 31.0)
PLANT = rs.quarter_car(rs.MK3)


def test_mean_comfort_of_sinusoids_equals_the_hand_computation():
    """Pure tones, one per axis, at frequencies with a whole number of periods per 5 s block: after a 5 s settling
    block every 5 s value is A·|W(f)|/√2, so each P95 (and P50) is that value and N_MV = 6 √(Σ (A|W|/√2)²).
    Tolerance 2e-4: the slowest transient is e^{−1.78·5} = 1.4e-4 of its start after the settling block, the
    discretisation's gain error below 6 Hz at 200 Hz is < 1e-6 (gain table), and a whole number of periods makes
    the block r.m.s. exact."""
    fs, seconds = 200.0, 65.0
    t = np.arange(round(seconds * fs)) / fs
    tones = {"x": (0.30, 1.0, "Wd"), "y": (0.20, 2.0, "Wd"), "z": (0.25, 6.0, "Wb")}       # A [m/s²], f [Hz]
    rec = rs.Recording(t0=0.0, fs=fs, acc={axis: a * np.sin(2 * np.pi * f * t) for axis, (a, f, _) in tones.items()},
                       source="tones")
    report = rs.comfort_report(rec, settle=5.0)
    by_hand = {axis: a * float(rs.weighting_gain(w, f)) / math.sqrt(2) for axis, (a, f, w) in tones.items()}
    assert report.mean.count == 12
    for axis, value in by_hand.items():
        np.testing.assert_allclose(report.series[axis].rms, value, rtol=2e-4)
        assert report.mean.p95[axis] == pytest.approx(value, rel=2e-4)
        assert report.mean.p50[axis] == pytest.approx(value, rel=2e-4)
    n_mv = 6 * math.sqrt(sum(v * v for v in by_hand.values()))
    assert report.mean.complete and report.mean.n_mv == pytest.approx(n_mv, rel=2e-4)
    # the vertical tone's Sperling index by hand: W_z = (√2 · 100 · A B(f)/√2)^0.3 = (100 A B(f))^0.3, and the
    # lateral one with B_y = 1.25 B
    assert report.sperling["z"] == pytest.approx((100 * 0.25 * float(rs.sperling_gain(6.0))) ** 0.3, rel=1e-4)
    assert report.sperling["y"] == pytest.approx((100 * 1.25 * 0.20 * float(rs.sperling_gain(2.0))) ** 0.3, rel=1e-4)
    assert "x" not in report.sperling
    assert report.band_hz == (0.4, 60.0) and report.axes == ("x", "y", "z")
    assert report.summary().splitlines()[-1] == f"  N_MV = {report.mean.n_mv:.3f}"


def _series(values, weighting="Wb") -> rs.ComfortSeries:
    values = np.asarray(values, dtype=float)
    return rs.ComfortSeries(t=5.0 * np.arange(1, values.size + 1), rms=values, weighting=weighting, window=5.0)


def test_percentile_convention_is_linear_interpolation():
    """60 values 1 … 60 (shuffled): linear interpolation (Hyndman–Fan type 7) puts P95 at rank 0.95·59 = 56.05,
    i.e. 57 + 0.05·(58 − 57) = 57.05; the nearest-rank definition gives 57; P50 is 30.5."""
    values = np.random.default_rng(8).permutation(np.arange(1.0, 61.0))
    result = rs.mean_comfort(z=_series(values))
    assert result.p95["z"] == pytest.approx(57.05, abs=1e-12) and result.p50["z"] == pytest.approx(30.5)
    assert result.method == "linear" and result.count == 60
    assert rs.mean_comfort(z=_series(values), method="inverted_cdf").p95["z"] == 57.0


def test_n_mv_of_three_known_series_by_hand():
    """Three axes of 20 values each: N_MV = 6 √(P95_x² + P95_y² + P95_z²) with P95 at rank 0.95·19 = 18.05."""
    base = np.arange(1.0, 21.0) / 100.0                  # 0.01 … 0.20 m/s²
    p95 = 0.19 + 0.05 * 0.01
    result = rs.mean_comfort(x=_series(0.5 * base, "Wd"), y=_series(base, "Wd"), z=_series(2 * base))
    assert result.n_mv == pytest.approx(6 * math.sqrt((0.5 * p95) ** 2 + p95**2 + (2 * p95) ** 2), rel=1e-12)
    assert result.label() == "N_MV"


def test_vertical_only_gives_only_the_vertical_part():
    """A vertical-only result refuses N_MV and says which axes are missing; ``partial`` is 6·a_ZP95."""
    result = rs.mean_comfort(z=_series(np.full(12, 0.1)))
    assert not result.complete and result.partial == pytest.approx(0.6) and result.label() == "N_MV, z part only"
    with pytest.raises(ValueError, match=r"missing \['x', 'y'\]"):
        _ = result.n_mv


@pytest.mark.parametrize("kwargs, error, match", [
    ({}, ValueError, "at least one axis"),
    ({"z": _series(np.ones(4), "Wd")}, ValueError, "EN 12299 weights axis z by 'Wb'"),
    ({"x": _series(np.ones(4), "Wb")}, ValueError, "axis x by 'Wd'"),
    ({"x": _series(np.ones(4), "Wd"), "z": _series(np.ones(5))}, ValueError, "simultaneous"),
    ({"z": rs.ComfortSeries(t=np.array([2.0]), rms=np.ones(1), weighting="Wb", window=2.0)}, ValueError, "5 s"),
    ({"z": _series(np.ones(4)), "method": "nope"}, ValueError, "method = 'nope'"),
    ({"z": _series(np.ones(4)), "method": 3}, TypeError, "method = 3"),
    ({"z": np.ones(4)}, TypeError, "z = "),
])
def test_bad_input_to_mean_comfort_is_refused(kwargs, error, match):
    with pytest.raises(error, match=match):
        rs.mean_comfort(**kwargs)


def test_comfort_series_block_times_and_refusals():
    """Blocks start ``settle`` after the first sample and end at t[0] + settle + 5 m; the 5 s values are the
    rectangular r.m.s. of the weighted signal over each block."""
    fs = 200.0
    t = 10.0 + np.arange(round(23.0 * fs)) / fs
    a = np.random.default_rng(9).normal(size=t.size)
    s = rs.comfort_series(a, t, "Wb", settle=2.0)
    np.testing.assert_allclose(s.t, 10.0 + 2.0 + 5.0 * np.arange(1, 5))
    np.testing.assert_allclose(rs.comfort_series(a, fs=fs).t, 5.0 * np.arange(1, 5))
    weighted = rs.weight_signal(a, fs=fs, weighting="Wb")
    assert s.rms[1] == pytest.approx(math.sqrt(np.mean(weighted[1400:2400] ** 2)), rel=1e-12)
    assert s.window == 5.0 and s.weighting == "Wb" and s.rms.size == 4
    with pytest.raises(ValueError, match=r"settle = 0.0012 s is not a whole number"):
        rs.comfort_series(a, fs=fs, settle=0.0012)
    with pytest.raises(ValueError, match="shorter than one window"):
        rs.comfort_series(a, fs=fs, settle=20.0)
    with pytest.raises(ValueError, match="window = 0.0 s"):
        rs.comfort_series(a, fs=fs, window=0.0)
    with pytest.raises(ValueError, match="not both"):
        rs.comfort_series(rs.simulate(PLANT, rs.time_grid(6.0, 1e-3), np.zeros(6001)), fs=1e3)
    with pytest.raises(ValueError, match="no Sperling weighting"):
        rs.sperling_index_sampled(a, fs=fs, axis="x")
    with pytest.raises(ValueError, match="leaves no samples"):
        rs.sperling_index_sampled(a, fs=fs, settle=23.0)


def test_simulated_ride_written_to_csv_gives_the_known_answer(tmp_path):
    """A simulated ride (passive MK III, 1 kHz, 620 s) written as a 200 Hz CSV, read back and reported: (1) its C_c
    equals the same samples weighted without the file to 1e-9 — the file holds every float exactly and the times to
    12 digits, so only the rate read back differs, by ~1e-12; (2) the mean of the 5 s mean squares after 20 s equals
    the model's exact stationary W_b r.m.s. (covariance analysis) within 4 standard errors of batch means (24
    batches of 25 s) plus 1e-3 (the held white track noise at 1 ms biases it by −5e-5; the 200 Hz weighting is
    within 1e-7 for this spectrum); (3) the report is vertical-only: no N_MV, its label says so."""
    t = rs.time_grid(620.0, 1e-3)
    ride = rs.simulate(PLANT, t, TRACK.sample_velocity(t, seed=11))
    written = rs.recording_from_response(ride, every=5)
    path = tmp_path / "ride.csv"
    rs.write_recording(path, written, comment="passive MK III, seed 11")
    rec = rs.read_recording(path, units="m/s^2")
    assert rec.axes == ("z",) and rec.fs == pytest.approx(200.0, rel=1e-12) and rec.source == "ride.csv"
    np.testing.assert_array_equal(rec.acc["z"], written.acc["z"])
    report = rs.comfort_report(rec, settle=20.0)
    direct = rs.comfort_series(ride["zdd_v"][::5], fs=200.0, settle=20.0)
    np.testing.assert_allclose(report.series["z"].rms, direct.rms, rtol=1e-9)
    mean_squares = direct.rms**2
    batches = mean_squares[: mean_squares.size // 5 * 5].reshape(-1, 5).mean(axis=1)
    sample = math.sqrt(batches.mean())
    stderr = batches.std(ddof=1) / math.sqrt(batches.size) / (2 * sample)
    exact = rs.weighted_rms(PLANT, TRACK, "Wb")
    assert abs(sample - exact) <= 4 * stderr + 1e-3 * exact, (sample, exact, stderr)
    assert report.mean.label() == "N_MV, z part only" and "y" not in report.sperling
    with pytest.raises(ValueError, match="N_MV needs the axes x, y and z"):
        _ = report.mean.n_mv


def test_how_far_the_5_s_values_moved_from_the_zero_order_hold():
    """weight_signal weighted by the zero-order hold from rest until it took the spline: on a 1 kHz simulated body
    acceleration (a record starting at 20 s, as notebook 07's) the 5 s values of the two differ, after the first
    block, by under 0.1 % (observed 3.7e-4: the hold's W_b gain error at 1 kHz is below 0.1 % up to 60 Hz, where the
    body's spectrum lies, and its half-sample shift moves a 5 s r.m.s. by an edge sample's share); the first block by
    under 1 % (observed 4e-3: the old filter started at rest, the new one in the steady state of the first sample)."""
    t = rs.time_grid(120.0, 1e-3)[20_000:]
    acc = rs.simulate(PLANT, rs.time_grid(120.0, 1e-3), TRACK.sample_velocity(rs.time_grid(120.0, 1e-3), seed=7))[
        "zdd_v"][20_000:]
    new = rs.comfort_series(acc, t, "Wb")
    A, B, C, _ = rs.weighting_filter("Wb")
    held = zoh_filter(A, B[:, 0], C, acc, 1e-3)[0]
    old = np.sqrt(np.mean(held[: new.rms.size * 5000].reshape(-1, 5000) ** 2, axis=1))
    np.testing.assert_allclose(new.rms[1:], old[1:], rtol=1e-3)
    assert new.rms[0] == pytest.approx(old[0], rel=1e-2)


def test_comfort_report_refuses_what_is_not_a_recording():
    with pytest.raises(TypeError, match="recording = "):
        rs.comfort_report(np.zeros(1000))
    rec = rs.Recording(t0=0.0, fs=200.0, acc={"z": np.zeros(999)})
    with pytest.raises(ValueError, match="shorter than one window"):
        rs.comfort_report(rec)
