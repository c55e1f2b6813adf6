"""Integers beyond the float range are refused wherever a number is read.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import pytest

from suspension_ss import InvalidParameterError, ISO8608Road, QuarterCar, Rayleigh

QC = dict(sprung_mass=300.0, unsprung_mass=40.0, suspension_stiffness=2e4, tire_stiffness=2e5)


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


@pytest.mark.parametrize("value", [10**400, -(10**400)])
def test_integers_beyond_the_float_range(value):
    with pytest.raises(InvalidParameterError, match="alpha"):
        Rayleigh(value, 0.0)
    with pytest.raises(InvalidParameterError, match="road_class"):
        ISO8608Road(road_class=value, seed=1)
    with pytest.raises(InvalidParameterError, match="zeta"):
        QuarterCar(**QC, zeta=value)
