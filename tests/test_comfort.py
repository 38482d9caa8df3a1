"""Comfort weightings (railsusp_nb.core.comfort): the filters against the standards' tabulated factors, the weighted
r.m.s. by covariance analysis against the PSD integral and a seeded time simulation, Sperling's W_z, the
continuous-comfort series, and refusals of bad input."""

import math

import numpy as np
import pytest
from scipy import integrate

from railsusp_nb import (MK3, RandomTrack, Skyhook, close_loop, modes, output_psd, quarter_car, ride_quality, simulate,
                         stationary_rms, time_grid)
from railsusp_nb.core.comfort import (ISO_2631_1_TABLE_3, ISO_8041_AT_100_RAD_S, WEIGHTINGS, comfort_series,
                                      sperling_gain, sperling_index, sperling_index_from_psd, weight_signal,
                                      weighted_rms, weighted_system, weighting_filter, weighting_gain)

TRACK = RandomTrack(2.5e-7, 31.0)
PLANT = quarter_car(MK3)
SYSTEMS = {
    "passive": PLANT,
    "practical skyhook": close_loop(PLANT, Skyhook(30e3, fc=0.1, zeta=0.7)),
    "skyhook, 5 Hz actuator": close_loop(PLANT, Skyhook(30e3, fc=0.1, zeta=0.7, actuator_hz=5.0)),
}

# ISO 2631-1:1997 Table 3, at the nominal one-third-octave frequencies 0.5 ... 80 Hz, three significant figures
# (as transcribed in public repositories, e.g. the "vdv" and "ISO 2631 filter" scripts found by code search).
NOMINAL = [0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5,
           40.0, 50.0, 63.0, 80.0]
TABLE_WK = [0.418, 0.459, 0.477, 0.482, 0.484, 0.494, 0.531, 0.631, 0.804, 0.967, 1.039, 1.054, 1.036, 0.988, 0.902,
            0.768, 0.636, 0.513, 0.405, 0.314, 0.246, 0.186, 0.132]
TABLE_WD = [0.853, 0.944, 0.992, 1.011, 1.008, 0.968, 0.890, 0.776, 0.642, 0.512, 0.409, 0.323, 0.253, None, 0.161,
            0.125, 0.100, 0.0800, 0.0632, 0.0494, 0.0388, 0.0295, 0.0211]


def _unit(value: float) -> float:
    """One unit in the third significant figure of a tabulated factor."""
    return 10.0 ** (math.floor(math.log10(value)) - 2)


@pytest.mark.parametrize("name, table", [("Wk", TABLE_WK), ("Wd", TABLE_WD)])
def test_weightings_match_iso_2631_1_table_3(name, table):
    """Tolerance: one unit of the table's third significant figure — half a unit for its rounding, the other half
    for the table having been computed from parameters printed to two decimals (Q₁ = 0.71 for 1/√2, as ISO 8041's
    note on ISO 2631 says); every entry but one is within 0.7 units. W_k carries the ISO form of the upward step
    (H_s(∞) = 1, K = 1), so this also checks that convention. The W_d entry at 10 Hz is left out: the public
    transcriptions disagree (0.212 and 0.201), and the filter gives 0.2017, i.e. the 0.201–0.202 of the second."""
    for f, expected in zip(NOMINAL, table):
        if expected is None:
            continue
        got = float(weighting_gain(name, f))
        assert abs(got - expected) <= _unit(expected), (name, f, got, expected)
    # the package's copy (plotted in notebook 07) is this table
    frequencies, factors = ISO_2631_1_TABLE_3[name]
    assert list(zip(frequencies, factors)) == [(f, x) for f, x in zip(NOMINAL, table) if x is not None]


def test_iso_8041_reference_values_at_100_rad_per_s():
    """ISO 8041's reference values at 100 rad/s (15.915 Hz), to the four figures quoted: W_b (ISO 2631-4) 0.8126,
    W_d 0.1261 — half a unit of the fourth figure."""
    f = 100.0 / (2 * math.pi)
    assert abs(weighting_gain("Wb_ISO", f) - 0.8126) <= 0.5e-4
    assert abs(weighting_gain("Wd", f) - 0.1261) <= 0.5e-4
    assert dict(ISO_8041_AT_100_RAD_S) == {"Wb_ISO": 0.8126, "Wd": 0.1261}


def test_en_12299_wb_is_comfpy_s_analog_prototype():
    """EN 12299's W_b (Q₄ 0.63, Q₅ = Q₆ 0.8, K 0.4 with the step H_s(0) = 1) rebuilt from polynomials exactly as
    comfpy's ``Wb`` writes them before its bilinear transform: an independent construction of the same curve."""
    w = 2 * np.pi * np.array([0.4, 100.0, 16.0, 16.0, 2.5, 4.0])
    q1, q4, q5, q6, k = 1 / np.sqrt(2), 0.63, 0.8, 0.8, 0.4
    num = np.convolve(np.convolve([0, 0, w[1] ** 2], [1, 0, 0]),
                      np.convolve([0, w[3] ** 2 / w[2], w[3] ** 2], [k / w[4] ** 2, k / (q5 * w[4]), k]))
    den = np.convolve(np.convolve([1, w[1] / q1, w[1] ** 2], [1, w[0] / q1, w[0] ** 2]),
                      np.convolve([1, w[3] / q4, w[3] ** 2], [1 / w[5] ** 2, 1 / (q6 * w[5]), 1]))
    f = np.logspace(-1, 2.5, 60)
    s = 2j * np.pi * f
    np.testing.assert_allclose(weighting_gain("Wb", f), np.abs(np.polyval(num, s) / np.polyval(den, s)), rtol=1e-10)


def test_the_two_wb_differ_by_their_q_s_only_and_the_gain_conventions_are_one_curve():
    """EN 12299's and ISO 2631-4's W_b differ by under 5 % up to 3 Hz, 8 % up to 10 Hz, 14 % up to 30 Hz."""
    for (low, high), bound in {(0.5, 3.0): 0.05, (3.0, 10.0): 0.08, (10.0, 30.0): 0.14}.items():
        f = np.linspace(low, high, 200)
        ratio = weighting_gain("Wb", f) / weighting_gain("Wb_ISO", f)
        assert np.all(np.abs(ratio - 1) < bound), (low, high, np.abs(ratio - 1).max())
    # EN 12299's K = 0.4 (step 1 at low frequency) is ISO 8041's 1.024 (step 1 at high frequency): 0.4 (f6/f5)²
    en, iso = WEIGHTINGS["Wb"], WEIGHTINGS["Wb_ISO"]
    assert en.step_unity == "low" and iso.step_unity == "high"
    assert en.K * (en.f6 / en.f5) ** 2 == pytest.approx(iso.K, rel=1e-12)
    # the plateau: W_b is about 0.4 from 0.8 to 1.6 Hz and about 1.05 at its peak
    assert np.all(np.abs(weighting_gain("Wb", [0.8, 1.0, 1.25, 1.6]) - 0.4) < 0.02)
    assert weighting_gain("Wb", np.logspace(0, 1.5, 200)).max() == pytest.approx(1.056, abs=0.01)


@pytest.mark.parametrize("name", ["Wb", "Wb_ISO", "Wd", "Wk", "sperling"])
def test_state_space_realisation_has_the_weighting_s_frequency_response(name):
    A, B, C, D = weighting_filter(name)
    f = np.logspace(-2, 3, 80)
    s = 2j * np.pi * f
    response = np.array([(C @ np.linalg.solve(x * np.eye(A.shape[0]) - A, B) + D)[0, 0] for x in s])
    np.testing.assert_allclose(np.abs(response), weighting_gain(name, f), rtol=1e-10)
    assert D[0, 0] == 0.0 and np.all(np.linalg.eigvals(A).real < 0)          # strictly proper and stable
    assert not A.flags.writeable                                             # cached: shared, read-only


def test_weighting_gain_keeps_the_shape_of_its_argument():
    assert weighting_gain("Wb", 4.0).shape == ()
    assert weighting_gain("Wd", np.ones((3, 2))).shape == (3, 2)
    assert float(weighting_gain("Wb", 0.0)) == 0.0                        # the band-limiting high pass


def test_sperling_b_is_the_fit_of_sperling_s_frequency_factor():
    """B(f) = (0.896¹⁰ F(f)/f)^(1/3) with Sperling's vertical factor F = 0.325 f² (0.5–5.9 Hz), 400/f² (5.9–20 Hz):
    the rational fit follows it within 4 % from 1 to 10 Hz away from the corner of the piecewise F at 5.9 Hz, which
    the smooth fit rounds off (8 % there); a typo in any of its constants would not."""
    f = np.linspace(1.0, 10.0, 901)
    factor = np.where(f < 5.9, 0.325 * f**2, 400.0 / f**2)
    error = np.abs(sperling_gain(f) / (0.896**10 * factor / f) ** (1 / 3) - 1)
    assert error[np.abs(f - 5.9) > 0.5].max() < 0.04 and error.max() < 0.085


def test_sperling_index_of_one_tone_is_sperling_s_formula():
    """One sinusoid of amplitude â [cm/s²] at f: W_z = (â B(f))^0.3. As a PSD: mean square â²/2 in one bin."""
    f0, amplitude = 4.0, 30.0                                    # Hz, cm/s²
    grid = np.array([f0 - 0.5, f0, f0 + 0.5])
    psd = np.array([0.0, (amplitude / 100) ** 2 / 2 / 0.5, 0.0])  # (m/s²)²/Hz: the trapezoid integrates to â²/2
    expected = (amplitude * float(sperling_gain(f0))) ** 0.3
    assert sperling_index_from_psd(grid, psd) == pytest.approx(expected, rel=1e-12)


def _quad_weighted(system, name, output="zdd_v"):
    """∫₀^∞ |W(f)|² S_y(f) df by adaptive quadrature, split at every mode and at the weighting's corners."""
    corners = {0.4, 2.0, 2.37, 2.5, 3.35, 4.0, 12.5, 16.0, 100.0}
    splits = sorted({0.0, *(m.natural_hz for m in modes(system) if m.natural_hz > 0), *corners})

    def integrand(f):
        x = np.array([max(f, 1e-12)])
        return float(weighting_gain(name, x)[0] ** 2 * output_psd(system, TRACK, output, x)[0])

    total = sum(integrate.quad(integrand, a, b, limit=400, epsabs=0.0, epsrel=1e-10)[0]
                for a, b in zip(splits, splits[1:]))
    total += integrate.quad(integrand, splits[-1], np.inf, limit=400, epsabs=0.0, epsrel=1e-10)[0]
    return math.sqrt(total)


@pytest.mark.parametrize("system_name", list(SYSTEMS))
@pytest.mark.parametrize("name", ["Wb", "Wd", "sperling"])
def test_weighted_rms_by_covariance_equals_the_weighted_psd_integral(system_name, name):
    """Independent of the realisation: the quadrature uses |W| stage by stage and the unweighted output PSD."""
    system = SYSTEMS[system_name]
    assert weighted_rms(system, TRACK, name) == pytest.approx(_quad_weighted(system, name), rel=1e-4)


def test_sperling_index_by_covariance_equals_the_psd_form():
    system = SYSTEMS["practical skyhook"]
    f = np.linspace(0.0, 200.0, 200001)                                     # 1 mHz bins; B falls as 4/f
    psd = output_psd(system, TRACK, "zdd_v", np.maximum(f, 1e-9))
    assert sperling_index(system, TRACK) == pytest.approx(sperling_index_from_psd(f, psd), rel=1e-4)


def test_ride_quality_weighted_is_the_covariance_of_the_series_connection():
    for controller in (None, Skyhook(30e3), Skyhook(30e3, actuator_hz=5.0)):
        plain = ride_quality(MK3, controller, TRACK)
        weighted = ride_quality(MK3, controller, TRACK, weighting="Wb")
        system = PLANT if controller is None else close_loop(PLANT, controller)
        assert plain.weighting is None and weighted.weighting == "Wb"
        assert weighted.acc == pytest.approx(weighted_rms(system, TRACK, "Wb"), rel=1e-12)
        assert weighted.acc < plain.acc                     # W_b <= 1.06 everywhere and ~0.4 at the body mode
        # the filter does not feed back: deflection and force are the unweighted ones. For a Skyhook the unweighted
        # figure comes from ride_quality's affine fast path and the weighted call solves the closed loop: two solves
        # of one loop, apart by the first-order bound of test_control's fast-path test (½ κ n eps each, κ = 2 ‖PQ‖_*
        # ‖A‖/σ², plus the extrapolation A0 + c dA): 1.4e-12 and 1.9e-12 without the actuator, 5.8e-12 and 5.6e-12
        # with the 5 Hz one (κ = 3.0e3, 3.1e3 beside its force state)
        assert weighted.defl == pytest.approx(plain.defl, rel=6e-12)
        assert weighted.force == pytest.approx(plain.force, rel=6e-12)
        if controller is None:
            assert weighted.defl == plain.defl and weighted.force == plain.force


def test_weighted_system_is_an_ordinary_model_with_one_more_output():
    closed = SYSTEMS["practical skyhook"]
    weighted = weighted_system(closed, "Wb")
    assert weighted.outputs == closed.outputs + ("zdd_v_Wb",)
    assert weighted.states[: len(closed.states)] == closed.states and len(weighted.states) == len(closed.states) + 8
    same = stationary_rms(weighted, TRACK, ("zdd_v", "defl"))
    before = stationary_rms(closed, TRACK, ("zdd_v", "defl"))
    for name in same:      # a larger Lyapunov solve of the same covariances: equal to its round-off
        assert same[name] == pytest.approx(before[name], rel=1e-7)
    # the filter's modes are named after it, the vehicle's keep their names
    labels = {m.label for m in modes(weighted)}
    assert "Wb weighting filter" in labels and "vehicle body" in labels
    with pytest.raises(ValueError, match="once"):
        weighted_system(weighted, "Wb")


def test_weighted_rms_equals_the_weighted_time_simulation():
    """The W_b-weighted body acceleration of the practical skyhook, simulated exactly (zero-order hold of the track)
    on 1200 s of seeded track at 2 kHz (the 100 Hz band limit needs dt <= 1 ms; 0.5 ms keeps clear of that bound),
    the first 100 s discarded. Tolerance as in test_stationary: 4 batch-means standard errors (30 batches of
    ~37 s, each many body time constants long) plus 1e-3 for the held white noise.

    Then the continuous-comfort route on the same sample: the *unweighted* simulated z̈_v filtered by
    :func:`weight_signal` (its samples joined by the quintic spline instead of the track held) gives the same weighted
    signal to within 0.2 % r.m.s., and the mean of the 5 s mean squares is the mean square of the record."""
    system = weighted_system(SYSTEMS["practical skyhook"], "Wb")
    exact = stationary_rms(system, TRACK, ("zdd_v_Wb",))["zdd_v_Wb"]
    dt = 5e-4
    t = time_grid(1200.0, dt)
    r = simulate(system, t, TRACK.sample_velocity(t, seed=7))
    keep = t >= 100.0
    y = r["zdd_v_Wb"][keep]
    batches = (y[: y.size // 30 * 30] ** 2).reshape(30, -1).mean(axis=1)
    rms = math.sqrt(batches.mean())
    stderr = batches.std(ddof=1) / math.sqrt(batches.size) / (2 * rms)
    assert abs(rms - exact) <= 4 * stderr + 1e-3 * exact, (rms, exact, stderr)

    again = weight_signal(r["zdd_v"], t, "Wb")[keep]
    assert math.sqrt(np.mean(again**2)) == pytest.approx(math.sqrt(np.mean(y**2)), rel=2e-3)
    series = comfort_series(r["zdd_v"][keep], t[keep], "Wb")      # its filter starts anew at t = 100 s
    fresh = weight_signal(r["zdd_v"][keep], t[keep], "Wb")
    full = series.rms.size * round(5.0 / dt)
    assert np.mean(series.rms**2) == pytest.approx(np.mean(fresh[:full] ** 2), rel=1e-12)
    assert series.window == 5.0 and series.t[0] == pytest.approx(t[keep][0] + 5.0)


def test_comfort_series_of_a_response_and_of_a_tone():
    t = time_grid(60.0, 1e-3)
    tone = 0.5 * np.sin(2 * np.pi * 6.3 * t)                   # m/s² amplitude at 6.3 Hz
    series = comfort_series(tone, t, "Wb")
    assert series.rms.size == 12 and series.weighting == "Wb"
    # after the start-up transient every 5 s window holds the tone's weighted r.m.s.
    expected = 0.5 / math.sqrt(2) * float(weighting_gain("Wb", 6.3))
    np.testing.assert_allclose(series.rms[2:], expected, rtol=2e-3)
    np.testing.assert_allclose(series.rms_pct_g, 100 * series.rms / 9.80665)
    response = simulate(PLANT, t, TRACK.sample_velocity(t, seed=1))
    from_response = comfort_series(response)
    np.testing.assert_array_equal(from_response.rms, comfort_series(response["zdd_v"], t).rms)


@pytest.mark.parametrize("call, match", [
    (lambda: weighting_gain("Wx", 1.0), "weighting"),
    (lambda: weighting_gain("Wb", -1.0), "f_hz"),
    (lambda: weighting_gain("Wb", [1.0, math.nan]), "f_hz"),
    (lambda: weighting_gain("Wb", math.inf), "f_hz"),
    (lambda: weighting_filter("ISO"), "weighting"),
    (lambda: ride_quality(MK3, None, TRACK, weighting="nope"), "weighting"),
    (lambda: weighted_system(PLANT, "Wb", output="nope"), "output"),
    (lambda: sperling_index_from_psd([1.0, 0.5], [1.0, 1.0]), "increasing"),
    (lambda: sperling_index_from_psd([0.5, 1.0], [1.0, -1.0]), "psd"),
    (lambda: weight_signal(np.zeros(11), np.linspace(0, 0.2, 11)), "a sample rate of 50 Hz"),
    (lambda: comfort_series(np.zeros(1001), time_grid(1.0, 1e-3)), "shorter than one window"),
    (lambda: comfort_series(np.zeros(20001), time_grid(20.0, 1e-3), window=5.0005), "whole number"),
    (lambda: comfort_series(np.zeros(20001), time_grid(20.0, 1e-3), window=0.0), "window"),
])
def test_bad_input_is_refused(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize("call, match", [
    (lambda: comfort_series(np.zeros(20001)), "t is required"),
    (lambda: weighting_gain(5, 1.0), "weighting"),
    (lambda: weighting_filter(None), "weighting"),
    (lambda: weighted_system("system", "Wb"), "system"),
    (lambda: weighted_system(PLANT, 5), "weighting"),
    (lambda: weighted_rms("system", TRACK), "system"),
    (lambda: weighted_rms(PLANT, 2.5e-7), "track"),
    (lambda: weighted_rms(PLANT, TRACK, 5), "weighting"),
    (lambda: sperling_index(MK3, TRACK), "system"),
    (lambda: sperling_index(PLANT, "track"), "track"),
    (lambda: ride_quality(MK3, None, TRACK, weighting=5), "weighting"),
    (lambda: comfort_series(np.zeros(20001), time_grid(20.0, 1e-3), window="5"), "window"),
    (lambda: comfort_series(np.zeros(20001), time_grid(20.0, 1e-3), weighting=5), "weighting"),
])
def test_the_wrong_kind_of_object_is_a_type_error(call, match):
    """weighted_rms given the wrong kind of object is a TypeError naming the parameter."""
    with pytest.raises(TypeError, match=match):
        call()


@pytest.mark.parametrize("name", ["Wb", "Wb_ISO", "Wd", "Wk", "sperling"])
def test_weighting_gain_is_a_number_at_any_valid_frequency(name):
    """f_hz is valid when finite and >= 0; the gain must then be a number (every weighting falls at least as
    1/f above its band, so it tends to 0), never NaN."""
    f = np.array([1e3, 1e6, 1e50, 1e100, 1e200, 1e300])
    gain = weighting_gain(name, f)
    assert np.all(np.isfinite(gain)) and np.all(np.diff(gain) <= 0) and gain[-1] < 1e-3
