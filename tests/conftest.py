"""Shared test set-up: single-threaded BLAS for this process and every kernel it starts, and a non-interactive
matplotlib backend in this process (nbval kernels keep their own)."""

import os

# Before numpy loads. The workbook's matrices are at most a few dozen states: BLAS threads there cost more in
# hand-offs than they give (the side-view gain map of notebook 08 runs 2.7 times slower with two threads), and
# with two test workers on two cores they only contend. Kernels started by nbval and the browser test inherit it.
for _variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import matplotlib  # noqa: E402

matplotlib.use("Agg")


def pytest_collection_modifyitems(items):
    """The browser modules first (about a minute each, the longest scopes by far), so that two workers finish
    together: workers take scopes in collection order, and a long one taken last leaves the other worker idle."""
    items.sort(key=lambda item: item.get_closest_marker("browser") is None)
