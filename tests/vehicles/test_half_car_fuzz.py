"""HalfCar under the bad-value pool.

Moved verbatim from tests/test_constructor_fuzz.py (issue 16: tests laid out like the package)."""

import math
import warnings
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import suspension_ss as ss
from suspension_ss.errors import SuspensionError

Q = ss.unit_registry().Quantity


#: Bad (or borderline) values every parameter is tried with.
POOL = [
    -1.0, 0.0, -0.0, 1.0, 1e308, -1e308, 5e-324, math.nan, math.inf, -math.inf, 10**400, -(10**400), 3, -3,
    1 + 2j, 2j, np.complex128(1.0), np.float64(math.nan), np.float64(2.0), np.int64(-2), np.int64(2), np.bool_(True),
    Fraction(1, 3), True, False, None,
    "a", "", "  ", "kg kg kg", "nan m", "inf m", "-inf m", "3 a", "1 2 m", "3 kg", "3 N/m", "3 m", "-3 m", "0 m",
    "3 s", "3 deg", "3 mph", "3 lbf/in", "3 N*s/m", "3 kg*m**2", "0.1 1/m", "1e400 m", "(", "None", "1+2j m", "A",
    "C", "Z", "linear", "paper", "body", "x1",
    [], [1.0], [1.0, 2.0], [[1.0]], [[1.0, 2.0]], [[1.0], [1.0, 2.0]], ["a"], [None], (1, 2), (0.3, 0.2j),
    {}, {"a": 1}, {"x1": 1.0}, {"x1": math.nan}, {"x1": 1j},
    np.array(2.0), np.array([1.0, 2.0]), np.zeros((2, 2)), np.zeros((0,)), np.zeros((0, 0)), np.eye(3),
    np.array([[1 + 1j]]), np.array(["a"]), np.array([math.nan, 1.0]),
    Q(3.0, "kg"), Q(3.0, "s"), Q(3.0, "m"), Q(3.0, "N/m"), Q(-3.0, "m"), Q(math.nan, "m"), Q(1 + 1j, "m"),
    Q(np.array([1.0, 2.0]), "m"), Q(3.0, "rad"), Q(3.0, ""),
    object(), b"x", print, lambda s: s, lambda s: s * 1j, lambda s: np.zeros(3),
]


BAD = st.one_of(
    st.sampled_from(POOL),
    st.floats(allow_nan=True, allow_infinity=True),
    st.complex_numbers(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**320), max_value=10**320),
    st.text(max_size=8),
    st.lists(st.floats(allow_nan=True), max_size=3),
)


FUZZ = settings(max_examples=100, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow])


@pytest.fixture(autouse=True)
def _numpy_warnings_are_errors():
    # a silently dropped imaginary part or an overflow to inf shows up as one of these
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        warnings.simplefilter("error", np.exceptions.ComplexWarning)
        warnings.simplefilter("ignore", ss.SuspensionWarning)
        yield


def _finite_floats(obj, names):
    for name in names:
        value = getattr(obj, name)
        if value is None:
            continue
        assert isinstance(value, float) and math.isfinite(value), (name, value)


def _try(build, check=lambda obj: None):
    """Build; a SuspensionError is the right answer to a bad value, any other exception is a bug."""
    try:
        obj = build()
    except SuspensionError:
        return
    check(obj)


HC = dict(body_mass=200.0, pitch_inertia=150.0, front_distance=1.2, rear_distance=1.0, front_stiffness=10e3,
          rear_stiffness=12e3, front_damping=0.0, rear_damping=0.0, front_unsprung_mass=20.0,
          rear_unsprung_mass=25.0, front_tire_stiffness=1e5, rear_tire_stiffness=1.2e5, front_tire_damping=0.0,
          rear_tire_damping=0.0, zeta=None, name="h", wheelbase=None, seat_position=0.0, force_position=None,
          front_motion_ratio=1.0, rear_motion_ratio=1.0, reference_speed="10 mph")


def _car_check(fields):
    def check(car):
        _finite_floats(car, [f for f in fields if f not in ("zeta", "linkage", "name")])
        assert isinstance(car.name, str)
        assert car.zeta is None or isinstance(car.zeta, (float, tuple, ss.Rayleigh))
        model = car.modal()
        assert np.all(np.isfinite(model.natural_frequencies)) and np.all(np.isfinite(model.modal_damping))
    return check


@FUZZ
@given(key=st.sampled_from(sorted(HC)), value=BAD)
@example(key="zeta", value=[0.1, 0.2, 0.3, 1e308])
@example(key="front_motion_ratio", value="")
@example(key="wheelbase", value=10**400)
def test_half_car(key, value):
    _try(lambda: ss.HalfCar(**{**HC, key: value}), _car_check(HC))


@FUZZ
@given(value=BAD)
def test_half_car_mini_baja(value):
    _try(lambda: ss.HalfCar.mini_baja(value), _car_check(HC))
