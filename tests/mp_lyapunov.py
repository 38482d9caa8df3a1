"""A Lyapunov equation in extended precision (mpmath), solved as its Kronecker system: a reference that shares no
code with the package's Schur kernel, for the tests that check it."""

import mpmath


def lyapunov(F: mpmath.matrix, M: mpmath.matrix) -> mpmath.matrix:
    """P with Fᵀ P + P F + M = 0, at mpmath's working precision (for F S + S Fᵀ + M = 0 pass ``F.T``)."""
    n = F.rows
    big = mpmath.zeros(n * n, n * n)
    for i in range(n):
        for j in range(n):
            for k in range(n):
                big[i * n + j, k * n + j] += F[k, i]
                big[i * n + j, i * n + k] += F[k, j]
    x = mpmath.lu_solve(big, mpmath.matrix([-M[i, j] for i in range(n) for j in range(n)]))
    return mpmath.matrix([[x[i * n + j] for j in range(n)] for i in range(n)])
