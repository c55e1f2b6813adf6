"""best_design against a brute-force numpy search of the same dataset, and its typed errors."""

import itertools

import numpy as np
import pytest
import xarray as xr

import suspension_ss as ss
from suspension_ss.sweeps import sweep


@pytest.fixture(scope="module")
def ds(base, road):
    grid = {"suspension_damping": np.linspace(300.0, 2400.0, 5), "suspension_stiffness": [8e3, 11e3, 15e3, 20e3]}
    return sweep(base.replace, grid, road=road, speed=10.0, domain="spectral", progress=False,
                 metrics=["a_w", "tire_load_rms", "rms:suspension_travel"])


def brute_force(ds, objective, bounds):
    """Loop over every cell: the feasible one of least objective (first in C order on ties)."""
    best, where = np.inf, None
    dims = ds[objective].dims
    for idx in itertools.product(*(range(ds.sizes[d]) for d in dims)):
        cell = ds.isel(dict(zip(dims, idx)))
        if all(float(cell[k]) <= b for k, b in bounds.items()) and float(cell[objective]) < best:
            best, where = float(cell[objective]), dict(zip(dims, idx))
    return best, where


@pytest.mark.parametrize("quantile", [0.3, 0.6, 1.0])
def test_against_brute_force(ds, quantile):
    bounds = {"tire_load_rms": float(ds["tire_load_rms"].quantile(quantile)),
              "rms:suspension_travel": float(ds["rms:suspension_travel"].quantile(0.7))}
    data = ds.copy()
    value, where = brute_force(data, "a_w", bounds)
    if where is None:
        with pytest.raises(ss.InvalidParameterError):
            ss.best_design(data, "a_w", bounds)
        return
    best = ss.best_design(data, "a_w", bounds)
    assert best.value == value and best.cell == where
    assert best.parameters["suspension_damping"] == float(ds["suspension_damping"][where["suspension_damping"]])
    assert best.metrics["tire_load_rms"] <= bounds["tire_load_rms"]
    assert best.metrics["a_w"] == value
    mask = np.ones(data["a_w"].shape, bool)
    for k, b in bounds.items():
        mask &= data[k].values <= b
    assert np.array_equal(data["feasible"].values, mask) and best.n_feasible == mask.sum()
    assert np.array_equal(best.feasible.values, mask)


def test_no_constraint_is_the_global_minimum(ds):
    best = ss.best_design(ds.copy(), "a_w")
    assert best.value == float(ds["a_w"].min())


def test_no_feasible_cell_names_the_binding_constraint(ds):
    data = ds.copy()
    low = float(ds["rms:suspension_travel"].min()) / 2
    with pytest.raises(ss.InvalidParameterError, match=r"rms:suspension_travel <= .* holds in 0 of 20.*"
                                                       r"binding alone: \['rms:suspension_travel'\]"):
        ss.best_design(data, "a_w", {"tire_load_rms": 10.0, "rms:suspension_travel": low})
    assert not data["feasible"].any()


def test_unknown_metric(ds):
    with pytest.raises(ss.InvalidParameterError, match="'vdv' is not a metric of this dataset"):
        ss.best_design(ds.copy(), "vdv")
    with pytest.raises(ss.InvalidParameterError, match="constraints='peak:body'"):
        ss.best_design(ds.copy(), "a_w", {"peak:body": 1.0})


def test_bad_bounds(ds):
    with pytest.raises(ss.ParameterTypeError, match="constraints"):
        ss.best_design(ds.copy(), "a_w", [("tire_load_rms", 0.1)])
    with pytest.raises(ss.ParameterTypeError, match=r"constraints\['tire_load_rms'\]"):
        ss.best_design(ds.copy(), "a_w", {"tire_load_rms": [0.1]})
    with pytest.raises(ss.InvalidParameterError, match="nan"):
        ss.best_design(ds.copy(), "a_w", {"tire_load_rms": float("nan")})
    with pytest.raises(ss.ParameterTypeError, match="ds="):
        ss.best_design({"a_w": 1}, "a_w")
    with pytest.raises(ss.InvalidParameterError, match="reduce='min'"):
        ss.best_design(ds.copy(), "a_w", reduce="min")


def test_quantity_bound_is_converted():
    data = xr.Dataset({"a_w": (("k",), [1.0, 0.5, 0.2]),
                       "travel_peak": (("k",), [0.01, 0.02, 0.03], {"units": "m"})}, coords={"k": [1.0, 2.0, 3.0]})
    best = ss.best_design(data, "a_w", {"travel_peak": "1 in"})  # 0.0254 m: the second cell
    assert best.parameters == {"k": 2.0} and best.constraints == {"travel_peak": pytest.approx(0.0254, rel=1e-15)}
    with pytest.raises(ss.UnitError, match="travel_peak"):
        ss.best_design(data, "a_w", {"travel_peak": "1 s"})
    generic = data.rename({"travel_peak": "rms:stroke"})  # a generic metric is in the output's SI unit
    generic["rms:stroke"].attrs["units"] = ""
    assert ss.best_design(generic, "a_w", {"rms:stroke": "1 in"}).constraints == {"rms:stroke": 0.0254}


def test_per_axle_metric():
    rng = np.random.default_rng(0)
    data = xr.Dataset({"a_w": (("k", "c"), rng.random((3, 4))),
                       "tire_load_rms": (("k", "c", "axle"), rng.random((3, 4, 2)))},
                      coords={"k": [1.0, 2.0, 3.0], "c": [1.0, 2.0, 3.0, 4.0], "axle": ["front", "rear"]})
    with pytest.raises(ss.InvalidParameterError, match=r"per axle.*ds.sel\(axle='front'\).*reduce='max'"):
        ss.best_design(data, "a_w", {"tire_load_rms": 0.7})
    best = ss.best_design(data, "a_w", {"tire_load_rms": 0.7}, reduce="max")
    worst = data["tire_load_rms"].max("axle")
    value, where = brute_force(data.assign(worst=worst), "a_w", {"worst": 0.7})
    assert best.value == value and best.cell == where
    front = ss.best_design(data.sel(axle="front"), "a_w", {"tire_load_rms": 0.7})
    value, where = brute_force(data.sel(axle="front"), "a_w", {"tire_load_rms": 0.7})
    assert front.value == value and front.cell == where
    assert best.to_xarray()["a_w"] == value
