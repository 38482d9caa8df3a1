"""The comfort weightings on sampled signals (weight_signal, railsusp_nb.core.systems.hold, .sample_rate, .weighting_error):
the weighted r.m.s. of seeded band-limited signals at 100, 200, 500 and 1000 Hz against the analog filter (exact by
FFT), the lag gone, the gain within 1 % up to 0.3·fs, the recursion against independent routes (a plain state-space
loop, an ODE solver driven by scipy's spline, scipy's bilinear discretisation, the zero-order-hold engine of
simulate), and refusals."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate, interpolate, ndimage, signal

import railsusp_nb as rs
from railsusp_nb.core.comfort import BAND_LOW_HZ, F_TOP_RATIO, sampled, weighting_error as we, weighting_filter
from railsusp_nb.core.systems import zoh_filter

RATES = (100.0, 200.0, 500.0, 1000.0)
TRACK = rs.RandomTrack(2.5e-7, 31.0)
PLANT = rs.quarter_car(rs.MK3)


def analog(weighting: str, f: np.ndarray) -> np.ndarray:
    """W(j2πf), complex, from the filter's state space (its magnitude is ``weighting_gain``: checked below)."""
    A, B, C, _ = weighting_filter(weighting)
    s = 2j * np.pi * np.asarray(f, dtype=float)
    x = np.linalg.solve(s[:, None, None] * np.eye(A.shape[0]) - A, np.broadcast_to(B, (s.size, *B.shape)))
    return (C @ x)[:, 0, 0]


def periodic_signal(fs: float, seconds: float, psd, seed: int, top_hz: float | None = None
                    ) -> tuple[np.ndarray, np.ndarray]:
    """A periodic, band-limited Gaussian signal with the one-sided PSD ``psd`` (random phases; nothing at 0 Hz, at
    Nyquist or above ``top_hz``), and its spectrum (rfft)."""
    n = round(seconds * fs)
    f = np.fft.rfftfreq(n, 1 / fs)
    rng = np.random.default_rng(seed)
    amplitude = np.zeros(f.size)
    inside = (f > 0) & (f < fs / 2) & (f <= (top_hz if top_hz is not None else fs))
    amplitude[inside] = np.sqrt(psd(f[inside]) * fs * n / 2)
    spectrum = amplitude * np.exp(2j * np.pi * rng.random(f.size))
    return np.fft.irfft(spectrum, n), spectrum


def steady_weighted(x: np.ndarray, fs: float, weighting: str, hold: str = sampled.CHOSEN_HOLD) -> np.ndarray:
    """The weighted periodic signal in steady state: four periods filtered, the third kept (the slowest transient,
    e^{-1.78 t}, is below 1e-30 after two 20 s periods; the fourth keeps the spline's mirrored end away, whose
    influence decays as 0.43^n samples)."""
    return rs.weight_signal(np.tile(x, 4), fs=fs, weighting=weighting, hold=hold)[2 * x.size: 3 * x.size]


def exact_weighted(spectrum: np.ndarray, n: int, fs: float, weighting: str) -> np.ndarray:
    """The analog filter applied to the band-limited periodic signal, sampled: its gain on every Fourier term."""
    f = np.fft.rfftfreq(n, 1 / fs)
    return np.fft.irfft(analog(weighting, np.maximum(f, 1e-12)) * spectrum, n)


def body_psd(f: np.ndarray) -> np.ndarray:
    return rs.output_psd(PLANT, TRACK, "zdd_v", f)


def rms(a: np.ndarray) -> float:
    return math.sqrt(float(np.mean(a**2)))


def fractional_lag(y: np.ndarray, reference: np.ndarray) -> float:
    """The lag [samples] at which the cross-correlation of the periodic sequences ``y`` and ``reference`` peaks,
    at fractional lags through the cross-spectrum (band-limited interpolation): a grid of 0.0005 samples over ±1
    sample, then one of 1e-6 samples around its best point. Positive: ``y`` lags ``reference``."""
    cross = np.fft.rfft(y) * np.conj(np.fft.rfft(reference))
    k = np.arange(cross.size) / y.size                  # cycles per sample

    def best(lags: np.ndarray) -> float:
        corr = np.concatenate([(cross[None, :] * np.exp(2j * np.pi * chunk[:, None] * k[None, :])).real.sum(axis=1)
                               for chunk in np.array_split(lags, max(1, lags.size // 100))])
        return float(lags[int(np.argmax(corr))])

    coarse = best(np.linspace(-1.0, 1.0, 4001))
    return best(np.linspace(coarse - 1e-3, coarse + 1e-3, 2001))


def test_the_analog_reference_is_the_package_gain():
    f = np.array(we.THIRD_OCTAVES_HZ)
    for weighting in ("Wb", "Wd"):
        np.testing.assert_allclose(np.abs(analog(weighting, f)), rs.weighting_gain(weighting, f), rtol=1e-12)


# --- the weighted r.m.s. and the lag (the issue's "done when") ----------------------------------------------------

@pytest.mark.parametrize("fs", RATES)
@pytest.mark.parametrize("weighting", ["Wb", "Wd"])
def test_weighted_rms_of_body_acceleration_matches_the_analog_filter(fs, weighting):
    """A seeded band-limited signal with the MK III body-acceleration spectrum, weighted from its samples: its r.m.s.
    equals the analog filter's on the same signal (exact, by FFT) within 0.1 %. Bound: with g = |H_d/W|,
    rms_d²/rms² − 1 is the W-weighted mean of g² − 1; below 20 Hz |g − 1| < 3e-4 at 100 Hz (the gain table), above
    20 Hz 0 <= g <= 1 and the band holds < 7e-4 of the weighted mean square (W_b; less for W_d), so
    |rms_d/rms − 1| < 7e-4; higher rates are tighter (observed <= 5e-6). The zero-order hold (weight_signal's
    discretisation) is outside this tolerance at 100 Hz (−0.3 %)."""
    x, spectrum = periodic_signal(fs, 20.0, body_psd, seed=2)
    exact = rms(exact_weighted(spectrum, x.size, fs, weighting))
    assert rms(steady_weighted(x, fs, weighting)) == pytest.approx(exact, rel=1e-3)
    if fs == 100.0 and weighting == "Wb":
        assert rms(steady_weighted(x, fs, weighting, "zero-order hold")) != pytest.approx(exact, rel=1e-3)


@pytest.mark.parametrize("fs", RATES)
def test_weighted_rms_of_a_flat_spectrum_in_the_evaluated_band(fs):
    """A flat spectrum filling the evaluated band (0 … 0.3 fs): the gain error is within 1 % there, so the r.m.s.
    is within 1 % (observed <= 0.05 %). The zero-order hold misses it at 100 and 200 Hz (−2.1 %, −2.6 % for W_b)."""
    top = rs.evaluated_band(fs)[1]
    for weighting in ("Wb", "Wd"):
        x, spectrum = periodic_signal(fs, 20.0, np.ones_like, seed=3, top_hz=top)
        exact = rms(exact_weighted(spectrum, x.size, fs, weighting))
        assert rms(steady_weighted(x, fs, weighting)) == pytest.approx(exact, rel=1e-2)
        if fs <= 200.0 and weighting == "Wb":
            assert rms(steady_weighted(x, fs, weighting, "zero-order hold")) != pytest.approx(exact, rel=1e-2)


@pytest.mark.parametrize("fs", RATES)
def test_the_lag_is_gone(fs):
    """Cross-correlation of the weighted body acceleration with the exact analog weighting of the same signal: its
    peak lies within 1e-3 samples of zero lag for the spline (observed <= 4e-5), at half a sample for the
    zero-order hold (the lag the spline removes; 0.495–0.501 observed)."""
    x, spectrum = periodic_signal(fs, 20.0, body_psd, seed=4)
    exact = exact_weighted(spectrum, x.size, fs, "Wb")
    assert abs(fractional_lag(steady_weighted(x, fs, "Wb"), exact)) < 1e-3
    assert fractional_lag(steady_weighted(x, fs, "Wb", "zero-order hold"), exact) == pytest.approx(0.5, abs=0.02)


# --- the discretisation's frequency response ----------------------------------------------------------------------

@pytest.mark.parametrize("fs", RATES)
@pytest.mark.parametrize("weighting", ["Wb", "Wd"])
def test_time_filter_is_exact_for_its_discretisation(fs, weighting):
    """The recursion (Schur form) reproduces the discretisation's own frequency response on every Fourier term of a
    periodic signal, to the round-off of both routes over the filter's memory (the 0.4 Hz high pass, fs/1.78
    samples): the recursion's (n + 6 taps) eps per step through Σ_k |C Φ^k| (≤ 1.1e3), at most 4.0e-12 of the
    peak; the frequency response's n eps κ(zI − Φ) (κ ≤ 1.3e3) on terms summing to 6.6 times the peak, at most
    1.5e-11 (both at 1 kHz): 2e-11 of the peak."""
    x, spectrum = periodic_signal(fs, 20.0, body_psd, seed=1)
    f = np.fft.rfftfreq(x.size, 1 / fs)
    response = np.zeros(f.size, dtype=complex)
    response[1:] = we.discrete_response(weighting, f[1:], fs)        # the signal holds nothing at 0 Hz
    expected = np.fft.irfft(response * spectrum, x.size)
    y = steady_weighted(x, fs, weighting)
    assert np.max(np.abs(y - expected)) <= 2e-11 * np.max(np.abs(expected))


@pytest.mark.parametrize("fs", (100.0, 200.0, 500.0, 1000.0, 5000.0))
def test_gain_within_one_percent_up_to_the_band_top(fs):
    """The rule behind ``evaluated_band``: the quintic spline's gain is within 1 % of the analog gain from 0.4 Hz to
    0.3·fs, for W_b and W_d and the package's other weightings (W_b of ISO 2631-4, W_k, Sperling's B), at the
    common rates and well above them (worst observed: 0.89 %, Sperling's B); within 0.2 % up to 0.25·fs for
    W_b and W_d (the module docstring's claim)."""
    f = np.linspace(BAND_LOW_HZ, F_TOP_RATIO * fs, 3000)
    for weighting in ("Wb", "Wd", "Wb_ISO", "Wk", "sperling"):
        assert np.max(np.abs(we.gain_error(weighting, f, fs))) < 0.01, weighting
    quarter = np.linspace(BAND_LOW_HZ, 0.25 * fs, 3000)
    for weighting in ("Wb", "Wd"):
        assert np.max(np.abs(we.gain_error(weighting, quarter, fs))) < 0.002, weighting
    assert rs.evaluated_band(fs) == (0.4, min(80.0, 0.3 * fs))


def test_bilinear_map_equals_scipys_bilinear_discretisation_and_warps_as_the_issue_says():
    """The bilinear row of the comparison is the response of scipy's ``cont2discrete(method="bilinear")`` of the same
    state space (to 1e-9), and its W_b gain error at 32 Hz sampled at 200 Hz is the issue's −8.8 % (−8.76 %)."""
    fs = 200.0
    A, B, C, D = weighting_filter("Wb")
    Ad, Bd, Cd, Dd, _ = signal.cont2discrete((A, B, C, D), 1 / fs, method="bilinear")
    f = np.array([0.5, 4.0, 16.0, 32.0, 63.0])
    z = np.exp(2j * np.pi * f / fs)
    scipy_response = np.array([(Cd @ np.linalg.solve(zk * np.eye(A.shape[0]) - Ad, Bd) + Dd)[0, 0] for zk in z])
    np.testing.assert_allclose(we.discrete_response("Wb", f, fs, "bilinear"), scipy_response, rtol=1e-9)
    assert we.gain_error("Wb", [32.0], fs, "bilinear")[0] == pytest.approx(-0.0876, abs=5e-4)


def test_gain_error_table():
    """The table: entries stop below each rate's fs/2; the quintic spline is within 1 % in the band evaluated and
    lags less than 1e-3 samples there; the zero-order hold lags half a sample at every rate (0.47–0.51 samples over
    the band evaluated; its gain and phase errors grow towards 0.3·fs) and loses 2.4 % at 16 Hz at 100 Hz."""
    quintic = rs.gain_error_table("Wb")
    assert quintic.rates == RATES and quintic.f_hz[0] == 0.5 and quintic.f_hz[-1] == 80.0
    assert [quintic.error[fs].size for fs in RATES] == [20, 23, 23, 23]
    for fs in RATES:
        band = quintic.f_hz[: quintic.delay[fs].size] <= quintic.band_top[fs]
        assert quintic.worst_in_band(fs) < 0.01 and np.max(np.abs(quintic.delay[fs][band])) < 1e-3
    held = rs.gain_error_table("Wb", method="zero-order hold")
    sixteen = list(held.f_hz).index(16.0)
    assert held.error[100.0][sixteen] == pytest.approx(-0.0237, abs=5e-4)
    for fs in RATES:
        band = held.f_hz[: held.delay[fs].size] <= held.band_top[fs]
        np.testing.assert_allclose(held.delay[fs][band], 0.5, atol=0.04)
    with pytest.raises(ValueError, match="not a rate of this table"):
        quintic.worst_in_band(300.0)


# --- the recursion against independent routes ---------------------------------------------------------------------

def test_recursion_against_a_plain_state_space_loop_near_z_equal_1():
    """At 10 kHz the 0.4 Hz poles sit at |z| = 0.99982: the Schur-form recursion equals the plain state-space loop
    x ← Φ x + Σⱼ Γⱼ c[k + j] on the spline's coefficients (scipy's prefilter, mirror ends) to 1e-10 of the peak."""
    fs = 10_000.0
    rng = np.random.default_rng(5)
    u = np.cumsum(rng.normal(size=20_000)) * 1e-2
    y = rs.weight_signal(u, fs=fs, weighting="Wb")
    held = sampled.held_weighting("Wb", 1 / fs, "quintic spline")
    A, B, C, phi, gamma = held.A, held.B, held.C, held.phi, held.gamma
    c = ndimage.spline_filter1d(u, order=5, mode="mirror")
    padded = np.concatenate([c[2:0:-1], c, c[-2:-5:-1]])             # c[-k] = c[k], c[n-1+k] = c[n-1-k]
    x = -np.linalg.solve(A, B[:, 0]) * u[0]
    ref = np.empty(u.size)
    for k in range(u.size):
        ref[k] = C[0] @ x
        x = phi @ x + gamma @ padded[k: k + 6]
    assert np.max(np.abs(y - ref)) <= 1e-10 * np.max(np.abs(ref))


def test_the_discretisation_is_the_analog_filter_driven_by_the_spline():
    """The claim behind "exact": y[k] is the analog filter's output at t_k when its input is the interpolating
    quintic spline through the samples. Independent route: scipy's ``make_interp_spline`` (k = 5, its own end
    conditions) as the input of the analog state equation, integrated by DOP853 (rtol 1e-11). The signal starts
    with 0.5 s of zeros (both start at rest; the two splines' different end conditions decay as 0.43^n away from
    the ends); compared over the interior, to 1e-8 of the peak (the integrator's tolerance)."""
    fs = 200.0
    rng = np.random.default_rng(6)
    u = np.concatenate([np.zeros(100), np.cumsum(rng.normal(size=500)) * 0.05])
    t = np.arange(u.size) / fs
    y = rs.weight_signal(u, fs=fs, weighting="Wb")
    spline = interpolate.make_interp_spline(t, u, k=5)
    A, B, C, _ = weighting_filter("Wb")
    solution = integrate.solve_ivp(lambda s, x: A @ x + B[:, 0] * spline(s), (0.0, t[-1]), np.zeros(A.shape[0]),
                                   method="DOP853", t_eval=t, rtol=1e-11, atol=1e-14, max_step=1 / fs)
    ref = C[0] @ solution.y
    inner = slice(0, u.size - 40)
    assert np.max(np.abs(y[inner] - ref[inner])) <= 1e-8 * np.max(np.abs(ref))


def test_zero_order_hold_variant_equals_the_engine_of_simulate():
    """With the zero-order hold the generic discretisation (the hold's matrix exponential, its start in the steady
    state) is the exact zero-order-hold recursion of ``railsusp_nb.simulate`` (:func:`railsusp_nb.core.systems.response.
    zoh_filter`: its own discretisation, from rest; weight_signal's method before the spline; 1 kHz, a signal starting
    at 0 so that both start at rest): equal to 1e-11 of the peak (rounding of two discretisations)."""
    t = rs.time_grid(10.0, 1e-3)
    a = np.sin(2 * np.pi * 3.0 * t) + 0.3 * np.random.default_rng(7).normal(size=t.size)
    a[0] = 0.0
    ours = rs.weight_signal(a, t, "Wb", hold="zero-order hold")
    A, B, C, D = weighting_filter("Wb")
    held = zoh_filter(A, B[:, 0], C, a, 1e-3)[0] + D[0, 0] * a
    assert np.max(np.abs(ours - held)) <= 1e-11 * np.max(np.abs(held))


def test_an_offset_causes_no_start_up_transient():
    """A constant 1 g (gravity on a vertical sensor) weights to zero from the first sample: the filter starts in
    the steady state of the first sample (to 1e-12 m/s²)."""
    y = rs.weight_signal(np.full(2000, rs.G_STANDARD), fs=200.0, weighting="Wb")
    assert np.max(np.abs(y)) < 1e-12


def test_fs_and_t_give_the_same_weighting():
    t = 3.0 + np.arange(1000) / 250.0
    a = np.random.default_rng(8).normal(size=t.size)
    np.testing.assert_array_equal(rs.weight_signal(a, t, "Wd"), rs.weight_signal(a, fs=250.0, weighting="Wd"))


@pytest.mark.parametrize("call, error, match", [
    (lambda: rs.weight_signal(np.zeros(100), fs=50.0), ValueError, r"fs = 50.0 Hz is below .* >= 100 Hz"),
    (lambda: rs.weight_signal(np.zeros(100), fs=float("nan")), ValueError, "fs = nan is not finite"),
    (lambda: rs.weight_signal(np.zeros(100), fs="200"), TypeError, "fs = '200' is not a real number"),
    (lambda: rs.weight_signal(np.zeros(100)), TypeError, "fs or t is required"),
    (lambda: rs.weight_signal(np.zeros(100), fs=200.0, t=np.arange(100) / 200), ValueError, "not both"),
    (lambda: rs.weight_signal(np.zeros(100), np.arange(100) / 50), ValueError, r"dt = 0.02 s, a sample rate of 50 Hz"),
    (lambda: rs.weight_signal(np.zeros(100), np.arange(99) / 200), ValueError, "shape of t"),
    (lambda: rs.weight_signal(np.r_[np.zeros(50), np.nan], fs=200.0), ValueError, "acc holds nan"),
    (lambda: rs.weight_signal(np.zeros(5), fs=200.0), ValueError, "at least 8"),
    (lambda: rs.weight_signal(np.zeros((10, 2)), fs=200.0), ValueError, "acc has shape"),
    (lambda: rs.weight_signal("acc", fs=200.0), TypeError, "acc"),
    (lambda: rs.weight_signal(np.zeros(100), fs=200.0, weighting="Wx"), ValueError, "weighting = 'Wx'"),
    (lambda: rs.weight_signal(np.zeros(100), fs=200.0, hold="spline"), ValueError, "hold = 'spline'"),
    (lambda: rs.weight_signal(np.zeros(100), fs=200.0, hold=5), TypeError, "hold = 5"),
    (lambda: we.discrete_response("Wb", [150.0], 200.0), ValueError, "above fs/2"),
    (lambda: we.discrete_response("Wb", [0.0], 200.0), ValueError, "f_hz"),
    (lambda: we.discrete_response("Wb", [10.0], 200.0, "tustin"), ValueError, "method = 'tustin'"),
    (lambda: we.discrete_response("Wb", [10.0], 200.0, None), TypeError, "method = None"),
    (lambda: rs.gain_error_table(rates=(50.0,)), ValueError, r"rates\[0\] = 50.0 Hz is below"),
    (lambda: rs.gain_error_table(rates=()), ValueError, "rates is empty"),
    (lambda: rs.gain_error_table(rates=200.0), TypeError, "rates"),
    (lambda: rs.gain_error_table(f_hz=[2.0, 1.0]), ValueError, "f_hz must increase"),
    (lambda: rs.evaluated_band(99.0), ValueError, "fs = 99.0 Hz is below"),
])
def test_bad_input_to_the_weighting_is_refused(call, error, match):
    with pytest.raises(error, match=match):
        call()
