"""The blocked recursion against the one-step recursion it replaces, on the cases its bookkeeping has to get right:
records shorter than a block and not a whole number of blocks, enough blocks for several levels of blocks of
blocks, delayed and leading taps, a feedthrough and a starting state."""

import numpy as np
import pytest

from railsusp_nb.core.systems import blocked


def _one_step(phi, gamma, C, D, signal, taps, samples, x0):
    x, y = x0.copy(), np.empty((C.shape[0], samples))
    for k in range(samples):
        u = np.array([signal[k + tap] if 0 <= k + tap < signal.size else 0.0 for tap in taps])
        y[:, k] = C @ x + D @ u
        x = phi @ x + gamma @ u
    return y


def _system(n, inputs, outputs, seed):
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.normal(size=(n, n)))
    phi = Q @ np.diag(rng.uniform(0.5, 0.999, n)) @ Q.T          # stable, with a slow mode or two
    return phi, rng.normal(size=(n, inputs)), rng.normal(size=(outputs, n)), rng.normal(size=(outputs, inputs))


# 1 and 15 samples: inside one block; 1000: 63 blocks (one level of blocks of blocks); 40_001: 2501 blocks (two)
@pytest.mark.parametrize("samples", [1, 15, 16, 1000, 40_001])
# one tap; taps sharing a window (a hold); delays, each with a window of its own, one of them sharing with another
# tap and one the same tap twice
@pytest.mark.parametrize("taps", [[0], [3, 0, 7], [0, 1, 2, 3, 4, 5], [0, -40, 5, -100, -100]])
def test_blocked_equals_the_one_step_recursion(samples, taps):
    phi, gamma, C, D = _system(5, len(taps), 3, seed=samples + len(taps))
    signal = np.random.default_rng(1).normal(size=samples)
    x0 = np.linspace(-1.0, 1.0, 5)
    want = _one_step(phi, gamma, C, D, signal, taps, samples, x0)
    got = blocked.run(phi, gamma, C, D, signal, np.array(taps), samples, x0)
    assert got.shape == (3, samples)
    # the same sums in another order: rounding of a few eps times the memory of the slowest mode (1/(1 - 0.999))
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-11 * np.abs(want).max())
