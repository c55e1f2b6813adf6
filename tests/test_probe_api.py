"""Inputs a hostile probe found unchecked: each must raise a package error naming the parameter and the fix."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402

import suspension_ss as ss  # noqa: E402
from suspension_ss import plots  # noqa: E402
from suspension_ss._checks import boolean  # noqa: E402
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, UnitError  # noqa: E402
from suspension_ss.paper.figure9 import paper_figure9  # noqa: E402
from suspension_ss.scenarios.schema import ScenarioValueError  # noqa: E402
from suspension_ss.analysis.fourier import fourier_series  # noqa: E402

T = np.linspace(0.0, 2.0, 2001)
INCH = 0.0254


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def model():
    return ss.QuarterCar.mini_baja().modal()


@pytest.fixture(scope="module")
def resp(model):
    return ss.simulate(model, ss.paper_road(), speed="10 mph", t=T)


@pytest.fixture(scope="module")
def dataset():
    x = np.linspace(0.0, 1.0, 5)
    return xr.Dataset({"f1": ("x", x), "f2": ("x", (1 - x) ** 2)}, coords={"x": x})


def _damper_car():
    return ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None)


OPTIMIZE = dict(objective="a_w", road=ss.ISO8608Road("C", seed=1), speed=10.0, method="spectral")
BOUNDS = {"suspension_damping": (200.0, 3000.0)}


# ------------------------------------------------------------- 1, 2: exceedance
def test_exceedance_refuses_a_stack_and_one_design_still_works(model, resp):
    stacked = ss.simulate(ss.stack([model, model]), ss.paper_road(), speed="10 mph", t=T)
    with pytest.raises(ParameterTypeError, match=r"response is a stack of 2 designs: exceedance takes one design.*index it"):
        ss.exceedance(stacked, "stroke", 0.01)
    # the design alone: its peak is the largest stroke sample, the same as each trace of the stack
    ex = ss.exceedance(resp, "stroke", 0.01)
    assert ex.peak == pytest.approx(float(np.max(stacked.output("stroke")[0])), rel=1e-9)


@pytest.mark.parametrize("limit", ["abc", "2 furlongz", ""])
def test_exceedance_limit_that_is_not_a_quantity_is_a_unit_error(resp, limit):
    with pytest.raises(UnitError, match=r"limit=.*stroke"):
        ss.exceedance(resp, "stroke", limit)


def test_exceedance_limit_strings_still_convert(resp):
    assert ss.exceedance(resp, "stroke", "2 in").limit == pytest.approx(2 * INCH)
    with pytest.raises(UnitError, match=r"limit=2 kg cannot be compared with 'stroke', which is in m"):
        ss.exceedance(resp, "stroke", "2 kg")


# ------------------------------------------------------------- 3: paper_figure9 lengths
@pytest.mark.parametrize("kwargs, match", [
    ({"equilibrium": "-0.75 ft"}, r"equilibrium=-0.2286: expected a positive length"),
    ({"max_extension": 0.0}, r"max_extension=0: expected a positive length"),
    ({"max_extension": "-2 in"}, r"max_extension=-0.0508"),
])
def test_paper_figure9_needs_positive_lengths(kwargs, match):
    with pytest.raises(InvalidParameterError, match=match):
        paper_figure9(**kwargs)


def test_paper_figure9_length_of_the_wrong_dimension():
    with pytest.raises(UnitError, match="equilibrium="):
        paper_figure9(equilibrium="3 kg")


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


# ------------------------------------------------------------- 7: bool flags
def test_boolean_helper():
    assert boolean(True, "x") is True and boolean(np.False_, "x") is False
    for bad in ("no", 1, 0, None, np.array([True])):
        with pytest.raises(ParameterTypeError, match=r"x=.*: expected True or False"):
            boolean(bad, "x")


def test_sweep_progress_is_a_bool():
    car = _damper_car()
    with pytest.raises(ParameterTypeError, match=r"progress='no': expected True or False"):
        ss.sweep(car.replace, {"suspension_damping": [300.0, 600.0]}, road=ss.ISO8608Road("C", seed=1),
                 speed=10.0, metrics=["a_w"], method="spectral", progress="no")


def test_plot_flags_are_bools(model, resp, dataset):
    calls = [
        ("ratio", lambda: plots.plot_transmissibility(model, [1.0], ratio="yes")),
        ("mark_modes", lambda: plots.plot_transmissibility(model, [1.0], mark_modes=1)),
        ("ratio", lambda: plots.plot_damping_family(ss.QuarterCar.mini_baja(), [0.3], [1.0], ratio="yes")),
        ("hz", lambda: plots.bode_plot(model, hz="no")),
        ("control_plot", lambda: plots.bode_plot(model, control_plot="yes")),
        ("normalize", lambda: plots.plot_mode_shapes(model, normalize="no")),
        ("control_plot", lambda: plots.plot_response(resp, control_plot="no")),
        ("annotate", lambda: plots.carpet(dataset, "f1", "f2", annotate="no")),
        ("upper", lambda: ss.exceedance(resp, "stroke", 0.05, upper="no")),
    ]
    for name, call in calls:
        with pytest.raises(ParameterTypeError, match=rf"^{name}=.*: expected True or False"):
            call()


# ------------------------------------------------------------- 8: scenarios
_SCENARIO = {"vehicle": {"model": "quarter_car", "preset": "mini_baja"}, "road": {"type": "paper"},
             "run": {"analyses": ["modes"]}}


def test_scenario_refuses_repeated_analyses():
    data = {**_SCENARIO, "run": {"analyses": ["modes", "modes"]}}
    with pytest.raises(ScenarioValueError, match=r"\[run\] analyses: repeats 'modes' \(items 0 and 1\)"):
        ss.Scenario.from_dict(data)
    assert ss.Scenario.from_dict(_SCENARIO).analyses == ("modes",)


def test_scenario_refuses_repeated_sweep_values():
    data = {**_SCENARIO, "run": {"analyses": ["sweep"]}, "damping": {"physical": True},
            "sweep": {"parameter": "sprung_mass", "values": [100.0, "100 kg"], "metrics": ["a_w"]}}
    with pytest.raises(ScenarioValueError, match=r"\[sweep\] values: repeats 100.0"):
        ss.Scenario.from_dict(data)


@pytest.mark.parametrize("name", ["", "   "])
def test_scenario_refuses_an_empty_name(name):
    with pytest.raises(ScenarioValueError, match=r"name=.* is empty"):
        ss.Scenario.from_dict({**_SCENARIO, "name": name})
    assert ss.Scenario.from_dict({**_SCENARIO, "name": "study"}).name == "study"


# ------------------------------------------------------------- 9: replace
@pytest.mark.parametrize("car", [ss.QuarterCar.mini_baja(), ss.HalfCar.mini_baja()], ids=["quarter", "half"])
def test_replace_of_an_unknown_field(car):
    cls = type(car).__name__
    with pytest.raises(InvalidParameterError, match=rf"replace\(bogus=...\): {cls} has no field 'bogus'; "
                                                    r"fields are \[.*'zeta'"):
        car.replace(bogus=1)
    assert car.replace(zeta=None).zeta is None


def test_replace_still_changes_fields():
    assert ss.QuarterCar.mini_baja().replace(sprung_mass=300.0).sprung_mass == 300.0
    half = ss.HalfCar.mini_baja()
    moved = half.replace(front_distance=half.front_distance + 0.1)
    assert moved.wheelbase == pytest.approx(half.front_distance + 0.1 + half.rear_distance)


# ------------------------------------------------------------- 10: plots check their inputs
def test_plot_response_checks_response_ax_and_outputs(resp):
    with pytest.raises(ParameterTypeError, match=r"response='abc' \(str\): expected a SimulationResponse"):
        plots.plot_response("abc")
    with pytest.raises(ParameterTypeError, match=r"ax=3 \(int\): expected a matplotlib.axes.Axes"):
        plots.plot_response(resp, ["body"], ax=3)
    with pytest.raises(InvalidParameterError, match=r"outputs=\[\]: nothing to plot"):
        plots.plot_response(resp, [])
    with pytest.raises(ParameterTypeError, match=r"outputs=5: expected an output name"):
        plots.plot_response(resp, 5)
    with pytest.raises(ParameterTypeError, match=r"outputs entry 5: expected an output name"):
        plots.plot_response(resp, ["body", 5])
    assert len(plots.plot_response(resp, ["body"]).get_lines()) == 1


def test_plot_excitation_checks_response_and_axes(resp):
    with pytest.raises(ParameterTypeError, match=r"response=None \(NoneType\): expected a SimulationResponse"):
        plots.plot_excitation(None)
    with pytest.raises(ParameterTypeError, match=r"axes\[0\]=1 \(int\): expected a matplotlib.axes.Axes"):
        plots.plot_excitation(resp, axes=[1, 2])


def test_plot_figure9_checks_data_ax_and_window():
    with pytest.raises(ParameterTypeError, match=r"data='abc' \(str\): expected the Figure9"):
        plots.plot_figure9(data="abc")
    fig9 = paper_figure9()
    with pytest.raises(ParameterTypeError, match=r"ax=3 \(int\)"):
        plots.plot_figure9(fig9, ax=3)
    with pytest.raises(ParameterTypeError, match=r"window=5: expected a pair"):
        plots.plot_figure9(fig9, window=5)
    with pytest.raises(InvalidParameterError, match="window="):
        plots.plot_figure9(fig9, window=(2, 0))


def test_plot_mode_shapes_checks_model_and_ax(model):
    with pytest.raises(ParameterTypeError, match=r"model=QuarterCar: pass model.modal\(\)"):
        plots.plot_mode_shapes(ss.QuarterCar(300, 40, 2e4, 2e5, 1500))
    with pytest.raises(ParameterTypeError, match=r"model=str: expected a ModalModel"):
        plots.plot_mode_shapes("x")
    with pytest.raises(ParameterTypeError, match=r"model=MechanicalSystem: mode shapes are a ModalModel's"):
        plots.plot_mode_shapes(ss.QuarterCar.mini_baja().system())
    with pytest.raises(ParameterTypeError, match=r"ax\[1\]=3 \(int\)"):
        _, ax = plt.subplots(1, 1)
        plots.plot_mode_shapes(model, ax=[ax, 3])
    fig = plots.plot_mode_shapes(model)
    assert len(fig.axes) == model.n_modes


def test_frequency_plots_check_model_and_axes(model):
    car = ss.QuarterCar.mini_baja()
    with pytest.raises(ParameterTypeError, match=r"model=QuarterCar: pass model.modal\(\)"):
        plots.plot_transmissibility(car)
    with pytest.raises(ParameterTypeError, match=r"ax='x' \(str\)"):
        plots.plot_transmissibility(model, [1.0], ax="x")
    with pytest.raises(ParameterTypeError, match=r"ax\[0\]=3 \(int\)"):
        plots.bode_plot(model, ax=[3, 4])
    with pytest.raises(ParameterTypeError, match=r"ax=3 \(int\)"):
        plots.plot_damping_family(car, [0.3], [1.0], ax=3)
    with pytest.raises(ParameterTypeError, match=r"axes\[2\]=5 \(int\)"):
        _, (a, b) = plt.subplots(1, 2)
        plots.plot_ride_transmissibility(model, [1.0], axes=[a, b, 5])
    with pytest.raises(ParameterTypeError, match=r"series=3: expected a FourierSeries"):
        plots.plot_fourier_reconstruction(3)
    with pytest.raises(InvalidParameterError, match=r"series=\[\]"):
        plots.plot_fourier_reconstruction([])
    series = fourier_series(np.sin, period=2 * np.pi, n_max=4)
    with pytest.raises(ParameterTypeError, match=r"axes=3 \(int\)"):
        plots.plot_fourier_reconstruction(series, axes=3)


def test_sweep_plots_check_ax(dataset):
    with pytest.raises(ParameterTypeError, match=r"ax=3 \(int\)"):
        plots.carpet(dataset, "f1", "f2", ax=3)
    with pytest.raises(ParameterTypeError, match=r"ax=3 \(int\)"):
        plots.pareto(dataset, "f1", "f2", ax=3)
