"""Both cars: zeta checked first, complex zeta refused, large bounded zeta accepted.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

from suspension_ss import HalfCar, InvalidParameterError, ParameterTypeError, QuarterCar

QC = dict(sprung_mass=300.0, unsprung_mass=40.0, suspension_stiffness=2e4, tire_stiffness=2e5)


HC = dict(body_mass=200.0, pitch_inertia=150.0, front_distance=1.2, rear_distance=1.0,
          front_stiffness=10e3, rear_stiffness=12e3)


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


@pytest.mark.parametrize("zeta", [0.3 + 1j, np.complex128(0.3), [0.3 + 1j, 0.2], (0.3, 0.2j),
                                  np.array([0.3 + 1j, 0.2]), np.array([0.3, 0.2], complex)])
@pytest.mark.parametrize("car", ["quarter", "half"])
def test_cars_refuse_complex_zeta(car, zeta):
    if car == "half" and np.ndim(zeta):
        zeta = list(zeta) * 2 if len(zeta) == 2 else zeta
        zeta = zeta[:2]
    with pytest.raises(ParameterTypeError, match="zeta"):
        (QuarterCar(**QC, zeta=zeta) if car == "quarter" else HalfCar(**HC, zeta=zeta))


# ---------------------------------------------------------------- 4. zeta checked before conversion
@pytest.mark.parametrize("zeta, error", [
    (["a", 0.2], ParameterTypeError), (np.ones((2, 2)), InvalidParameterError), ([[0.1], [0.2]], ParameterTypeError),
    ("0.3", ParameterTypeError), (True, ParameterTypeError), ({}, ParameterTypeError), ([None, 0.1], ParameterTypeError),
    (1e308, InvalidParameterError), ([0.1, 1e308], InvalidParameterError), (np.inf, InvalidParameterError),
    (-0.1, InvalidParameterError), ([0.1, np.nan], InvalidParameterError),
])
def test_car_zeta_is_checked_first(zeta, error):
    with pytest.raises(error, match="zeta"):
        QuarterCar(**QC, zeta=zeta)


def test_large_but_bounded_zeta_still_works():
    car = QuarterCar(**QC, zeta=(50.0, 2.0))
    assert np.all(np.isfinite(car.modal().modal_damping))
    assert car.zeta == (50.0, 2.0)
