"""Tests for the test gaps left by surviving mutants of the solvers (mutmut report, section 5).

Every check compares a VALUE with an independent one written out here: the
closed-form response of one degree of freedom ``m x'' + c x' + k x = f``
(Inman, Engineering Vibration, ch. 1 and 3), the road samples themselves, or
a unit conversion done by hand.  The solvers are exact for inputs linear
between samples (first-order hold), and every input used here (constants,
ramps, samples) is linear between samples, so what is left is round-off:
about ``eps`` per step, grown over ``n`` steps at most like ``n eps``
(<= 4000 steps: <= 1e-12 of the peak).  The tolerance ``TOL = 1e-10`` of the
peak leaves two orders of margin and is still far below every mutant's error
(a wrong step, a wrong direct term, a swapped state: O(1) of the peak).
"""

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import InvalidParameterError, MechanicalSystem, RoadInput, TimeStepWarning
from suspension_ss.solvers.recursive import stepper
from suspension_ss.solvers.signals import sample_rate
from suspension_ss.solvers.simulate import batched, fastest_pole_hz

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


def test_sample_rate_short_records():
    # the exact slope of a linear road held linear between its two samples: 1 m / 0.5 s
    np.testing.assert_array_equal(sample_rate(np.array([0.0, 1.0]), 0.5), [2.0, 2.0])
    # one sample has no slope
    np.testing.assert_array_equal(sample_rate(np.array([0.1]), 0.01), [0.0])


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


# ------------------------------------------------------ 5. the time-step check
@pytest.mark.parametrize("zeta", [0.0, 0.2])
def test_fastest_pole_of_one_dof(zeta):
    # |lambda| of s^2 + 2 zeta w s + w^2 is w for zeta < 1: f_max = sqrt(k/m) / (2 pi)
    c = 2 * zeta * np.sqrt(K * M)
    system = sdof(c=c)
    expect = np.sqrt(K / M) / (2 * np.pi)
    assert fastest_pole_hz(system.form) == pytest.approx(expect, rel=1e-12)
    assert fastest_pole_hz(system.modal().form) == pytest.approx(expect, rel=1e-12)


def test_fastest_pole_of_an_empty_form():
    # a form of no degrees of freedom has an empty (0x0) state matrix: no poles, 0 Hz
    from suspension_ss.core.form import SecondOrderForm

    z = np.zeros((1, 0, 0))
    form = SecondOrderForm(z, z, z, np.zeros((1, 0, 1)), np.zeros((1, 0, 1)), np.zeros((1, 0, 0)), modal=True)
    assert form.size == 0
    assert fastest_pole_hz(form) == 0.0


@pytest.mark.parametrize("method", METHODS)
def test_free_mass_has_no_step_limit(method):
    # k = 0: both poles at 0, no step rule.  A constant force on a free mass,
    # x = f0 t^2 / (2 m), exact at any step (dt = 1 s here)
    f0 = 3.0
    system = MechanicalSystem([[M]], [[0.0]], None, dof_names=["x"], force_inputs={"F": "x"})
    assert fastest_pole_hz(system.form) == 0.0
    t = np.arange(11) * 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        resp = ss.simulate(system, None, t=t, forces={"F": np.full(t.shape, f0)}, method=method)
    assert rel(resp.output("x"), f0 * t**2 / (2 * M)) <= 1e-12
    assert rel(resp.output("x_vel"), f0 * t / M) <= 1e-12


def test_step_check_on_a_system_slower_than_1_hz():
    # m = 1, k = pi^2: f_n = 0.5 Hz, undamped; the rule is dt <= 1/(10 * 0.5) = 0.2 s
    k = np.pi**2
    system = sdof(m=1.0, k=k, c=0.0, force=True)
    assert fastest_pole_hz(system.form) == pytest.approx(0.5, rel=1e-12)
    f0 = 1.0
    for dt, warns in ((0.19, False), (0.25, True)):
        t = np.arange(81) * dt
        with warnings.catch_warnings(record=True) as rec:
            warnings.simplefilter("always")
            resp = ss.simulate(system, None, t=t, forces={"F": np.full(t.shape, f0)})
        assert any(issubclass(w.category, TimeStepWarning) for w in rec) == warns, dt
        # samples are the input: exact at any step, x = (f0/k) (1 - cos(w t))
        assert rel(resp.output("x"), f0 / k * (1 - np.cos(np.pi * t))) <= 1e-12, dt
    # a force function at f_n dt >= 1/2 is aliased at the mode: refused
    with pytest.raises(InvalidParameterError, match="too coarse"):
        ss.simulate(system, None, t=np.arange(11) * 1.0, forces={"F": lambda tt: np.full_like(tt, f0)})


# ---------------------------------------------------- 6. the Stepper itself
@pytest.mark.parametrize("kind", ["system", "modal"])
def test_stepper_attributes(kind):
    two = MechanicalSystem([[2.0, 0.0], [0.0, 1.0]], [[900.0, -300.0], [-300.0, 700.0]], [[10.0, 0.0], [0.0, 2.0]],
                           dof_names=["a", "b"], force_inputs={"F": "a"})
    model = two if kind == "system" else two.modal()
    form, out, _ = batched(model)
    st = stepper(form, out, 0.01)
    assert st.dt == 0.01
    assert st.n_states == 4  # [x, w] of two degrees of freedom
    assert st.modal == (kind == "modal")


def test_dense_stepper_in_chunks_states():
    # The full-state (dense) recursion run in two chunks, the second with u_before:
    # the states of the second chunk are the closed-form step response [x, x'] there
    f0, dt = 2.0, 5e-4
    system = sdof(force=True)
    form, out, _ = batched(system)
    st = stepper(form, out, dt)
    assert not st.modal
    t = np.arange(4001) * dt
    u = np.full((1, t.size), f0)
    rr = np.zeros((0, t.size))
    n1 = 2000
    _, s1, fin1 = st.run(u[:, :n1], rr[:, :n1], np.zeros((1, 2)), return_states=True)
    y2, s2, fin2 = st.run(u[:, n1:], rr[:, n1:], fin1, return_states=True, u_before=u[:, n1 - 1])
    xh, vh = free_response(M, K, C, -f0 / K, 0.0, t)
    x, v = f0 / K + xh, vh
    assert s2 is not None and s2.shape == (1, 2, t.size - n1)
    assert rel(s1[0, 0], x[:n1]) <= TOL
    assert rel(s2[0, 0], x[n1:]) <= TOL
    assert rel(s2[0, 1], v[n1:]) <= TOL
    assert rel(fin2[0], np.array([x[-1], v[-1]])) <= TOL
    assert rel(y2[0, 0], x[n1:]) <= TOL  # output row 0 is x
