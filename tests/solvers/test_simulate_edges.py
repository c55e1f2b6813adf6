"""simulate edges against closed forms: grids, states, continued runs, stacks, forces, roads.

Moved verbatim from tests/solvers/test_mutation_gaps.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import InvalidParameterError, MechanicalSystem, RoadInput, TimeStepWarning

pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


METHODS = ("recursive", "lsim", "convolution")


TOL = 1e-10


M, K, C = 2.0, 800.0, 16.0  # 1-DOF: f_n = sqrt(400)/(2 pi) = 3.18 Hz, zeta = 0.2


# ----------------------------------------------------------------- helpers
def rel(a, ref):
    """``max |a - ref| / max |ref|`` (error relative to the truth's peak)."""
    a, ref = np.asarray(a, float), np.asarray(ref, float)
    assert a.shape == ref.shape, (a.shape, ref.shape)
    scale = np.max(np.abs(ref))
    return float(np.max(np.abs(a - ref)) / (scale if scale > 0 else 1.0))


def free_response(m, k, c, x0, v0, t):
    """Closed-form free response ``x(t), x'(t)`` of ``m x'' + c x' + k x = 0`` (under-damped, Inman 1.3)."""
    w = np.sqrt(k / m)
    zeta = c / (2 * np.sqrt(k * m))
    assert zeta < 1
    s = zeta * w
    wd = w * np.sqrt(1 - zeta**2)
    a, b = x0, (v0 + s * x0) / wd
    e = np.exp(-s * t)
    x = e * (a * np.cos(wd * t) + b * np.sin(wd * t))
    v = e * ((b * wd - s * a) * np.cos(wd * t) - (a * wd + s * b) * np.sin(wd * t))
    return x, v


def sdof(m=M, k=K, c=C, *, road_damping=0.0, force=False, road=False):
    """``m x'' + c x' + k x = k y + c_r y' + F``: spring k to the road (if *road*), c_r part of c."""
    return MechanicalSystem(
        [[m]], [[k]], None if c == 0 else [[c]], dof_names=["x"],
        road_inputs={"road": RoadInput({"x": k}, {"x": road_damping} if road_damping else None)} if road else None,
        force_inputs={"F": "x"} if force else None,
    )


def ramp_truth(m, k, c, a, tau):
    """Spring k and damper c both to the road, road ``y = a tau`` from rest.

    ``m x'' + c x' + k x = k y + c y'``: ``x_p = a tau`` solves it (``c a + k a tau``
    on both sides), so ``x = a tau + x_h`` with ``x_h`` free from ``x_h(0) = 0,
    x_h'(0) = -a``; the acceleration is ``x_h''  = -(k x_h + c x_h') / m``.
    """
    xh, vh = free_response(m, k, c, 0.0, -a, tau)
    return a * tau + xh, a + vh, -(k * xh + c * vh) / m


def model_of(system, kind):
    return system if kind == "system" else system.modal()


# ------------------------------------- 1. a time grid that does not start at 0
@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("kind", ["system", "modal"])
def test_time_grid_not_starting_at_zero(kind, method):
    # t = 2 + n dt: a time-invariant system driven by samples responds as the closed
    # form at t - 2.  The road damper c (all of the damping, to the road) puts a direct
    # road-rate term into x_accel, so the road rate of the samples (their central
    # difference, using dt) is checked too.
    a, dt = 0.05, 1e-3
    model = model_of(sdof(road=True, road_damping=C), kind)
    tau = np.arange(2001) * dt
    t = 2.0 + tau
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)  # dt = 1 ms << 1/(10 * 3.18 Hz)
        resp = ss.simulate(model, a * tau, t=t, method=method)
    x, v, acc = ramp_truth(M, K, C, a, tau)
    assert rel(resp.output("x"), x) <= TOL
    assert rel(resp.output("x_vel"), v) <= TOL
    assert rel(resp.output("x_accel"), acc) <= TOL
    assert resp.dt == pytest.approx(dt, rel=1e-9)  # the step of the grid, (t[-1] - t[0]) / (n - 1)
    np.testing.assert_array_equal(resp.time, t)


# ------------------------------------------ 2. states and final state, x0 != 0
@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("kind", ["system", "modal"])
def test_states_and_final_state_free_response(kind, method):
    x0, v0, dt = 0.01, -0.3, 5e-4
    system = sdof()
    model = model_of(system, kind)
    t = np.arange(4001) * dt
    resp = ss.simulate(model, None, t=t, x0=[x0], v0=[v0], method=method, return_states=True)
    x, v = free_response(M, K, C, x0, v0, t)
    if kind == "system":
        # physical states [x, w] with w = x' (no road-rate input)
        assert resp.state_labels == ["x_x", "w_x"]
        scale = 1.0
    else:
        # modal states [r1, w1] with x = S r, S^T M S = 1: S = +-1/sqrt(m) for one DOF
        assert resp.state_labels == ["r1", "w1"]
        s = float(model.mode_shapes[0, 0])
        assert abs(s) == pytest.approx(1 / np.sqrt(M), rel=1e-14)
        scale = 1.0 / s
    assert rel(resp.states[0], scale * x) <= TOL
    assert rel(resp.states[1], scale * v) <= TOL
    final = np.asarray(resp.final_state)
    assert final.shape == (2,)
    np.testing.assert_allclose(final, scale * np.array([x[-1], v[-1]]), rtol=0, atol=TOL * scale * abs(x0))


@pytest.mark.parametrize("method", METHODS)
def test_continue_from_final_state(method):
    # Two runs, the second from the first's final state [x, x'] on the rest of the grid
    # (starting at t = 1 s), give the closed form of one long run.
    x0, v0, dt = 0.01, -0.3, 5e-4
    t = np.arange(4001) * dt
    first = ss.simulate(sdof(), None, t=t[:2001], x0=[x0], v0=[v0], method=method)
    xf, wf = first.final_state
    second = ss.simulate(sdof(), None, t=t[2000:], x0=[xf], v0=[wf], method=method)
    x, v = free_response(M, K, C, x0, v0, t)
    assert rel(second.output("x"), x[2000:]) <= TOL
    assert rel(second.output("x_vel"), v[2000:]) <= TOL
    assert rel(np.asarray(second.final_state), np.array([x[-1], v[-1]])) <= TOL


# ----------------------------------- 3. stacks: per-design direct terms, states
DESIGNS = [(2.0, 800.0, 16.0), (2.0, 1800.0, 40.0), (3.0, 1200.0, 10.0)]


@pytest.mark.parametrize("outputs", [None, ["x_accel"]], ids=["all", "accel_only"])
@pytest.mark.parametrize("n_designs", [2, 3])
@pytest.mark.parametrize("kind", ["system", "modal"])
def test_stack_with_different_direct_terms(kind, n_designs, outputs):
    # x_accel = (k (y - x) + c (y' - x')) / m has direct terms k/m (road) and c/m
    # (road rate) that differ between the designs: each design against its own closed form
    a, dt = 0.05, 1e-3
    designs = DESIGNS[:n_designs]
    stack = ss.stack([model_of(sdof(m, k, c, road=True, road_damping=c), kind) for m, k, c in designs])
    t = np.arange(2001) * dt
    y = a * t
    resp = ss.simulate(stack, y, t=t, outputs=outputs)
    acc = resp.output("x_accel")
    assert acc.shape == (n_designs, t.size)
    for i, (m, k, c) in enumerate(designs):
        x, v, ai = ramp_truth(m, k, c, a, t)
        assert rel(acc[i], ai) <= TOL, i
        if outputs is None:
            assert rel(resp.output("x")[i], x) <= TOL, i
            assert rel(resp.output("x_vel")[i], v) <= TOL, i
        # the stacked road_elevation output is the road samples, for every design
        np.testing.assert_array_equal(resp.output("road_elevation")[i], y)


@pytest.mark.parametrize("method", METHODS)
def test_stack_states_final_state_and_no_states(method):
    x0, v0, dt = 0.01, -0.3, 5e-4
    designs = DESIGNS
    stack = ss.stack([sdof(m, k, c) for m, k, c in designs])
    t = np.arange(3001) * dt
    resp = ss.simulate(stack, None, t=t, x0=[x0], v0=[v0], method=method)
    bare = ss.simulate(stack, None, t=t, x0=[x0], v0=[v0], method=method, return_states=False)
    assert bare.states is None
    final = np.asarray(resp.final_state)
    assert final.shape == (len(designs), 2)
    for i, (m, k, c) in enumerate(designs):
        x, v = free_response(m, k, c, x0, v0, t)
        assert rel(resp.output("x")[i], x) <= TOL, i
        assert rel(bare.output("x")[i], x) <= TOL, i
        assert rel(final[i], np.array([x[-1], v[-1]])) <= TOL, i
        # python-control's multi-trace states: (n_states, n_designs, n_t)
        assert rel(resp.states[0, i], x) <= TOL, i
        assert rel(resp.states[1, i], v) <= TOL, i


@pytest.mark.parametrize("kind", ["system", "modal"])
def test_one_design_stack(kind):
    x0, v0, dt = 0.01, -0.3, 5e-4
    t = np.arange(2001) * dt
    resp = ss.simulate(ss.stack([model_of(sdof(), kind)]), None, t=t, x0=[x0], v0=[v0])
    x, v = free_response(M, K, C, x0, v0, t)
    assert rel(resp.output("x")[0], x) <= TOL
    assert resp.state_labels == (["x_x", "w_x"] if kind == "system" else ["r1", "w1"])


# ------------------------------------------------------------ 4. the inputs
@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("kind", ["system", "modal"])
def test_constant_scalar_force(kind, method):
    # forces={"F": 2.0}: a step from rest, x = f0/k + free(x0 = -f0/k, v0 = 0)
    f0, dt = 2.0, 5e-4
    t = np.arange(4001) * dt
    resp = ss.simulate(model_of(sdof(force=True), kind), None, t=t, forces={"F": f0}, method=method)
    xh, vh = free_response(M, K, C, -f0 / K, 0.0, t)
    assert rel(resp.output("x"), f0 / K + xh) <= TOL
    assert rel(resp.output("x_vel"), vh) <= TOL
    assert rel(resp.output("x_accel"), (f0 - K * (f0 / K + xh) - C * vh) / M) <= TOL


@pytest.mark.parametrize("method", METHODS)
def test_two_sample_grid_and_bad_grids(method):
    # the smallest grid, one step: the closed form at t = dt
    x0, v0, dt = 0.01, -0.3, 1e-3
    t = np.array([0.0, dt])
    resp = ss.simulate(sdof(), None, t=t, x0=[x0], v0=[v0], method=method)
    x, _ = free_response(M, K, C, x0, v0, t)
    assert rel(resp.output("x"), x) <= 1e-13
    with pytest.raises(InvalidParameterError, match="at least 2"):
        ss.simulate(sdof(), None, t=np.array([0.0]), x0=[x0], method=method)
    with pytest.raises(InvalidParameterError, match="strictly increasing"):
        ss.simulate(sdof(), None, t=np.r_[0.0, 0.1, 0.1, 0.2], method=method)


@pytest.mark.parametrize("unit", ["mm", "m", "inch"])
def test_road_samples_as_quantity(unit):
    # y = a t given in mm / m / inch (1 inch = 25.4 mm exactly): the closed form in metres
    a, dt = 0.05, 1e-3
    ureg = ss.unit_registry()
    t = np.arange(2001) * dt
    per_m = {"mm": 1000.0, "m": 1.0, "inch": 1000.0 / 25.4}[unit]
    y = ureg.Quantity(a * t * per_m, unit)
    resp = ss.simulate(sdof(road=True, road_damping=C), y, t=t)
    x, v, acc = ramp_truth(M, K, C, a, t)
    assert rel(resp.output("x"), x) <= TOL
    assert rel(resp.output("x_accel"), acc) <= TOL
    assert rel(resp.output("road_elevation"), a * t) <= 1e-15


@pytest.mark.parametrize("method", METHODS)
def test_road_mapping_that_omits_the_first_input(method):
    # Two road springs on one mass, k = k1 + k2; only road "b" moves (y_b = a t):
    # m x'' + c x' + k x = k2 a t, x = A (t - c/k) + free(A c/k, -A) with A = k2 a / k
    k1, k2, a, dt = 300.0, 500.0, 0.05, 1e-3
    k = k1 + k2
    system = MechanicalSystem([[M]], [[k]], [[C]], dof_names=["x"],
                              road_inputs={"a": RoadInput({"x": k1}), "b": RoadInput({"x": k2})})
    t = np.arange(2001) * dt
    resp = ss.simulate(system, {"b": a * t}, t=t, method=method)
    amp = k2 * a / k
    xh, vh = free_response(M, k, C, amp * C / k, -amp, t)
    assert rel(resp.output("x"), amp * (t - C / k) + xh) <= TOL
    assert rel(resp.output("x_vel"), amp + vh) <= TOL
    np.testing.assert_array_equal(resp.output("a_elevation"), np.zeros_like(t))
    np.testing.assert_array_equal(resp.output("b_elevation"), a * t)


def test_half_car_offset_of_exactly_one_metre():
    # wheelbase 1 m: the rear tire meets at time t the road the front met at s(t) - 1 m
    car = ss.HalfCar.mini_baja().replace(front_distance=0.5, rear_distance=0.5)
    system = car.system()
    assert system.road_offsets["road_rear"] == 1.0
    v, dt = 5.0, 1e-3
    t = np.arange(2001) * dt
    road = lambda s: 0.01 * np.sin(2 * np.pi * s / 2.5) * (s >= 0)  # noqa: E731
    resp = ss.simulate(system, road, speed=v, t=t)
    s = v * t
    np.testing.assert_allclose(resp.output("road_front_elevation"), road(s), rtol=0, atol=1e-15)
    on = s >= 1.0
    np.testing.assert_allclose(resp.output("road_rear_elevation")[on], road(s[on] - 1.0), rtol=0, atol=1e-15)


def test_speed_stored_in_si():
    dt = 1e-3
    t = np.arange(501) * dt
    ureg = ss.unit_registry()
    road = ss.roads.SineWave(0.01, 5.0)
    for speed, si in (("10 mph", 4.4704), (ureg.Quantity(36.0, "km/h"), 10.0), (7.5, 7.5)):
        resp = ss.simulate(sdof(road=True), road, speed=speed, t=t)
        assert isinstance(resp.speed, float), speed
        assert resp.speed == pytest.approx(si, rel=1e-15), speed  # 1 mph = 0.44704 m/s exactly
        np.testing.assert_allclose(resp.distance, si * t, rtol=1e-15, atol=0)
