"""optimize: batch size, seed, objective and flags checked.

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


OPTIMIZE = dict(objective="a_w", road=ss.ISO8608Road("C", seed=1), speed=10.0, method="spectral")


BOUNDS = {"suspension_damping": (200.0, 3000.0)}


# ------------------------------------------------------------- 5: optimize
def test_optimize_batch_size_is_checked_as_sweep_checks_it():
    car = _damper_car()
    with pytest.raises(InvalidParameterError, match=r"batch_size=0: expected a positive number"):
        ss.optimize(car.replace, BOUNDS, batch_size=0, **OPTIMIZE)
    with pytest.raises(ParameterTypeError, match=r"batch_size=2.5: expected a positive int"):
        ss.optimize(car.replace, BOUNDS, batch_size=2.5, **OPTIMIZE)


@pytest.mark.parametrize("seed, error", [("abc", ParameterTypeError), (1.5, ParameterTypeError),
                                         (True, ParameterTypeError), (-1, InvalidParameterError)])
def test_optimize_seed_is_checked_whatever_the_optimizer(seed, error):
    with pytest.raises(error, match=rf"seed={seed!r}: expected a non-negative int"):
        ss.optimize(_damper_car().replace, BOUNDS, seed=seed, optimizer="SLSQP", **OPTIMIZE)


def test_optimize_objective_is_exactly_one_metric():
    kwargs = {k: v for k, v in OPTIMIZE.items() if k != "objective"}
    with pytest.raises(ParameterTypeError,
                       match=r"objective=\['travel_rms', 'tire_load_rms'\]: optimize takes exactly one metric"):
        ss.optimize(_damper_car().replace, BOUNDS, objective=["travel_rms", "tire_load_rms"], **kwargs)


@pytest.mark.parametrize("flag", ["maximize", "polish"])
def test_optimize_flags_are_bools(flag):
    with pytest.raises(ParameterTypeError, match=rf"{flag}='yes': expected True or False"):
        ss.optimize(_damper_car().replace, BOUNDS, **{flag: "yes"}, **OPTIMIZE)
