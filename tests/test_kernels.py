"""The same text under another BLAS kernel: another CPU runs another OpenBLAS kernel (another rounding of every
product), and the stored outputs of the chapters must not care. tests/kernel_texts.py prints the results most
exposed to round-off at the chapters' precision; here it runs in two subprocesses, under this machine's kernel and
under another one OpenBLAS can run here (OPENBLAS_CORETYPE), and the two texts must be identical."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

SCRIPT = Path(__file__).with_name("kernel_texts.py")
#: OpenBLAS core types that run on most CPUs of their architecture (x86-64: SSE3 only, then AVX; Arm)
CANDIDATES = ("Prescott", "Sandybridge", "Haswell", "ARMV8", "NEOVERSEN1")
_PROBE = ("import numpy as np, scipy.linalg; from threadpoolctl import threadpool_info; "
          "np.linalg.eig(np.arange(2500.0).reshape(50, 50) % 7); scipy.linalg.schur(np.eye(3)); "
          "print(sorted({i['architecture'] for i in threadpool_info() if i['internal_api'] == 'openblas'}))")


def _environment(core: str | None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_CORETYPE"}
    if core is not None:
        env["OPENBLAS_CORETYPE"] = core
    return env


def _architectures(core: str | None) -> str | None:
    """What NumPy's and SciPy's OpenBLAS report running under ``core`` (None: this machine's choice), or None if
    that kernel does not run here (an instruction the CPU lacks kills the process)."""
    run = subprocess.run([sys.executable, "-c", _PROBE], env=_environment(core), capture_output=True, text=True,
                         timeout=120)
    return run.stdout.strip() if run.returncode == 0 else None


def _texts(core: str | None) -> str:
    run = subprocess.run([sys.executable, str(SCRIPT)], env=_environment(core), capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stderr
    return run.stdout


def test_the_round_off_sensitive_results_read_the_same_under_another_blas_kernel():
    native = _architectures(None)
    if native is None or native == "[]":
        pytest.skip("NumPy and SciPy do not run on OpenBLAS here: no other kernel to choose")
    other = next((core for core in CANDIDATES
                  if (found := _architectures(core)) is not None and found != native
                  and found == str(sorted({core}))), None)
    if other is None:
        pytest.skip(f"no other OpenBLAS kernel of {CANDIDATES} runs on this CPU (its own: {native})")
    here, there = _texts(None), _texts(other)
    assert "bogie bounce (in phase)" in here and "headline" in here
    assert here == there, f"the texts under {native} and {other} differ"
