"""Rayleigh damping: coefficients bounded, ratios() checks its omega.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

from suspension_ss import (
    InvalidParameterError,
    MechanicalSystem,
    ParameterTypeError,
    Rayleigh,
    SuspensionError,
)

@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


# ---------------------------------------------------------------- 5. Rayleigh.ratios
@pytest.mark.parametrize("omega", [0.0, [0.0, 1.0], -1.0, [np.nan], np.inf, "a", 1j, [[1.0], [1.0, 2.0]], None])
def test_rayleigh_ratios_refuse_bad_omega(omega):
    with pytest.raises(SuspensionError, match="omega"):
        Rayleigh(0.1, 0.01).ratios(omega)


def test_rayleigh_ratios_overflow_is_refused():
    with pytest.raises(InvalidParameterError, match="omega"):
        Rayleigh(0.0, 1e30).ratios(1e300)


def test_rayleigh_ratios_still_compute():
    assert Rayleigh(2.0, 0.0).ratios([1.0, 2.0]) == pytest.approx([1.0, 0.5])


def test_rayleigh_coefficients_are_bounded_and_ratios_refuse_bools():
    with pytest.raises(InvalidParameterError, match="beta=1e\\+308"):
        Rayleigh(0.0, 1e308)  # beta w^2 was inf
    with pytest.raises(ParameterTypeError, match="omega"):
        Rayleigh(0.1, 0.01).ratios(True)  # was read as 1 rad/s
    with pytest.raises(ParameterTypeError, match="mass"):
        MechanicalSystem([[True]], [[1.0]])
