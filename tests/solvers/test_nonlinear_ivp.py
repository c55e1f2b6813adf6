"""The solve_ivp engine of nonlinear models against closed forms, the linear engine and a second integrator.

Every run here asks for ``method="radau"`` (the engine under test), whatever ``"auto"`` picks.

Error budget of the engine (solvers/nonlinear.py): one Radau IIA (order 5) integration per sample step,
its local error held below ``rtol |z| + atol`` per step by the step-size controller, ``rtol = 1e-10``.
Propagated through damped dynamics, the local errors of the steps within one decay time of the slowest
mode add up: at most ``n_decay rtol`` of the state's scale, ``n_decay = 1 / (zeta w dt)`` the steps per
decay time (``IVP_BUDGET`` below).  Where the solution is a polynomial of degree <= 3 in time (free
fall) the collocation is exact and only rounding is left; where the dynamics keep a linear invariant
(the centre of mass of a flying car) every Runge-Kutta method keeps it to rounding.
"""

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

import suspension_ss as ss
from suspension_ss import InvalidParameterError

G = 9.80665  # standard gravity (exact, CGPM 1901)
MS, MU, KS, KT, CS, CT = 250.0, 35.0, 2.0e4, 1.8e5, 1500.0, 100.0
CAR = ss.QuarterCar(MS, MU, KS, KT, CS, CT)
RTOL = 1e-10  # the engine's default
# the body mode (w = 8.3 rad/s, zeta ~ 0.3) decays in 1/(zeta w) = 0.4 s = 200 steps of 2 ms: 200 rtol
IVP_BUDGET = 200 * RTOL
DT = 2e-3


def _bumps(amplitude=0.01, wavelength=2.0):
    """A smooth sine road (m): y = A (1 - cos(2 pi s / lambda)) / 2."""
    return (lambda s: amplitude * 0.5 * (1 - np.cos(2 * np.pi * np.asarray(s) / wavelength)))


def _peak_error(a, b):
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


def test_no_element_engaged_equals_linear():
    t = np.arange(101) * DT
    road = _bumps()
    linear = ss.simulate(CAR.system(), road, speed=10.0, t=t)
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.2, 1e5), top_out=ss.TopOut(0.2, 1e5))
    resp = ss.simulate(model, road, speed=10.0, t=t, method="radau")
    assert resp.method == "radau" and resp.events == ()
    for name in ("body", "wheel", "suspension_travel", "tire_force", "body_accel", "wheel_accel", "stroke"):
        assert _peak_error(resp.output(name), linear.output(name)) < IVP_BUDGET, name
    # the total tire load is the static load plus the dynamic force
    np.testing.assert_allclose(resp.output("tire_load"), resp.output("tire_force") + (MS + MU) * G, rtol=1e-12)
    np.testing.assert_array_equal(resp.output("bump_stop_force"), 0.0)
    assert resp.output("road_elevation").shape == t.shape


def test_drop_free_fall_and_landing():
    height = 0.1
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.03, 2e5)).dropped_from(height)
    t = np.arange(201) * 1e-3
    resp = ss.simulate(model, None, t=t, method="radau")
    landing = np.sqrt(2 * height / G)  # the tire's bottom falls the height: g t^2 / 2 = h
    air = t < landing
    for i, name in enumerate(("body", "wheel")):
        x0 = model.initial[0][i]
        # free fall is a quadratic, which the collocation integrates exactly: rounding only,
        # ~ steps x eps x |x| = 150 x 2.2e-16 x 0.3 m = 1e-14 m
        np.testing.assert_allclose(resp.output(name)[air], x0 - G * t[air] ** 2 / 2, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(resp.output("tire_load")[air], 0.0)
    flight = resp.events[0]
    assert (flight.kind, flight.name, flight.start) == ("lift_off", "tire_load", 0.0)
    # the landing is the root of a quadratic guard: located to the root finder's 4 eps in time
    assert flight.end == pytest.approx(landing, abs=1e-12)
    assert flight.peak_force > (MS + MU) * G
    assert np.all(resp.output("tire_load") >= 0.0)


def test_mass_on_a_linear_stop_closed_form():
    # a free mass at v0 meets an undamped stop: half a period of w = sqrt(k/m) in contact, peak force k v0 / w
    m, k, c, v0 = 2.0, 1e5, 0.01, 1.5
    system = ss.MechanicalSystem([[m]], [[0.0]])
    model = ss.NonlinearSystem.from_system(system, [ss.BumpStop(c, k).between("x1")], gravity=0.0)
    model = model.replace(initial=([0.0], [-v0]))
    t = np.arange(301) * 1e-4
    resp = ss.simulate(model, None, t=t, method="radau")
    w = np.sqrt(k / m)
    (event,) = resp.events
    assert event.kind == "bump_stop" and event.location is None
    # event times from the dense output: the state's error (rtol of the scale) over the guard's rate v0
    assert event.start == pytest.approx(c / v0, rel=1e-9)
    assert event.duration == pytest.approx(np.pi / w, rel=1e-8)
    assert event.peak_force == pytest.approx(k * v0 / w, rel=1e-9)
    # elastic: it leaves at +v0
    after = t > event.end
    np.testing.assert_allclose(resp.output("x1_vel")[after], v0, rtol=1e-8)


def test_mass_on_a_damped_stop_releases_when_the_force_vanishes():
    # Kelvin-Voigt stop: p = v0/wd exp(-zeta w t) sin(wd t); released when k p + c p' = 0, before p = 0
    m, k, cd, v0 = 2.0, 1e5, 40.0, 1.5
    w, zeta = np.sqrt(k / m), cd / (2 * np.sqrt(k * m))
    wd = w * np.sqrt(1 - zeta**2)

    def force(s):
        p = v0 / wd * np.exp(-zeta * w * s) * np.sin(wd * s)
        dp = v0 * np.exp(-zeta * w * s) * (np.cos(wd * s) - zeta * w / wd * np.sin(wd * s))
        return k * p + cd * dp

    release = brentq(force, 0.5 * np.pi / wd, np.pi / wd, xtol=1e-15)
    peak = -minimize_scalar(lambda s: -force(s), bounds=(0, release), method="bounded",
                            options={"xatol": 1e-13}).fun
    system = ss.MechanicalSystem([[m]], [[0.0]])
    model = ss.NonlinearSystem.from_system(system, [ss.BumpStop(0.0, k, cd).between("x1")], gravity=0.0)
    model = model.replace(initial=([0.0], [-v0]))
    resp = ss.simulate(model, None, t=np.arange(201) * 1e-4, method="radau")
    (event,) = resp.events
    assert event.start == pytest.approx(0.0, abs=1e-12)
    assert event.end == pytest.approx(release, rel=1e-8)
    assert event.peak_force == pytest.approx(peak, rel=1e-8)


def test_lift_off_ballistic_flight():
    # a road that falls away 0.15 m over 30 ms: the wheel cannot follow, the car flies and lands
    def cliff(s):
        s = np.asarray(s, dtype=float)
        x = np.clip((s - 0.5) / 0.3, 0.0, 1.0)
        return -0.15 * 0.5 * (1 - np.cos(np.pi * x))

    road = cliff
    t = np.arange(301) * 1e-3
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.05, 2e5))
    resp = ss.simulate(model, road, speed=10.0, t=t, method="radau")
    load = resp.output("tire_load")
    assert np.all(load >= 0.0)
    flights = [e for e in resp.events if e.kind == "lift_off"]
    assert flights and flights[0].end is not None
    first = flights[0]
    inside = np.flatnonzero((t > first.start) & (t < first.end))
    np.testing.assert_array_equal(load[inside], 0.0)
    # in the air the car's centre of mass is ballistic (the suspension's forces are internal); Radau keeps
    # this linear invariant to rounding: ~ steps x eps x scale = 100 x 2.2e-16 x 0.2 m
    x, v = resp.states[:2], resp.states[2:]
    cm = (MS * x[0] + MU * x[1]) / (MS + MU)
    vcm = (MS * v[0] + MU * v[1]) / (MS + MU)
    a = inside[0]
    s = t[inside] - t[a]
    np.testing.assert_allclose(cm[inside], cm[a] + vcm[a] * s - G * s**2 / 2, rtol=0, atol=1e-10)
    # landing time against a second integrator (LSODA, its own error control)
    other = ss.simulate(model, road, speed=10.0, t=t, method="lsoda")
    assert other.method == "lsoda"
    other_first = [e for e in other.events if e.kind == "lift_off"][0]
    assert other_first.start == pytest.approx(first.start, abs=1e-6)
    assert other_first.end == pytest.approx(first.end, abs=1e-6)


def test_energy_is_conserved_without_dampers():
    car = ss.QuarterCar(MS, MU, KS, KT)
    stop, top = ss.BumpStop(0.02, 2e5), ss.TopOut(0.04, 1e5)
    model = car.with_limits(bump_stop=stop, top_out=top).dropped_from(0.15)
    t = np.arange(401) * 1e-3
    resp = ss.simulate(model, None, t=t, method="radau")
    assert len(resp.events) >= 3  # the flight, bump-stop and top-out contacts
    x, v = resp.states[:2], resp.states[2:]
    sag, tire0 = MS * G / KS, (MS + MU) * G / KT
    travel = x[0] - x[1]
    p_tire = np.maximum(tire0 - x[1], 0.0)
    p_bump = np.maximum(-stop.clearance - travel, 0.0)
    p_top = np.maximum(travel - top.clearance, 0.0)
    energy = (0.5 * MS * v[0] ** 2 + 0.5 * MU * v[1] ** 2 + 0.5 * KS * (sag - travel) ** 2
              + 0.5 * KT * p_tire**2 + 0.5 * stop.stiffness * p_bump**2 + 0.5 * top.stiffness * p_top**2
              + MS * G * x[0] + MU * G * x[1])
    # undamped: the local errors (rtol of the state per step) add up over the 400 steps: 400 rtol
    assert np.max(np.abs(energy - energy[0])) / energy[0] < 400 * RTOL


def test_linear_damper_curve_equals_the_linear_damper():
    t = np.arange(101) * DT
    road = _bumps(0.02)
    plain = ss.simulate(CAR.with_limits(), road, speed=10.0, t=t, method="radau")
    curve = ss.simulate(CAR.with_limits(damper=ss.DamperCurve.linear(CS)), road, speed=10.0, t=t)
    assert curve.method == "radau"
    # two runs of the same dynamics (the PCHIP of a line is the line to rounding), each within IVP_BUDGET
    for name in ("body", "wheel", "tire_load", "body_accel"):
        assert _peak_error(curve.output(name), plain.output(name)) < 2 * IVP_BUDGET, name
    rate = curve.output("body_vel") - curve.output("wheel_vel")
    np.testing.assert_allclose(curve.output("damper_force"), CS * rate, rtol=0, atol=1e-12 * CS * np.max(np.abs(rate)))


def test_linear_spring_curve_equals_the_linear_spring():
    t = np.arange(101) * DT
    road = _bumps(0.02)
    plain = ss.simulate(CAR.with_limits(), road, speed=10.0, t=t, method="radau")
    spring = ss.SpringCurve([0.0, 0.3], [0.0, 0.3 * KS])
    curve = ss.simulate(CAR.with_limits(spring=spring), road, speed=10.0, t=t)
    for name in ("body", "wheel", "tire_load"):
        assert _peak_error(curve.output(name), plain.output(name)) < 2 * IVP_BUDGET, name
    # at rest it carries the body's weight: m_s g at static equilibrium
    assert curve.output("spring_force")[0] == pytest.approx(MS * G, rel=1e-12)


def test_digressive_damper_against_a_second_integrator():
    v = [-2.0, -0.3, 0.0, 0.3, 2.0]
    f = [-1500.0, -600.0, 0.0, 900.0, 2400.0]
    model = CAR.with_limits(damper=ss.DamperCurve(v, f))
    t = np.arange(101) * DT
    road = _bumps(0.03, 1.5)
    radau = ss.simulate(model, road, speed=12.0, t=t, method="radau")
    lsoda = ss.simulate(model, road, speed=12.0, t=t, method="lsoda")
    # LSODA's error control is looser (measured ~1e-7 of the peak on the linear car): 1e-6
    for name in ("body", "wheel", "damper_force"):
        assert _peak_error(lsoda.output(name), radau.output(name)) < 1e-6, name
    # digressive: less force at speed than the linear damper through the first point would give
    travel_rate = radau.output("body_vel") - radau.output("wheel_vel")
    fast = np.abs(travel_rate) > 0.3
    assert np.any(fast)  # the digressive part of the table is met (else the check below is empty)
    if np.any(fast):
        assert np.all(np.abs(radau.output("damper_force")[fast]) < 3000.0 * np.abs(travel_rate[fast]))


def test_progressive_stop_with_a_linear_table_equals_the_linear_stop():
    k = 2e5
    t = np.arange(151) * 1e-3
    road = (lambda s: 0.08 * np.sin(np.pi * np.clip(np.asarray(s) / 1.5, 0, 1)) ** 2)
    stop_lin = CAR.with_limits(bump_stop=ss.BumpStop(0.005, k))
    stop_tab = CAR.with_limits(bump_stop=ss.BumpStop(0.005, table=([0.0, 0.1], [0.0, 0.1 * k])))
    a = ss.simulate(stop_lin, road, speed=10.0, t=t, method="radau")
    b = ss.simulate(stop_tab, road, speed=10.0, t=t, method="radau")
    ea = [e for e in a.events if e.kind == "bump_stop"]
    eb = [e for e in b.events if e.kind == "bump_stop"]
    assert ea and len(ea) == len(eb)
    for x, y in zip(ea, eb):
        assert y.start == pytest.approx(x.start, abs=1e-8)
        assert y.end == pytest.approx(x.end, abs=1e-8)
        assert y.peak_force == pytest.approx(x.peak_force, rel=1e-6)
    assert _peak_error(b.output("body"), a.output("body")) < 2 * IVP_BUDGET


def test_table_outside_its_range_refused_when_asked():
    curve = ss.DamperCurve([-0.01, 0.0, 0.01], [-20.0, 0.0, 20.0], extrapolate="refuse")
    model = CAR.with_limits(damper=curve)
    with pytest.raises(InvalidParameterError, match="outside the table"):
        ss.simulate(model, _bumps(0.05, 1.0), speed=10.0, t=np.arange(51) * DT)


def test_half_car_drop_lands_both_axles():
    half = ss.HalfCar.mini_baja()
    model = half.with_limits(bump_stop=ss.BumpStop("1 in", "1500 lbf/in")).dropped_from(0.05)
    t = np.arange(151) * 1e-3
    resp = ss.simulate(model, None, t=t, outputs=["heave", "pitch", "tire_load_front", "tire_load_rear"],
                       method="radau")
    flights = {e.location: e for e in resp.events if e.kind == "lift_off"}
    assert set(flights) == {"front", "rear"}
    landing = np.sqrt(2 * 0.05 / G)
    for e in flights.values():
        assert e.start == 0.0 and e.end == pytest.approx(landing, abs=1e-12)
    for name in ("tire_load_front", "tire_load_rear"):
        assert np.all(resp.output(name) >= 0.0)
    air = t < landing
    np.testing.assert_allclose(resp.output("pitch")[air], model.initial[0][1], rtol=0, atol=1e-13)


def test_dispatch_and_arguments():
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.05, 1e5))
    t = np.arange(11) * DT
    resp = ss.simulate(model, None, t=t, outputs=["body", "tire_load"])
    assert resp.method in ("exact", "radau")
    assert resp.output_labels == ["body", "tire_load", "road_elevation"]
    assert resp.states.shape == (4, t.size) and resp.state_labels == list(model.state_names)
    np.testing.assert_array_equal(resp.output("body"), 0.0)  # at rest in static equilibrium stays there
    with pytest.raises(InvalidParameterError, match="method='recursive'"):
        ss.simulate(model, None, t=t, method="recursive")
    with pytest.raises(InvalidParameterError, match="limits="):
        ss.simulate(model, None, t=t, limits={"stroke": (0.05, 0.05)})
    with pytest.raises(InvalidParameterError, match="not an output"):
        ss.simulate(model, None, t=t, outputs=["nothing"])
    tabled = CAR.with_limits(damper=ss.DamperCurve([-1, 1], [-1000, 1000]))
    with pytest.raises(InvalidParameterError, match="method='exact'"):
        ss.simulate(tabled, None, t=t, method="exact")
    assert ss.simulate(tabled, None, t=t).method == "radau"
    # initial conditions override the model's (from static equilibrium)
    moved = ss.simulate(model, None, t=t, x0=[0.01, 0.0])
    assert moved.output("body")[0] == 0.01
    with pytest.raises(InvalidParameterError, match="initial x0 has length 1"):
        ss.simulate(model, None, t=t, x0=[0.01])
    # the step rule of the linear model applies to the inputs' representation
    with pytest.warns(ss.TimeStepWarning):
        ss.simulate(model, np.zeros(6), t=np.arange(6) * 0.02)
