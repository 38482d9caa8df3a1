"""The analog frequency weightings of ride comfort (EN 12299, ISO 2631, BS 6841, and Sperling's B): their gains, their
filters, a system with a weighting connected to an acceleration output, and its exact weighted r.m.s. by covariance
analysis.

**The weightings** are continuous filters built from the standards' stages (ISO 2631-1:1997 Annex A; ISO 8041;
EN 12299:2009 Annex A; BS 6841:1987), with ω_i = 2π f_i and s the Laplace variable:

* band limiting, a second-order high pass and low pass (Butterworth, Q₁ = Q₂ = 1/√2)

      H_h = s² / (s² + ω₁ s/Q₁ + ω₁²),      H_l = ω₂² / (s² + ω₂ s/Q₂ + ω₂²);

* the acceleration–velocity transition (proportional to acceleration below f₄, to velocity above)

      H_t = (1 + s/ω₃) / (1 + s/(Q₄ ω₄) + s²/ω₄²);

* the upward step (about 6 dB per octave between f₅ and f₆, "proportional to jerk"), in one of two equivalent
  normalisations:

      EN 12299 / BS 6841:  H_s = (1 + s/(Q₅ω₅) + s²/ω₅²) / (1 + s/(Q₆ω₆) + s²/ω₆²)         H_s(0) = 1,
      ISO 2631 / ISO 8041: H_s = (1 + s/(Q₅ω₅) + s²/ω₅²) / (1 + s/(Q₆ω₆) + s²/ω₆²) · (ω₅/ω₆)²   H_s(∞) = 1;

* and a gain K: W = K H_h H_l H_t H_s.

The normalisation and K belong together: EN 12299's and BS 6841's K = 0.4 for W_b multiplies the step that is 1 at
*low* frequency (so W_b ≈ 0.4 from 0.5 to 2 Hz and ≈ 1.0 at 5–8 Hz), while ISO 8041 prints K = 1.024 = 0.4·(4/2.5)²
for the step that is 1 at *high* frequency — the same curve. Mixing them (the ISO step with K = 0.4) would make W_b
2.56 times too small: its peak would be 0.41, against the tabulated ≈ 1.05. Each :class:`Weighting` therefore
records which normalisation its K refers to (``step_unity``), and the tests check both conventions against
tabulated factors (W_k and W_d of ISO 2631-1 Table 3, and ISO 8041's reference values at 100 rad/s).

**Which W_b.** ``"Wb"`` is EN 12299's (Q₄ = 0.63, Q₅ = Q₆ = 0.8): EN 12299 is *the* standard for ride comfort of
railway passengers, its indices (continuous comfort, mean comfort) are defined with this filter, and the workbook's
question is railway comfort. ``"Wb_ISO"`` is the W_b of ISO 2631-4:2001 (Q₄ = 0.55, Q₅ = 0.9, Q₆ = 0.95), which is
BS 6841:1987's W_b as well; the two differ by under 5 % up to 3 Hz (where most of the body's response lives), by
up to 8 % between 3 and 10 Hz and by up to 14 % near 16 Hz. Both are offered so that the difference can be shown,
not argued.

**Sources of the constants** (the standards themselves are not freely available; these are the public copies used):

* EN 12299 W_b and W_d (f₁ 0.4 Hz, f₂ 100 Hz, Q₁ = 1/√2, W_b: f₃ = f₄ = 16 Hz, Q₄ 0.63, f₅ 2.5 Hz, Q₅ 0.8, f₆ 4 Hz,
  Q₆ 0.8, K 0.4 with H_s(0) = 1; W_d: f₃ = f₄ = 2 Hz, Q₄ 0.63, K 1): the EN 12299:2009 filters as implemented in
  ``comfpy`` (github.com/tobias-bettinger/comfpy, ``comfpy/filters.py``, functions ``Wb`` and ``Wd``, whose
  README cites EN 12299:2009).
* ISO 8041's parameter table for W_b (ISO 2631-4), W_d and W_k (ISO 2631-1), with Q₁ = Q₂ = 1/√2 exact and the
  step normalised H_s(∞) = 1 (W_b: 16, 16, 0.55, 2.5, 0.9, 4, 0.95, K 1.024; W_d: 2, 2, 0.63; W_k: 12.5, 12.5,
  0.63, 2.37, 0.91, 3.35, 0.91, K 1): Larson Davis HVM200 Reference Manual, Table 3.1 "Parameters and transfer
  functions of the frequency weightings (source: ISO 8041)", with its note that ISO 2631-4 rounds Q₁ to 0.71.
* BS 6841:1987 W_b (Q₁ 0.71, Q₄ 0.55, Q₅ 0.9, Q₆ 0.95, K 0.4 with H_s(0) = 1): ``bs6841freqweight.m``
  (github.com/cseats/Footfall_app_data), "Ref BS 6841:1987".
* Tabulated factors used by the tests: ISO 2631-1:1997 Table 3 (W_k, W_d at the nominal one-third-octave
  frequencies, as transcribed in several public repositories) and ISO 8041's reference values at 100 rad/s
  (15.915 Hz): W_b 0.8126, W_d 0.1261 (ZETLAB "Frequency weighting functions" product page, which cites
  ISO 2631-4 and ISO 2631-1).

**Sperling's weighting** B (the name ``"sperling"``): the weighting of Sperling's ride index, W_z = (â B(f))^0.3 for
one sinusoid of amplitude â (:mod:`railsusp_nb.core.comfort.sperling`), fitted by the rational function

    B(f) = 0.588 √[(1.911 f² + (0.25 f²)²) / ((1 − 0.277 f²)² + (1.563 f − 0.0368 f³)²)]

(Garg & Dukkipati, *Dynamics of Railway Vehicle Systems*, 1984; K. V. Gangadharan's eqs. (7)–(8), as transcribed
in ``comfpy/filters.py`` ``Bz`` and in a public ``SperlingComfortProfile`` implementation). The fit is a proper
rational function of s/2π, so B is a third-order filter, and it weights a system or a sampled signal
(:mod:`railsusp_nb.core.comfort.sampled`) exactly as the standards' weightings do.

Accelerations in m/s² (SI); the weightings are dimensionless.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from .. import _checks
from ..random import stationary_rms
from ..systems import LinearModel, series
from ..threads import single_threaded
from ..vehicle import RandomTrack

__all__ = ["Weighting", "WEIGHTINGS", "ISO_2631_1_TABLE_3", "ISO_8041_AT_100_RAD_S", "weighting_name", "weighting_gain",
           "sperling_gain", "weighting_block", "weighting_filter", "acceleration_output", "weighted_system",
           "weighted_rms"]

_SQRT_HALF = 1.0 / math.sqrt(2.0)
#: Where the upward step is 1: "low" frequency (EN 12299, BS 6841) or "high" (ISO 2631, ISO 8041).
_STEP_UNITY = ("low", "high")
#: The head of a linear acceleration's name, by the package's naming rule (railsusp_nb.symbolic.network): a
#: displacement z_<point> [m] has the velocity zd_<point> [m/s] and the acceleration zdd_<point> [m/s²].
_ACCELERATION_HEAD = "zdd"


@dataclass(frozen=True)
class Weighting:
    """Parameters of one frequency weighting (frequencies in Hz): band limits ``f1``, ``f2`` with quality factors
    ``Q1``, ``Q2``; a–v transition ``f3``, ``f4``, ``Q4`` (``None``: no transition); upward step ``f5``, ``Q5``,
    ``f6``, ``Q6`` (``None``: no step); gain ``K`` for the step normalised as ``step_unity`` — ``"low"``:
    H_s(0) = 1 (EN 12299, BS 6841), ``"high"``: H_s(∞) = 1 (ISO 2631, ISO 8041). ``source`` cites the constants.

    Checked on construction: every frequency, quality factor and K finite and > 0, 0 < f1 < f2, the transition's
    three constants and the step's four each all given or all ``None``, ``step_unity`` one of ``"low"``, ``"high"``.
    """

    name: str
    description: str
    f1: float
    f2: float
    f3: float | None
    f4: float | None
    Q4: float | None
    f5: float | None
    Q5: float | None
    f6: float | None
    Q6: float | None
    K: float
    step_unity: str
    source: str
    Q1: float = _SQRT_HALF
    Q2: float = _SQRT_HALF

    def __post_init__(self) -> None:
        __tracebackhide__ = True
        for name in ("name", "description", "source"):
            _checks.instance(name, getattr(self, name), str, f"a text (the weighting's {name})")
        for name in ("f1", "f2", "Q1", "Q2", "K"):
            object.__setattr__(self, name, _checks.positive(name, getattr(self, name), "Hz" if name[0] == "f" else ""))
        if not self.f1 < self.f2:
            raise ValueError(f"f1 = {self.f1!r} Hz is not below f2 = {self.f2!r} Hz; valid: 0 < f1 < f2 (the high "
                             "pass below the low pass)")
        for stage, names in (("a-v transition", ("f3", "f4", "Q4")), ("upward step", ("f5", "Q5", "f6", "Q6"))):
            given = [getattr(self, name) is not None for name in names]
            if any(given) and not all(given):
                values = ", ".join(f"{name} = {getattr(self, name)!r}" for name in names)
                raise ValueError(f"the {stage} needs {', '.join(names)} all given or all None; got {values}")
            if all(given):
                for name in names:
                    unit = "Hz" if name[0] == "f" else ""
                    object.__setattr__(self, name, _checks.positive(name, getattr(self, name), unit))
        _checks.choice("step_unity", self.step_unity, _STEP_UNITY, "normalisation of the upward step")

    def sections(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """The stages as (numerator, denominator) polynomials in s, highest power first, every denominator monic
        and of degree 2; the gain K (and the step's normalisation) is folded into the last numerator."""
        w1, w2 = 2 * math.pi * self.f1, 2 * math.pi * self.f2
        out = [(np.array([1.0, 0.0, 0.0]), np.array([1.0, w1 / self.Q1, w1 * w1])),
               (np.array([0.0, 0.0, w2 * w2]), np.array([1.0, w2 / self.Q2, w2 * w2]))]
        if self.f3 is not None:
            w3, w4 = 2 * math.pi * self.f3, 2 * math.pi * self.f4
            # (1 + s/w3) / (1 + s/(Q4 w4) + s²/w4²) = (w4²/w3) (s + w3) / (s² + w4 s/Q4 + w4²)
            out.append((np.array([0.0, w4 * w4 / w3, w4 * w4]), np.array([1.0, w4 / self.Q4, w4 * w4])))
        if self.f5 is not None:
            w5, w6 = 2 * math.pi * self.f5, 2 * math.pi * self.f6
            # (s² + w5 s/Q5 + w5²) / (s² + w6 s/Q6 + w6²) is the "high" form; times (w6/w5)² the "low" one
            scale = (w6 / w5) ** 2 if self.step_unity == "low" else 1.0
            out.append((scale * np.array([1.0, w5 / self.Q5, w5 * w5]), np.array([1.0, w6 / self.Q6, w6 * w6])))
        num, den = out[-1]
        out[-1] = (self.K * num, den)
        return out


_ISO8041 = ("ISO 8041 parameter table (Larson Davis HVM200 Reference Manual, Table 3.1, 'source: ISO 8041'); "
            "Q1 = Q2 = 1/sqrt(2) exact")
_EN12299 = ("EN 12299:2009 Annex A, as implemented in comfpy (github.com/tobias-bettinger/comfpy, "
            "comfpy/filters.py)")

#: The weightings by name. ``"Wb"``: EN 12299 vertical (the workbook's comfort weighting); ``"Wb_ISO"``: ISO 2631-4
#: vertical, railway (= BS 6841 W_b); ``"Wd"``: horizontal (ISO 2631-1, EN 12299); ``"Wk"``: ISO 2631-1 vertical,
#: general (kept because its tabulated factors check the ISO form of the upward step).
WEIGHTINGS = MappingProxyType({
    "Wb": Weighting("Wb", "EN 12299 vertical comfort weighting W_b", 0.4, 100.0, 16.0, 16.0, 0.63, 2.5, 0.8, 4.0,
                    0.8, 0.4, "low", _EN12299),
    "Wb_ISO": Weighting("Wb_ISO", "ISO 2631-4 / BS 6841 vertical weighting W_b", 0.4, 100.0, 16.0, 16.0, 0.55,
                        2.5, 0.9, 4.0, 0.95, 1.024, "high",
                        _ISO8041 + "; BS 6841:1987 gives the same Q's with K = 0.4 for H_s(0) = 1 "
                        "(github.com/cseats/Footfall_app_data, bs6841freqweight.m)"),
    "Wd": Weighting("Wd", "horizontal weighting W_d (ISO 2631-1, EN 12299)", 0.4, 100.0, 2.0, 2.0, 0.63, None,
                    None, None, None, 1.0, "high", _ISO8041 + "; EN 12299 the same (" + _EN12299 + ")"),
    "Wk": Weighting("Wk", "ISO 2631-1 vertical weighting W_k", 0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35,
                    0.91, 1.0, "high", _ISO8041),
})

#: Tabulated factors of ISO 2631-1:1997 Table 3 at the nominal one-third-octave frequencies [Hz], three significant
#: figures, as transcribed in public repositories (found by code search: the "ISO 2631 filter" and "vdv" scripts),
#: name → (frequencies, factors). The W_d entry at 10 Hz is left out: the transcriptions disagree (0.212, 0.201) and
#: the filter gives 0.2017. The filters agree with every entry to one unit of its last figure (tests).
ISO_2631_1_TABLE_3 = MappingProxyType({
    "Wk": ((0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5,
            40.0, 50.0, 63.0, 80.0),
           (0.418, 0.459, 0.477, 0.482, 0.484, 0.494, 0.531, 0.631, 0.804, 0.967, 1.039, 1.054, 1.036, 0.988, 0.902,
            0.768, 0.636, 0.513, 0.405, 0.314, 0.246, 0.186, 0.132)),
    "Wd": ((0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0,
            50.0, 63.0, 80.0),
           (0.853, 0.944, 0.992, 1.011, 1.008, 0.968, 0.890, 0.776, 0.642, 0.512, 0.409, 0.323, 0.253, 0.161, 0.125,
            0.100, 0.0800, 0.0632, 0.0494, 0.0388, 0.0295, 0.0211)),
})

#: ISO 8041's reference values of |W| at 100 rad/s (15.915 Hz), four figures (ZETLAB "Frequency weighting
#: functions" page, citing ISO 2631-4 for W_b and ISO 2631-1 for W_d).
ISO_8041_AT_100_RAD_S = MappingProxyType({"Wb_ISO": 0.8126, "Wd": 0.1261})

#: Sperling's vertical frequency weighting B(f) (module docstring): 0.588 |N(p)/D(p)| with p = j f = s/2π,
#: N = √1.911 p + 0.25 p², D = 1 + 1.563 p + 0.277 p² + 0.0368 p³ (coefficients lowest power first).
_SPERLING_GAIN = 0.588
_SPERLING_NUM = (0.0, math.sqrt(1.911), 0.25)
_SPERLING_DEN = (1.0, 1.563, 0.277, 0.0368)
_NAMES = (*WEIGHTINGS, "sperling")


def weighting_name(weighting: object) -> str:
    """``weighting`` if it names a weighting (a name of :data:`WEIGHTINGS` or ``"sperling"``); ``TypeError`` for a
    non-text, ``ValueError`` naming the valid names otherwise."""
    __tracebackhide__ = True
    return _checks.choice("weighting", weighting, _NAMES, "weighting")


def acceleration_output(name: str, output: str, outputs: Sequence[str]) -> str:
    """``output`` if it names a linear acceleration [m/s²] (``zdd_<point>``, or a signal derived from one such as
    ``zdd_v_Wb``), else ``ValueError`` naming the parameter ``name`` and the accelerations among ``outputs``: the
    weightings are defined on accelerations, and a deflection or velocity weighted as one gives a number that means
    nothing."""
    __tracebackhide__ = True
    head = output.partition("_")[0]
    if head != _ACCELERATION_HEAD:
        angular = " (an angular acceleration, rad/s²)" if head.endswith("dd") else ""
        accelerations = tuple(o for o in outputs if o.partition("_")[0] == _ACCELERATION_HEAD)
        raise ValueError(f"{name} = {output!r} is not a linear acceleration{angular}; valid: an acceleration output "
                         "[m/s²], by the package's naming rule zdd_<point> (the second time derivative of the "
                         f"displacement z_<point>); here {accelerations if accelerations else 'there is none'}")
    return output


def _frequencies(f_hz: object) -> np.ndarray:
    __tracebackhide__ = True
    return _checks.array("f_hz", f_hz, ndim=None, minimum=0.0, unit="Hz")


def sperling_gain(f_hz: object) -> np.ndarray:
    """Sperling's vertical weighting B(f) at ``f_hz`` [Hz] (finite, >= 0), dimensionless; same shape as ``f_hz``.
    The fitted formula of the module docstring, evaluated as printed below 1 Hz and divided through by f⁶ above (the
    same value, without overflow at any finite frequency)."""
    __tracebackhide__ = True
    f = _frequencies(f_hz)
    low = f <= 1.0
    g = np.where(low, f, 1.0 / np.where(low, 1.0, f))     # f below 1 Hz, 1/f above
    g2 = g * g
    # f <= 1: (1.911 f² + 0.0625 f⁴) / ((1 − 0.277 f²)² + (1.563 f − 0.0368 f³)²); f > 1, with g = 1/f, the same
    # divided by f⁶: (1.911 g⁴ + 0.0625 g²) / ((g³ − 0.277 g)² + (1.563 g² − 0.0368)²)
    ratio = np.where(low, (1.911 * g2 + 0.0625 * g2 * g2) / ((1.0 - 0.277 * g2) ** 2 + (1.563 * g - 0.0368 * g * g2) ** 2),
                     (1.911 * g2 * g2 + 0.0625 * g2) / ((g * g2 - 0.277 * g) ** 2 + (1.563 * g2 - 0.0368) ** 2))
    return _SPERLING_GAIN * np.sqrt(ratio)


def _stage(num: np.ndarray, den: np.ndarray, s: np.ndarray) -> np.ndarray:
    """num(s)/den(s) (quadratics, highest power first), in powers of 1/s where |s| > 1 so that no power overflows."""
    big = np.abs(s) > 1.0
    z = np.where(big, 1.0 / np.where(big, s, 1.0), s)
    return np.where(big, np.polyval(num[::-1], z) / np.polyval(den[::-1], z), np.polyval(num, z) / np.polyval(den, z))


def weighting_gain(weighting: str, f_hz: object) -> np.ndarray:
    """|W(j2πf)| of ``weighting`` (a name of :data:`WEIGHTINGS`, or ``"sperling"`` for Sperling's B) at ``f_hz``
    [Hz] (array or scalar, finite and >= 0); an array of the shape of ``f_hz``. Each stage is evaluated on its own
    (no expanded polynomial). Raises ``TypeError``/``ValueError`` for an unknown name or a bad frequency."""
    __tracebackhide__ = True
    name = weighting_name(weighting)
    if name == "sperling":
        return sperling_gain(f_hz)
    s = 2j * math.pi * _frequencies(f_hz)
    response = np.ones_like(s)
    for num, den in WEIGHTINGS[name].sections():
        response = response * _stage(num, den, s)
    return np.abs(response)


def _section(num: np.ndarray, den: np.ndarray, signal: str, output: str, states: tuple[str, str], owner: str
             ) -> LinearModel:
    """A balanced realisation of (n₂s² + n₁s + n₀)/(s² + (ω/Q)s + ω²) from ``signal`` to ``output``: with p the
    unity-DC-gain low-pass response ω²/(s² + (ω/Q)s + ω²), states z₁ = p and z₂ = p'/ω, so both states are of the
    size of the input."""
    n2, n1, n0 = num
    w = math.sqrt(den[2])
    q_inv = den[1] / w
    # y = (n2 p'' + n1 p' + n0 p) / w², with p'' = w² (u − z1) − w² q_inv z2 and p' = w z2
    return LinearModel(A=w * np.array([[0.0, 1.0], [-1.0, -q_inv]]), B=[[0.0], [w]], G=np.zeros((2, 0)),
                       C=[[n0 / w**2 - n2, n1 / w - n2 * q_inv]], D=[[n2]], H=np.zeros((1, 0)), states=states,
                       inputs=(signal,), disturbances=(), outputs=(output,), roles=("filter", "filter"),
                       owners=(owner, owner), lift=np.zeros(2))


@functools.lru_cache(maxsize=None)
def weighting_block(name: str, signal: str) -> LinearModel:
    """The weighting ``name`` as a block from ``signal`` to ``<signal>_<name>``, states ``<name>_1, …`` with the
    role ``"filter"``, owned by ``<name>`` ("<name> weighting filter")."""
    output = f"{signal}_{name}"
    label = {name: f"{name} weighting filter"}
    if name == "sperling":
        # B(s) = 0.588 N(s/2π)/D(s/2π): monic in s after scaling the powers of 1/2π; controllable canonical form
        k = 1.0 / (2 * math.pi)
        num = [c * k**i for i, c in enumerate(_SPERLING_NUM)]          # lowest power first
        den = [c * k**i for i, c in enumerate(_SPERLING_DEN)]
        lead = den[-1]
        a = [c / lead for c in den[:-1]]                               # s³ + a2 s² + a1 s + a0
        b = [_SPERLING_GAIN * c / lead for c in num]                   # b2 s² + b1 s + b0 (strictly proper)
        return LinearModel(A=[[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-a[0], -a[1], -a[2]]], B=[[0.0], [0.0], [1.0]],
                           G=np.zeros((3, 0)), C=[b], D=[[0.0]], H=np.zeros((1, 0)),
                           states=tuple(f"{name}_{j}" for j in (1, 2, 3)), inputs=(signal,), disturbances=(),
                           outputs=(output,), roles=("filter",) * 3, owners=(name,) * 3, lift=np.zeros(3),
                           labels=label)
    sections = WEIGHTINGS[name].sections()
    stages = [signal] + [f"{output}#{k}" for k in range(1, len(sections))] + [output]
    blocks = [_section(num, den, stages[k], stages[k + 1], (f"{name}_{2 * k + 1}", f"{name}_{2 * k + 2}"), name)
              for k, (num, den) in enumerate(sections)]
    chain = functools.reduce(series, blocks)
    # the intermediate stages are internal signals of the filter, not outputs of it
    keep = [chain.output_index(output)]
    return LinearModel(A=chain.A, B=chain.B, G=chain.G, C=chain.C[keep], D=chain.D[keep], H=chain.H[keep],
                       states=chain.states, inputs=chain.inputs, disturbances=(), outputs=(output,),
                       roles=chain.roles, owners=chain.owners, lift=chain.lift, labels=label)


def weighting_filter(weighting: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A state-space realisation ``(A, B, C, D)`` of ``weighting`` (single input: an acceleration [m/s²]; single
    output: the weighted acceleration [m/s²]), for covariance analysis and time filtering. The band-limited
    weightings are a cascade of balanced second-order sections (2 states per stage: 6 for W_d, 8 for W_b);
    Sperling's B is third order. All are strictly proper (D = 0). Read-only arrays (built once per name)."""
    __tracebackhide__ = True
    block = weighting_block(weighting_name(weighting), "a")
    return block.A, block.B, block.C, block.D


def weighted_system(system: LinearModel, weighting: str = "Wb", output: str = "zdd_v") -> LinearModel:
    """``system`` with the weighting filter connected in series to its ``output``
    (:func:`railsusp_nb.core.systems.series`): the filter's states are appended (named ``<weighting>_1``, …,
    role ``"filter"``) and one output is added, ``<output>_<weighting>`` (e.g. ``zdd_v_Wb``), the weighted signal in
    the output's unit. The filter does not feed back, so every other output is unchanged; the result is an
    ordinary :class:`railsusp_nb.LinearModel` (``stationary_rms``, ``simulate``, ``output_psd`` work on it).

    Raises ``TypeError`` for a system that is not a LinearModel, ``ValueError`` for an unknown weighting or output,
    an output that is not a linear acceleration (``zdd_<point>`` by the package's naming rule; the weightings are
    defined on accelerations [m/s²]), or if the weighted output exists already."""
    __tracebackhide__ = True
    _checks.instance("system", system, LinearModel, "a LinearModel, e.g. railsusp_nb.quarter_car(railsusp_nb.MK3)")
    name = weighting_name(weighting)
    _checks.instance("output", output, str, f"the name of an acceleration output, one of {system.outputs}")
    system.output_index(output)
    acceleration_output("output", output, system.outputs)
    if f"{output}_{name}" in system.outputs:
        raise ValueError(f"system already has the output {output}_{name!s} (output = {output!r} weighted by "
                         f"weighting = {name!r}); valid: a system without it — weight each output once")
    return series(system, weighting_block(name, output))


@single_threaded
def weighted_rms(system: LinearModel, track: RandomTrack, weighting: str = "Wb", output: str = "zdd_v") -> float:
    """Exact stationary r.m.s. of ``output`` of ``system`` weighted by ``weighting`` on ``track`` (covariance
    analysis of :func:`weighted_system`; no sampling), in m/s². ``output`` must be a linear acceleration
    (``zdd_<point>``; :func:`weighted_system` says why)."""
    weighted = weighted_system(system, weighting, output)
    name = f"{output}_{weighting_name(weighting)}"
    return stationary_rms(weighted, track, (name,))[name]
