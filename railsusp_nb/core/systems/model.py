"""Named linear state-space systems: the one system type of the package.

A :class:`LinearModel` is the one system type of the package: a vehicle, a controller, an actuator lag, a
weighting filter and any interconnection of them (:mod:`railsusp_nb.core.systems.joining`). Besides its matrices it
carries what each state *is* — data from the derivation, never read from display text:

* ``roles``: ``"displacement"``, ``"velocity"``, ``"node"`` (massless node), ``"track"`` (rail height under a
  wheelset, the integral of its track-velocity disturbance), ``"controller"``, ``"filter"`` or ``"actuator"``;
* ``owners``: the coordinate or block each state belongs to (``z_v`` for both ``z_v`` and ``zd_v``; ``skyhook``
  for a skyhook filter's states) — modes are named after owners, through ``labels``;
* ``lift``: the rigid translation with the rail (every network displacement 1 when all rails rise by 1, rotations,
  velocities and signal states 0), along which track-relative coordinates remove the track's random walk;
* ``tracks``: which state integrates which track-velocity disturbance (one per wheelset);
* ``positions``: where along the vehicle each track-velocity disturbance enters, x [m] (front = +x): a vehicle
  running front first at speed V sees at wheelset j the leading wheelset's rail delayed by (x_1 − x_j)/V. Empty
  for a vehicle on one wheelset (the quarter car), where no delay arises;
* ``mirror``: a reflection that leaves the equations unchanged, name → (image, sign), over the states and, where
  known, the inputs, disturbances and outputs — for the side view front ↔ rear, pitch angles changing sign
  (proved by the derivation). Its modes are then each in phase or in anti-phase between the two ends
  (:func:`railsusp_nb.modes`). Empty where there is none.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from .. import _checks

__all__ = ["ROLES", "LinearModel", "pair_owner"]

#: The roles a state can have.
ROLES = ("displacement", "velocity", "node", "track", "controller", "filter", "actuator")
_NETWORK_ROLES = frozenset({"displacement", "velocity", "node", "track"})


def pair_owner(a: str, b: str) -> str:
    """The name of the owner made of ``a`` and its mirror image ``b`` (``"z_b1+z_b2"``), the key of its label in
    :attr:`LinearModel.labels`."""
    return f"{a}+{b}"


def _readonly(value: object, shape: tuple[int, ...]) -> np.ndarray:
    # lambdify returns int arrays for all-constant matrices: fix dtype and shape here, once
    array = np.array(value, dtype=float).reshape(shape)
    array.setflags(write=False)
    return array


def _position(kind: str, names: tuple[str, ...], name: object) -> int:
    __tracebackhide__ = True
    try:
        return names.index(name)
    except ValueError:
        raise ValueError(f"{kind} = {name!r} is not a{'n' if kind[0] in 'aeiou' else ''} {kind} of this model; "
                         f"valid: {names}") from None


@dataclass(frozen=True, eq=False)
class LinearModel:
    """``x' = A x + B u + G ζ``, ``y = C x + D u + H ζ`` in SI units (paper, eqs. (4)–(5)).

    ``u`` are the inputs named by ``inputs`` (actuator forces [N], or a measured signal for a controller), ``ζ`` the
    track velocities [m/s] named by ``disturbances``; ``states`` and ``outputs`` name the rows of ``x`` and ``y``.
    ``roles``, ``owners``, ``lift`` and ``tracks`` say what each state is, ``positions`` where each disturbance
    enters, ``mirror`` a symmetry of the equations (module docstring); ``labels`` describe owners (and pairs of
    mirrored owners, :func:`pair_owner`) for display ("vehicle body", …) and carry no meaning.
    ``params`` are the vehicle's parameters (``None`` for a controller or filter on its own). Immutable; compared
    and hashed by identity."""

    A: np.ndarray
    B: np.ndarray
    G: np.ndarray
    C: np.ndarray
    D: np.ndarray
    H: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    disturbances: tuple[str, ...]
    outputs: tuple[str, ...]
    roles: tuple[str, ...]
    owners: tuple[str, ...]
    lift: np.ndarray
    tracks: Mapping[str, str] = field(default_factory=dict)
    params: object = None
    labels: Mapping[str, str] = field(default_factory=dict)
    positions: Mapping[str, float] = field(default_factory=dict)
    mirror: Mapping[str, tuple[str, int]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        for name in ("states", "inputs", "disturbances", "outputs", "roles", "owners"):
            value = getattr(self, name)
            if not isinstance(value, tuple) or not all(isinstance(v, str) for v in value):
                raise TypeError(f"{name} = {value!r:.80} must be a tuple of names (str)")
        for name in ("states", "inputs", "disturbances", "outputs"):
            value = getattr(self, name)
            if len(set(value)) != len(value):
                raise ValueError(f"{name} = {value!r} holds a name twice; names must be unique")
        n, m, p, q = len(self.states), len(self.inputs), len(self.disturbances), len(self.outputs)
        if len(self.roles) != n or len(self.owners) != n:
            raise ValueError(f"roles has {len(self.roles)} entries and owners {len(self.owners)}; valid: one per "
                             f"state, {n} (states = {self.states!r:.100})")
        bad = [r for r in self.roles if r not in ROLES]
        if bad:
            raise ValueError(f"roles holds {bad[0]!r}; valid roles: {ROLES}")
        shapes = {"A": (n, n), "B": (n, m), "G": (n, p), "C": (q, n), "D": (q, m), "H": (q, p), "lift": (n,)}
        for name, shape in shapes.items():
            value = getattr(self, name)
            raw = np.asarray(value) if value is not None and not isinstance(value, (str, bytes)) else None
            if raw is None or raw.dtype.kind not in "iuf":
                raise TypeError(f"{name} = {value!r:.60} is not an array of real numbers; valid: shape {shape}")
            if raw.size != np.prod(shape, dtype=int):
                raise ValueError(f"{name} has shape {raw.shape}; valid: {shape} (from the names of states, inputs, "
                                 "disturbances and outputs)")
            array = _readonly(raw, shape)
            if not np.all(np.isfinite(array)):
                where = tuple(int(k) for k in np.argwhere(~np.isfinite(array))[0])
                raise ValueError(f"{name}{list(where)} = {float(array[where])!r} is not finite; valid: finite "
                                 "numbers" + (
                    f" (the parameters {self.params!r:.120} give no usable model)" if self.params is not None else ""))
            object.__setattr__(self, name, array)
        for name in ("tracks", "labels", "positions"):
            _checks.instance(name, getattr(self, name), Mapping, "a mapping (dict)")
        tracks = dict(self.tracks)
        for disturbance, state in tracks.items():
            if disturbance not in self.disturbances or state not in self.states \
                    or self.roles[self.states.index(state)] != "track":
                raise ValueError(f"tracks maps {disturbance!r} to {state!r}; valid: a disturbance of this model to "
                                 "one of its states with the role 'track'")
        object.__setattr__(self, "tracks", MappingProxyType(tracks))
        positions = {d: _checks.real(f"positions[{d!r}]", x, "a finite position along the vehicle [m]")
                     for d, x in self.positions.items()}
        if positions and set(positions) != set(self.disturbances):
            raise ValueError(f"positions gives x for {sorted(positions)}; valid: none, or one for every disturbance "
                             f"{self.disturbances}")
        object.__setattr__(self, "positions", MappingProxyType(positions))
        object.__setattr__(self, "labels", MappingProxyType(dict(self.labels)))
        object.__setattr__(self, "mirror", MappingProxyType(self._checked_mirror()))

    def _checked_mirror(self) -> dict[str, tuple[str, int]]:
        __tracebackhide__ = True
        _checks.instance("mirror", self.mirror, Mapping, "a mapping of names to (image, sign)")
        kinds = (self.states, self.inputs, self.disturbances, self.outputs)
        mirror = {}
        for name, value in self.mirror.items():
            image, sign = value if isinstance(value, tuple) and len(value) == 2 else (None, None)
            if not any(name in names and image in names for names in kinds) or sign not in (1, -1):
                raise ValueError(f"mirror maps {name!r} to {value!r}; valid: a name of this model to (a name of the "
                                 "same kind, sign 1 or -1)")
            mirror[name] = (image, int(sign))
        for name, (image, sign) in mirror.items():
            if mirror.get(image, (name, sign)) != (name, sign):
                raise ValueError(f"mirror maps {name!r} to {image!r}, but {image!r} not back to {name!r} with the same "
                                 "sign; a reflection is its own inverse")
        return mirror

    def output_index(self, name: str) -> int:
        """Row of output ``name`` in ``C``, ``D``, ``H``; ``ValueError`` naming the valid outputs otherwise."""
        __tracebackhide__ = True
        return _position("output", self.outputs, name)

    def state_index(self, name: str) -> int:
        """Position of state ``name`` in ``x``; ``ValueError`` naming the valid states otherwise."""
        __tracebackhide__ = True
        return _position("state", self.states, name)

    def label(self, owner: str) -> str:
        """The display text of ``owner`` (its name if it has none)."""
        return self.labels.get(owner) or owner

    @property
    def network_states(self) -> tuple[int, ...]:
        """Positions of the mechanical network's states (displacements, velocities, nodes, tracks)."""
        return tuple(i for i, role in enumerate(self.roles) if role in _NETWORK_ROLES)

    def __repr__(self) -> str:
        return (f"LinearModel({len(self.states)} states {self.states}, inputs {self.inputs}, disturbances "
                f"{self.disturbances}, outputs {self.outputs})")
