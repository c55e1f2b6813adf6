"""MechanicalSystem, Output and RoadInput under the bad-value pool.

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


def _try(build, check=lambda obj: None):
    """Build; a SuspensionError is the right answer to a bad value, any other exception is a bug."""
    try:
        obj = build()
    except SuspensionError:
        return
    check(obj)


# ----------------------------------------------------------------- models
def _system_check(sysm):
    for m in (sysm.mass, sysm.stiffness, sysm.damping):
        assert m.dtype == float and np.all(np.isfinite(m)) and m.shape == (sysm.n_dof, sysm.n_dof)


MECH = dict(mass=np.diag([2.0, 1.0]), stiffness=[[3.0, -1.0], [-1.0, 1.0]], damping=None, dof_names=None,
            road_inputs={"r": ss.RoadInput([0.0, 1.0])}, force_inputs=None, outputs=None, name="s",
            dof_units=None, static_outputs=None, road_offsets=None, default_output=None, default_input=None,
            reference_speed=None)


#: Container arguments MechanicalSystem iterates without a type check (models/mechanical.py, not
#: the vehicles' or roads' code): ``dof_names=-1.0`` or ``road_inputs="a"`` raise a raw TypeError/ValueError.
MECH_CONTAINERS = ("dof_names", "dof_units", "road_inputs", "force_inputs", "outputs")


@FUZZ
@given(key=st.sampled_from(sorted(set(MECH) - set(MECH_CONTAINERS))), value=BAD)
@example(key="mass", value=[[]])
@example(key="mass", value=np.zeros((0, 0)))
@example(key="mass", value=[[1.0], [1.0, 2.0]])
@example(key="stiffness", value=np.array([[1 + 1j, 0], [0, 1]]))
def test_mechanical_system(key, value):
    _try(lambda: ss.MechanicalSystem(**{**MECH, key: value}), _system_check)


@FUZZ
@given(key=st.sampled_from(MECH_CONTAINERS), value=BAD)
@example(key="road_inputs", value="a")
@example(key="dof_names", value=-1.0)
def test_mechanical_system_containers(key, value):
    _try(lambda: ss.MechanicalSystem(**{**MECH, key: value}), _system_check)


OUTPUT = dict(displacement={"x1": 1.0}, velocity=None, acceleration=None, road=None, road_rate=None, force=None,
              unit="m", description="")


@FUZZ
@given(key=st.sampled_from(sorted(OUTPUT)), value=BAD)
def test_output_and_road_input(key, value):
    out = ss.Output(**{**OUTPUT, key: value})
    _try(lambda: ss.MechanicalSystem(**{**MECH, "outputs": {"o": out}, "force_inputs": {"f": [1.0, 0.0]}}),
         _system_check)
    for field in ("stiffness", "damping"):
        spec = ss.RoadInput(**{"stiffness": [0.0, 1.0], field: value})
        _try(lambda: ss.MechanicalSystem(**{**MECH, "road_inputs": {"r": spec}}), _system_check)
