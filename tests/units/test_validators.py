"""The validators of _checks.py (issue 16 item 3): one time grid, integer, seed and output-list check.

Each is used everywhere its kind of argument is accepted, so the same bad value gets the same
message from every entry point; each message names the parameter, its value and the fix.
"""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import _checks, iso2631
from suspension_ss.analysis.fourier import fourier_series
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, UnitError
from suspension_ss.plots.time import plot_response
from suspension_ss.roads import ISO8608Road
from suspension_ss.solvers import signals
from suspension_ss.solvers.pade import pade_road_model
from suspension_ss.sweeps.core import check_seed

T = np.linspace(0.0, 1.0, 1001)


@pytest.fixture(scope="module")
def car():
    return ss.QuarterCar.mini_baja().modal((0.5, 0.15))


def test_one_time_grid_and_one_tolerance():
    assert signals.time_grid is _checks.time_grid and signals.UNIFORM_RTOL is _checks.UNIFORM_RTOL
    assert iso2631.UNIFORM_RTOL is _checks.UNIFORM_RTOL
    # a quantity in ms is converted (numpy alone would take 250 ms as 250 s)
    q = ss.unit_registry().Quantity(np.array([0.0, 250.0, 500.0]), "ms")
    np.testing.assert_array_equal(_checks.time_grid(q), [0.0, 0.25, 0.5])
    assert _checks.grid_step(T) == pytest.approx(1e-3, rel=1e-15)  # (1 - 0) / 1000, one rounding


BAD_GRIDS = [
    ([0.0], InvalidParameterError, r"t has shape \(1,\): expected a 1-D array of at least 2 times.*linspace"),
    ([0.0, 0.1, 0.1, 0.2], InvalidParameterError, r"t must be strictly increasing; t\[2\]=0.1 s <= t\[1\]=0.1 s.*sort"),
    ([0.0, 0.1, 0.3], InvalidParameterError, r"t is not uniformly spaced.*t must be uniformly spaced.*linspace.*resample"),
    ([0.0, np.nan], InvalidParameterError, r"t contains nan.*must be finite"),
    (["a", "b"], ParameterTypeError, r"t=.*expected a real numeric array"),
]


@pytest.mark.parametrize(("t", "error", "match"), BAD_GRIDS)
def test_bad_grid_same_message_everywhere(car, t, error, match):
    with pytest.raises(error, match=match):
        ss.simulate(car, np.zeros(len(t)), t=t)
    with pytest.raises(error, match=match):
        iso2631.weighted_signal(t, np.zeros(len(t)))
    with pytest.raises(UnitError, match=r"t=.*expected a time"):
        _checks.time_grid(ss.unit_registry().Quantity(T, "m"))


def test_uniform_tolerance_bounds():
    # the bound is relative to the step: a deviation of 0.5e-6 dt passes, 2e-6 dt fails
    dt = 1e-3
    assert _checks.uniform_steps(np.array([dt, dt * (1 + 0.5e-6)]), dt)
    assert not _checks.uniform_steps(np.array([dt, dt * (1 + 2e-6)]), dt)
    assert _checks.uniform_steps(np.array([]), dt)


def test_stream_chunks_use_the_same_tolerance(car):
    t = np.arange(5) * 1e-3
    t[3] += 2e-6 * 1e-3  # 2e-6 of a step: beyond UNIFORM_RTOL
    with pytest.raises(InvalidParameterError, match=r"chunks\[0\] times step by .* not dt=0.001 s"):
        list(ss.stream(car, [(t, np.zeros(5))], dt=1e-3))


def test_integer():
    assert _checks.integer(np.int64(3), "n", minimum=0) == 3
    with pytest.raises(ParameterTypeError, match=r"n=3.0: expected an integer >= 0"):
        _checks.integer(3.0, "n", minimum=0)
    with pytest.raises(ParameterTypeError, match=r"n=True: expected an integer$"):
        _checks.integer(True, "n")
    with pytest.raises(InvalidParameterError, match=r"n=-1: expected an integer >= 0 \(e.g. 8\)"):
        _checks.integer(-1, "n", minimum=0, example=" (e.g. 8)")


def test_integer_everywhere(car):
    with pytest.raises(InvalidParameterError, match=r"n_max=-1: expected an integer >= 0"):
        fourier_series(np.sin, 2 * np.pi, -1)
    with pytest.raises(ParameterTypeError, match=r"order=2.0: expected an integer >= 1"):
        pade_road_model(ss.HalfCar.mini_baja().modal((0.3, 0.3, 0.2, 0.2)), speed=10.0, order=2.0)
    with pytest.raises(ParameterTypeError, match=r"n_points=100.0: expected an integer \(e.g. "):
        ss.spectral_response(car, ISO8608Road("C"), speed=10.0, n_points=100.0)
    with pytest.raises(ParameterTypeError, match=r"mode=True: expected an integer \(a mode index\)"):
        ss.QuarterCar.mini_baja().with_damping_ratio(0.2, True)


def test_seed():
    assert _checks.seed(None) is None and _checks.seed(np.uint8(4)) == 4
    rng = np.random.default_rng(0)
    assert _checks.seed(rng, generator=True) is rng
    with pytest.raises(ParameterTypeError, match=r"seed=Generator.*expected a non-negative int \(e.g. 0\) or None"):
        _checks.seed(rng)
    with pytest.raises(InvalidParameterError, match=r"seed=-1: expected a non-negative int"):
        check_seed(-1)
    with pytest.raises(InvalidParameterError, match=r"seed=-1: expected a non-negative int.*Generator or None"):
        ISO8608Road("C", seed=-1)
    with pytest.raises(ParameterTypeError, match=r"seed='1': expected a non-negative int"):
        ISO8608Road("C", seed="1")


def test_output_list(car):
    names = car.output_names
    assert _checks.output_list("body", names, "car", action="simulate") == ["body"]
    with pytest.raises(InvalidParameterError, match=r"outputs names 'nope': output='nope' is not an output of car"):
        _checks.output_list(["nope"], names, "car", action="simulate")
    t = np.linspace(0, 0.1, 101)
    with pytest.raises(InvalidParameterError, match=r"outputs names 'body' twice: give each output once"):
        ss.simulate(car, np.zeros(t.size), t=t, outputs=["body", "body"])
    response = ss.simulate(car, np.zeros(t.size), t=t)
    with pytest.raises(InvalidParameterError, match=r"outputs names 'body' twice"):
        plot_response(response, outputs=["body", "body"])
    with pytest.raises(InvalidParameterError, match=r"outputs=\[\]: nothing to simulate.*asks for nothing"):
        ss.simulate(car, np.zeros(t.size), t=t, outputs=[])
    with pytest.raises(ParameterTypeError, match=r"outputs=5: expected an output name"):
        ss.simulate(car, np.zeros(t.size), t=t, outputs=5)
