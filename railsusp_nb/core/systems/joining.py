"""Interconnection of linear systems by signal name: the one place where state-space models are joined.

:func:`interconnect` puts systems side by side and connects every input of one to the output of the same name of
another; :func:`series` and :func:`feedback` are its two common shapes (a filter after a system; a controller
around a plant) with checks that the shape is what the caller meant. With ``y = C x + D u + H ζ`` stacked over the
blocks, ``u = [u_c; u_e]`` split into connected and external inputs and ``u_c = S y`` (``S`` selects the outputs
that drive them), the algebraic loop through the feedthrough ``D`` is solved exactly:

    u_c = M S (C x + D_e u_e + H ζ),    M = (I − S D_c)⁻¹,

so ``A' = A + B_c M S C``, ``B' = B_e + B_c M S D_e``, ``G' = G + B_c M S H`` and likewise for ``C', D', H'``.
A loop with ``I − S D_c`` singular has no solution and is refused.

Blocks that share a disturbance name share that signal (one column of ``G``, entering at one position along the
vehicle); if more than one block integrates it in a track state of the same name, that is one state (it obeys the
same equation from the same start). Outputs of the same name in two blocks must agree after the connection (the
plant's ``f_act`` output and the controller's force): one is kept. State roles, owners and the rigid lift are
carried block by block; the vehicle's parameters come from the one block that has them.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .. import _checks
from .model import LinearModel

__all__ = ["interconnect", "series", "feedback", "rename", "with_outputs"]


def _system(name: str, value: object) -> LinearModel:
    __tracebackhide__ = True
    return _checks.instance(name, value, LinearModel, "a LinearModel (e.g. railsusp_nb.quarter_car(railsusp_nb.MK3) "
                            "or a controller's realisation())")


def _stack(systems: tuple[LinearModel, ...], roles: tuple[str, ...]) -> tuple[dict, list[str]]:
    """The blocks side by side (shared disturbances and their track states merged): the matrices and data of the
    stack, and the output name of each row of C (duplicates kept, resolved after the connection). ``roles`` name
    the blocks as the caller's parameters ("systems[0]", "plant", …) for the messages."""
    order: list[str] = []
    owner_block: dict[str, int] = {}
    for b, s in enumerate(systems):
        for k, name in enumerate(s.states):
            if name in owner_block:
                if s.roles[k] != "track":
                    raise ValueError(f"{roles[owner_block[name]]} and {roles[b]} both have the state {name!r} (the "
                                     "same block twice?); valid: blocks with states of their own — rename one "
                                     "(railsusp_nb.core.systems.rename)")
                continue
            owner_block[name] = b
            order.append(name)
    inputs = [name for s in systems for name in s.inputs]
    for name in dict.fromkeys(inputs):
        driven = [roles[b] for b, s in enumerate(systems) if name in s.inputs]
        if len(driven) > 1:
            raise ValueError(f"{' and '.join(driven)} both have the input {name!r}; valid: each input in one block "
                             "(it is driven once)")
    disturbances = list(dict.fromkeys(name for s in systems for name in s.disturbances))
    tracks: dict[str, str] = {}
    positions: dict[str, float] = {}
    for s in systems:
        for disturbance, state in s.tracks.items():
            if tracks.setdefault(disturbance, state) != state:
                raise ValueError(f"disturbance {disturbance!r} is integrated by states {tracks[disturbance]!r} and "
                                 f"{state!r}; give them one name")
        for disturbance, x in s.positions.items():
            if positions.setdefault(disturbance, x) != x:
                raise ValueError(f"disturbance {disturbance!r} enters at x = {positions[disturbance]!r} m in one "
                                 f"block and at {x!r} m in another; connect blocks of one vehicle")
    n, m, p, q = len(order), len(inputs), len(disturbances), sum(len(s.outputs) for s in systems)
    A, B, G = np.zeros((n, n)), np.zeros((n, m)), np.zeros((n, p))
    C, D, H = np.zeros((q, n)), np.zeros((q, m)), np.zeros((q, p))
    roles, owners, lift = [""] * n, [""] * n, np.zeros(n)
    labels: dict[str, str] = {}
    mirror: dict[str, tuple[str, int]] = {}
    params = None
    row = col = 0
    for s in systems:
        for name, image in s.mirror.items():      # a signal shared by name is one signal, mirrored alike
            if mirror.setdefault(name, image) != image:
                raise ValueError(f"two blocks mirror {name!r} differently: {mirror[name]!r} and {image!r}")
        xi = np.array([order.index(name) for name in s.states], dtype=int)
        wi = np.array([disturbances.index(name) for name in s.disturbances], dtype=int)
        ui = np.arange(col, col + len(s.inputs))
        yi = np.arange(row, row + len(s.outputs))
        for k, i in enumerate(xi):
            if roles[i]:   # a shared track state, stacked before: it must be the same integrator
                if s.A[k].any() or s.B[k].any() or not np.array_equal(G[i, wi], s.G[k]) or s.lift[k] != lift[i]:
                    raise ValueError(f"track state {s.states[k]!r} differs between two blocks")
            roles[i], owners[i], lift[i] = s.roles[k], s.owners[k], s.lift[k]
        # a shared track state's row is the same in every block (checked above), so writing it again is harmless
        A[np.ix_(xi, xi)] = s.A
        B[np.ix_(xi, ui)] = s.B
        G[np.ix_(xi, wi)] = s.G
        C[np.ix_(yi, xi)] = s.C
        D[np.ix_(yi, ui)] = s.D
        H[np.ix_(yi, wi)] = s.H
        labels.update(s.labels)
        if s.params is not None:
            if params is not None and s.params != params:
                raise ValueError("two blocks carry different vehicle parameters; connect blocks of one vehicle")
            params = s.params
        row += len(s.outputs)
        col += len(s.inputs)
    stack = dict(A=A, B=B, G=G, C=C, D=D, H=H, states=tuple(order), inputs=tuple(inputs),
                 disturbances=tuple(disturbances), roles=tuple(roles), owners=tuple(owners), lift=lift,
                 tracks=tracks, params=params, labels=labels, positions=positions, mirror=mirror)
    return stack, [name for s in systems for name in s.outputs]


def interconnect(*systems: LinearModel) -> LinearModel:
    """The ``systems`` side by side, every input connected to the output of the same name of another block.

    The result's inputs are the inputs left unconnected, its disturbances the union of the blocks' (a shared name
    is one signal), its states the blocks' in order, its outputs every block's outputs (one of each name: two of
    the same name must agree after the connection, e.g. a plant's copy of its actuator force and the controller's
    force). Raises ``ValueError`` for clashing names,
    outputs of one name that disagree, or an algebraic loop without a solution."""
    __tracebackhide__ = True
    if not systems:
        raise ValueError("systems is empty; valid: one or more LinearModel blocks, interconnect(plant, controller)")
    return _interconnect(tuple(_system(f"systems[{k}]", s) for k, s in enumerate(systems)),
                         tuple(f"systems[{k}]" for k in range(len(systems))))


def _interconnect(systems: tuple[LinearModel, ...], roles: tuple[str, ...]) -> LinearModel:
    """:func:`interconnect` of checked ``systems``, named ``roles`` in messages."""
    __tracebackhide__ = True
    stack, names = _stack(systems, roles)
    # the block that owns each row, so that a block is never connected to its own output
    row_block = [b for b, s in enumerate(systems) for _ in s.outputs]
    input_block = [b for b, s in enumerate(systems) for _ in s.inputs]
    driven, source = [], []
    for j, (name, b) in enumerate(zip(stack["inputs"], input_block)):
        rows = [r for r, (out, ob) in enumerate(zip(names, row_block)) if out == name and ob != b]
        if len(rows) > 1:
            raise ValueError(f"input {name!r} could be driven by {len(rows)} blocks' outputs; keep one")
        if rows:
            driven.append(j)
            source.append(rows[0])
    A, B, G, C, D, H = (stack[k] for k in "ABGCDH")
    external = [j for j in range(len(stack["inputs"])) if j not in driven]
    if driven:
        S = np.zeros((len(driven), C.shape[0]))
        S[np.arange(len(driven)), source] = 1.0
        Dc, De = D[:, driven], D[:, external]
        loop = np.eye(len(driven)) - S @ Dc
        try:
            MS = np.linalg.solve(loop, S)
        except np.linalg.LinAlgError:
            MS = None
        # the signals carry different units (N, m/s), so the loop's condition number says little; the residual of
        # the solve says whether it has a solution
        if MS is None or not np.all(np.isfinite(MS)) or \
                np.abs(loop @ MS - S).max() > 1e-9 * (1.0 + np.abs(loop).max() * np.abs(MS).max()):
            raise ValueError("the algebraic loop through the blocks' feedthrough has no solution "
                             "(I - S D is singular): a direct path from an input back to itself with gain 1")
        Bc = B[:, driven]
        A, G = A + Bc @ MS @ C, G + Bc @ MS @ H
        B = B[:, external] + Bc @ MS @ De
        C, H, D = C + Dc @ MS @ C, H + Dc @ MS @ H, De + Dc @ MS @ De
    inputs = tuple(stack["inputs"][j] for j in external)
    # one output per name: later duplicates must equal the first after the connection
    keep: dict[str, int] = {}
    for r, name in enumerate(names):
        if name not in keep:
            keep[name] = r
            continue
        first = keep[name]
        scale = max(np.abs(C[first]).max(initial=0.0), np.abs(D[first]).max(initial=0.0),
                    np.abs(H[first]).max(initial=0.0), 1e-300)
        if (np.abs(C[r] - C[first]).max(initial=0.0) > 1e-9 * scale or np.abs(D[r] - D[first]).max(initial=0.0)
                > 1e-9 * scale or np.abs(H[r] - H[first]).max(initial=0.0) > 1e-9 * scale):
            raise ValueError(f"two blocks have an output {name!r} and they differ after the connection; rename one")
    rows = list(keep.values())
    kinds = (stack["states"], inputs, stack["disturbances"], tuple(keep))
    # the union's mirror where a name and its image are still of one kind (a connected input is no input any more)
    mirror = {name: (image, sign) for name, (image, sign) in stack["mirror"].items()
              if any(name in names and image in names for names in kinds)}
    stack.update(A=A, B=B, G=G, C=C[rows], D=D[rows], H=H[rows], inputs=inputs, outputs=tuple(keep), mirror=mirror)
    return LinearModel(**stack)


def series(first: LinearModel, second: LinearModel) -> LinearModel:
    """``second`` driven by ``first``: every input of ``second`` named like an output of ``first`` is connected
    to it; ``first`` sees nothing of ``second``. Outputs: ``first``'s, then ``second``'s new ones."""
    __tracebackhide__ = True
    first, second = _system("first", first), _system("second", second)
    if not set(second.inputs) & set(first.outputs):
        raise ValueError(f"second's inputs {second.inputs} are not outputs of first {first.outputs}: nothing to "
                         "connect; valid: a second block that measures outputs of first")
    if set(first.inputs) & set(second.outputs):
        raise ValueError(f"second's outputs {set(first.inputs) & set(second.outputs)} would drive first's inputs: "
                         "that is a feedback loop; valid: a second block that drives none of first's inputs (close "
                         "a loop with railsusp_nb.feedback)")
    return _interconnect((first, second), ("first", "second"))


def feedback(system: LinearModel, controller: LinearModel) -> LinearModel:
    """``controller`` closed around ``system``: the controller's inputs are the system's outputs of the same names
    (what it measures), the system's inputs the controller's outputs of the same names (what it drives). Every
    system input must be driven. The result has the system's states then the controller's, no inputs left (unless
    the controller has inputs of its own that the system does not provide, which is refused), and the system's
    outputs followed by the controller's other outputs (e.g. a velocity estimate)."""
    __tracebackhide__ = True
    system, controller = _system("system", system), _system("controller", controller)
    unmeasured = [name for name in controller.inputs if name not in system.outputs]
    if unmeasured:
        raise ValueError(f"the controller measures {unmeasured}, which the system does not output; valid: "
                         f"{system.outputs}")
    undriven = [name for name in system.inputs if name not in controller.outputs]
    if undriven:
        raise ValueError(f"the controller does not drive the system's input(s) {undriven}; its outputs: "
                         f"{controller.outputs}")
    return _interconnect((system, controller), ("plant", "controller"))


def rename(system: LinearModel, *, states: Mapping[str, str] | None = None,
           outputs: Mapping[str, str] | None = None, inputs: Mapping[str, str] | None = None,
           owners: Mapping[str, str] | None = None) -> LinearModel:
    """``system`` with some names changed (old → new); names not given stay. The matrices are untouched."""
    __tracebackhide__ = True
    system = _system("system", system)

    def renamed(kind: str, names: tuple[str, ...], mapping: Mapping[str, str] | None) -> tuple[str, ...]:
        mapping = dict(_checks.instance(kind, mapping or {}, Mapping, "a mapping of old names to new ones"))
        unknown = [k for k in mapping if k not in names]
        if unknown:
            raise ValueError(f"{kind} has no {unknown[0]!r} to rename; valid: {names}")
        return tuple(mapping.get(name, name) for name in names)

    new_states = renamed("states", system.states, states)
    new_inputs = renamed("inputs", system.inputs, inputs)
    new_outputs = renamed("outputs", system.outputs, outputs)
    state_map = dict(zip(system.states, new_states))
    owner_map = dict(_checks.instance("owners", owners or {}, Mapping, "a mapping of old owners to new ones"))
    return LinearModel(
        A=system.A, B=system.B, G=system.G, C=system.C, D=system.D, H=system.H, states=new_states,
        inputs=new_inputs, disturbances=system.disturbances, outputs=new_outputs, roles=system.roles,
        owners=tuple(owner_map.get(o, o) for o in system.owners), lift=system.lift,
        tracks={d: state_map[s] for d, s in system.tracks.items()}, params=system.params,
        labels={owner_map.get(k, k): v for k, v in system.labels.items()}, positions=system.positions,
        mirror=_renamed_mirror(system.mirror, ((system.states, new_states), (system.inputs, new_inputs),
                                               (system.disturbances, system.disturbances),
                                               (system.outputs, new_outputs))))


def _renamed_mirror(mirror: Mapping[str, tuple[str, int]],
                    kinds: tuple[tuple[tuple[str, ...], tuple[str, ...]], ...]) -> dict[str, tuple[str, int]]:
    """``mirror`` with the names changed as ``kinds`` (old names, new names per kind) say. A name that is a state and
    an output at once (``z_v``) keeps its entry only if both got the same new name: otherwise the entry no longer
    says which signal it meant."""
    def new_name(name: str) -> str | None:
        found = {new for old_names, new_names in kinds for old, new in zip(old_names, new_names) if old == name}
        return found.pop() if len(found) == 1 else None

    renamed = {}
    for name, (image, sign) in mirror.items():
        new, new_image = new_name(name), new_name(image)
        if new is not None and new_image is not None:
            renamed[new] = (new_image, sign)
    return renamed


def with_outputs(system: LinearModel, combinations: Mapping[str, Mapping[str, float]]) -> LinearModel:
    """``system`` with new outputs, each a linear combination of existing ones: ``{"defl_force": {"defl": 1.0,
    "defl_passive": -1.0}}`` adds ``defl_force = defl − defl_passive``."""
    __tracebackhide__ = True
    system = _system("system", system)
    hint = 'a mapping of new output names to {existing output: weight}, e.g. {"d": {"z_v": 1.0, "z_b": -1.0}}'
    _checks.instance("combinations", combinations, Mapping, hint)
    rows_c, rows_d, rows_h = [system.C], [system.D], [system.H]
    for name, terms in combinations.items():
        _checks.instance(f"combinations[{name!r}]", terms, Mapping, hint)
        if name in system.outputs:
            raise ValueError(f"output {name!r} exists already; choose a new name")
        weights = np.zeros(len(system.outputs))
        for output, weight in terms.items():
            weights[system.output_index(output)] = _checks.real(f"combinations[{name!r}][{output!r}]", weight,
                                                                "a finite weight")
        rows_c.append(weights @ system.C)
        rows_d.append(weights @ system.D)
        rows_h.append(weights @ system.H)
    return LinearModel(
        A=system.A, B=system.B, G=system.G, C=np.vstack(rows_c), D=np.vstack(rows_d), H=np.vstack(rows_h),
        states=system.states, inputs=system.inputs, disturbances=system.disturbances,
        outputs=system.outputs + tuple(combinations), roles=system.roles, owners=system.owners, lift=system.lift,
        tracks=system.tracks, params=system.params, labels=system.labels, positions=system.positions,
        mirror=system.mirror)
