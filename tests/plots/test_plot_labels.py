"""Plots fit for a report: a label= on every function, axis labels in words with units, ax= and returns.

Every plotting function of suspension_ss.plots takes ``label=`` (a legend entry for
overlays) and ``ax=`` or ``axes=``, and returns what it drew; the Bode and time plots
can return python-control's ControlPlot.
"""

import inspect

import control as ct
import matplotlib.pyplot as plt
import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import plots
from suspension_ss.analysis.fourier import fourier_series
from suspension_ss.plots._labels import ratio_label, simplify_unit, words
from suspension_ss.plots.frequency import bode_plot, plot_damping_family, plot_transmissibility
from suspension_ss.plots.modes import plot_mode_shapes
from suspension_ss.plots.time import plot_excitation, plot_figure9, plot_response

FUNCTIONS = [getattr(plots, name) for name in plots.__all__ if callable(getattr(plots, name))]


@pytest.fixture(scope="module")
def car():
    return ss.QuarterCar.mini_baja()


@pytest.fixture(scope="module")
def response(car):
    return ss.simulate(car.modal(), ss.paper_road(), speed="10 mph", t=np.linspace(0.0, 1.0, 1001))


@pytest.mark.parametrize("function", FUNCTIONS, ids=lambda f: f.__name__)
def test_every_plot_takes_label_and_axes(function):
    params = inspect.signature(function).parameters
    assert "label" in params, f"{function.__name__} has no label="
    assert "ax" in params or "axes" in params, f"{function.__name__} has no ax= or axes="
    assert params.get("ax", params.get("axes")).default is None


@pytest.mark.parametrize("name, expected", [
    ("body_accel", "body acceleration"),
    ("wheel_front_vel", "front wheel velocity"),
    ("body_accel_seat", "body acceleration at the seat"),
    ("tire_force_rear", "rear dynamic tire force"),
    ("road", "road displacement"),
    ("something_new", "something new"),
])
def test_signal_names_in_words(name, expected):
    assert words(name) == expected


def test_ratio_units_are_simplified():
    # (m/s^2)/m = 1/s^2: the issue's own example of an axis label
    assert ratio_label("body_accel", "road", "(m/s^2)/m") == "body acceleration / road displacement [1/s^2]"
    assert simplify_unit("N/m") == "N/m" and simplify_unit("-") == "-"


def test_bode_plot_overlays_with_labels_and_returns_a_control_plot(car):
    w = 2 * np.pi * np.logspace(-1, 2, 80)
    cplt = bode_plot(car.modal(), w, output=["body", "body_accel"], label="modal", control_plot=True)
    assert isinstance(cplt, ct.ControlPlot)
    assert cplt.axes.shape == (4, 1) and cplt.lines.shape == (4, 1)
    again = bode_plot(car.system(), w, output=["body", "body_accel"], ax=cplt.axes, label="physical dampers")
    assert again is cplt.figure
    legend = [t.get_text() for t in cplt.axes[0, 0].get_legend().get_texts()]
    assert legend == ["modal", "physical dampers"]
    assert cplt.axes[2, 0].get_ylabel() == "body acceleration /\nroad displacement [1/s^2]"
    assert "road displacement" in cplt.figure._suptitle.get_text()


def test_plot_response_labels_overlays_and_control_plot(car, response):
    other = ss.simulate(car.system(), ss.paper_road(), speed="10 mph", t=np.linspace(0.0, 1.0, 1001))
    ax = plot_response(response, ["body"], label="modal")
    cplt = plot_response(other, ["body"], ax=ax, label="physical", control_plot=True)
    assert isinstance(cplt, ct.ControlPlot) and cplt.axes[0, 0] is ax and len(cplt.lines[0, 0]) == 1
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["modal: body", "physical: body"]
    assert ax.get_xlabel() == "time [s]" and ax.get_ylabel() == "displacement [m]"


def test_excitation_figure9_and_modes_take_labels(car, response):
    fig = plot_excitation(response, label="10 mph")
    assert all(t.get_text().startswith("10 mph: ") for t in fig.axes[0].get_legend().get_texts())
    assert fig.axes[0].get_ylabel() == "road elevation [m]"
    ax = plot_figure9(label="paper")
    assert "paper: chassis position b" in [ln.get_label() for ln in ax.get_lines()]
    fig = plot_mode_shapes(car.modal(), label="modal")
    again = plot_mode_shapes(car.system().modal(0.3), ax=fig.axes, label="zeta = 0.3")
    assert again is fig
    assert [t.get_text() for t in fig.axes[-1].get_legend().get_texts()] == ["modal", "zeta = 0.3"]


def test_damping_family_and_fourier_take_labels(car):
    ax = plot_damping_family(car, [0.2, 0.5], label="front")
    plot_damping_family(car.replace(sprung_mass="6 slug"), [0.2], ax=ax, label="heavier")
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert texts[0].startswith("front, ") and texts[-1].startswith("heavier, ")
    assert ax.get_ylabel() == "body displacement / road displacement [-]"
    series = fourier_series(lambda t: np.sin(t) ** 3, np.pi * 2, 4)
    fig = plots.plot_fourier_reconstruction(series, np.sin, label="sin^3")
    assert any(t.get_text().startswith("sin^3, G(t)") for t in fig.axes[0].get_legend().get_texts())
    assert fig.axes[1].get_ylabel() == "error |G(t) - F(t)|"


def test_titles_do_not_overlap(car):
    """The title sits above the natural frequencies named on the top axis."""
    ax = plot_transmissibility(car.modal(), label="modal")
    ax.set_title("A title")
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    title = ax.title.get_window_extent(renderer)
    for child in ax.child_axes:
        for tick in child.get_xticklabels():
            if tick.get_visible() and tick.get_text():
                assert not title.overlaps(tick.get_window_extent(renderer)), tick.get_text()
    plt.close(fig)
