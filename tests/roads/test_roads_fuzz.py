"""Road profiles under the bad-value pool.

Moved verbatim from tests/test_constructor_fuzz.py (issue 16: tests laid out like the package)."""

import math
import warnings
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import suspension_ss as ss
from suspension_ss import roads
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


def _try(build, check=lambda obj: None):
    """Build; a SuspensionError is the right answer to a bad value, any other exception is a bug."""
    try:
        obj = build()
    except SuspensionError:
        return
    check(obj)


# ----------------------------------------------------------------- roads
S = np.array([-1.0, 0.0, 0.3, 0.5, 1.0, 2.5, 10.0])


def _road_check(road):
    assert isinstance(road, roads.RoadProfile)
    for method in (road.elevation, road.slope):
        try:
            values = method(S)
        except SuspensionError:  # e.g. outside the data of a sampled road
            continue
        assert values.shape == S.shape and np.all(np.isfinite(values))


ROADS = {
    roads.CosineBump: dict(height=0.05, length=1.0, start=0.0),
    roads.HalfSineBump: dict(height=0.05, length=1.0, start=0.0),
    roads.Ramp: dict(height=0.05, length=1.0, start=0.0),
    roads.Log: dict(diameter=0.1, at=0.5, base=True),
    roads.Pothole: dict(depth=0.05, length=1.0, start=0.0, rounded=False),
    roads.SineBumpTrain: dict(amplitude=0.05, period=1.0, power=11, length=None, start=0.0),
    roads.SineWave: dict(amplitude=0.05, wavelength=3.0, phase=0.0),
    roads.Step: dict(height=0.05, at=0.5),
    roads.ISO8608Road: dict(road_class="C", length=50.0, seed=1, n_min=0.011, n_max=2.83, waviness=2.0),
    roads.SampledProfile: dict(distance=[0.0, 1.0, 2.0], elevation_data=[0.0, 0.01, 0.0], kind="linear",
                               outside="zero"),
    roads.CallableProfile: dict(func=np.sin, slope_func=None),
    roads.ScaledProfile: dict(profile=roads.Flat(), factor=2.0),
    roads.ShiftedProfile: dict(profile=roads.CosineBump(0.05, 1.0), offset=1.0),
    roads.SumProfile: dict(profiles=(roads.Flat(), roads.CosineBump(0.05, 1.0))),
}


ROAD_CASES = [(cls, key) for cls, kw in ROADS.items() for key in kw]


@FUZZ
@given(case=st.sampled_from(ROAD_CASES), value=BAD)
@example(case=(roads.ISO8608Road, "waviness"), value=-50)
@example(case=(roads.ISO8608Road, "seed"), value=-1)
@example(case=(roads.ISO8608Road, "length"), value=1e308)
@example(case=(roads.ISO8608Road, "road_class"), value=1e308)
@example(case=(roads.ISO8608Road, "waviness"), value="")
@example(case=(roads.Log, "base"), value="no")
@example(case=(roads.SampledProfile, "kind"), value=np.array(["linear"]))
@example(case=(roads.ScaledProfile, "factor"), value=math.nan)
@example(case=(roads.SumProfile, "profiles"), value=(1.0, 2.0))
@example(case=(roads.SineBumpTrain, "power"), value=10**400)
@example(case=(roads.SineBumpTrain, "period"), value=5e-324)
def test_road_profiles(case, value):
    cls, key = case
    _try(lambda: cls(**{**ROADS[cls], key: value}), _road_check)


@settings(max_examples=20, deadline=None, derandomize=True, database=None)
@given(value=BAD)
def test_flat_and_helpers(value):
    _road_check(roads.Flat())
    _try(lambda: roads.paper_road(value), _road_check)
    _try(lambda: roads.paper_road(duration=value), _road_check)
    _try(lambda: roads.sequence((value, roads.Flat())), _road_check)
    _try(lambda: roads.sequence(value), _road_check)
    _try(lambda: roads.as_profile(value), lambda p: None)
    _try(lambda: roads.CosineBump(0.05, 1.0).shifted(value), _road_check)
    _try(lambda: roads.CosineBump(0.05, 1.0) * value, _road_check)
    _try(lambda: roads.CosineBump(0.05, 1.0) + value, _road_check)
