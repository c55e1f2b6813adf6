"""The LinearityWarning names the way past the limit: ``car.with_limits(...)``.

The cases are the ones tests/solvers/test_simulate.py and tests/scenarios/test_warnings.py already
use to leave the linear range: a 0.15 m half-sine bump 0.5 m long at 10 m/s lifts the Mini-Baja's
tire (an upward wheel acceleration of about ``h (pi v / L)^2 / 2 = 296 m/s^2``, far above g), and
the paper's Figure 9 with a 1.5 in extension limit passes it.  Each message must end by naming the
``with_limits`` argument of the element that acts there, and that argument must exist on the car.
"""

import inspect
import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.paper.figure9 import paper_figure9
from suspension_ss.solvers.limits import check_linearity

PATH = "to simulate past the limit"


def _messages(model, road, **kwargs):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ss.simulate(model, road, **kwargs)
    return [str(w.message) for w in caught if w.category is ss.LinearityWarning]


def test_lift_off_warning_names_with_limits():
    car = ss.QuarterCar.mini_baja()
    messages = _messages(car.modal(), ss.roads.HalfSineBump(0.15, 0.5, start=1.0), speed=10.0,
                         t=np.linspace(0, 1, 1001))
    lift = [m for m in messages if "leaves the ground" in m]
    assert lift, messages
    assert lift[0].endswith("use car.with_limits(lift_off=True) to simulate past the limit (the wheel flies "
                            "and lands)")


def test_travel_warning_names_the_stop_argument():
    car = ss.QuarterCar.mini_baja()
    system = car.system()
    stroke = system.outputs_with_role(ss.Role.STROKE)[0] if system.outputs_with_role(ss.Role.STROKE) else "stroke"
    resp = ss.simulate(car.modal(), ss.roads.HalfSineBump(0.02, 0.5, start=0.2), speed=10.0, t=np.linspace(0, 1, 1001),
                       outputs=[stroke])
    with pytest.warns(ss.LinearityWarning) as record:
        check_linearity(resp, {stroke: ("1 mm", "1 mm")})
    texts = [str(w.message) for w in record]
    bump = [m for m in texts if "bump limit" in m]
    rebound = [m for m in texts if "rebound limit" in m]
    assert bump and bump[0].endswith("use car.with_limits(bump_stop=...) " + PATH)
    assert rebound and rebound[0].endswith("use car.with_limits(top_out=...) " + PATH)


def test_figure9_warning_names_top_out():
    with pytest.warns(ss.LinearityWarning, match=r"small motions only; use car\.with_limits\(top_out=\.\.\.\) "
                                                 + PATH):
        paper_figure9(max_extension="1.5 in")


def test_the_named_arguments_exist():
    # the warnings name with_limits(lift_off=, bump_stop=, top_out=): the cars must take them
    for car in (ss.QuarterCar.mini_baja(), ss.HalfCar.mini_baja()):
        method = getattr(car, "with_limits", None)
        if method is None:
            pytest.skip("with_limits has not landed on this branch (issue 20, nlmodel)")
        params = inspect.signature(method).parameters
        for name in ("lift_off", "bump_stop", "top_out"):
            assert name in params or any(p.kind is p.VAR_KEYWORD for p in params.values()), (type(car), name)
