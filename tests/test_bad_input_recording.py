"""Bad input to the recordings (railsusp_nb.core.comfort.recording): a failed write leaves an existing file as it was and
nothing else behind, a format that loses the values is refused, a path that cannot be written is named, the reader
decodes UTF-8 (with or without a byte-order mark) and UTF-16 with one and names the file, line and byte offset of
anything else, a cell Python's float() would read but a CSV number is not is refused, and a recording of a simulated
ride holds accelerations only."""

from __future__ import annotations

import codecs
import os
import pathlib

import numpy as np
import pytest

import railsusp_nb as rs
from railsusp_nb.core.comfort import recording as recording_module

T = np.arange(2400) / 200.0
REC = rs.Recording(0.0, 200.0, {"z": 0.1 * np.sin(2 * np.pi * T), "x": 0.01 * np.cos(7 * T)}, "test")
OLD = "time [s],a_z [m/s^2]\n" + "".join(f"{k / 200:.12g},{0.001 * k:.17g}\n" for k in range(2000))
HEADER = "time [s],a_z [m/s^2]\n"
ROWS = "".join(f"{k / 200:.12g},{0.1 * np.sin(k / 10):.6g}\n" for k in range(40))


def _old_file(tmp_path: pathlib.Path) -> pathlib.Path:
    path = tmp_path / "ride.csv"
    path.write_bytes(OLD.encode())
    return path


def _intact(path: pathlib.Path) -> None:
    """The old file byte for byte, and no other file in its folder."""
    assert path.read_bytes() == OLD.encode()
    assert sorted(p.name for p in path.parent.iterdir()) == [path.name]


class _Full(OSError):
    """The failure a full disk gives."""


def _savetxt_failing_after(rows: int):
    real = np.savetxt

    def fake(stream, data, *args, **kwargs):
        real(stream, np.asarray(data)[:rows], *args, **kwargs)
        raise _Full(28, "No space left on device")
    return fake


# 1. a failed write: the old file is intact, nothing is left behind ---------------------------------------------

def test_savetxt_failing_part_way_leaves_the_old_file_intact(tmp_path, monkeypatch):
    path = _old_file(tmp_path)
    monkeypatch.setattr(np, "savetxt", _savetxt_failing_after(3))
    with pytest.raises(_Full):
        rs.write_recording(path, REC)
    _intact(path)


def test_the_streams_write_failing_leaves_the_old_file_intact(tmp_path, monkeypatch):
    path = _old_file(tmp_path)
    real_open = pathlib.Path.open

    class Failing:
        def __init__(self, stream):
            self.stream, self.calls = stream, 0

        def write(self, text):
            self.calls += 1
            if self.calls == 3:
                raise _Full(5, "Input/output error")
            return self.stream.write(text)

        def __getattr__(self, name):
            return getattr(self.stream, name)

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return self.stream.__exit__(*exc)

    def opened(self, mode="r", *args, **kwargs):
        stream = real_open(self, mode, *args, **kwargs)
        return Failing(stream) if any(m in mode for m in "wxa") else stream

    monkeypatch.setattr(pathlib.Path, "open", opened)
    with pytest.raises(_Full):
        rs.write_recording(path, REC)
    _intact(path)


@pytest.mark.parametrize("target", ["fsync", "replace"])
def test_a_failing_fsync_or_rename_leaves_the_old_file_intact(tmp_path, monkeypatch, target):
    path = _old_file(tmp_path)

    def fail(*args, **kwargs):
        raise _Full(28, f"{target} failed")

    monkeypatch.setattr(recording_module.os, target, fail)
    with pytest.raises(_Full):
        rs.write_recording(path, REC)
    monkeypatch.undo()
    _intact(path)


def test_a_new_file_that_fails_leaves_nothing(tmp_path, monkeypatch):
    monkeypatch.setattr(np, "savetxt", _savetxt_failing_after(3))
    with pytest.raises(_Full):
        rs.write_recording(tmp_path / "new.csv", REC)
    assert list(tmp_path.iterdir()) == []


def test_a_successful_write_replaces_the_file_keeps_its_mode_and_leaves_no_temporary(tmp_path):
    path = _old_file(tmp_path)
    os.chmod(path, 0o640)
    rs.write_recording(path, REC)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ride.csv"]
    assert oct(path.stat().st_mode & 0o777) == oct(0o640)
    back = rs.read_recording(path, units="m/s^2")
    np.testing.assert_array_equal(back.acc["z"], REC.acc["z"])


def test_writing_through_a_link_updates_the_file_it_points_to(tmp_path):
    path = _old_file(tmp_path)
    link = tmp_path / "link.csv"
    link.symlink_to(path)
    rs.write_recording(link, REC)
    assert link.is_symlink() and rs.read_recording(path, units="m/s^2").axes == ("x", "z")


@pytest.mark.parametrize("kwargs, error, names", [
    ({"recording": None}, TypeError, "recording = None"),
    ({"acc_format": "%q"}, ValueError, "acc_format = '%q'"),
    ({"units": "G"}, ValueError, "units = 'G'"),
    ({"comment": "bad \ud800"}, ValueError, "comment holds '\\ud800'"),
])
def test_a_refused_write_leaves_the_old_file_intact(tmp_path, kwargs, error, names):
    path = _old_file(tmp_path)
    with pytest.raises(error) as raised:
        rs.write_recording(path, **({"recording": REC} | kwargs))
    assert names in str(raised.value)
    _intact(path)


# 2. a format that cannot hold the values ------------------------------------------------------------------------

@pytest.mark.parametrize("acc_format, error, shows", [
    ("%d", ValueError, "is not a printf conversion of one float; valid: %e, %f or %g"),
    ("%x", ValueError, "is not a printf conversion of one float"),
    ("%s", ValueError, "is not a printf conversion of one float"),
    ("%g,%g", ValueError, "no other text"),
    ("%.6g m/s^2", ValueError, "no other text"),
    ("", ValueError, "is not a printf conversion"),
    ("%.1f", ValueError, "rounds axis x by"),
    ("%.1g", ValueError, "rounds axis"),
    (None, TypeError, "acc_format = None"),
])
def test_a_format_that_loses_the_values_is_refused(tmp_path, acc_format, error, shows):
    with pytest.raises(error) as raised:
        rs.write_recording(tmp_path / "out.csv", REC, acc_format=acc_format)
    message = str(raised.value)
    assert f"acc_format = {acc_format!r}" in message and shows in message and "valid" in message
    assert list(tmp_path.iterdir()) == []


def test_the_rounding_is_measured_against_each_axis_fluctuation(tmp_path):
    """%.3f keeps 1 mm/s², 0.29 mm/s² r.m.s.: fine for 0.1 m/s² (0.4 %), not for an axis of 0.01 m/s² r.m.s.
    (4 %); the shipped example's axes are large enough."""
    big = rs.Recording(0.0, 200.0, {"z": 0.1 * np.sqrt(2) * np.sin(2 * np.pi * 1.3 * T)})
    rs.write_recording(tmp_path / "big.csv", big, acc_format="%.3f")
    back = rs.read_recording(tmp_path / "big.csv", units="m/s^2")
    assert np.max(np.abs(back.acc["z"] - big.acc["z"])) <= 0.0005 + 1e-12
    small = rs.Recording(0.0, 200.0, {"z": 0.01 * np.sqrt(2) * np.sin(2 * np.pi * 1.3 * T)})
    with pytest.raises(ValueError, match=r"acc_format = '%.3f' rounds axis z by .* % of its r.m.s. about the mean"):
        rs.write_recording(tmp_path / "small.csv", small, acc_format="%.3f")
    constant = rs.Recording(0.0, 200.0, {"z": np.full(10, 9.80665)})
    with pytest.raises(ValueError, match="the axis is constant, so only an exact format keeps it"):
        rs.write_recording(tmp_path / "constant.csv", constant, acc_format="%.3f")
    rs.write_recording(tmp_path / "constant.csv", constant, acc_format="%.6g")


@pytest.mark.parametrize("acc_format", ["%.6g", "%.10e", "%12.8f", "%+.7E", "%#.9G"])
def test_float_formats_with_enough_digits_are_accepted(tmp_path, acc_format):
    path = tmp_path / "out.csv"
    rs.write_recording(path, REC, acc_format=acc_format)
    back = rs.read_recording(path, units="m/s^2")
    for axis in REC.axes:
        np.testing.assert_allclose(back.acc[axis], REC.acc[axis], rtol=0, atol=1e-5 * np.abs(REC.acc[axis]).max())


def test_times_far_from_zero_get_the_digits_they_need(tmp_path):
    """At t0 = 1e6 s and 1 kHz 12 significant digits resolve only 1e-3 of a step; the writer takes 16."""
    rec = rs.Recording(1e6, 1000.0, {"z": np.sin(np.arange(3000) / 100.0)})
    path = tmp_path / "late.csv"
    rs.write_recording(path, rec)
    back = rs.read_recording(path, units="m/s^2")
    assert back.t0 == rec.t0 and back.fs == pytest.approx(1000.0, rel=1e-9)
    assert np.max(np.abs(back.t - rec.t)) < 1e-6 / rec.fs


def test_a_time_too_far_from_zero_for_the_rate_is_refused():
    with pytest.raises(ValueError) as raised:
        rs.Recording(1e15, 1000.0, {"z": np.zeros(10)})
    assert f"t0 = {1e15!r} s is too far from zero for fs = 1000 Hz" in str(raised.value)
    assert "valid: |t| <= 4.5e+09 s" in str(raised.value)


# 3. a path that cannot be written -------------------------------------------------------------------------------

def test_a_directory_or_a_missing_directory_is_refused(tmp_path):
    with pytest.raises(ValueError) as raised:
        rs.write_recording(tmp_path, REC)
    assert f"path = {str(tmp_path)!r} is a directory; valid:" in str(raised.value)
    missing = tmp_path / "no" / "x.csv"
    with pytest.raises(ValueError) as raised:
        rs.write_recording(missing, REC)
    assert f"path = {str(missing)!r}: its directory {str(missing.parent)!r} does not exist" in str(raised.value)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(os.geteuid() == 0, reason="permissions do not bind root")
def test_a_read_only_directory_or_file_is_refused(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    old = _old_file(folder)
    os.chmod(old, 0o444)
    with pytest.raises(ValueError, match=r"path = .* is read-only \(permission denied\)"):
        rs.write_recording(old, REC)
    os.chmod(folder, 0o555)
    try:
        with pytest.raises(ValueError, match=r"the directory .* is not writable"):
            rs.write_recording(folder / "new.csv", REC)
    finally:
        os.chmod(folder, 0o755)
    _intact(old)


def test_permission_denied_is_named_as_the_paths_problem(tmp_path, monkeypatch):
    """As root permissions do not bind, so the refusals are driven by os.access and by an open that fails."""
    old = _old_file(tmp_path)
    real_access = os.access
    monkeypatch.setattr(recording_module.os, "access", lambda p, mode: pathlib.Path(p) != old and real_access(p, mode))
    with pytest.raises(ValueError) as raised:
        rs.write_recording(old, REC)
    assert f"path = {str(old)!r} is read-only (permission denied); valid:" in str(raised.value)
    monkeypatch.setattr(recording_module.os, "access", lambda p, mode: False)
    with pytest.raises(ValueError) as raised:
        rs.write_recording(tmp_path / "new.csv", REC)
    assert f"the directory {str(tmp_path)!r} is not writable (permission denied)" in str(raised.value)
    monkeypatch.setattr(recording_module.os, "access", real_access)

    def denied(self, *args, **kwargs):
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(pathlib.Path, "open", denied)
    with pytest.raises(ValueError, match=r"path = .*new.csv.*: the directory .* is not writable"):
        rs.write_recording(tmp_path / "new.csv", REC)
    monkeypatch.undo()
    _intact(old)


def test_an_unreadable_file_is_named(tmp_path, monkeypatch):
    path = tmp_path / "ride.csv"
    path.write_text(HEADER + ROWS)

    def denied(self):
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(pathlib.Path, "read_bytes", denied)
    with pytest.raises(ValueError) as raised:
        rs.read_recording(path, units="m/s^2")
    assert f"path = {str(path)!r} cannot be read (permission denied)" in str(raised.value)


# 4. decoding and numbers ----------------------------------------------------------------------------------------

def _file(tmp_path, data: bytes) -> pathlib.Path:
    path = tmp_path / "rec.csv"
    path.write_bytes(data)
    return path


@pytest.mark.parametrize("data", [
    codecs.BOM_UTF8 + (HEADER + ROWS).encode(),
    codecs.BOM_UTF8 + "".join(f"{k / 200:.12g},0.1,0.2,0.3\r\n" for k in range(40)).encode(),
    (HEADER + ROWS).encode("utf-16"),
    codecs.BOM_UTF16_BE + (HEADER + ROWS).encode("utf-16-be"),
    ("# mesuré à Crewe, m/s²\n" + HEADER + ROWS).encode(),
])
def test_utf8_with_or_without_a_bom_and_utf16_with_one_are_read(tmp_path, data):
    rec = rs.read_recording(_file(tmp_path, data), units="m/s^2")
    assert rec.fs == pytest.approx(200.0) and rec.duration == pytest.approx(39 / 200)


@pytest.mark.parametrize("data, line, offset, shows", [
    (b"# mesur\xe9 \xe0 Crewe\n" + (HEADER + ROWS).encode(), 1, 7, "the byte(s) e9 are not UTF-8 text"),
    (HEADER.encode() + b"0,0.1\n0.005,0.2 m/s\xb2\n", 3, 40, "the byte(s) b2 are not UTF-8 text"),
    (bytes(range(256)) * 4, 3, 128, "are not UTF-8 text"),
    ((HEADER + ROWS).encode("utf-16-le"), 1, 1, "a NUL character"),
    (codecs.BOM_UTF16_LE + "time\n".encode("utf-16-le") + b"\x00\xd8,\x00", 2, 12, "are not UTF-16 text"),
])
def test_other_bytes_are_refused_naming_the_file_line_and_offset(tmp_path, data, line, offset, shows):
    path = _file(tmp_path, data)
    with pytest.raises(ValueError) as raised:
        rs.read_recording(path, units="m/s^2")
    message = str(raised.value)
    assert f"path = {str(path)!r}: line {line}, byte offset {offset}" in message and shows in message
    assert "valid: UTF-8 (with or without a byte-order mark) or UTF-16 with a byte-order mark" in message


def test_utf32_is_refused_by_its_mark(tmp_path):
    path = _file(tmp_path, (HEADER + ROWS).encode("utf-32"))
    with pytest.raises(ValueError, match=r"path = .*: the file starts with the byte-order mark of UTF-32"):
        rs.read_recording(path, units="m/s^2")


@pytest.mark.parametrize("time, cell, column, shows", [
    ("0.005", "1_0", "a_z", "(no digit separators '_')"),
    ("0_005", "0.1", "time", "(no digit separators '_')"),
    ("0.005", "١٢", "a_z", "(only the ASCII digits 0-9)"),
    ("0.005", "１", "a_z", "(only the ASCII digits 0-9)"),
    ("0.005", "0x1p-3", "a_z", "(no hexadecimal)"),
    ("0.005", "1e", "a_z", "is not a number"),
    ("0.005", "\xa00.1", "a_z", "is not a number"),
    ("0.005", "1 0", "a_z", "is not a number"),
    ("0.005", "−0.1", "a_z", "is not a number"),
    ("0.005", "", "a_z", "(the cell is empty)"),
    ("0.005", "nan", "a_z", "nan is not a finite value"),
    ("0.005", "-Infinity", "a_z", "-Infinity is not a finite value"),
    ("0.005", "1e400", "a_z", "1e400 is not a finite value (it overflows a float64)"),
])
def test_what_float_reads_but_a_csv_number_is_not_is_refused(tmp_path, time, cell, column, shows):
    path = tmp_path / "rec.csv"
    path.write_text(HEADER + f"0,0.1\n{time},{cell}\n0.01,0.1\n0.015,0.1\n", encoding="utf-8")
    with pytest.raises(ValueError) as raised:
        rs.read_recording(path, units="m/s^2")
    message = str(raised.value)
    assert message.startswith(f"line 3, column {column}: ") and shows in message and "valid" in message


def test_a_header_unit_written_with_a_superscript_is_read(tmp_path):
    path = tmp_path / "rec.csv"
    path.write_text("time [s],a_z [m/s²]\n" + ROWS, encoding="utf-8")
    assert rs.read_recording(path, units="m/s^2").axes == ("z",)
    with pytest.raises(ValueError, match=r"line 1: column a_z is declared in \[m/s²\], but units = 'g' was given"):
        rs.read_recording(path, units="g")


def test_plain_numbers_with_spaces_signs_and_exponents_are_read(tmp_path):
    path = tmp_path / "rec.csv"
    path.write_text(HEADER + "0, 0.1 \n 0.005\t,+.5\n0.01,5.\n0.015,-2E-1\n", encoding="utf-8")
    assert list(rs.read_recording(path, units="m/s^2").acc["z"]) == [0.1, 0.5, 5.0, -0.2]


def test_a_path_that_is_not_a_file_is_named(tmp_path):
    with pytest.raises(ValueError) as raised:
        rs.read_recording(tmp_path, units="m/s^2")
    assert f"path = {str(tmp_path)!r} is not a file (a directory); valid:" in str(raised.value)


# 5. a recording of a simulated ride holds accelerations ---------------------------------------------------------

@pytest.fixture(scope="module")
def ride() -> rs.Response:
    t = rs.time_grid(2.0, 1e-3)
    return rs.simulate(rs.quarter_car(rs.MK3), t, rs.RandomTrack().sample_velocity(t, 1))


@pytest.mark.parametrize("output", ["defl", "z_v", "zd_v", "f_act", "z_vt"])
def test_an_output_that_is_not_an_acceleration_is_refused(ride, output):
    with pytest.raises(ValueError) as raised:
        rs.recording_from_response(ride, output=output)
    message = str(raised.value)
    assert f"output = {output!r} is not a linear acceleration; valid: an acceleration output [m/s²]" in message
    assert "('zdd_v', 'zdd_b')" in message


@pytest.mark.parametrize("kwargs, error, shows", [
    ({"output": 3}, TypeError, "output = 3"),
    ({"axis": None}, TypeError, "axis = None"),
    ({"axis": "Z"}, ValueError, "axis = 'Z'"),
    ({"source": 3}, TypeError, "source = 3"),
])
def test_other_bad_arguments_are_named(ride, kwargs, error, shows):
    with pytest.raises(error, match="valid") as raised:
        rs.recording_from_response(ride, **kwargs)
    assert shows in str(raised.value)


def test_a_response_on_an_uneven_grid_is_refused():
    t = np.r_[np.arange(100) * 1e-3, 0.2 + np.arange(100) * 1e-3]
    uneven = rs.Response(t, {"zdd_v": np.zeros(t.size)})
    with pytest.raises(ValueError, match="t must be a uniform, increasing grid"):
        rs.recording_from_response(uneven)
