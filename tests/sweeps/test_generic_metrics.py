"""The generic sweep metrics "rms:<output>" and "peak:<output>" against single simulate calls."""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis.spectral import spectral_response
from suspension_ss.sweeps import sweep
from suspension_ss.sweeps.metrics import generic_metric, resolve_metrics

GENERIC = ["rms:body_accel", "peak:body_accel", "rms:tire_force", "peak:suspension_travel"]
# A cell of a sweep runs in a batched stack; the design alone runs the same FOH recursion on one design.
# The batched kernels round the same operations in another order at most (a few eps per step, growing as
# the stable recursion's 16 eps of the state's peak per step; the r.m.s. and peak are then within 1e-12
# relative over 5501 steps, the budget of tests/sweeps/test_sweep.py).
CELL_RTOL = 1e-12


@pytest.fixture(scope="module")
def grid():
    return {"suspension_damping": [300.0, 1200.0], "tire_damping": [0.0, 110.0]}


def test_time_cells_equal_simulate_alone(base, grid, road, t):
    ds = sweep(base.replace, grid, road=road, speed=10.0, t=t, metrics=GENERIC + ["travel_peak"],
               batch_size=3, progress=False)
    for cs in grid["suspension_damping"]:
        for ct in grid["tire_damping"]:
            resp = ss.simulate(base.replace(suspension_damping=cs, tire_damping=ct).system(), road, speed=10.0, t=t)
            cell = ds.sel(suspension_damping=cs, tire_damping=ct)
            for name in GENERIC:
                kind, _, out = name.partition(":")
                expected = resp.rms(out) if kind == "rms" else resp.peak(out).magnitude
                np.testing.assert_allclose(float(cell[name]), expected, rtol=CELL_RTOL, err_msg=name)
            # "peak:suspension_travel" is the named travel_peak by another road
            np.testing.assert_allclose(float(cell["peak:suspension_travel"]), float(cell["travel_peak"]),
                                       rtol=CELL_RTOL)
    assert ds["rms:tire_force"].attrs["long_name"] == "r.m.s. of output 'tire_force' (its SI unit)"


def test_spectral_rms_equals_the_spectral_response(base, road):
    grid = {"suspension_damping": [300.0, 900.0]}
    ds = sweep(base.replace, grid, road=road, speed=10.0, metrics=["rms:suspension_travel", "travel_rms"],
               domain="spectral", progress=False)
    for cs in grid["suspension_damping"]:
        res = spectral_response(base.replace(suspension_damping=cs).system(), road, speed=10.0)
        cell = ds.sel(suspension_damping=cs)
        # both read the same integral of the same PSD: equal to rounding
        np.testing.assert_allclose(float(cell["rms:suspension_travel"]), res.rms("suspension_travel"), rtol=1e-12)
        assert float(cell["rms:suspension_travel"]) == float(cell["travel_rms"])


def test_peak_is_refused_in_the_spectral_domain():
    with pytest.raises(ss.InvalidParameterError, match="peak in time.*rms:stroke"):
        resolve_metrics(["peak:stroke"], "spectral")


def test_unknown_kind_and_unknown_output_are_typed_errors(base, road, t):
    with pytest.raises(ss.InvalidParameterError, match="'mean:body'.*rms:<output>"):
        resolve_metrics(["mean:body"], "time")
    with pytest.raises(ss.InvalidParameterError, match="rms:"):
        generic_metric("rms:")
    with pytest.raises(ss.InvalidParameterError, match="'nope'"):
        sweep(base.replace, {"suspension_damping": [300.0]}, road=road, speed=10.0, t=t, metrics=["rms:nope"],
              progress=False)


def test_optimize_accepts_a_generic_constraint(base, road):
    # the generic names resolve wherever metric names do: a constraint of optimize
    (metric,) = resolve_metrics(["rms:suspension_travel"], "spectral")
    assert metric.outputs == ("suspension_travel",) and metric.spectral
