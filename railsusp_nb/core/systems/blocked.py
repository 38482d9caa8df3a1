"""The exact discrete recursion ``x[k+1] = Φ x[k] + Σ_j Γ_j u[k + t_j]``, ``y[k] = C x[k] + Σ_j D_j u[k + t_j]``
(input j reads the signal u at the fixed tap t_j), run in blocks of samples as matrix products instead of one sample
at a time.

Within a block of L samples starting at k₀ = bL, every output is a fixed linear function of the block's starting
state and of the block's inputs: ``y[k₀+i] = C Φⁱ x[k₀] + Σ_{l<i} C Φ^{i−1−l} Γ u[k₀+l] + D u[k₀+i]``. Stacking the
starting states and the input windows of all blocks as the rows of one matrix X, all outputs of all blocks are one
product X·W (W holds C Φⁱ and the first L Markov parameters C Φᵐ Γ). The starting states obey a recursion of
the same kind, one block per step (``s[b+1] = Φᴸ s[b] + drive[b]``, the drives one product of X's input windows),
solved by blocks of blocks: Horner's rule gives each outer block's drive, the outer blocks' starting states come
from one level up, and then every step within the outer blocks is one small product over all of them at once.

Nothing is diagonalised: repeated and nearly repeated poles need no special case, and every number is a short sum
of products of the powers Φⁱ (formed by repeated multiplication, as the one-step recursion would), so the rounding
is that of the one-step recursion, not of an eigenvector basis. The products are BLAS matrix products, which is
what makes this fast. The inputs are windows of one zero-padded copy of the signal, each read as a strided view:
a wheelset's delay has a window of its own (L columns of X), a hold's neighbouring taps share one (L + their span).
"""

from __future__ import annotations

import numpy as np

__all__ = ["run"]

#: samples per block L. The output product costs (states + inputs·L) multiply-adds per output and sample, the
#: recursion of the starting states a few small products per block. Of the lengths 4 to 32, 16 was as fast as or
#: faster than every other for both the quarter car and the side view (simulate of benchmarks/bench_simulate.py and
#: bench_coach.py, repeated: the machine's noise is 10–30 %); 4 was 50 % slower.
BLOCK = 16
#: blocks of blocks in the recursion of the starting states, and the count of steps left to a plain loop
_OUTER = 16
_LOOP = 48


def _powers(phi: np.ndarray, count: int) -> np.ndarray:
    """Φ⁰ … Φ^count by repeated multiplication (the rounding of the one-step recursion)."""
    P = np.empty((count + 1,) + phi.shape)
    P[0] = np.eye(phi.shape[0])
    for i in range(count):
        np.matmul(P[i], phi, out=P[i + 1])
    return P


def _lags(L: int) -> tuple[np.ndarray, np.ndarray]:
    """For output sample i of a block and input sample l of the same block: the lag i − 1 − l, and where l < i."""
    lag = np.arange(L)[None, :] - 1 - np.arange(L)[:, None]            # [l, i]
    return np.where(lag >= 0, lag, 0), lag >= 0


def _starts(Q: np.ndarray, drive: np.ndarray, s0: np.ndarray) -> np.ndarray:
    """Rows s[b] of s[0] = s0, s[b+1] = Q s[b] + drive[b], for b = 0 … len(drive) − 1 (``drive`` is blocks x states).

    Blocks of blocks: the drive of each outer block (Horner's rule over its steps), the outer blocks' starting
    states by the same function one level up, then the steps within every outer block at once — each step one
    small matrix product over all outer blocks, the rounding that of the one-step recursion."""
    count, n = drive.shape
    QT = np.ascontiguousarray(Q.T)
    if count <= _LOOP:
        s, S = s0, np.empty_like(drive)
        for b in range(count):
            S[b] = s
            s = s @ QT + drive[b]
        return S
    L = _OUTER
    outer = -(-count // L)
    padded = np.zeros((outer * L, n))
    padded[:count] = drive
    steps = padded.reshape(outer, L, n).transpose(1, 0, 2)           # [step within the outer block, block, state]
    e = steps[0].copy()
    for i in range(1, L):
        e = e @ QT + steps[i]
    S = np.empty((L, outer, n))
    S[0] = _starts(np.linalg.matrix_power(Q, L), e, s0)
    for i in range(L - 1):
        np.matmul(S[i], QT, out=S[i + 1])
        S[i + 1] += steps[i]
    return S.transpose(1, 0, 2).reshape(outer * L, n)[:count]


def _windows(taps: np.ndarray, L: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Group the taps into windows of the signal, each block reading one run of consecutive samples per window: a
    tap joins the window before it when that widens it by fewer columns than a window of its own would take (L + the
    span instead of L per tap: a hold's neighbouring samples share one window, a wheelset's delay gets its own).
    Returns each window's first tap and width (columns of X), and each tap's first column among them."""
    starts, widths, column = [], [], np.empty(taps.size, dtype=int)
    members = 0
    for j in np.argsort(taps, kind="stable"):
        if starts and taps[j] - starts[-1] < L * members:
            widths[-1] = L + taps[j] - starts[-1]
            members += 1
        else:
            starts.append(int(taps[j]))
            widths.append(L)
            members = 1
        column[j] = sum(widths[:-1]) + taps[j] - starts[-1]
    return np.array(starts), np.array(widths), column


def run(phi: np.ndarray, gamma: np.ndarray, C: np.ndarray, D: np.ndarray, signal: np.ndarray,
        taps: np.ndarray | None = None, samples: int | None = None, x0: np.ndarray | None = None) -> np.ndarray:
    """Outputs ``y`` (outputs x ``samples``, a view of a sample-major array) of ``x[k+1] = Φ x[k] + Σ_j Γ_j signal[k + taps[j]]``, ``y[k] = C x[k]
    + Σ_j D_j signal[k + taps[j]]``, ``x[0] = x0`` (zero by default): input j reads ``signal`` at the fixed offset
    ``taps[j]`` (one input, ``taps = [0]``, by default), ``signal`` being zero outside its samples; ``samples``
    defaults to its length.

    ``phi`` (n x n), ``gamma`` (n x inputs), ``C`` (outputs x n), ``D`` (outputs x inputs). A wheelset delayed by
    n_j samples is the tap −n_j; a hold reading neighbouring samples, taps on either side of 0."""
    taps = np.zeros(1, dtype=int) if taps is None else np.asarray(taps, dtype=int)
    samples = signal.size if samples is None else samples
    n, p, L = phi.shape[0], C.shape[0], BLOCK
    blocks = -(-samples // L)
    starts, widths, column = _windows(taps, L)
    # the signal with zeros around it, so that every window of every block is one strided view of it
    lead = max(0, -int(starts.min()))
    padded = np.zeros(lead + max(0, int((starts + widths).max())) + blocks * L)
    count = max(0, min(signal.size, padded.size - lead))
    padded[lead:lead + count] = signal[:count]
    X = np.empty((blocks, n + int(widths.sum())))
    first = n
    for start, width in zip(starts, widths):
        window = padded[lead + start:]
        X[:, first:first + width] = (window[:blocks * L].reshape(blocks, L) if width == L else
                                     np.lib.stride_tricks.as_strided(window, shape=(blocks, width),
                                                                     strides=(L * window.itemsize, window.itemsize),
                                                                     writeable=False))
        first += width
    P = _powers(phi, L)
    CP = C @ P[:L]                                                            # C Φⁱ: [i, output, state]
    markov = (CP @ gamma).transpose(0, 2, 1)                                  # C Φᵐ Γ_j: [lag, input, output]
    lag, below = _lags(L)
    W = np.zeros((p, X.shape[1], L))
    W[:, :n, :] = CP.transpose(1, 2, 0)                                       # on the starting state
    contribution = np.where(below[None, None], markov[lag].transpose(2, 3, 0, 1), 0.0)   # [input, output, l, i]
    contribution[:, :, np.arange(L), np.arange(L)] += D.T[:, :, None]
    drive_of = np.zeros((X.shape[1] - n, n))
    steps = (P[L - 1::-1][:L] @ gamma).transpose(2, 0, 1)                     # Φ^{L−1−l} Γ_j: [input, l, state]
    for j, c in enumerate(column):
        W[:, n + c:n + c + L, :] += contribution[j]
        drive_of[c:c + L] += steps[j]
    X[:, :n] = _starts(P[L], X[:, n:] @ drive_of, np.zeros(n) if x0 is None else np.asarray(x0, dtype=float))
    # one product for every output of every block, sample by sample in memory ([block, i, output]): a single wide
    # product runs 1.2–1.5 times faster than one narrow product per output; each output is a strided row of the view
    y = X @ np.ascontiguousarray(W.transpose(1, 2, 0)).reshape(X.shape[1], L * p)
    return y.reshape(blocks * L, p)[:samples].T
