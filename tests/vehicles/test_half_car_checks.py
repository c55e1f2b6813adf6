"""HalfCar: complex and overflowing values refused.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

from suspension_ss import HalfCar, InvalidParameterError, ParameterTypeError

HC = dict(body_mass=200.0, pitch_inertia=150.0, front_distance=1.2, rear_distance=1.0,
          front_stiffness=10e3, rear_stiffness=12e3)


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


@pytest.mark.parametrize("key", sorted(HC) + ["reference_speed", "front_motion_ratio", "seat_position"])
def test_half_car_refuses_complex_scalars(key):
    with pytest.raises(ParameterTypeError, match=key):
        HalfCar(**{**HC, key: np.complex128(1.0 + 1j)})


@pytest.mark.parametrize("key", ["body_mass", "pitch_inertia", "front_distance", "rear_stiffness"])
def test_half_car_refuses_magnitudes_that_overflow(key):
    with pytest.raises(InvalidParameterError, match=key):
        HalfCar(**{**HC, key: 1e308})
