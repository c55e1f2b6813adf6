"""Frequency functions refuse complex frequencies.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

from suspension_ss import (
    ParameterTypeError,
    QuarterCar,
    frequency_response,
    modal_frf,
    transmissibility,
    unit_registry,
)

Q = unit_registry().Quantity


QC = dict(sprung_mass=300.0, unsprung_mass=40.0, suspension_stiffness=2e4, tire_stiffness=2e5)


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


@pytest.fixture(scope="module")
def model():
    return QuarterCar(**QC, suspension_damping=1500.0).modal()


@pytest.mark.parametrize("omega", [np.array([1 + 1j, 2.0]), np.array([1.0, 2.0], complex), [1 + 1j, 2.0],
                                   np.complex128(3.0), Q(np.array([1 + 1j, 2.0]), "rad/s"),
                                   Q(np.array([1.0, 2.0], complex), "Hz")])
def test_frequency_functions_refuse_complex_frequencies(model, omega):
    with pytest.raises(ParameterTypeError, match="omega"):
        frequency_response(model, omega)
    with pytest.raises(ParameterTypeError, match="omega"):
        modal_frf(model, omega)
    with pytest.raises(ParameterTypeError, match="f="):
        transmissibility(model, omega)
