"""One API: the public functions take their arguments in one order and name one concept one way, so that a user who
has called one of them can guess the next.

The order: the vehicle (``params``) or the linear system (``system``) first, then the ``controller`` if the function
takes one, then the ``track``; a function that builds its own controllers from gains (a sweep, a bound, a search)
takes the track second. A track carries its speed: no function takes both."""

import inspect

import pytest

import railsusp_nb as rs
from railsusp_nb import paper

MODULES = {"railsusp_nb": rs, "railsusp_nb.paper": paper}


def _public_callables():
    """(qualified name, callable) of every public function, class and public method of a public class."""
    for prefix, module in MODULES.items():
        for name in module.__all__:
            value = getattr(module, name)
            if not callable(value):
                continue
            yield f"{prefix}.{name}", value
            if inspect.isclass(value):
                for method_name, method in inspect.getmembers(value, inspect.isfunction):
                    if not method_name.startswith("_") and method.__qualname__.startswith(value.__name__):
                        yield f"{prefix}.{name}.{method_name}", method


def _parameters(value) -> list[str]:
    try:
        return [p for p in inspect.signature(value).parameters if p != "self"]
    except (TypeError, ValueError):        # a builtin without a signature
        return []


CALLABLES = dict(_public_callables())
TAKE_A_TRACK = {name: _parameters(value) for name, value in CALLABLES.items() if "track" in _parameters(value)}


def test_the_rule_is_checked_on_the_functions_that_take_a_track():
    # the families the rule is about, so that an empty or too small selection cannot pass
    for name in ("ride_quality", "sweep", "h2_bound", "bound_front", "noisy_ride_quality", "parameter_errors",
                 "output_psd", "track_response", "stationary_rms", "rms_from_psd", "gradient_entry"):
        assert f"railsusp_nb.{name}" in TAKE_A_TRACK, name
    assert "railsusp_nb.paper.optimum_gain" in TAKE_A_TRACK
    assert len(TAKE_A_TRACK) >= 35


@pytest.mark.parametrize("name", sorted(TAKE_A_TRACK))
def test_every_function_that_takes_a_track_takes_vehicle_or_system_then_controller_then_track(name):
    parameters = TAKE_A_TRACK[name]
    if parameters == ["track"]:
        return                       # a function of the track alone
    assert parameters[0] in ("params", "system"), f"{name}{parameters}: first the vehicle or the system"
    if "controller" in parameters:
        assert parameters[1:3] == ["controller", "track"], f"{name}{parameters}: then the controller, then the track"
    else:
        assert parameters[1] == "track", f"{name}{parameters}: with no controller, the track second"
    assert "speed" not in parameters, f"{name}{parameters}: the track carries the speed"


@pytest.mark.parametrize("name", sorted(CALLABLES))
def test_a_system_is_called_system(name):
    parameters = _parameters(CALLABLES[name])
    assert not {"model", "plant"} & set(parameters), f"{name}{parameters}: a linear system is `system`"


def test_the_whole_coach_has_one_name():
    names = [name for module in MODULES.values() for name in module.__all__]
    assert not [name for name in names if "side_view" in name.lower()], "the whole coach is `coach` in names"
    assert rs.coach(rs.MK3_COACH).params is rs.MK3_COACH
