"""The rebuilt time-domain engine against independent truths.

Every check compares a VALUE with a closed form or with a second method that
shares no code with the one under test, with the source in a comment and a
stated tolerance:

* the three solvers (compiled FOH recursion, python-control ``forced_response``,
  closed-form FOH impulse convolution) against each other, and, for the stiff
  tire where python-control's unbalanced matrix exponential is itself the least
  accurate, against an extended-precision (80-bit) FOH reference built here;
* free, step and ramp responses of one degree of freedom in closed form;
* the harmonic steady state against ``transmissibility`` (python-control at
  ``j omega``) with the exact first-order-hold attenuation of a sampled sinusoid;
* road samples against the same road as a profile; stacks against the designs
  run alone and against python-control; streamed chunks against one run.

Tolerances are relative to each output's peak (``rel``).  The solvers are exact
for an input linear between samples, so what is left is round-off: about
``eps`` per step, grown over ``n`` steps at most like ``n eps`` (4000 steps:
~1e-12), and ``eps kappa`` for an output formed as a sum of terms ``kappa``
times larger than itself (the accelerations of a stiff tire).
"""

import warnings

import numpy as np
import pytest
import scipy.linalg

import suspension_ss as ss
from suspension_ss import InvalidParameterError, MechanicalSystem, ParameterTypeError, RoadInput, TimeStepWarning
from suspension_ss.roads import CosineBump, SineWave
from tests.references import MPH
from tests.tolerances import (
    SAME_ARITHMETIC,
    SOLVER_AGREEMENT,
    lsim_expm_error,
    memory_steps,
    mode_poles,
    solver_round_off,
    state_round_off,
)

# The paper's road lifts the Mini-Baja's tire off the ground (a LinearityWarning
# about the physics, not the numerics tested here).
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")

EPS = np.finfo(float).eps
MPH10 = 10 * MPH  # 10 mph in m/s
METHODS = ("recursive", "lsim", "convolution")


# ----------------------------------------------------------------- helpers
def rel(a, ref):
    """``max |a - ref| / max |ref|`` (the error relative to the truth's peak)."""
    a, ref = np.asarray(a), np.asarray(ref)
    scale = np.max(np.abs(ref))
    return float(np.max(np.abs(a - ref)) / (scale if scale > 0 else 1.0))


def engine_budget(model, dt, n_steps, kappa):
    """:func:`~tests.tolerances.solver_round_off` of a modal model: the fast mode's memory from its poles."""
    fast = memory_steps(mode_poles(model.natural_frequencies[-1], model.damping_ratios[-1]), dt, n_steps)
    return solver_round_off(n_steps, kappa, fast)


def lsim_budget(model, dt, n_steps, kappa):
    """:func:`~tests.tolerances.lsim_expm_error` of python-control on a modal model (memory: slowest pole)."""
    sys = model.state_space(road_rate_inputs=True)
    poles = np.concatenate([mode_poles(w, z) for w, z in zip(model.natural_frequencies, model.damping_ratios)])
    return lsim_expm_error(sys.A, sys.B, dt, memory_steps(poles, dt, n_steps), kappa)


def f_max_hz(model):
    """Fastest pole (Hz) from numpy's eigenvalues of the python-control realisation."""
    return float(np.max(np.abs(np.linalg.eigvals(model.state_space().A)))) / (2 * np.pi)


def grid(dt, duration):
    n = int(round(duration / dt))
    return np.arange(n + 1) * dt


def paper_inputs(model, t, road=None, speed=MPH10):
    """``[y; y']`` of a profile on *t*, from the profile itself (not the package's signals)."""
    road = ss.paper_road() if road is None else road
    s = speed * t
    return np.vstack([road.elevation(s), road.slope(s) * speed])


def free_response(m, k, c, x0, v0, t):
    """Closed-form free response of ``m x'' + c x' + k x = 0`` (Inman, Engineering Vibration, 1.3).

    Returns ``x(t), x'(t)`` for the under-damped, critically damped and
    over-damped cases.
    """
    w = np.sqrt(k / m)
    zeta = c / (2 * np.sqrt(k * m))
    s = zeta * w
    if zeta < 1:
        wd = w * np.sqrt(1 - zeta**2)
        a, b = x0, (v0 + s * x0) / wd
        e = np.exp(-s * t)
        x = e * (a * np.cos(wd * t) + b * np.sin(wd * t))
        v = e * ((b * wd - s * a) * np.cos(wd * t) - (a * wd + s * b) * np.sin(wd * t))
    elif zeta == 1:
        e = np.exp(-w * t)
        b = v0 + w * x0
        x = e * (x0 + b * t)
        v = e * (b - w * (x0 + b * t))
    else:
        q = w * np.sqrt(zeta**2 - 1)
        l1, l2 = -s + q, -s - q
        a = (v0 - l2 * x0) / (l1 - l2)
        b = (l1 * x0 - v0) / (l1 - l2)
        x = a * np.exp(l1 * t) + b * np.exp(l2 * t)
        v = a * l1 * np.exp(l1 * t) + b * l2 * np.exp(l2 * t)
    return x, v


# -------------------------------------------- extended-precision FOH reference
LD = np.longdouble


def _expm_ld(a):
    """``exp(a)`` in extended precision: Taylor series of ``a / 2^s`` (norm <= 1/16), squared ``s`` times."""
    a = np.asarray(a, LD)
    norm = float(np.max(np.sum(np.abs(a), axis=1)))
    s = max(0, int(np.ceil(np.log2(norm * 16)))) if norm > 0 else 0
    x = a / LD(2) ** s
    term = np.eye(a.shape[0], dtype=LD)
    out = term.copy()
    for j in range(1, 22):  # (1/16)^22 / 22! ~ 1e-48
        term = term @ x / LD(j)
        out = out + term
    for _ in range(s):
        out = out @ out
    return out


def foh_truth(model, u, dt):
    """Outputs of ``model.state_space(road_rate_inputs=True)`` for FOH inputs *u*, in 80-bit precision.

    Shares no code with the solvers: for each 2x2 block of the (block-diagonal)
    modal realisation, the exact FOH step ``s+ = Phi s + G0 u0 + G1 u1`` is read off
    ``exp([[hA, hI, 0], [0, 0, I], [0, 0, 0]])`` (Phi, and phi_1, phi_2 times unit
    inputs), taken in balanced coordinates ``[omega r, w]`` so that every entry
    is of one size, and multiplied by ``B`` afterwards.  Returns
    ``{name: (output, kappa)}`` with ``kappa = max_n (|C| |s| + |D| |u|) / max |o|``,
    the ratio of the terms an output is summed from to its peak (the output's
    round-off floor in double is ~``eps kappa`` whatever the solver).
    """
    if np.finfo(LD).eps > 1e-18:
        pytest.skip("no extended-precision long double on this platform")
    sys = model.state_space(road_rate_inputs=True)
    a_full, b_full, c, d = (np.asarray(x, float) for x in (sys.A, sys.B, sys.C, sys.D))
    n = a_full.shape[0]
    h = LD(dt)
    blocks = []
    for i in range(n // 2):
        sl = slice(2 * i, 2 * i + 2)
        off = np.delete(a_full[sl], [2 * i, 2 * i + 1], axis=1)
        assert not np.any(off), "the modal realisation must be block diagonal"
        a = a_full[sl, sl].astype(LD)
        om = np.sqrt(-a[1, 0]) if a[1, 0] < 0 else LD(1)
        tr, tr_inv = np.diag([om, LD(1)]), np.diag([1 / om, LD(1)])
        aug = np.zeros((6, 6), LD)
        aug[:2, :2] = tr @ a @ tr_inv * h
        aug[:2, 2:4] = np.eye(2, dtype=LD) * h
        aug[2:4, 4:6] = np.eye(2, dtype=LD)
        e = _expm_ld(aug)
        bb = tr @ b_full[sl].astype(LD)
        g1 = e[:2, 4:6] @ bb
        g0 = e[:2, 2:4] @ bb - g1
        blocks.append((tr_inv @ e[:2, :2] @ tr, tr_inv @ g0, tr_inv @ g1))
    phi = np.array([b[0] for b in blocks])
    g0 = np.array([b[1] for b in blocks])
    g1 = np.array([b[2] for b in blocks])
    uu = np.asarray(u, LD)
    s = np.zeros((n // 2, 2), LD)
    states = np.empty((n // 2, 2, uu.shape[1]), LD)
    states[..., 0] = s
    for k in range(1, uu.shape[1]):
        s = np.einsum("nij,nj->ni", phi, s) + g0 @ uu[:, k - 1] + g1 @ uu[:, k]
        states[..., k] = s
    x = states.reshape(n, -1)
    y = (c.astype(LD) @ x + d.astype(LD) @ uu).astype(float)
    terms = (np.abs(c).astype(LD) @ np.abs(x) + np.abs(d).astype(LD) @ np.abs(uu)).astype(float)
    out = {}
    for i, name in enumerate(sys.output_labels):
        peak = np.max(np.abs(y[i]))
        out[name] = (y[i], float(np.max(terms[i]) / peak) if peak > 0 else 1.0)
    return out


def test_extended_reference_matches_closed_form():
    # The reference itself, on a closed form: 1-DOF base excitation by a ramp,
    # m x'' + c x' + k x = k y, y = a t: x = a (t - c/k) + free(x0 = a c/k, v0 = -a).
    m, k, c, a = 2.0, 800.0, 16.0, 0.3
    sysm = MechanicalSystem([[m]], [[k]], [[c]], dof_names=["x"], road_inputs={"road": RoadInput({"x": k})})
    t = grid(1e-3, 1.0)
    u = np.vstack([a * t, np.full_like(t, a)])
    xh, vh = free_response(m, k, c, a * c / k, -a, t)
    truth = foh_truth(sysm.modal(), u, 1e-3)
    assert rel(truth["x"][0], a * (t - c / k) + xh) <= 1e-14
    assert rel(truth["x_vel"][0], a + vh) <= 1e-14


# ------------------------------------------------ 1. the three solvers agree
@pytest.mark.parametrize("dt_kind", ["1ms", "rule"])
def test_three_solvers_agree_on_the_paper_road(dt_kind):
    model = ss.QuarterCar.mini_baja().modal()
    # the dt rule at its limit: dt = 1/(10 f_max), f_max = 11.93 Hz (numpy's poles of the
    # python-control realisation), less 1e-12 for the rounding of the grid
    dt = 1e-3 if dt_kind == "1ms" else (1 - 1e-12) / (10 * f_max_hz(model))
    t = grid(dt, 4.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)  # within the rule: no warning
        res = {m: ss.simulate(model, ss.paper_road(), speed="10 mph", t=t, method=m) for m in METHODS}
    if dt_kind == "rule":  # and just past it, the warning
        with pytest.warns(TimeStepWarning, match="coarse"):
            ss.simulate(model, None, t=grid(dt * 1.001, 0.1))
    # all three are exact for the FOH input: round-off only.  Budget (tests/tolerances.py):
    # solver_round_off(4000, kappa <= 10) = 1.4e-11 for the engine plus lsim_expm_error = 1.2e-12
    # for python-control (||M||_1 ~ 1e2, memory 230 steps) -- the agreement asked for,
    # SOLVER_AGREEMENT = 1e-9, holds with a margin of 65 on any CPU/BLAS (measured <= 3e-14)
    for name in model.output_names:
        ref = res["lsim"].output(name)
        assert rel(res["recursive"].output(name), ref) <= SOLVER_AGREEMENT, name
        assert rel(res["convolution"].output(name), ref) <= SOLVER_AGREEMENT, name
    np.testing.assert_allclose(res["recursive"].states, res["lsim"].states, rtol=0,
                               atol=SOLVER_AGREEMENT * np.max(np.abs(res["lsim"].states)))


STIFF = ss.QuarterCar.mini_baja().replace(tire_stiffness=1e9)  # wheel hop at 2405 Hz


@pytest.mark.parametrize("zeta", [(0.5, 0.15), 5.0], ids=["zeta_car", "zeta_5"])
@pytest.mark.parametrize("dt", [1e-4, 1e-3])
def test_stiff_tire_against_extended_precision(zeta, dt):
    model = STIFF.modal(zeta)
    t = grid(dt, 1.0)
    # dt >> 1/(10 * 2405 Hz), intended: every solver is exact for the FOH input at any step.  The road
    # is passed as its samples (a profile this coarse would be refused as aliased at the wheel hop) and
    # the truth's road rate is the samples' own central difference (one-sided at the ends)
    y = paper_inputs(model, t)[0]
    with pytest.warns(TimeStepWarning, match="coarse"):
        res = {m: ss.simulate(model, y, t=t, method=m) for m in METHODS}
    truth = foh_truth(model, np.vstack([y, np.gradient(y, dt)]), dt)
    for name in model.output_names:
        ref, kappa = truth[name]
        # recursive and convolution (independent code) against the 80-bit FOH
        # reference, within solver_round_off (tests/tolerances.py): 16 n eps for the
        # states of the slow modes, plus 16 eps kappa times the fast mode's memory
        # (>= 1 step) for an output summed from terms kappa times its peak (wheel_accel
        # of the stiff tire: kappa ~ 2e6, k_t x / m_u against the road's acceleration).
        # (Measured on an AMD EPYC: 4x to 1e4x below the budget; the tightest, 4x, is
        # wheel_accel at zeta=5, dt=1e-3.)
        tol = engine_budget(model, dt, t.size, kappa)
        assert rel(res["recursive"].output(name), ref) <= tol, name
        assert rel(res["convolution"].output(name), ref) <= tol, name
        # python-control (lsim) against the same truth, within its own budget: it steps with
        # the matrix exponential of the unbalanced [[A h, B h], ...] (B h ~ 5e4 against
        # entries ~1), whose error eps ||M||_1 in the small entries of Phi is made at
        # every step and carried over the filter's memory (lsim_expm_error).  lsim, the
        # less accurate side, is not the reference of the engine here: its error reaches
        # 1.2e-9 of wheel_vel's peak at zeta=5, dt=1e-3 (on one machine, 7.5e-10 on
        # another) and 3e-5 of wheel_accel's, where the engine is 6e-13 and 3.8e-9 from
        # the truth.  (Old check: engine against lsim within 1e-9, failed on 2 machines.)
        assert rel(res["lsim"].output(name), ref) <= lsim_budget(model, dt, t.size, kappa), name


@pytest.mark.parametrize("zeta", [5.0])
@pytest.mark.parametrize("dt", [1e-4, 1e-3])
def test_heavy_modal_damping_paper_car(zeta, dt):
    # zeta = 5 on the paper's own car: both modes over-damped (poles -0.10 w and -9.9 w)
    model = ss.QuarterCar.mini_baja().modal(zeta)
    t = grid(dt, 2.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", TimeStepWarning)  # dt = 1e-3 > 1/(10 * 118 Hz): intended
        res = {m: ss.simulate(model, ss.paper_road(), speed="10 mph", t=t, method=m) for m in METHODS}
    truth = foh_truth(model, paper_inputs(model, t), dt)
    for name in model.output_names:
        ref, kappa = truth[name]
        # every solver against the 80-bit reference, within its budget as in the stiff
        # test above (measured <= 4e-13)
        for m in ("recursive", "convolution"):
            assert rel(res[m].output(name), ref) <= engine_budget(model, dt, t.size, kappa), (m, name)
        assert rel(res["lsim"].output(name), ref) <= lsim_budget(model, dt, t.size, kappa), name
        # and the agreement asked for: the two budgets' sum (<= 1e-10 here) is below it
        assert rel(res["recursive"].output(name), res["lsim"].output(name)) <= SOLVER_AGREEMENT, name


@pytest.mark.parametrize("dt_kind", ["1ms", "rule"])
def test_full_state_dense_recursion_matches_lsim(dt_kind):
    system = ss.QuarterCar.mini_baja().system()
    assert not system.is_proportionally_damped  # the dense [x, w] path, not 2x2 blocks
    dt = 1e-3 if dt_kind == "1ms" else (1 - 1e-12) / (10 * f_max_hz(system))  # f_max = 11.92 Hz
    t = grid(dt, 4.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)  # within the rule
        rec = ss.simulate(system, ss.paper_road(), speed="10 mph", t=t)
        ref = ss.simulate(system, ss.paper_road(), speed="10 mph", t=t, method="lsim")
    # both exact FOH of the same realisation: the budget of the paper-road test above
    # (4000 steps, ||M||_1 ~ 1e2) is below SOLVER_AGREEMENT by 65 (measured <= 5e-14)
    for name in system.output_names:
        assert rel(rec.output(name), ref.output(name)) <= SOLVER_AGREEMENT, name
    assert rel(rec.states, ref.states) <= SOLVER_AGREEMENT
    assert rec.state_labels == ref.state_labels == ["x_body", "x_wheel", "w_body", "w_wheel"]
    with pytest.raises(InvalidParameterError, match="not proportionally damped"):
        ss.simulate(system, ss.paper_road(), speed="10 mph", t=t, method="convolution")


def test_dense_path_equals_modal_blocks_for_equivalent_damping():
    # A modal model and its full-state twin with the equivalent damping
    # M S diag(2 zeta w) S^T M have the same response: one goes through 2x2 blocks
    # (core/foh), the other through the dense [x, w] recursion (core/dense).
    modal = ss.QuarterCar.mini_baja().modal()
    twin = modal.full_state_system()
    t = grid(1e-3, 3.0)
    a = ss.simulate(modal, ss.paper_road(), speed="10 mph", t=t)
    b = ss.simulate(twin, ss.paper_road(), speed="10 mph", t=t)
    # same dynamics up to the rounding of the equivalent C (eps * |C|); measured 3e-14
    for name in modal.output_names:
        assert rel(b.output(name), a.output(name)) <= 1e-10, name


# --------------------------------------------------------- 2. closed forms
def sdof(m, k, c, *, road=False, force=False):
    return MechanicalSystem(
        [[m]], [[k]], None if c == 0 else [[c]], dof_names=["x"],
        road_inputs={"road": RoadInput({"x": k})} if road else None,
        force_inputs={"F": "x"} if force else None,
    )


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("kind", ["system", "modal"])
@pytest.mark.parametrize("zeta", [0.0, 0.2, 1.0, 2.5])
def test_free_vibration_closed_form(zeta, kind, method):
    m, k, x0, v0 = 2.0, 800.0, 0.01, -0.3
    c = 2 * zeta * np.sqrt(k * m)
    sysm = sdof(m, k, c)
    model = sysm if kind == "system" else sysm.modal()
    t = grid(5e-4, 2.0)
    resp = ss.simulate(model, None, t=t, x0=[x0], v0=[v0], method=method)
    x, v = free_response(m, k, c, x0, v0, t)
    # exact discrete propagation: round-off only, solver_round_off(4001 steps) = 1.4e-11 (and
    # lsim's expm error 4 eps ||M||_1 n = 4e-12 for ||M||_1 ~ 1); measured <= 6e-14 (undamped,
    # 6.4 periods).  (Was 1e-12, below the 16 n eps budget.)
    tol = solver_round_off(t.size)
    assert rel(resp.output("x"), x) <= tol
    assert rel(resp.output("x_vel"), v) <= tol
    # the acceleration output is -(k x + c x')/m
    assert rel(resp.output("x_accel"), -(k * x + c * v) / m) <= tol


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("kind", ["system", "modal"])
def test_force_step_closed_form(kind, method):
    m, k, c, f0 = 2.0, 800.0, 16.0, 5.0
    sysm = sdof(m, k, c, force=True)
    model = sysm if kind == "system" else sysm.modal()
    t = grid(5e-4, 3.0)
    resp = ss.simulate(model, None, t=t, forces={"F": lambda tt: np.full_like(tt, f0)}, method=method)
    # step from rest: x = f0/k + (free response from x0 = -f0/k, v0 = 0); a constant
    # force is linear between samples, so the FOH solution is exact
    xh, vh = free_response(m, k, c, -f0 / k, 0.0, t)
    tol = solver_round_off(t.size)  # as in the free vibration above (was 1e-12)
    assert rel(resp.output("x"), f0 / k + xh) <= tol
    assert rel(resp.output("x_vel"), vh) <= tol
    # forces given as samples equal the callable
    again = ss.simulate(model, None, t=t, forces={"F": np.full(t.shape, f0)}, method=method)
    assert rel(again.output("x"), resp.output("x")) <= 1e-15


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("kind", ["system", "modal"])
def test_ramp_road_samples_closed_form(kind, method):
    # m x'' + c x' + k x = k y (spring to the road, damper to ground); y = a (t - t1)+
    # with the kink on a grid point: piecewise linear, so FOH is exact
    m, k, c, a, t1 = 2.0, 800.0, 16.0, 0.05, 0.25
    sysm = sdof(m, k, c, road=True)
    model = sysm if kind == "system" else sysm.modal()
    t = grid(1e-3, 2.0)
    tau = np.maximum(t - t1, 0.0)
    y = a * tau
    resp = ss.simulate(model, y, t=t, method=method)
    # tau > 0: x = a (tau - c/k) + free(x0 = a c/k, v0 = -a); at rest before t1
    xh, vh = free_response(m, k, c, a * c / k, -a, tau)
    on = t >= t1
    x = np.where(on, a * (tau - c / k) + xh, 0.0)
    v = np.where(on, a + vh, 0.0)
    tol = solver_round_off(t.size)  # as in the free vibration above (was 1e-12)
    assert rel(resp.output("x"), x) <= tol
    assert rel(resp.output("x_vel"), v) <= tol
    assert rel(resp.output("x_accel"), (k * (y - x) - c * v) / m) <= tol
    np.testing.assert_array_equal(resp.output("road_elevation"), y)


@pytest.mark.parametrize("f_hz", [1.0, 3.0, 11.0])
def test_harmonic_steady_state_matches_transmissibility(f_hz):
    model = ss.QuarterCar.mini_baja().modal()
    amp, v, dt = 0.01, 5.0, 1e-3
    road = SineWave(amp, v / f_hz)  # y = amp sin(w t)
    t = grid(dt, 10.0)
    resp = ss.simulate(model, road, speed=v, t=t)
    late = t > 8.0  # body mode decays as exp(-zeta w t) = exp(-4.35 t): 8e-16 by 8 s
    w = 2 * np.pi * f_hz
    # FOH holds the samples of e^{jwt} linear between samples: the triangle-kernel
    # interpolant is sum_k sinc^2(w_k dt/2) e^{j w_k t}, w_k = w + 2 pi k/dt, so a
    # strictly proper output at the samples is amp Im[sum_k H(w_k) sinc^2(w_k dt/2) e^{jwt}]
    # with H from ss.transmissibility (python-control at j w).  The terms fall like
    # |k|^-3 and the pairs +-k nearly cancel: |k| <= 200 gives the sum to < 1e-14 of
    # H(w) (unchanged with |k| <= 2000)
    k = np.arange(-200, 201)
    wk = w + 2 * np.pi * k / dt
    for name in ("body", "wheel", "stroke"):  # no direct road term
        h0 = ss.transmissibility(model, f_hz, output=name)
        hk = ss.transmissibility(model, np.abs(wk) / (2 * np.pi), output=name)
        hk = np.where(wk < 0, np.conj(hk), hk)
        sampled = np.sum(hk * np.sinc(wk * dt / (2 * np.pi)) ** 2)
        exact = amp * np.imag(sampled * np.exp(1j * w * t))
        peak = amp * abs(h0)
        # round-off over 1e4 steps: state_round_off = 3.6e-11 (was 1e-11); measured <= 2.4e-13
        # (body, 11 Hz)
        assert np.max(np.abs(resp.output(name)[late] - exact[late])) <= state_round_off(t.size) * peak, name
        # and the plain transmissibility to the FOH attenuation 1 - sinc^2 ~ (w dt)^2 / 12
        plain = amp * np.imag(h0 * np.exp(1j * w * t))
        assert (np.max(np.abs(resp.output(name)[late] - plain[late]))
                <= 1.01 * (w * dt) ** 2 / 12 * peak + state_round_off(t.size) * peak)


# ---------------------------------------------------------- 3. road samples
def test_road_samples_equal_the_profile():
    car = ss.QuarterCar.mini_baja()
    model = car.modal()
    road = ss.paper_road()
    ct, mu = car.tire_damping, car.unsprung_mass
    assert set(model.rate_dependent_outputs) == {"tire_force", "wheel_accel"}
    interior, ends = [], []
    for dt in (1e-3, 5e-4, 2.5e-4):
        t = grid(dt, 3.0)  # inside the 4 s window: the profile is smooth there
        y = road.elevation(MPH10 * t)
        exact_rate = road.slope(MPH10 * t) * MPH10
        prof = ss.simulate(model, road, speed="10 mph", t=t)
        samp = ss.simulate(model, y, t=t)
        # the states see only y: identical inputs, identical states (measured 0; SAME_ARITHMETIC)
        assert rel(samp.states, prof.states) <= SAME_ARITHMETIC
        for name in model.output_names:
            if name not in model.rate_dependent_outputs:
                assert rel(samp.output(name), prof.output(name)) <= SAME_ARITHMETIC, name
        # the rate outputs differ by their road-rate coefficient times (rate of the
        # samples - exact rate); the samples' rate is the central difference
        # (y[n+1] - y[n-1]) / 2dt inside and one-sided at the two ends
        cd = np.empty_like(y)
        cd[1:-1] = (y[2:] - y[:-2]) / (2 * dt)
        cd[0], cd[-1] = (y[1] - y[0]) / dt, (y[-1] - y[-2]) / dt
        d_force = samp.output("tire_force") - prof.output("tire_force")
        np.testing.assert_allclose(d_force, ct * (cd - exact_rate), rtol=0,
                                   atol=1e-12 * np.max(np.abs(prof.output("tire_force"))))
        d_accel = samp.output("wheel_accel") - prof.output("wheel_accel")
        np.testing.assert_allclose(d_accel, ct / mu * (cd - exact_rate), rtol=0,
                                   atol=1e-12 * np.max(np.abs(prof.output("wheel_accel"))))
        interior.append(np.max(np.abs(d_force[1:-1])))
        ends.append(abs(d_force[-1]))
    # central difference: error y''' dt^2 / 6, so halving dt quarters it (measured 3.99987, 3.99997);
    # the one-sided end: y'' dt / 2, halving dt halves it (measured 2.17, 2.09)
    for a, b in zip(interior, interior[1:]):
        assert 3.9 <= a / b <= 4.1
    for a, b in zip(ends, ends[1:]):
        assert 1.9 <= a / b <= 2.3


HALF = ss.HalfCar(body_mass=200, pitch_inertia=150, front_distance=1.2, rear_distance=1.0,
                  front_stiffness=10e3, rear_stiffness=12e3, front_damping=500, rear_damping=600,
                  front_unsprung_mass=20, rear_unsprung_mass=25, front_tire_stiffness=1e5,
                  rear_tire_stiffness=1.1e5, front_tire_damping=50, rear_tire_damping=60)


@pytest.mark.parametrize("kind", ["modal", "system"])
def test_half_car_mapping_of_samples(kind):
    model = HALF.modal(0.3) if kind == "modal" else HALF.system()
    road = CosineBump(0.05, 1.0, start=1.0)
    v, t = 8.0, grid(1e-3, 1.5)
    rear = road.shifted(HALF.wheelbase)
    prof = ss.simulate(model, {"road_front": road, "road_rear": rear}, speed=v, t=t)
    samp = ss.simulate(model, {"road_front": road.elevation(v * t), "road_rear": rear.elevation(v * t)}, t=t)
    rate = set(model.rate_dependent_outputs)
    assert rate == {"tire_force_front", "tire_force_rear", "wheel_front_accel", "wheel_rear_accel"}
    assert rel(samp.states, prof.states) <= SAME_ARITHMETIC
    for name in model.output_names:
        if name not in rate:
            assert rel(samp.output(name), prof.output(name)) <= SAME_ARITHMETIC, name
    np.testing.assert_array_equal(samp.output("road_rear_elevation"), rear.elevation(v * t))
    # one input given, the other flat: equal to the profile mapping with the same gap
    only = ss.simulate(model, {"road_front": road.elevation(v * t)}, t=t)
    only_p = ss.simulate(model, {"road_front": road}, speed=v, t=t)
    assert rel(only.output("heave"), only_p.output("heave")) <= SAME_ARITHMETIC
    assert np.all(only.output("road_rear_elevation") == 0)


def test_bad_road_samples():
    model = ss.QuarterCar.mini_baja().modal()
    t = np.linspace(0, 1, 1001)
    with pytest.raises(InvalidParameterError, match=r"shape \(1000,\).*shape \(1001,\)"):
        ss.simulate(model, np.zeros(1000), t=t)
    y = np.zeros(1001)
    y[5] = np.nan
    with pytest.raises(InvalidParameterError, match="nan"):
        ss.simulate(model, y, t=t)
    with pytest.raises(InvalidParameterError, match=r"shape \(2, 1001\)"):
        ss.simulate(model, np.zeros((2, 1001)), t=t)
    with pytest.raises(InvalidParameterError, match=r"shape \(1, 1001\)"):
        ss.simulate(model, np.zeros((1, 1001)), t=t)
    uneven = t.copy()
    uneven[500] += 1e-4
    with pytest.raises(InvalidParameterError, match="not uniformly spaced"):
        ss.simulate(model, np.zeros(1001), t=uneven)
    with pytest.raises(ParameterTypeError, match="road=0.1"):
        ss.simulate(model, 0.1, t=t)
    with pytest.raises(ParameterTypeError, match="real"):
        ss.simulate(model, [1 + 1j] * 1001, t=t)
    with pytest.raises(InvalidParameterError, match="speed=None"):
        ss.simulate(model, ss.paper_road(), t=t)  # a profile needs a speed; samples do not
    half = HALF.modal(0.3)
    with pytest.raises(InvalidParameterError, match="road_front.*road_rear"):
        ss.simulate(half, np.zeros(1001), t=t)  # two inputs: a mapping is needed
    with pytest.raises(InvalidParameterError, match=r"road\['road_rear'\] has shape \(7,\)"):
        ss.simulate(half, {"road_front": np.zeros(1001), "road_rear": np.zeros(7)}, t=t)
    with pytest.raises(InvalidParameterError, match="road_middle"):
        ss.simulate(half, {"road_middle": np.zeros(1001)}, t=t)


# ------------------------------------------------------- 4. output selection
@pytest.mark.parametrize("method", METHODS)
def test_selected_outputs_equal_the_full_run(method):
    model = ss.QuarterCar.mini_baja().modal()
    t = grid(1e-3, 3.0)
    full = ss.simulate(model, ss.paper_road(), speed="10 mph", t=t, method=method)
    part = ss.simulate(model, ss.paper_road(), speed="10 mph", t=t, method=method,
                       outputs=["body", "stroke"], return_states=False)
    assert part.output_labels == ["body", "stroke", "road_elevation"]
    assert part.outputs.shape == (3, t.size)
    assert part.x is None  # no states kept (see test_states_property_without_states)
    # each output is formed from the same states: equal to round-off (measured 0)
    for name in ("body", "stroke", "road_elevation"):
        assert rel(part.output(name), full.output(name)) <= 1e-15, name
    one = ss.simulate(model, ss.paper_road(), speed="10 mph", t=t, method=method, outputs="tire_force")
    assert one.output_labels == ["tire_force", "road_elevation"]
    assert rel(one.output("tire_force"), full.output("tire_force")) <= 1e-15


def test_unknown_output_names_it():
    model = ss.QuarterCar.mini_baja().modal()
    t = grid(1e-3, 0.1)
    with pytest.raises(InvalidParameterError, match="'bounce'.*not an output"):
        ss.simulate(model, np.zeros(t.size), t=t, outputs=["body", "bounce"])
    with pytest.raises(InvalidParameterError, match="asks for nothing"):
        ss.simulate(model, np.zeros(t.size), t=t, outputs=[])
    with pytest.raises(ParameterTypeError, match="outputs="):
        ss.simulate(model, np.zeros(t.size), t=t, outputs=3)
    with pytest.raises(InvalidParameterError, match="'bounce'"):
        list(ss.stream(model, [np.zeros(10)], dt=1e-3, outputs=["bounce"]))


# ---------------------------------------------------------------- 5. stacks
CARS = [ss.QuarterCar.mini_baja().replace(tire_damping=c, sprung_mass=ms)
        for c, ms in ((0.0, 70.0), (110.0, 78.8), (400.0, 90.0))]


def _check_stack_designs(models, stack, t, **kw):
    """Each design of simulate(stack) against the model alone (batching) and lsim alone (independent)."""
    res = ss.simulate(stack, ss.paper_road(), speed="10 mph", t=t, **kw)
    worst = 0.0
    for i, model in enumerate(models):
        alone = ss.simulate(model, ss.paper_road(), speed="10 mph", t=t, **kw)
        ref = ss.simulate(model, ss.paper_road(), speed="10 mph", t=t, method="lsim", **kw)
        for name in model.output_names:
            assert res.output(name).shape == (len(models), t.size)
            # the same arithmetic with a design axis of D or 1 (measured 0)
            assert rel(res.output(name)[i], alone.output(name)) <= SAME_ARITHMETIC, (i, name)
            # python-control, one design at a time: the paper-road budget, below
            # SOLVER_AGREEMENT (measured <= 5e-14)
            err = rel(res.output(name)[i], ref.output(name))
            assert err <= SOLVER_AGREEMENT, (i, name)
            worst = max(worst, err)
        assert rel(res.states[:, i], alone.states) <= SAME_ARITHMETIC
    return worst


def test_modal_stack_equals_each_design():
    models = [c.modal((0.3 + 0.1 * i, 0.1)) for i, c in enumerate(CARS)]
    _check_stack_designs(models, ss.stack(models), grid(1e-3, 2.0), x0=[0.01, 0.0], v0=[0.0, 0.2])


def test_full_state_stack_equals_each_design():
    systems = [c.system() for c in CARS]
    assert not any(s.is_proportionally_damped for s in systems)  # dense path, batched
    _check_stack_designs(systems, ss.stack(systems), grid(1e-3, 2.0))


@pytest.mark.parametrize("zeta", [0.3, (0.5, 0.15), "rows", None])
def test_batched_modal_analysis_of_a_stack(zeta):
    systems = [c.system() for c in CARS]
    rows = [[0.2, 0.1], [0.3, 0.2], [0.4, 0.3]]
    batched = ss.stack(systems).modal(rows if zeta == "rows" else zeta)
    assert isinstance(batched, ss.ModelStack) and batched.is_modal
    for i, (system, model) in enumerate(zip(systems, batched)):
        alone = system.modal(rows[i] if zeta == "rows" else zeta)
        # the per-system analysis (one design at a time): SAME_ARITHMETIC (measured 0)
        np.testing.assert_allclose(model.natural_frequencies, alone.natural_frequencies, rtol=SAME_ARITHMETIC, atol=0)
        np.testing.assert_allclose(model.mode_shapes, alone.mode_shapes, rtol=0,
                                   atol=SAME_ARITHMETIC * np.max(np.abs(alone.mode_shapes)))
        np.testing.assert_allclose(model.modal_damping, alone.modal_damping, rtol=SAME_ARITHMETIC, atol=0)
        # independent truth: scipy's generalised eigensolver K v = w^2 M v, whose
        # vectors are mass-normalised (v^T M v = I), signed as the package's
        # convention (largest entry of each column positive); backward stable,
        # so 1e-12 relative for w ratios ~9 here
        lam, vec = scipy.linalg.eigh(system.stiffness, system.mass)
        vec = vec * np.sign(vec[np.argmax(np.abs(vec), axis=0), np.arange(vec.shape[1])])
        np.testing.assert_allclose(model.natural_frequencies, np.sqrt(lam), rtol=1e-12, atol=0)
        np.testing.assert_allclose(model.mode_shapes, vec, rtol=0, atol=1e-12 * np.max(np.abs(vec)))
        np.testing.assert_allclose(vec.T @ system.mass @ model.mode_shapes, np.eye(2), atol=1e-12)
        if zeta is not None:
            want = np.broadcast_to(rows[i] if zeta == "rows" else zeta, (2,))
            np.testing.assert_allclose(model.damping_ratios, want, rtol=1e-14)
        else:  # projection of the physical dampers: diag(S^T C S)
            np.testing.assert_allclose(model.modal_damping, np.diag(vec.T @ system.damping @ vec), rtol=1e-12)
    _check_stack_designs([system.modal(rows[i] if zeta == "rows" else zeta) for i, system in enumerate(systems)],
                         batched, grid(1e-3, 1.0))


def test_batched_modal_analysis_of_half_cars():
    systems = [HALF.replace(pitch_inertia=j).system() for j in (120.0, 150.0, 180.0)]
    batched = ss.stack(systems).modal(0.25)
    for system, model in zip(systems, batched):
        lam, vec = scipy.linalg.eigh(system.stiffness, system.mass)
        vec = vec * np.sign(vec[np.argmax(np.abs(vec), axis=0), np.arange(vec.shape[1])])
        np.testing.assert_allclose(model.natural_frequencies, np.sqrt(lam), rtol=1e-12)
        # 4 x 4, frequency ratio ~14: 1e-11 of the largest shape entry
        np.testing.assert_allclose(model.mode_shapes, vec, rtol=0, atol=1e-11 * np.max(np.abs(vec)))
        alone = system.modal(0.25)
        np.testing.assert_allclose(model.mode_shapes, alone.mode_shapes, rtol=0, atol=1e-12)


@pytest.mark.parametrize("kind", ["modal", "system", "batched"])
def test_stack_frequency_response_equals_python_control(kind):
    systems = [c.system() for c in CARS]
    models = {"modal": [c.modal((0.3, 0.1)) for c in CARS], "system": systems,
              "batched": list(ss.stack(systems).modal(0.2))}[kind]
    stack = ss.stack(models)
    omega = np.linspace(0.0, 200.0, 401)
    h = ss.frequency_response(stack, omega)  # numpy modal sum / batched solve
    assert h.shape == (3, 10, 1, omega.size)
    for i, model in enumerate(models):
        frd = ss.frequency_response(model, omega)  # python-control, one model
        assert list(frd.output_labels) == list(model.output_names)
        ref = np.asarray(frd.frdata)
        scale = np.max(np.abs(ref), axis=-1, keepdims=True)
        # two evaluations of the same rational function: round-off (measured 2e-15)
        assert np.max(np.abs(h[i] - ref) / scale) <= 1e-10
    f = np.linspace(0.1, 30.0, 300)
    for name in ("body", "stroke", "tire_force", "wheel_accel"):  # with and without road-rate terms
        tr = ss.transmissibility(stack, f, output=name)
        assert tr.shape == (3, f.size)
        for i, model in enumerate(models):
            assert rel(tr[i], ss.transmissibility(model, f, output=name)) <= 1e-10, name
    assert ss.transmissibility(stack, 2.0).shape == (3,)


def test_stack_errors_name_the_mismatch():
    car = ss.QuarterCar.mini_baja()
    with pytest.raises(InvalidParameterError, match="empty"):
        ss.stack([])
    with pytest.raises(ParameterTypeError, match=r"models\[1\]=int"):
        ss.stack([car.modal(), 3])
    with pytest.raises(ParameterTypeError, match=r"models\[0\]=QuarterCar.*car.modal\(\)"):
        ss.stack([car])
    with pytest.raises(ParameterTypeError, match="mixes.*MechanicalSystem.*ModalModel"):
        ss.stack([car.modal(), car.system()])
    with pytest.raises(ParameterTypeError, match="sequence of models"):
        ss.stack(car.modal())
    with pytest.raises(InvalidParameterError, match=r"models\[1\] has degrees of freedom.*heave"):
        ss.stack([car.modal(), HALF.modal(0.3)])

    def one(dof="x", road="road", force=None):
        return MechanicalSystem([[1.0]], [[100.0]], dof_names=[dof], road_inputs={road: RoadInput({dof: 100.0})},
                                force_inputs=force)

    with pytest.raises(InvalidParameterError, match=r"models\[1\] has road inputs \['ground'\].*\['road'\]"):
        ss.stack([one(), one(road="ground")])
    with pytest.raises(InvalidParameterError, match=r"models\[2\] has force inputs \['F'\]"):
        ss.stack([one(), one(), one(force={"F": "x"})])
    with pytest.raises(InvalidParameterError, match="already modal"):
        ss.stack([one().modal()]).modal(0.1)
    with pytest.raises(InvalidParameterError, match="3 rows for 2 designs"):
        ss.stack([one(), one()]).modal([[0.1], [0.2], [0.3]])
    # fixed: zeta was silently dropped when rayleigh was given too
    with pytest.raises(InvalidParameterError, match="both given"):
        ss.stack([one(), one()]).modal(0.3, rayleigh=(0.1, 0.001))
    # fixed: a stack inside a stack was told to "pass car.modal()"
    with pytest.raises(ParameterTypeError, match=r"models\[0\]=ModelStack.*stack of stacks"):
        ss.stack([ss.stack([one()])])


def test_stack_rayleigh_damping():
    systems = [c.system() for c in CARS]
    alpha, beta = 0.4, 2e-3
    for system, model in zip(systems, ss.stack(systems).modal(rayleigh=(alpha, beta))):
        w = np.sqrt(scipy.linalg.eigh(system.stiffness, system.mass, eigvals_only=True))
        # C = alpha M + beta K: 2 zeta_i w_i = alpha + beta w_i^2
        np.testing.assert_allclose(model.modal_damping, alpha + beta * w**2, rtol=1e-12)


# ------------------------------------------------------------- 6. streaming
def _joined(parts):
    names = parts[0].names
    values = np.concatenate([p.values for p in parts], axis=-1)
    time = np.concatenate([p.time for p in parts])
    return names, values, time


def _check_stream(model, chunks, ref, t, outputs=None, **kw):
    """Concatenated chunks against one recursive simulate on the samples; returns the worst error."""
    parts = list(ss.stream(model, chunks, dt=t[1] - t[0], outputs=outputs, **kw))
    names, values, time = _joined(parts)
    assert names == tuple(outputs or model.system.output_names)
    # starts are contiguous and the times are the grid
    assert [p.start for p in parts] == list(np.cumsum([0] + [len(p) for p in parts[:-1]]))
    np.testing.assert_allclose(time, t, rtol=0, atol=1e-12)
    worst = 0.0
    for i, name in enumerate(names):
        assert values[..., i, :].shape == ref.output(name).shape
        err = rel(values[..., i, :], ref.output(name))
        # the same recursion, the rate term added per chunk: round-off (measured 3e-16)
        assert err <= 1e-12, name
        worst = max(worst, err)
        np.testing.assert_array_equal(parts[-1][name], values[..., i, -len(parts[-1]):])
    return worst


@pytest.mark.parametrize("sizes", ["1", "7", "1e5", "ragged"])
def test_stream_chunks_equal_one_run(sizes):
    model = ss.QuarterCar.mini_baja().modal()
    dt = 1e-3
    # many tiny chunks cost a solver call each: a shorter record, over the first bump's crest
    t = grid(dt, {"1": 0.1, "7": 0.35}.get(sizes, 3.0))
    y = ss.paper_road().elevation(MPH10 * (t + 0.25))
    ref = ss.simulate(model, y, t=t)
    if sizes == "ragged":
        rng = np.random.default_rng(7)
        cuts = np.sort(rng.choice(np.arange(1, t.size), 40, replace=False))
        cuts = np.unique(np.concatenate([[1, 2, 3, 5], cuts, [t.size - 2, t.size - 1]]))  # chunks of 1 at both ends
        chunks = np.split(y, cuts)
    else:
        size = int(float(sizes))
        chunks = [y[i:i + size] for i in range(0, y.size, size)]
    _check_stream(model, chunks, ref, t)
    if sizes == "7":
        parts = list(ss.stream(model, chunks, dt=dt))
        # each chunk is held back one sample (the road rate needs the next one)
        assert [len(p) for p in parts[:3]] == [6, 7, 7] and len(parts) == len(chunks) + 1
        assert rel(parts[0]["tire_force"], ref.output("tire_force")[:6]) <= 1e-12


def test_stream_boundary_inside_a_bump():
    model = ss.QuarterCar.mini_baja().modal()
    dt, v = 1e-3, 5.0
    road = CosineBump(0.03, 0.5, start=1.0)  # on the road from t = 0.2 s to 0.3 s
    t = grid(dt, 1.0)
    y = road.elevation(v * t)
    ref = ss.simulate(model, y, t=t, outputs=["body", "tire_force", "wheel_accel"])
    # boundaries at the bump's start, its steepest rise, its crest and just after
    for cuts in ([200, 225, 250, 251], [249], [250], [201, 299]):
        _check_stream(model, np.split(y, cuts), ref, t, outputs=["body", "tire_force", "wheel_accel"])
    # the rate-dependent tire force at the crest (t = 0.25 s) is there in full
    assert abs(ref.output("tire_force")[250]) > 0


def test_stream_stack_and_full_state():
    car = ss.QuarterCar.mini_baja()
    t = grid(1e-3, 2.0)
    y = ss.paper_road().elevation(MPH10 * t)
    cuts = [1, 333, 334, 1000, 1999]
    stack = ss.stack([car.modal(z) for z in (0.2, 0.3, 0.5)])
    ref = ss.simulate(stack, y, t=t)
    _check_stream(stack, np.split(y, cuts), ref, t)
    parts = list(ss.stream(stack, np.split(y, cuts), dt=1e-3, outputs=["body"]))
    assert parts[0].values.shape == (3, 1, len(parts[0])) and parts[0]["body"].shape == (3, len(parts[0]))
    system = car.system()  # the dense recursion streamed (u_before path)
    _check_stream(system, np.split(y, cuts), ss.simulate(system, y, t=t), t)
    systems = ss.stack([c.system() for c in CARS])
    _check_stream(systems, np.split(y, cuts), ss.simulate(systems, y, t=t), t)
    # initial conditions carry into the stream exactly as into simulate
    x0, v0 = [0.01, -0.002], [0.1, 0.3]
    _check_stream(car.modal(), np.split(y, cuts), ss.simulate(car.modal(), y, t=t, x0=x0, v0=v0), t, x0=x0, v0=v0)


def test_stream_time_pairs_and_half_car_mappings():
    model = HALF.modal(0.3)
    dt, v = 1e-3, 8.0
    t = grid(dt, 1.2)
    road = CosineBump(0.05, 1.0, start=1.0)
    yf, yr = road.elevation(v * t), road.shifted(HALF.wheelbase).elevation(v * t)
    ref = ss.simulate(model, {"road_front": yf, "road_rear": yr}, t=t)
    t0 = 100.0
    cuts = [300, 301, 700]
    pairs = [(t0 + tt, np.vstack([a, b])) for tt, a, b in zip(np.split(t, cuts), np.split(yf, cuts), np.split(yr, cuts))]
    parts = list(ss.stream(model, pairs, dt=dt))
    names, values, time = _joined(parts)
    np.testing.assert_allclose(time, t0 + t, rtol=0, atol=1e-9)
    for i, name in enumerate(names):
        assert rel(values[i], ref.output(name)) <= 1e-12, name
    maps = [{"road_front": a, "road_rear": b} for a, b in zip(np.split(yf, cuts), np.split(yr, cuts))]
    _check_stream(model, maps, ref, t)


def test_stream_bad_chunks():
    model = ss.QuarterCar.mini_baja().modal()
    dt = 1e-3

    def run(chunks, **kw):
        return list(ss.stream(model, chunks, dt=kw.pop("dt", dt), **kw))

    with pytest.raises(InvalidParameterError, match=r"chunks\[0\] has shape \(2, 10\)"):
        run([np.zeros((2, 10))])
    with pytest.raises(InvalidParameterError, match=r"chunks\[1\] has shape \(1, 3, 3\)"):
        run([np.zeros(10), np.zeros((1, 3, 3))])
    bad = np.zeros(10)
    bad[3] = np.nan
    with pytest.raises(InvalidParameterError, match=r"chunks\[1\] contains nan"):
        run([np.zeros(10), bad])
    with pytest.raises(InvalidParameterError, match=r"chunks\[1\] is empty"):
        run([np.zeros(10), np.zeros(0)])
    with pytest.raises(ParameterTypeError, match=r"chunks\[0\]=.*real"):
        run([[1j] * 4])
    t = np.arange(20) * dt
    with pytest.raises(InvalidParameterError, match=r"chunks\[1\] times .*continue"):
        run([(t[:10], np.zeros(10)), (t[11:], np.zeros(9))])  # a sample skipped
    with pytest.raises(InvalidParameterError, match=r"chunks\[1\] times .*continue"):
        run([(t[:10], np.zeros(10)), (t[10:] + 0.5, np.zeros(10))])  # a jump
    with pytest.raises(InvalidParameterError, match=r"chunks\[0\] times step by 0.002"):
        run([(2 * t[:10], np.zeros(10))])  # off the step dt
    with pytest.raises(InvalidParameterError, match=r"chunks\[0\] has 10 times for 9 samples"):
        run([(t[:10], np.zeros(9))])
    for value in (0.0, -1e-3, np.nan):
        with pytest.raises(InvalidParameterError, match="dt="):
            run([np.zeros(10)], dt=value)
    with pytest.raises(ParameterTypeError, match="chunks=5"):
        run(5)
    with pytest.raises(InvalidParameterError, match="no road inputs"):
        list(ss.stream(MechanicalSystem([[1.0]], [[1.0]]), [np.zeros(3)], dt=dt))
    half = HALF.modal(0.3)
    with pytest.raises(InvalidParameterError, match=r"shape \(10,\).*road_front"):
        list(ss.stream(half, [np.zeros(10)], dt=dt))
    with pytest.raises(InvalidParameterError, match=r"chunks\[0\] names the inputs \['road_x'\]"):
        list(ss.stream(half, [{"road_x": np.zeros(10)}], dt=dt))
    with pytest.raises(InvalidParameterError, match=r"shapes \[\(9,\), \(10,\)\]"):
        list(ss.stream(half, [{"road_front": np.zeros(10), "road_rear": np.zeros(9)}], dt=dt))
    # fixed: samples as a length quantity, accepted by simulate, were refused by stream
    u = ss.unit_registry()
    y = np.linspace(0.0, 20.0, 30)
    a = np.concatenate([p["body"] for p in run([y[:12] * u.mm, y[12:] * u.mm])])
    b = np.concatenate([p["body"] for p in run([y[:12] / 1000, y[12:] / 1000])])
    np.testing.assert_array_equal(a, b)
    with pytest.raises(ss.UnitError, match=r"chunks\[0\]"):
        run([np.zeros(10) * u.s])
    # valid pairs continuing the grid are accepted
    assert sum(len(p) for p in run([(t[:10], np.zeros(10)), (t[10:], np.zeros(10))])) == 20


@pytest.mark.parametrize("where", ["simulate", "stream"])
def test_complex_array_samples_are_refused(where):
    model = ss.QuarterCar.mini_baja().modal()
    y = np.full(11, 0.01 + 0.01j)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", np.exceptions.ComplexWarning)
        with pytest.raises(ParameterTypeError, match="real"):
            if where == "simulate":
                ss.simulate(model, y, t=grid(1e-3, 0.01))
            else:
                list(ss.stream(model, [y], dt=1e-3))


def test_states_property_without_states():
    model = ss.QuarterCar.mini_baja().modal()
    resp = ss.simulate(model, np.zeros(11), t=grid(1e-3, 0.01), return_states=False)
    assert resp.states is None


def test_stream_start_time_is_validated_and_converted():
    # fixed: t0=nan streamed chunks whose times were all NaN, and a string t0 raised a raw numpy UFuncTypeError
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(InvalidParameterError, match="t0=nan"):
        list(ss.stream(model, [np.zeros(10)], dt=1e-3, t0=np.nan))
    with pytest.raises(ss.UnitError, match="t0"):
        list(ss.stream(model, [np.zeros(10)], dt=1e-3, t0="2 kg"))
    parts = list(ss.stream(model, [np.zeros(5), np.zeros(5)], dt=1e-3, t0="2 ms"))
    np.testing.assert_allclose(np.concatenate([p.time for p in parts]), 2e-3 + 1e-3 * np.arange(10), rtol=0, atol=1e-15)
