"""The notebooks' cell tags: one vocabulary, written once (the README's "Cell tags" table), and every tag that a test
or the book selects cells by is on the cells that play that role.

The tests find cells by tag rather than by the words of their code, so that rewording a line breaks nothing; what they
gain in that, they would lose to a cell that plays a role untagged (a figure or panel that no test looks at). So the
roles that can be read off a cell's stored outputs (an image, a panel's placeholder) are checked against its tags.
"""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

from railsusp_nb.present.panels import PLACEHOLDER

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))

#: Tags that myst-nb, sphinx-book-theme, nbval or nbclient act on: ours must never be one of them.
TOOLCHAIN = re.compile(r"(?:remove|hide|scroll)[-_].*|nbval-.*|margin|popout|full[-_]width|output_scroll"
                       r"|raises-exception|skip-execution")


def _vocabulary() -> dict[str, str]:
    """The README's "Cell tags" table: tag -> the role it names."""
    section = (ROOT / "README.md").read_text(encoding="utf-8").split("\n## Cell tags\n", 1)[1].split("\n## ", 1)[0]
    rows = re.findall(r"^\| `([^`]+)` \| ([^|]+) \|", section, re.M)
    assert rows, "the README's 'Cell tags' section has no table"
    return {tag: role.strip() for tag, role in rows}


VOCABULARY = _vocabulary()


def _cells(path: Path) -> list[nbformat.NotebookNode]:
    return nbformat.read(path, as_version=4).cells


def _tags(cell: nbformat.NotebookNode) -> list[str]:
    return cell.metadata.get("tags", [])


def _stores_image(cell: nbformat.NotebookNode) -> bool:
    return any("image/png" in output.get("data", {}) for output in cell.get("outputs", []))


def _is_panel(cell: nbformat.NotebookNode) -> bool:
    return any(str(output.get("data", {}).get("text/plain", "")).strip() == PLACEHOLDER
               for output in cell.get("outputs", []))


def test_the_vocabulary_uses_no_name_the_toolchain_acts_on():
    assert not [tag for tag in VOCABULARY if TOOLCHAIN.fullmatch(tag)]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_every_tag_is_in_the_vocabulary(path):
    for cell in _cells(path):
        tags = _tags(cell)
        assert isinstance(tags, list) and len(set(tags)) == len(tags), f"{path.name}, {cell.get('id')}: tags {tags!r}"
        unknown = sorted(set(tags) - set(VOCABULARY))
        assert not unknown, f"{path.name}, {cell.get('id')}: {unknown} not in the README's 'Cell tags' table"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_a_cell_is_tagged_figure_or_panel_static_exactly_when_it_stores_an_image(path):
    for cell in _cells(path):
        if cell.cell_type != "code":
            continue
        roles, image = {"figure", "panel-static"} & set(_tags(cell)), _stores_image(cell)
        assert len(roles) == image, f"{path.name}, {cell.get('id')}: image stored {image}, tagged {sorted(roles)}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_a_panel_is_tagged_with_its_setup_before_and_its_static_copy_after(path):
    cells = [cell for cell in _cells(path) if cell.cell_type == "code"]
    for cell in cells:
        assert ("panel" in _tags(cell)) == _is_panel(cell), (
            f"{path.name}, {cell.get('id')}: tagged 'panel' exactly when it stores the panel's placeholder")
    at = [i for i, cell in enumerate(cells) if "panel" in _tags(cell)]
    before = [i for i, cell in enumerate(cells) if "panel-setup" in _tags(cell)]
    after = [i for i, cell in enumerate(cells) if "panel-static" in _tags(cell)]
    if not at:
        assert not before and not after, f"{path.name}: 'panel-setup' or 'panel-static' without a panel"
        return
    assert len(at) == 1, f"{path.name}: {len(at)} panels"
    assert before and max(before) < at[0], f"{path.name}: the cells tagged 'panel-setup' must come before the panel"
    assert after and min(after) > at[0], f"{path.name}: the cells tagged 'panel-static' must come after the panel"


def test_one_cell_is_the_student_edit_and_the_vehicle_cells_follow_it():
    """test_notebook_edits.py replaces the first statement of the ``student-edit`` cell (and checks that it sets
    ``model``) and compares the ``depends-on-vehicle`` cells' text: both tags belong to one notebook, the vehicle
    cells from the edit on."""
    found = {path.name: [(i, _tags(c)) for i, c in enumerate(_cells(path))
                         if {"student-edit", "depends-on-vehicle"} & set(_tags(c))] for path in NOTEBOOKS}
    found = {name: tagged for name, tagged in found.items() if tagged}
    assert list(found) == ["01_model.ipynb"], f"student-edit / depends-on-vehicle in {sorted(found)}"
    tagged = found["01_model.ipynb"]
    edits = [i for i, tags in tagged if "student-edit" in tags]
    assert len(edits) == 1, f"{len(edits)} cells tagged 'student-edit'"
    vehicle = [i for i, tags in tagged if "depends-on-vehicle" in tags]
    assert len(vehicle) >= 2 and min(vehicle) >= edits[0]


@pytest.mark.parametrize("name", ["01_model", "02_step_verification", "03_random_track"])
def test_the_chapters_whose_exercises_read_a_printed_result_tag_it(name):
    basis = [cell for cell in _cells(ROOT / "notebooks" / f"{name}.ipynb") if "exercise-basis" in _tags(cell)]
    assert basis and all(any(o.output_type == "stream" for o in cell.outputs) for cell in basis), (
        f"{name}: no cell tagged 'exercise-basis' that prints")
