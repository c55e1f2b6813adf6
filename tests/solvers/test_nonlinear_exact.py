"""The exact event-driven engine (solvers/nonlinear_exact.py) against closed forms, the linear engine and Radau.

Error budget of the engine: between events the exact FOH recursion of each regime, rounding only
(~1e-16 of the state per step, at worst adding up linearly: 1e-13 over 1e3 steps); events located by
brentq to 1e-12 of the step (1e-15 s at dt = 1 ms) on the exact in-step solution, the state handed over
continuously.  So every closed form below holds to rounding, and a 1e-10 or 1e-12 keeps two orders of
margin.  Against solve_ivp Radau (rtol 1e-10, nlmodel's engine, one integration per sample step) the
budget is Radau's: its local errors, held below rtol of the state's scale per step, add up over the steps
within one decay time of the body mode (~200 steps): ~2e-8 of the state's scale; an event time moves by
that state error over the guard's rate (~1e-8 m / 1 m/s = 1e-8 s); so 1e-6 (in s, or of a peak) leaves two
orders of margin.
"""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import InvalidParameterError
from suspension_ss.solvers import nonlinear_exact
from suspension_ss.solvers.signals import InputSignals, force_signals, road_signals

G = 9.80665  # standard gravity (exact, CGPM 1901)
MS, MU, KS, KT, CS, CT = 250.0, 35.0, 2.0e4, 1.8e5, 1500.0, 100.0
CAR = ss.QuarterCar(MS, MU, KS, KT, CS, CT)


def _bumps(amplitude=0.01, wavelength=2.0):
    """A smooth sine road (m): y = A (1 - cos(2 pi s / lambda)) / 2."""
    return lambda s: amplitude * 0.5 * (1 - np.cos(2 * np.pi * np.asarray(s) / wavelength))


def _peak_error(a, b):
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


def test_nothing_engaged_equals_linear_simulate():
    # stops 0.2 m away and a tire that stays loaded: one regime, the linear model's; both engines are the
    # exact FOH recursion with the road rate folded into the state (w = x' - G_c y, the tire damper), so
    # they differ by rounding alone: ~1e-16 per step over 1000 steps, well inside 1e-12 of peak
    t = np.arange(1001) * 1e-3
    road = _bumps()
    linear = ss.simulate(CAR.system(), road, speed=10.0, t=t)
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.2, 1e5), top_out=ss.TopOut(0.2, 1e5))
    resp = ss.simulate(model, road, speed=10.0, t=t, method="exact")
    assert resp.method == "exact" and resp.events == ()
    for name in CAR.system().output_names:
        assert _peak_error(resp.output(name), linear.output(name)) <= 1e-12, name
    np.testing.assert_allclose(resp.output("tire_load"), resp.output("tire_force") + (MS + MU) * G, rtol=1e-12)


def test_auto_picks_the_exact_engine():
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.02, 1e5))
    resp = ss.simulate(model, _bumps(0.05), speed=10.0, t=np.arange(301) * 1e-3)
    assert resp.method == "exact"


def test_drop_free_fall_then_landing():
    # released with every internal force zero: body and wheel fall at g until the tire touches, x = x0 - g t^2/2
    # (the regime's FOH step is exact for a constant input: rounding only, ~300 steps x 1e-16 x 1 m);
    # landing when the tire has fallen the height, t = sqrt(2 h / g), located to 1e-15 s
    height = 0.4
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.03, 2e5)).dropped_from(height)
    t = np.arange(501) * 1e-3
    resp = ss.simulate(model, None, t=t, method="exact")
    landing = np.sqrt(2 * height / G)
    air = t < landing
    for i, name in enumerate(("body", "wheel")):
        x0 = model.initial[0][i]
        np.testing.assert_allclose(resp.output(name)[air], x0 - G * t[air] ** 2 / 2, rtol=0, atol=1e-12)
        np.testing.assert_allclose(resp.output(name + "_vel")[air], -G * t[air], rtol=0, atol=1e-12)
    flight = resp.events[0]
    assert (flight.kind, flight.start) == ("lift_off", 0.0)
    assert flight.end == pytest.approx(landing, abs=1e-12)
    assert np.all(resp.output("tire_load") >= 0.0)
    np.testing.assert_array_equal(resp.output("tire_load")[air], 0.0)


@pytest.mark.parametrize("damping", [0.0, 40.0])
def test_mass_on_a_linear_stop_closed_form(damping):
    # a free mass at v0 meets a Kelvin-Voigt stop (clearance c): from contact, with a = zeta w and
    # wd = w sqrt(1 - zeta^2), p = (v0/wd) e^{-a s} sin(wd s) and F = k p + c_d p' = v0 e^{-a s}(A sin + c_d cos),
    # A = (k - c_d a)/wd.  Released at F = 0: wd s = pi - atan2(c_d wd, k - c_d a) (pi / w undamped), peak at
    # F' = 0: wd s = atan2(A wd - a c_d, a A + c_d wd) (k v0 / w undamped).  All to rounding: 1e-10.
    m, k, c, v0 = 2.0, 1e5, 0.01, 1.5
    system = ss.MechanicalSystem([[m]], [[0.0]])
    model = ss.NonlinearSystem.from_system(system, [ss.BumpStop(c, k, damping).between("x1")], gravity=0.0)
    model = model.replace(initial=([0.0], [-v0]))
    w = np.sqrt(k / m)
    a = damping / (2 * m)
    wd = np.sqrt(w ** 2 - a ** 2)
    amp = (k / m - damping / m * a) / wd * m
    duration = (np.pi - np.arctan2(damping * wd, k - damping * a)) / wd
    s_pk = np.arctan2(amp * wd - a * damping, a * amp + damping * wd) / wd
    f_pk = v0 * np.exp(-a * s_pk) * (amp * np.sin(wd * s_pk) + damping * np.cos(wd * s_pk))
    if damping == 0:
        assert duration == pytest.approx(np.pi / w, rel=1e-15) and f_pk == pytest.approx(k * v0 / w, rel=1e-14)
    resp = ss.simulate(model, None, t=np.arange(301) * 1e-4, method="exact")
    (event,) = resp.events
    assert event.kind == "bump_stop"
    assert event.start == pytest.approx(c / v0, rel=1e-10)
    assert event.duration == pytest.approx(duration, rel=1e-10)
    assert event.peak_force == pytest.approx(f_pk, rel=1e-10)
    if damping == 0:  # elastic: it leaves at +v0
        np.testing.assert_allclose(resp.output("x1_vel")[resp.time > event.end], v0, rtol=1e-12)


def test_drop_against_radau():
    # a 0.3 m drop onto the tire with a bump stop and a top-out engaging: events and peaks against Radau
    # (rtol 1e-10) to 1e-6 s and 1e-6 of the peak, the states to 1e-6 of their peak (budget in the header)
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.03, 2e5, 500.0), top_out=ss.TopOut(0.03, 2e5)).dropped_from(0.3)
    t = np.arange(601) * 1e-3
    exact = ss.simulate(model, None, t=t, method="exact")
    radau = ss.simulate(model, None, t=t, method="radau")
    kinds = {e.kind for e in exact.events}
    assert {"lift_off", "bump_stop"} <= kinds
    assert [(e.kind, e.name) for e in exact.events] == [(e.kind, e.name) for e in radau.events]
    for a, b in zip(exact.events, radau.events):
        assert a.start == pytest.approx(b.start, abs=1e-6)
        assert (a.end is None) == (b.end is None)
        if a.end is not None:
            assert a.end == pytest.approx(b.end, abs=1e-6)
        if a.peak_force is not None:
            assert a.peak_force == pytest.approx(b.peak_force, rel=1e-6)
    scale = np.max(np.abs(radau.states), axis=-1, keepdims=True)
    assert np.max(np.abs(exact.states - radau.states) / scale) <= 1e-6


def _energy(model, resp):
    """Kinetic + suspension spring + gravity + tire, stops (J), for a quarter car with dampers off.

    From static equilibrium: the spring is compressed s0 = m_s g / k_s there, the tire d0 = (m_s + m_u) g / k_t
    (the tire contact's offset); V = k_s (s0 - x_b + x_w)^2 / 2 + g (m_s x_b + m_u x_w) + sum k p^2 / 2 (p > 0).
    """
    z = resp.states
    u = np.asarray(resp.input_signals[1])
    xb, xw, vb, vw = z
    g = model.gravity
    s0 = MS * g / KS
    p, _ = model.contact_state(z, u)
    stiff = np.array([c.stiffness for c in model.contacts])[:, None]
    stored = 0.5 * stiff * np.maximum(p, 0.0) ** 2
    return 0.5 * (MS * vb ** 2 + MU * vw ** 2) + 0.5 * KS * (s0 - xb + xw) ** 2 + g * (MS * xb + MU * xw) + \
        stored.sum(axis=0)


def test_energy_constant_across_100_contacts():
    # dampers off, dropped 0.15 m: the car bounces on its tire and stops for ever; total energy constant.
    # Budget: rounding of the recursion, ~1e-16 of the state per step over 2e4 steps (2e-12 at worst, linear)
    # and each event's 1e-15 s x (force x velocity ~ 1e4 W) = 1e-11 J, non-cumulative: 1e-9 of the drop's
    # energy (m g h = 420 J) holds with margin
    car = ss.QuarterCar(MS, MU, KS, KT, 0.0, 0.0)
    model = car.with_limits(bump_stop=ss.BumpStop(0.02, 2e5), top_out=ss.TopOut(0.02, 1e5)).dropped_from(0.15)
    t = np.arange(20001) * 1e-3
    resp = ss.simulate(model, None, t=t, method="exact")
    energy = _energy(model, resp)
    contacts = sum(1 for e in resp.events if e.kind != "lift_off") + sum(1 for e in resp.events if e.end)
    assert contacts >= 100
    drop = (MS + MU) * G * 0.15
    assert np.max(np.abs(energy - energy[0])) <= 1e-9 * drop


def _cliff(s):
    """A road that falls away 0.15 m over 0.3 m (m)."""
    x = np.clip((np.asarray(s, float) - 0.5) / 0.3, 0.0, 1.0)
    return -0.15 * 0.5 * (1 - np.cos(np.pi * x))


def test_lift_off_landing_against_radau_and_ballistic_flight():
    t = np.arange(401) * 1e-3
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.05, 2e5))
    exact = ss.simulate(model, _cliff, speed=10.0, t=t, method="exact")
    radau = ss.simulate(model, _cliff, speed=10.0, t=t, method="radau")
    load = exact.output("tire_load")
    assert np.all(load >= 0.0)
    flights = [e for e in exact.events if e.kind == "lift_off"]
    other = [e for e in radau.events if e.kind == "lift_off"]
    assert flights and flights[0].end is not None and len(flights) == len(other)
    for a, b in zip(flights, other):
        assert a.start == pytest.approx(b.start, abs=1e-6)
        assert a.end == pytest.approx(b.end, abs=1e-6)  # the landing time
    first = flights[0]
    inside = (t > first.start) & (t < first.end)
    np.testing.assert_array_equal(load[inside], 0.0)
    # in the air the centre of mass falls at g (the suspension's forces are internal): exactly a parabola,
    # here checked on its velocity, linear in time to rounding (~1e-16 x 1 m/s per step)
    vcm = (MS * exact.states[2] + MU * exact.states[3]) / (MS + MU)
    ti = t[inside]
    np.testing.assert_allclose(vcm[inside], vcm[inside][0] - G * (ti - ti[0]), rtol=0, atol=1e-12)


def test_half_car_drop_against_radau():
    # six contacts (two tires, a stop and a top-out per axle): a 0.25 m drop onto a rough road, events and states
    # against Radau (rtol 1e-10) to 1e-6 (budget in the header).  Tire dampers on: the tire load jumps at samples
    # (the road's slope changes there) and both engines switch at the sample when it jumps across zero
    # (tests/solvers/test_nonlinear_rate_jump.py)
    car = ss.HalfCar.mini_baja()
    model = car.with_limits(bump_stop=ss.BumpStop(0.03, 2e5, 500.0), top_out=ss.TopOut(0.03, 2e5)).dropped_from(0.25)
    road = ss.roads.ISO8608Road("E", length=200, seed=3)
    t = np.arange(701) * 1e-3
    exact = ss.simulate(model, road, speed=10.0, t=t, method="exact")
    radau = ss.simulate(model, road, speed=10.0, t=t, method="radau")
    assert len(exact.events) >= 8
    assert [(e.kind, e.name) for e in exact.events] == [(e.kind, e.name) for e in radau.events]
    for a, b in zip(exact.events, radau.events):
        assert a.start == pytest.approx(b.start, abs=1e-6)
        assert (a.end is None) == (b.end is None) and (a.end is None or a.end == pytest.approx(b.end, abs=1e-6))
        assert (a.peak_force is None) == (b.peak_force is None)
        if a.peak_force is not None:
            assert a.peak_force == pytest.approx(b.peak_force, rel=1e-6)
    scale = np.max(np.abs(radau.states), axis=-1, keepdims=True)
    assert np.max(np.abs(exact.states - radau.states) / scale) <= 1e-6


def test_events_are_ordered_and_complete():
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.02, 2e5, 300.0), top_out=ss.TopOut(0.02, 2e5)).dropped_from(0.2)
    resp = ss.simulate(model, None, t=np.arange(801) * 1e-3, method="exact")
    starts = [e.start for e in resp.events]
    assert starts == sorted(starts)
    for e in resp.events:
        assert e.kind in ("bump_stop", "top_out", "lift_off")
        assert e.end is None or e.end > e.start
        if e.kind != "lift_off":
            assert e.peak_force > 0


def test_exact_refuses_force_laws():
    curve = ss.DamperCurve([-1.0, 0.0, 1.0], [-1500.0, 0.0, 1500.0])
    model = CAR.with_limits(damper=curve)
    with pytest.raises(InvalidParameterError, match="method='exact'"):
        nonlinear_exact.piecewise_affine(model)
    t = np.arange(11) * 1e-3
    sig = road_signals(model.linear, None, None, t)
    sig = InputSignals(sig.road, sig.road_rate, force_signals(model.linear, None, t), {}, None)
    with pytest.raises(InvalidParameterError, match="force laws"):
        nonlinear_exact.run(model, t, sig)
    with pytest.raises(InvalidParameterError, match="method='exact'"):
        ss.simulate(model, None, t=t, method="exact")
