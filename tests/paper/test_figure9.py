"""The paper's Figure 9: signals, the maximum-extension check, and the plot."""

import warnings

import numpy as np
import pytest

from suspension_ss import LinearityWarning
from suspension_ss.errors import InvalidParameterError
from suspension_ss.paper.figure9 import paper_figure9
from suspension_ss.plots.time import plot_figure9, plot_response
from suspension_ss.vehicles.quarter_car import QuarterCar

from tests.references import FT, INCH  # exact unit factors


@pytest.fixture(scope="module")
def fig9():
    # the sheet's own kinematics, to check its signals (the corrected default: tests/vehicles/test_stroke_kinematics.py)
    return paper_figure9(convention="paper")


def test_signals_follow_the_sheet(fig9):
    car = QuarterCar.mini_baja()
    r = fig9.response
    # Figure 8: b = x_body + 0.75 ft, a = (l1/l2) x_wheel, shock = b - a, wheel = x_wheel + radius
    assert fig9.equilibrium == pytest.approx(0.75 * FT)
    assert fig9.max_extension == pytest.approx(0.75 * FT + 2 * INCH)
    np.testing.assert_allclose(fig9.chassis, r.output("body") + 0.75 * FT)
    np.testing.assert_allclose(fig9.mount, 8 / 14 * r.output("wheel"))
    np.testing.assert_allclose(fig9.shock, fig9.chassis - fig9.mount, atol=1e-15)
    np.testing.assert_allclose(fig9.wheel_centre, r.output("wheel") + 0.5 * FT)
    assert car.wheel_radius == pytest.approx(0.5 * FT)
    # road: the sin^11 train, +-0.3 ft, first peak at 5 ft / (10 mph) = 0.341 s
    assert np.max(fig9.road) == pytest.approx(0.3 * FT, rel=1e-4)
    assert fig9.time[np.argmax(fig9.road)] == pytest.approx(5 * FT / (10 * 0.44704), abs=1e-3)
    assert fig9.time[0] == 0 and fig9.time[-1] == 2.0


def test_paper_case_is_within_the_extension_limit_by_both_methods(fig9):
    ex = fig9.exceedance
    assert not ex.exceeded and ex.intervals == ()
    conv = paper_figure9(method="convolution", convention="paper")
    # the recursion and the exact FOH convolution agree on the peak extension to round-off, at the same sample
    assert conv.exceedance.peak == pytest.approx(ex.peak, rel=1e-9)
    assert conv.exceedance.peak_time == ex.peak_time
    # a third, independent solver: scipy's adaptive RK on M x'' + C_eq x' + K x = B_k y + B_c y' with the
    # road's exact slope (C_eq = the modal damping's equivalent matrix); rtol 1e-10 makes it the reference,
    # so the lsim peak must match it to lsim's own O(dt^2) error, at most (w2 dt)^2 / 12 = 5e-4 at dt = 1 ms
    # for the fastest mode (9e-6 observed: the stroke peak is mostly the slow mode)
    from scipy.integrate import solve_ivp

    from suspension_ss import paper_road

    car = QuarterCar.mini_baja()
    sysm = car.modal().full_state_system()
    minv = np.linalg.inv(sysm.mass)
    road, v = paper_road(), 10 * 0.44704

    def rhs(t, z):
        x, xd = z[:2], z[2:]
        y, yd = road.elevation(v * t), v * road.slope(v * t)
        force = sysm.road_stiffness[:, 0] * y + sysm.road_damping[:, 0] * yd
        return np.concatenate([xd, minv @ (force - sysm.damping @ xd - sysm.stiffness @ x)])

    sol = solve_ivp(rhs, (0, 2), np.zeros(4), t_eval=fig9.time, rtol=1e-10, atol=1e-12, method="DOP853")
    stroke = sol.y[0] - car.motion_ratio * sol.y[1]  # the sheet's b - a
    assert ex.peak - fig9.equilibrium == pytest.approx(stroke.max(), rel=5e-4)
    assert ex.peak_time == pytest.approx(fig9.time[np.argmax(stroke)], abs=2e-3)
    text = fig9.summary()
    assert "below the limit" in text and "peak shock extension" in text and "stays on the ground" in text


def test_exceeding_the_limit_warns_and_reports():
    # the physical stroke peaks at 0.483 in (tests/vehicles/test_stroke_kinematics.py): a 0.4 in line is passed
    with pytest.warns(LinearityWarning, match="past its maximum extension.*small motions"):
        data = paper_figure9(max_extension="0.4 in")
    ex = data.exceedance
    assert ex.exceeded
    assert ex.excess == pytest.approx(np.max(data.shock) - data.max_extension)
    # every sample beyond the line lies inside a reported interval, and none outside does
    over = data.time[data.shock > data.max_extension]
    inside = np.zeros(over.shape, bool)
    for a, b in ex.intervals:
        inside |= (over >= a) & (over <= b)
    assert inside.all()
    assert ex.first_time == pytest.approx(over[0], abs=1e-3)
    assert "EXCEEDS" in data.summary()


def test_plot_figure9(fig9):
    import matplotlib.pyplot as plt

    ax = plot_figure9(fig9)
    labels = [line.get_label() for line in ax.get_lines()]
    for want in ("chassis position b", "wheel centre", "road profile", "shock extension b - a",
                 "maximum shock extension"):
        assert want in labels
    assert ax.get_xlim() == (0.0, 2.0)
    # plotted in feet: the maximum-extension line at 0.75 + 2/12 ft
    line = next(l for l in ax.get_lines() if l.get_label() == "maximum shock extension")
    assert line.get_ydata()[0] == pytest.approx(0.75 + 2 / 12)
    _, given = plt.subplots()
    assert plot_figure9(fig9, ax=given, unit="in") is given
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LinearityWarning)
        over = plot_figure9(paper_figure9(max_extension="0.4 in"))
    assert len(over.collections) >= 1  # the shaded excess
    assert "shock extension" in [line.get_label() for line in over.get_lines()]  # the default kinematics
    with pytest.raises(InvalidParameterError, match="window="):
        plot_figure9(fig9, window=(2, 0))


def test_plot_response(fig9):
    ax = plot_response(fig9.response, ("body", "stroke"), unit="mm")
    assert [l.get_label() for l in ax.get_lines()] == ["body", "stroke"]
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), fig9.response.output("body") * 1e3)


def test_demo_writes_figure9_and_peaks(tmp_path):
    import io

    from suspension_ss.cli import run_demo

    out = io.StringIO()
    written = run_demo(tmp_path, out=out)
    assert tmp_path / "figure9_time_response.png" in written
    assert (tmp_path / "figure9_time_response.png").stat().st_size > 10_000
    text = out.getvalue()
    assert "peak shock extension" in text and "below the limit" in text
    data = paper_figure9()
    assert f"{np.max(data.response.output('stroke')) / INCH:+7.3f} in" in text
    assert "convention='paper', erratum 8): peak shock extension 1.736 in" in text  # the sheet's, by name


def test_bad_models_and_outputs():
    from suspension_ss.errors import ParameterTypeError

    car = QuarterCar.mini_baja()
    for wrong in (car.modal(), car.system()):
        with pytest.raises(ParameterTypeError, match="pass a QuarterCar"):
            paper_figure9(wrong)


def test_plot_response_refuses_non_lengths(fig9):
    # a body acceleration drawn on a "displacement [mm]" axis, scaled by 1e3, would be a wrong plot
    with pytest.raises(InvalidParameterError, match="'body_accel', which is in m/s\\^2, not a length"):
        plot_response(fig9.response, ("body", "body_accel"), unit="mm")
    with pytest.raises(InvalidParameterError, match="output='chassis' is not an output"):
        plot_response(fig9.response, ("chassis",))
    ax = plot_response(fig9.response, "stroke", unit="in")  # one name as a string
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), fig9.response.output("stroke") / INCH)
