"""Review of issue 20: the nonlinear engines against references written here from the cars' parameters.

Every reference below is an independent hybrid integration: the equations of motion written in
absolute coordinates from the car's own fields (masses, rates, static loads ``m g``), NOT the
package's ``rhs``/``regime_matrices``, integrated by scipy ``solve_ivp`` (Radau) phase by phase
with terminal events on each contact's penetration (to engage) and force (to release).

Tolerance budget.  The reference runs at ``rtol = 1e-10`` (atol ``1e-12`` m, m/s): its local errors,
below ``rtol`` of the state's scale per step, add up over at most a few hundred steps of the
controller to ~1e-8 of the scale; an event time then errs by that state error over the guard's
rate (~1e-8 m / 1 m/s = 1e-8 s) and a peak force by ~1e-8 relative.  The engines (exact: rounding;
Radau at rtol 1e-10: the same budget as the reference) add no more.  So 1e-6 (s, or of a peak, the
issue's own figure) keeps two orders of margin; measured agreement was 1e-12..1e-14.
"""

import warnings

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.interpolate import PchipInterpolator

import suspension_ss as ss

G = 9.80665
RTOL, ATOL = 1e-10, 1e-12  # the references' integrator (budget in the module docstring)
EVENT = 1e-6  # s
PEAK = 1e-6  # relative
STATE = 1e-6  # of the state's peak


def _hybrid(rhs, contacts, z0, t_end, t0=0.0, on=None):
    """Integrate ``rhs(t, z, on)`` to *t_end*, toggling contact i at the zero of its penetration
    (engaging, rising) or of its force (releasing, falling); ``contacts(z) -> [(p, F), ...]``.

    Returns the switch log ``[(i, engaged, time)]`` and a list of (t0, t1, dense solution, on)
    segments.
    """
    n = len(contacts(np.asarray(z0, float)))
    on = [False] * n if on is None else list(on)
    z, t, log, segments = np.asarray(z0, float), t0, [], []
    while t < t_end:
        events = []
        for i in range(n):
            j = 1 if on[i] else 0
            event = (lambda i, j: lambda _t, zz, *_a: contacts(zz)[i][j])(i, j)
            event.terminal, event.direction = True, (-1 if on[i] else 1)
            events.append(event)
        sol = solve_ivp(rhs, (t, t_end), z, method="Radau", rtol=RTOL, atol=ATOL, events=events,
                        args=(tuple(on),), dense_output=True)
        if sol.status != 1:
            segments.append((t, t_end, sol.sol, tuple(on)))
            break
        i = min((k for k in range(n) if sol.t_events[k].size), key=lambda k: sol.t_events[k][0])
        t_switch = sol.t_events[i][0]
        segments.append((t, t_switch, sol.sol, tuple(on)))
        z, t = sol.y_events[i][0], t_switch
        on[i] = not on[i]
        log.append((i, on[i], t))
    return log, segments


def _simulate(model, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the linear model's range warnings do not concern this check
        return ss.simulate(model, *args, **kwargs)


# --- the Mini-Baja quarter car dropped 1 m on a bump stop ------------------------------------------

QCAR = ss.QuarterCar.mini_baja()


@pytest.mark.parametrize("stop_damping", [0.0, 3000.0])
@pytest.mark.parametrize("method", ["exact", "radau"])
def test_quarter_car_drop_on_a_bump_stop_against_an_independent_hybrid(method, stop_damping):
    c = QCAR
    ms, mu, ks, cs, kt, ct = (c.sprung_mass, c.unsprung_mass, c.suspension_stiffness, c.suspension_damping,
                              c.tire_stiffness, c.tire_damping)
    clearance, kb, height = 0.03, 2e5, 1.0
    s0, d0 = ms * G / ks, (ms + mu) * G / kt  # static spring compression and tire deflection

    def contacts(z):
        xb, xw, vb, vw = z
        p_stop = -clearance - (xb - xw)
        p_tire = d0 - xw  # flat road at 0
        return [(p_stop, kb * p_stop - stop_damping * (vb - vw)), (p_tire, kt * p_tire - ct * vw)]

    def rhs(_t, z, on):
        xb, xw, vb, vw = z
        (_, f_stop), (_, f_tire) = contacts(z)
        spring = ks * (s0 - (xb - xw)) - cs * (vb - vw) + (f_stop if on[0] else 0.0)
        return [vb, vw, spring / ms - G, (-spring + (f_tire if on[1] else 0.0)) / mu - G]

    # released at rest, every internal force zero, the tire `height` above the road
    z0 = [s0 + d0 + height, d0 + height, 0.0, 0.0]
    t_end = 0.8
    log, segments = _hybrid(rhs, contacts, z0, t_end)
    stop_on = next(t for i, e, t in log if i == 0 and e)
    stop_off = next(t for i, e, t in log if i == 0 and not e)
    landing = next(t for i, e, t in log if i == 1 and e)
    seg = next(s for s in segments if s[0] == stop_on)
    ts = np.linspace(seg[0], seg[1], 4001)
    forces = np.array([contacts(seg[2](tt))[0][1] for tt in ts])
    k = int(np.argmax(forces))
    if 0 < k < ts.size - 1:  # refine an interior maximum by a parabola through the three samples
        f0, f1, f2 = forces[k - 1:k + 2]
        peak = f1 + (f2 - f0) ** 2 / (8 * (2 * f1 - f0 - f2))  # vertex of the parabola
    else:
        peak = forces[k]

    model = QCAR.with_limits(bump_stop=ss.BumpStop(clearance, kb, stop_damping), lift_off=True)
    model = model.dropped_from(height)
    np.testing.assert_allclose(np.concatenate(model.initial), z0, rtol=0, atol=1e-12)
    t = np.arange(0.0, t_end + 1e-9, 1e-3)
    resp = _simulate(model, t=t, method=method)
    assert resp.method == method
    flight = resp.events[0]
    assert flight.kind == "lift_off" and flight.start == t[0]
    assert flight.end == pytest.approx(landing, abs=EVENT)
    assert landing == pytest.approx(np.sqrt(2 * height / G), abs=EVENT)  # the reference itself: free fall
    stop = next(e for e in resp.events if e.kind == "bump_stop")
    assert stop.start == pytest.approx(stop_on, abs=EVENT)
    assert stop.end == pytest.approx(stop_off, abs=EVENT)
    # the parabola refines the sampled maximum to ~(dt F'')^2 ~ 1e-8 of the peak, inside PEAK
    assert stop.peak_force == pytest.approx(peak, rel=PEAK)
    assert resp.output("bump_stop_force").max() <= stop.peak_force * (1 + 1e-12)
    assert np.all(resp.output("tire_load") >= 0.0)


# --- the half car: per-axle events ------------------------------------------------------------------

def test_half_car_drop_events_per_axle_against_an_independent_hybrid():
    hc = ss.HalfCar.mini_baja()
    m, inertia, a, b = hc.body_mass, hc.pitch_inertia, hc.front_distance, hc.rear_distance
    ks = (hc.front_stiffness, hc.rear_stiffness)
    cs = (hc.front_damping, hc.rear_damping)
    mu = (hc.front_unsprung_mass, hc.rear_unsprung_mass)
    kt = (hc.front_tire_stiffness, hc.rear_tire_stiffness)
    ct = (hc.front_tire_damping, hc.rear_tire_damping)
    load = (m * G * b / (a + b), m * G * a / (a + b))  # static axle loads of the body
    s0 = [load[i] / ks[i] for i in range(2)]
    d0 = [(load[i] + mu[i] * G) / kt[i] for i in range(2)]
    arm = (a, -b)  # body over the axle: heave + arm * pitch (pitch positive nose up)
    clearance, kb, height = (0.02, 0.04), (1.5e5, 3e5), 0.5

    def contacts(z):
        x, v = z[:4], z[4:]
        out = []
        for i in range(2):
            p = -clearance[i] - (x[0] + arm[i] * x[1] - x[2 + i])
            out.append((p, kb[i] * p))  # undamped stops
        for i in range(2):
            p = d0[i] - x[2 + i]
            out.append((p, kt[i] * p - ct[i] * v[2 + i]))
        return out

    def rhs(_t, z, on):
        x, v = z[:4], z[4:]
        cf = contacts(z)
        f = []
        for i in range(2):
            travel = x[0] + arm[i] * x[1] - x[2 + i]
            rate = v[0] + arm[i] * v[1] - v[2 + i]
            f.append(ks[i] * (s0[i] - travel) - cs[i] * rate + (cf[i][1] if on[i] else 0.0))
        tire = [cf[2 + i][1] if on[2 + i] else 0.0 for i in range(2)]
        return [*v, (f[0] + f[1]) / m - G, (a * f[0] - b * f[1]) / inertia,
                (-f[0] + tire[0]) / mu[0] - G, (-f[1] + tire[1]) / mu[1] - G]

    model = hc.with_limits(bump_stop_front=ss.BumpStop(clearance[0], kb[0]),
                           bump_stop_rear=ss.BumpStop(clearance[1], kb[1]), lift_off=True).dropped_from(height)
    z0 = np.concatenate(model.initial)
    # the package's release state: every internal force zero in the reference's own equations
    np.testing.assert_allclose(rhs(0.0, z0, (False,) * 4)[4:], [-G, 0.0, -G, -G], rtol=0, atol=1e-9)
    t_end = 0.7
    log, _ = _hybrid(rhs, contacts, z0, t_end)
    axles = ("front", "rear", "front", "rear")
    resp = _simulate(model, t=np.arange(0.0, t_end + 1e-9, 1e-3), method="exact")
    for axle in axles[:2]:
        stops = [e for e in resp.events if e.kind == "bump_stop" and e.location == axle]
        i = axles.index(axle)
        on = [t for j, e, t in log if j == i and e]
        off = [t for j, e, t in log if j == i and not e]
        assert len(stops) == len(on) >= 1, axle
        for e, t_on, t_off in zip(stops, on, off):
            assert e.name == f"bump_stop_force_{axle}"
            assert e.start == pytest.approx(t_on, abs=EVENT) and e.end == pytest.approx(t_off, abs=EVENT)
        flights = [e for e in resp.events if e.kind == "lift_off" and e.location == axle]
        land = [t for j, e, t in log if j == 2 + i and e]
        lift = [t for j, e, t in log if j == 2 + i and not e]
        assert flights[0].start == 0.0 and flights[0].end == pytest.approx(land[0], abs=EVENT)
        assert flights[1].start == pytest.approx(lift[0], abs=EVENT)


# --- over a road: top-out with lift-off (tire damped), a digressive damper ---------------------------

MS, MU, KS, KT, CS, CT = 250.0, 35.0, 2.0e4, 1.8e5, 1500.0, 100.0
DT = 1e-3


def _cliff(s):
    """A road that falls away 0.15 m over 0.3 m (m)."""
    x = np.clip((np.asarray(s, float) - 0.5) / 0.3, 0.0, 1.0)
    return -0.15 * 0.5 * (1 - np.cos(np.pi * x))


def _stepwise(rhs, contacts, z0, t, y, on):
    """The hybrid over sampled road *y* on *t*: y linear in each step (its slope the step's), the
    regime re-evaluated at each step start with that step's slope (NL_CONTRACT, inputs between samples)."""
    z, states = np.asarray(z0, float), [np.asarray(z0, float)]
    log = []
    for k in range(t.size - 1):
        slope = (y[k + 1] - y[k]) / DT

        def road(tt, k=k, slope=slope):
            return y[k] + slope * (tt - t[k]), slope

        flags = [p > 0 and f > 0 for p, f in contacts(z, *road(t[k]))]
        for i, flag in enumerate(flags):
            if flag != on[i]:
                log.append((i, flag, t[k]))
        on = flags
        step_log, (z, on) = _hybrid_step(rhs, contacts, road, z, t[k], t[k + 1], on)
        log.extend(step_log)
        states.append(z)
    return log, np.array(states).T


def _hybrid_step(rhs, contacts, road, z, t0, t1, on):
    """One sample step of :func:`_stepwise` (events inside it)."""
    log, t = [], t0
    on = list(on)
    while True:
        events = []
        for i in range(len(on)):
            j = 1 if on[i] else 0
            event = (lambda i, j: lambda tt, zz, *_a: contacts(zz, *road(tt))[i][j])(i, j)
            event.terminal, event.direction = True, (-1 if on[i] else 1)
            events.append(event)
        sol = solve_ivp(lambda tt, zz, o: rhs(zz, o, *road(tt)), (t, t1), z, method="Radau", rtol=RTOL,
                        atol=ATOL, events=events, args=(tuple(on),))
        if sol.status != 1:
            return log, (sol.y[:, -1], on)
        i = min((k for k in range(len(on)) if sol.t_events[k].size), key=lambda k: sol.t_events[k][0])
        t, z = sol.t_events[i][0], sol.y_events[i][0]
        on[i] = not on[i]
        log.append((i, on[i], t))
        if t1 - t < 1e-14:
            return log, (z, on)


@pytest.mark.parametrize("method", ["exact", "radau"])
def test_top_out_and_lift_off_over_a_cliff_against_an_independent_hybrid(method):
    car = ss.QuarterCar(MS, MU, KS, KT, CS, CT)
    clearance, kto, cto, speed = 0.02, 1e5, 500.0, 10.0
    s0, d0 = MS * G / KS, (MS + MU) * G / KT

    def contacts(z, y, slope):
        xb, xw, vb, vw = z
        p_top = (xb - xw) - clearance
        p_tire = d0 - (xw - y)
        return [(p_top, kto * p_top + cto * (vb - vw)), (p_tire, KT * p_tire - CT * (vw - slope))]

    def rhs(z, on, y, slope):
        xb, xw, vb, vw = z
        (_, f_top), (_, f_tire) = contacts(z, y, slope)
        spring = KS * (s0 - (xb - xw)) - CS * (vb - vw) - (f_top if on[0] else 0.0)  # top-out pulls together
        return [vb, vw, spring / MS - G, (-spring + (f_tire if on[1] else 0.0)) / MU - G]

    t = np.arange(301) * DT
    y = _cliff(speed * t)
    log, states = _stepwise(rhs, contacts, np.zeros(4), t, y, [False, True])
    model = car.with_limits(top_out=ss.TopOut(clearance, kto, cto), lift_off=True)
    resp = _simulate(model, _cliff, speed=speed, t=t, method=method)
    for i, name in enumerate(("body", "wheel", "body_vel", "wheel_vel")):
        err = np.max(np.abs(resp.output(name) - states[i])) / np.max(np.abs(states[i]))
        assert err < STATE, name
    kinds = {0: "top_out", 1: "lift_off"}
    for i, kind in kinds.items():
        # a top-out engages (True) at its start; a lift-off starts when the tire contact lets go (False)
        starts = [tt for j, e, tt in log if j == i and e == (i == 0)]
        ends = [tt for j, e, tt in log if j == i and e != (i == 0)]
        events = [e for e in resp.events if e.kind == kind]
        assert len(events) == len(starts) >= 1, kind
        for e, a, b in zip(events, starts, ends):
            assert e.start == pytest.approx(a, abs=EVENT) and e.end == pytest.approx(b, abs=EVENT), kind
    assert np.all(resp.output("tire_load") >= 0.0)
    assert resp.output("top_out_force").max() > 0.0


def test_digressive_damper_against_an_independent_integration():
    car = ss.QuarterCar(MS, MU, KS, KT, CS, CT)
    v = np.array([-2.0, -0.3, 0.0, 0.3, 2.0])
    f = np.array([-1500.0, -600.0, 0.0, 900.0, 2400.0])
    curve = PchipInterpolator(v, f)  # the law the DamperCurve docstring states: PCHIP
    speed = 12.0
    t = np.arange(201) * DT

    def road(s):
        return 0.03 * 0.5 * (1 - np.cos(2 * np.pi * np.asarray(s) / 1.5))

    y = road(speed * t)

    def rhs(z, _on, yy, slope):
        xb, xw, vb, vw = z
        damper = float(curve(vb - vw))  # rebound (extension) positive, resisting it
        spring = KS * (xb - xw)
        tire = KT * (xw - yy) + CT * (vw - slope)
        return [vb, vw, (-spring - damper) / MS, (spring + damper - tire) / MU]

    _, states = _stepwise(rhs, lambda z, yy, s: [], np.zeros(4), t, y, [])
    resp = _simulate(car.with_limits(damper=ss.DamperCurve(v, f), lift_off=False), road, speed=speed, t=t)
    assert resp.method == "radau"
    rate = states[2] - states[3]
    assert np.max(np.abs(rate)) > 0.3  # the table's digressive part is met
    for i, name in enumerate(("body", "wheel", "body_vel", "wheel_vel")):
        err = np.max(np.abs(resp.output(name) - states[i])) / np.max(np.abs(states[i]))
        assert err < STATE, name
    force = resp.output("damper_force")
    assert np.max(np.abs(force - curve(rate))) < STATE * np.max(np.abs(force))
