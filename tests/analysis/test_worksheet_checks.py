"""modal_worksheet and half_car_worksheet check their model, title and parameters.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

from suspension_ss import ParameterTypeError, QuarterCar, half_car_worksheet, modal_worksheet, unit_registry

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


# ---------------------------------------------------------------- 9. modal_worksheet
@pytest.mark.parametrize("value", [QuarterCar(**QC), None, "car", 3.0])
def test_modal_worksheet_wants_a_modal_model(value):
    with pytest.raises(ParameterTypeError, match=r"model=.*\.modal\(\)"):
        modal_worksheet(value)


def test_modal_worksheet_checks_title_and_parameters(model):
    with pytest.raises(ParameterTypeError, match="title"):
        modal_worksheet(model, title=3)
    with pytest.raises(ParameterTypeError, match="parameters"):
        modal_worksheet(model, parameters=[("a",)])


@pytest.mark.parametrize("value", [QuarterCar(**QC), None, "car"])
def test_half_car_worksheet_wants_a_half_car(value):
    with pytest.raises(ParameterTypeError, match="car="):
        half_car_worksheet(value)


@pytest.mark.parametrize("value", [np.array(2.0), Q(3.0, "kg"), 3.0, "ab"])
def test_worksheet_parameters_junk(model, value):
    with pytest.raises(ParameterTypeError, match="parameters"):
        modal_worksheet(model, parameters=value)
