import dataclasses
import math

import numpy as np
import pytest

from railsusp_nb import MK3, VehicleParams, quarter_car
from railsusp_nb.core.vehicle import RANGES

TABLE_4 = {"m_b": 38000.0, "m_t": 2500.0, "k_az": 0.0, "k_sz": 1.16e6, "k_rz": 5.08e5, "c_rz": 5.0e4,
           "k_pz": 4.935e6, "c_pz": 50740.0}


def test_mk3_is_table_4():
    assert MK3.as_dict() == TABLE_4
    assert [f.name for f in dataclasses.fields(VehicleParams)] == list(TABLE_4)
    assert set(RANGES) == set(TABLE_4)
    for name, value in TABLE_4.items():          # the paper's vehicle is well inside the physical ranges
        low, high, _ = RANGES[name]
        assert low <= value <= high, name


def test_replace_returns_validated_copy():
    changed = MK3.replace(c_rz=6e4, m_b=30000)
    assert changed.c_rz == 6e4 and changed.m_b == 30000.0 and isinstance(changed.m_b, float)
    assert MK3.c_rz == 5e4  # the original is untouched
    with pytest.raises(dataclasses.FrozenInstanceError):
        MK3.m_b = 1.0


def _valid(name: str) -> str:
    low, high, unit = RANGES[name]
    return f"{low:g} to {high:g} {unit}"


@pytest.mark.parametrize("name", list(TABLE_4))
@pytest.mark.parametrize("bad", [-1.0, math.nan, math.inf, -math.inf, 1e300])
def test_parameters_refuse_values_out_of_their_physical_range(name, bad):
    with pytest.raises(ValueError) as info:
        MK3.replace(**{name: bad})
    message = str(info.value)
    assert name in message and repr(bad) in message and _valid(name) in message


@pytest.mark.parametrize("name", [n for n in TABLE_4 if n != "k_az"])
@pytest.mark.parametrize("bad", [0.0, 1e-300, 1e-3])
def test_a_tiny_positive_mass_stiffness_or_damping_is_refused_not_overflowed(name, bad):
    """A positive but tiny mass is out of range, named, not an OverflowError from 1/m in the model."""
    with pytest.raises(ValueError) as info:
        MK3.replace(**{name: bad})
    assert name in str(info.value) and _valid(name) in str(info.value)


@pytest.mark.parametrize("name", list(TABLE_4))
@pytest.mark.parametrize("bad", ["1e5", None, True, np.array([1.0, 2.0]), 1 + 2j])
def test_parameters_refuse_values_of_the_wrong_type(name, bad):
    with pytest.raises(TypeError) as info:
        MK3.replace(**{name: bad})
    assert name in str(info.value) and "not a real number" in str(info.value)


@pytest.mark.parametrize("name", list(TABLE_4))
def test_the_ends_of_every_range_are_valid_and_give_a_finite_model(name):
    low, high, _ = RANGES[name]
    for value in (low, high):
        p = MK3.replace(**{name: value})
        assert getattr(p, name) == value
        model = quarter_car(p)
        assert all(np.isfinite(getattr(model, m)).all() for m in "ABGCDH")


def test_k_az_may_be_zero_and_numpy_scalars_are_accepted():
    assert MK3.replace(k_az=0.0).k_az == 0.0
    p = MK3.replace(m_b=np.float64(30e3), m_t=np.int64(2000))
    assert p.m_b == 30e3 and p.m_t == 2000.0 and type(p.m_t) is float


def test_unknown_parameter_is_refused():
    with pytest.raises(ValueError, match="m_mp"):
        MK3.replace(m_mp=5.0)
