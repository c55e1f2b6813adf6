"""sweep: the progress flag checked.

Moved verbatim from tests/test_probe_api.py (issue 16: tests laid out like the package)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

import suspension_ss as ss  # noqa: E402
from suspension_ss.errors import ParameterTypeError  # noqa: E402

@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _damper_car():
    return ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None)


def test_sweep_progress_is_a_bool():
    car = _damper_car()
    with pytest.raises(ParameterTypeError, match=r"progress='no': expected True or False"):
        ss.sweep(car.replace, {"suspension_damping": [300.0, 600.0]}, road=ss.ISO8608Road("C", seed=1),
                 speed=10.0, metrics=["a_w"], method="spectral", progress="no")
