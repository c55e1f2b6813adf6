"""``to_xarray()`` of the paper's results: Figure9 and Exceedance, against the paper's sheet values."""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.paper.figure9 import exceedance, paper_figure9

FT, INCH = 0.3048, 0.0254  # exact (international foot and inch)


def test_figure9_to_xarray_and_the_sheet_lines():
    fig = paper_figure9(convention="paper")  # the sheet's b - a
    ds = fig.to_xarray()
    assert ds["shock"].dims == ("time",) and ds["time"].attrs["units"] == "s"
    for name in ("chassis", "wheel_centre", "road", "mount", "shock"):
        assert ds[name].attrs["units"] == "m"
        np.testing.assert_array_equal(ds[name].values, getattr(fig, name))
    # the sheet's equilibrium shock position 0.75 ft and its maximum extension 2 in above it
    assert ds.attrs["equilibrium"] == pytest.approx(0.75 * FT, rel=1e-15)
    assert ds.attrs["max_extension"] == pytest.approx(0.75 * FT + 2 * INCH, rel=1e-15)
    np.testing.assert_allclose(ds["shock"].values, ds["chassis"].values - ds["mount"].values, atol=1e-15)
    ex = fig.exceedance.to_xarray()
    assert ex["limit"].attrs["units"] == "m" and ex.attrs["output"] == "shock"
    assert ex["excess"].item() == fig.exceedance.excess == ds.attrs["excess"]
    assert ds.attrs["convention"] == "paper" and paper_figure9().to_xarray().attrs["convention"] == "virtual_work"


def test_exceedance_carries_the_output_unit():
    t = np.linspace(0.0, 2.0, 2001)
    resp = ss.simulate(ss.QuarterCar.mini_baja().modal(), ss.paper_road(), speed="10 mph", t=t)
    ex = exceedance(resp, "tire_force", "100 lbf")
    ds = ex.to_xarray()
    assert ex.unit == "N" and ds["limit"].attrs["units"] == "N" and ds["peak_time"].attrs["units"] == "s"
    assert ds["limit"].item() == pytest.approx(100 * 4.4482216152605, rel=1e-12)  # 1 lbf = 4.4482216152605 N
    assert ds["excess"].item() == pytest.approx(ex.peak - ex.limit, rel=1e-15)
    assert ds["n_intervals"].item() == len(ex.intervals)
