"""Acceleration recordings: a uniformly sampled record of the vehicle axes, and plain CSV files of them — a
validating loader and a writer — plus the recording of a simulated ride (the model's output as if measured).

**The format.** Comma-separated values, one sample per line: the time [s], then the accelerations. Without a header
the columns are ``time, a_x, a_y, a_z`` (longitudinal, lateral, vertical, as EN 12299 names the vehicle axes). An
optional first line names the columns instead — ``time`` first, then any of ``a_x``, ``a_y``, ``a_z``, each once,
each name optionally followed by its unit in brackets (``a_z [m/s^2]``, also written ``[m/s²]``, ``time [s]``) — so
that a vertical-only record (a model's output) can say so: ``time [s],a_z [m/s^2]``. Lines starting with ``#`` are
comments; blank lines are skipped. The acceleration unit is given by the caller, ``"m/s^2"`` or ``"g"`` (standard
gravity, :data:`railsusp_nb.G_STANDARD`); there is no default, and a unit in the header must agree with it.

**What is refused** (``ValueError`` naming the problem and the 1-based line number): a wrong number of columns, a
field that is not a number, NaN or ±inf, a time that does not increase, a gap (a step more than 1.5 nominal steps),
and a step that differs from the nominal one by more than ``jitter`` (default 1 %) of it. The nominal step is the
median step. 1 % is far above the timing error of a clocked converter and of times written with enough digits
(:func:`write_recording` writes at least 12 significant digits), and below what a dropped sample (100 %) or an
irregular source (phone sensors: resample them to a uniform grid first) produces; the weighting's exact
discretisation assumes one step, and a 1 % step error shifts every frequency by at most 1 %.

**A number** is a plain decimal: an optional sign, ASCII digits with an optional decimal point, an optional exponent
(``-0.25``, ``3``, ``.5``, ``1.5e-3``, ``2E+1``), with spaces or tabs around it ignored. Python's ``float`` accepts
more, and each of these is refused rather than read as something the file did not mean: digit separators (``1_0``
would be 10), digits of other scripts (``١٢``, full-width ``１``), other white space (a no-break space is what a
spreadsheet writes as a thousands separator), ``nan``, ``inf`` and ``infinity`` in any case (a missing or saturated
sample is to be repaired or cut, not averaged), and a value that overflows to ±inf (``1e400``). Hexadecimal
(``0x1p-3``), a bare exponent (``1e``) and a decimal comma (which shows as an extra column) are refused as well.

**Encoding**: UTF-8, with or without a byte-order mark (spreadsheet programs write one in "CSV UTF-8"), or UTF-16
with a byte-order mark (what Windows PowerShell's ``>`` and ``Out-File`` write; the mark names the encoding, so
nothing is guessed). Any other bytes (Latin-1 or Windows-1252 text, UTF-16 without its mark, UTF-32, binary data) are
refused with a ``ValueError`` naming the file, the line and the byte offset: a wrong guess of the encoding would
turn text into other text without a sign, so the file is to be converted to UTF-8 first.

Everything returned is SI (m/s², s).
"""

from __future__ import annotations

import codecs
import contextlib
import math
import os
import re
import secrets
import stat
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import numpy as np

from .. import _checks
from ..systems import Response, uniform_step
from ..units import G_STANDARD
from .weightings import acceleration_output

__all__ = ["AXES", "UNITS", "EXAMPLE_RIDE", "Recording", "read_recording", "write_recording",
           "recording_from_response"]

#: The vehicle axes of EN 12299: x longitudinal, y lateral, z vertical.
AXES = ("x", "y", "z")
#: Accepted acceleration units and their factor to m/s².
UNITS = MappingProxyType({"m/s^2": 1.0, "g": G_STANDARD})
#: The synthetic 3-axis ride shipped with the package (60 s at 200 Hz, m/s²; written by
#: ``python -m railsusp_nb.data.make_example_ride``, whose docstring says what it holds).
EXAMPLE_RIDE = Path(__file__).resolve().parents[2] / "data" / "example_ride_3axis.csv"

_HEADER_FIELD = re.compile(r"^\s*(time|a_x|a_y|a_z)\s*(?:\[\s*([^\]]*?)\s*\])?\s*$", re.IGNORECASE)
_NUMBER_START = re.compile(r"^\s*[-+]?([0-9]|\.[0-9]|nan|inf)", re.IGNORECASE)
_NUMBER = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")
_NOT_FINITE = ("nan", "inf", "infinity")
#: Byte-order marks, longest first (UTF-32's little-endian mark begins with UTF-16's), and the codec each names.
_BOMS = ((codecs.BOM_UTF32_LE, None), (codecs.BOM_UTF32_BE, None), (codecs.BOM_UTF8, "utf-8"),
         (codecs.BOM_UTF16_LE, "utf-16-le"), (codecs.BOM_UTF16_BE, "utf-16-be"))
_ENCODINGS = "UTF-8 (with or without a byte-order mark) or UTF-16 with a byte-order mark"
#: A printf conversion of one float and nothing else: other text would become part of every cell.
_FLOAT_FORMAT = re.compile(r"%[-+ #0]*[0-9]*(?:\.[0-9]*)?[eEfFgG]")
#: The largest r.m.s. rounding error acc_format may make, as a fraction of each axis' r.m.s. about its mean.
_FORMAT_RESOLUTION = 0.01
#: How far a written time may be from the recording's, as a fraction of the step 1/fs.
_TIME_RESOLUTION = 1e-6
#: The largest |t|·fs of a recording: beyond it float64 times are further apart than 1e-3 of a step.
_MAX_STEPS_FROM_ZERO = 2.0**52 * 1e-3


@dataclass(frozen=True)
class Recording:
    """A uniformly sampled acceleration record: the time ``t0`` [s] of the first sample, the sample rate ``fs``
    [Hz], and the accelerations [m/s²] of the axes recorded (``acc``: axis name → 1-D array, some of ``"x"``,
    ``"y"``, ``"z"``, all of one length >= 2, finite). ``source`` says where it came from. The arrays are copied
    and read-only. The times must stay within 4.5e12 steps of zero (|t|·fs <= 2⁵²·1e-3, e.g. |t0| up to 4.5e9 s at
    1 kHz): beyond that float64 times are further apart than a thousandth of a step."""

    t0: float
    fs: float
    acc: Mapping[str, np.ndarray]
    source: str = ""
    _length: int = field(init=False, repr=False, default=0)

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        object.__setattr__(self, "t0", _checks.real("t0", self.t0, "a finite time [s]"))
        object.__setattr__(self, "fs", _checks.positive("fs", self.fs, "Hz"))
        _checks.instance("source", self.source, str, "a text saying where the record came from")
        _checks.instance("acc", self.acc, Mapping, f"a mapping of some of the axes {AXES} to arrays [m/s^2]")
        unknown = [axis for axis in self.acc if axis not in AXES]
        if unknown or not self.acc:
            raise ValueError(f"acc holds the axes {list(self.acc)}; valid: one or more of {AXES}")
        acc = {axis: _checks.array(f"acc[{axis!r}]", self.acc[axis], unit="m/s^2").copy()
               for axis in AXES if axis in self.acc}
        lengths = {axis: a.size for axis, a in acc.items()}
        if len(set(lengths.values())) != 1 or min(lengths.values()) < 2:
            raise ValueError(f"acc must hold arrays of one length >= 2 samples; got lengths {lengths}")
        length = next(iter(lengths.values()))
        farthest = max(abs(self.t0), abs(self.t0 + (length - 1) / self.fs))
        if farthest * self.fs > _MAX_STEPS_FROM_ZERO:
            raise ValueError(f"t0 = {self.t0!r} s is too far from zero for fs = {self.fs:g} Hz: float64 times near "
                             f"{farthest:.3g} s are further apart than 1e-3 of the step 1/fs; valid: |t| <= "
                             f"{_MAX_STEPS_FROM_ZERO / self.fs:.3g} s at this rate (count the time from the start of "
                             "the record)")
        for a in acc.values():
            a.setflags(write=False)
        object.__setattr__(self, "acc", MappingProxyType(acc))
        object.__setattr__(self, "_length", length)

    @property
    def axes(self) -> tuple[str, ...]:
        """The axes recorded, in the order x, y, z."""
        return tuple(self.acc)

    @property
    def t(self) -> np.ndarray:
        """Sample times [s]: t0 + k/fs."""
        return self.t0 + np.arange(self._length) / self.fs

    @property
    def duration(self) -> float:
        """Time from the first to the last sample [s]."""
        return (self._length - 1) / self.fs


def _unit_factor(units: object) -> float:
    __tracebackhide__ = True
    if units is None:
        raise ValueError(f"units is required (no default is guessed): the unit of the accelerations in the file, "
                         f"one of {tuple(UNITS)}")
    if not isinstance(units, str) or units not in UNITS:
        raise ValueError(f"units = {units!r} is not an accepted unit; valid: {tuple(UNITS)}")
    return UNITS[units]


def _header(fields: list[str], line_no: int, units: str) -> list[str] | None:
    """The column names of a header line, or ``None`` if the line is data."""
    __tracebackhide__ = True
    if _NUMBER_START.match(fields[0]):
        return None
    names = []
    for text in fields:
        match = _HEADER_FIELD.match(text)
        if not match:
            raise ValueError(f"line {line_no}: header field {text.strip()!r} is not one of time, a_x, a_y, a_z "
                             "(optionally with a unit in brackets)")
        name, unit = match.group(1).lower(), match.group(2)
        if unit:
            expected = "s" if name == "time" else units
            if unit.replace(" ", "").replace("²", "^2") != expected:
                raise ValueError(f"line {line_no}: column {name} is declared in [{unit}], but "
                                 f"{'times must be in s' if name == 'time' else f'units = {units!r} was given'}")
        names.append(name)
    if names[0] != "time" or len(set(names)) != len(names) or len(names) < 2:
        raise ValueError(f"line {line_no}: the header must name time first and then distinct acceleration columns "
                         f"(a_x, a_y, a_z); got {names}")
    return names


def _split(text: str) -> list[str]:
    """``text`` cut into lines at ``\\n``, ``\\r\\n`` or ``\\r`` (universal newlines, as a text file reads them)."""
    return text.replace("\r\n", "\n").replace("\r", "\n").split("\n")


def _text(path: Path) -> str:
    """The text of the file ``path``: UTF-8 with or without a byte-order mark, or UTF-16 with one (module
    docstring); ``ValueError`` naming the file, the line and the byte offset of anything else."""
    __tracebackhide__ = True
    try:
        data = path.read_bytes()
    except PermissionError:
        raise ValueError(f"path = {str(path)!r} cannot be read (permission denied); valid: a CSV file you may "
                         "read") from None
    encoding, skip = "utf-8", 0
    for bom, codec in _BOMS:
        if data.startswith(bom):
            if codec is None:
                raise ValueError(f"path = {str(path)!r}: the file starts with the byte-order mark of UTF-32, which is "
                                 f"not read; valid: {_ENCODINGS} (convert the file to UTF-8 first)")
            encoding, skip = codec, len(bom)
            break
    name = encoding.upper().replace("-LE", "").replace("-BE", "")
    try:
        text = data[skip:].decode(encoding)
    except UnicodeDecodeError as error:
        offset = skip + error.start
        line = len(_split(data[skip:offset].decode(encoding)))
        raise ValueError(f"path = {str(path)!r}: line {line}, byte offset {offset}: the byte(s) "
                         f"{data[offset:skip + error.end].hex(' ')} are not {name} text; valid: {_ENCODINGS} "
                         "(a Latin-1 or Windows-1252 file must be converted to UTF-8 first, and a binary file is "
                         "not a CSV recording)") from None
    nul = text.find("\x00")
    if nul >= 0:
        offset = skip + len(text[:nul].encode(encoding))
        raise ValueError(f"path = {str(path)!r}: line {len(_split(text[:nul]))}, byte offset {offset}: a NUL "
                         f"character, which no CSV text holds (UTF-16 without its byte-order mark, or binary data?); "
                         f"valid: {_ENCODINGS}")
    return text


def _number(cell: str, line_no: int, name: str) -> float:
    """The plain decimal number in ``cell`` (module docstring), or ``ValueError`` naming the line and column."""
    __tracebackhide__ = True
    text = cell.strip(" \t")
    where = f"line {line_no}, column {name}"
    if text.lower().lstrip("+-") in _NOT_FINITE:
        raise ValueError(f"{where}: {text} is not a finite value; valid: a finite decimal number (repair or cut a "
                         "missing or saturated sample before reading)")
    if not _NUMBER.fullmatch(text):
        if not text:
            reason = "the cell is empty"
        elif "_" in text:
            reason = "no digit separators '_'"
        elif any(c.isdigit() and not c.isascii() for c in text):
            reason = "only the ASCII digits 0-9"
        elif text.lower().lstrip("+-").startswith("0x"):
            reason = "no hexadecimal"
        else:
            reason = "an optional sign, digits 0-9 with an optional point, an optional exponent"
        raise ValueError(f"{where}: {text!r} is not a number; valid: a decimal number such as -0.25, 3 or 1.5e-3 "
                         f"({reason})")
    number = float(text)
    if not math.isfinite(number):
        raise ValueError(f"{where}: {text} is not a finite value (it overflows a float64); valid: a decimal number "
                         "of magnitude below 1.8e308")
    return number


def _rows(path: Path, units: str) -> tuple[list[str], np.ndarray, list[int]]:
    """The column names, the data (one row per sample) and each row's line number of the CSV file ``path``."""
    __tracebackhide__ = True
    names, rows, line_numbers = None, [], []
    for line_no, line in enumerate(_split(_text(path)), start=1):
        text = line.strip(" \t")
        if not text or text.startswith("#"):
            continue
        fields = text.split(",")
        if names is None:
            names = _header(fields, line_no, units)
            if names is not None:
                continue
            names = ["time", "a_x", "a_y", "a_z"]
        if len(fields) != len(names):
            raise ValueError(f"line {line_no}: expected {len(names)} comma-separated columns "
                             f"({', '.join(names)}), found {len(fields)}")
        rows.append([_number(value, line_no, name) for name, value in zip(names, fields)])
        line_numbers.append(line_no)
    if len(rows) < 2:
        raise ValueError(f"{path.name}: the file holds {len(rows)} data line{'' if len(rows) == 1 else 's'}; at least "
                         "2 are needed")
    return names, np.array(rows), line_numbers


def _check_times(t: np.ndarray, line_numbers: list[int], jitter: float) -> None:
    """Times that increase, without a gap, each step within ``jitter`` of the median step."""
    __tracebackhide__ = True
    steps = np.diff(t)
    if np.any(steps <= 0):
        k = int(np.flatnonzero(steps <= 0)[0])
        raise ValueError(f"line {line_numbers[k + 1]}: time {float(t[k + 1])!r} s does not increase (the previous "
                         f"data line, {line_numbers[k]}, has {float(t[k])!r} s)")
    dt = float(np.median(steps))
    gap = np.flatnonzero(steps > 1.5 * dt)
    if gap.size:
        k = int(gap[0])
        raise ValueError(f"line {line_numbers[k + 1]}: a gap of {steps[k]:.6g} s after line {line_numbers[k]} "
                         f"(about {round(steps[k] / dt) - 1} samples missing at the nominal step {dt:.6g} s)")
    uneven = np.flatnonzero(np.abs(steps - dt) > jitter * dt)
    if uneven.size:
        k = int(uneven[0])
        raise ValueError(f"line {line_numbers[k + 1]}: the time step {steps[k]:.6g} s differs from the nominal "
                         f"{dt:.6g} s by more than {100 * jitter:g} % (non-uniform sampling; resample the record "
                         "to a uniform grid first)")


def read_recording(path: str | Path, units: str | None = None, jitter: float = 0.01) -> Recording:
    """Read and validate a CSV recording (module docstring) whose accelerations are in ``units`` (``"m/s^2"`` or
    ``"g"``, required). ``jitter`` (0 < jitter < 0.5) is the accepted deviation of each time step from the nominal
    (median) step, as a fraction of it. Returns a :class:`Recording` in SI units; its rate is the mean one,
    (N − 1) / (t_last − t_first).

    Raises ``ValueError`` naming the problem and its line for a malformed file, and for missing or unknown units or
    a bad ``jitter``; ``TypeError`` for a path that is not a str or Path."""
    __tracebackhide__ = True
    _checks.instance("path", path, (str, Path), "the path of a CSV file (str or pathlib.Path)")
    factor = _unit_factor(units)
    jitter = _checks.real("jitter", jitter, "0 < jitter < 0.5 (a fraction of the time step)")
    if not 0.0 < jitter < 0.5:
        raise ValueError(f"jitter = {jitter!r} is out of range; valid range: 0 < jitter < 0.5 (a fraction of the "
                         "time step)")
    path = Path(path)
    if not path.is_file():
        problem = "a directory" if path.is_dir() else "not a regular file" if path.exists() else "missing"
        raise ValueError(f"path = {str(path)!r} is not a file ({problem}); valid: the path of an existing CSV file")
    names, data, line_numbers = _rows(path, units)
    t = data[:, 0]
    _check_times(t, line_numbers, jitter)
    fs = (t.size - 1) / (t[-1] - t[0])
    acc = {name[2]: factor * data[:, j] for j, name in enumerate(names) if j > 0}
    return Recording(t0=float(t[0]), fs=float(fs), acc=acc, source=path.name)


def _format_problem(acc_format: object, columns: dict[str, np.ndarray], units: str) -> str | None:
    """What is wrong with ``acc_format`` for the ``columns`` (axis → values in ``units``), or ``None``: a printf
    conversion of one float and nothing else, whose rounding error has an r.m.s. of at most
    :data:`_FORMAT_RESOLUTION` of every axis' r.m.s. about its mean."""
    __tracebackhide__ = True
    _checks.instance("acc_format", acc_format, str, "a printf format of one float, e.g. '%.6g' or '%.10e'")
    if not _FLOAT_FORMAT.fullmatch(acc_format):
        return ("is not a printf conversion of one float; valid: %e, %f or %g (or %E, %F, %G) with optional flags, "
                "width and precision and no other text, e.g. '%.6g' or '%.10e'")
    for axis, values in columns.items():
        written = np.array([float(acc_format % v) for v in values.tolist()])
        error = float(np.sqrt(np.mean((written - values) ** 2)))
        constant = bool(np.all(values == values[0]))
        spread = 0.0 if constant else float(np.std(values))
        if error > _FORMAT_RESOLUTION * spread:
            share = ("and the axis is constant, so only an exact format keeps it" if constant
                     else f"{100 * error / spread:.3g} % of its r.m.s. about the mean, {spread:.3g} {units}")
            return (f"rounds axis {axis} by {error:.3g} {units} r.m.s., {share}; valid: a float format whose "
                    f"rounding stays within {100 * _FORMAT_RESOLUTION:g} % of every axis' r.m.s. about its mean, "
                    "e.g. '%.6g' (6 significant digits) or the default '%.17g' (every float exactly)")
    return None


def _time_format(t: np.ndarray, fs: float) -> str:
    """``"%.<N>g"`` with the fewest N >= 12 significant digits that write every time of ``t`` within
    :data:`_TIME_RESOLUTION` of the step 1/``fs`` [Hz]; N = 17 (every float exactly) at most."""
    largest = float(np.max(np.abs(t)))
    if largest == 0.0:
        return "%.12g"
    # %.Ng rounds to half a unit of the N-th significant digit: 0.5·10^(e − N + 1), e the decimal exponent
    exponent = math.floor(math.log10(largest))
    digits = math.ceil(exponent + 1 - math.log10(2.0 * _TIME_RESOLUTION / fs))
    return f"%.{min(17, max(12, digits))}g"


def _writable_target(path: Path) -> Path:
    """The file to replace for ``path`` (through a symbolic link, the file it points to); ``ValueError`` naming
    ``path`` unless it is a regular file or a new name in an existing directory that may be written."""
    __tracebackhide__ = True
    shown = f"path = {str(path)!r}"
    # replacing a link by a file would cut the link; replace what it points to
    target = path.resolve() if path.is_symlink() else path
    if target.is_dir():
        raise ValueError(f"{shown} is a directory; valid: the path of a CSV file (a new name or an existing file)")
    if target.exists() and not target.is_file():
        raise ValueError(f"{shown} is not a regular file; valid: the path of a CSV file (a new name or an existing "
                         "file)")
    folder = target.parent
    if not folder.is_dir():
        problem = "does not exist" if not folder.exists() else "is not a directory"
        raise ValueError(f"{shown}: its directory {str(folder)!r} {problem}; valid: a file in an existing directory "
                         "(create the directory first)")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise ValueError(f"{shown}: the directory {str(folder)!r} is not writable (permission denied); valid: a file "
                         "in a directory you may write to")
    if target.exists() and not os.access(target, os.W_OK):
        raise ValueError(f"{shown} is read-only (permission denied); valid: a file you may write (make it writable, "
                         "or choose another name)")
    return target


def _sync_directory(folder: Path) -> None:
    """Make a rename in ``folder`` durable; systems that cannot open a directory have nothing to sync."""
    with contextlib.suppress(OSError):
        handle = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(handle)
        finally:
            os.close(handle)


def write_recording(path: str | Path, recording: Recording, units: str = "m/s^2", acc_format: str = "%.17g",
                    comment: str = "") -> None:
    """Write ``recording`` as CSV (module docstring) with a header naming its axes and ``units``; ``comment`` lines
    (``#``) go first. Accelerations in the printf format ``acc_format``: one float conversion (``%e``, ``%f``,
    ``%g``, with optional flags, width and precision, no other text) whose rounding of the recording's values, in
    ``units``, has an r.m.s. of at most 1 % of each axis' r.m.s. about its mean — then it changes any r.m.s. computed
    from the file by about (1 %)²/2 = 5e-5, rounding noise adding in quadrature (``"%.3f"`` in m/s² keeps 1 mm/s²:
    0.29 mm/s² r.m.s., fine for accelerations of 0.03 m/s² r.m.s. and more). The default ``"%.17g"`` writes every
    float exactly. Times get 12 significant digits, more where the record is far from time zero (up to 17, exact), so
    that each is written within 1e-6 of a step.

    The file is replaced atomically: the text goes to a temporary file in the same directory, is flushed to disk and
    then renamed over ``path``, so that a failure part-way (a full disk) leaves an existing file as it was and no
    partial or temporary file behind; the failure's own ``OSError`` is raised. A path that cannot be written —
    a directory, a missing directory, a directory or a file without write permission — is refused beforehand with a
    ``ValueError`` naming ``path``. Raises ``TypeError``/``ValueError`` for a bad recording, unit, format or comment;
    nothing is written then."""
    __tracebackhide__ = True
    _checks.instance("path", path, (str, Path), "the path of the CSV file to write (str or pathlib.Path)")
    _checks.instance("recording", recording, Recording, "a Recording, e.g. from railsusp_nb.read_recording")
    factor = _unit_factor(units)
    _checks.instance("comment", comment, str, "text, one comment line per line")
    try:
        comment.encode("utf-8")
    except UnicodeEncodeError as error:
        raise ValueError(f"comment holds {comment[error.start]!r} at position {error.start}, which UTF-8 cannot "
                         "write (a lone surrogate); valid: text of Unicode characters") from None
    if "\x00" in comment:
        raise ValueError(f"comment holds a NUL character at position {comment.index(chr(0))}, which read_recording "
                         "refuses; valid: text without NUL characters")
    columns = {axis: recording.acc[axis] / factor for axis in recording.axes}
    problem = _format_problem(acc_format, columns, units)
    if problem:
        raise ValueError(f"acc_format = {acc_format!r} {problem}")
    target = _writable_target(Path(path))
    header = ",".join(["time [s]"] + [f"a_{axis} [{units}]" for axis in recording.axes])
    lines = [f"# {text}" for text in comment.splitlines()] + [header]
    fmt = ",".join([_time_format(recording.t, recording.fs)] + [acc_format] * len(recording.axes))
    data = np.column_stack([recording.t, *columns.values()])
    mode = stat.S_IMODE(target.stat().st_mode) if target.exists() else None
    temporary = target.with_name(f".{target.name}.{secrets.token_hex(6)}.tmp")
    try:
        stream = temporary.open("x", encoding="utf-8", newline="\n")
    except PermissionError:
        raise ValueError(f"path = {str(path)!r}: the directory {str(target.parent)!r} is not writable (permission "
                         "denied); valid: a file in a directory you may write to") from None
    try:
        with stream:
            stream.write("\n".join(lines) + "\n")
            np.savetxt(stream, data, fmt=fmt, delimiter=",")
            stream.flush()
            os.fsync(stream.fileno())
        if mode is not None:
            os.chmod(temporary, mode)
        os.replace(temporary, target)
    except BaseException:
        with contextlib.suppress(OSError):
            temporary.unlink()
        raise
    _sync_directory(target.parent)


def recording_from_response(response: Response, output: str = "zdd_v", every: int = 1, axis: str = "z",
                            source: str | None = None) -> Recording:
    """A simulated ride as a recording: the ``output`` of ``response`` (a :class:`railsusp_nb.Response` of
    :func:`railsusp_nb.simulate`; default the body acceleration z̈_v [m/s²]) as the axis ``axis``, every
    ``every``-th sample. Decimation has no anti-alias filter: choose ``every`` so that the output holds nothing of
    note above the new Nyquist frequency (for the MK III body acceleration, 1.8e-6 of its mean square lies above
    100 Hz). The quarter car is vertical, so its recording holds one axis and a report on it is vertical-only.

    Raises ``TypeError`` for a response that is not a Response, ``ValueError`` for an output it does not have or one
    that is not a linear acceleration [m/s²] (by the package's naming rule a ``zdd_<point>``: a recording holds
    accelerations), an ``every`` that leaves fewer than 2 samples, an unknown axis, or a time grid that is not
    uniform."""
    __tracebackhide__ = True
    _checks.instance("response", response, Response, "a Response, e.g. from railsusp_nb.simulate")
    _checks.instance("output", output, str, "the name of an acceleration output of the response, e.g. 'zdd_v'")
    samples = response[output]
    acceleration_output("output", output, tuple(response.y))
    every = _checks.integer("every", every, minimum=1)
    axis = _checks.choice("axis", axis, AXES, "vehicle axis")
    if source is not None:
        _checks.instance("source", source, str, "a text saying where the record came from")
    t = np.asarray(response.t, dtype=float)[::every]
    if t.size < 2:
        raise ValueError(f"every = {every} leaves {t.size} sample of the ride; valid: at most "
                         f"{max(1, response.t.size - 1)}")
    step = uniform_step(t)
    return Recording(t0=float(t[0]), fs=1.0 / step, acc={axis: samples[::every]},
                     source=source if source is not None else f"simulated ride, output {output}")
