"""The package's architecture: the layer contracts of pyproject.toml ([tool.importlinter]) hold, and a broken
contract is reported (so that the check itself can fail)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LINT = Path(sys.executable).with_name("lint-imports")


def _lint(cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(LINT), "--no-cache", "--no-logo"], cwd=cwd, capture_output=True, text=True,
                          timeout=300)


def test_layer_contracts_are_kept():
    done = _lint(ROOT)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "5 kept, 0 broken" in done.stdout, done.stdout


def _broken(tmp_path: Path, module: str, lines: str) -> str:
    """The linter's report on a copy of the package with ``lines`` appended to ``module`` (a path in the core)."""
    shutil.copytree(ROOT / "railsusp_nb", tmp_path / "railsusp_nb", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    path = tmp_path / "railsusp_nb" / "core" / module
    path.write_text(path.read_text() + lines)
    done = subprocess.run([str(LINT), "--no-cache", "--no-logo"], cwd=tmp_path, capture_output=True, text=True,
                          timeout=300, env={"PYTHONPATH": str(tmp_path), "PATH": ""})
    assert done.returncode != 0
    return done.stdout


def test_a_core_module_importing_sympy_breaks_a_contract(tmp_path):
    report = _broken(tmp_path, "systems/eigenmodes.py", "\nimport sympy  # noqa\nfrom ...present import plots  # noqa\n")
    assert "BROKEN" in report and "railsusp_nb.core.systems.eigenmodes -> sympy" in report, report


def test_a_room_importing_a_room_above_it_breaks_a_contract(tmp_path):
    report = _broken(tmp_path, "systems/eigenmodes.py", "\nfrom ..design import ride_quality  # noqa\n")
    assert "BROKEN" in report and "railsusp_nb.core.systems.eigenmodes -> railsusp_nb.core.design" in report, report
