"""Frequency and Fourier plots: they draw the computed numbers, on the right axes, and fail clearly."""

import subprocess
import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from suspension_ss import InvalidParameterError, MechanicalSystem, ParameterTypeError
from suspension_ss.analysis.fourier import figure4_forcing, fourier_series
from suspension_ss.solvers.frequency import frequency_response, transmissibility
from suspension_ss.plots.frequency import (
    bode_plot,
    plot_damping_family,
    plot_fourier_reconstruction,
    plot_ride_transmissibility,
    plot_transmissibility,
)
from suspension_ss.vehicles.quarter_car import QuarterCar
from tests.references import MINI_BAJA_F_HZ


@pytest.fixture(autouse=True)
def no_show(monkeypatch):
    def show(*args, **kwargs):
        raise AssertionError("plot functions must never call plt.show()")

    monkeypatch.setattr(plt, "show", show)
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def car():
    return QuarterCar.mini_baja()


def vline_positions(ax):
    """x of the vertical marker lines (two equal x data points)."""
    return sorted(float(line.get_xdata()[0]) for line in ax.get_lines()
                  if len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1])


def curves(ax):
    return [line for line in ax.get_lines() if len(line.get_xdata()) > 2]


def test_transmissibility_plot_draws_the_numbers(car):
    model = car.modal()
    f = np.logspace(-1, 2, 120)
    _fig, given = plt.subplots()
    ax = plot_transmissibility(model, f, "body_accel", ax=given, label="modal")
    assert ax is given
    (line,) = curves(ax)
    np.testing.assert_allclose(line.get_xdata(), f)
    np.testing.assert_allclose(line.get_ydata(), np.abs(transmissibility(model, f, "body_accel")), rtol=1e-15)
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert ax.get_xlabel() == "frequency [Hz]"
    assert ax.get_ylabel() == "body acceleration / road displacement [1/s^2]"
    # the paper's natural frequencies, 1.385 and 11.93 Hz (reference README), are marked
    np.testing.assert_allclose(vline_positions(ax), MINI_BAJA_F_HZ, rtol=2e-3)
    assert ax.get_legend() is not None


def test_damping_family_and_sdof_crossover():
    # SDOF design chart against r = f / f_n: every curve passes |T| = 1 at r = sqrt(2) and the
    # peak falls with damping (textbook property, Inman fig. 2.x)
    # (the damper goes to the road, so each zeta is a new system: a factory zeta -> model)
    m, k = 100.0, 4.0e4

    def sdof(zeta):
        c = 2 * zeta * np.sqrt(k * m)
        return MechanicalSystem(m, k, c, dof_names=["body"], road_inputs={"road": {"stiffness": [k], "damping": [c]}})

    zetas = [0.05, 0.1, 0.25, 0.5, 1.0]
    fn = np.sqrt(k / m) / (2 * np.pi)
    f = fn * np.logspace(-1, 1, 2001)
    ax = plot_damping_family(sdof, zetas, f, ratio=True)
    lines = curves(ax)
    assert [line.get_label() for line in lines] == [rf"$\zeta$ = {z:g}" for z in zetas]
    peaks = [np.max(line.get_ydata()) for line in lines]
    assert peaks == sorted(peaks, reverse=True)
    for line in lines:
        r, mag = line.get_xdata(), line.get_ydata()
        assert np.interp(np.sqrt(2), r, mag) == pytest.approx(1.0, abs=2e-3)  # grid step 0.2 %
    assert vline_positions(ax) == pytest.approx([1.0])
    assert "ratio" in ax.get_xlabel()


def test_damping_family_of_the_mini_baja(car):
    zetas = [0.1, (0.5, 0.15), 0.7]
    ax = plot_damping_family(car, zetas)
    assert len(curves(ax)) == 3 and len(vline_positions(ax)) == 2  # modes marked once
    # the same from the ModalModel, and the middle curve is the paper's own damping
    ax2 = plot_damping_family(car.modal(), zetas)
    f = curves(ax2)[1].get_xdata()
    np.testing.assert_allclose(curves(ax2)[1].get_ydata(), np.abs(transmissibility(car.modal(), f)), rtol=1e-15)
    with pytest.raises(InvalidParameterError, match="non-empty list"):
        plot_damping_family(car, [])
    with pytest.raises(ParameterTypeError, match="expected a QuarterCar"):
        plot_damping_family("car", [0.3])


def test_ride_transmissibility_side_by_side(car):
    fig = plot_ride_transmissibility(car.modal(), label="modal (0.5, 0.15)")
    assert len(fig.axes) == 3
    assert [a.get_ylabel().split(" /")[0] for a in fig.axes] == ["body acceleration", "suspension travel",
                                                                  "tire deflection"]
    again = plot_ride_transmissibility(car.system(), axes=fig.axes, label="physical dampers")
    assert again is fig and all(len(curves(a)) == 2 for a in fig.axes)
    with pytest.raises(InvalidParameterError, match="one per output"):
        plot_ride_transmissibility(car.modal(), axes=fig.axes[:2])


def test_bode_plot_uses_python_control(car):
    model = car.modal()
    w = 2 * np.pi * np.logspace(-1, 2, 100)
    plt.figure()  # python-control would reuse the current figure's axes: ours must not
    fig = bode_plot(model, w, output=["body", "tire_force"])
    assert len(fig.axes) == 4
    resp = frequency_response(model, w)
    mag = curves(fig.axes[2])[0].get_ydata()
    np.testing.assert_allclose(mag, np.abs(resp.frdata[list(resp.output_labels).index("tire_force"), 0]), rtol=1e-12)
    np.testing.assert_allclose(curves(fig.axes[0])[0].get_xdata(), w / (2 * np.pi), rtol=1e-12)  # Hz
    assert all(len(vline_positions(a)) == 2 for a in fig.axes)
    assert fig.axes[-1].get_xlabel() == "frequency [Hz]"
    assert [a.get_xlabel() for a in fig.axes[:3]] == ["", "", ""]
    # each phase starts on its own branch in (-180, 180]: tire force ~ +90 deg at 0.1 Hz, not -270
    for k, name in ((1, "body"), (3, "tire_force")):
        phase0 = curves(fig.axes[k])[0].get_ydata()[0]
        h0 = resp.frdata[list(resp.output_labels).index(name), 0, 0]
        assert phase0 == pytest.approx(np.degrees(np.angle(h0)), abs=1e-9)
    # rad/s axis on request
    fig = bode_plot(model, w, output="body", hz=False)
    np.testing.assert_allclose(curves(fig.axes[0])[0].get_xdata(), w, rtol=1e-12)
    assert fig.axes[-1].get_xlabel() == "frequency [rad/s]"
    with pytest.raises(InvalidParameterError, match="two \\(magnitude, phase\\) per output"):
        bode_plot(model, w, output=["body", "wheel"], ax=fig.axes)
    with pytest.raises(InvalidParameterError, match="positive"):
        bode_plot(model, np.array([0.0, 1.0]))
    with pytest.raises(InvalidParameterError, match="output='chassis'"):
        bode_plot(model, output="chassis")


def test_figure4_reconstruction_plot():
    series = [fourier_series(figure4_forcing, np.pi, n) for n in (8, 15, 20)]
    fig = plot_fourier_reconstruction(series, figure4_forcing)
    top, bottom = fig.axes
    assert bottom.get_yscale() == "log"
    errors = [np.max(line.get_ydata()) for line in bottom.get_lines()]
    assert errors[2] < 1e-13  # n_max = 20 >= 16: exact to rounding
    assert errors[1] >= 100 / 2**15 * (1 - 1e-9) and errors[0] > errors[1]  # the missing 16th harmonic
    assert len(top.get_lines()) == 4  # F and three G
    assert len(plot_fourier_reconstruction(series[0]).axes) == 1
    with pytest.raises(InvalidParameterError, match="FourierSeries"):
        plot_fourier_reconstruction([])


def test_log_axes_reject_non_positive_frequencies(car):
    for bad in ([0.0, 1.0, 2.0], [-1.0, 1.0]):
        with pytest.raises(InvalidParameterError, match="positive.*log axis"):
            plot_transmissibility(car.modal(), bad)
        with pytest.raises(InvalidParameterError, match="positive.*log axis"):
            plot_ride_transmissibility(car.modal(), bad)
        with pytest.raises(InvalidParameterError, match="positive.*log axis"):
            plot_damping_family(car, [0.3], bad)


def test_no_figure_or_style_at_import():
    # python-control imports matplotlib.pyplot, so matplotlib is loaded; importing must not open a figure
    # or change a style setting (rcParams compared with a fresh matplotlib's)
    code = ("import matplotlib as mpl; before = dict(mpl.rcParams); "
            "import suspension_ss.plots.frequency, suspension_ss.solvers.frequency, suspension_ss.analysis.periodic; "
            "import matplotlib.pyplot as plt; "
            "print(len(plt.get_fignums()), sum(before[k] != v for k, v in mpl.rcParams.items() if k != 'backend'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["0", "0"]


def test_demo_writes_the_transmissibility_figure(tmp_path):
    import io

    from suspension_ss.cli import run_demo

    out = io.StringIO()
    written = run_demo(tmp_path, out=out)
    assert (tmp_path / "transmissibility.png") in written
    assert (tmp_path / "transmissibility.png").stat().st_size > 10000
    # the printed body peak is the library's number (1.164 at 0.99 Hz for zeta = (0.5, 0.15))
    car = QuarterCar.mini_baja()
    f = np.logspace(-1, 2, 1200)
    peak = np.max(np.abs(transmissibility(car.modal(), f, "body")))
    assert f"body {peak:.3g} at" in out.getvalue()
