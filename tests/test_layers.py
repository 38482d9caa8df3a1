"""The package's architecture: the layer contracts of pyproject.toml ([tool.importlinter]) hold, and a broken
contract is reported (so that the check itself can fail)."""

from __future__ import annotations

import ast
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


# --- rooms and their faces ---------------------------------------------------------------------------------------

PACKAGE = ROOT / "railsusp_nb"
ROOMS = ("systems", "vehicle", "random", "control", "comfort", "design", "bound", "nonlinear")


def _imports(path: Path) -> list[tuple[int, str, list[str]]]:
    """(line, absolute module, names) of every `from ... import` in the package module ``path``."""

    rel = path.relative_to(PACKAGE).parts
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = ["railsusp_nb", *rel[:-1]][:len(rel) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            found.append((node.lineno, module, [a.name for a in node.names]))
    return found


def _is_module(dotted: str) -> bool:
    path = ROOT.joinpath(*dotted.split("."))
    return path.with_suffix(".py").exists() or path.is_dir()


def test_no_module_imports_a_private_name_from_another():
    """Each module keeps its own helpers: a name starting with _ never crosses a module border (a private module
    of the same room, such as the generated model, may be imported as a module)."""
    crossing = [f"{path.relative_to(ROOT)}:{line} {module}.{name}" for path in sorted(PACKAGE.rglob("*.py"))
                for line, module, names in _imports(path) for name in names
                if name.startswith("_") and not name.startswith("__") and not _is_module(f"{module}.{name}")]
    assert not crossing, crossing


def test_no_import_reaches_past_a_rooms_face():
    """Outside a room of the core, its modules are reached through its face (its __init__) only."""
    past = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE).parts
        here = rel[1] if rel[0] == "core" and len(rel) > 2 else None
        for line, module, _ in _imports(path):
            parts = module.split(".")
            if len(parts) > 3 and parts[:2] == ["railsusp_nb", "core"] and parts[2] in ROOMS and parts[2] != here:
                past.append(f"{path.relative_to(ROOT)}:{line} {module}")
    assert not past, past


def test_the_stable_schur_kernel_has_one_home():
    """The real Schur form, the Lyapunov and Sylvester solves behind every variance, Gramian and Riccati check are
    called straight from LAPACK in one module: a second copy could drift in its balancing or stability margin."""
    kernels = ("dgees", "dtrsyl", "dgebal")
    homes = sorted({str(path.relative_to(PACKAGE)) for path in PACKAGE.rglob("*.py")
                    for node in ast.walk(ast.parse(path.read_text()))
                    if isinstance(node, ast.Attribute) and node.attr in kernels})
    assert homes == ["core/systems/lyapunov.py"], homes


def test_notebooks_import_the_package_through_its_faces():
    """A chapter imports the package's public names: no private module, no module behind a room's face."""
    import json
    import re

    deep = []
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        for cell in json.loads(nb.read_text())["cells"]:
            if cell["cell_type"] == "code":
                for module in re.findall(r"(?:from|import) (railsusp_nb[\w.]*)", "".join(cell["source"])):
                    parts = module.split(".")
                    if any(p.startswith("_") for p in parts) or (len(parts) > 3 and parts[1] == "core"):
                        deep.append(f"{nb.name}: {module}")
    assert not deep, deep
