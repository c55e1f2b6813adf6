"""MechanicalSystem, Output and RoadInput under the bad-value pool.

Moved verbatim from tests/test_constructor_fuzz.py (issue 16: tests laid out like the package)."""

import numpy as np
from hypothesis import example, given
from hypothesis import strategies as st

import suspension_ss as ss
from tests.fuzz_pool import (  # noqa: F401 (_numpy_warnings_are_errors: autouse fixture)
    BAD,
    FUZZ,
    MECH,
    MECH_CONTAINERS,
    OUTPUT,
    _numpy_warnings_are_errors,
    _system_check,
    _try,
)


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


@FUZZ
@given(key=st.sampled_from(sorted(OUTPUT)), value=BAD)
def test_output_and_road_input(key, value):
    out = ss.Output(**{**OUTPUT, key: value})
    _try(lambda: ss.MechanicalSystem(**{**MECH, "outputs": {"o": out}, "force_inputs": {"f": [1.0, 0.0]}}),
         _system_check)
    for field in ("stiffness", "damping"):
        spec = ss.RoadInput(**{"stiffness": [0.0, 1.0], field: value})
        _try(lambda: ss.MechanicalSystem(**{**MECH, "road_inputs": {"r": spec}}), _system_check)
