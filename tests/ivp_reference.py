"""An independent reference for the exact nonlinear simulation: the clipped semi-active skyhook with a bump stop on
the quarter car, integrated by ``scipy.integrate.solve_ivp`` (DOP853, tight tolerances) sample by sample with the
track velocity held over each. Inside a mode of the law (which of −c_sky ż_v, −c_min v, −c_max v is the median;
whether the stop is touched) the right-hand side is smooth, so the integrator runs on it with the mode fixed and
stops at a terminal event where the mode ends — its own root-finding on its own dense output. Built from the
package's plant matrices only (no region, no series, no root-finder of ours)."""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

import railsusp_nb as rs


def clipped_with_bump_stop(params: rs.VehicleParams, law: rs.SemiActiveSkyhook, limits: rs.Limits, t: np.ndarray,
                           zd_t: np.ndarray, rtol: float = 1e-12, atol: float = 1e-15) -> tuple[dict, int]:
    """The outputs ``zdd_v``, ``zd_v``, ``defl``, ``f_act`` at the samples ``t`` and the number of bump-stop
    contacts (entries into |defl| > s)."""
    plant = rs.quarter_car(params)
    A, b, g = plant.A, plant.B[:, 0], plant.G[:, 0]

    def row(name: str) -> np.ndarray:
        return plant.C[plant.output_index(name)]

    zd_v, zd_b, defl, zdd_v = row("zd_v"), row("zd_b"), row("defl"), row("zdd_v")
    d_acc = plant.D[plant.output_index("zdd_v"), 0]
    s, k_b = limits.stroke, limits.bump_stiffness
    rows = (-law.c_sky * zd_v, -law.c_min * (zd_v - zd_b), -law.c_max * (zd_v - zd_b))   # the three forces

    def bump(x: np.ndarray, side: int) -> float:
        return 0.0 if side == 0 else -k_b * (defl @ x - side * s)

    def rhs(_: float, x: np.ndarray, zeta: float, order: tuple, side: int) -> np.ndarray:
        return A @ x + b * (rows[order[1]] @ x + bump(x, side)) + g * zeta

    def boundaries(order: tuple, side: int) -> list:
        """The mode's boundaries (>= 0 inside), each with the mode beyond it."""
        high, mid, low = order
        found = [(lambda x: (rows[high] - rows[mid]) @ x, ((mid, high, low), side)),
                 (lambda x: (rows[mid] - rows[low]) @ x, ((high, low, mid), side))]
        if side == 0:
            found += [(lambda x: s - defl @ x, (order, 1)), (lambda x: defl @ x + s, (order, -1))]
        else:
            found += [(lambda x: side * (defl @ x) - s, (order, 0))]
        return found

    x = np.zeros(len(plant.states))
    mode = ((0, 1, 2), 0)
    states, forces, contacts = [x], [(rows[1] @ x, 0.0)], 0
    for k in range(t.size - 1):
        start = t[k]
        for _ in range(64):
            edges = boundaries(*mode)
            events = []
            for function, _beyond in edges:
                event = (lambda f: lambda _t, y, *args: f(y))(function)
                event.terminal, event.direction = True, -1
                events.append(event)
            done = solve_ivp(rhs, (start, t[k + 1]), x, method="DOP853", rtol=rtol, atol=atol, events=events,
                             args=(zd_t[k], *mode))
            if done.status != 1:
                x = done.y[:, -1]
                break
            j = next(j for j, times in enumerate(done.t_events) if times.size)
            start, x = done.t_events[j][0], done.y_events[j][0]
            contacts += int(mode[1] == 0 and edges[j][1][1] != 0)
            mode = edges[j][1]
        states.append(x)
        forces.append((rows[mode[0][1]] @ x, bump(x, mode[1])))
    X, F = np.array(states), np.array(forces)
    return {"zd_v": X @ zd_v, "defl": X @ defl, "f_act": F[:, 0], "zdd_v": X @ zdd_v + d_acc * F.sum(axis=1)}, contacts
