"""ss.pareto_front: exact fronts on synthetic grids, and the front of a real sweep."""

import numpy as np
import pytest
import xarray as xr

from suspension_ss.errors import InvalidParameterError, ParameterTypeError
from suspension_ss.sweeps import pareto_front, sweep
from suspension_ss.sweeps.pareto import non_dominated


def _brute_force(points):
    pts = np.asarray(points, float)
    dominated = [(np.all(pts <= p, axis=1) & np.any(pts < p, axis=1)).any() for p in pts]
    return ~np.array(dominated)


@pytest.fixture(scope="module")
def synthetic():
    """f1 = x, f2 = (1 - x)^2 + y^2: the front is exactly the row y = 0 (every x)."""
    x = np.linspace(0.0, 1.0, 11)
    y = np.linspace(-1.0, 1.0, 9)
    xx, yy = np.meshgrid(x, y, indexing="ij")
    return xr.Dataset({"f1": (("x", "y"), xx), "f2": (("x", "y"), (1 - xx) ** 2 + yy**2)},
                      coords={"x": ("x", x, {"units": "m"}), "y": y}, attrs={"method": "synthetic"})


def test_known_front_is_exact(synthetic):
    front = pareto_front(synthetic, minimize=["f1", "f2"])
    assert front.sizes["design"] == 11
    assert np.all(front["y"].values == 0.0)
    np.testing.assert_array_equal(front["x"].values, synthetic["x"].values)  # sorted by f1
    np.testing.assert_array_equal(front["cell"].values, np.arange(11) * 9 + 4)
    assert front["x"].attrs["units"] == "m"
    assert front.attrs["pareto_minimize"] == ["f1", "f2"] and front.attrs["method"] == "synthetic"
    table = front.to_dataframe()
    assert {"f1", "f2"} <= set(table.columns)


def test_maximize_flips_an_objective(synthetic):
    ds = synthetic.assign(g2=-synthetic["f2"])
    front = pareto_front(ds, minimize="f1", maximize="g2")
    np.testing.assert_array_equal(front["cell"].values, pareto_front(synthetic, ["f1", "f2"])["cell"].values)


def test_random_points_with_ties_match_brute_force():
    rng = np.random.default_rng(0)
    for k in (2, 3):
        pts = rng.integers(0, 12, size=(400, k)).astype(float)
        np.testing.assert_array_equal(non_dominated(pts), _brute_force(pts))


def test_nan_cells_are_left_out(synthetic):
    ds = synthetic.copy(deep=True)
    ds["f2"][0, 4] = np.nan  # the front's first member (x = 0, y = 0) was not computed
    front = pareto_front(ds, minimize=["f1", "f2"])
    assert 4 not in front["cell"].values
    assert front["x"].values[0] == 0.0 and abs(front["y"].values[0]) == 0.25  # next best at x = 0


def test_front_of_a_sweep_is_non_dominated(base, road):
    ds = sweep(base.replace, {"suspension_damping": np.linspace(200, 3000, 8),
                              "suspension_stiffness": np.linspace(6e3, 20e3, 6)},
               road=road, speed=10.0, metrics=["a_w", "tire_load_rms", "travel_rms"], domain="spectral",
               progress=False)
    front = pareto_front(ds, minimize=["a_w", "tire_load_rms"])
    pts = np.stack([ds["a_w"].values.ravel(), ds["tire_load_rms"].values.ravel()], axis=1)
    np.testing.assert_array_equal(np.sort(front["cell"].values), np.flatnonzero(_brute_force(pts)))
    assert {"suspension_damping", "suspension_stiffness", "travel_rms"} <= set(front.variables)


def test_bad_inputs(synthetic):
    with pytest.raises(InvalidParameterError, match="'f3', which is not a variable"):
        pareto_front(synthetic, minimize=["f1", "f3"])
    with pytest.raises(InvalidParameterError, match="names no metric"):
        pareto_front(synthetic, minimize=[])
    with pytest.raises(InvalidParameterError, match="named twice"):
        pareto_front(synthetic, minimize=["f1"], maximize=["f1"])
    with pytest.raises(ParameterTypeError, match="expected an xarray.Dataset"):
        pareto_front({"f1": [1.0]}, minimize=["f1"])
    with pytest.raises(InvalidParameterError, match="all NaN"):
        pareto_front(synthetic * np.nan, minimize=["f1"])
