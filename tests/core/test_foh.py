"""Exact FOH stepping of modal blocks (suspension_ss.core.foh) against independent truths.

Every check compares with a closed form or with python-control's own FOH
simulation of the equivalent dense system.  Tolerances are stated relative to
the peak of the compared signal; round-off in an exact recursion grows at most
like ``eps`` per step (``2.2e-16 * T``), so ``1e-12`` of peak leaves a margin
of at least 3 for the ``T <= 1500`` steps used below unless noted.
"""

import control
import numba
import numpy as np
import pytest
import scipy.linalg

from suspension_ss.core.foh import FOHCoefficients, FOHResult, foh_coefficients, foh_recursion
from suspension_ss.errors import InvalidParameterError, ParameterTypeError
from tests.tolerances import lsim_expm_cond_error, memory_steps, mode_poles, solver_round_off

OMEGA = 2 * np.pi * 1.5  # rad/s, a body-bounce frequency


def run_single(k, c, h, u, state0=(0.0, 0.0), input_row=(0.0, 1.0)):
    """States (2, T) of one block ``r'' + c r' + k r = b . u`` (one design, one mode, one input)."""
    u = np.atleast_2d(np.asarray(u, dtype=float))
    coeffs = foh_coefficients([[k]], [[c]], h)
    b = np.asarray(input_row, dtype=float).reshape(1, 1, 2, 1) * np.ones((1, 1, 2, u.shape[0]))
    res = foh_recursion(coeffs, b, u, np.reshape(state0, (1, 1, 2)), return_states=True)
    return res.states[0, 0]


def free_response(zeta, omega, t):
    """``r(t)``, ``r'(t)`` of ``r'' + 2 zeta omega r' + omega^2 r = 0``, ``r(0) = 1``, ``r'(0) = 0``."""
    if zeta < 1:
        # r = e^{-zeta w t} (cos w_d t + zeta w / w_d sin w_d t), r' = -(w^2 / w_d) e^{-zeta w t} sin w_d t
        wd = omega * np.sqrt(1 - zeta**2)
        env = np.exp(-zeta * omega * t)
        return (env * (np.cos(wd * t) + zeta * omega / wd * np.sin(wd * t)),
                -(omega**2 / wd) * env * np.sin(wd * t))
    if zeta == 1:
        # critical: r = (1 + w t) e^{-w t}, r' = -w^2 t e^{-w t}
        env = np.exp(-omega * t)
        return (1 + omega * t) * env, -(omega**2) * t * env
    # over-damped, real roots s1, s2 = -w (zeta -+ sqrt(zeta^2 - 1)):
    # r = (s2 e^{s1 t} - s1 e^{s2 t}) / (s2 - s1), r' = s1 s2 (e^{s1 t} - e^{s2 t}) / (s2 - s1)
    root = np.sqrt(zeta**2 - 1)
    s1, s2 = -omega * (zeta - root), -omega * (zeta + root)
    e1, e2 = np.exp(s1 * t), np.exp(s2 * t)
    return (s2 * e1 - s1 * e2) / (s2 - s1), s1 * s2 * (e1 - e2) / (s2 - s1)


def assert_peak_close(actual, expected, rtol, axis=-1):
    """``|actual - expected| <= rtol * peak(|expected|)`` along *axis* (per signal)."""
    actual, expected = np.asarray(actual), np.asarray(expected)
    peak = np.max(np.abs(expected), axis=axis, keepdims=True)
    err = np.max(np.abs(actual - expected) / peak, axis=axis)
    assert np.all(err <= rtol), f"relative-to-peak error {err.max():.3g} > {rtol:g}"


# --- closed forms ---------------------------------------------------------------------------


@pytest.mark.parametrize("zeta", [0.0, 0.2, 1.0, 2.5])
def test_free_vibration_matches_closed_form(zeta):
    h, n = 2e-3, 1500  # 3 s, 4.5 periods
    t = h * np.arange(n)
    r, v = free_response(zeta, OMEGA, t)
    states = run_single(OMEGA**2, 2 * zeta * OMEGA, h, np.zeros((0, n)), state0=(1.0, 0.0))
    assert_peak_close(states, np.stack([r, v]), 1e-12)


def test_long_free_vibration_keeps_phase():
    # 1e6 short steps (omega h = 1e-5): storing e^{Ah} ~ I + O(1e-5) would drift ~1e-11 in
    # phase; the increment form (Phi - I = hA phi1(hA)) keeps it to round-off.  Error budget:
    # eps * sqrt(T) random-walk ~ 2e-13, so 1e-12 of peak.
    h, n = 1e-5, 10**6
    t = h * np.arange(n)
    states = run_single(1.0, 0.0, h, np.zeros((0, n)), state0=(1.0, 0.0))
    assert_peak_close(states, np.stack([np.cos(t), -np.sin(t)]), 1e-12)


@pytest.mark.parametrize("zeta", [0.1, 0.7])
def test_ramp_input_is_exact_at_a_coarse_step(zeta):
    # FOH is exact for a piecewise-linear input, so u = t from rest gives the closed form even
    # at h = 0.05 s with omega = 10 rad/s (omega h = 0.5).  r'' + c r' + k r = t:
    # r = t/k - c/k^2 + e^{-sigma t} (a cos w_d t + b sin w_d t), r(0) = r'(0) = 0
    # => a = c/k^2, b = (sigma a - 1/k) / w_d.
    omega, h, n = 10.0, 0.05, 200
    k, c = omega**2, 2 * zeta * omega
    sigma, wd = zeta * omega, omega * np.sqrt(1 - zeta**2)
    t = h * np.arange(n)
    a = c / k**2
    b = (sigma * a - 1 / k) / wd
    env = np.exp(-sigma * t)
    r = t / k - c / k**2 + env * (a * np.cos(wd * t) + b * np.sin(wd * t))
    v = 1 / k + env * ((b * wd - sigma * a) * np.cos(wd * t) - (a * wd + sigma * b) * np.sin(wd * t))
    states = run_single(k, c, h, t)
    assert_peak_close(states, np.stack([r, v]), 1e-12)


@pytest.mark.parametrize("zeta", [0.0, 0.2, 1.0, 5.0])
def test_unit_step_from_rest(zeta):
    # u = 1 at every sample (including u[0]) is the step applied at t = 0: with s' = A s + B u,
    # B = [0, 1], r = (1 - r_free(t)) / k and r' = -r_free'(t) / k (r_free of the free test).
    h, n = 2e-3, 1500
    t = h * np.arange(n)
    r, v = free_response(zeta, OMEGA, t)
    k = OMEGA**2
    states = run_single(k, 2 * zeta * OMEGA, h, np.ones(n))
    assert_peak_close(states, np.stack([(1 - r) / k, -v / k]), 1e-12)


def test_rigid_body_mode_with_damping():
    # r'' + c r' = 1 from rest: r' = (1 - e^{-ct})/c, r = t/c - (1 - e^{-ct})/c^2 (1-e^{-ct} by expm1)
    c, h, n = 3.0, 0.01, 1000
    t = h * np.arange(n)
    decay = -np.expm1(-c * t)
    states = run_single(0.0, c, h, np.ones(n))
    assert_peak_close(states, np.stack([t / c - decay / c**2, decay / c]), 1e-12)


def test_double_integrator_is_exact():
    # k = c = 0 under a unit force: r = r0 + v0 t + t^2/2, r' = v0 + t, at a coarse step
    h, n = 0.25, 400
    t = h * np.arange(n)
    states = run_single(0.0, 0.0, h, np.ones(n), state0=(1.0, -2.0))
    assert_peak_close(states, np.stack([1.0 - 2.0 * t + t**2 / 2, -2.0 + t]), 1e-13)


@pytest.mark.parametrize(
    ("omega", "zeta", "h", "rtol"),
    [
        # over-damped stiff: h l = -15.2 and -1485 (raw, unbalanced expm: 4e-14)
        (1.5e4, 5.0, 1e-2, 1e-13),
        # well damped, |Phi| = e^{-18.8}: the raw expm is off by 3e-8 of |Phi|, balanced 1e-12
        (2 * np.pi * 100, 0.3, 0.1, 1e-11),
        # light damping, omega h = 1508 rad per step: the closed form itself is conditioned
        # ~ omega h eps = 3e-13; raw expm 8e-4 of |Phi| (= e^{-30}), balanced 9e-13
        (1.5e4, 0.02, 0.1, 5e-12),
    ],
)
def test_coefficients_match_closed_form(omega, zeta, h, rtol):
    # With the eigenvalues z1, z2 of hA (distinct: zeta != 1), for f analytic
    # f(hA) = (f(z1)(hA - z2 I) - f(z2)(hA - z1 I)) / (z1 - z2), with f = e^z,
    # phi1 = expm1(z)/z and phi2 = (expm1(z) - z)/z^2 (no cancellation at these |z| >= 0.6).
    # Compared in the balanced coordinates [omega r, w] where every entry has one scale,
    # relative to the block's largest entry.
    k, c = omega**2, 2 * zeta * omega
    root = np.sqrt(complex(zeta**2 - 1))
    z1, z2 = -h * omega * (zeta - root), -h * omega * (zeta + root)
    ha = h * np.array([[0.0, 1.0], [-k, -c]])
    eye = np.eye(2)

    def f_of(fz1, fz2):
        return ((fz1 * (ha - z2 * eye) - fz2 * (ha - z1 * eye)) / (z1 - z2)).real

    phi = f_of(np.exp(z1), np.exp(z2))
    p1 = f_of(np.expm1(z1) / z1, np.expm1(z2) / z2)
    p2 = f_of((np.expm1(z1) - z1) / z1**2, (np.expm1(z2) - z2) / z2**2)
    co = foh_coefficients(k, c, h)
    scale = np.array([[1.0, omega], [1 / omega, 1.0]])  # X~ = S X S^-1, S = diag(omega, 1)
    for got, want in ((co.phi, phi), (co.gamma0, h * (p1 - p2)), (co.gamma1, h * p2)):
        err = np.abs((got - want) * scale).max() / np.abs(want * scale).max()
        assert err <= rtol


@pytest.mark.parametrize(("omega", "h"), [(3.0, 1e-6), (1e-3, 1e-5)])
def test_short_step_increment_is_accurate(omega, h):
    # Phi - I for an undamped mode: [[cos - 1, sin/w], [-w sin, cos - 1]] of w h, with
    # cos(x) - 1 = -2 sin^2(x/2) free of cancellation: elementwise to 1e-14 relative
    # (Phi itself rounds cos(x) to 1 and loses all of cos(x) - 1 = -5e-17 at omega = 1e-3).
    x = omega * h
    want = np.array([[-2 * np.sin(x / 2) ** 2, np.sin(x) / omega], [-omega * np.sin(x), -2 * np.sin(x / 2) ** 2]])
    got = foh_coefficients(omega**2, 0.0, h).phi_minus_identity
    np.testing.assert_allclose(got, want, rtol=1e-14, atol=0)


def test_coefficients_broadcast_and_free_mass_values():
    co = foh_coefficients(np.zeros((3, 1)), np.zeros((1, 2)), 0.1)
    assert co.phi.shape == co.gamma0.shape == co.gamma1.shape == (3, 2, 2, 2)
    assert co.dt == 0.1
    # k = c = 0: e^{Ah} = [[1, h], [0, 1]], Gamma0 = [[h/2, h^2/3], [0, h/2]], Gamma1 = [[h/2, h^2/6], [0, h/2]]
    h = 0.1
    np.testing.assert_allclose(co.phi[1, 1], [[1, h], [0, 1]], rtol=1e-15, atol=1e-17)
    np.testing.assert_allclose(co.gamma0[1, 1], [[h / 2, h**2 / 3], [0, h / 2]], rtol=1e-15, atol=1e-17)
    np.testing.assert_allclose(co.gamma1[1, 1], [[h / 2, h**2 / 6], [0, h / 2]], rtol=1e-15, atol=1e-17)
    with pytest.raises(AttributeError):
        co.dt = 1.0


# --- second method: python-control ----------------------------------------------------------


def random_designs(rng, n_designs=3, n_modes=4, n_inputs=2, n_outputs=3):
    """Random modal blocks with the awkward ones planted: stiff over-damped, rigid, undamped, critical."""
    omega = rng.uniform(1.0, 100.0, (n_designs, n_modes))
    k = omega**2
    c = 2 * rng.uniform(0.01, 0.9, (n_designs, n_modes)) * omega
    # (needs n_designs >= 2 and n_modes >= 3)
    k[0, 0], c[0, 0] = 1e9 / 4.4, 2 * 5.0 * np.sqrt(1e9 / 4.4)  # stiff tire-like mode, zeta = 5
    k[1, 1] = 0.0  # rigid-body mode with damping
    k[1, 2] = c[1, 2] = 0.0  # double integrator
    c[-1, 0] = 0.0  # undamped
    c[-1, -1] = 2 * omega[-1, -1]  # critically damped
    b = rng.standard_normal((n_designs, n_modes, 2, n_inputs))
    cm = rng.standard_normal((n_designs, n_outputs, n_modes, 2))
    x0 = rng.standard_normal((n_designs, n_modes, 2))
    return k, c, b, cm, x0


@pytest.mark.parametrize("h", [1e-5, 1e-3, 1e-1])
def test_agrees_with_python_control(h):
    # control.forced_response simulates the same block-diagonal dense system under the same
    # FOH assumption by its own matrix exponential; both are exact up to round-off.  Budget
    # (tests/tolerances.py), per design: the recursion's solver_round_off over 1500 steps
    # (5.3e-12 times kappa, the output's terms over its peak) plus python-control's
    # lsim_expm_cond_error (4 eps cond_exp(M) per step over the slowest mode's memory).
    # The old 1e-10 was one machine's 6e-12 (4e-13 on another) times 16; the budget is tighter
    # where M is well scaled (h <= 1e-3, designs 1 and 2: ~3e-11) and looser where python-control's
    # expm is ill-conditioned (the stiff design 0, h = 0.1 with omega h = 10).  The recursion is held
    # to round-off there by the extended-precision tests (tests/core/test_kernels_edges.py,
    # tests/core/test_foh_edges.py, tests/solvers/test_engine.py).
    rng = np.random.default_rng(20240611)
    k, c, b, cm, x0 = random_designs(rng)
    n = 1500
    u = rng.standard_normal((b.shape[-1], n))
    t = h * np.arange(n)
    res = foh_recursion(foh_coefficients(k, c, h), b, u, x0, output_matrix=cm)
    assert isinstance(res, FOHResult) and res.states is None
    assert res.outputs.shape == (3, 3, n) and res.outputs.flags.c_contiguous and res.outputs.dtype == np.float64
    states = foh_recursion(foh_coefficients(k, c, h), b, u, x0, return_states=True).states
    for d in range(k.shape[0]):
        a = scipy.linalg.block_diag(*[[[0.0, 1.0], [-k[d, i], -c[d, i]]] for i in range(k.shape[1])])
        bd = b[d].reshape(-1, b.shape[-1])
        sys = control.ss(a, bd, cm[d].reshape(cm.shape[1], -1), 0.0)
        y = control.forced_response(sys, T=t, U=u, X0=x0[d].reshape(-1)).outputs
        terms = np.einsum("oia,iat->ot", np.abs(cm[d]), np.abs(states[d]))
        kappa = float(np.max(np.max(terms, axis=1) / np.max(np.abs(y), axis=1)))
        poles = np.concatenate([mode_poles(np.sqrt(k[d, i]), c[d, i] / (2 * np.sqrt(k[d, i])))
                                if k[d, i] > 0 else np.array([0.0, -c[d, i]]) for i in range(k.shape[1])])
        budget = solver_round_off(n, kappa) + lsim_expm_cond_error(a, bd, h, memory_steps(poles, h, n), kappa)
        assert_peak_close(res.outputs[d], y, budget)


# --- streaming ------------------------------------------------------------------------------


def test_states_outputs_and_final_state_are_consistent():
    rng = np.random.default_rng(1)
    k, c, b, cm, x0 = random_designs(rng)
    u = rng.standard_normal((2, 300))
    res = foh_recursion(foh_coefficients(k, c, 1e-3), b, u, x0, output_matrix=cm, return_states=True)
    # output = sum_i C[d, o, i, :] . s_i, evaluated here by einsum; states[..., 0] = state0
    np.testing.assert_allclose(res.outputs, np.einsum("doia,diat->dot", cm, res.states), rtol=1e-13, atol=1e-13)
    np.testing.assert_array_equal(res.states[..., 0], x0)
    np.testing.assert_array_equal(res.final_state, res.states[..., -1])
    only_final = foh_recursion(foh_coefficients(k, c, 1e-3), b, u, x0)
    assert only_final.outputs is None and only_final.states is None
    np.testing.assert_array_equal(only_final.final_state, res.final_state)


@pytest.mark.parametrize(("n_samples", "chunk"), [(60, 1), (500, 7), (300_001, 100_000)])
def test_chunked_runs_reproduce_one_shot(n_samples, chunk):
    # Chunked runs perform the same arithmetic in the same order, so they agree to round-off
    # (1e-12 of peak; in fact bit for bit).  Both interfaces: overlapping chunks without
    # u_prev, and non-overlapping chunks with u_prev = last sample of the previous chunk.
    rng = np.random.default_rng(2)
    k, c, b, cm, x0 = random_designs(rng, n_designs=2, n_modes=3)
    u = rng.standard_normal((2, n_samples))
    co = foh_coefficients(k, c, 1e-4)
    ref = foh_recursion(co, b, u, x0, output_matrix=cm, return_states=True)

    # overlapping: u[:, :m], then u[:, m-1:] from the final state (first sample repeated)
    outs, states, state, start = [], [], x0, 0
    while start < n_samples - 1:
        stop = min(start + chunk + 1, n_samples)
        res = foh_recursion(co, b, u[:, start:stop], state, output_matrix=cm, return_states=True)
        keep = slice(0 if start == 0 else 1, None)
        outs.append(res.outputs[..., keep])
        states.append(res.states[..., keep])
        state, start = res.final_state, stop - 1
    assert_peak_close(np.concatenate(outs, -1), ref.outputs, 1e-12)
    assert_peak_close(np.concatenate(states, -1), ref.states, 1e-12)
    assert_peak_close(state, ref.final_state, 1e-12, axis=None)

    # streaming: non-overlapping chunks, u_prev carries the previous chunk's last sample
    outs, state, prev = [], x0, None
    for start in range(0, n_samples, chunk):
        piece = u[:, start:start + chunk]
        res = foh_recursion(co, b, piece, state, u_prev=prev, output_matrix=cm)
        outs.append(res.outputs)
        state, prev = res.final_state, piece[:, -1]
    assert_peak_close(np.concatenate(outs, -1), ref.outputs, 1e-12)
    assert_peak_close(state, ref.final_state, 1e-12, axis=None)


def test_results_do_not_depend_on_thread_count():
    rng = np.random.default_rng(3)
    k, c, b, cm, x0 = random_designs(rng, n_designs=8)
    u = rng.standard_normal((2, 2000))
    co = foh_coefficients(k, c, 1e-3)
    if numba.config.NUMBA_NUM_THREADS < 2:  # one thread only: there is nothing to compare
        pytest.skip("numba has a single thread here; the comparison needs two")
    before = numba.get_num_threads()
    try:
        runs = []
        for threads in (1, 2):
            numba.set_num_threads(threads)
            runs.append(foh_recursion(co, b, u, x0, output_matrix=cm, return_states=True))
    finally:
        numba.set_num_threads(before)
    for other in runs[1:]:
        np.testing.assert_array_equal(other.outputs, runs[0].outputs)
        np.testing.assert_array_equal(other.states, runs[0].states)


# --- validation -----------------------------------------------------------------------------


@pytest.fixture
def small():
    """A valid (D, N, J, O, T) = (2, 3, 1, 2, 5) problem."""
    co = foh_coefficients(np.full((2, 3), 100.0), np.full((2, 3), 2.0), 1e-3)
    return co, np.ones((2, 3, 2, 1)), np.ones((1, 5)), np.ones((2, 2, 3, 2))


@pytest.mark.parametrize(
    ("change", "match"),
    [
        ({"input_matrix": np.ones((2, 3, 2, 2))}, r"input_matrix: shape \(2, 3, 2, 2\), expected \(2, 3, 2, 1\)"),
        ({"input_matrix": np.ones((3, 2, 1))}, r"input_matrix: shape \(3, 2, 1\), expected \(2, 3, 2, 1\)"),
        ({"u": np.ones(5)}, r"u: shape \(5,\), expected \(J, T\)"),
        ({"u": np.ones((1, 0))}, r"u: shape \(1, 0\), expected \(J, T\) with T >= 1"),
        ({"state0": np.ones((2, 3))}, r"state0: shape \(2, 3\), expected \(2, 3, 2\)"),
        ({"output_matrix": np.ones((2, 2, 4, 2))}, r"output_matrix: shape \(2, 2, 4, 2\), expected \(2, O, 3, 2\)"),
        ({"u_prev": np.ones(2)}, r"u_prev: shape \(2,\), expected \(1,\)"),
        ({"u": np.array([[1.0, np.nan, 0, 0, 0]])}, r"u: contains non-finite values"),
    ],
)
def test_bad_shapes_raise(small, change, match):
    co, b, u, cm = small
    kwargs = {"input_matrix": b, "u": u, "output_matrix": cm, **change}
    with pytest.raises(InvalidParameterError, match=match):
        foh_recursion(co, **kwargs)


def test_bad_coefficients_raise(small):
    co, b, u, cm = small
    with pytest.raises(InvalidParameterError, match=r"coeffs: shape \(3, 2, 2\), expected \(D, N, 2, 2\)"):
        foh_recursion(foh_coefficients(np.ones(3), np.ones(3), 1e-3), b[0], u)
    with pytest.raises(ParameterTypeError, match="expected an FOHCoefficients"):
        foh_recursion(co.phi, b, u)
    with pytest.raises(InvalidParameterError, match=r"stiffness=.*expected values >= 0"):
        foh_coefficients([-1.0], [0.0], 1e-3)
    with pytest.raises(InvalidParameterError, match="damping: shape \\(2,\\) does not broadcast"):
        foh_coefficients(np.ones(3), np.ones(2), 1e-3)
    with pytest.raises(InvalidParameterError, match=r"dt=0.0: expected a finite scalar > 0"):
        foh_coefficients(1.0, 1.0, 0.0)
    with pytest.raises(InvalidParameterError, match=r"gamma1: shape \(2, 2\), expected \(1, 2, 2\)"):
        FOHCoefficients(np.ones((1, 2, 2)), np.ones((1, 2, 2)), np.ones((2, 2)), 1e-3)


@pytest.mark.parametrize("dt", ["a", [0.1, "b"], None])
def test_non_numeric_step_is_a_typed_error(dt):
    # fixed: a step that numpy cannot convert raised its raw ValueError/TypeError
    with pytest.raises(InvalidParameterError, match="dt="):
        foh_coefficients(1.0, 0.1, dt)
