"""Shared test set-up: a non-interactive matplotlib backend in this process (nbval kernels keep their own).

No BLAS thread variable is set: the package limits its own threads (railsusp_nb.core.threads), so the tests and the
notebooks under nbval run as a user's kernel does."""

import matplotlib

matplotlib.use("Agg")


def pytest_collection_modifyitems(items):
    """The browser modules first (about a minute each, the longest scopes by far), so that two workers finish
    together: workers take scopes in collection order, and a long one taken last leaves the other worker idle."""
    items.sort(key=lambda item: item.get_closest_marker("browser") is None)
