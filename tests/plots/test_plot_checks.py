"""Plot functions: flags, responses, axes, outputs and windows checked.

Moved verbatim from tests/test_probe_api.py (issue 16: tests laid out like the package)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402

import suspension_ss as ss  # noqa: E402
from suspension_ss import plots  # noqa: E402
from suspension_ss.errors import InvalidParameterError, ParameterTypeError  # noqa: E402
from suspension_ss.paper.figure9 import paper_figure9  # noqa: E402
from suspension_ss.analysis.fourier import fourier_series  # noqa: E402

T = np.linspace(0.0, 2.0, 2001)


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
