"""The ride–deflection trade-off of a design sweep: its Pareto front and explicit rules for the "best" gain.

The paper calls c_sky = 30 kN·s/m "the best outcome" (§3, Figure 11) without saying best by what rule. Here the
rules are functions with stated parameters, applied to a :class:`railsusp_nb.SweepResult` (SI units throughout):

* :func:`pareto_front` — the design points that no other point beats on both of two objectives;
* :func:`best_gain` — the least random-track r.m.s. body acceleration subject to stated limits on the random-track
  r.m.s. deflection, the gradient peak deflection, their combination into a worst excursion, and the force;
* :func:`least_cost` — the least weighted sum of the three figures, each relative to the passive vehicle;
* :func:`join_cutoffs` — sweeps over the same gains joined column by column (e.g. the ideal law beside filters).

Pure numerics: no plotting, no display units except in the convenience properties of :class:`DesignPoint`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..threads import single_threaded
from ..units import GradientDisplay, RmsDisplay
from .maps import SweepResult

__all__ = ["DesignPoint", "pareto_front", "design_point", "best_gain", "least_cost", "join_cutoffs"]


@dataclass(frozen=True)
class DesignPoint(RmsDisplay, GradientDisplay):
    """One row of a :class:`railsusp_nb.SweepResult`, SI units.

    ``index``: the row in the sweep's flat (c-major) arrays; ``c_sky`` [N·s/m]; ``fc`` [Hz], NaN for the ideal
    law; random-track r.m.s. ``acc`` [m/s²], ``defl`` [m] and ``force`` [N]; on the gradient transition the peak
    ``gradient_peak`` [m] of |z_v − z_b| and the settled ``gradient_settled`` [m]. ``criterion`` states, in words,
    the rule that chose the point (empty for a point picked by index)."""

    index: int
    c_sky: float
    fc: float
    acc: float
    defl: float
    force: float
    gradient_peak: float
    gradient_settled: float
    criterion: str = ""

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        object.__setattr__(self, "index", _checks.integer("index", self.index))
        object.__setattr__(self, "c_sky", _checks.non_negative("c_sky", self.c_sky, "N*s/m"))
        if not (isinstance(self.fc, float) and math.isnan(self.fc)):
            object.__setattr__(self, "fc", _checks.positive("fc", self.fc, "Hz (or NaN: the ideal law)"))
        for name, unit in (("acc", "m/s^2"), ("defl", "m"), ("force", "N"), ("gradient_peak", "m")):
            object.__setattr__(self, name, _checks.non_negative(name, getattr(self, name), unit))
        object.__setattr__(self, "gradient_settled", _checks.real("gradient_settled", self.gradient_settled,
                                                                  "a finite deflection [m]"))
        if not isinstance(self.criterion, str):
            raise TypeError(f"criterion = {self.criterion!r:.60} is not a str; valid: the rule in words, or ''")

    @property
    def ideal(self) -> bool:
        """True for the ideal law (no high-pass filter, ``fc`` NaN)."""
        return math.isnan(self.fc)

    @property
    def c_sky_kNs(self) -> float:
        """``c_sky`` in kN·s/m."""
        return 1e-3 * self.c_sky

    def travel(self, sigmas: float = 3.0) -> float:
        """The worst excursion [m] the point is designed for: ``gradient_peak + sigmas · defl`` (the gradient
        transition met on random track, at ``sigmas`` standard deviations of the random deflection)."""
        return self.gradient_peak + _checks.non_negative("sigmas", sigmas) * self.defl


# --- checks ----------------------------------------------------------------------------------------------------

def _limit(name: str, value: object, unit: str) -> float | None:
    """A constraint bound: None (no limit) or a finite number > 0 [unit]."""
    return None if value is None else _checks.positive(name, value, f"{unit} (or None: no limit)")


def _sweep(result: object) -> SweepResult:
    __tracebackhide__ = True
    return _checks.instance("result", result, SweepResult, "a SweepResult, made with railsusp_nb.sweep(...)")


def _objective(name: str, values: object) -> np.ndarray:
    __tracebackhide__ = True
    return _checks.array(name, values, empty=True, nan=True, unit="(or NaN for a row to ignore)")


# --- Pareto front ----------------------------------------------------------------------------------------------

def _significant(x: np.ndarray, digits: int = 12) -> np.ndarray:
    """``x`` rounded to ``digits`` significant digits (NaN stays NaN, 0 stays 0)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = 10.0 ** (digits - 1 - np.floor(np.log10(np.abs(x))))
        return np.where(np.isfinite(scale), np.round(x * scale) / scale, x)

@single_threaded
def pareto_front(acc: np.ndarray, defl: np.ndarray) -> np.ndarray:
    """Indices of the non-dominated points of two objectives to minimise, sorted by ``defl`` (ascending).

    Point *j* dominates point *i* if ``acc[j] <= acc[i]`` and ``defl[j] <= defl[i]`` with at least one strict.
    Works for any two objectives in any consistent units (e.g. r.m.s. acceleration [m/s²] against r.m.s. or gradient
    peak deflection [m]). Rows with NaN in either array (unstable design points of a sweep) are ignored. The
    objectives are compared to 12 significant digits, so that values that differ only by round-off (the passive
    vehicle at every cut-off of a sweep, say) are equal and the front does not depend on it; of equal points only
    the one with the lowest index is returned, and every point not returned is dominated by, or equal to, a
    returned one.

    Raises ``ValueError`` for arrays that are not 1-D, differ in length, or hold ±inf."""
    __tracebackhide__ = True
    acc, defl = _objective("acc", acc), _objective("defl", defl)
    if acc.shape != defl.shape:
        raise ValueError(f"acc and defl must have the same length; got {acc.size} and {defl.size}")
    valid = np.flatnonzero(~(np.isnan(acc) | np.isnan(defl)))
    acc, defl = _significant(acc), _significant(defl)
    # by defl, then acc, then index (lexsort is stable): a point is on the front iff its acc is below every acc
    # met so far
    order = valid[np.lexsort((acc[valid], defl[valid]))]
    front, best = [], math.inf
    for i in order:
        if acc[i] < best:
            front.append(i)
            best = acc[i]
    return np.array(front, dtype=int)


# --- design points and criteria ------------------------------------------------------------------------------

@single_threaded
def design_point(result: SweepResult, index: int, criterion: str = "") -> DesignPoint:
    """Row ``index`` of the flat (c-major) arrays of ``result`` as a :class:`DesignPoint`.

    Raises ``ValueError`` for an index out of range or an unstable row (it has no values)."""
    __tracebackhide__ = True
    result = _sweep(result)
    n = result.c_sky.size
    i = _checks.integer("index", index)
    if not i < n:
        raise ValueError(f"index = {index!r} is out of range; valid range: integers 0 to {n - 1}")
    if not result.stable[i]:
        raise ValueError(f"index = {i} (c_sky = {result.c_sky[i]:.6g} N*s/m, fc = {result.fc[i]:.6g} Hz) is an "
                         "unstable design point; it has no stationary values")
    return DesignPoint(index=i, c_sky=float(result.c_sky[i]), fc=float(result.fc[i]), acc=float(result.acc[i]),
                       defl=float(result.defl[i]), force=float(result.force[i]),
                       gradient_peak=float(result.gradient_peak[i]),
                       gradient_settled=float(result.gradient_settled[i]), criterion=criterion)


@single_threaded
def best_gain(result: SweepResult, *, max_defl: float | None = None, max_gradient_peak: float | None = None,
              max_travel: float | None = None, sigmas: float = 3.0, max_force: float | None = None
              ) -> DesignPoint:
    """The design point of ``result`` with the **least random-track r.m.s. body acceleration** among the stable
    points that meet every limit given (``None``: no limit on that figure):

    * ``max_defl`` [m] — random-track r.m.s. secondary deflection ``defl <= max_defl``;
    * ``max_gradient_peak`` [m] — peak |z_v − z_b| on the gradient transition ``gradient_peak <= max_gradient_peak``;
    * ``max_travel`` [m] — worst excursion ``gradient_peak + sigmas · defl <= max_travel``: the gradient transition
      met on random track, the random part taken at ``sigmas`` (default 3) standard deviations. With ``max_travel``
      set to the passive vehicle's own worst excursion this reads "the active suspension needs no more travel than
      the passive one it replaces";
    * ``max_force`` [N] — random-track r.m.s. actuator force ``force <= max_force``.

    The search is exhaustive over the rows of the sweep, so the answer is resolved only to the sweep's grid; of
    equal accelerations the first row (smallest c_sky, then first fc) wins. Acceleration alone keeps falling with
    c_sky over the range of interest, so without a limit the answer is simply the largest stable gain swept.

    Raises ``ValueError`` for a bad limit (name, value, valid range) or if no stable point meets the limits
    (naming the least value of each limited figure the sweep reaches)."""
    result = _sweep(result)
    limits = {"max_defl": _limit("max_defl", max_defl, "m"),
              "max_gradient_peak": _limit("max_gradient_peak", max_gradient_peak, "m"),
              "max_travel": _limit("max_travel", max_travel, "m"),
              "max_force": _limit("max_force", max_force, "N")}
    sigmas = _checks.non_negative("sigmas", sigmas)
    figures = {"max_defl": result.defl, "max_gradient_peak": result.gradient_peak,
               "max_travel": result.gradient_peak + sigmas * result.defl, "max_force": result.force}
    units = {"max_defl": "m", "max_gradient_peak": "m", "max_travel": "m", "max_force": "N"}
    feasible = np.asarray(result.stable, dtype=bool).copy()
    with np.errstate(invalid="ignore"):          # NaN rows (unstable) compare False and are excluded anyway
        for name, bound in limits.items():
            if bound is not None:
                feasible &= figures[name] <= bound
    given = {name: bound for name, bound in limits.items() if bound is not None}
    if not feasible.any():
        reach = ", ".join(f"{name} = {bound:.6g} {units[name]} (least in the sweep: "
                          f"{np.nanmin(figures[name]):.6g} {units[name]})" for name, bound in given.items())
        raise ValueError(f"no stable design point of the sweep meets {reach or 'stability'}; relax a limit or "
                         "widen the sweep")
    candidates = np.flatnonzero(feasible)
    index = int(candidates[np.argmin(result.acc[candidates])])   # argmin: first of equal minima
    words = {"max_defl": "r.m.s. deflection", "max_gradient_peak": "gradient peak deflection",
             "max_travel": f"gradient peak + {sigmas:g} x r.m.s. deflection", "max_force": "r.m.s. force"}
    stated = "; ".join(f"{words[name]} <= {bound:.6g} {units[name]}" for name, bound in given.items())
    return design_point(result, index, "least r.m.s. acceleration" + (f" subject to {stated}" if stated else ""))


@single_threaded
def least_cost(result: SweepResult, *, w_acc: float = 1.0, w_defl: float = 1.0, w_gradient: float = 1.0,
               reference: DesignPoint | None = None) -> DesignPoint:
    """The stable design point of ``result`` that minimises the weighted cost

        J = w_acc · acc / acc₀ + w_defl · defl / defl₀ + w_gradient · gradient_peak / gradient_peak₀,

    each figure relative to the passive vehicle (subscript 0): ``reference`` if given (e.g. the c_sky = 0 point of
    another sweep), else the row of ``result`` with c_sky = 0 (its figures are the same for every cut-off). The
    passive point itself has J = w_acc + w_defl + w_gradient. The weights are dimensionless, finite and >= 0, not
    all zero; the answer is resolved only to the sweep's grid (first row of equal costs wins).

    Raises ``ValueError`` for a bad weight, a reference that is not a passive DesignPoint, or, without a
    reference, a sweep without a c_sky = 0 row."""
    result = _sweep(result)
    weights = {"w_acc": _checks.non_negative("w_acc", w_acc), "w_defl": _checks.non_negative("w_defl", w_defl),
               "w_gradient": _checks.non_negative("w_gradient", w_gradient)}
    if not any(weights.values()):
        raise ValueError("w_acc, w_defl and w_gradient are all 0; valid range: >= 0 and not all zero")
    if reference is None:
        passive = np.flatnonzero(result.c_sky == 0.0)
        if passive.size == 0:
            raise ValueError(f"the sweep has no c_sky = 0 row (least c_sky swept: {np.min(result.c_sky):.6g} "
                             "N*s/m) and no reference is given; valid: a sweep whose c_sky includes 0, or "
                             "reference=design_point(passive_sweep, 0)")
        reference = design_point(result, int(passive[0]))
    elif not isinstance(reference, DesignPoint) or reference.c_sky != 0.0:
        raise ValueError(f"reference = {reference!r:.80} is not the passive DesignPoint; valid: a DesignPoint with "
                         "c_sky = 0")
    r = reference
    cost = (weights["w_acc"] * result.acc / r.acc + weights["w_defl"] * result.defl / r.defl
            + weights["w_gradient"] * result.gradient_peak / r.gradient_peak)
    cost = np.where(result.stable, cost, np.inf)
    index = int(np.argmin(cost))
    stated = (f"least J = {weights['w_acc']:g} acc/acc0 + {weights['w_defl']:g} defl/defl0 + "
              f"{weights['w_gradient']:g} gradient_peak/gradient_peak0 (0: passive)")
    return design_point(result, index, stated)


# --- joining sweeps ----------------------------------------------------------------------------------------------

_FIELDS = ("c_sky", "fc", "acc", "defl", "force", "gradient_peak", "gradient_settled", "stable")


def join_cutoffs(*results: SweepResult) -> SweepResult:
    """One :class:`railsusp_nb.SweepResult` whose cut-off columns are those of ``results`` side by side, in order
    (e.g. ``join_cutoffs(sweep(..., fc=None), sweep(..., fc=[0.02, 0.1]))``: the ideal law as the first column).

    Every result must sweep the same c_sky values [N·s/m] and the same damping ratio ``zeta``; the joined rows are
    c-major like those of :func:`railsusp_nb.sweep`. Raises ``ValueError`` otherwise."""
    if not results:
        raise ValueError("results is empty; valid: one or more SweepResult, e.g. join_cutoffs(sweep(..., fc=None), "
                         "sweep(..., fc=[0.1]))")
    results = tuple(_checks.instance(f"results[{k}]", r, SweepResult, "a SweepResult, made with railsusp_nb.sweep")
                    for k, r in enumerate(results))
    gains = results[0].grid("c_sky")[:, 0]
    for k, r in enumerate(results[1:], start=1):
        other = r.grid("c_sky")[:, 0]
        if other.shape != gains.shape or not np.array_equal(other, gains):
            raise ValueError(f"results[{k}] sweeps other c_sky values than results[0] ({other.size} vs {gains.size} "
                             "gains); valid: the same c_sky array for every result")
        if r.zeta != results[0].zeta:
            raise ValueError(f"results[{k}].zeta = {r.zeta!r} differs from results[0].zeta = {results[0].zeta!r}; "
                             "valid: one damping ratio for every result")
    columns = {name: np.concatenate([r.grid(name) for r in results], axis=1) for name in _FIELDS}
    shape = columns["c_sky"].shape
    return SweepResult(zeta=results[0].zeta, shape=(int(shape[0]), int(shape[1])),
                       **{name: values.reshape(-1) for name, values in columns.items()})
