"""Every plot, transmissibility, the worksheet and the CLI work on either car with their defaults."""


import matplotlib.figure
import numpy as np
import pytest
from matplotlib.axes import Axes

import suspension_ss as ss
from suspension_ss.cli import main
from suspension_ss.errors import InvalidParameterError
from suspension_ss.plots.frequency import (
    bode_plot,
    plot_damping_family,
    plot_ride_transmissibility,
    plot_transmissibility,
)
from suspension_ss.plots.modes import plot_mode_shapes
from suspension_ss.plots.time import plot_excitation, plot_response

CARS = {"quarter": ss.QuarterCar.mini_baja(), "half": ss.HalfCar.mini_baja(),
        "half_rigid": ss.HalfCar.mini_baja(tires=False)}
CASES = [(car, kind) for car in CARS for kind in ("modal", "system")]


def _model(car, kind):
    return CARS[car].modal() if kind == "modal" else CARS[car].system()


@pytest.mark.parametrize("car, kind", CASES)
def test_frequency_plots_with_defaults(car, kind):
    model = _model(car, kind)
    h = ss.transmissibility(model, np.array([0.5, 1.0, 2.0]))
    assert h.shape == (3,) and np.all(np.isfinite(h))
    assert isinstance(bode_plot(model), matplotlib.figure.Figure)
    ax = plot_transmissibility(model)
    assert isinstance(ax, Axes)
    expected = {"quarter": "body displacement / road displacement", "half": "heave displacement / road displacement",
                "half_rigid": "heave displacement / road displacement"}[car]
    assert ax.get_ylabel().startswith(expected)
    assert isinstance(plot_damping_family(CARS[car], [0.2, 0.4]), Axes)
    fig = plot_ride_transmissibility(model)
    assert isinstance(fig, matplotlib.figure.Figure)
    titles = [a.get_title() for a in fig.axes if a.get_title()]
    assert any("acceleration" in t for t in titles) and any("travel" in t for t in titles)
    assert isinstance(plot_mode_shapes(model if kind == "modal" else model.modal()), matplotlib.figure.Figure)


def test_half_car_ride_panels_overlay_front_and_rear():
    fig = plot_ride_transmissibility(CARS["half"].modal(), label="modal")
    # seat acceleration, travel front+rear, tire deflection front+rear: three panels
    panels = [a for a in fig.axes if a.get_lines()]
    assert len(panels) == 3
    labels = [[ln.get_label() for ln in a.get_lines() if not ln.get_label().startswith("_")] for a in panels]
    assert labels[0] == ["modal"]
    assert labels[1] == ["modal, front suspension travel", "modal, rear suspension travel"]
    # overlay another model on the same axes
    plot_ride_transmissibility(CARS["half"].system(), axes=panels, label="physical")
    assert len([ln for ln in panels[2].get_lines() if not ln.get_label().startswith("_")]) == 4
    # and the single-road curve is the transmissibility at the reference speed
    ax = plot_transmissibility(CARS["half"].modal(), f=[1.0, 2.0, 3.0], output="pitch")
    line = [ln for ln in ax.get_lines() if len(ln.get_xdata()) == 3][0]
    np.testing.assert_allclose(line.get_ydata(), np.abs(ss.transmissibility(CARS["half"].modal(), [1.0, 2.0, 3.0],
                                                                            "pitch")), rtol=1e-14)
    assert "one road at 4.47 m/s" in ax.get_title()


@pytest.mark.parametrize("car, kind", CASES)
def test_time_plots_with_defaults(car, kind):
    model = _model(car, kind)
    t = np.linspace(0.0, 2.0, 2001)
    resp = ss.simulate(model, ss.roads.CosineBump(0.02, 1.0, start=0.5), speed=5.0, t=t)
    ax = plot_response(resp)
    left = [ln.get_label() for ln in ax.get_lines()]
    if car == "quarter":
        assert left == ["body", "wheel", "road elevation"] and ax.right_axis is None
    else:
        # pitch (rad) on its own axis on the right, the lengths on the left
        assert "pitch" not in " ".join(left) and "heave" in left
        assert [ln.get_label() for ln in ax.right_axis.get_lines()] == ["pitch (right)"]
        assert ax.right_axis.get_ylabel() == "angle [rad]"
    fig = plot_excitation(resp)
    assert isinstance(fig, matplotlib.figure.Figure)
    distance_axes = fig.axes[1]
    if car != "quarter":
        # against distance the rear curve lies on the front one: the same road at s - L
        front, rear = distance_axes.get_lines()[:2]
        length = CARS[car].wheelbase
        np.testing.assert_allclose(rear.get_xdata(), front.get_xdata() - length, rtol=0, atol=1e-12)
        np.testing.assert_allclose(rear.get_ydata(), np.interp(rear.get_xdata(), front.get_xdata(),
                                                               front.get_ydata(), left=0.0), rtol=0, atol=2e-6)


def test_plot_errors():
    t = np.linspace(0.0, 1.0, 1001)
    resp = ss.simulate(CARS["half"].modal(), {"road_front": np.zeros(t.size)}, t=t)
    with pytest.raises(InvalidParameterError, match="has no distance"):
        plot_excitation(resp)
    with pytest.raises(InvalidParameterError, match="not a length or an angle"):
        plot_response(resp, ["heave", "tire_force_front"])
    with pytest.raises(InvalidParameterError, match="input='road_middle' is not an input"):
        plot_transmissibility(CARS["half"].modal(), input="road_middle")


def test_half_car_worksheet_and_cli(tmp_path, capsys):
    sheet = ss.half_car_worksheet(CARS["half"])
    text = str(sheet)
    assert "pitch [rad]" in text and "Olley's flat-ride figures" in text and "wheelbase L = a + b" in text
    assert sheet.step("L / v").value == [pytest.approx(CARS["half"].wheelbase / (10 * 0.44704))]
    np.testing.assert_allclose(sheet.step("f = v (2k").value, 10 * 0.44704 * np.array([1, 3, 5]) / (2 * 1.524))
    assert "rigid" in str(ss.half_car_worksheet(CARS["half_rigid"]))
    rc = main(["half", "--speed", "15 km/h", "--output-dir", str(tmp_path)])
    assert rc == 0
    out = capsys.readouterr().out
    assert "Olley" in out and "rear delayed" in out
    for name in ("mode_shapes.png", "half_car_transmissibility.png", "half_car_bump.png", "half_car_excitation.png"):
        assert (tmp_path / name).stat().st_size > 1000
    assert main(["half", "--speed", "0 mph", "--output-dir", str(tmp_path)]) == 2
    assert "reference_speed=0" in capsys.readouterr().err
