"""The paper's printed equations, checked with SymPy against our derivation (:mod:`railsusp_nb.derive`).

Each :class:`Erratum` holds the equation as printed, the equation that follows from Newton's law and the
mechanical network, and a check that the printed form fails and the derived one passes. Symbolic only: this
module imports SymPy and is used by notebook 01 and the tests, never by the numeric runtime.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .derive import latex, state_space, symbols
from .network import QUARTER_CAR

__all__ = ["Erratum", "errata", "agreeing_equations", "printed_equations", "track_rms_displacement"]

_S = symbols(QUARTER_CAR)
m_b, m_t, k_az, k_sz, k_rz, c_rz, k_pz, c_pz = (_S[n] for n in ("m_b", "m_t", "k_az", "k_sz", "k_rz", "c_rz",
                                                               "k_pz", "c_pz"))
z_v, zd_v, zdd_v, z_mp, zd_mp, z_b, zd_b, zdd_b, z_t, zd_t = (
    _S[n] for n in ("z_v", "zd_v", "zdd_v", "z_mp", "zd_mp", "z_b", "zd_b", "zdd_b", "z_t", "zd_t"))
f_act = _S["f_act"]
c_sky = sp.Symbol("c_sky", positive=True)
#: The symbol printed in eqs. (9)–(10) of the paper; no such quantity exists in the model.
k_mp = sp.Symbol("k_mp", positive=True)
z_0 = sp.Symbol("z_0", real=True)


def printed_equations() -> dict[str, sp.Eq]:
    """The paper's equations exactly as printed (§2 and §3), transcribed into SymPy."""
    return {
        "air-spring force balance (§2)": sp.Eq(
            c_rz * (zd_b - zd_mp) + k_rz * (z_b - z_mp) - k_sz * (z_mp - z_v), 0),
        "eq. (1)": sp.Eq(zd_mp, k_rz / c_rz * z_v - (k_sz - k_rz) / c_rz * z_mp + k_rz / c_rz * z_b + zd_b),
        "eq. (2)": sp.Eq(zdd_v, (-(k_az + k_sz) * z_v + k_sz * z_mp + k_az * z_b) / m_b),
        "eq. (3)": sp.Eq(zdd_b, ((k_az + k_sz) * z_v - k_sz * z_mp - (k_az + k_pz) * z_b - c_pz * zd_b
                                 + k_pz * z_t + c_pz * zd_t) / m_t),
        "skyhook law (§3)": sp.Eq(f_act, -c_sky * zd_b),
        "eq. (9)": sp.Eq(zdd_v, (-(k_az + k_sz) * z_v + k_sz * k_mp + k_az * z_b - c_sky * zd_v) / m_b),
        "eq. (10)": sp.Eq(zdd_b, ((k_az + k_sz) * z_v - k_sz * k_mp - (k_az + k_pz) * z_b - c_pz * zd_b
                                  + k_pz * z_t + c_pz * zd_t + c_sky * zd_v) / m_t),
    }


def _derived_rates(f: sp.Expr = f_act) -> dict[sp.Symbol, sp.Expr]:
    """ż_mp, z̈_v, z̈_b from our derivation, with the actuator force ``f`` substituted."""
    model = state_space(QUARTER_CAR)
    x = sp.Matrix([model.symbol(s) for s in model.states])
    rates = model.A * x + model.B * sp.Matrix([f]) + model.G * sp.Matrix([zd_t])
    row = {s: i for i, s in enumerate(model.states)}
    return {zd_mp: sp.simplify(rates[row["z_mp"]]), zdd_v: sp.simplify(rates[row["zd_v"]]),
            zdd_b: sp.simplify(rates[row["zd_b"]])}


def _at_rest_on(expr: sp.Expr) -> sp.Expr:
    """``expr`` with the whole vehicle displaced rigidly by z_0 onto a raised track, at rest: every spring is
    unstrained there, so every force, acceleration and node velocity must be zero."""
    return sp.simplify(expr.subs({z_v: z_0, z_mp: z_0, z_b: z_0, z_t: z_0, zd_v: 0, zd_b: 0, zd_t: 0}))


@dataclass(frozen=True)
class Erratum:
    """A printed equation (``equation``, its name in :func:`printed_equations`), its correction from the derivation,
    and the check that tells them apart; one equation may fail several checks."""

    label: str
    equation: str
    printed: sp.Eq
    corrected: sp.Eq
    check: str
    printed_residual: sp.Expr
    corrected_residual: sp.Expr

    @property
    def confirmed(self) -> bool:
        """The printed form fails the check and the corrected one passes."""
        return sp.simplify(self.printed_residual) != 0 and sp.simplify(self.corrected_residual) == 0

    def markdown(self) -> str:
        """A Markdown block with both equations and the check, for display in a notebook."""
        return (f"**{self.label}** — {self.check}\n\n"
                f"- printed: $\\displaystyle {latex(self.printed)}$ → check gives "
                f"$\\displaystyle {latex(self.printed_residual)}$\n"
                f"- derived: $\\displaystyle {latex(self.corrected)}$ → check gives "
                f"$\\displaystyle {latex(self.corrected_residual)}$\n")


def errata() -> list[Erratum]:
    """Every misprint in the model equations of the paper, each proven by a symbolic check."""
    printed = printed_equations()
    derived = _derived_rates()
    skyhook = _derived_rates(-c_sky * zd_v)
    balance_solved = sp.solve(printed["air-spring force balance (§2)"], zd_mp)[0]
    found = [
        Erratum(
            label="eq. (1), air-spring mid-point",
            equation="eq. (1)",
            printed=printed["eq. (1)"],
            corrected=sp.Eq(zd_mp, derived[zd_mp]),
            check="static check: vehicle lifted rigidly by z_0 and at rest, so all springs are unstrained and "
                  "ż_mp must be 0",
            printed_residual=_at_rest_on(printed["eq. (1)"].rhs),
            corrected_residual=_at_rest_on(derived[zd_mp]),
        ),
        Erratum(
            label="eq. (1) against the force balance printed just above it",
            equation="eq. (1)",
            printed=printed["eq. (1)"],
            corrected=sp.Eq(zd_mp, balance_solved),
            check="difference from the printed force balance solved for ż_mp (must be 0)",
            printed_residual=sp.factor(printed["eq. (1)"].rhs - balance_solved),
            corrected_residual=sp.simplify(derived[zd_mp] - balance_solved),
        ),
    ]
    for label, key, rate in (("eq. (9), body with skyhook", "eq. (9)", zdd_v),
                             ("eq. (10), bogie with skyhook", "eq. (10)", zdd_b)):
        found.append(Erratum(
            label=label,
            equation=key,
            printed=printed[key],
            corrected=sp.Eq(rate, skyhook[rate]),
            check="difference from the derived equation with f_act = −c_sky ż_v (k_sz k_mp has units N²/m², "
                  "not N: it is a misprint of k_sz z_mp)",
            printed_residual=sp.factor(printed[key].rhs - skyhook[rate]),
            corrected_residual=sp.simplify(printed[key].rhs.subs(k_mp, z_mp) - skyhook[rate]),
        ))
    printed_law = _derived_rates(printed["skyhook law (§3)"].rhs)[zdd_v]
    found.append(Erratum(
        label="skyhook law (§3): ż_b is the bogie velocity",
        equation="skyhook law (§3)",
        printed=printed["skyhook law (§3)"],
        corrected=sp.Eq(f_act, -c_sky * zd_v),
        check="difference of the body equation it gives from the paper's own eq. (9) with k_mp → z_mp "
              "(the text says: the absolute velocity of the vehicle body)",
        printed_residual=sp.factor(printed_law - printed["eq. (9)"].rhs.subs(k_mp, z_mp)),
        corrected_residual=sp.simplify(skyhook[zdd_v] - printed["eq. (9)"].rhs.subs(k_mp, z_mp)),
    ))
    return found


def track_rms_displacement(A_r: sp.Expr, n_min: float = 0.01, n_max: float = 1.0) -> sp.Expr:
    """r.m.s. track displacement [m] from the displacement PSD A_r/n² over ``n_min``…``n_max`` [cycle/m]
    (wavelengths 100 m to 1 m by default): ``sqrt(∫ A_r/n² dn)``. Shows which sign of the printed exponent of
    the roughness factor is physical."""
    n = sp.Symbol("n", positive=True)
    return sp.sqrt(sp.integrate(A_r / n**2, (n, sp.nsimplify(n_min), sp.nsimplify(n_max))))


def agreeing_equations() -> dict[str, sp.Expr]:
    """Printed equations that do follow from the derivation (passive, f_act = 0): label → residual (all 0)."""
    printed = printed_equations()
    derived = _derived_rates(sp.S.Zero)
    return {"eq. (2)": sp.simplify(printed["eq. (2)"].rhs - derived[zdd_v]),
            "eq. (3)": sp.simplify(printed["eq. (3)"].rhs - derived[zdd_b])}
