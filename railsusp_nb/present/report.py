"""Tables for notebooks, as aligned plain text (:func:`text_table`) or HTML (:func:`html_table`): fixed precision
and no generated ids, so stored outputs compare equal under nbval."""

from __future__ import annotations

import html
from collections.abc import Sequence

__all__ = ["text_table", "html_table"]

_ALIGNMENTS = ("left", "right", "center")
_KIND_WORDS = {"number": "a number", "integer": "an integer", "text": "a text"}


def _sequence(name: str, value: object) -> list:
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
        raise TypeError(f"{name} = {value!r:.60} is not a sequence; valid: a list or tuple")
    return list(value)


def _spec_kinds(j: int, spec: object) -> tuple[str, ...]:
    """The kinds of value (``"number"``, ``"integer"``, ``"text"``) the format spec ``formats[j]`` can format;
    ``TypeError``/``ValueError`` naming it if it is not a spec or formats nothing."""
    if not isinstance(spec, str):
        raise TypeError(f"formats[{j}] = {spec!r:.60} is not a format spec; valid: a str such as '.3f' or '' (as is)")
    kinds = []
    for kind, probe in (("number", 1.5), ("integer", 1), ("text", "")):
        try:
            format(probe, spec)
        except (TypeError, ValueError):
            continue
        kinds.append(kind)
    if not kinds:
        raise ValueError(f"formats[{j}] = {spec!r} is not a format spec of a number, an integer or a text; valid: "
                         "a spec of Python's format() such as '.3f', '.4g', 'd', '>8' or '' (as is)")
    return tuple(kinds)


def _cells(header: Sequence[str], rows: Sequence[Sequence[object]], formats: Sequence[str] | None) -> list[list[str]]:
    """The header and the formatted rows as strings, checked: every row has the header's length, every spec formats
    something, and every formatted cell is of a kind its spec formats (strings are printed as they are)."""
    header = _sequence("header", header)
    rows = [_sequence(f"rows[{k}]", row) for k, row in enumerate(_sequence("rows", rows))]
    formats = _sequence("formats", formats) if formats is not None else [""] * len(header)
    if len(formats) != len(header) or any(len(r) != len(header) for r in rows):
        raise ValueError(f"every row and formats must have {len(header)} columns, like header = {list(header)}")
    kinds = [_spec_kinds(j, f) for j, f in enumerate(formats)]
    cells = [[str(h) for h in header]]
    for k, row in enumerate(rows):
        line = []
        for j, (v, f) in enumerate(zip(row, formats)):
            if not f or isinstance(v, str):
                line.append(str(v))
                continue
            where = f"rows[{k}][{j}] = {v!r:.60} (row {k}, column {str(header[j])!r})"
            expected = " or ".join(_KIND_WORDS[kind] for kind in kinds[j] if not (kind == "integer" and
                                                                                  "number" in kinds[j]))
            # a truth value formats as 1.000 under a number's spec: a wrong number, not an error
            if isinstance(v, bool) and "text" not in kinds[j]:
                raise ValueError(f"{where} is a truth value, and {expected} is expected for formats[{j}] = {f!r}")
            try:
                line.append(format(v, f))
            except (TypeError, ValueError):
                raise ValueError(f"{where} cannot be formatted: it is a {type(v).__name__}, and {expected} is expected "
                                 f"for formats[{j}] = {f!r}; valid: a value of that kind, or a str (printed as it "
                                 "is)") from None
        cells.append(line)
    return cells


def text_table(header: Sequence[str], rows: Sequence[Sequence[object]], formats: Sequence[str] | None = None) -> str:
    """Rows as an aligned text table. ``formats`` gives a format spec per column (e.g. ``".3f"``); strings and
    columns with an empty spec are printed as they are. ``TypeError``/``ValueError`` naming the row and column of a
    cell the column's spec cannot format (``None`` under ``".3f"``), and for a spec that formats nothing."""
    cells = _cells(header, rows, formats)
    widths = [max(len(r[i]) for r in cells) for i in range(len(cells[0]))]

    def line(r: list[str]) -> str:
        return "  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(r, widths))).rstrip()

    rule = "  ".join("-" * w for w in widths)
    return "\n".join([line(cells[0]), rule, *map(line, cells[1:])])


def html_table(header: Sequence[str], rows: Sequence[Sequence[object]], formats: Sequence[str] | None = None,
               align: Sequence[str] | None = None) -> str:
    """Rows as an HTML ``<table>`` (for ``IPython.display.HTML``), the same cells as :func:`text_table`: ``formats``
    gives a format spec per column. ``align`` gives each column's alignment, ``"left"``, ``"right"`` or
    ``"center"`` (default: the first column left, the others right, as in :func:`text_table`). Every cell is
    HTML-escaped, aligned, padded and ruled by inline styles, so that the table reads the same in JupyterLab (which
    right-aligns cells by default) and on a page whose theme does not style tables in outputs; the markup holds no
    ids, classes or scripts, so the same rows always give the same string.

    >>> print(html_table(["mode"], [["body"]]))
    <table style="border-collapse: collapse; font-size: 0.85em">
    <thead>
    <tr><th style="text-align: left; padding: 0.3em 0.6em; border-bottom: 2px solid #888">mode</th></tr>
    </thead>
    <tbody>
    <tr><td style="text-align: left; padding: 0.3em 0.6em; border-bottom: 1px solid #ddd; vertical-align: top">body</td></tr>
    </tbody>
    </table>
    """
    cells = _cells(header, rows, formats)
    n = len(cells[0])
    align = ["left"] + ["right"] * (n - 1) if align is None else _sequence("align", align)
    if len(align) != n:
        raise ValueError(f"align = {align!r} must give one alignment per column ({n} columns)")
    for j, a in enumerate(align):
        if a not in _ALIGNMENTS:
            raise ValueError(f"align[{j}] = {a!r} is not an alignment; valid: {', '.join(map(repr, _ALIGNMENTS))}")

    def row(tag: str, values: list[str], style: str) -> str:
        return "<tr>" + "".join(f'<{tag} style="text-align: {a}; padding: 0.3em 0.6em; {style}">'
                                f"{html.escape(v)}</{tag}>" for v, a in zip(values, align)) + "</tr>"

    head = row("th", cells[0], "border-bottom: 2px solid #888")
    body = [row("td", r, "border-bottom: 1px solid #ddd; vertical-align: top") for r in cells[1:]]
    table = '<table style="border-collapse: collapse; font-size: 0.85em">'
    return "\n".join([table, "<thead>", head, "</thead>", "<tbody>", *body, "</tbody>", "</table>"])
