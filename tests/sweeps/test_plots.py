"""plots.sweeps: carpet (metric and parameter planes) and Pareto plots return their axes."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

from suspension_ss.errors import InvalidParameterError
from suspension_ss.plots.sweeps import carpet, pareto
from suspension_ss.sweeps import optimize, pareto_front, sweep


@pytest.fixture(scope="module")
def ds(base, road):
    return sweep(base.replace, {"suspension_damping": np.linspace(200, 2000, 5),
                                "suspension_stiffness": np.linspace(8e3, 16e3, 4)},
                 road=road, speed=10.0, metrics=["a_w", "tire_load_rms", "travel_rms"], domain="spectral",
                 progress=False)


def test_carpet_in_the_metric_plane(ds):
    ax = carpet(ds, x="a_w", y="tire_load_rms", label="Mini-Baja")
    assert len(ax.lines) == 5 + 4
    assert ax.get_xlabel() == "ISO 2631-1 Wk-weighted r.m.s. body acceleration [m/s^2]"  # long_name, units
    np.testing.assert_array_equal(ax.lines[0].get_xdata(), ds["a_w"].values[:, 0])


def test_carpet_in_the_parameter_plane_with_the_chosen_design(ds, base, road):
    res = optimize(base.replace, {"suspension_damping": (200.0, 2000.0), "suspension_stiffness": (8e3, 16e3)},
                   objective="a_w", road=road, speed=10.0, domain="spectral")
    fig, ax = plt.subplots()
    out = carpet(ds, x="suspension_damping", y="suspension_stiffness", metric="a_w", ax=ax, chosen=res)
    assert out is ax
    star = ax.lines[-1]
    assert star.get_xdata()[0] == pytest.approx(res.parameters["suspension_damping"])


def test_pareto_marks_the_chosen_design(ds):
    front = pareto_front(ds, minimize=["a_w", "tire_load_rms"])
    ax = pareto(ds, x="a_w", y="tire_load_rms", front=front, chosen=0, label="front")
    assert [line.get_label() for line in ax.lines] == ["designs", "front", "chosen design"]
    assert ax.lines[-1].get_xdata()[0] == front["a_w"].values[0]
    assert pareto(ds, "a_w", "travel_rms").get_ylabel() == "r.m.s. suspension travel [m]"


def test_bad_names(ds):
    with pytest.raises(InvalidParameterError, match="give two metrics"):
        carpet(ds, x="a_w", y="suspension_damping")
    with pytest.raises(InvalidParameterError, match="name the metric to contour"):
        carpet(ds, x="suspension_damping", y="suspension_stiffness")
    with pytest.raises(InvalidParameterError, match="'vdv' is not a metric"):
        pareto(ds, x="a_w", y="vdv")
    with pytest.raises(InvalidParameterError, match="does not give"):
        pareto(ds, x="a_w", y="tire_load_rms", chosen={"a_w": 1.0})
