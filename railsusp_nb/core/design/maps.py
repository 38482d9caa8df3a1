"""Design sweeps of the skyhook gain and filter cut-off: ride quality and gradient deflection per design point.

:func:`sweep` is vectorised over the design points. Each point's loop is the affine form of
:func:`railsusp_nb.core.design.ride.skyhook_design`, A(c) = A₀ + c·dA in track-relative coordinates, and is solved
exactly, in batches, in the eigenvector basis of A (``A = V Λ V⁻¹``, one batched LAPACK call for all points):

* random track: with h = V⁻¹g and r = cV, the Lyapunov solution is diagonal in that basis and
  σ² = −W Σᵢⱼ (rᵢhᵢ)(r̄ⱼh̄ⱼ)/(λᵢ + λ̄ⱼ) — an n × n sum per point, no n² × n² Kronecker system;
* gradient transition (:func:`railsusp_nb.gradient_velocity`, the track's speed): the exact zero-order-hold
  recursion qᵢ[k+1] = μᵢ qᵢ[k] + γᵢ ż_t[k] of each mode (μ = e^{λ dt}, γ = (μ − 1)/λ · h), all points at once, for
  the peak secondary deflection, and −c A⁻¹ g γV for the settled deflection on the climb.

An eigenvector basis is only as good as its condition number: points whose V has cond > 1e6 (nearly repeated
poles, e.g. a critically damped filter) — where the basis would cost more than 1e-10 of accuracy — are solved one
by one on the real Schur form instead, as :func:`railsusp_nb.ride_quality` does.
:func:`sweep_points` computes the same table point by point through the general path (any weighting).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TypeVar

import numpy as np

from .. import _checks
from ..comfort import weighting_name as _weighting_name
from ..control import Skyhook, close_loop
from ..random import track_relative
from ..systems import NotStableError, checked_variances, lyapunov_variances, schur, stable as is_stable, uniform_step
from ..threads import single_threaded
from ..units import GradientDisplay, RmsDisplay
from ..systems import time_step_limit
from ..vehicle import GradientTransition, RandomTrack, VehicleParams, checked_transition, quarter_car
from .ride import RIDE_OUTPUTS, gradient_peak, ride_quality, skyhook_design

__all__ = ["SweepResult", "sweep", "sweep_points", "stable_points"]

# cond(V) above which a point leaves the eigenvector basis for the Schur form (rounding grows like cond · eps)
_COND_LIMIT = 1e6
# samples per stride of the gradient peak's coarse search
_STRIDE = 32
#: The most design points one sweep solves at once (each holds a few n x n complex matrices: 10⁵ points of the
#: 8-state loop take about 0.5 GB together; a larger map is several sweeps joined with join_cutoffs).
MAX_POINTS = 100_000

T = TypeVar("T")


@dataclass(frozen=True)
class SweepResult(RmsDisplay, GradientDisplay):
    """One row per design point (c_sky varies slowest), SI units. ``fc`` is NaN for the ideal law.

    ``acc``, ``defl``, ``force``: random-track r.m.s. [m/s², m, N]; ``gradient_peak``: largest |z_v − z_b| [m]
    on the gradient transition; ``gradient_settled``: z_v − z_b [m] on the climb once the transition is over.
    ``stable`` is False where the closed loop is not asymptotically stable (a high gain with a high cut-off can
    destabilise the practical law); those rows hold NaN, not numbers."""

    c_sky: np.ndarray
    fc: np.ndarray
    zeta: float
    acc: np.ndarray
    defl: np.ndarray
    force: np.ndarray
    gradient_peak: np.ndarray
    gradient_settled: np.ndarray
    stable: np.ndarray
    shape: tuple[int, int]

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        shape = _checks.sequence("shape", self.shape, "(number of gains, number of cut-offs)")
        if len(shape) != 2:
            raise ValueError(f"shape = {self.shape!r} is not (number of gains, number of cut-offs)")
        rows, columns = (_checks.integer(f"shape[{k}]", n, minimum=1) for k, n in enumerate(shape))
        object.__setattr__(self, "shape", (rows, columns))
        object.__setattr__(self, "zeta", _checks.within("zeta", self.zeta, 0.05, 10.0))
        stable = np.asarray(self.stable)
        if stable.dtype != bool or stable.shape != (rows * columns,):
            raise ValueError(f"stable must be {rows * columns} booleans, one per design point of shape {self.shape}")
        for name in ("c_sky", "fc", "acc", "defl", "force", "gradient_peak", "gradient_settled"):
            values = _checks.array(name, getattr(self, name), nan=True, unit="(NaN only where a row is unstable)")
            if values.shape != stable.shape:
                raise ValueError(f"{name} has {values.size} rows; valid: {stable.size}, one per design point")
            # NaN marks an unstable row (and fc of the ideal law); a stable row's figures are numbers
            if name not in ("c_sky", "fc") and np.isnan(values[stable]).any():
                raise ValueError(f"{name} holds NaN in a stable row; valid: numbers where stable is True")
            object.__setattr__(self, name, values)
        if np.isnan(self.c_sky).any() or np.any(self.c_sky < 0.0):
            raise ValueError("c_sky holds NaN or a negative gain; valid: finite gains >= 0 N*s/m")

    def grid(self, name: str) -> np.ndarray:
        """Column ``name`` as a (len(c_sky), len(fc)) array, for maps and contours."""
        __tracebackhide__ = True
        names = ("c_sky", "fc", "acc", "defl", "force", "gradient_peak", "gradient_settled", "stable", "acc_pct_g",
                 "defl_mm", "force_kN", "gradient_peak_mm", "gradient_settled_mm")
        if name not in names:
            raise ValueError(f"name = {name!r} is not a column of the sweep; valid: {names}")
        return np.asarray(getattr(self, name)).reshape(self.shape)


def _design_args(params: object, track: object, c_sky: object, fc: object, zeta: object,
                 actuator_hz: object) -> tuple[np.ndarray, list[float | None]]:
    __tracebackhide__ = True
    _checks.instance("params", params, VehicleParams, "a VehicleParams, e.g. railsusp_nb.MK3")
    _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
    gains = _checks.array("c_sky", c_sky, minimum=0.0, unit="N*s/m")
    cutoffs = [None] if fc is None else [float(f) for f in _checks.array("fc", fc, minimum=0.0, strict=True,
                                                                           unit="Hz (or None: the ideal law)")]
    # the extremes validate every design point: zeta, actuator_hz and the ranges of c_sky and fc
    for c in (gains.min(), gains.max()):
        for f in {min(cutoffs), max(cutoffs)} if fc is not None else (None,):
            Skyhook(float(c), f, zeta, actuator_hz)
    return gains, cutoffs


@single_threaded
def sweep(params: VehicleParams, track: RandomTrack, c_sky: object, fc: object = None, zeta: float = 0.7,
          actuator_hz: float | None = None, transition: GradientTransition = GradientTransition()) -> SweepResult:
    """Ride quality and gradient deflection of ``Skyhook(c, f, zeta, actuator_hz)`` for every ``c`` in ``c_sky``
    [N·s/m] and every ``f`` in ``fc`` [Hz] (``fc=None``: the ideal law), on ``track`` and on the gradient
    ``transition`` at ``track.speed`` (:class:`railsusp_nb.GradientTransition`: 1 % at 0.2 m/s², 30 s). The
    actuator lag sits after the gain, so the loop stays affine in c_sky. (Comfort-weighted sweeps:
    :func:`sweep_points`.)

    Raises ``TypeError``/``ValueError`` for bad arguments. Design points whose closed loop is not asymptotically
    stable are reported with ``stable`` False and NaN values (a map shows the stability boundary instead of
    failing); the test of stability is the package's one (:data:`railsusp_nb.core.systems.lyapunov.STABILITY_MARGIN`),
    so a point is stable here exactly when :func:`railsusp_nb.close_loop` accepts it.

    >>> import numpy as np, railsusp_nb as rs
    >>> result = rs.sweep(rs.MK3, rs.RandomTrack(2.5e-7, 31.0), c_sky=[0.0, 30e3], fc=[0.1])
    >>> result.acc_pct_g.round(3).tolist()
    [1.201, 0.878]
    """
    __tracebackhide__ = True
    gains, cutoffs = _design_args(params, track, c_sky, fc, zeta, actuator_hz)
    if gains.size * len(cutoffs) > MAX_POINTS:
        raise ValueError(f"c_sky ({gains.size} gains) x fc ({len(cutoffs)} cut-offs) makes "
                         f"{gains.size * len(cutoffs)} design points; valid: at most {MAX_POINTS} per sweep (split the "
                         "cut-offs over several sweeps and railsusp_nb.join_cutoffs them)")
    checked_transition(transition).checked_horizon(track.speed)
    designs = [skyhook_design(params, f, zeta, actuator_hz) for f in cutoffs]
    # every design point, c-major: (c_0, f_0), (c_0, f_1), ...
    c = np.repeat(gains, len(cutoffs))

    def affine(zero: str, slope: str) -> np.ndarray:
        base = np.stack([getattr(d, zero) for d in designs])        # one per cut-off
        step = np.stack([getattr(d, slope) for d in designs])
        shape = (gains.size, len(cutoffs)) + base.shape[1:]
        grid = base[None] + gains.reshape(-1, 1, *([1] * (base.ndim - 1))) * step[None]
        return grid.reshape(-1, *base.shape[1:]) if grid.shape == shape else grid

    A, g, C = affine("A0", "dA"), affine("g0", "dg"), affine("C0", "dC")

    values, V = np.linalg.eig(A)
    stable = is_stable(values.real, np.abs(A).max(axis=(1, 2)))
    rms = np.full((A.shape[0], len(RIDE_OUTPUTS)), np.nan)
    settled, peak = np.full(A.shape[0], np.nan), np.full(A.shape[0], np.nan)
    if stable.any():
        s = np.flatnonzero(stable)
        variances, Vinv = _eigen_variances(values[s], V[s], g[s], C[s], track.intensity)
        rms[s] = np.sqrt(variances)
        climb = transition.climb(track.speed)
        settled[s] = -np.einsum("bi,bi->b", C[s, 1], np.linalg.solve(A[s], g[s][..., None])[..., 0]) * climb
        # the grid gradient_peak uses for the fastest point of the batch
        t = transition.grid(time_step_limit(float(np.abs(values[s]).max())))
        zd_t = transition.velocity(t, track.speed)
        peak[s] = _gradient_peaks(values[s], V[s], Vinv, g[s], C[s, 1], zd_t, uniform_step(t))
    fc_column = np.array([np.nan if f is None else f for f in cutoffs])
    return SweepResult(
        c_sky=c, fc=np.tile(fc_column, gains.size), zeta=float(zeta),
        acc=rms[:, 0], defl=rms[:, 1], force=rms[:, 2], gradient_peak=peak, gradient_settled=settled,
        stable=stable, shape=(gains.size, len(cutoffs)))


def _eigen_variances(values: np.ndarray, V: np.ndarray, g: np.ndarray, C: np.ndarray, intensity: float
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Variances of the rows of ``C`` per point (module docstring), and V⁻¹; points with an ill-conditioned V are
    solved on their Schur form."""
    Vinv = np.linalg.inv(V)
    h = np.einsum("bij,bj->bi", Vinv, g)
    u = np.einsum("bri,bi->bri", C @ V, h)
    K = 1.0 / (values[:, :, None] + values[:, None, :].conj())
    variances = -intensity * np.einsum("bri,bij,brj->br", u, K, u.conj()).real
    if np.any(variances <= 0.0):
        size = intensity * np.einsum("bri,bij,brj->br", np.abs(u), np.abs(K), np.abs(u))
        variances = checked_variances(variances, size)
    cond = np.linalg.norm(V, axis=(1, 2)) * np.linalg.norm(Vinv, axis=(1, 2))
    for b in np.flatnonzero(cond > _COND_LIMIT):
        A = (V[b] * values[b]) @ Vinv[b]
        T, Z, *_ = schur(np.ascontiguousarray(A.real))
        variances[b] = lyapunov_variances(T, Z, g[b], C[b], intensity)
    return variances, Vinv


def _gradient_peaks(values: np.ndarray, V: np.ndarray, Vinv: np.ndarray, g: np.ndarray, c: np.ndarray,
                    zd: np.ndarray, dt: float) -> np.ndarray:
    """Largest |c x[k]|, k = 1 … N−1, of ``x' = A x + g ż_t`` (from rest, ż_t held over each step ``dt``) per point:
    the exact zero-order-hold recursion in the eigenvector basis, qᵢ[k+1] = μᵢ qᵢ[k] + γᵢ ż_t[k], every point and
    mode at once.

    Once the input has reached its constant climb value v (index K), the recursion has a closed form,
    q[K+m] = q_ss + μᵐ (q[K] − q_ss) with q_ss = −h v/λ, so c x[K+m] = y_ss + Re Σᵢ dᵢ μᵢᵐ. Its largest magnitude over
    the grid is found exactly without visiting every sample: on a coarse grid every ``_STRIDE`` samples, and
    inside a stride only where the bound |y[m]| + Σᵢ |dᵢ μᵢᵐ| maxₗ |μᵢˡ − 1| could beat the largest value found."""
    mu = np.exp(values * dt)
    h = np.einsum("bij,bj->bi", Vinv, g)
    gamma = np.expm1(values * dt) / values * h        # expm1: μ − 1 without cancellation for slow modes
    r = np.einsum("bi,bij->bj", c, V)
    constant = np.flatnonzero(zd != zd[-1])
    K = 0 if constant.size == 0 else int(constant[-1]) + 1     # zd[k] == zd[-1] for every k >= K
    # p = r ∘ q, the modes' shares of the output: c x = Re Σᵢ pᵢ, and p obeys the same recursion with r ∘ γ
    p = np.zeros_like(mu)
    drive = r * gamma
    step = np.empty_like(p)
    peak = np.zeros(values.shape[0])
    for z in zd[:K]:                                   # the ramp: q[1] … q[K]
        p *= mu
        np.multiply(drive, z, out=step)
        p += step
        np.maximum(peak, np.abs(p.real.sum(axis=1)), out=peak)
    M = zd.size - K                                    # samples q[K] … q[N−1] left
    if M <= 1:
        return peak
    p_ss = -zd[-1] * r * h / values
    y_ss = p_ss.real.sum(axis=1)
    d = p - p_ss
    stride = min(_STRIDE, M)
    power_step = np.exp(values * (dt * stride))
    within = np.exp(values[:, :, None] * (dt * np.arange(stride)))          # μ^l, l < stride
    spread = np.abs(within - 1.0).max(axis=2)                               # max_l |μ^l − 1|
    starts = np.arange(0, M, stride)
    coarse = np.empty((values.shape[0], starts.size))
    bound = np.empty_like(coarse)
    term = d.copy()                                   # d μ^m at the coarse point m
    size = np.abs(d) * spread                         # |d μ^m| max_l |μ^l − 1|, decaying with |μ|^m
    decay = np.abs(power_step)
    for i in range(starts.size):
        coarse[:, i] = np.abs(y_ss + term.real.sum(axis=1))
        bound[:, i] = size.sum(axis=1)
        term *= power_step
        size *= decay
    np.maximum(peak, coarse.max(axis=1), out=peak)
    b_idx, s_idx = np.nonzero(coarse + bound > peak[:, None])
    for chunk in range(0, b_idx.size, 4096):           # refine the few strides the bound cannot exclude
        bb, ss = b_idx[chunk:chunk + 4096], s_idx[chunk:chunk + 4096]
        at = d[bb] * np.exp(values[bb] * (dt * starts[ss])[:, None])
        samples = np.abs(y_ss[bb, None] + np.einsum("ci,cil->cl", at, within[bb]).real)
        # the last stride may be shorter than the others
        samples[starts[ss][:, None] + np.arange(stride)[None, :] >= M] = 0.0
        np.maximum.at(peak, bb, samples.max(axis=1))
    return peak


@single_threaded
def sweep_points(params: VehicleParams, track: RandomTrack, c_sky: object, fc: object = None, zeta: float = 0.7,
                 actuator_hz: float | None = None, weighting: str | None = None,
                 transition: GradientTransition = GradientTransition()) -> SweepResult:
    """What :func:`sweep` computes — for ``Skyhook(c, f, zeta, actuator_hz)`` at every ``c`` in ``c_sky`` [N·s/m]
    and ``f`` in ``fc`` [Hz] (``None``: the ideal law), random-track r.m.s. and gradient figures — but **point by
    point** (:func:`railsusp_nb.ride_quality`, :func:`railsusp_nb.gradient_peak`), so that it takes a comfort
    ``weighting`` of the acceleration column (e.g. ``"Wb"``). The result is a :class:`SweepResult` (c_sky varies
    slowest; unstable points ``stable`` False with NaN figures), so :mod:`railsusp_nb.core.design.tradeoff`'s rules
    apply to it unchanged. Milliseconds per point: for tens to hundreds of points.

    ``gradient_settled`` is the exact settled deflection on the climb, −c A⁻¹ g γV in track-relative coordinates, as
    in ``sweep``. Raises ``TypeError``/``ValueError`` for bad arguments."""
    __tracebackhide__ = True
    gains, cutoffs = _design_args(params, track, c_sky, fc, zeta, actuator_hz)
    if weighting is not None:
        weighting = _weighting_name(weighting)
    checked_transition(transition).checked_horizon(track.speed)
    climb = transition.climb(track.speed)

    def figures(controller: Skyhook) -> tuple[float, ...]:
        rq = ride_quality(params, controller, track, weighting)
        rel = track_relative(close_loop(quarter_car(params), controller))
        settled = -float(rel.C[rel.outputs.index("defl")] @ np.linalg.solve(rel.A, rel.g)) * climb
        return rq.acc, rq.defl, rq.force, gradient_peak(params, controller, track, transition), settled

    controllers = [Skyhook(float(c), f, zeta, actuator_hz=actuator_hz) for c in gains for f in cutoffs]
    stable, table = stable_points(controllers, figures, 5)
    return SweepResult(c_sky=np.repeat(gains, len(cutoffs)),
                       fc=np.tile([math.nan if f is None else f for f in cutoffs], gains.size), zeta=float(zeta),
                       acc=table[:, 0], defl=table[:, 1], force=table[:, 2], gradient_peak=table[:, 3],
                       gradient_settled=table[:, 4], stable=stable, shape=(gains.size, len(cutoffs)))


def stable_points(points: Sequence[T], figures: Callable[[T], Sequence[float]], width: int
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Which of ``points`` are stable and their ``figures`` as the rows of a (len(points), ``width``) table: a point
    whose closed loop is unstable (``figures`` raises :class:`railsusp_nb.NotStableError`) gets stable False and a
    row of NaN, so that a map or a front shows the stability boundary instead of failing."""
    stable = np.ones(len(points), dtype=bool)
    table = np.full((len(points), width), math.nan)
    for i, point in enumerate(points):
        try:
            table[i] = figures(point)
        except NotStableError:
            stable[i] = False
    return stable, table
