"""What every chapter's exercise tests share (tests/test_exercises_chNN.py): the stored notebook's cells, and the
three verdicts an exercise must give."""

from __future__ import annotations

from pathlib import Path

import nbformat

from railsusp_nb.exercises import EXERCISES, grade

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"


def cell(notebook: str, cell_id: str) -> nbformat.NotebookNode:
    """The cell ``cell_id`` of the stored ``notebook`` (file name in notebooks/)."""
    return next(c for c in nbformat.read(NOTEBOOKS / notebook, as_version=4).cells if c.get("id") == cell_id)


def _printed(cells: list[nbformat.NotebookNode]) -> str:
    return "".join(o.get("text", "") for c in cells for o in c.outputs)


def printed(notebook: str, cell_id: str) -> str:
    """What the cell printed (its stored stream outputs, joined)."""
    return _printed([cell(notebook, cell_id)])


def printed_basis(notebook: str) -> str:
    """What the cells of the stored ``notebook`` tagged ``exercise-basis`` printed: the chapter's own results that
    its exercises' answers are checked against (found by tag, so that rewording their code breaks nothing)."""
    cells = nbformat.read(NOTEBOOKS / notebook, as_version=4).cells
    return _printed([c for c in cells if "exercise-basis" in c.metadata.get("tags", [])])


def check_verdicts(key: str, wrong: object) -> None:
    """The right answer is right, no answer is "unanswered" and ``wrong`` gets "not yet" with the hint."""
    grade(key, None)                       # loads every chapter's exercises
    exercise = EXERCISES[key]
    assert grade(key, exercise.expected()).right
    assert grade(key, None).status == "unanswered"
    verdict = grade(key, wrong)
    assert verdict.status == "wrong" and "not yet" in verdict.message and exercise.hint in verdict.message
