"""An independent reference for the exact nonlinear simulation: the clipped semi-active skyhook with a bump stop on
the quarter car, integrated by ``scipy.integrate.solve_ivp`` (DOP853, tight tolerances) sample by sample with the
track velocity held over each, the law's kinks located as events. Built from the package's plant matrices only
(no region, no series of ours): the law is evaluated in plain Python at every call."""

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

    def forces(x: np.ndarray) -> tuple[float, float]:
        v = (zd_v - zd_b) @ x
        f = sorted((-law.c_sky * (zd_v @ x), -law.c_min * v, -law.c_max * v))[1]
        d = defl @ x
        return f, (-k_b * (d - s) if d > s else -k_b * (d + s) if d < -s else 0.0)

    def rhs(_: float, x: np.ndarray, zeta: float) -> np.ndarray:
        f, bump = forces(x)
        return A @ x + b * (f + bump) + g * zeta

    def elements(x):
        v = (zd_v - zd_b) @ x
        return -law.c_sky * (zd_v @ x), -law.c_min * v, -law.c_max * v

    events = [lambda _, x, z: elements(x)[0] - elements(x)[1], lambda _, x, z: elements(x)[0] - elements(x)[2],
              lambda _, x, z: elements(x)[1] - elements(x)[2], lambda _, x, z: defl @ x - s,
              lambda _, x, z: defl @ x + s]
    x = np.zeros(len(plant.states))
    states = [x]
    contacts = 0
    for k in range(t.size - 1):
        done = solve_ivp(rhs, (t[k], t[k + 1]), x, method="DOP853", rtol=rtol, atol=atol, events=events,
                         args=(zd_t[k],))
        x = done.y[:, -1]
        states.append(x)
        for j in (3, 4):
            for te, xe in zip(done.t_events[j], done.y_events[j]):
                rate = defl @ rhs(te, xe, zd_t[k])
                contacts += int(rate > 0) if j == 3 else int(rate < 0)
    X = np.array(states)
    f = np.array([forces(x) for x in X])
    total = f.sum(axis=1)
    return {"zd_v": X @ zd_v, "defl": X @ defl, "f_act": f[:, 0],
            "zdd_v": X @ zdd_v + d_acc * total}, contacts
