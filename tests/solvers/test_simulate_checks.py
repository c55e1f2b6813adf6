"""simulate: outputs, speed, flags, samples and user callables checked.

Moved verbatim from tests/test_hardening_numerics.py (issue 16: tests laid out like the package)."""

from __future__ import annotations

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError

def test_duplicated_outputs_are_refused():
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(InvalidParameterError, match="outputs names 'body' twice"):
        ss.simulate(model, t=np.linspace(0, 1, 11), outputs=["body", "body"])


@pytest.mark.parametrize("speed", [-5.0, 0.0, float("nan"), "fast"])
def test_a_bad_speed_is_refused_even_where_unused(speed):
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(ss.errors.SuspensionError, match="speed"):
        ss.simulate(model, np.zeros(11), speed=speed, t=np.linspace(0, 1, 11))
    with pytest.raises(ss.errors.SuspensionError, match="speed"):
        ss.transmissibility(model, [1.0], speed=speed)


def test_return_states_must_be_a_bool():
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(ss.errors.ParameterTypeError, match="return_states='no': expected True or False"):
        ss.simulate(model, t=np.linspace(0, 1, 11), return_states="no")


def test_samples_beyond_the_physical_range_are_refused():
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(InvalidParameterError, match=r"road\[3\]=1e\+300 m: samples must be at most 1e\+30"):
        ss.simulate(model, np.r_[np.zeros(3), 1e300, np.zeros(7)], t=np.linspace(0, 1, 11))


@pytest.mark.parametrize("where", ["road", "speed", "force"])
def test_an_error_inside_a_user_callable_is_one_typed_error(where):
    def broken(x):
        return 1 / 0

    model = ss.QuarterCar.mini_baja().modal()
    sysm = ss.MechanicalSystem([[1.0]], [[100.0]], force_inputs={"f": [1.0]})
    t = np.linspace(0, 1, 101)
    call = {"road": lambda: ss.simulate(model, broken, speed=5.0, t=t),
            "speed": lambda: ss.simulate(model, ss.paper_road(), speed=broken, t=t),
            "force": lambda: ss.simulate(sysm.modal(0.1), t=t, forces={"f": broken})}[where]
    with pytest.raises(InvalidParameterError, match="raised ZeroDivisionError: division by zero") as info:
        call()
    assert isinstance(info.value.__cause__, ZeroDivisionError)
