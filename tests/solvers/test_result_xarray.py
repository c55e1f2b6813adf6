"""``to_xarray()`` of the solvers' results: FrequencyResponse (frequency_response) and Excursion."""

import math

import control as ct
import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.solvers.frequency import FrequencyResponse
from suspension_ss.solvers.limits import find_excursions


def test_frequency_response_to_xarray_units_and_the_static_gain():
    car = ss.QuarterCar.mini_baja().modal()
    omega = np.array([0.0, 1.0, 10.0, 100.0])
    resp = ss.frequency_response(car, omega)
    assert isinstance(resp, FrequencyResponse) and isinstance(resp, ct.FrequencyResponseData)
    ds = resp.to_xarray()
    assert ds["response"].dims == ("output", "input", "frequency")
    assert ds["frequency"].attrs["units"] == "Hz" and ds["omega"].attrs["units"] == "rad/s"
    np.testing.assert_allclose(ds["frequency"].values, omega / (2 * np.pi), rtol=1e-15)
    np.testing.assert_array_equal(ds["omega"].values, omega)
    np.testing.assert_array_equal(ds["response"].values, resp.frdata)
    units = dict(zip(ds["output"].values, ds["response"].attrs["units"]))
    assert units["body"] == ["-"] and units["body_accel"] == ["(m/s^2)/m"] and units["tire_force"] == ["N/m"]
    # at f = 0 body and wheel follow the road (static gain 1), the suspension travel and the dynamic
    # tire force stay 0, and so does the shock stroke (the arm pivots on the body): round-off only
    h0 = ds["response"].sel(input="road", frequency=0.0)
    for name in ("body", "wheel"):
        assert h0.sel(output=name).item() == pytest.approx(1.0, abs=1e-12)
    for name in ("suspension_travel", "tire_force", "stroke"):
        assert abs(h0.sel(output=name).item()) < 1e-9
    # indexing by name keeps python-control's behaviour
    assert isinstance(resp["body", "road"], ct.FrequencyResponseData)


def test_excursion_to_xarray_on_a_sine():
    # sin(2 pi t) > 0.5 from t = 1/12 to 5/12 (arcsin 0.5 = pi/6): duration 1/3 s; linear interpolation
    # between samples 1e-4 s apart is off by ~(w dt)^2/(8 w) tan(pi/6) = 1.5e-9 s.
    t = np.linspace(0.0, 1.0, 10001)
    (ex,) = find_excursions(t, np.sin(2 * np.pi * t), 0.5)
    ds = ex.to_xarray()
    assert ds.sizes == {} and ds["start_time"].attrs["units"] == "s" and ds["start_distance"].attrs["units"] == "m"
    assert ds["start_time"].item() == ex.start_time and ds["peak"].item() == ex.peak
    assert math.isnan(ds["start_distance"].item())  # no distance known
    assert ds["duration"].item() == pytest.approx(1 / 3, abs=1e-8)
    assert ds["excess"].item() == pytest.approx(0.5, abs=1e-6)  # peak 1 (sampled at t = 0.25 exactly)
