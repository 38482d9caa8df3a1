"""The ledger of the audit: every number and claim of the paper next to what the package computes for it now
(notebook 06), each labelled by what our value rests on."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.control import Skyhook, close_loop
from ..core.design import RideQuality, ride_quality, stability_limit
from ..core.random import stationary_rms
from ..core.systems import LinearModel, modes, simulate
from ..core.units import in_pct_g
from ..core.vehicle import MK3, RandomTrack, VehicleParams, quarter_car, step_velocity, time_grid
from .experiments import GradientResult, budget_best_gain, gradient_test, optimum_gain, step_test
from .hypotheses import (MisSignedSkyhook, PrintedSkyhook, checked_track, lifted_equilibrium, open_loop_ride_quality,
                         printed_eq1_drift, printed_eq1_model, speed_in_km_h)
from .printed import (PAPER_ACTIVE, PAPER_OPERATING_POINT as P, PAPER_PASSIVE, PAPER_ROUGHNESS_AS_PRINTED, PAPER_TABLE4,
                      table3_trend)

__all__ = ["LABELS", "Claim", "claims"]

#: The labels of :class:`Claim`: what our value rests on.
#:
#: * ``Paper`` — the paper's value or statement, used as given (an input) or only reported (not computable);
#: * ``Derived`` — follows from the derivation or an exact analysis that needs nothing beyond the paper's inputs
#:   (symbolic checks, eigenvalues, stability limits, arithmetic on the paper's own numbers);
#: * ``Assumed`` — rests on an assumption the paper does not state (the track spectrum convention, the reading of
#:   the roughness factor): every random-track r.m.s.;
#: * ``Simulated`` — comes from a time simulation (step, gradient, the printed eq. (1) drift).
LABELS = ("Paper", "Derived", "Assumed", "Simulated")


@dataclass(frozen=True)
class Claim:
    """One number or claim of the paper and what we find: ``item`` (where in the paper), ``paper`` (as printed),
    ``ours`` (computed by the package when :func:`claims` is called, fixed precision), ``label`` (one of
    :data:`LABELS`: what ``ours`` rests on) and ``note`` (the verdict or the reason)."""

    item: str
    paper: str
    ours: str
    label: str
    note: str

    def __post_init__(self) -> None:
        if self.label not in LABELS:
            raise ValueError(f"label = {self.label!r} is not a valid label; valid: {LABELS}")


def _pct(q: RideQuality) -> str:
    return f"{q.acc_pct_g:.3f} %g"


def _mm(q: RideQuality) -> str:
    return f"{q.defl_mm:.2f} mm"


def _kN(q: RideQuality) -> str:
    return f"{q.force_kN:.3f} kN"


def _table4_unit(name: str) -> str:
    """The unit of a Table 4 parameter by its name: masses ``m_*``, stiffnesses ``k_*``, dampings ``c_*``."""
    return {"m": "kg", "k": "N/m", "c": "N s/m"}[name[0]]


def _scientific(x: float, times: str = "e") -> str:
    """``x`` in short scientific notation, 2.5e7 or 2.5e-7 (no sign or leading zero in the exponent); ``times``
    joins mantissa and exponent (" x 10^" gives 2.5 x 10^7)."""
    mantissa, exponent = f"{x:.1e}".split("e")
    return f"{mantissa}{times}{int(exponent)}"


def _zero(x: float, decimals: int) -> float:
    """``x`` rounded for display, with −0.0 turned into 0.0 (a settled value of round-off size has either sign)."""
    return round(x, decimals) + 0.0


def claims(params: VehicleParams = MK3, track: RandomTrack = RandomTrack()) -> list[Claim]:
    """Every number and claim of the paper, in the paper's order, with what the package computes for it now
    (``ours``, fixed precision) and a verdict or reason (``note``). ``track`` is our assumed random track
    (notebook 03); the km/h hypothesis is :func:`speed_in_km_h` of it. Imports SymPy (the errata); takes a few
    seconds (symbolic checks, step and gradient simulations, the printed eq. (1) runs)."""
    from ..symbolic import errata  # SymPy: only when the ledger is asked for

    track = checked_track(track)
    fast = speed_in_km_h(track)
    plant = quarter_car(params)
    confirmed = {e.label: e.confirmed for e in errata.errata()}
    agrees = {key: residual == 0 for key, residual in errata.agreeing_equations().items()}
    # what more than one section quotes, computed once
    gradient = {"ideal": gradient_test(params, Skyhook(30e3, fc=None)),
                "practical": gradient_test(params, Skyhook(30e3))}
    passive = ride_quality(params, None, track)
    practical30 = ride_quality(params, Skyhook(30e3, fc=P.fc, zeta=P.zeta), track)
    return [
        *_introduction_claims(plant),
        *_model_claims(params, plant, confirmed, agrees),
        *_step_test_claims(params, plant),
        *_operating_point_claims(track, fast, gradient),
        *_random_track_claims(params, track, fast, passive),
        *_control_law_claims(params, track, confirmed, gradient, practical30),
        *_table3_claims(params, track, fast),
        *_conclusions_claims(params, plant, track, passive, practical30),
    ]


def _misprint(confirmed: dict[str, bool], key: str) -> str:
    """The verdict on the printed equation ``key`` (an erratum's label) of the symbolic checks."""
    return "misprint (proven)" if confirmed[key] else "NOT a misprint"


def _introduction_claims(plant: LinearModel) -> list[Claim]:
    """The abstract, the keywords and the introduction."""
    t = time_grid(20.0, 1e-3)
    one = simulate(plant, t, step_velocity(t, height=0.2))
    two = simulate(plant, t, step_velocity(t, height=0.4))
    linear = all(np.max(np.abs(two[n] - 2 * one[n])) <= 1e-9 * np.max(np.abs(two[n])) for n in ("z_v", "zdd_v"))
    return [
        Claim("Keywords: 'Non-linear system'", "non-linear", "linear" if linear else "NOT linear", "Simulated",
              "doubling the step input doubles the response (to 1e-9): the model, like the paper's eqs. (1)-(10), is "
              "linear; §2 names non-linearities (air spring, damper blow-off, bump stops) but models none"),
        Claim("§1: TGV POS, CRH380A, ICE 1, MLX01 top speeds", "357/302/155.3-226/561 mph", "not audited", "Paper",
              "historical background, outside the model"),
        Claim("§1: ideal actuator, infinite bandwidth", "assumed", "kept for Tables 2-3", "Paper",
              "f_act enters the model directly, as in the paper; notebook 07 adds a first-order actuator lag of "
              "bandwidth f_a in series after the gain"),
    ]


def _model_claims(p: VehicleParams, plant: LinearModel, confirmed: dict[str, bool],
                  agrees: dict[str, bool]) -> list[Claim]:
    """§2, the model: the mid-point, the printed eqs. (1)-(3), (5), (6), (8) and Table 4."""
    m_mp = PAPER_TABLE4["m_mp"]
    out = [
        Claim("§2: mid-point mass m_mp neglected", f"{m_mp:.0f} kg -> 0", f"massless ({m_mp / p.m_b:.1e} m_b)",
              "Paper", "as the paper: the mid-point is a massless node, z_mp a first-order state (eq. (6))"),
        Claim("§2: change-of-area stiffness k_a(z) = 0", "0", f"k_az = {p.k_az:.0f} N/m", "Paper", "as Table 4"),
        Claim("§2: air-spring force balance", "as printed", "agrees", "Derived",
              "our derived mid-point equation solves it (notebook 01)"),
        Claim("§2: eq. (1), static check", "as printed", _misprint(confirmed, "eq. (1), air-spring mid-point"),
              "Derived", "lifted rigidly at rest the printed z_mp drifts at (3 k_rz - k_sz) z_0 / c_rz; "
              "coefficients of z_v and z_mp wrong"),
        Claim("§2: eq. (1) vs the force balance above it", "as printed",
              _misprint(confirmed, "eq. (1) against the force balance printed just above it"), "Derived",
              "the rearrangement is wrong, the force balance right"),
    ]
    out += [Claim(f"§2: {key}", "as printed", "agrees" if agrees[key] else "differs", "Derived",
                  "printed minus derived = 0 (passive, f_act = 0)") for key in ("eq. (2)", "eq. (3)")]
    outputs8 = [plant.output_index(n) for n in ("z_v", "zd_v", "zdd_v", "zd_b", "z_b", "f_act")]
    out += [
        Claim("§2: 'Eq. (1) to Eq. (2) describes the system'", "eqs. (1)-(2)", "eqs. (1)-(3)", "Derived",
              "the bogie equation (3) is part of the system"),
        Claim("§2: eq. (5) y = cx + Du + G zeta", "G reused",
              "own matrix H" + (" (0 for eq. (8))" if not np.any(plant.H[outputs8]) else ""), "Derived",
              f"G is the {plant.G.shape[0]}x1 input matrix of the states; the outputs need their own H"),
        Claim("§2: eq. (6) state vector", "z_v zd_v z_mp z_b zd_b z_t", " ".join(plant.states), "Derived",
              "same states, same order"),
        Claim("§2: eq. (8) outputs", "z_v zd_v zdd_v zd_b z_b f_act", "same + defl", "Derived",
              "Tables 2-3 report the deflection z_v - z_b, which eq. (8) does not list"),
    ]
    for name in ("m_b", "m_t", "k_az", "k_sz", "k_rz", "c_rz", "k_pz", "c_pz"):
        unit = _table4_unit(name)
        out.append(Claim(f"Table 4: {name}", f"{PAPER_TABLE4[name]:.0f} {unit}", f"{getattr(p, name):.0f} {unit}",
                         "Paper", "used as given (railsusp_nb.MK3)" if getattr(p, name) == PAPER_TABLE4[name] else
                         f"NOT the paper's value (params = {p!r:.60})"))
    out.append(Claim("Table 4: m_mp", f"{m_mp:.0f} kg", "neglected", "Paper", "as the paper's §2"))
    return out


def _step_test_claims(p: VehicleParams, plant: LinearModel) -> list[Claim]:
    """§2, the step test (Figs. 3-6)."""
    step = step_test(p)
    body = next(m for m in modes(plant) if m.owner == "z_v")
    return [
        Claim(f"§2, Fig. 3: pulse {P.step_height:g} m/s x {P.step_duration:g} s", "about 6 cm",
              f"{1e3 * step.rise:.3f} mm", "Simulated",
              f"{1e3 * P.step_height * P.step_duration:.0f} mm exactly: {P.step_duration / 1e-3:.0f} held "
              "samples of 1 ms"),
        Claim("§2, Fig. 4: body acceleration falls to zero", "zero",
              f"{1e3 * step.late_acc:.1f} mm/s^2 at 18-20 s", "Simulated",
              f"confirmed: from a peak of {step.peak_acc:.3f} m/s^2 the lightly damped body mode rings down "
              f"(envelope time constant {1 / (body.damping * 2 * math.pi * body.natural_hz):.1f} s, notebook 02)"),
        Claim("§2, Figs. 5-6: body and bogie follow to 6 cm", "6 cm",
              f"{_zero(1e3 * step.z_v, 2):.2f} / {_zero(1e3 * step.z_b, 2):.2f} mm", "Simulated",
              f"confirmed (body / bogie, mean over 18-20 s); the body overshoots to {1e3 * step.peak_z_v:.1f} mm "
              "first"),
    ]


def _operating_point_claims(track: RandomTrack, fast: RandomTrack,
                            gradient: dict[str, GradientResult]) -> list[Claim]:
    """§2, the operating point: the speed, the gradient and the acceleration limit."""
    return [
        Claim("§2: speed", f"{P.speed:g} m/s", f"{track.speed:.1f} m/s", "Paper",
              f"used; the paper's Table 2 acceleration and Table 3 forces fit V = {fast.speed:.1f} in the track "
              f"spectrum ({track.speed:g} x 3.6: km/h used as m/s)"),
        Claim("§2: gradient", f"{100 * P.gradient:g} %", f"climb rate {P.gradient * P.speed:.2f} m/s", "Paper",
              "used for the gradient transition (notebook 02); the paper shows no result for it"),
        Claim("§2: acceleration limit", f"{P.accel_limit:g} m/s^2", f"ramp of {gradient['ideal'].ramp:.2f} s",
              "Paper", "used for the gradient transition"),
    ]


def _random_track_claims(p: VehicleParams, track: RandomTrack, fast: RandomTrack,
                         passive: RideQuality) -> list[Claim]:
    """§2, the random track and Table 2 (the passive vehicle)."""
    from ..symbolic.errata import track_rms_displacement  # SymPy: only when the ledger is asked for

    passive_fast = ride_quality(p, None, fast)
    eq1 = printed_eq1_model(p)
    K = abs(float(eq1.C[eq1.output_index("defl")] @ lifted_equilibrium(eq1)))
    t_reach = 2.0 * (1e-3 * PAPER_PASSIVE.defl_mm / K) ** 2 / track.intensity
    eq1_acc = stationary_rms(eq1, track, "zdd_v", lift=lifted_equilibrium(eq1))["zdd_v"]
    drift = printed_eq1_drift(p, track, durations=(50.0, 200.0, 800.0))
    return [
        Claim("§2: track roughness factor A_r", _scientific(PAPER_ROUGHNESS_AS_PRINTED, " x 10^"),
              f"{track.A_r:.1e} m", "Assumed",
              f"misprint: {_scientific(PAPER_ROUGHNESS_AS_PRINTED)} m means "
              f"{float(track_rms_displacement(PAPER_ROUGHNESS_AS_PRINTED)):.3g} m r.m.s. track (wavelengths "
              f"1-100 m), {_scientific(P.A_r)} m means {1e3 * float(track_rms_displacement(P.A_r)):.2f} mm"),
        Claim("§2: track spectrum", "not printed", f"(2 pi)^2 A_r V = {track.velocity_psd:.3e}", "Assumed",
              "our convention, one-sided velocity PSD in (m/s)^2/Hz (notebook 03)"),
        Claim("Table 2: passive acceleration", f"{PAPER_PASSIVE.acc_pct_g:.3f} %g", _pct(passive), "Assumed",
              f"not reproduced; V = {fast.speed:.1f} gives {_pct(passive_fast)} "
              f"({100 * abs(passive_fast.acc_pct_g / PAPER_PASSIVE.acc_pct_g - 1):.1f} % off); the printed eq. (1) "
              f"gives {in_pct_g(eq1_acc):.3f} %g"),
        Claim("Table 2: passive deflection", f"{PAPER_PASSIVE.defl_mm:.1f} mm", _mm(passive), "Assumed",
              f"not reproduced; V = {fast.speed:.1f} gives {_mm(passive_fast)}; the printed eq. (1) has no "
              f"stationary value ({len(drift[0].per_seed)} seeded runs: "
              + " / ".join(f"{1e3 * d.rms:.0f}" for d in drift) + " mm over "
              + " / ".join(f"{d.duration:.0f}" for d in drift) + f" s; {PAPER_PASSIVE.defl_mm:.1f} mm is passed "
              f"after about {t_reach:.0f} s)"),
        Claim("Table 2: passive force", "-", "0 (no actuator)", "Derived", "agrees"),
    ]


def _control_law_claims(p: VehicleParams, track: RandomTrack, confirmed: dict[str, bool],
                        gradient: dict[str, GradientResult], practical30: RideQuality) -> list[Claim]:
    """§3, the control law: the skyhook force, its high-pass filter and eqs. (9)-(10)."""
    ideal30 = ride_quality(p, Skyhook(30e3, fc=None), track)
    butter30 = ride_quality(p, Skyhook(30e3, fc=P.fc, zeta=1 / math.sqrt(2)), track)
    return [
        Claim("§3: skyhook force 'proportional to relative velocity'", "relative velocity", "absolute body velocity",
              "Derived", "a force proportional to the relative velocity is a passive damper; skyhook uses the "
              "absolute velocity, as the paper's own Fig. 7 and eq. (9) do"),
        Claim("§3: skyhook law f_act = -c_sky zd_b", "zd_b (bogie)",
              _misprint(confirmed, "skyhook law (§3): ż_b is the bogie velocity"), "Derived",
              "the text says 'absolute velocity of the vehicle body' and eq. (9) uses zd_v: f_act = -c_sky zd_v"),
        Claim("§3: high-pass cut-off", f"{P.fc:g} Hz",
              f"{practical30.acc_pct_g:.3f} vs ideal {ideal30.acc_pct_g:.3f} %g", "Assumed",
              f"used; at 30 kN s/m the filter costs {100 * (practical30.acc / ideal30.acc - 1):.1f} % "
              "of acceleration against the ideal law"),
        Claim("§3: filter damping ratio ('Butterworth')", f"{100 * P.zeta:g} %",
              f"{practical30.acc_pct_g:.3f} vs {butter30.acc_pct_g:.3f} %g", "Assumed",
              f"used; Butterworth is 1/sqrt(2) = {1 / math.sqrt(2):.4f}, which changes the acceleration at 30 kN s/m "
              f"by {100 * (butter30.acc / practical30.acc - 1):+.2f} %"),
        Claim("§3: high-pass filter minimises deflection on deterministic input", "claimed",
              f"{_zero(1e3 * gradient['ideal'].defl, 2):.2f} vs {_zero(1e3 * gradient['practical'].defl, 2):.2f} mm",
              "Simulated", "confirmed: settled deflection on the 1 % gradient at 30 kN s/m, ideal vs practical law; "
              "the self-zeroing filter removes the ideal law's steady force"),
        Claim("§3: eq. (9)", "k_sz k_mp", _misprint(confirmed, "eq. (9), body with skyhook"), "Derived",
              "k_sz k_mp (units N^2/m^2) is meant to be k_sz z_mp; with that, eq. (9) follows"),
        Claim("§3: eq. (10)", "k_sz k_mp", _misprint(confirmed, "eq. (10), bogie with skyhook"), "Derived",
              "as eq. (9); the reaction +c_sky zd_v on the bogie is right"),
    ]


def _table3_claims(p: VehicleParams, track: RandomTrack, fast: RandomTrack) -> list[Claim]:
    """Table 3 (the active vehicle, row by row), its trend with c_sky and Fig. 11's best gain."""
    trend = {c.column: c for c in table3_trend()}
    out = []
    for row in PAPER_ACTIVE:
        closed = ride_quality(p, Skyhook(row.c_sky, fc=0.1, zeta=0.7), track)
        opened = open_loop_ride_quality(p, Skyhook(row.c_sky, fc=0.1, zeta=0.7), fast)
        c = f"c_sky = {row.c_sky / 1e3:.0f}"
        off = row.c_sky == 30e3

        def trend_note(column: str) -> str:
            return f"; {trend[column].ratio:.3f} x the paper's own trend" if off else ""

        match = round(opened.total.force_kN, 2) == row.force_kN
        out += [
            Claim(f"Table 3, {c}: acceleration", f"{row.acc_pct_g:.3f} %g", _pct(closed), "Assumed",
                  f"not reproduced (ours falls with c_sky); open loop at V = {fast.speed:.1f}: force alone "
                  f"{_pct(opened.force_only)}, total {_pct(opened.total)}" + trend_note("acc_pct_g")),
            Claim(f"Table 3, {c}: deflection", f"{row.defl_mm:.1f} mm", _mm(closed), "Assumed",
                  f"not reproduced (ours falls with c_sky); open loop at V = {fast.speed:.1f}: force alone "
                  f"{_mm(opened.force_only)}, total {_mm(opened.total)}" + trend_note("defl_mm")),
            Claim(f"Table 3, {c}: force", f"{row.force_kN:.2f} kN", _kN(closed), "Assumed",
                  f"{'reproduced' if match else 'not reproduced'} by the open-loop practical skyhook force at "
                  f"V = {fast.speed:.1f}: {_kN(opened.total)}" + trend_note("force_kN")),
        ]
    spread = max(trend[k].spread for k in ("acc_pct_g", "defl_mm", "force_kN"))
    limit = stability_limit(p, lambda c: MisSignedSkyhook(c, fc=None))
    as_printed = [ride_quality(p, PrintedSkyhook(row.c_sky, fc=None), track).acc / row.c_sky for row in PAPER_ACTIVE]
    optimum = optimum_gain(p, track=track)
    optimum_d = optimum_gain(p, track=track, criterion="defl")
    budgeted = budget_best_gain(p, track, P.fc, P.zeta)
    return out + [
        Claim("Table 3: rows 40-50 proportional to c_sky", "implied", f"within {100 * spread:.1f} %", "Derived",
              "every column / c_sky is constant to the printed digits: the signature of a response to a force that "
              "is not fed back (open loop); closed-loop r.m.s. are not proportional"),
        Claim("Table 3: row 30 on the trend of rows 40-50", "implied",
              f"acc x{trend['acc_pct_g'].ratio:.2f}, defl x{trend['defl_mm'].ratio:.2f}, force x"
              f"{trend['force_kN'].ratio:.2f}", "Derived",
              f"off the paper's own straight line through rows 40-50, which those rows fit within "
              f"{100 * spread:.1f} %"),
        Claim("Table 3: r.m.s. rise with c_sky", "rise", "fall (closed loop)", "Assumed",
              f"a mis-signed loop f = +c_sky zd_v would rise, but is unstable above {limit / 1e3:.1f} kN s/m, below "
              "all of the paper's gains; the law as printed (bogie velocity) rises too, but not in proportion: "
              f"acc / c_sky varies by {100 * (max(as_printed) / min(as_printed) - 1):.0f} % over the paper's gains"),
        Claim("§3, Fig. 11: c_sky = 30 gives the best outcome", "30 kN s/m",
              f"{budgeted.c_sky_kNs:.0f} kN s/m within the passive budgets", "Derived",
              f"close, by the workbook's design rule (chapters 05, 07): the least acceleration with no more r.m.s. "
              f"deflection and travel than the passive vehicle is at {budgeted.c_sky_kNs:.0f} kN s/m at f_c = "
              f"{P.fc:g} Hz; not as an unconstrained optimum: our r.m.s. acceleration alone falls up to near the "
              f"practical law's stability limit ({optimum.limit / 1e3:.0f} kN s/m), the deflection alone is least at "
              f"{optimum_d.c_sky / 1e3:.0f} kN s/m"),
    ]


def _conclusions_claims(p: VehicleParams, plant: LinearModel, track: RandomTrack, passive: RideQuality,
                        practical30: RideQuality) -> list[Claim]:
    """The time histories (Figs. 12-13), the abstract's and the conclusion's claims."""
    closed30 = close_loop(plant, Skyhook(30e3, fc=0.1, zeta=0.7))
    z_vt = (stationary_rms(plant, track, ("z_vt",))["z_vt"], stationary_rms(closed30, track, ("z_vt",))["z_vt"])
    out = [
        Claim("Figs. 12-13: active acceleration, displacement smaller", "smaller",
              f"{passive.acc_pct_g:.3f} -> {practical30.acc_pct_g:.3f} %g, {1e3 * z_vt[0]:.2f} -> "
              f"{1e3 * z_vt[1]:.2f} mm", "Assumed",
              "supported: the body acceleration and the body displacement relative to the rail both fall, "
              "passive -> 30 kN s/m (the absolute body displacement follows the random-walk track and has no "
              "r.m.s.)"),
    ]
    by_gain = {r.c_sky: r for r in PAPER_ACTIVE}
    for c_sky in (30e3, 50e3):
        q = ride_quality(p, Skyhook(c_sky, fc=P.fc, zeta=P.zeta), track)
        both = q.acc < passive.acc and q.defl < passive.defl
        row = by_gain[c_sky]
        out.append(Claim(
            f"Abstract, Conclusion: active reduces acc. and defl. ({c_sky / 1e3:.0f})", "reduces both",
            f"{100 * (q.acc / passive.acc - 1):+.0f} % acc, {100 * (q.defl / passive.defl - 1):+.0f} % defl",
            "Assumed", ("supported" if both else "not supported") + " by our model (practical skyhook, "
            f"{c_sky / 1e3:.0f} kN s/m, against passive); the paper's own Tables 2-3 give "
            f"{100 * (row.acc_pct_g / PAPER_PASSIVE.acc_pct_g - 1):+.0f} % acc, "
            f"{100 * (row.defl_mm / PAPER_PASSIVE.defl_mm - 1):+.0f} % defl"))
    lagged = {hz: ride_quality(p, Skyhook(30e3, fc=P.fc, zeta=P.zeta, actuator_hz=hz), track) for hz in (10.0, 1.0)}
    out.append(Claim(
        "Conclusion: real actuators degrade the ride", "future work",
        f"{100 * (lagged[1.0].acc / practical30.acc - 1):+.1f} % acc at 1 Hz, "
        f"{100 * (lagged[10.0].acc / practical30.acc - 1):+.1f} % at 10 Hz", "Assumed",
        "confirmed, and small: practical skyhook 30 kN s/m with a first-order actuator lag of bandwidth 1 Hz and "
        "10 Hz against the ideal actuator, unweighted (notebook 07 models the lag from 50 Hz to 1 Hz)"))
    return out
