"""MechanicalSystem: complex, ragged, overflowing, empty and mistyped inputs refused.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest
import suspension_ss as ss

from suspension_ss import InvalidParameterError, MechanicalSystem, ParameterTypeError

@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


def test_mechanical_system_refuses_complex_and_ragged_matrices():
    with pytest.raises(ParameterTypeError, match="mass"):
        MechanicalSystem(np.array([[1.0]], complex), [[1.0]])
    with pytest.raises(ParameterTypeError, match="mass"):
        MechanicalSystem([[1.0], [1.0, 2.0]], [[1.0]])


# ---------------------------------------------------------------- 7. a 0x0 system
@pytest.mark.parametrize("empty", [[[]], np.zeros((0, 0)), [], np.zeros((2, 0))])
def test_empty_system_needs_a_degree_of_freedom(empty):
    with pytest.raises(InvalidParameterError, match="mass.*at least one degree of freedom"):
        MechanicalSystem(empty, empty)


def test_matrices_with_entries_that_overflow_are_refused():
    with pytest.raises(InvalidParameterError, match=r"mass\[0,0\]"):
        MechanicalSystem([[1e308]], [[1.0]])
    with pytest.raises(InvalidParameterError, match=r"stiffness\[0,1\]"):
        MechanicalSystem(np.eye(2), [[1.0, -1e308], [-1e308, 1.0]])


# ------------------------------------------------- MechanicalSystem containers and modal zeta
@pytest.mark.parametrize("key, value, match", [
    ("road_inputs", "a", r"road_inputs='a': expected a mapping"),
    ("force_inputs", [1.0], r"force_inputs=.*expected a mapping"),
    ("outputs", 3, r"outputs=3: expected a mapping"),
    ("dof_names", -1.0, r"dof_names=-1.0: expected a sequence of names"),
    ("dof_units", "m", r"dof_units='m': expected a sequence of 'm' or 'rad'"),
    ("name", None, r"name=None: expected a string"),
])
def test_mechanical_system_container_types(key, value, match):
    with pytest.raises(ss.errors.ParameterTypeError, match=match):
        ss.MechanicalSystem([[1.0]], [[1.0]], **{key: value})
