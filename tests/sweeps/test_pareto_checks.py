"""pareto_front: minimize/maximize checked for type.

Moved verbatim from tests/test_probe_api.py (issue 16: tests laid out like the package)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402

import suspension_ss as ss  # noqa: E402
from suspension_ss.errors import ParameterTypeError  # noqa: E402

@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def dataset():
    x = np.linspace(0.0, 1.0, 5)
    return xr.Dataset({"f1": ("x", x), "f2": ("x", (1 - x) ** 2)}, coords={"x": x})


# ------------------------------------------------------------- 4: pareto_front
@pytest.mark.parametrize("bad", [3, 2.5, object()])
def test_pareto_front_minimize_of_the_wrong_type(dataset, bad):
    with pytest.raises(ParameterTypeError, match=r"minimize=.*: expected a metric name or a list of names"):
        ss.pareto_front(dataset, bad)


def test_pareto_front_maximize_of_the_wrong_type(dataset):
    with pytest.raises(ParameterTypeError, match=r"maximize=7: expected a metric name or a list of names"):
        ss.pareto_front(dataset, "f1", maximize=7)
    # a correct call: f1 up, f2 down along x, so every design is on the front
    assert ss.pareto_front(dataset, ["f1", "f2"]).sizes["design"] == 5
