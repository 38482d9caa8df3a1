"""Hypotheses about how the paper reached numbers our derived model does not reproduce (notebook 06).

Each function encodes one **hypothesis**, built *beside* the workbook's model from the same matrices and the same
interconnection helper, and labelled as what it is; nothing here changes the model:

* **Open loop** (:func:`open_loop`, :func:`open_loop_ride_quality`): the skyhook force computed from the body
  velocity of the *passive* vehicle but never fed back, f = −c_sky ż_v,passive (or its practical, filtered
  estimate). Every quantity due to that force alone is exactly proportional to c_sky — as the paper's Table 3 rows
  are, and no closed loop is.
* **Mis-signed loop** (:class:`MisSignedSkyhook`): f = +c_sky ż_v, a negative damper; stable only below
  :func:`railsusp_nb.stability_limit`.
* **The skyhook law as printed** (:class:`PrintedSkyhook`): f = −c_sky ż_b with ż_b the *bogie* velocity.
* **The printed eq. (1)** (:func:`printed_eq1_model`): the air-spring mid-point equation as printed, which is not
  statically consistent, so the deflection under the random-walk track never becomes stationary
  (:func:`printed_eq1_drift`); its acceleration is stationary about :func:`lifted_equilibrium`
  (``stationary_rms(model, track, outputs, lift=lifted_equilibrium(model))``).
* **Speed in km/h** (:func:`speed_in_km_h`): 31 m/s entered as 111.6 into the track spectrum (notebook 03).

The variants of the skyhook law take the same arguments and defaults as :class:`railsusp_nb.Skyhook` (practical,
f_c = 0.1 Hz, ζ = 0.7; ``fc=None`` for the ideal law).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..core import _checks
from ..core.control import Controller, Skyhook, skyhook_law
from ..core.design import RideQuality
from ..core.random import stationary_rms, track_relative
from ..core.systems import LinearModel, interconnect, rename, simulate, with_outputs
from ..core.vehicle import MAX_SPEED as _MAX_SPEED, MK3, RandomTrack, VehicleParams, quarter_car, time_grid

__all__ = [
    "open_loop", "OpenLoopRide", "open_loop_ride_quality", "MisSignedSkyhook", "PrintedSkyhook",
    "printed_eq1_model", "lifted_equilibrium", "Drift", "printed_eq1_drift", "speed_in_km_h",
]


def checked_track(track: object) -> RandomTrack:
    __tracebackhide__ = True
    return _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")


def _controller(controller: object) -> LinearModel:
    __tracebackhide__ = True
    _checks.instance("controller", controller, Controller, "a controller, e.g. railsusp_nb.Skyhook(30e3)")
    return controller.realisation()


# --- hypothesis: the skyhook force computed in open loop --------------------------------------------------------

def open_loop(params: VehicleParams, controller: Controller) -> LinearModel:
    """The quarter car driven by a skyhook force computed from the **passive** vehicle and never fed back.

    Hypothesis encoded: the paper's active results come from a force demand f = −c_sky ż_v,passive (ideal law) or
    −c_sky v̂_passive (practical law: ``controller.realisation()`` applied to the passive vehicle's measurement),
    applied to the vehicle without closing the loop. Built by :func:`railsusp_nb.core.systems.interconnect`
    from three blocks, linear and exact:

    * a copy of the passive plant without its force input, states and outputs ``<name>_passive``, driven by the
      track and sharing the track state ``z_t`` (so that lifting everything with the rail is still an equilibrium
      and :func:`railsusp_nb.stationary_rms` applies);
    * the controller, measuring the copy's output;
    * the plant, driven by the track and by the controller's force through its ``f_act`` input.

    Outputs: every plant output ``y`` (SI units, passive plus the force's effect), every ``y_passive`` (the passive
    vehicle, without the force) and, but for ``f_act``, ``y_force`` = ``y − y_passive`` (the response to the force
    alone). Every ``*_force`` output and ``f_act`` is exactly proportional to ``c_sky``. The model has no inputs
    and the plant's one track disturbance ``zd_t`` [m/s]."""
    __tracebackhide__ = True
    plant = quarter_car(params)
    law = _controller(controller)
    track_states = set(plant.tracks.values())
    copy = rename(
        dataclasses.replace(plant, B=np.zeros((len(plant.states), 0)), D=np.zeros((len(plant.outputs), 0)),
                            inputs=()),
        states={s: f"{s}_passive" for s in plant.states if s not in track_states},
        outputs={y: f"{y}_passive" for y in plant.outputs},
        owners={o: f"{o}_passive" for o in plant.owners if o not in track_states})
    copy = dataclasses.replace(copy, labels={f"{o}_passive": f"{plant.label(o)} (passive copy)"
                                             for o in plant.owners if o not in track_states})
    law = rename(law, inputs={m: f"{m}_passive" for m in law.inputs})
    system = interconnect(plant, copy, law)
    forced = {f"{y}_force": {y: 1.0, f"{y}_passive": -1.0} for y in plant.outputs if y not in plant.inputs}
    system = with_outputs(system, forced)
    track_relative(system)   # raises if the cascade were not asymptotically stable (the passive plant is)
    return system


@dataclass(frozen=True)
class OpenLoopRide:
    """Stationary r.m.s. under the open-loop hypothesis (:func:`open_loop`): ``total`` (passive vehicle plus the
    force's effect), ``force_only`` (the response to the force alone) and ``passive`` (no force). The ``force``
    field of ``total`` and ``force_only`` is the r.m.s. of the open-loop force [N]; of ``passive`` it is 0."""

    total: RideQuality
    force_only: RideQuality
    passive: RideQuality


def open_loop_ride_quality(params: VehicleParams, controller: Controller,
                           track: RandomTrack = RandomTrack()) -> OpenLoopRide:
    """Ride quality under the open-loop hypothesis (:func:`open_loop`) on ``track``, by covariance analysis."""
    __tracebackhide__ = True
    rms = stationary_rms(open_loop(params, controller), checked_track(track),
                         ("zdd_v", "defl", "f_act", "zdd_v_force", "defl_force", "zdd_v_passive", "defl_passive"))
    f = rms["f_act"]
    return OpenLoopRide(total=RideQuality(rms["zdd_v"], rms["defl"], f),
                        force_only=RideQuality(rms["zdd_v_force"], rms["defl_force"], f),
                        passive=RideQuality(rms["zdd_v_passive"], rms["defl_passive"], 0.0))


# --- hypotheses: a wrong sign, the printed law ---------------------------------------------------------------

@dataclass(frozen=True)
class MisSignedSkyhook:
    """Skyhook with the sign of the force reversed: f = +c_sky ż_v (``fc=None``) or +c_sky v̂ (practical filter
    ``fc`` [Hz], ``zeta``, as :class:`railsusp_nb.Skyhook`, with its defaults). Hypothesis encoded: a sign slip in
    the paper's simulation. It is a *negative* damper on the body: it pumps energy in, and the loop is unstable
    above :func:`railsusp_nb.stability_limit` (about the body mode's own damping coefficient)."""

    c_sky: float
    fc: float | None = 0.1
    zeta: float = 0.7

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        Skyhook(self.c_sky, self.fc, self.zeta)  # the same checks, the same messages

    def realisation(self) -> LinearModel:
        """The law of :class:`railsusp_nb.Skyhook` with the gain negated."""
        return skyhook_law(-self.c_sky, self.fc, self.zeta)


@dataclass(frozen=True)
class PrintedSkyhook:
    """The skyhook law exactly as printed in the paper's §3, f = −c_sky ż_b, with ż_b the **bogie** velocity
    (Table 1), ideal (``fc=None``) or practical (the filter of :class:`railsusp_nb.Skyhook` on the bogie
    acceleration ``zdd_b``; the same defaults). Hypothesis encoded: the paper's simulation used the law as printed.
    The force still acts between body and bogie."""

    c_sky: float
    fc: float | None = 0.1
    zeta: float = 0.7

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        Skyhook(self.c_sky, self.fc, self.zeta)

    def realisation(self) -> LinearModel:
        """The law from the bogie velocity (or acceleration) to the force."""
        return skyhook_law(self.c_sky, self.fc, self.zeta, measures="zd_b")


# --- hypothesis: the printed eq. (1) -------------------------------------------------------------------------

def printed_eq1_model(params: VehicleParams) -> LinearModel:
    """**An audit of the paper's equation, not our model**: the quarter car with the air-spring mid-point equation
    replaced by the paper's printed eq. (1),

        ż_mp = (k_rz/c_rz) z_v − ((k_sz − k_rz)/c_rz) z_mp + (k_rz/c_rz) z_b + ż_b,

    instead of the derived ż_mp = (k_sz z_v − (k_sz + k_rz) z_mp + k_rz z_b)/c_rz + ż_b (notebook 01). Everything
    else (eqs. (2)–(3), outputs) is the derived model's. The printed row is not statically consistent: its
    coefficients of z_v, z_mp, z_b do not sum to zero, so lifting the whole vehicle with the rail is **not** an
    equilibrium, and :func:`railsusp_nb.stationary_rms` refuses this model along its rigid lift. Use
    :func:`railsusp_nb.simulate` on it, or ``stationary_rms(..., lift=lifted_equilibrium(model))``."""
    __tracebackhide__ = True
    plant = quarter_car(params)
    p = plant.params
    row = dict.fromkeys(plant.states, 0.0)
    row.update(z_v=p.k_rz / p.c_rz, z_mp=-(p.k_sz - p.k_rz) / p.c_rz, z_b=p.k_rz / p.c_rz, zd_b=1.0)
    A = plant.A.copy()
    A[plant.states.index("z_mp")] = [row[s] for s in plant.states]
    return dataclasses.replace(plant, A=A)


def lifted_equilibrium(system: LinearModel) -> np.ndarray:
    """The state at rest when the rail is lifted by 1 m and held there: the solution of A x = 0 with the track
    state z_t = 1 (dimensionless: metres of state per metre of lift; velocities 0). For a statically consistent
    system it is the rigid translation (every displacement 1); for :func:`printed_eq1_model` it is not.
    Raises ``ValueError`` if that equilibrium is not unique."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel")
    if len(system.tracks) != 1:
        raise ValueError(f"the system must have one track state; it has {dict(system.tracks)}")
    t = system.state_index(next(iter(system.tracks.values())))
    keep = [i for i in range(len(system.states)) if i != t]
    A_keep = system.A[np.ix_(keep, keep)]
    if np.linalg.cond(A_keep) > 1e12:
        raise ValueError("the equilibrium on a lifted rail is not unique (the system without z_t is singular)")
    x = np.empty(len(system.states))
    x[keep] = -np.linalg.solve(A_keep, system.A[keep, t])
    x[t] = 1.0
    return x


@dataclass(frozen=True)
class Drift:
    """The r.m.s. of the printed eq. (1) model's secondary deflection over the first ``duration`` [s] of seeded
    runs: ``per_seed`` [m], one per seed; ``rms`` [m], over the ensemble (the root of the mean over seeds of each
    run's mean square); and ``expected`` [m], the leading term of its expectation (:func:`printed_eq1_drift`)."""

    duration: float
    rms: float
    per_seed: tuple[float, ...]
    expected: float


def printed_eq1_drift(params: VehicleParams = MK3, track: RandomTrack = RandomTrack(),
                      durations: Sequence[float] = (50.0, 200.0, 800.0), seeds: Sequence[int] = tuple(range(1, 9)),
                      dt: float = 1e-3) -> list[Drift]:
    """Simulated r.m.s. "deflection" z_v − z_b of :func:`printed_eq1_model` over runs of increasing ``durations``
    [s]: the first T seconds of seeded runs (one per seed in ``seeds``) of the longest duration, at step ``dt``
    [s], each starting at rest.

    Hypothesis encoded: the paper's 55.2 mm passive deflection came from its printed eq. (1). That model is not
    statically consistent: at rest on a rail lifted by z_t its deflection is K z_t with K =
    ``C_defl @ lifted_equilibrium`` ≠ 0, so the deflection carries K times the track's random walk, whose variance
    grows like W t. The mean square over [0, T] then grows like K² W T / 2: ``expected`` = |K| sqrt(W T / 2) is that
    leading term (it leaves out the small stationary part). A value that grows with the run length is no r.m.s. of
    the vehicle. One run's time-averaged square of a random walk scatters widely (a run can wander back to the
    origin), hence the ensemble over several seeds."""
    __tracebackhide__ = True
    track = checked_track(track)
    durations = [_checks.positive("durations", d, "s")
                 for d in _checks.sequence("durations", durations, "increasing run lengths [s]")]
    if not durations or any(b <= a for a, b in zip(durations, durations[1:])):
        raise ValueError(f"durations = {durations!r} must be a non-empty, increasing sequence of times > 0 s")
    seeds = tuple(_checks.integer("seeds", seed) for seed in _checks.sequence("seeds", seeds, "distinct integers"))
    if not seeds or len(set(seeds)) != len(seeds):
        raise ValueError(f"seeds = {seeds!r} must be a non-empty sequence of distinct integers")
    model = printed_eq1_model(params)
    t = time_grid(durations[-1], dt)
    windows = [t <= T + 0.5 * dt for T in durations]
    mean_squares = np.empty((len(seeds), len(durations)))
    for i, seed in enumerate(seeds):
        y = simulate(model, t, track.sample_velocity(t, seed=seed))["defl"]
        mean_squares[i] = [np.mean(y[w] ** 2) for w in windows]
    K = abs(float(model.C[model.output_index("defl")] @ lifted_equilibrium(model)))
    return [Drift(duration=T, rms=float(np.sqrt(mean_squares[:, j].mean())),
                  per_seed=tuple(float(v) for v in np.sqrt(mean_squares[:, j])),
                  expected=K * math.sqrt(track.intensity * T / 2.0))
            for j, T in enumerate(durations)]


# --- the track-spectrum hypothesis ---------------------------------------------------------------------------

def speed_in_km_h(track: RandomTrack = RandomTrack()) -> RandomTrack:
    """``track`` with its speed multiplied by 3.6: the hypothesis that the speed entered the track spectrum
    (2π)² A_r V in km/h (31 m/s = 111.6 km/h) while the rest of the computation was in SI — a PSD 3.6 times ours,
    r.m.s. values √3.6 = 1.90 times ours (notebook 03, §6). Defined while 3.6 × speed is within the track model's
    range (speed <= 150/3.6 = 41.7 m/s; the paper's is 31 m/s): ``ValueError`` above that."""
    __tracebackhide__ = True
    track = checked_track(track)
    if 3.6 * track.speed > _MAX_SPEED:
        raise ValueError(f"track.speed = {track.speed!r} m/s: the km/h hypothesis would run the track model at "
                         f"{3.6 * track.speed:.1f} m/s, beyond its range; valid: speed <= {_MAX_SPEED / 3.6:.1f} m/s")
    return RandomTrack(A_r=track.A_r, speed=3.6 * track.speed)
