"""Nonlinear models in ``ss.sweep``: designs run one by one, the event metrics against closed forms.

Closed forms:

* **Contact of a mass on an undamped linear stop** (no gravity, no other force): a mass ``m`` at
  speed ``v0`` meets a stop of rate ``k`` and leaves it after half a period, ``pi / omega``,
  ``omega = sqrt(k / m)``, with the largest force at the deepest penetration ``v0 / omega``:
  ``k v0 / omega = v0 sqrt(k m)``.
* **Drop test**: ``model.dropped_from(h)`` releases the car with every internal force zero, so body
  and wheel fall freely together and the tire first touches at ``sqrt(2 h / g)``.

Tolerances.  The exact engine locates an event to ``XTOL_FRACTION = 1e-12`` of the step by root
finding on the exact in-step solution, and the solution between events is exact to round-off
(about ``1e-15`` relative per step, over a few hundred steps): the event times to ``1e-9`` s
budgets both with a wide margin.  The peak force of an event is the largest of the element's force
at the samples and the located extremum; its budget is the same round-off, ``1e-9`` relative.
"""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.sweeps.metrics import METRICS

G = 9.80665
EVENT_TIME = 1e-9  # s: root finder to 1e-12 of the step plus round-off (module docstring)
PEAK = 1e-9  # relative
MASS, V0, CLEARANCE = 2.0, 1.5, 0.01  # kg, m/s, m
T_MASS = np.linspace(0.0, 0.1, 1001)  # 0.1 ms steps, the contacts of every rate below inside the record
CAR = ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None)  # damper rates at the wheel, swept


def mass_on_stop(stiffness, damping=0.0):
    """A free mass moving at V0 towards a stop CLEARANCE away (no gravity): one contact."""
    system = ss.MechanicalSystem([[MASS]], [[0.0]], dof_names=["x"], force_inputs={"F": "x"}, name="mass")
    model = ss.NonlinearSystem.from_system(system, [ss.BumpStop(CLEARANCE, stiffness, damping).between("x")],
                                           gravity=0.0)
    return model.replace(initial=([0.0], [-V0]))


def dropped(height):
    """The Mini-Baja quarter car, unilateral tire and bump stop, dropped from *height*."""
    return CAR.with_limits(bump_stop=ss.BumpStop("3 in", "2000 lbf/in"), lift_off=True).dropped_from(height)


def car_design(clearance, damper_scale):
    """The Mini-Baja with a bump stop at *clearance* and its damper scaled (the exact engine runs it)."""
    car = CAR.replace(suspension_damping=CAR.suspension_damping * damper_scale)
    return car.with_limits(bump_stop=ss.BumpStop(clearance, "2000 lbf/in"), lift_off=True)


def test_event_metrics_are_named_and_time_only():
    for name, units in (("stop_force_peak", "N"), ("contact_time", "s"), ("airborne_time", "s")):
        assert METRICS[name].units == units
    with pytest.raises(ss.InvalidParameterError, match="needs a time history"):
        ss.sweep(car_design, {"clearance": [0.05], "damper_scale": [1.0]}, road=ss.ISO8608Road("C", seed=1),
                 speed=10.0, metrics=["contact_time"], domain="spectral", progress=False)


def test_contact_time_and_peak_force_against_the_closed_form():
    rates = [2e4, 5e4, 1e5]
    ds = ss.sweep(mass_on_stop, {"stiffness": rates}, road=None, speed=1.0, t=T_MASS,
                  metrics=["contact_time", "stop_force_peak"], progress=False)
    omega = np.sqrt(np.array(rates) / MASS)
    np.testing.assert_allclose(ds["contact_time"].values, np.pi / omega, rtol=0, atol=EVENT_TIME)
    np.testing.assert_allclose(ds["stop_force_peak"].values, np.array(rates) * V0 / omega, rtol=PEAK)
    # each cell is the design simulated alone, read from its events
    resp = ss.simulate(mass_on_stop(rates[1]), None, t=T_MASS)
    (event,) = resp.events
    assert event.kind == "bump_stop" and event.start == pytest.approx(CLEARANCE / V0, abs=EVENT_TIME)
    assert ds["contact_time"].values[1] == event.end - event.start
    assert ds["stop_force_peak"].values[1] == event.peak_force


def test_airborne_time_of_a_drop_is_the_free_fall_time():
    # heights landing at 0.143 and 0.150 s, inside a record ending at 0.16 s: too soon after the
    # touchdown (10-17 ms) for the wheel to fly again (half its 84 ms hop period)
    heights = [0.10, 0.11]
    t = np.linspace(0.0, 0.16, 161)
    ds = ss.sweep(dropped, {"height": heights}, road=ss.roads.Flat(), speed=5.0, t=t,
                  metrics=["airborne_time", "contact_time"], progress=False)
    np.testing.assert_allclose(ds["airborne_time"].values, np.sqrt(2 * np.array(heights) / G), rtol=0,
                               atol=EVENT_TIME)
    np.testing.assert_array_equal(ds["contact_time"].values, 0.0)  # no bump-stop contact this soon


def test_a_small_grid_of_clearance_and_damper_scale():
    # 3 x 2 of the 20 x 20 of benchmarks/bench_nonlinear_sweep.py: every cell equals the design alone
    grid = {"clearance": [0.03, 0.05, 0.08], "damper_scale": [0.5, 2.0]}
    road = ss.roads.SineBumpTrain(amplitude=0.12, period=3.0, power=2, length=9.0, start=1.0)
    t = np.linspace(0.0, 1.5, 1501)
    metrics = ["stop_force_peak", "contact_time", "airborne_time", "travel_peak", "tire_load_rms"]
    ds = ss.sweep(car_design, grid, road=road, speed=8.0, t=t, metrics=metrics, progress=False, batch_size=4)
    assert ds["contact_time"].dims == ("clearance", "damper_scale")
    for i, clearance in enumerate(grid["clearance"]):
        for j, scale in enumerate(grid["damper_scale"]):
            resp = ss.simulate(car_design(clearance, scale), road, speed=8.0, t=t)
            stops = [e for e in resp.events if e.kind == "bump_stop"]
            flights = [e for e in resp.events if e.kind == "lift_off"]
            end = lambda e: t[-1] if e.end is None else e.end  # noqa: E731
            assert ds["contact_time"].values[i, j] == pytest.approx(sum(end(e) - e.start for e in stops), abs=1e-15)
            assert ds["airborne_time"].values[i, j] == pytest.approx(sum(end(e) - e.start for e in flights),
                                                                     abs=1e-15)
            assert ds["stop_force_peak"].values[i, j] == max((e.peak_force for e in stops), default=0.0)
            assert ds["travel_peak"].values[i, j] == pytest.approx(np.max(np.abs(resp.output("suspension_travel"))),
                                                                   rel=1e-12)
    # a closer stop is met longer and harder (at the same damper)
    assert np.all(np.diff(ds["contact_time"].values, axis=0) <= 0)
    assert ds["contact_time"].values[0, 0] > 0


def test_event_metrics_refuse_a_linear_model():
    with pytest.raises(ss.InvalidParameterError, match=r"with_limits"):
        ss.sweep(CAR.replace, {"suspension_damping": [300.0, 600.0]}, road=ss.roads.Flat(), speed=5.0,
                 t=np.linspace(0, 1, 101), metrics=["contact_time"], progress=False)


def test_a_nonlinear_model_refuses_the_spectral_domain():
    with pytest.raises(ss.InvalidParameterError, match="no spectrum"):
        ss.sweep(car_design, {"clearance": [0.05], "damper_scale": [1.0]}, road=ss.ISO8608Road("C", seed=1),
                 speed=10.0, metrics=["a_w"], domain="spectral", progress=False)


def half_car(clearance):
    """The Mini-Baja half car with a bump stop on the front axle only and lift-off on both."""
    return ss.HalfCar.mini_baja().with_limits(bump_stop_front=ss.BumpStop(clearance, "2000 lbf/in"), lift_off=True)


def test_half_car_event_metrics_per_axle():
    road = ss.roads.HalfSineBump(0.12, 0.6, start=1.0)
    t = np.linspace(0.0, 1.0, 1001)
    ds = ss.sweep(half_car, {"clearance": [0.02, 0.04]}, road=road, speed=6.0, t=t,
                  metrics=["contact_time", "airborne_time", "stop_force_peak"], progress=False)
    assert ds["contact_time"].dims == ("clearance", "axle")
    assert list(ds["axle"].values) == ["front", "rear"]
    np.testing.assert_array_equal(ds["contact_time"].sel(axle="rear").values, 0.0)  # no stop at the rear
    np.testing.assert_array_equal(ds["stop_force_peak"].sel(axle="rear").values, 0.0)
    assert ds["contact_time"].sel(axle="front").values[0] > 0
    resp = ss.simulate(half_car(0.02), road, speed=6.0, t=t)
    for axle in ("front", "rear"):
        flights = [e for e in resp.events if e.kind == "lift_off" and e.location == axle]
        want = sum((t[-1] if e.end is None else e.end) - e.start for e in flights)
        assert ds["airborne_time"].sel(axle=axle).values[0] == pytest.approx(want, abs=1e-15)


def table_design(damper_scale):
    """The Mini-Baja dropped 0.2 m with its damper as a linear table scaled by *damper_scale* (solve_ivp)."""
    v = np.linspace(-5.0, 5.0, 11)
    return CAR.with_limits(bump_stop=ss.BumpStop("1 in", "2000 lbf/in"), lift_off=True,
                           damper=ss.DamperCurve(v, CAR.suspension_damping * damper_scale * v)).dropped_from(0.2)


def rate_design(damper_scale):
    """The same car with the linear damper scaled instead (a model of contacts only)."""
    car = CAR.replace(suspension_damping=CAR.suspension_damping * damper_scale)
    return car.with_limits(bump_stop=ss.BumpStop("1 in", "2000 lbf/in"), lift_off=True).dropped_from(0.2)


def test_a_damper_table_scale_as_a_sweep_parameter():
    # a linear table is the linear damper: the stiff integrator (Radau, rtol 1e-10) on the table and the
    # engine of the contacts-only model agree to the solve_ivp event tolerance of the issue, 1e-6 s
    scales = [0.5, 2.0]
    t = np.linspace(0.0, 0.3, 301)
    metrics = ["airborne_time", "contact_time", "stop_force_peak", "travel_peak"]
    table = ss.sweep(table_design, {"damper_scale": scales}, road=ss.roads.Flat(), speed=5.0, t=t, metrics=metrics,
                     progress=False)
    rate = ss.sweep(rate_design, {"damper_scale": scales}, road=ss.roads.Flat(), speed=5.0, t=t, metrics=metrics,
                    progress=False)
    for name in ("airborne_time", "contact_time"):
        np.testing.assert_allclose(table[name].values, rate[name].values, rtol=0, atol=1e-6)
    for name in ("stop_force_peak", "travel_peak"):
        np.testing.assert_allclose(table[name].values, rate[name].values, rtol=1e-6)
    assert rate["contact_time"].values[0] > 0 == rate["contact_time"].values[1]  # the soft damper reaches the stop
