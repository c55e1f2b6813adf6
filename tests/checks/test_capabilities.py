"""Downstream code takes a car by what it provides, never by its class.

Figure 9, the modal and half-car worksheets, ``modal_error`` and the CLI's
worksheet each read a capability of the car -- ``system()``/``modal()``, the
signal roles of its system, the half-car sheet's protocol
(:data:`~suspension_ss.analysis.worksheet.HALF_CAR_SHEET`) -- so an object that
is no QuarterCar or HalfCar but provides the same capability (here a wrapper
delegating to one, as a future FullCar or a user's own car would) gets the same
result, and one that lacks it is refused with a typed error naming what it lacks.
The reference value of each check is the same function on the wrapped car:
the same arithmetic on the same numbers, so equality is exact (no tolerance).
"""

import io
import re
import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis.worksheet import half_car_sheet_lacks, half_car_worksheet, modal_worksheet
from suspension_ss.cli.demo import print_worksheet
from suspension_ss.errors import LinearityWarning, ParameterTypeError
from suspension_ss.paper.figure9 import paper_figure9


class Duck:
    """Not a car class: an object delegating every attribute to *car*, except those in *hide*."""

    def __init__(self, car, hide=(), **override):
        self._car, self._hide, self._override = car, frozenset(hide), override

    def __getattr__(self, name):
        if name.startswith("__") or name in self._hide:
            raise AttributeError(name)
        if name in self._override:
            return self._override[name]
        return getattr(self._car, name)


@pytest.fixture(scope="module")
def quarter():
    return ss.QuarterCar.mini_baja()


@pytest.fixture(scope="module")
def half():
    return ss.HalfCar.mini_baja()


# ---------------------------------------------------------------- paper/figure9.py
def test_figure9_takes_any_one_wheel_car_by_its_roles(quarter):
    duck = Duck(quarter)
    assert not isinstance(duck, ss.QuarterCar)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LinearityWarning)
        got, want = paper_figure9(duck), paper_figure9(quarter)
    for field in ("chassis", "wheel_centre", "road", "mount", "shock"):
        np.testing.assert_array_equal(getattr(got, field), getattr(want, field))
    assert got.static_tire_load == want.static_tire_load


def test_figure9_refuses_a_car_with_two_wheels_by_its_roles(quarter, half):
    # a half car's system with a quarter car's linkage values: its roles say two wheels, two shocks, two roads
    duck = Duck(half, motion_ratio=quarter.motion_ratio, wheel_radius=quarter.wheel_radius)
    with pytest.raises(ParameterTypeError, match=r"car=.*2 wheel_displacement outputs.*2 road inputs"
                                                 r".*pass a QuarterCar"):
        paper_figure9(duck)
    with pytest.raises(ParameterTypeError, match=r"car=.*it has no motion_ratio, wheel_radius.*pass a QuarterCar"):
        paper_figure9(half)


# ---------------------------------------------------------------- analysis/modal_error.py
def test_modal_error_takes_anything_whose_system_method_gives_one(quarter):
    got, want = ss.modal_error(Duck(quarter)), ss.modal_error(quarter)
    assert got.outputs == want.outputs
    for name in want.outputs:
        assert got.frf_max_db[name] == want.frf_max_db[name]
        assert got.peak_error[name] == want.peak_error[name]


def test_modal_error_refuses_a_system_method_that_gives_no_full_state_model(quarter):
    duck = Duck(quarter, system=lambda: quarter.modal())  # system() returning the modal model
    with pytest.raises(ParameterTypeError, match=r"system=.*expected a MechanicalSystem.*system\(\) method"):
        ss.modal_error(duck)


# ---------------------------------------------------------------- analysis/worksheet.py:_check_model
def test_modal_worksheet_hints_the_half_car_sheet_by_the_protocol(quarter, half):
    with pytest.raises(ParameterTypeError, match=r"model=.*car\.modal\(\).*half_car_worksheet\(car\)"):
        modal_worksheet(Duck(half))
    without = Duck(half, hide=("olley",))  # no Olley report: the half-car sheet is not offered
    with pytest.raises(ParameterTypeError, match=r"model=.*car\.modal\(\)") as info:
        modal_worksheet(without)
    assert "half_car_worksheet" not in str(info.value)


# ---------------------------------------------------------------- analysis/worksheet.py:half_car_worksheet
def test_half_car_worksheet_takes_any_car_with_the_protocol(half):
    assert half_car_sheet_lacks(half) == ()
    assert str(half_car_worksheet(Duck(half))) == str(half_car_worksheet(half))
    rigid = ss.HalfCar.mini_baja(tires=False)  # no tires: the tire values are not read
    assert half_car_sheet_lacks(Duck(rigid, hide=("static_tire_loads",))) == ()


def test_half_car_worksheet_refuses_what_lacks_the_protocol(quarter, half):
    with pytest.raises(ParameterTypeError, match=r"car=.*HalfCar.*it has no olley\(\), oscillation_centres\(\), "
                                                 r".* more\).*modal_worksheet\(car\.modal\(\)\)"):
        half_car_worksheet(quarter)
    with pytest.raises(ParameterTypeError, match=r"car=.*it has no static_tire_loads\).*modal_worksheet"):
        half_car_worksheet(Duck(half, hide=("static_tire_loads",)))  # with tires the sheet reads their loads


# ---------------------------------------------------------------- cli/demo.py:print_worksheet
def _printed(car, **kw) -> str:
    out = io.StringIO()
    print_worksheet(car, out, **kw)
    return out.getvalue()


def test_cli_worksheet_chooses_the_sheet_by_capability(quarter, half):
    assert _printed(Duck(half)) == _printed(half)  # the half-car sheet, with Olley's report
    assert "Olley" in _printed(half)
    assert _printed(Duck(quarter), zeta=(0.3, 0.3)) == _printed(quarter, zeta=(0.3, 0.3))


def test_cli_worksheet_of_another_car_lists_its_declared_fields(half):
    # a two-axle car without Olley's report: the modal sheet of car.modal(), its parameters from its field table
    text = _printed(Duck(half, hide=("olley",)))
    assert "Olley" not in text
    assert str(modal_worksheet(half.modal())).split("Degrees of freedom")[1] in text
    body = next(f for f in half.parameter_fields() if f.name == "body_mass")
    assert re.search(rf"^\s+{re.escape(body.description)}\s+{half.body_mass:.6g} kg$", text, re.MULTILINE)
    assert "modal damping ratios" in text
