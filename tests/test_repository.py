"""The README's promises about set-up and CI."""

import re
import subprocess
from pathlib import Path

import pytest

from railsusp_nb import __main__ as cli

ROOT = Path(__file__).resolve().parent.parent


def _commands(text: str) -> list[str]:
    return [line.strip() for line in text.splitlines() if line.strip().startswith("python3 -m venv")]


def test_ci_runs_exactly_the_readme_test_command():
    readme = _commands((ROOT / "README.md").read_text())
    ci = _commands((ROOT / ".ci" / "run").read_text())
    assert len(ci) == 1 and ci[0] in readme and ci[0].endswith("-m railsusp_nb install-browser && .venv/bin/python -m pytest")
    assert any(c.endswith("-m railsusp_nb build") for c in readme)


def test_environment_pins_exact_versions():
    lines = [l.strip() for l in (ROOT / "environment.txt").read_text().splitlines()
             if l.strip() and not l.startswith("#")]
    assert lines[-1] == "-e ."
    names = {re.split("==", l)[0].lower() for l in lines[:-1]}
    assert all("==" in l for l in lines[:-1])
    assert {"numpy", "scipy", "sympy", "matplotlib", "ipywidgets", "jupyterlab", "nbval", "pytest", "nbclient",
            "ipykernel", "playwright"} <= names


def test_readme_lists_every_notebook():
    readme = (ROOT / "README.md").read_text()
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        assert f"`{nb.name}`" in readme, nb.name


def test_readme_layout_lists_every_module():
    """Each folder of the package has a row in the README's layout table that names every module in it."""
    readme = (ROOT / "README.md").read_text()
    rows = {line.split("|")[1].strip().strip("`"): line for line in readme.splitlines()
            if line.startswith("| `railsusp_nb/")}
    for folder in sorted({p.parent for p in (ROOT / "railsusp_nb").rglob("*.py")} - {ROOT / "railsusp_nb"}):
        key = f"{folder.relative_to(ROOT).as_posix()}/"
        assert key in rows, f"no row for {key}"
        for module in sorted(folder.glob("*.py")):
            if module.stem not in ("__init__", "__main__"):
                assert f"`{module.stem}`" in rows[key], f"{key} row does not name {module.stem}"


class _Runs:
    """Stands in for subprocess.run: records each command, answers with ``returncode``."""

    def __init__(self, returncode=0):
        self.commands, self.returncode = [], returncode

    def __call__(self, command, **kwargs):
        self.commands.append(list(command))
        return subprocess.CompletedProcess(command, self.returncode, stdout="", stderr="E: no network")


@pytest.fixture
def runs(monkeypatch):
    runs = _Runs()
    monkeypatch.setattr(cli.subprocess, "run", runs)
    return runs


def _machine(monkeypatch, chromium, root, apt=True):
    installed = {"chromium": chromium, "apt-get": apt}
    monkeypatch.setattr(cli.shutil, "which", lambda name: f"/usr/bin/{name}" if installed.get(name) else None)
    monkeypatch.setattr(cli.os, "geteuid", lambda: 0 if root else 1000, raising=False)
    return installed


def test_install_browser_does_nothing_when_chromium_is_there(monkeypatch, runs):
    _machine(monkeypatch, chromium=True, root=True)
    assert cli.main(["install-browser"]) == 0
    assert runs.commands == []


def test_install_browser_installs_chromium_as_root(monkeypatch, runs, capsys):
    installed = _machine(monkeypatch, chromium=False, root=True)

    def run(command, **kwargs):
        if command[:2] == ["apt-get", "install"]:
            installed["chromium"] = True
            assert kwargs["stdin"] == subprocess.DEVNULL and kwargs["env"]["DEBIAN_FRONTEND"] == "noninteractive"
        return runs(command, **kwargs)

    monkeypatch.setattr(cli.subprocess, "run", run)
    assert cli.main(["install-browser"]) == 0
    assert runs.commands == [["apt-get", "update", "-qq"], ["apt-get", "install", "-y", "-qq", "chromium"]]
    assert "installed chromium: /usr/bin/chromium" in capsys.readouterr().out


def test_install_browser_goes_on_when_apt_fails(monkeypatch, capsys):
    _machine(monkeypatch, chromium=False, root=True)
    runs = _Runs(returncode=100)
    monkeypatch.setattr(cli.subprocess, "run", runs)
    assert cli.main(["install-browser"]) == 0       # the browser test then fails under CI, with its own message
    assert runs.commands == [["apt-get", "update", "-qq"]]
    out = capsys.readouterr().out
    assert "apt-get update -qq exited with 100" in out and "E: no network" in out


@pytest.mark.parametrize("root, apt, why", [(False, True, "not root"), (True, False, "no apt-get")])
def test_install_browser_without_permission_prints_the_hint(monkeypatch, runs, capsys, root, apt, why):
    _machine(monkeypatch, chromium=False, root=root, apt=apt)
    assert cli.main(["install-browser"]) == 0
    assert runs.commands == []
    out = capsys.readouterr().out
    assert why in out and "sudo apt-get install chromium" in out


def test_other_commands_still_refuse_unknown_arguments(capsys):
    with pytest.raises(SystemExit):
        cli.main(["build", "--no-such-option"])
    assert "unrecognized arguments: --no-such-option" in capsys.readouterr().err


def test_readme_code_example_runs():
    """The README's example is the first thing a user copies: it must run as printed."""
    code = re.search(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S).group(1)
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)  # noqa: S102 - our own documentation
    assert namespace["active"].acc < namespace["passive"].acc
    assert namespace["table"].shape == (100, 40)
