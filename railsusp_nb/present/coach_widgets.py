"""The design panels of the whole coach: notebook 08's (sliders for the speed, the modal skyhook's bounce and pitch
gains and the filter cut-off) and notebook 10's (the speed, the practical preview law's gain and its delay error);
readouts at the centre and both ends; the floor-acceleration spectra and the gradient entry, a reference against
the design, updated in place — built like :mod:`railsusp_nb.present.widgets`' panels (its
layout, stamp, plain-language instability line and faded last stable design, and ``copy()`` for static copies)."""

from __future__ import annotations

import math

import ipywidgets as w
import numpy as np
from matplotlib.figure import Figure

from ..core import _checks
from ..core.control import ModalSkyhook, PreviewSkyhook, Skyhook, close_loop
from ..core.design import POSITIONS, CoachRideQuality, coach_ride_quality, gradient_entry
from ..core.random import output_psd
from ..core.systems import NotStableError
from ..core.vehicle import MK3_COACH, CoachParams, GradientTransition, RandomTrack, coach
from .panels import STYLE, Panel, control_layout, instability, readout_table, shown, sig3
from .widgets import FC_RANGE, cutoff_slider, gain_slider

__all__ = ["speed_slider", "pitch_gain_slider", "CoachPanel", "preview_gain_slider", "delay_error_slider",
           "PreviewPanel"]

_COLOURS = {"centre": "C0", "front": "C1", "rear": "C3"}
_ENDS = ("front", "rear")
_SPEED_RANGE = (20.0, 70.0)     # m/s: the chapter's speed sweep
_PITCH_MAX = 10e6               # N·m·s/rad: five times the local skyhook's c_sky l² at 30 kN·s/m on the MK III
_BOUNCE_MAX = 300e3             # N·s/m: the quarter car's panels' range
_LABEL_WIDTH, _CONTROL_WIDTH = "235px", "525px"
_DELAY_ERROR_RANGE = (-10.0, 10.0)   # %: twice the ±5 % speed error chapter 10 tabulates


def speed_slider(value: float = 31.0, low: float = _SPEED_RANGE[0], high: float = _SPEED_RANGE[1]) -> w.FloatSlider:
    """Slider for the running speed V [m/s], in steps of 1 m/s."""
    __tracebackhide__ = True
    value = _checks.within("value", value, low, high, "m/s")
    return w.FloatSlider(value=value, min=low, max=high, step=1.0, description="speed V [m/s]",
                         readout_format=".0f", continuous_update=False, style=STYLE, layout=control_layout())


def pitch_gain_slider(value_MNms: float = 2.0, max_MNms: float = _PITCH_MAX / 1e6) -> w.FloatSlider:
    """Slider for the modal pitch gain c_pitch, in MN·m·s/rad (display unit; the panel converts to N·m·s/rad), in
    steps of 0.01, its readout's last digit (so that the local skyhook's c_sky l², e.g. 1.92, is a handle position)."""
    __tracebackhide__ = True
    value_MNms = _checks.within("value_MNms", value_MNms, 0.0, max_MNms, "MN*m*s/rad")
    return w.FloatSlider(value=value_MNms, min=0.0, max=max_MNms, step=0.01, description="pitch gain c_pitch "
                         "[MN·m·s/rad]", readout_format=".2f", continuous_update=False, style=STYLE,
                         layout=control_layout())


def _modal_text(controller: ModalSkyhook, speed: float) -> str:
    return (f"V = {speed:.0f} m/s, $c_{{bounce}}$ = {controller.c_bounce / 1e3:.1f} kN·s/m, $c_{{pitch}}$ = "
            f"{controller.c_pitch / 1e6:.2f} MN·m·s/rad, $f_c$ = {sig3(controller.fc)} Hz")


def _preview_text(controller: PreviewSkyhook, speed: float) -> str:
    return (f"V = {speed:.0f} m/s, preview gain $g$ = {controller.gain:.2f}, delay error "
            f"{100 * controller.delay_error:+.1f} %, $c_{{sky}}$ = {controller.c_sky / 1e3:.1f} kN·s/m")


class _CoachFrame(Panel):
    """What the coach's panels share: a figure of the floor-acceleration PSD at the centre and above each bogie and of
    the gradient entry (secondary deflection at each end), the reference (``reference``: a controller, or ``None``
    for the passive coach; dashed) against the sliders' design (solid), and a readout of both, exact with the
    wheelbase delays; an unstable design said in one plain line, the last stable one faded. A panel sets
    ``labels`` (reference, design), ``gains`` (the design's gain attributes the instability line may name) and
    ``describe`` (the stamp's text of a design at a speed), and builds with :meth:`_build`."""

    labels: tuple[str, str]
    gains: tuple[str, ...]

    def _build(self, params: CoachParams, track: RandomTrack, horizon: float, reference: object,
               controls: list[w.Widget]) -> None:
        self.horizon = _checks.within("horizon", horizon, 5.0, 60.0, "s")
        self.transition = GradientTransition(horizon=self.horizon)
        self.params, self.track, self.reference = params, track, reference
        self.plant = coach(params)
        self.f = np.logspace(-1, math.log10(20.0), 300)
        figure = Figure(figsize=(7.6, 7.0), dpi=100, layout="constrained")
        ax_psd, ax_grad = figure.subplots(2, 1, height_ratios=(1.3, 1.0))
        self.lines_psd, self.lines_psd_reference = {}, {}
        for position, colour in _COLOURS.items():
            (self.lines_psd_reference[position],) = ax_psd.loglog(self.f, np.ones_like(self.f), color=colour,
                                                                  lw=1.0, ls="--")
            (self.lines_psd[position],) = ax_psd.loglog(self.f, np.ones_like(self.f), color=colour, lw=1.5,
                                                        label=position)
        ax_psd.set_xlabel("frequency $f$ [Hz]")
        ax_psd.set_ylabel("floor-acceleration PSD\n$S_{\\ddot z}$ [(m/s²)²/Hz]")
        ax_psd.set_title(f"spectra at the centre and above each bogie; solid: {self.labels[1]}, dashed: "
                         f"{self.labels[0]}", fontsize=9)
        ax_psd.legend(loc="lower left", fontsize=8, title="position", title_fontsize=8)
        self.lines_grad, self.lines_grad_reference = {}, {}
        for end in _ENDS:
            (self.lines_grad_reference[end],) = ax_grad.plot([0.0, self.horizon], [0.0, 0.0], color=_COLOURS[end],
                                                             lw=1.0, ls="--")
            (self.lines_grad[end],) = ax_grad.plot([0.0, self.horizon], [0.0, 0.0], color=_COLOURS[end], lw=1.3,
                                                   label=end)
        ax_grad.set_xlim(0.0, self.horizon)
        ax_grad.set_xlabel("time since the leading wheelset entered the gradient $t$ [s]")
        ax_grad.set_ylabel("secondary deflection\n$z_c \\pm l\\theta - z_b$ [mm]")
        ax_grad.set_title("entering a 1 % gradient at the track speed (vertical acceleration ≤ 0.2 m/s²)", fontsize=9)
        ax_grad.legend(loc="lower right", fontsize=8, title="end", title_fontsize=8)
        for control in controls:
            # the pitch gain's unit is the longest label of any panel: one wider label column, tracks still aligned
            control.style.description_width, control.layout.width = _LABEL_WIDTH, _CONTROL_WIDTH
        moving = [*self.lines_psd.values(), *self.lines_psd_reference.values(), *self.lines_grad.values(),
                  *self.lines_grad_reference.values()]
        super().__init__(figure, controls, moving)
        self._reference_speed: float | None = None
        self.active: CoachRideQuality | None = None
        self.last_stable: tuple[object, float] | None = None
        self.update()

    @property
    def current_track(self) -> RandomTrack:
        """The panel's track at the speed of the slider."""
        return RandomTrack(self.track.A_r, shown(self.speed))

    def _spectra(self, system, track: RandomTrack) -> dict[str, np.ndarray]:
        return {position: output_psd(system, track, output, self.f) for position, output in POSITIONS.items()}

    def _entry(self, controller: object, track: RandomTrack) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        run = gradient_entry(self.params, controller, track, self.transition)
        return run.t, {end: 1e3 * run[f"defl_{end}"] for end in _ENDS}

    def _refresh_reference(self, track: RandomTrack) -> None:
        """The reference at the slider's speed (only the speed changes it)."""
        if self._reference_speed == track.speed:
            return
        self.reference_ride = coach_ride_quality(self.params, self.reference, track)
        system = self.plant if self.reference is None else close_loop(self.plant, self.reference)
        for position, psd in self._spectra(system, track).items():
            self.lines_psd_reference[position].set_ydata(psd)
        t, entry = self._entry(self.reference, track)
        self.reference_grad_peak = {end: float(np.abs(x).max()) for end, x in entry.items()}
        for end, x in entry.items():
            self.lines_grad_reference[end].set_data(t, x)
        self._reference_speed = track.speed

    def update(self) -> None:
        """Recompute the design point of the sliders; move the lines; refresh readout, stamp and image. An unstable
        design is shown, not raised."""
        controller, track = self.controller, self.current_track
        self._refresh_reference(track)
        try:
            system = close_loop(self.plant, controller)
        except NotStableError:
            self._show_unstable(controller, track)
            return
        active = coach_ride_quality(self.params, controller, track)
        for position, psd in self._spectra(system, track).items():
            self.lines_psd[position].set_ydata(psd)
        t, entry = self._entry(controller, track)
        for end, x in entry.items():
            self.lines_grad[end].set_data(t, x)
        self.active, self.last_stable, self.error = active, (controller, track.speed), None
        self.grad_peak = {end: float(np.abs(x).max()) for end, x in entry.items()}
        self._fade(False)
        self._stamp(f"design: {self.describe(controller, track.speed)}\nr.m.s. floor acceleration: centre "
                    f"{active.acc_centre_pct_g:.3f}, front {active.acc_front_pct_g:.3f}, rear "
                    f"{active.acc_rear_pct_g:.3f} %g")
        self._show(self._readout(active))

    def _show_unstable(self, controller: object, track: RandomTrack) -> None:
        line, details = instability(self.plant, controller, self.gains)
        self.active, self.grad_peak, self.error = None, None, line
        self._fade(True)
        last = "none" if self.last_stable is None else self.describe(*self.last_stable)
        self._stamp(f"UNSTABLE: {self.describe(controller, track.speed)}\nfaded lines: the last stable design, "
                    f"{last}", warning=True)
        self._show(self._readout(None), line, details)

    def _readout(self, active: CoachRideQuality | None) -> str:
        p = self.reference_ride

        def shown(value: float | None, digits: int) -> str:
            return "—" if value is None else f"{value:.{digits}f}"

        rows = [(f"r.m.s. acceleration, {position} [%g]", f"{getattr(p, f'acc_{position}_pct_g'):.3f}",
                 shown(active and getattr(active, f"acc_{position}_pct_g"), 3)) for position in POSITIONS]
        rows += [(f"r.m.s. deflection, {end} [mm]", f"{getattr(p, f'defl_{end}_mm'):.2f}",
                  shown(active and getattr(active, f"defl_{end}_mm"), 2)) for end in _ENDS]
        rows += [(f"r.m.s. actuator force, {end} [kN]", f"{getattr(p, f'force_{end}_kN'):.3f}",
                  shown(active and getattr(active, f"force_{end}_kN"), 3)) for end in _ENDS]
        rows += [(f"gradient: peak |deflection|, {end} [mm]", f"{self.reference_grad_peak[end]:.2f}",
                  shown(self.grad_peak and self.grad_peak[end], 2)) for end in _ENDS]
        return readout_table(list(self.labels), rows)


class CoachPanel(_CoachFrame):
    """Sliders for the speed V, the modal skyhook's ``c_bounce`` and ``c_pitch`` and the cut-off ``f_c`` (damping
    ratio ``zeta``); readouts of the r.m.s. body acceleration at the centre, front and rear [%g], the secondary
    deflection [mm] and actuator force [kN] at each end, and the gradient entry's peak deflection at each end,
    passive against modal skyhook, exact with the wheelbase delays; a figure of the floor-acceleration PSD at the
    three positions and of the gradient entry (deflection at each end), passive (dashed) against active (solid).
    An unstable design is said in one plain line and the figure fades the last stable design, as the quarter car's
    panels do.

    Valid: 20 <= V <= 70 m/s (``track.speed``), 0 <= c_bounce <= 300e3 N·s/m, 0 <= c_pitch <= 10e6 N·m·s/rad,
    0.01 <= fc <= 1 Hz, 0.05 <= zeta <= 10, 5 <= horizon <= 60 s."""

    labels = ("passive", "modal skyhook")
    gains = ("c_bounce", "c_pitch")
    describe = staticmethod(_modal_text)

    def __init__(self, params: CoachParams = MK3_COACH, track: RandomTrack = RandomTrack(), c_bounce: float = 30e3,
                 c_pitch: float = 2e6, fc: float = 0.1, zeta: float = 0.7, horizon: float = 20.0) -> None:
        __tracebackhide__ = True
        _checks.instance("params", params, CoachParams, "a CoachParams, e.g. railsusp_nb.MK3_COACH")
        _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
        _checks.within("track.speed", track.speed, *_SPEED_RANGE, "m/s")
        c_bounce = _checks.within("c_bounce", c_bounce, 0.0, _BOUNCE_MAX, "N*s/m")
        c_pitch = _checks.within("c_pitch", c_pitch, 0.0, _PITCH_MAX, "N*m*s/rad")
        fc = _checks.within("fc", fc, *FC_RANGE, "Hz")
        self.zeta = ModalSkyhook(0.0, 0.0, fc=fc, zeta=zeta).zeta          # checked as the controller checks it
        self._arguments = {"params": params, "track": track, "c_bounce": c_bounce, "c_pitch": c_pitch, "fc": fc,
                           "zeta": self.zeta, "horizon": horizon}
        self.speed = speed_slider(track.speed)
        self.c_bounce = gain_slider(c_bounce / 1e3)
        self.c_bounce.description = "bounce gain c_bounce [kN·s/m]"
        self.c_pitch = pitch_gain_slider(c_pitch / 1e6)
        self.fc = cutoff_slider(fc)
        self._build(params, track, horizon, None, [self.speed, self.c_bounce, self.c_pitch, self.fc])

    @property
    def controller(self) -> ModalSkyhook:
        """The design point of the sliders (SI units)."""
        return ModalSkyhook(shown(self.c_bounce) * 1e3, shown(self.c_pitch) * 1e6, fc=shown(self.fc), zeta=self.zeta)


def preview_gain_slider(value: float = 0.75) -> w.FloatSlider:
    """Slider for the preview law's gain g (dimensionless: the fraction of the rear secondary's predicted force
    cancelled), 0 to 2 in steps of 0.01."""
    __tracebackhide__ = True
    value = _checks.within("value", value, 0.0, 2.0)
    return w.FloatSlider(value=value, min=0.0, max=2.0, step=0.01, description="preview gain g",
                         readout_format=".2f", continuous_update=False, style=STYLE, layout=control_layout())


def delay_error_slider(value_pct: float = 0.0) -> w.FloatSlider:
    """Slider for the preview law's relative delay error e, in % (display unit), −10 to +10 % in steps of 0.5 %: on
    that grid the delayed taps stay whole samples of the gradient entry's time step."""
    __tracebackhide__ = True
    value_pct = _checks.within("value_pct", value_pct, *_DELAY_ERROR_RANGE, "%")
    return w.FloatSlider(value=value_pct, min=_DELAY_ERROR_RANGE[0], max=_DELAY_ERROR_RANGE[1], step=0.5,
                         description="delay error e [%]", readout_format=".1f", continuous_update=False, style=STYLE,
                         layout=control_layout())


class PreviewPanel(_CoachFrame):
    """Sliders for the speed V, the practical preview law's gain g and its relative delay error e
    (:class:`railsusp_nb.PreviewSkyhook` with the local skyhook ``c_sky`` [N·s/m], ``fc`` [Hz], ``zeta``); the
    readouts, spectra and gradient entry of :class:`CoachPanel`, the local skyhook alone (dashed) against the law
    (solid), exact with every wheelbase delay and the law's own.

    Valid: 20 <= V <= 70 m/s (``track.speed``), 0 <= gain <= 2, −10 <= delay_error_pct <= 10 % (a multiple of 0.5),
    0 <= c_sky <= 300e3 N·s/m, 0.01 <= fc <= 1 Hz, 5 <= horizon <= 60 s."""

    labels = ("local skyhook", "preview law")
    gains = ("gain",)
    describe = staticmethod(_preview_text)

    def __init__(self, params: CoachParams = MK3_COACH, track: RandomTrack = RandomTrack(), gain: float = 0.75,
                 delay_error_pct: float = 0.0, c_sky: float = 30e3, fc: float = 0.1, zeta: float = 0.7,
                 horizon: float = 20.0) -> None:
        __tracebackhide__ = True
        _checks.instance("params", params, CoachParams, "a CoachParams, e.g. railsusp_nb.MK3_COACH")
        _checks.instance("track", track, RandomTrack, "a RandomTrack, e.g. railsusp_nb.RandomTrack(2.5e-7, 31.0)")
        _checks.within("track.speed", track.speed, *_SPEED_RANGE, "m/s")
        c_sky = _checks.within("c_sky", c_sky, 0.0, _BOUNCE_MAX, "N*s/m")
        fc = _checks.within("fc", fc, *FC_RANGE, "Hz")
        local = Skyhook(c_sky, fc=fc, zeta=zeta)                         # checked as the law checks it
        self.c_sky, self.fc, self.zeta = c_sky, fc, local.zeta
        self._arguments = {"params": params, "track": track, "gain": gain, "delay_error_pct": delay_error_pct,
                           "c_sky": c_sky, "fc": fc, "zeta": local.zeta, "horizon": horizon}
        self.speed = speed_slider(track.speed)
        self.gain = preview_gain_slider(gain)
        self.delay_error = delay_error_slider(delay_error_pct)
        self._build(params, track, horizon, local, [self.speed, self.gain, self.delay_error])

    @property
    def controller(self) -> PreviewSkyhook:
        """The design point of the sliders (SI units; the delay error as a fraction)."""
        return PreviewSkyhook(self.c_sky, shown(self.gain), fc=self.fc, zeta=self.zeta,
                              delay_error=shown(self.delay_error) / 100.0)
