"""``to_xarray()`` of OptimizationResult and MonteCarloResult, and the sweeps' ``domain=`` (formerly ``method=``)."""

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError
from suspension_ss.sweeps import monte_carlo, optimize, sweep


def _a_w(car, road):
    """The Wk-weighted r.m.s. body acceleration of one design, by spectral_response directly."""
    return ss.spectral_response(car.system(), road, speed=10.0).weighted_rms()


def test_optimization_result_to_xarray(base, road):
    res = optimize(base.replace, {"suspension_damping": (200.0, 3000.0)}, objective="a_w",
                   constraints={"travel_rms": 5e-3}, road=road, speed=10.0, domain="spectral")
    ds = res.to_xarray()
    assert ds["a_w"].dims == ("evaluation",) and ds.sizes["evaluation"] == res.n_evaluations
    np.testing.assert_array_equal(ds["evaluation"].values, np.arange(res.n_evaluations))
    assert ds["a_w"].attrs["units"] == "m/s^2" and ds["travel_rms"].attrs["units"] == "m"
    assert ds["optimum_a_w"].attrs["units"] == "m/s^2" and ds["optimum_suspension_damping"].attrs["units"] == ""
    assert ds["optimum_suspension_damping"].item() == res.parameters["suspension_damping"]
    assert ds.attrs["objective"] == "a_w" and ds.attrs["value"] == res.value and ds.attrs["success"] == 1
    # the optimum's a_w is that of its design evaluated alone (the same integral: round-off only)
    alone = _a_w(base.replace(suspension_damping=res.parameters["suspension_damping"]), road)
    assert ds["optimum_a_w"].item() == pytest.approx(alone, rel=1e-12)


def test_monte_carlo_to_xarray_has_the_design_axis_first(base):
    res = monte_carlo(base.replace, {"suspension_damping": 700.0}, tolerances={"suspension_damping": "10%"},
                      seeds=[0, 1], n=3, speed=10.0, metrics=["a_w"], domain="spectral", progress=False)
    ds = res.to_xarray()
    assert ds["a_w"].dims == ("design", "seed")  # the draws are the designs; samples keeps (seed, draw)
    assert res.samples["a_w"].dims == ("seed", "draw")
    np.testing.assert_array_equal(ds["a_w"].values, res.samples["a_w"].values.T)
    np.testing.assert_array_equal(ds["suspension_damping"].values, res.samples["suspension_damping"].values)
    assert ds["a_w"].attrs["units"] == "m/s^2" and ds["a_w_summary"].dims == ("statistic",)
    assert ds.attrs["draw_seed"] == 0 and ds.attrs["n_samples"] == 6 and ds.attrs["confidence"] == 0.95
    # spectral evaluation: every road seed gives the design's own a_w (computed alone), so the mean is theirs
    draws = ds["suspension_damping"].values
    alone = np.array([_a_w(base.replace(suspension_damping=c), ss.ISO8608Road("C")) for c in draws])
    np.testing.assert_allclose(ds["a_w"].values, np.repeat(alone[:, None], 2, axis=1), rtol=1e-12)
    assert ds["a_w_summary"].sel(statistic="mean").item() == pytest.approx(alone.mean(), rel=1e-12)
    frame = res.to_pandas()
    assert list(frame.index.names) == ["design", "seed"] and len(frame) == 6


def test_sweep_domain_and_the_deprecated_method(base, road):
    grid = {"suspension_damping": [400.0, 800.0]}
    kwargs = dict(road=road, speed=10.0, metrics=["a_w"], progress=False)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        new = sweep(base.replace, grid, domain="spectral", **kwargs)
    assert new.attrs["domain"] == "spectral" and "method" not in new.attrs
    with pytest.warns(FutureWarning, match=r"sweep\(method=\) is renamed domain="):
        old = sweep(base.replace, grid, method="spectral", **kwargs)
    np.testing.assert_array_equal(old["a_w"].values, new["a_w"].values)
    with pytest.raises(InvalidParameterError, match="domain='spectral' and method='time' were both given"):
        sweep(base.replace, grid, domain="spectral", method="time", **kwargs)
    with pytest.warns(FutureWarning, match=r"optimize\(method=\)"):
        optimize(base.replace, {"suspension_damping": (200.0, 3000.0)}, objective="a_w", road=road, speed=10.0,
                 method="spectral")
    with pytest.warns(FutureWarning, match=r"monte_carlo\(method=\)"):
        monte_carlo(base.replace, {"suspension_damping": 700.0}, seeds=[0], speed=10.0, metrics=["a_w"],
                    method="spectral", progress=False)
