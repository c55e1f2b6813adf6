"""The result family: every result type has ``to_xarray()`` and ``to_pandas()``, every variable and
coordinate of its Dataset has a unit, and a stack's ``design`` dimension comes first."""

import numpy as np
import pytest
import xarray as xr

import suspension_ss as ss
from suspension_ss.analysis import iso2631
from suspension_ss.analysis.fourier import FourierSeries
from suspension_ss.analysis.periodic import PeriodicResponse, periodic_response
from suspension_ss.analysis.ride import LimitExceedance, road_holding, working_space
from suspension_ss.paper.figure9 import Figure9
from suspension_ss.scenarios.scenario import ResultTable
from suspension_ss.solvers.frequency import FrequencyResponse
from suspension_ss.solvers.limits import Excursion

RESULT_TYPES = [ss.SpectralResponse, iso2631.ComfortResult, ss.RoadHolding, LimitExceedance, ss.WorkingSpace,
                Excursion, FourierSeries, PeriodicResponse, FrequencyResponse, ss.ModalError, Figure9,
                ss.Exceedance, ss.OptimizationResult, ss.MonteCarloResult, ss.ScenarioResult, ResultTable,
                ss.TransmissibilityPeaks, ss.BestDesign]


@pytest.mark.parametrize("cls", RESULT_TYPES, ids=lambda c: c.__name__)
def test_every_result_type_converts(cls):
    assert callable(getattr(cls, "to_xarray", None)) and callable(getattr(cls, "to_pandas", None))
    assert cls.to_xarray.__doc__ and "xarray.Dataset" in cls.to_xarray.__doc__


def _results():
    car = ss.QuarterCar.mini_baja()
    stack = ss.stack([car.modal(), car.modal((0.3, 0.1))])
    t = np.linspace(0.0, 2.0, 2001)
    resp = ss.simulate(stack, ss.paper_road(), speed="10 mph", t=t)
    yield "spectral", ss.spectral_response(stack, ss.ISO8608Road("C"), speed=10.0, n_points=101)
    yield "comfort", iso2631.evaluate(resp, settle=0.5)
    yield "road_holding", road_holding(resp)
    yield "working_space", working_space(resp, limits=(0.05, 0.03))
    yield "limit", working_space(resp, limits=(0.05, 0.03)).rebound
    yield "periodic", periodic_response(car.modal(), lambda tt: np.sin(4 * np.pi * tt), 0.5, t[:11], n_max=2)
    yield "frequency", ss.frequency_response(car.modal(), np.array([1.0, 2.0]))


@pytest.mark.parametrize("name, result", list(_results()), ids=lambda v: v if isinstance(v, str) else "")
def test_every_variable_has_a_unit_and_the_design_comes_first(name, result):
    ds = result.to_xarray()
    assert isinstance(ds, xr.Dataset)
    for key, var in ds.variables.items():
        assert "units" in var.attrs, f"{name}: {key} has no units"
        assert isinstance(var.attrs["units"], (str, list)), f"{name}: {key} units {var.attrs['units']!r}"
        if "design" in var.dims:
            assert var.dims[0] == "design", f"{name}: {key} has dims {var.dims}"
    if name not in ("periodic", "frequency"):  # a stack's results
        assert ds.sizes["design"] == 2
    assert len(result.to_pandas()) >= 1
