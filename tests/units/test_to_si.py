"""to_si at the units boundary: junk, non-finite, complex and wrong-dimension values refused.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

from suspension_ss import (
    HalfCar,
    InvalidParameterError,
    ISO8608Road,
    ParameterTypeError,
    QuarterCar,
    UnitError,
    to_si,
    unit_registry,
)

Q = unit_registry().Quantity


QC = dict(sprung_mass=300.0, unsprung_mass=40.0, suspension_stiffness=2e4, tire_stiffness=2e5)


HC = dict(body_mass=200.0, pitch_inertia=150.0, front_distance=1.2, rear_distance=1.0,
          front_stiffness=10e3, rear_stiffness=12e3)


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


def test_quantity_with_complex_magnitude_is_refused():
    with pytest.raises(ParameterTypeError, match="sprung_mass"):
        QuarterCar(**{**QC, "sprung_mass": Q(300 + 1j, "kg")})


# ---------------------------------------------------------------- 8. to_si
def test_to_si_with_a_misspelt_dimension_lists_the_known_ones():
    with pytest.raises(InvalidParameterError, match=r"dimension='lenght'.*'stiffness'.*'length'"):
        to_si(1.0, "lenght", "x")


@pytest.mark.parametrize("text", ["a", "", "  ", "kg kg kg", "m", "3 a", "year", "1 2 m", "2 m m", "None"])
def test_to_si_refuses_junk_and_wrong_dimension_strings(text):
    with pytest.raises(UnitError, match="x="):
        to_si(text, "length", "x")


@pytest.mark.parametrize("text", ["", "a", "  "])
def test_dimensionless_junk_is_not_one(text):
    with pytest.raises(UnitError, match="waviness"):
        to_si(text, "dimensionless", "waviness")


@pytest.mark.parametrize("text", ["nan m", "inf m", "-inf m", "1e400 m"])
def test_to_si_refuses_non_finite_strings(text):
    with pytest.raises(InvalidParameterError, match="x="):
        to_si(text, "length", "x")


def test_to_si_refuses_an_integer_too_large_for_a_float():
    with pytest.raises(InvalidParameterError, match="x="):
        to_si(10**400, "length", "x")


@pytest.mark.parametrize("text, value", [("3 m", 3.0), ("-2.5 ft", -0.762), (".5 m", 0.5), ("1e-3 km", 1.0),
                                         ("+4 in", 0.1016)])
def test_to_si_still_reads_quantities(text, value):
    assert to_si(text, "length", "x") == pytest.approx(value)


def test_angles_are_not_pure_numbers_and_angular_frequencies_are_not_hertz():
    with pytest.raises(UnitError, match="front_motion_ratio"):
        HalfCar(**HC, front_motion_ratio="3 deg")  # was 0.052
    with pytest.raises(UnitError, match="waviness"):
        ISO8608Road(seed=1, waviness=Q(2.0, "rad"))
    assert to_si("1 rad/s", "frequency", "f") == pytest.approx(1 / (2 * np.pi))  # was 1.0
    assert to_si("60 rpm", "frequency", "f") == pytest.approx(1.0)  # was 2 pi
    assert to_si("2 Hz", "frequency", "f") == 2.0
