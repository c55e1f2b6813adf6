"""ss.sweep: each cell equals its design computed alone, for every executor; layout, batching and errors."""

import concurrent.futures
import io
import sys

import warnings

import numpy as np
import pytest
import xarray as xr

import suspension_ss as ss
from suspension_ss.analysis.ride import road_holding, working_space
from suspension_ss.analysis.spectral import spectral_response
from suspension_ss.errors import InvalidParameterError, ParameterTypeError
from suspension_ss.roads import RoadProfile
from suspension_ss.sweeps import Metric, MetricError, SweepError, sweep
from suspension_ss.sweeps import executors as executors_module

distributed = pytest.importorskip("distributed")

TIME_METRICS = ["a_w", "vdv", "mtvv", "crest_factor", "tire_load_rms", "tire_force_rms", "tire_load_min",
                "tire_airborne_time", "travel_peak", "travel_rms"]


def _alone(car, road, t):
    """Every named metric of one design simulated on its own."""
    resp = ss.simulate(car.system(), road, speed=10.0, t=t)
    comfort = ss.iso2631.evaluate(resp, output="body_accel", weighting="Wk")
    holding = road_holding(resp, "tire_force")
    space = working_space(resp, "suspension_travel")
    return {"a_w": comfort.a_w, "vdv": comfort.vdv, "mtvv": comfort.mtvv, "crest_factor": comfort.crest_factor,
            "tire_load_rms": holding.rms_ratio, "tire_force_rms": holding.rms, "tire_load_min": holding.minimum_ratio,
            "tire_airborne_time": holding.airborne_time, "travel_peak": abs(space.peak), "travel_rms": space.rms}


@pytest.fixture(scope="module")
def grid(ureg):
    return {"suspension_damping": np.array([300.0, 900.0, 1800.0]) * ureg("N s/m"), "tire_damping": [0.0, 110.0]}


@pytest.fixture(scope="module")
def serial(base, grid, road, t):
    return sweep(base.replace, grid, road=road, speed=10.0, t=t, metrics=TIME_METRICS, batch_size=4,
                 progress=False)


def test_each_cell_equals_the_design_simulated_alone(serial, base, road, t):
    for cs in serial["suspension_damping"].values:
        for ct in serial["tire_damping"].values:
            alone = _alone(base.replace(suspension_damping=cs, tire_damping=ct), road, t)
            cell = serial.sel(suspension_damping=cs, tire_damping=ct)
            for name in TIME_METRICS:
                np.testing.assert_allclose(float(cell[name]), alone[name], rtol=1e-12, atol=1e-15, err_msg=name)


def test_executors_give_identical_bits(serial, base, grid, road, t):
    kwargs = dict(road=road, speed=10.0, t=t, metrics=TIME_METRICS, batch_size=4, progress=False)
    runs = {"processes": sweep(base.replace, grid, executor="processes", **kwargs)}
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        runs["thread pool"] = sweep(base.replace, grid, executor=pool, **kwargs)
    with distributed.Client(processes=False, n_workers=1, threads_per_worker=2, dashboard_address=None) as client:
        runs["dask client"] = sweep(base.replace, grid, executor=client, **kwargs)
    for label, ds in runs.items():
        for name in TIME_METRICS:
            assert np.array_equal(ds[name].values, serial[name].values), (label, name)
        xr.testing.assert_identical(ds, serial)


@pytest.mark.slow
def test_dask_local_cluster_equals_serial_bit_for_bit(serial, base, grid, road, t):
    ds = sweep(base.replace, grid, road=road, speed=10.0, t=t, metrics=TIME_METRICS, batch_size=4,
               executor="dask", progress=False)
    xr.testing.assert_identical(ds, serial)


def test_spectral_cells_equal_the_spectral_response_alone(base, road):
    grid = {"suspension_damping": [300.0, 900.0], "suspension_stiffness": [8e3, 11e3, 15e3]}
    ds = sweep(base.replace, grid, road=road, speed=10.0, metrics=["a_w", "tire_load_rms", "travel_rms"],
               domain="spectral", batch_size=4, progress=False)
    assert ds.attrs["domain"] == "spectral" and "t" not in ds.attrs
    for cs in grid["suspension_damping"]:
        for ks in grid["suspension_stiffness"]:
            car = base.replace(suspension_damping=cs, suspension_stiffness=ks)
            res = spectral_response(car.system(), road, speed=10.0)
            cell = ds.sel(suspension_damping=cs, suspension_stiffness=ks)
            np.testing.assert_allclose(float(cell["a_w"]), res.weighted_rms("body_accel", "Wk"), rtol=1e-12)
            np.testing.assert_allclose(float(cell["tire_load_rms"]), res.rms("tire_force") / car.static_tire_load,
                                       rtol=1e-12)
            np.testing.assert_allclose(float(cell["travel_rms"]), res.rms("suspension_travel"), rtol=1e-12)


def test_dataset_layout(serial, ureg, t):
    assert serial["a_w"].dims == ("suspension_damping", "tire_damping")
    assert serial["suspension_damping"].attrs["units"] == f"{ureg('N s/m').units:~}"
    assert serial["a_w"].attrs["units"] == "m/s^2" and serial["travel_peak"].attrs["units"] == "m"
    assert serial["tire_load_rms"].attrs["units"] == ""
    assert serial.attrs["domain"] == "time" and serial.attrs["speed"] == 10.0
    assert "ISO8608Road" in serial.attrs["road"]
    np.testing.assert_array_equal(serial.attrs["t"], t)
    assert "completed" not in serial


def test_tuple_axis_is_an_integer_dimension_with_the_tuples_as_a_coordinate(modal_car, road, t_modal):
    zetas = [(0.2, 0.1), (0.3, 0.15), (0.5, 0.15)]
    ds = sweep(lambda zeta: modal_car.replace(zeta=zeta), {"zeta": zetas}, road=road, speed=10.0, t=t_modal,
               metrics="a_w", progress=False)
    assert ds["zeta"].values.tolist() == [0, 1, 2]
    assert list(ds["zeta_value"].values) == zetas
    for i, zeta in enumerate(zetas):
        with warnings.catch_warnings():  # the sweep's own settings: its road-step warning is not the point
            warnings.simplefilter("ignore", ss.TimeStepWarning)
            resp = ss.simulate(modal_car.modal(zeta), road, speed=10.0, t=t_modal)
        np.testing.assert_allclose(ds["a_w"].values[i], ss.iso2631.evaluate(resp).a_w, rtol=1e-12)


def test_designs_run_in_stacks_of_batch_size_and_the_road_is_evaluated_once(base, road, t, monkeypatch):
    sizes = []
    real = executors_module.simulate

    def counting(model, *args, **kwargs):
        sizes.append(model.n_designs)
        return real(model, *args, **kwargs)

    monkeypatch.setattr(executors_module, "simulate", counting)
    counted = CountingRoad(road)
    sweep(base.replace, {"suspension_damping": np.linspace(300, 1500, 10)}, road=counted, speed=10.0, t=t,
          metrics=["a_w"], batch_size=4, progress=False)
    assert sizes == [1, 4, 4, 2]  # the probe of the first design, then three stacks
    assert counted.calls == [t.size, t.size]  # elevation and slope on the time grid, once


class CountingRoad(RoadProfile):
    """A road that counts its evaluations."""

    def __init__(self, inner):
        self.inner, self.calls = inner, []

    def _elevation(self, s):
        self.calls.append(s.size)
        return self.inner.elevation(s)

    def _slope(self, s):
        self.calls.append(s.size)
        return self.inner.slope(s)


def test_callable_metrics_and_metric_objects(base, road, t):
    def peak_accel(resp):
        return np.abs(resp.output("body_accel")).max(axis=-1)

    ds = sweep(base.replace, {"suspension_damping": [400.0, 800.0]}, road=road, speed=10.0, t=t,
               metrics=[peak_accel, Metric("wheel_peak", lambda r: np.abs(r.output("wheel")).max(axis=-1),
                                           units="m", outputs=("wheel",))], progress=False)
    resp = ss.simulate(base.replace(suspension_damping=800.0).system(), road, speed=10.0, t=t)
    assert ds["peak_accel"].values[1] == pytest.approx(np.abs(resp.output("body_accel")).max(), rel=1e-12)
    assert ds["wheel_peak"].attrs["units"] == "m"


class FakeTerminal(io.StringIO):
    """A stderr that says it is a terminal."""

    def isatty(self):
        return True


def test_progress_bar_over_batches_on_a_terminal(base, road, monkeypatch):
    fake = FakeTerminal()
    monkeypatch.setattr(sys, "stderr", fake)
    kwargs = dict(road=road, speed=10.0, metrics=["a_w"], domain="spectral", batch_size=1)
    sweep(base.replace, {"suspension_damping": [400.0, 800.0, 1200.0]}, **kwargs)
    assert "sweep" in fake.getvalue() and "3/3" in fake.getvalue()
    quiet = FakeTerminal()
    monkeypatch.setattr(sys, "stderr", quiet)
    sweep(base.replace, {"suspension_damping": [400.0, 800.0, 1200.0]}, progress=False, **kwargs)
    assert quiet.getvalue() == ""


def test_no_progress_bar_when_stderr_is_not_a_terminal(base, road, capsys):
    sweep(base.replace, {"suspension_damping": [400.0, 800.0]}, road=road, speed=10.0, metrics=["a_w"],
          domain="spectral", batch_size=1, progress=True)
    assert capsys.readouterr().err == ""


# ---------------------------------------------------------------- bad inputs
@pytest.mark.parametrize("grid, error, match", [
    ({"suspension_dampnig": [1.0]}, InvalidParameterError, "suspension_dampnig.*not a parameter"),
    ({"suspension_damping": []}, InvalidParameterError, r"grid\['suspension_damping'\] is empty"),
    ({}, InvalidParameterError, "sweeps nothing"),
    ({"suspension_damping": 700.0}, ParameterTypeError, "single value"),
    ({"suspension_damping": [700.0, 700.0]}, InvalidParameterError, "repeats the value 700.0"),
    ({"suspension_damping": [700.0, np.nan]}, InvalidParameterError, "must be finite"),
    ([700.0], ParameterTypeError, "expected a mapping"),
])
def test_bad_grids(base, road, grid, error, match):
    with pytest.raises(error, match=match):
        sweep(base.replace, grid, road=road, speed=10.0, metrics=["a_w"], domain="spectral", progress=False)


def test_unknown_parameter_of_a_plain_function_builder(road):
    def build(suspension_damping):
        return ss.QuarterCar(80, 4, 11e3, 130e3, suspension_damping)

    with pytest.raises(InvalidParameterError, match="'tire_damping', which is not a parameter of the builder"):
        sweep(build, {"tire_damping": [1.0]}, road=road, speed=10.0, metrics="a_w", domain="spectral")
    with pytest.raises(InvalidParameterError, match="needs the parameter 'suspension_damping'"):
        sweep(lambda suspension_damping, k: build(suspension_damping), {"k": [1.0]}, road=road, speed=10.0,
              metrics="a_w", domain="spectral")


@pytest.mark.parametrize("metrics, match", [
    (["a_w", "comfort"], "'comfort', which is not a known metric"),
    ([], "metrics is empty"),
    (["a_w", "a_w"], "names 'a_w' twice"),
    ([lambda r: r], "has no usable name"),
])
def test_bad_metrics(base, road, metrics, match):
    with pytest.raises(InvalidParameterError, match=match):
        sweep(base.replace, {"suspension_damping": [700.0]}, road=road, speed=10.0, metrics=metrics,
              domain="spectral")


def test_time_history_metrics_are_refused_by_the_spectral_method(base, road):
    with pytest.raises(InvalidParameterError, match="'vdv' needs a time history"):
        sweep(base.replace, {"suspension_damping": [700.0]}, road=road, speed=10.0, metrics=["vdv"],
              domain="spectral")


def test_bad_time_grids_and_methods(base, road):
    grid = {"suspension_damping": [700.0]}
    with pytest.raises(InvalidParameterError, match="domain='time' simulates the designs and needs a time grid"):
        sweep(base.replace, grid, road=road, speed=10.0, metrics="a_w")
    with pytest.raises(InvalidParameterError, match="needs at least settle"):  # iso2631's own error, at once
        sweep(base.replace, grid, road=road, speed=10.0, metrics="a_w", t=np.linspace(0, 2, 2001))
    with pytest.raises(InvalidParameterError, match="domain='fast'"):
        sweep(base.replace, grid, road=road, speed=10.0, metrics="a_w", domain="fast")
    with pytest.raises(InvalidParameterError, match="batch_size=0"):
        sweep(base.replace, grid, road=road, speed=10.0, metrics="a_w", domain="spectral", batch_size=0)


def test_bad_executors(base, road, t):
    grid = {"suspension_damping": [700.0]}
    with pytest.raises(InvalidParameterError, match="executor='threads'"):
        sweep(base.replace, grid, road=road, speed=10.0, metrics="a_w", domain="spectral", executor="threads")
    with pytest.raises(ParameterTypeError, match="cannot be pickled.*module level"):
        sweep(lambda suspension_damping: base.replace(suspension_damping=suspension_damping), grid, road=road,
              speed=10.0, metrics="a_w", domain="spectral", executor="processes")


def test_builder_returning_no_model(road):
    with pytest.raises(ParameterTypeError, match=r"builder returned 3\.0.*expected a car"):
        sweep(lambda c: 3.0, {"c": [1.0]}, road=road, speed=10.0, metrics="a_w", domain="spectral")


def test_missing_output(road):
    def build(k):
        return ss.MechanicalSystem([[1.0]], [[k]], [[1.0]], dof_names=["body"],
                                   road_inputs={"road": {"stiffness": {"body": k}}})

    with pytest.raises(InvalidParameterError, match="'tire_load_rms' reads the output with role 'contact_force'"):
        sweep(build, {"k": [100.0]}, road=road, speed=10.0, metrics=["tire_load_rms"], domain="spectral")


# ---------------------------------------------------------------- failures part-way
@pytest.mark.parametrize("executor", [None, "processes"])
def test_builder_raising_part_way_keeps_the_completed_cells(flaky, base, road, executor):
    grid = {"suspension_damping": [300.0, 600.0, 900.0, 1200.0, 1800.0, 2000.0]}
    kwargs = dict(road=road, speed=10.0, metrics=["a_w", "travel_rms"], domain="spectral", batch_size=2,
                  progress=False)
    with pytest.raises(SweepError, match=r"raised RuntimeError: no damper that stiff.*suspension_damping=1800\.0") as info:
        sweep(flaky, grid, executor=executor, **kwargs)
    err = info.value
    assert err.parameters == {"suspension_damping": 1800.0} and err.design == 4
    partial, done = err.partial, err.completed.values
    assert done[:4].all() and not done[4:].any()
    full = sweep(base.replace, grid, **kwargs)
    np.testing.assert_array_equal(partial["a_w"].values[:4], full["a_w"].values[:4])
    assert np.isnan(partial["a_w"].values[4:]).all()


def test_metric_returning_nan_names_the_metric_and_the_design(base, road):
    def shaky(resp):
        out = np.array(resp.rms("body_accel"))
        if out.size == 3:  # the stack of the three designs (not the probe of the first one alone)
            out[2] = np.nan
        return out

    grid = {"suspension_damping": [300.0, 600.0, 900.0]}
    with pytest.raises(MetricError, match=r"metric 'shaky' returned nan for design 2 \(suspension_damping=900\.0\)") as info:
        sweep(base.replace, grid, road=road, speed=10.0, metrics=["a_w", shaky], domain="spectral", progress=False)
    err = info.value
    assert err.metric == "shaky"
    assert err.completed.values.tolist() == [True, True, False]
    assert np.isfinite(err.partial["a_w"].values).all()


def test_dask_executor_without_dask_is_a_clear_error(base, road, monkeypatch):
    monkeypatch.setattr(executors_module, "_distributed", lambda: None)  # as if the extra were missing
    with pytest.raises(InvalidParameterError, match=r"needs dask.distributed, which is not installed.*pip install"):
        sweep(base.replace, {"suspension_damping": [700.0]}, road=road, speed=10.0, metrics="a_w",
              domain="spectral", executor="dask")


def test_warnings_of_the_batches_are_issued_once(base, road):
    coarse = np.linspace(0.0, 5.5, 551)  # 10 ms: too coarse for the physical dampers' fast pole
    with pytest.warns(ss.TimeStepWarning, match=r"coarse.*\(and in 2 more of the 3 batches\)") as record:
        sweep(base.replace, {"suspension_damping": [300.0, 600.0, 900.0]}, road=road, speed=10.0, t=coarse,
              metrics="a_w", batch_size=1, progress=False)
    assert sum(issubclass(w.category, ss.TimeStepWarning) for w in record) == 1


def test_failure_in_the_first_batch_cancels_the_rest_on_a_process_pool(flaky, road):
    grid = {"suspension_damping": [1800.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0, 900.0]}
    with pytest.raises(SweepError, match="design 0") as info:
        sweep(flaky, grid, road=road, speed=10.0, metrics=["a_w"], domain="spectral", batch_size=1,
              executor="processes", progress=False)
    done = info.value.completed.values
    assert not done[0]
    assert np.isnan(info.value.partial["a_w"].values[~done]).all()
