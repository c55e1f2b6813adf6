"""QuarterCar, Linkage and wheel_rate_factor: complex, non-physical and overflowing values refused.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

from suspension_ss import (
    InvalidParameterError,
    Linkage,
    ParameterTypeError,
    QuarterCar,
    SuspensionError,
    wheel_rate_factor,
)

QC = dict(sprung_mass=300.0, unsprung_mass=40.0, suspension_stiffness=2e4, tire_stiffness=2e5)


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


# ---------------------------------------------------------------- 1. complex numbers
@pytest.mark.parametrize("key", sorted(QC) + ["suspension_damping", "tire_damping", "wheel_radius"])
@pytest.mark.parametrize("value", [1 + 2j, np.complex128(300.0), complex(300.0, 0.0)])
def test_quarter_car_refuses_complex_scalars(key, value):
    with pytest.raises(ParameterTypeError, match=key):
        QuarterCar(**{**QC, key: value})


# ---------------------------------------------------------------- 2. Linkage
@pytest.mark.parametrize("key, value", [
    ("mount_distance", -0.1), ("mount_distance", 0.0), ("arm_length", -0.3), ("arm_length", 0.0),
    ("shock_stiffness", -100.0), ("shock_stiffness", 0.0), ("shock_damping", -10.0),
    ("shock_angle", np.nan), ("mount_distance", np.inf), ("shock_stiffness", 1 + 1j),
    ("convention", None),
])
def test_linkage_refuses_non_physical_values(key, value):
    good = dict(shock_stiffness=100.0, shock_damping=10.0, mount_distance=0.1, arm_length=0.3, shock_angle=0.2)
    with pytest.raises(SuspensionError, match=key):
        Linkage(**{**good, key: value})


def test_negative_mounts_cannot_flip_the_stroke():
    with pytest.raises(InvalidParameterError, match="mount_distance"):
        Linkage(100.0, 10.0, -0.4, -0.3, 0.2)


def test_linkage_converts_units_like_the_cars():
    link = Linkage("100 N/m", "10 N*s/m", "4 in", "1 ft", "10 deg")
    assert link.mount_distance == pytest.approx(0.1016)
    assert link.motion_ratio == pytest.approx(1 / 3)


# ---------------------------------------------------------------- 3. wheel_rate_factor
@pytest.mark.parametrize("args, name", [
    ((0.1, 0.0, 0.2), "arm_length"), ((0.1, -0.3, 0.2), "arm_length"), ((0.0, 0.3, 0.2), "mount_distance"),
    ((0.1 + 1j, 0.3, 0.2), "mount_distance"), (("a", 0.3, 0.2), "mount_distance"),
    ((0.1, 0.3, np.pi / 2), "angle"), ((0.1, 0.3, np.nan), "angle"), ((0.5, 0.3, 0.2), "mount_distance"),
])
def test_wheel_rate_factor_refuses_bad_geometry(args, name):
    with pytest.raises(SuspensionError, match=name):
        wheel_rate_factor(*args)


def test_wheel_rate_factor_still_computes():
    assert wheel_rate_factor(0.1, 0.2, 0.0) == pytest.approx(0.25)
    assert wheel_rate_factor(0.1, 0.2, 0.0, "paper") == pytest.approx(0.5)


# ---------------------------------------------------------------- found by the constructor fuzz
@pytest.mark.parametrize("key, value", [("sprung_mass", 1e308), ("sprung_mass", 5e-324), ("tire_stiffness", 1e308),
                                        ("suspension_damping", 1e308), ("wheel_radius", 1e-320)])
def test_quarter_car_refuses_magnitudes_that_overflow(key, value):
    with pytest.raises(InvalidParameterError, match=f"{key}=.*between 1e-30 and 1e\\+30"):
        QuarterCar(**{**QC, key: value})


def test_tiny_damping_is_still_allowed():
    assert QuarterCar(**QC, tire_damping=1e-200).tire_damping == 1e-200
