"""The paper layer (railsusp_nb.paper): its printed numbers, every hypothesis checked against an independent
construction, the experiments on its claims and the ledger."""

import math

import numpy as np
import pytest
import sympy as sp
from scipy import optimize

from railsusp_nb import (G_STANDARD, MK3, NotStableError, RandomTrack, Skyhook, close_loop, frequency_response, modes,
                         paper, quarter_car, ride_quality, rms_from_psd, simulate, stability_limit, stationary_rms,
                         time_grid)
from railsusp_nb.symbolic import errata

TRACK = RandomTrack(2.5e-7, 31.0)
PLANT = quarter_car(MK3)


# --- open loop -------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("c_sky", [1e3, 30e3, 50e3, 1e6])
def test_open_loop_force_is_c_sky_times_the_passive_body_velocity(c_sky):
    """Ideal law: f = -c zd_v,passive, so sigma_f = c sigma(zd_v) of the passive plant exactly. The two sides are
    Lyapunov solutions of different systems (10 and 5 track-relative states), each sigma good to ½ κ n eps (κ =
    2 ‖PQ‖_* ‖A‖/σ², the Gramians' condition, test_control; the quadratic forms do not cancel): κ = 3.3e2 for the
    plant, 3.8e2–2.7e3 for the open loop (largest at 1 MN·s/m), so the two are within 3.2e-12."""
    sigma_v = stationary_rms(PLANT, TRACK, ("zd_v",))["zd_v"]
    rms = stationary_rms(paper.open_loop(MK3, Skyhook(c_sky, fc=None)), TRACK, ("f_act",))
    assert rms["f_act"] == pytest.approx(c_sky * sigma_v, rel=4e-12)


def test_practical_open_loop_force_is_c_sky_times_the_filtered_passive_velocity():
    """Practical law: sigma_f = c sigma(v_hat passive). Reference: the estimate output of a zero-gain closed loop
    (the filter hanging on the passive plant), built by close_loop, independently. The same bound as above: the
    filter's two states and slower time scale raise κ to 1.3e3 for the zero-gain loop and 7.4e2–9.4e2 for the open
    ones, so the two are within 2.3e-12."""
    sigma_est = stationary_rms(close_loop(PLANT, Skyhook(0.0, fc=0.1, zeta=0.7)), TRACK, ("zd_v_est",))["zd_v_est"]
    forces = [paper.open_loop_ride_quality(MK3, Skyhook(c, fc=0.1, zeta=0.7), TRACK).total.force
              for c in (30e3, 40e3, 50e3)]
    for c, f in zip((30e3, 40e3, 50e3), forces):
        assert f == pytest.approx(c * sigma_est, rel=3e-12)


def test_open_loop_responses_to_the_force_alone_are_exactly_linear_in_c_sky():
    rides = {c: paper.open_loop_ride_quality(MK3, Skyhook(c), TRACK) for c in (20e3, 40e3)}
    lo, hi = rides[20e3], rides[40e3]
    # the force-only response doubles with c: two solves of 12-state open loops that differ in the gain's block,
    # each σ good to ½ κ n eps + ½ (2n+1) u F (κ = 2 ‖PQ‖_* ‖A‖/σ² ≤ 2.7e3, F ≤ 5.9e2 for the acceleration, whose
    # passive and forced parts cancel in the Schur basis; test_control): within 7.3e-12
    for name in ("acc", "defl", "force"):
        assert getattr(hi.force_only, name) == pytest.approx(2 * getattr(lo.force_only, name), rel=8e-12)
    # the total is not proportional (the passive part stays): this is what tells open from closed loops
    assert hi.total.acc != pytest.approx(2 * lo.total.acc, rel=0.05)
    # the passive copy is the passive vehicle (1e-10: Lyapunov solves of different sizes)
    passive = ride_quality(MK3, None, TRACK)
    assert lo.passive.acc == pytest.approx(passive.acc, rel=1e-10)
    assert lo.passive.defl == pytest.approx(passive.defl, rel=1e-10) and lo.passive.force == 0.0


def test_open_loop_cascade_equals_the_product_of_transfer_functions():
    """Force alone: zdd_v/zd_t = [zdd_v/f_act](s) * (-c) * [zd_v/zd_t](s) of the passive plant. Both sides are
    complex linear solves near lightly damped poles; 1e-8 leaves room for their conditioning (~1e-10 seen)."""
    f = np.logspace(-2, 1.5, 40)
    c = 40e3
    cascade = paper.open_loop(MK3, Skyhook(c, fc=None))
    for out in ("zdd_v", "defl"):
        expected = (frequency_response(PLANT, out, "f_act", f) * (-c)
                    * frequency_response(PLANT, "zd_v", "zd_t", f))
        np.testing.assert_allclose(frequency_response(cascade, f"{out}_force", "zd_t", f), expected, rtol=1e-8)
        np.testing.assert_allclose(frequency_response(cascade, f"{out}_passive", "zd_t", f),
                                   frequency_response(PLANT, out, "zd_t", f), rtol=1e-8)


def test_open_loop_refuses_a_non_controller():
    with pytest.raises(TypeError, match="controller"):
        paper.open_loop(MK3, 30e3)
    with pytest.raises(TypeError, match="track"):
        paper.open_loop_ride_quality(MK3, Skyhook(30e3), 2.5e-7)
    with pytest.raises(TypeError, match="params"):
        paper.open_loop("MK3", Skyhook(30e3))


def test_open_loop_is_built_by_the_interconnection_with_a_shared_track_state():
    system = paper.open_loop(MK3, Skyhook(30e3))
    assert system.inputs == () and system.disturbances == ("zd_t",) and dict(system.tracks) == {"zd_t": "z_t"}
    assert system.states.count("z_t") == 1 and "z_v_passive" in system.states
    np.testing.assert_allclose(system.A @ system.lift, 0.0, atol=1e-9)     # lifting everything: an equilibrium
    assert {"zdd_v_force", "defl_force", "zdd_v_passive", "f_act"} <= set(system.outputs)
    assert "f_act_force" not in system.outputs


def test_open_loop_force_at_111_6_reproduces_the_paper_s_forces_of_rows_40_to_50():
    """The finding of notebook 06, pinned: to the printed 3 digits (rounding: half a unit of the last digit)."""
    fast = paper.speed_in_km_h(TRACK)
    assert fast.speed == pytest.approx(111.6, rel=1e-15)
    for row in paper.PAPER_ACTIVE[:3]:
        force = paper.open_loop_ride_quality(MK3, Skyhook(row.c_sky), fast).total.force_kN
        assert abs(force - row.force_kN) <= 0.005, (row.c_sky, force)
    row30 = paper.PAPER_ACTIVE[3]
    assert abs(paper.open_loop_ride_quality(MK3, Skyhook(30e3), fast).total.force_kN - row30.force_kN) > 0.05


# --- mis-signed loop and printed law ---------------------------------------------------------------------------

def test_mis_signed_loop_is_refused_beyond_its_stability_limit():
    limit = stability_limit(MK3, lambda c: paper.MisSignedSkyhook(c, fc=None))
    # independent: the root of the largest real part of the eigenvalues of A + B (+c) e_zdv^T (z_t's 0 removed)
    def growth(c):
        A = PLANT.A + c * np.outer(PLANT.B[:, 0], np.eye(6)[1])
        return np.max(np.linalg.eigvals(A[:5, :5]).real)
    reference = optimize.brentq(growth, 1e3, 1e5, xtol=1e-6)
    assert limit == pytest.approx(reference, rel=1e-6)   # bisection bracket 1e-9, brentq xtol 1e-6 N s/m
    # about the body mode's own damping coefficient, 2 zeta omega m_b (21.5 kN s/m): well below 30 kN s/m
    assert 15e3 < limit < 30e3
    rq = ride_quality(MK3, paper.MisSignedSkyhook(0.9 * limit, fc=None), TRACK)
    assert rq.acc > ride_quality(MK3, None, TRACK).acc           # negative damping makes it worse
    for c in (1.01 * limit, 30e3, 50e3):
        with pytest.raises(NotStableError, match="not asymptotically stable"):
            close_loop(PLANT, paper.MisSignedSkyhook(c, fc=None))


def test_the_variant_laws_default_to_the_practical_law_like_skyhook():
    for law in (paper.MisSignedSkyhook(30e3), paper.PrintedSkyhook(30e3)):
        assert (law.fc, law.zeta) == (Skyhook(30e3).fc, Skyhook(30e3).zeta) == (0.1, 0.7)
    assert paper.MisSignedSkyhook(30e3).realisation().inputs == ("zdd_v",)
    assert paper.PrintedSkyhook(30e3).realisation().inputs == ("zdd_b",)
    assert paper.PrintedSkyhook(30e3, fc=None).realisation().inputs == ("zd_b",)


def test_mis_signed_and_printed_laws_are_the_skyhook_with_sign_or_sensor_changed():
    k = paper.MisSignedSkyhook(30e3, fc=None).realisation()
    assert k.D[0, 0] == 30e3 and k.inputs == ("zd_v",) and k.outputs == ("f_act",)
    np.testing.assert_array_equal(k.D, -Skyhook(30e3, fc=None).realisation().D)
    practical = paper.MisSignedSkyhook(30e3, fc=0.1).realisation()
    sky = Skyhook(30e3, fc=0.1).realisation()
    # only the force row changes sign; the velocity estimate is the same
    f = sky.output_index("f_act")
    np.testing.assert_array_equal(practical.C[f], -sky.C[f])
    np.testing.assert_array_equal(np.delete(practical.C, f, axis=0), np.delete(sky.C, f, axis=0))
    np.testing.assert_array_equal(practical.A, sky.A)
    # the printed law f = -c zd_b: -c/m_b on the body row, +c/m_t on the bogie row, bogie-velocity column
    c = 40e3
    closed = close_loop(PLANT, paper.PrintedSkyhook(c, fc=None))
    expected = PLANT.A.copy()
    expected[1, 4] -= c / MK3.m_b
    expected[4, 4] += c / MK3.m_t
    np.testing.assert_allclose(closed.A, expected, rtol=1e-14, atol=1e-12)
    # read literally, the printed law makes the acceleration rise with the gain, faster than proportionally
    acc = [ride_quality(MK3, paper.PrintedSkyhook(g, fc=None), TRACK).acc for g in (30e3, 40e3, 50e3)]
    assert acc[0] < acc[1] < acc[2] and acc[2] / 50e3 > acc[0] / 30e3
    with pytest.raises(ValueError, match="c_sky"):
        paper.MisSignedSkyhook(-1.0)
    with pytest.raises(ValueError, match="fc"):
        paper.PrintedSkyhook(1e4, fc=0.0)
    with pytest.raises(TypeError, match="c_sky"):
        paper.PrintedSkyhook("4e4")


# --- printed eq. (1) -------------------------------------------------------------------------------------------

def test_printed_eq1_row_is_errata_s_transcription_of_the_paper():
    printed = errata.printed_equations()["eq. (1)"].rhs
    symbols = [errata.z_v, errata.zd_v, errata.z_mp, errata.z_b, errata.zd_b, errata.z_t]
    coefficients, _ = sp.linear_eq_to_matrix([printed], symbols)
    values = {getattr(errata, n): getattr(MK3, n) for n in ("k_sz", "k_rz", "c_rz")}
    expected = np.array([float(x.subs(values)) for x in coefficients], dtype=float)
    model = paper.printed_eq1_model(MK3)
    # one closed formula evaluated twice, in IEEE arithmetic alone (no BLAS): the package's one division against
    # SymPy's product with the rounded 1/c_rz, at most 3 roundings of u = 1.1e-16 (the sum k_sz − k_rz is exact)
    np.testing.assert_allclose(model.A[2], expected, rtol=1e-15)
    # everything else is the derived model
    others = [i for i in range(6) if i != 2]
    np.testing.assert_array_equal(model.A[others], PLANT.A[others])
    np.testing.assert_array_equal(model.C, PLANT.C)


def test_lifted_equilibrium_is_rigid_for_the_derived_model_only():
    np.testing.assert_allclose(paper.lifted_equilibrium(PLANT), [1, 0, 1, 1, 0, 1], atol=1e-12)
    lifted = paper.lifted_equilibrium(paper.printed_eq1_model(MK3))
    # by hand (k_az = 0): the bogie sits on the rail, the body on the mid-point, and the printed row gives
    # z_mp = k_rz / (k_sz - 2 k_rz)
    z_mp = MK3.k_rz / (MK3.k_sz - 2 * MK3.k_rz)
    np.testing.assert_allclose(lifted, [z_mp, 0, z_mp, 1, 0, 1], rtol=1e-12, atol=1e-12)
    with pytest.raises(ValueError, match="not an equilibrium"):
        stationary_rms(paper.printed_eq1_model(MK3), TRACK)
    with pytest.raises(TypeError, match="system"):
        paper.lifted_equilibrium(MK3)
    with pytest.raises(ValueError, match="one track state"):
        paper.lifted_equilibrium(Skyhook(30e3).realisation())


def test_rms_about_the_lifted_equilibrium_equals_stationary_rms_for_the_derived_model():
    ours = stationary_rms(PLANT, TRACK, lift=paper.lifted_equilibrium(PLANT))
    reference = stationary_rms(PLANT, TRACK)
    assert set(ours) == set(reference)
    for name, value in reference.items():
        assert ours[name] == pytest.approx(value, rel=1e-10), name   # same Lyapunov equation, same e


def test_printed_eq1_acceleration_is_stationary_and_its_deflection_is_not():
    model = paper.printed_eq1_model(MK3)
    lift = paper.lifted_equilibrium(model)
    rms = stationary_rms(model, TRACK, "zdd_v", lift=lift)
    # independent: the PSD integral (quadrature converged to 1e-10; 1e-6 covers the split-interval tails)
    by_psd = rms_from_psd(model, TRACK, "zdd_v", lift=paper.lifted_equilibrium(model))
    assert rms["zdd_v"] == pytest.approx(by_psd["zdd_v"], rel=1e-6)
    assert 100 * rms["zdd_v"] / G_STANDARD != pytest.approx(paper.PAPER_PASSIVE.acc_pct_g, rel=0.1)
    with pytest.raises(ValueError, match="random walk"):
        stationary_rms(model, TRACK, "defl", lift=lift)


def test_an_unstable_loop_about_the_lifted_equilibrium_is_not_stable_error():
    """The audit reports an unstable loop as NotStableError, like the core."""
    from railsusp_nb.core.systems import feedback

    model = paper.printed_eq1_model(MK3)
    unstable = feedback(model, paper.MisSignedSkyhook(1e5, fc=None).realisation())
    with pytest.raises(NotStableError, match="not asymptotically stable"):
        stationary_rms(unstable, TRACK, "zdd_v", lift=paper.lifted_equilibrium(unstable))


def test_printed_eq1_simulated_deflection_grows_with_the_run_length():
    """Ensemble of 8 seeds at 5 ms (the model's fastest mode allows 12.7 ms). The mean square of one random walk
    over a run has a coefficient of variation of about 1.15, so 8 runs leave ~20 % scatter in the r.m.s.: the
    bounds (a factor 4 in duration must give more than 1.4 x the r.m.s.; within 0.6-1.6 x the leading-term
    expectation) are more than two standard deviations wide. The derived model stays at its stationary value."""
    drift = paper.printed_eq1_drift(MK3, TRACK, durations=(50.0, 200.0, 800.0), dt=5e-3)
    for shorter, longer in zip(drift, drift[1:]):
        assert longer.rms > 1.4 * shorter.rms
        assert longer.expected == pytest.approx(2 * shorter.expected, rel=1e-12)   # sqrt(4)
    for d in drift:
        assert 0.6 < d.rms / d.expected < 1.6 and len(d.per_seed) == 8
        assert d.rms > 2 * 1e-3 * paper.PAPER_PASSIVE.defl_mm           # far past 55.2 mm already at 50 s
    t = time_grid(800.0, 5e-3)
    derived = simulate(PLANT, t, TRACK.sample_velocity(t, seed=1))["defl"]
    assert np.sqrt(np.mean(derived**2)) < 2 * stationary_rms(PLANT, TRACK, ("defl",))["defl"]
    with pytest.raises(ValueError, match="durations"):
        paper.printed_eq1_drift(MK3, TRACK, durations=(200.0, 50.0))
    with pytest.raises(ValueError, match="seeds"):
        paper.printed_eq1_drift(MK3, TRACK, seeds=())


# --- the paper's numbers ---------------------------------------------------------------------------------------

def test_table3_row_30_is_off_the_linear_trend_of_the_other_rows():
    trend = {c.column: c for c in paper.table3_trend()}
    # rows 40, 45, 50 are collinear to the printed digits, so the line is exact arithmetic (1e-9)
    assert trend["acc_pct_g"].predicted == pytest.approx(1.327, abs=1e-9)
    assert trend["defl_mm"].predicted == pytest.approx(14.9, abs=1e-9)
    assert trend["force_kN"].predicted == pytest.approx(2.01, abs=1e-9)
    assert trend["acc_pct_g"].ratio == pytest.approx(1.501 / 1.327, rel=1e-12)
    # ... and proportional to c_sky: value / c_sky constant within the rounding of the last printed digit
    assert all(c.spread < 2e-3 for c in trend.values())
    assert all(c.ratio > 1.03 for c in trend.values())
    with pytest.raises(ValueError, match="check_gain"):
        paper.table3_trend(check_gain=60e3)
    with pytest.raises(ValueError, match="fit_gains"):
        paper.table3_trend(fit_gains=(40e3,))


def test_acc_defl_frequency_of_a_sinusoid_and_of_the_paper_s_rows():
    w = 2 * math.pi * 0.47
    assert paper.acc_defl_frequency_hz(w**2 * 0.01, 0.01) == pytest.approx(0.47, rel=1e-14)
    for row in paper.PAPER_ACTIVE[:3]:   # the active rows look like the body mode (0.471 Hz damped)
        f = paper.acc_defl_frequency_hz(row.acc_pct_g * G_STANDARD / 100, row.defl_mm / 1e3)
        assert f == pytest.approx(0.47, abs=0.005)
    with pytest.raises(ValueError, match="defl"):
        paper.acc_defl_frequency_hz(1.0, 0.0)


def test_optimum_gain_is_far_above_the_paper_s_30_kN_s_per_m():
    best = paper.optimum_gain(MK3, fc=0.1, zeta=0.7, track=TRACK)
    assert best.c_sky > 10 * 30e3 and best.c_sky < best.limit
    # a local minimum: 5 % either side is worse; and the loop is refused just above its limit
    for c in (0.95 * best.c_sky, 1.05 * best.c_sky, 30e3):
        assert ride_quality(MK3, Skyhook(c), TRACK).acc > best.ride.acc
    with pytest.raises(ValueError, match="not asymptotically stable"):
        close_loop(PLANT, Skyhook(1.01 * best.limit))
    defl = paper.optimum_gain(MK3, track=TRACK, criterion="defl")
    assert 30e3 < defl.c_sky < 0.5 * best.c_sky
    with pytest.raises(ValueError, match="criterion"):
        paper.optimum_gain(criterion="force")


@pytest.mark.parametrize("c_range", [5e6, (1e3,), (1e3, "5e6"), (math.nan, 5e6)])
def test_optimum_gain_refuses_a_range_that_is_not_two_gains(c_range):
    with pytest.raises((TypeError, ValueError), match="c_range"):
        paper.optimum_gain(c_range=c_range)


def test_step_test_follows_the_track_to_6_cm():
    step = paper.step_test(MK3)
    assert step.rise == pytest.approx(0.06, rel=1e-12)               # 300 held samples of 0.2 m/s x 1 ms
    # still ringing after 19 s with an amplitude of ~0.5 mm (notebook 02): the mean is within 1 mm
    assert step.z_v == pytest.approx(0.06, abs=1e-3) and step.z_b == pytest.approx(0.06, abs=1e-3)
    assert step.late_acc < 0.01 * step.peak_acc and step.peak_z_v > 0.06
    with pytest.raises(ValueError, match="duration"):
        paper.step_test(MK3, duration=5.0)
    with pytest.raises(TypeError, match="params"):
        paper.step_test("MK3")


def test_gradient_test_self_zeroing_filter_removes_the_steady_deflection():
    ideal = paper.gradient_test(MK3, Skyhook(30e3, fc=None))
    practical = paper.gradient_test(MK3, Skyhook(30e3))
    k_static = 1 / (1 / MK3.k_sz + 1 / MK3.k_rz)
    # settled after 57 s: the body mode (3.5 s) has decayed to ~1e-7 of its start
    assert ideal.defl == pytest.approx(-30e3 * 0.31 / k_static, rel=1e-4)
    assert abs(practical.defl) < 1e-4 and abs(practical.force) < 10.0    # < 0.1 mm and < 10 N
    assert ideal.ramp == pytest.approx(1.55, rel=1e-12)
    with pytest.raises(ValueError, match="duration"):
        paper.gradient_test(MK3, None, duration=5.0)
    with pytest.raises(TypeError, match="controller"):
        paper.gradient_test(MK3, 30e3)


# --- the ledger --------------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def ledger():
    return paper.claims()


def test_claims_use_every_label_and_are_filled_in(ledger):
    assert {c.label for c in ledger} == set(paper.LABELS)   # every kind occurs
    assert all(c.item and c.paper and c.ours and c.note for c in ledger)
    assert not any("nan" in c.ours.lower() or "np.float" in c.ours for c in ledger)
    with pytest.raises(ValueError, match="label"):
        paper.Claim(item="x", paper="y", ours="z", label="Guessed", note="")


def test_claims_cover_table_3_s_twelve_numbers_and_table_2(ledger):
    table3 = [c for c in ledger if c.item.startswith("Table 3, c_sky")]
    rows = paper.PAPER_ACTIVE
    printed = ({f"{r.acc_pct_g:.3f} %g" for r in rows} | {f"{r.defl_mm:.1f} mm" for r in rows}
               | {f"{r.force_kN:.2f} kN" for r in rows})
    assert len(table3) == 12 and {c.paper for c in table3} == printed
    table2 = {c.paper for c in ledger if c.item.startswith("Table 2")}
    assert {"2.284 %g", "55.2 mm"} <= table2
    table4 = {c.item for c in ledger if c.item.startswith("Table 4")}
    assert {f"Table 4: {n}" for n in MK3.as_dict()} | {"Table 4: m_mp"} == table4


def test_claims_cover_the_paper_s_named_items(ledger):
    text = " ".join(c.item for c in ledger)
    for needle in ("eq. (1)", "eq. (2)", "eq. (3)", "eq. (5)", "eq. (9)", "eq. (10)", "skyhook law", "Non-linear",
                   "speed", "gradient", "acceleration limit", "roughness factor", "cut-off", "damping ratio",
                   "best outcome", "Fig. 3", "Figs. 5-6", "m_mp", "reduces"):
        assert needle in text, needle


def test_claims_ours_are_computed_not_hard_coded(ledger):
    by_item = {c.item: c for c in ledger}
    passive = ride_quality(MK3, None, TRACK)
    assert by_item["Table 2: passive acceleration"].ours == f"{passive.acc_pct_g:.3f} %g"
    q50 = ride_quality(MK3, Skyhook(50e3), TRACK)
    assert by_item["Table 3, c_sky = 50: force"].ours == f"{q50.force_kN:.3f} kN"
    # a different track changes the random-track numbers: they are computed at call time
    other = {c.item: c for c in paper.claims(track=RandomTrack(2.5e-7, 40.0))}
    assert other["Table 2: passive acceleration"].ours != by_item["Table 2: passive acceleration"].ours



def test_claims_refuse_the_wrong_kind_of_object():
    with pytest.raises(TypeError, match="track"):
        paper.claims(MK3, 31.0)


def test_the_ledger_quotes_the_practical_law_s_stability_limit(ledger):
    by_item = {c.item: c for c in ledger}
    limit = stability_limit(MK3, lambda c: Skyhook(c, fc=0.1, zeta=0.7))
    assert f"({limit / 1e3:.0f} kN s/m)" in by_item["§3, Fig. 11: c_sky = 30 gives the best outcome"].note


@pytest.mark.parametrize("speed", [41.0, 60.0, 150.0])
def test_the_km_h_hypothesis_is_defined_up_to_the_track_models_range(speed):
    """speed_in_km_h multiplies the speed by 3.6; above 150/3.6 m/s that leaves the track model's range, and the
    hypothesis says so, naming the speed and the valid range (not a speed the caller never gave)."""
    track = RandomTrack(2.5e-7, speed)
    if 3.6 * speed <= 150.0:
        assert paper.speed_in_km_h(track).velocity_psd == pytest.approx(3.6 * track.velocity_psd, rel=1e-15)
    else:
        with pytest.raises(ValueError, match=r"track.speed = .*km/h hypothesis.*speed <= 41.7 m/s"):
            paper.speed_in_km_h(track)

def test_table4_is_printed_once_and_the_ledger_quotes_it(ledger):
    by_item = {c.item: c for c in ledger}
    for name, value in MK3.as_dict().items():
        assert paper.PAPER_TABLE4[name] == value                        # our parameters are the paper's
        assert by_item[f"Table 4: {name}"].paper.startswith(f"{value:.0f} ")
    assert set(paper.PAPER_TABLE4) == set(MK3.as_dict()) | {"m_mp"}
    assert by_item["Table 4: m_mp"].paper == f"{paper.PAPER_TABLE4['m_mp']:.0f} kg"
    P = paper.PAPER_OPERATING_POINT
    assert by_item["§2: speed"].paper == f"{P.speed:g} m/s" and by_item["§3: high-pass cut-off"].paper == f"{P.fc:g} Hz"
    assert by_item["§2: track roughness factor A_r"].paper == "2.5 x 10^7"   # as printed (the misprint)


def test_the_ledger_compares_the_reductions_at_30_and_50_with_the_paper_s_own_tables(ledger):
    """The paper's Table 3 at 30 kN s/m is 34 % below its Table 2 in acceleration, more than our 27 %; only its
    50 kN s/m row (-3 %) reduces less. The ledger must say both, from the printed numbers."""
    by_item = {c.item: c for c in ledger}
    passive = ride_quality(MK3, None, TRACK)
    for row in paper.PAPER_ACTIVE:
        if row.c_sky not in (30e3, 50e3):
            continue
        claim = by_item[f"Abstract, Conclusion: active reduces acc. and defl. ({row.c_sky / 1e3:.0f})"]
        theirs = 100 * (row.acc_pct_g / paper.PAPER_PASSIVE.acc_pct_g - 1)
        ours = 100 * (ride_quality(MK3, Skyhook(row.c_sky), TRACK).acc / passive.acc - 1)
        assert f"the paper's own Tables 2-3 give {theirs:+.0f} % acc" in claim.note
        assert claim.ours.startswith(f"{ours:+.0f} % acc")
        assert (theirs < ours) == (row.c_sky == 30e3)                   # the paper reduces more at 30, less at 50


def test_the_ledger_s_actuator_rows_are_notebook_07_s_lag(ledger):
    by_item = {c.item: c for c in ledger}
    assert "notebook 07 adds a first-order actuator lag" in by_item["§1: ideal actuator, infinite bandwidth"].note
    real = by_item["Conclusion: real actuators degrade the ride"]
    ideal = ride_quality(MK3, Skyhook(30e3, fc=0.1, zeta=0.7), TRACK)
    # independent of the ledger's construction: the lag as a state-space block in series, closed by close_loop
    lagged = {hz: stationary_rms(close_loop(PLANT, Skyhook(30e3, fc=0.1, zeta=0.7, actuator_hz=hz)), TRACK,
                                 ("zdd_v",))["zdd_v"] for hz in (1.0, 10.0)}
    assert real.ours == (f"{100 * (lagged[1.0] / ideal.acc - 1):+.1f} % acc at 1 Hz, "
                         f"{100 * (lagged[10.0] / ideal.acc - 1):+.1f} % at 10 Hz")
    assert lagged[1.0] > lagged[10.0] > ideal.acc and "notebook 07" in real.note


def test_the_ledger_s_butterworth_and_ringing_notes_are_computed(ledger):
    by_item = {c.item: c for c in ledger}
    practical = ride_quality(MK3, Skyhook(30e3, fc=0.1, zeta=0.7), TRACK)
    butterworth = ride_quality(MK3, Skyhook(30e3, fc=0.1, zeta=1 / math.sqrt(2)), TRACK)
    assert f"by {100 * (butterworth.acc / practical.acc - 1):+.2f} %" in by_item[
        "§3: filter damping ratio ('Butterworth')"].note
    body = next(m for m in modes(PLANT) if m.owner == "z_v")
    tau = 1 / (body.damping * 2 * math.pi * body.natural_hz)        # the envelope of the ringing body mode
    assert f"envelope time constant {tau:.1f} s" in by_item["§2, Fig. 4: body acceleration falls to zero"].note
