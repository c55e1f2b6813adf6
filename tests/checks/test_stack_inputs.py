"""Every public function that takes a model or a response, given a stack (issue 17, class 6).

Each entry of :data:`WORKS` takes a :class:`~suspension_ss.ModelStack` or a stack's
:class:`~suspension_ss.SimulationResponse` and gives, for each design, what the
design alone gives (round-off: the stacked and the single paths are the same
arithmetic on the same matrices, 1e-12 relative leaves 1e3 ulps); each entry of
:data:`REFUSES` refuses it with a typed :class:`~suspension_ss.SuspensionError`
naming the parameter and the fix.  A function added to the package that raises a
raw traceback on a stack belongs in one of the two lists.

The quoted cases: ``plots.plot_response(stack_response)`` raised matplotlib's
ValueError, ``periodic_response(stack)`` an AttributeError, and
``simulate(stack).to_pandas()`` python-control's TypeError.
"""

import warnings

import matplotlib
import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import iso2631
from suspension_ss.analysis.worksheet import half_car_worksheet, modal_worksheet
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, SuspensionError
from suspension_ss.paper.figure9 import paper_figure9
from suspension_ss.plots import frequency as pf
from suspension_ss.plots import modes as pm
from suspension_ss.plots import sweeps as psw
from suspension_ss.plots import time as pt
from suspension_ss.report import figures, html_report

matplotlib.use("Agg")

RTOL = 1e-12  # stacked vs single: the same operations design by design (see the module docstring)
T = np.linspace(0.0, 1.0, 1001)
F = np.array([0.5, 1.4, 3.0, 11.9])


@pytest.fixture(scope="module")
def data():
    car = ss.QuarterCar.mini_baja()
    designs = [car.modal(), car.modal((0.3, 0.1))]
    st = ss.stack(designs)
    half = ss.HalfCar.mini_baja()
    half_designs = [half.system(), half.replace(front_distance=1.0).system()]  # different wheelbases
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.LinearityWarning)
        resp = ss.simulate(st, ss.paper_road(), speed="10 mph", t=T)
        singles = [ss.simulate(d, ss.paper_road(), speed="10 mph", t=T) for d in designs]
        hresp = ss.simulate(ss.stack(half_designs), ss.paper_road(), speed="10 mph", t=T)
        hsingles = [ss.simulate(d, ss.paper_road(), speed="10 mph", t=T) for d in half_designs]
    return dict(car=car, designs=designs, stack=st, resp=resp, singles=singles, half_designs=half_designs,
                half_stack=ss.stack(half_designs), hresp=hresp, hsingles=hsingles)


def _close(fig):
    import matplotlib.pyplot as plt

    plt.close("all")
    return fig


# ------------------------------------------------------------------ works, design by design
def _to_pandas(d):
    df = d["resp"].to_pandas()
    assert sorted(set(df["design"])) == [0, 1] and len(df) == 2 * T.size
    for i, one in enumerate(d["singles"]):
        part = df[df["design"] == i]
        for name in ("body", "stroke", "tire_force"):
            np.testing.assert_allclose(part[name].to_numpy(), one.output(name), rtol=RTOL, atol=1e-15)


def _to_xarray(d):
    da = d["resp"].to_xarray()
    for i, one in enumerate(d["singles"]):
        np.testing.assert_allclose(da.sel(design=i, output="body").values, one.output("body"),
                                   rtol=RTOL, atol=1e-15)


def _plot_response(d):
    ax = pt.plot_response(d["resp"], ("body", "stroke"), unit="mm")
    lines = ax.get_lines()
    assert [ln.get_label() for ln in lines] == ["design 0: body", "design 0: stroke", "design 1: body",
                                                "design 1: stroke"]
    for i, one in enumerate(d["singles"]):
        np.testing.assert_allclose(lines[2 * i].get_ydata(), one.output("body") * 1e3, rtol=RTOL, atol=1e-15)
        np.testing.assert_allclose(lines[2 * i + 1].get_ydata(), one.output("stroke") * 1e3, rtol=RTOL,
                                   atol=1e-15)
    _close(ax)


def _plot_response_design(d):
    ax = pt.plot_response(d["resp"], "body", design=1, label="soft")
    (line,) = ax.get_lines()
    assert line.get_label() == "soft: design 1: body"
    np.testing.assert_allclose(line.get_ydata(), d["singles"][1].output("body"), rtol=RTOL, atol=1e-15)
    _close(ax)


def _plot_response_half(d):
    ax = pt.plot_response(d["hresp"], ("heave", "pitch"))
    right = ax.right_axis.get_lines()
    for i, one in enumerate(d["hsingles"]):
        np.testing.assert_allclose(ax.get_lines()[i].get_ydata(), one.output("heave"), rtol=RTOL, atol=1e-15)
        np.testing.assert_allclose(right[i].get_ydata(), one.output("pitch"), rtol=RTOL, atol=1e-15)
    _close(ax)


def _plot_excitation(d):
    # each design's rear road at its own offset: the two half cars differ in wheelbase
    fig = pt.plot_excitation(d["hresp"])
    labels = [ln.get_label() for ln in fig.axes[1].get_lines()]
    lengths = [m.system.road_offsets["road_rear"] for m in d["half_designs"]]
    assert lengths[0] != lengths[1]
    assert labels == ["design 0: road front at s - 0 m", f"design 0: road rear at s - {lengths[0]:.4g} m",
                      "design 1: road front at s - 0 m", f"design 1: road rear at s - {lengths[1]:.4g} m"]
    for i, one in enumerate(d["hsingles"]):
        np.testing.assert_allclose(fig.axes[0].get_lines()[2 * i + 1].get_ydata(),
                                   one.output("road_rear_elevation"), rtol=RTOL, atol=1e-15)
    _close(fig)


def _plot_transmissibility(d):
    ax = pf.plot_transmissibility(d["stack"], F, "body")
    lines = ax.get_lines()
    curves = [ln for ln in lines if ln.get_label().startswith("design")]
    assert [c.get_label() for c in curves] == ["design 0", "design 1"]
    for c, design in zip(curves, d["designs"]):
        np.testing.assert_allclose(c.get_ydata(), np.abs(ss.transmissibility(design, F, "body")), rtol=RTOL)
    _close(ax)


def _plot_ride_transmissibility(d):
    fig = pf.plot_ride_transmissibility(d["stack"], F, label="stack")
    for a in fig.axes[:3]:
        assert [ln.get_label() for ln in a.get_lines() if "design" in ln.get_label()] == \
            ["stack: design 0", "stack: design 1"]
    _close(fig)


def _plot_damping_family(d):
    ax = pf.plot_damping_family(d["stack"], [0.2, 0.4], F, "body")
    curves = [ln for ln in ax.get_lines() if "design" in ln.get_label()]
    assert len(curves) == 4  # two ratios x two designs
    for c, design in zip(curves[:2], d["designs"]):  # zeta 0.2: each design's system rebuilt with it
        np.testing.assert_allclose(c.get_ydata(), np.abs(ss.transmissibility(design.system.modal(0.2), F, "body")),
                                   rtol=RTOL)
    _close(ax)


def _transmissibility(d):
    h = ss.transmissibility(d["stack"], F, "stroke")
    for row, design in zip(h, d["designs"]):
        np.testing.assert_allclose(row, ss.transmissibility(design, F, "stroke"), rtol=RTOL)


def _frequency_response(d):
    frd = ss.frequency_response(d["stack"], 2 * np.pi * F)
    assert np.shape(frd)[0] == 2


def _peaks(d):
    peaks = ss.transmissibility_peaks(d["stack"], "body")
    for i, design in enumerate(d["designs"]):
        np.testing.assert_allclose(peaks.frequency[i], ss.transmissibility_peaks(design, "body").frequency,
                                   rtol=1e-9)


def _spectral(d):
    res = ss.spectral_response(d["stack"], ss.ISO8608Road("C"), speed=10.0, outputs=["body_accel"])
    for i, design in enumerate(d["designs"]):
        one = ss.spectral_response(design, ss.ISO8608Road("C"), speed=10.0, outputs=["body_accel"])
        assert res.rms("body_accel")[i] == pytest.approx(one.rms("body_accel"), rel=1e-9)


def _working_space(d):
    ws = ss.working_space(d["resp"], limits=("1 in", "1 in"))
    for i, one in enumerate(d["singles"]):
        assert ws.peak[i] == pytest.approx(ss.working_space(one, limits=("1 in", "1 in")).peak, rel=RTOL)


def _road_holding(d):
    rh = ss.road_holding(d["resp"])
    for i, one in enumerate(d["singles"]):
        assert rh.rms[i] == pytest.approx(ss.road_holding(one).rms, rel=RTOL)


def _evaluate(d):
    res = iso2631.evaluate(d["resp"], settle=0.0)
    for i, one in enumerate(d["singles"]):
        assert res.a_w[i] == pytest.approx(iso2631.evaluate(one, settle=0.0).a_w, rel=1e-9)


def _weighted_signal(d):
    t = d["resp"].time
    a = d["resp"].output("body_accel")  # (n_designs, n_t): each row weighted alone
    w = iso2631.weighted_signal(t, a, "Wk")
    for i, one in enumerate(d["singles"]):
        np.testing.assert_allclose(w[i], iso2631.weighted_signal(t, one.output("body_accel"), "Wk"), rtol=RTOL,
                                   atol=1e-12 * np.max(np.abs(w[i])))
    res = iso2631.evaluate((t, a), settle=0.0)
    assert res.a_w[1] == pytest.approx(iso2631.evaluate((t, a[1]), settle=0.0).a_w, rel=RTOL)


def _comfort_output(d):
    assert iso2631.comfort_output(d["stack"]) == iso2631.comfort_output(d["designs"][0])


def _stream(d):
    chunks = list(ss.stream(d["stack"], [np.sin(np.linspace(0, 3, 200)) * 0.01], dt=1e-3))
    one = list(ss.stream(d["designs"][1], [np.sin(np.linspace(0, 3, 200)) * 0.01], dt=1e-3))
    np.testing.assert_allclose(chunks[0]["body"][1], one[0]["body"], rtol=RTOL, atol=1e-15)


WORKS = {
    "SimulationResponse.to_pandas": _to_pandas,
    "SimulationResponse.to_xarray": _to_xarray,
    "plots.time.plot_response": _plot_response,
    "plots.time.plot_response(design=)": _plot_response_design,
    "plots.time.plot_response(half car, angles)": _plot_response_half,
    "plots.time.plot_excitation": _plot_excitation,
    "plots.frequency.plot_transmissibility": _plot_transmissibility,
    "plots.frequency.plot_ride_transmissibility": _plot_ride_transmissibility,
    "plots.frequency.plot_damping_family": _plot_damping_family,
    "transmissibility": _transmissibility,
    "frequency_response": _frequency_response,
    "transmissibility_peaks": _peaks,
    "spectral_response": _spectral,
    "working_space": _working_space,
    "road_holding": _road_holding,
    "iso2631.evaluate": _evaluate,
    "iso2631.weighted_signal and evaluate((t, a))": _weighted_signal,
    "iso2631.comfort_output": _comfort_output,
    "stream": _stream,
}


@pytest.mark.parametrize("check", list(WORKS.values()), ids=list(WORKS))
def test_works_on_a_stack_design_by_design(data, check):
    check(data)


# ------------------------------------------------------------------ refuses, typed
STACK_FIX = r"index the stack: stack\[i\]"
ROAD = ss.paper_road()

REFUSES = {
    # name: (call, error type, message pattern: the parameter and the fix)
    "periodic_response": (lambda d: ss.periodic_response(d["stack"], lambda t: np.sin(2 * np.pi * t), 1.0, T),
                          ParameterTypeError, rf"model=ModelStack of 2 designs.*{STACK_FIX}"),
    "periodic_response(road)": (lambda d: ss.periodic_response(d["half_stack"], ROAD, "10 ft", T, speed="10 mph"),
                                ParameterTypeError, rf"model=ModelStack of 2 designs.*{STACK_FIX}"),
    "plots.frequency.bode_plot": (lambda d: pf.bode_plot(d["stack"]), ParameterTypeError,
                                  rf"model=ModelStack of 2 designs.*{STACK_FIX}"),
    "plots.modes.plot_mode_shapes": (lambda d: pm.plot_mode_shapes(d["stack"]), ParameterTypeError,
                                     r"model=ModelStack.*stack\[i\]"),
    "plots.time.plot_figure9": (lambda d: pt.plot_figure9(d["resp"]), ParameterTypeError, r"data=.*Figure9"),
    "plots.time.plot_response(design out of range)": (lambda d: pt.plot_response(d["resp"], design=2),
                                                      InvalidParameterError, r"design=2: the response has 2 designs"),
    "plots.time.plot_response(design of one model)": (lambda d: pt.plot_response(d["singles"][0], design=1),
                                                      InvalidParameterError, r"design=1: the response is of one model"),
    "plots.time.plot_response(design not int)": (lambda d: pt.plot_response(d["resp"], design="1"),
                                                 ParameterTypeError, r"design="),
    "plots.frequency.plot_fourier_reconstruction": (lambda d: pf.plot_fourier_reconstruction(d["stack"]),
                                                    ParameterTypeError, r"series=ModelStack"),
    "plots.sweeps.carpet": (lambda d: psw.carpet(d["stack"], "a_w", "tire_load_rms"), ParameterTypeError,
                            r"dataset=ModelStack.*sweep"),
    "plots.sweeps.pareto": (lambda d: psw.pareto(d["stack"], "a_w", "tire_load_rms"), ParameterTypeError,
                            r"dataset=ModelStack.*sweep"),
    "modal_frf": (lambda d: ss.modal_frf(d["stack"], [1.0]), ParameterTypeError,
                  rf"model=ModelStack of 2 designs.*{STACK_FIX}"),
    "modal_error": (lambda d: ss.modal_error(d["half_stack"]), ParameterTypeError,
                    rf"system=ModelStack of 2 designs.*{STACK_FIX}"),
    "modal_error(response)": (lambda d: ss.modal_error(d["resp"]), ParameterTypeError, r"system=.*MechanicalSystem"),
    "modal_worksheet": (lambda d: modal_worksheet(d["stack"]), ParameterTypeError,
                        rf"model=ModelStack of 2 designs.*{STACK_FIX}"),
    "half_car_worksheet": (lambda d: half_car_worksheet(d["half_stack"]), ParameterTypeError,
                           r"car=ModelStack.*HalfCar"),
    "pade_road_model": (lambda d: ss.pade_road_model(d["half_stack"], 10.0), ParameterTypeError,
                        r"model=ModelStack: build one PadeRoadModel per design"),
    "exceedance(stack response)": (lambda d: ss.exceedance(d["resp"], "stroke", "1 in"), ParameterTypeError,
                                   r"response is a stack of 2 designs.*stack\[i\]"),
    "exceedance(stack)": (lambda d: ss.exceedance(d["stack"], "stroke", "1 in"), ParameterTypeError,
                          r"response=ModelStack.*SimulationResponse"),
    "paper.figure9.paper_figure9": (lambda d: paper_figure9(d["stack"]), ParameterTypeError,
                                    r"car=ModelStack.*pass a QuarterCar"),
    "iso2631.evaluate(stack)": (lambda d: iso2631.evaluate(d["stack"]), ParameterTypeError,
                                r"response must have .time and .output"),
    "road_holding(stack)": (lambda d: ss.road_holding(d["stack"]), ParameterTypeError, r"response=ModelStack"),
    "working_space(stack)": (lambda d: ss.working_space(d["stack"]), ParameterTypeError, r"response=ModelStack"),
    "fourier_series(stack)": (lambda d: ss.fourier_series(d["stack"], 1.0, 3), ParameterTypeError, r"signal="),
    "sweep(stack as builder)": (lambda d: ss.sweep(d["stack"], {"a": [1.0]}, road=ROAD, speed=4.0, t=T,
                                                   metrics=["a_w"]), ParameterTypeError, r"builder=ModelStack"),
    "optimize(stack as builder)": (lambda d: ss.optimize(d["stack"], {"a": (0.0, 1.0)}, road=ROAD, speed=4.0, t=T,
                                                         objective="a_w"), ParameterTypeError, r"builder=ModelStack"),
    "monte_carlo(stack as builder)": (lambda d: ss.monte_carlo(d["stack"], {"a": 1.0}, n=2, speed=4.0, t=T,
                                                               metrics=["a_w"]), ParameterTypeError,
                                      r"builder=ModelStack"),
    "best_design": (lambda d: ss.best_design(d["stack"], "a_w"), ParameterTypeError, r"ds=ModelStack"),
    "best_design(response)": (lambda d: ss.best_design(d["resp"], "a_w"), ParameterTypeError, r"ds=.*sweep"),
    "pareto_front": (lambda d: ss.pareto_front(d["stack"], ["a_w"]), ParameterTypeError, r"dataset=ModelStack"),
    "report.figures": (lambda d: figures(d["resp"]), ParameterTypeError, r"result=.*ScenarioResult"),
    "report.html_report": (lambda d: html_report(d["stack"]), ParameterTypeError, r"result=ModelStack.*ScenarioResult"),
}


@pytest.mark.parametrize("call, error, match", list(REFUSES.values()), ids=list(REFUSES))
def test_refuses_a_stack_typed(data, call, error, match):
    with pytest.raises(error, match=match) as info:
        call(data)
    assert isinstance(info.value, SuspensionError)
    _close(None)


def test_a_sweep_builder_returning_a_stack_is_refused_typed(data):
    with pytest.raises(ParameterTypeError, match=r"the builder returned ModelStack"):
        ss.sweep(lambda a: data["stack"], {"a": [1.0]}, road=ROAD, speed=4.0, t=T, metrics=["a_w"])
