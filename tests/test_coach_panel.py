"""The coach panel's callbacks driven directly, as a user's slider moves would (ipywidgets swallows callback
exceptions headless, so nbval cannot see a broken one — these tests can)."""

import re

import numpy as np
import pytest
from ipywidgets import FloatLogSlider

import railsusp_nb as rs
from railsusp_nb.present.coach_widgets import CoachPanel, PreviewPanel, pitch_gain_slider, speed_slider

TRACK = rs.RandomTrack(2.5e-7, 31.0)


def _numbers(readout: str) -> list[float]:
    return [float(x) for x in re.findall(r">(-?\d+\.\d+)<", readout)]


@pytest.fixture(scope="module")
def panel():
    return CoachPanel(rs.MK3_COACH, TRACK, c_bounce=30e3, c_pitch=2e6, fc=0.1, horizon=10.0)


def test_sliders_have_units_and_update_on_release_only():
    for slider in (speed_slider(), pitch_gain_slider()):
        assert slider.continuous_update is False
    assert "m/s" in speed_slider().description and "MN·m·s/rad" in pitch_gain_slider().description


def test_the_readout_is_the_ride_quality_of_the_sliders(panel):
    before_png, before_line = panel.png(), panel.lines_psd["rear"].get_ydata().copy()
    panel.c_pitch.value = 5.0              # MN·m·s/rad: the observer runs the callback, as a browser would
    assert panel.error is None
    expected = rs.ride_quality(rs.MK3_COACH, rs.ModalSkyhook(30e3, 5e6, fc=0.1, zeta=0.7), TRACK)
    values = _numbers(panel.readout.value)
    # rows: acc centre, front, rear [%g]; defl front, rear [mm]; force front, rear [kN]; gradient peaks; (passive, active)
    active = values[1::2]
    assert active[:3] == pytest.approx([expected.acc_centre_pct_g, expected.acc_front_pct_g,
                                        expected.acc_rear_pct_g], abs=5e-4)
    assert active[3:5] == pytest.approx([expected.defl_front_mm, expected.defl_rear_mm], abs=5e-3)
    assert active[5:7] == pytest.approx([expected.force_front_kN, expected.force_rear_kN], abs=5e-4)
    entry = rs.gradient_entry(rs.MK3_COACH, rs.ModalSkyhook(30e3, 5e6, fc=0.1, zeta=0.7), TRACK,
                              rs.GradientTransition(horizon=10.0))
    assert active[7] == pytest.approx(1e3 * np.abs(entry["defl_front"]).max(), abs=5e-3)
    assert not np.array_equal(before_line, panel.lines_psd["rear"].get_ydata())   # lines moved in place
    assert panel.png() != before_png                                               # and the image re-rendered


def test_the_speed_slider_moves_the_passive_coach_too(panel):
    passive_before = _numbers(panel.readout.value)[0::2]
    panel.speed.value = 55.0
    fast = rs.RandomTrack(2.5e-7, 55.0)
    passive = rs.ride_quality(rs.MK3_COACH, None, fast)
    values = _numbers(panel.readout.value)
    assert values[0::2][:3] == pytest.approx([passive.acc_centre_pct_g, passive.acc_front_pct_g,
                                              passive.acc_rear_pct_g], abs=5e-4)
    assert values[0::2] != passive_before
    active = rs.ride_quality(rs.MK3_COACH, panel.controller, fast)
    assert values[5] == pytest.approx(active.acc_rear_pct_g, abs=5e-4)
    panel.speed.value = 31.0


def test_an_unstable_design_is_said_in_one_line_and_the_panel_recovers(panel):
    panel.c_bounce.value = 300.0
    panel.fc.value = 1.0                   # a high gain with a high cut-off: an unstable practical loop
    # the bounce gain alone makes this loop unstable: the line names it, not the pitch gain
    assert panel.error is not None and panel.error.startswith("unstable: at these settings ")
    assert "lower c_bounce or f_c" in panel.error and "c_pitch" not in panel.error
    assert panel.error in panel.status.value and panel.active is None
    assert "—" in panel.readout.value      # no numbers for a design that has none
    panel.update()                         # called directly it shows the design too, raising nothing
    assert panel.error is not None
    panel.fc.value = 0.1
    panel.c_bounce.value = 30.0
    assert panel.error is None and panel.status.value == "" and panel.active is not None


def _ends(slider) -> tuple[float, float]:
    """A slider's range in its value's unit (a log slider's min and max are exponents)."""
    log = isinstance(slider, FloatLogSlider)
    return (10 ** slider.min, 10 ** slider.max) if log else (slider.min, slider.max)


def test_every_slider_of_the_coach_panel_works_at_both_ends(panel):
    """Each slider to its minimum and its maximum, the others where they are: the readout is the ride quality of the
    design the sliders show at their speed, or the plain instability line — never another error."""
    for slider in (panel.speed, panel.c_bounce, panel.c_pitch, panel.fc):
        start = slider.value
        for value in _ends(slider):
            slider.value = value
            what = f"{slider.description} = {value}"
            try:
                expected = rs.ride_quality(rs.MK3_COACH, panel.controller, panel.current_track)
            except rs.NotStableError:
                assert panel.error is not None and panel.error.startswith("unstable:"), (what, panel.error)
                continue
            assert panel.error is None, (what, panel.error)
            active = _numbers(panel.readout.value)[1::2]
            assert active[:3] == pytest.approx([expected.acc_centre_pct_g, expected.acc_front_pct_g,
                                                expected.acc_rear_pct_g], abs=5e-4), what
        slider.value = start
    assert panel.error is None


def test_a_static_copy_is_a_panel_of_its_own():
    live = CoachPanel(rs.MK3_COACH, TRACK, horizon=10.0)
    before = live.png()
    copy = live.copy(track=rs.RandomTrack(2.5e-7, 55.0), c_pitch=5e6)
    assert copy.speed.value == 55.0 and copy.c_pitch.value == 5.0
    assert live.png() == before and live.speed.value == 31.0      # the live panel is left as it was
    with pytest.raises(ValueError, match="copy"):
        live.copy(c_sky=1.0)
    with pytest.raises(ValueError, match="c_pitch"):
        CoachPanel(c_pitch=-1.0)
    with pytest.raises(ValueError, match="track.speed"):
        CoachPanel(track=rs.RandomTrack(2.5e-7, 100.0))


@pytest.fixture(scope="module")
def preview():
    return PreviewPanel(rs.MK3_COACH, TRACK, gain=0.75, horizon=10.0)


def test_the_preview_panel_reads_out_the_law_its_sliders_show(preview):
    for slider, value in ((preview.gain, 1.2), (preview.delay_error, -5.0), (preview.speed, 55.0)):
        slider.value = value
        assert preview.error is None
        expected = rs.ride_quality(rs.MK3_COACH, rs.PreviewSkyhook(30e3, preview.gain.value,
                                                                   delay_error=preview.delay_error.value / 100),
                                   preview.current_track)
        reference = rs.ride_quality(rs.MK3_COACH, rs.Skyhook(30e3), preview.current_track)
        values = _numbers(preview.readout.value)
        # the readout prints 3 decimals of %g: half its last digit
        assert values[1::2][:3] == pytest.approx([expected.acc_centre_pct_g, expected.acc_front_pct_g,
                                                  expected.acc_rear_pct_g], abs=5e-4)
        assert values[0::2][:3] == pytest.approx([reference.acc_centre_pct_g, reference.acc_front_pct_g,
                                                  reference.acc_rear_pct_g], abs=5e-4)


def test_every_slider_of_the_preview_panel_works_at_both_ends(preview):
    for slider in (preview.speed, preview.gain, preview.delay_error):
        start = slider.value
        for value in _ends(slider):
            slider.value = value
            assert preview.error is None, (slider.description, value, preview.error)   # open loop: always stable
            expected = rs.ride_quality(rs.MK3_COACH, preview.controller, preview.current_track)
            assert _numbers(preview.readout.value)[5] == pytest.approx(expected.acc_rear_pct_g, abs=5e-4)
        slider.value = start


def test_the_preview_panel_refuses_what_its_sliders_cannot_show():
    with pytest.raises(ValueError, match="value_pct"):
        PreviewPanel(delay_error_pct=20.0)
    with pytest.raises(ValueError, match=r"value = 3\.0 is out of range"):
        PreviewPanel(gain=3.0)
    with pytest.raises(TypeError, match="params"):
        PreviewPanel(params=rs.MK3)
