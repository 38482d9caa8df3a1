"""Recordings (railsusp_nb.core.comfort.recording): bad CSV files refused with the problem and the line, units required
and checked, headers, comments and subsets of axes, the writer's round trip, the Recording's own checks and the
recording of a simulated ride."""

from __future__ import annotations

import numpy as np
import pytest

import railsusp_nb as rs

GOOD = "".join(f"{k / 200:.3f},0.1,0.2,{0.3 + 0.01 * k}\n" for k in range(20))


def _csv(tmp_path, text: str):
    path = tmp_path / "rec.csv"
    path.write_text(text)
    return path


def _lines(text: str) -> list[str]:
    return text.splitlines(keepends=True)


@pytest.mark.parametrize("edit, match", [
    (lambda ls: ls[:5] + ["0.020,0.1,0.2,0.3\n"] + ls[6:], "line 6: time 0.02 s does not increase"),
    (lambda ls: ls[:3] + ["0.015,0.1,nan,0.3\n"] + ls[4:], "line 4, column a_y: nan is not a finite value"),
    (lambda ls: ls[:3] + ["0.015,0.1,inf,0.3\n"] + ls[4:], "line 4, column a_y: inf is not a finite value"),
    (lambda ls: ls[:7] + ["0.035,0.1,0.3\n"] + ls[8:], "line 8: expected 4 comma-separated columns .*found 3"),
    (lambda ls: ls[:7] + ["0.035,0.1,0.2,0.3,0.4\n"] + ls[8:], "line 8: expected 4 comma-separated columns .*found 5"),
    (lambda ls: ls[:2] + ["0.010,0.1,abc,0.3\n"] + ls[3:], "line 3, column a_y: 'abc' is not a number"),
    (lambda ls: ls[:2] + ["0.010,0.1,,0.3\n"] + ls[3:], "line 3, column a_y: '' is not a number"),
    (lambda ls: ls[:10] + ls[13:], r"line 11: a gap of 0.02 s after line 10 \(about 3 samples missing"),
    (lambda ls: ls[:9] + ["0.0460,0.1,0.2,0.3\n"] + ls[10:], "line 10: the time step .* differs from the nominal"),
    (lambda ls: ["time [s],a_x [g],a_y [g],a_z [g]\n"] + ls, r"line 1: column a_x is declared in \[g\]"),
    (lambda ls: ["time [ms],a_x,a_y,a_z\n"] + ls, "line 1: column time is declared in .*times must be in s"),
    (lambda ls: ["time,a_x,a_q,a_z\n"] + ls, "line 1: header field 'a_q'"),
    (lambda ls: ["a_z,time\n"] + ls, "line 1: the header must name time first"),
    (lambda ls: ["# a comment\n", "time,a_z\n"] + ls, "line 3: expected 2 comma-separated columns"),
    (lambda ls: ls[:1], "rec.csv: the file holds 1 data line; at least 2"),
])
def test_bad_csv_is_refused_naming_problem_and_line(tmp_path, edit, match):
    with pytest.raises(ValueError, match=match):
        rs.read_recording(_csv(tmp_path, "".join(edit(_lines(GOOD)))), units="m/s^2")


def test_units_are_required_and_checked(tmp_path):
    path = _csv(tmp_path, GOOD)
    with pytest.raises(ValueError, match="units is required"):
        rs.read_recording(path)
    with pytest.raises(ValueError, match="units = 'm/s2' is not an accepted unit"):
        rs.read_recording(path, units="m/s2")
    in_g = rs.read_recording(path, units="g")
    assert in_g.acc["z"][0] == pytest.approx(0.3 * rs.G_STANDARD)


@pytest.mark.parametrize("kwargs, error, match", [
    ({"jitter": 0.0}, ValueError, "jitter = 0.0 is out of range"),
    ({"jitter": 0.5}, ValueError, "jitter = 0.5 is out of range"),
    ({"jitter": "1 %"}, TypeError, "jitter = '1 %' is not a real number"),
])
def test_bad_jitter_is_refused(tmp_path, kwargs, error, match):
    with pytest.raises(error, match=match):
        rs.read_recording(_csv(tmp_path, GOOD), units="m/s^2", **kwargs)


def test_bad_paths_are_refused(tmp_path):
    with pytest.raises(TypeError, match="path = 3"):
        rs.read_recording(3, units="g")
    with pytest.raises(ValueError, match="is not a file"):
        rs.read_recording(tmp_path / "missing.csv", units="g")


def test_good_csv_with_header_comments_and_a_subset_of_axes(tmp_path):
    text = "# recorded by hand\ntime [s], a_z [m/s^2]\n\n" + "".join(f"{k / 200:.3f},{0.01 * k}\n" for k in range(9))
    rec = rs.read_recording(_csv(tmp_path, text), units="m/s^2")
    assert rec.axes == ("z",) and rec.fs == pytest.approx(200.0) and rec.t0 == 0.0
    assert rec.duration == pytest.approx(0.04) and rec.source == "rec.csv"
    np.testing.assert_allclose(rec.acc["z"], 0.01 * np.arange(9))
    np.testing.assert_allclose(rec.t, np.arange(9) / 200)
    assert rs.read_recording(_csv(tmp_path, GOOD), units="m/s^2").axes == ("x", "y", "z")
    # the header may list the axes in any order; the record keeps x, y, z
    mixed = "time,a_z,a_x\n0,1,2\n0.005,3,4\n"
    back = rs.read_recording(_csv(tmp_path, mixed), units="m/s^2")
    assert back.axes == ("x", "z") and list(back.acc["x"]) == [2.0, 4.0]


def test_write_recording_round_trip_in_g(tmp_path):
    rng = np.random.default_rng(1)
    rec = rs.Recording(t0=1.5, fs=250.0, acc={"y": rng.normal(size=300), "z": rng.normal(size=300)}, source="noise")
    path = tmp_path / "g.csv"
    rs.write_recording(path, rec, units="g", comment="two lines\nof comment")
    text = path.read_text().splitlines()
    assert text[:3] == ["# two lines", "# of comment", "time [s],a_y [g],a_z [g]"]
    back = rs.read_recording(path, units="g")
    assert back.axes == ("y", "z") and back.t0 == 1.5 and back.fs == pytest.approx(250.0, rel=1e-12)
    for axis in rec.axes:
        np.testing.assert_allclose(back.acc[axis], rec.acc[axis], rtol=1e-15, atol=1e-17)


@pytest.mark.parametrize("call, error, match", [
    (lambda p, r: rs.write_recording(p, r, acc_format="%d %d"), ValueError, "acc_format"),
    (lambda p, r: rs.write_recording(p, r, units="mg"), ValueError, "units = 'mg'"),
    (lambda p, r: rs.write_recording(p, {"z": [1.0, 2.0]}), TypeError, "recording = "),
    (lambda p, r: rs.write_recording(p, r, comment=None), TypeError, "comment = None"),
    (lambda p, r: rs.write_recording(None, r), TypeError, "path = None"),
])
def test_bad_input_to_the_writer_is_refused(tmp_path, call, error, match):
    rec = rs.Recording(t0=0.0, fs=200.0, acc={"z": np.zeros(10)})
    with pytest.raises(error, match=match):
        call(tmp_path / "out.csv", rec)


@pytest.mark.parametrize("kwargs, error, match", [
    ({"acc": {"q": np.zeros(10)}}, ValueError, r"acc holds the axes \['q'\]"),
    ({"acc": {}}, ValueError, "acc holds the axes"),
    ({"acc": np.zeros(10)}, TypeError, "acc = "),
    ({"acc": {"z": np.zeros(10), "y": np.zeros(9)}}, ValueError, "one length"),
    ({"acc": {"z": np.zeros(1)}}, ValueError, ">= 2 samples"),
    ({"acc": {"z": np.r_[0.0, np.nan]}}, ValueError, "acc\\['z'\\] holds nan"),
    ({"acc": {"z": "0, 1"}}, TypeError, "acc\\['z'\\]"),
    ({"fs": 0.0}, ValueError, "fs = 0.0 is out of range"),
    ({"fs": "200"}, TypeError, "fs = '200'"),
    ({"t0": float("inf")}, ValueError, "t0 = inf is not finite"),
    ({"source": 3}, TypeError, "source = 3"),
])
def test_a_recording_checks_what_it_is_given(kwargs, error, match):
    given = {"t0": 0.0, "fs": 200.0, "acc": {"z": np.zeros(10)}, "source": "x"} | kwargs
    with pytest.raises(error, match=match):
        rs.Recording(**given)


def test_a_recording_copies_and_freezes_its_arrays():
    a = np.zeros(10)
    rec = rs.Recording(t0=0.0, fs=200.0, acc={"z": a})
    a[0] = 1.0
    assert rec.acc["z"][0] == 0.0
    with pytest.raises(ValueError):
        rec.acc["z"][0] = 2.0


def test_recording_from_response_decimates_and_names_the_axis():
    t = rs.time_grid(2.0, 1e-3)
    ride = rs.simulate(rs.quarter_car(rs.MK3), t, np.ones(t.size))
    rec = rs.recording_from_response(ride, output="zdd_v", every=4)
    assert rec.axes == ("z",) and rec.fs == pytest.approx(250.0) and rec.t0 == 0.0
    np.testing.assert_array_equal(rec.acc["z"], ride["zdd_v"][::4])
    assert rec.source == "simulated ride, output zdd_v"
    assert rs.recording_from_response(ride, axis="y", source="model").axes == ("y",)
    with pytest.raises(ValueError, match="every = 2001 leaves 1 sample"):
        rs.recording_from_response(ride, every=2001)
    with pytest.raises(ValueError, match="output = 'nope'"):
        rs.recording_from_response(ride, output="nope")
    with pytest.raises(ValueError, match="axis = 'w'"):
        rs.recording_from_response(ride, axis="w")
    with pytest.raises(TypeError, match="every = 2.0"):
        rs.recording_from_response(ride, every=2.0)
    with pytest.raises(TypeError, match="response = "):
        rs.recording_from_response(ride.y)
