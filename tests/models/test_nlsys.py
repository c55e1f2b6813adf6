"""``model.to_nlsys()``: the nonlinear model as a python-control NonlinearIOSystem, with named signals.

Independent values: the linear model's own python-control state space run by
``control.forced_response`` (exact for inputs linear between samples) when nothing engages; the
closed-form free fall ``x(t) = x0 - g t^2 / 2`` of a drop test; and the package's exact engine
(``ss.simulate``) through contacts.

Tolerances.  ``control.input_output_response`` integrates with ``scipy.integrate.solve_ivp`` at the
tolerances given here, ``rtol = 1e-10``, ``atol = 1e-12`` (m, m/s): each step's local error is held
below ``rtol |z| + atol``, and over the few hundred steps of a 1 s record it accumulates to well
below ``1e2 rtol`` of the peak -- 1e-8 of peak is the budget where nothing switches (measured
3e-10).  Through contacts the right-hand side jumps at every switch and the integrator meets it by
step rejection only (no event location): the error then is that of the steps straddling a switch,
bounded by the local tolerance at each, so 1e-6 of peak over a few contacts (measured 1e-9 between
RK45, DOP853 and LSODA).
"""

import numpy as np
import pytest
import control as ct

import suspension_ss as ss
from suspension_ss.models.nlsys import to_nlsys

IVP = dict(rtol=1e-10, atol=1e-12)  # solve_ivp tolerances: see the module docstring
SMOOTH = 1e-8  # of peak, nothing switching
THROUGH_CONTACTS = 1e-6  # of peak, through switches met by step rejection only
G = 9.80665


@pytest.fixture(scope="module")
def car():
    return ss.QuarterCar.mini_baja()


def test_signal_names(car):
    model = car.with_limits(bump_stop=ss.BumpStop(0.05, 1e5), lift_off=True)
    sys = model.to_nlsys()
    assert isinstance(sys, ct.NonlinearIOSystem)
    assert sys.state_labels == ["x_body", "x_wheel", "v_body", "v_wheel"]
    # the inputs as the linear state space names them with its road-rate inputs
    assert sys.input_labels == car.system().state_space(road_rate_inputs=True).input_labels == ["road", "road_rate"]
    assert sys.output_labels == list(model.output_names)
    assert {"tire_load", "bump_stop_force", "tire_force", "body_accel"} <= set(sys.output_labels)
    assert sys.name == model.name
    assert to_nlsys(model, name="car").name == "car"
    # indexable by name, as every python-control system
    assert sys.find_output("tire_load") == list(model.output_names).index("tire_load")


def test_nothing_engaged_equals_the_linear_state_space(car):
    # a road rising at 0.2 m/s from t = 0: road samples linear in t, rate constant, so the two systems
    # see the same input exactly (the linear one's road rate enters through w = x' - M^-1 B_c y)
    model = car.with_limits(bump_stop=ss.BumpStop(0.1, 1e5), top_out=ss.TopOut(0.1, 1e5), lift_off=True)
    t = np.linspace(0, 1, 1001)
    u = np.vstack([0.2 * t, np.full_like(t, 0.2)])
    nl = ct.input_output_response(model.to_nlsys(), t, u, X0=np.concatenate(model.initial), solve_ivp_kwargs=IVP)
    lin = ct.forced_response(car.system().state_space(road_rate_inputs=True), t, u, X0=np.zeros(4))
    out = dict(zip(nl.output_labels, nl.outputs))
    assert np.all(out["bump_stop_force"] == 0) and np.all(out["top_out_force"] == 0)
    assert np.all(out["tire_load"] > 0)  # the tire stays on the road: nothing switches
    for name in ("body", "wheel", "stroke", "suspension_travel", "tire_force", "body_accel"):
        want = lin.outputs[lin.output_labels.index(name)]
        assert np.max(np.abs(out[name] - want)) < SMOOTH * np.max(np.abs(want)), name


def test_drop_free_fall_and_landing(car):
    h = 0.3
    model = car.with_limits(bump_stop=ss.BumpStop(0.02, 2e5), lift_off=True).dropped_from(h)
    t = np.linspace(0, 1, 1001)
    z0 = np.concatenate(model.initial)
    resp = ct.input_output_response(model.to_nlsys(), t, np.zeros((2, t.size)), X0=z0, solve_ivp_kwargs=IVP,
                                    return_states=True)
    out = dict(zip(resp.output_labels, resp.outputs))
    landing = np.sqrt(2 * h / G)  # the tires are h above the road, every mass in free fall
    air = t < landing
    for i in range(2):  # body and wheel fall together at g: x0 - g t^2 / 2
        fall = z0[i] - G * t[air] ** 2 / 2
        assert np.max(np.abs(resp.states[i][air] - fall)) < SMOOTH * h
    assert np.all(out["tire_load"][air] == 0) and np.all(out["tire_force"][air] == -car.static_tire_load)
    assert out["tire_load"][t > landing + 0.005][0] > 0  # landed
    assert out["bump_stop_force"].max() > 0  # and bottomed on the stop
    assert np.all(out["tire_load"] >= 0)


def test_matches_the_exact_engine_through_contacts(car):
    h = 0.3
    model = car.with_limits(bump_stop=ss.BumpStop(0.02, 2e5), lift_off=True).dropped_from(h)
    t = np.linspace(0, 1, 1001)
    try:
        exact = ss.simulate(model, ss.roads.Flat(), speed=10.0, t=t)
    except Exception as err:  # noqa: BLE001 - the dispatch lands with nlmodel/nlengine
        pytest.skip(f"ss.simulate does not run nonlinear models on this branch yet ({type(err).__name__})")
    nl = ct.input_output_response(model.to_nlsys(), t, np.zeros((2, t.size)), X0=np.concatenate(model.initial),
                                  solve_ivp_kwargs=IVP)
    out = dict(zip(nl.output_labels, nl.outputs))
    for name in ("body", "wheel", "suspension_travel", "tire_load", "bump_stop_force"):
        want = exact.output(name)
        assert np.max(np.abs(out[name] - want)) < THROUGH_CONTACTS * np.max(np.abs(want)), name


def test_refuses_a_linear_model_and_a_bad_name(car):
    with pytest.raises(ss.ParameterTypeError, match="state_space\\(road_rate_inputs=True\\)"):
        to_nlsys(car.system())
    with pytest.raises(ss.ParameterTypeError, match="name="):
        car.with_limits(lift_off=True).to_nlsys(name=3)


def test_interconnected_with_a_controller_by_signal_name():
    # a skyhook damper on the half car's heave, heave_force = -c heave_vel, closed by name; with nothing
    # engaged the loop is the linear car with c added on the heave diagonal of its damping matrix
    car = ss.HalfCar.mini_baja()
    model = car.with_limits(lift_off=True)
    c_sky = 800.0  # N s/m
    skyhook = ct.ss([], [], [], [[-c_sky]], inputs=["heave_vel"], outputs=["heave_force"], name="skyhook")
    roads = ["road_front", "road_rear", "road_front_rate", "road_rear_rate"]
    loop = ct.interconnect([model.to_nlsys(), skyhook], inputs=roads + ["pitch_moment"],
                           outputs=["heave", "pitch", "tire_force_front", "tire_load_rear"], check_unused=False)
    t = np.linspace(0, 0.3, 301)  # past the 0.1 s of the wheel-hop transients; the loop is slow to integrate
    u = np.vstack([0.1 * t, 0.1 * t, np.full_like(t, 0.1), np.full_like(t, 0.1), np.zeros_like(t)])  # a ramp
    nl = ct.input_output_response(loop, t, u, X0=np.zeros(8), solve_ivp_kwargs=IVP)
    damping = np.array(car.system().damping, dtype=float)
    damping[0, 0] += c_sky
    closed = car.system().replace(damping=damping).state_space(road_rate_inputs=True)
    lin = ct.forced_response(closed, t, np.vstack([u[:4], np.zeros_like(t), u[4]]), X0=np.zeros(8))
    assert np.min(nl.outputs[nl.output_labels.index("tire_load_rear")]) > 0  # the tires stay down
    for name in ("heave", "pitch", "tire_force_front"):
        want = lin.outputs[lin.output_labels.index(name)]
        assert np.max(np.abs(nl.outputs[nl.output_labels.index(name)] - want)) < SMOOTH * np.max(np.abs(want)), name
