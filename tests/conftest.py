"""Shared test set-up: a non-interactive matplotlib backend, and one BLAS thread, in the test processes; the kernels
that nbval and the browser test start get neither (they run as a user's kernel does, the package limiting its own
threads: railsusp_nb.core.threads)."""

import matplotlib
import scipy.linalg  # noqa: F401  (loads SciPy's BLAS, so that the limit below reaches it too)
from threadpoolctl import threadpool_limits

matplotlib.use("Agg")

# Two test workers share two cores, and many tests call NumPy, SciPy and python-control directly, outside the
# package's own limit: with a BLAS thread pool each they only contend. A limit of this process, not an environment
# variable, so that the kernels started from it are plain.
threadpool_limits(limits=1, user_api="blas")

# scripts run by hand (or by a test in a subprocess), not test modules: --doctest-modules would import them
collect_ignore = ["bad_input_campaign.py", "kernel_texts.py"]


def pytest_collection_modifyitems(items):
    """The browser modules first (about a minute each, the longest scopes by far), so that two workers finish
    together: workers take scopes in collection order, and a long one taken last leaves the other worker idle."""
    items.sort(key=lambda item: item.get_closest_marker("browser") is None)
