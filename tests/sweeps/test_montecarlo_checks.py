"""monte_carlo: road seeds, seed and progress checked.

Moved verbatim from tests/test_probe_api.py (issue 16: tests laid out like the package)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

import suspension_ss as ss  # noqa: E402
from suspension_ss.errors import InvalidParameterError, ParameterTypeError  # noqa: E402

@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _damper_car():
    return ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None)


# ------------------------------------------------------------- 6: monte_carlo seeds
def test_monte_carlo_refuses_repeated_road_seeds():
    kwargs = dict(speed=10.0, metrics=["a_w"], method="spectral", n=2, progress=False)
    car = _damper_car()
    with pytest.raises(InvalidParameterError, match=r"seeds repeats the seed 1 \(at 0 and 1\)"):
        ss.monte_carlo(car.replace, {"suspension_damping": 700.0}, seeds=[1, 1], **kwargs)
    res = ss.monte_carlo(car.replace, {"suspension_damping": 700.0}, seeds=[1, 2], **kwargs)
    assert list(res.samples["seed"].values) == [1, 2]


def test_monte_carlo_seed_and_progress_are_checked():
    kwargs = dict(speed=10.0, metrics=["a_w"], method="spectral", seeds=[0], n=2)
    car = _damper_car()
    with pytest.raises(ParameterTypeError, match=r"seed='abc': expected a non-negative int"):
        ss.monte_carlo(car.replace, {"suspension_damping": 700.0}, seed="abc", progress=False, **kwargs)
    with pytest.raises(ParameterTypeError, match=r"progress='no': expected True or False"):
        ss.monte_carlo(car.replace, {"suspension_damping": 700.0}, progress="no", **kwargs)
