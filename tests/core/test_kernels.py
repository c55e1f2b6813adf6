"""Exact FOH impulse convolution (suspension_ss.core.kernels) against independent truths.

Truths are closed forms written out here (formula in a comment), scipy's adaptive
``quad`` and python-control's ``forced_response`` (an ``expm`` recursion with the
same first-order hold); never the module against itself.  Tolerances are stated
relative to a natural scale (a peak or ``int |integrand|``) and justified inline.
"""

import cmath
import math

import control
import numpy as np
import pytest
from scipy.integrate import quad
from scipy.linalg import block_diag

from suspension_ss.core.kernels import foh_convolution, foh_weights, impulse_response
from suspension_ss.errors import InvalidParameterError

TIRE = 1e9 / 4.4  # stiffest mode of the project's models (1/s^2)


def _roots(k, c):
    """Eigenvalues of ``[[0, 1], [-k, -c]]``: ``-c/2 +- sqrt(c^2/4 - k)`` (complex when under-damped)."""
    root = np.sqrt(complex(0.25 * c * c - k))
    return -0.5 * c + root, -0.5 * c - root


def _expm_closed(k, c, s):
    """``e^{As}`` (shape (2, 2, ...)) by Sylvester's formula, or ``e^{ls} (I + (A - l I) s)`` when l1 = l2."""
    a = np.array([[0.0, 1.0], [-k, -c]])
    l1, l2 = _roots(k, c)
    s = np.asarray(s, float)
    eye = np.eye(2)[..., None]
    if l1 == l2:
        return (np.exp(l1 * s) * (eye + (a[..., None] - l1 * eye) * s)).real
    return ((np.exp(l1 * s) * (a[..., None] - l2 * eye) - np.exp(l2 * s) * (a[..., None] - l1 * eye)) / (l1 - l2)).real


# ---------------------------------------------------------------------------------------------
# impulse_response
# ---------------------------------------------------------------------------------------------

W = 7.0
T_IR = np.linspace(0.0, 3.0, 301)


def _impulse_truth(zeta, t):
    """h, h', h'' of ``1/(s^2 + 2 zeta W s + W^2)`` by the textbook form of each regime."""
    if zeta == 0:  # h = sin(W t)/W
        return np.sin(W * t) / W, np.cos(W * t), -W * np.sin(W * t)
    if zeta < 1:  # h = e^{-sigma t} sin(wd t)/wd
        sig, wd = zeta * W, W * np.sqrt(1 - zeta**2)
        e, cs, sn = np.exp(-sig * t), np.cos(wd * t), np.sin(wd * t)
        return e * sn / wd, e * (cs - sig / wd * sn), e * ((sig**2 - wd**2) / wd * sn - 2 * sig * cs)
    if zeta == 1:  # h = t e^{-W t}
        e = np.exp(-W * t)
        return t * e, (1 - W * t) * e, (W**2 * t - 2 * W) * e
    # over-damped: h^(p) = (l1^p e^{l1 t} - l2^p e^{l2 t})/(l1 - l2), l = W(-zeta +- sqrt(zeta^2 - 1))
    l1, l2 = W * (-zeta + np.sqrt(zeta**2 - 1)), W * (-zeta - np.sqrt(zeta**2 - 1))
    e1, e2 = np.exp(l1 * t), np.exp(l2 * t)
    return tuple((l1**p * e1 - l2**p * e2) / (l1 - l2) for p in range(3))


@pytest.mark.parametrize("zeta", [0.0, 0.2, 1.0, 2.5])
def test_impulse_response_matches_closed_forms(zeta):
    got = impulse_response(W**2, 2 * zeta * W, T_IR)
    # round-off of exp/sin/cos at arguments |W t| <= 21 (and 2.5 x that): ~1e-15 of the peak (seen <= 4e-16)
    for g, want in zip(got, _impulse_truth(zeta, T_IR)):
        assert g.shape == T_IR.shape
        np.testing.assert_allclose(g, want, rtol=0, atol=1e-14 * np.abs(want).max())


def test_impulse_response_vectorised_over_modes():
    zetas = [0.0, 0.2, 1.0, 2.5]
    h, hd, hdd = impulse_response(np.full(4, W**2), 2 * W * np.array(zetas), T_IR)
    assert h.shape == hd.shape == hdd.shape == (4, T_IR.size)
    for i, zeta in enumerate(zetas):
        for g, want in zip((h[i], hd[i], hdd[i]), _impulse_truth(zeta, T_IR)):
            np.testing.assert_allclose(g, want, rtol=0, atol=1e-14 * np.abs(want).max())


@pytest.mark.parametrize("c", [0.0, 3.0])
def test_impulse_response_rigid_body(c):
    t = np.linspace(0.0, 5.0, 51)
    # k = 0: h = t, h' = 1, h'' = 0 undamped; h = (1 - e^{-ct})/c, h' = e^{-ct}, h'' = -c e^{-ct} damped
    want = (t, np.ones_like(t), np.zeros_like(t)) if c == 0 else (
        -np.expm1(-c * t) / c, np.exp(-c * t), -c * np.exp(-c * t))
    for g, w in zip(impulse_response(0.0, c, t), want):
        np.testing.assert_allclose(g, w, rtol=1e-14, atol=1e-15)


# ---------------------------------------------------------------------------------------------
# foh_weights
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("w, dt", [(10.0, 0.05), (np.sqrt(TIRE), 1e-3), (np.sqrt(TIRE), 1e-2)])
def test_foh_weights_undamped_closed_form(w, dt):
    # e^{As} = [[cos ws, sin(ws)/w], [-w sin ws, cos ws]]; with C = cos(w dt), S = sin(w dt):
    #   int_0^dt cos(ws)(1 - s/dt) = (1 - C)/(w^2 dt)   int_0^dt sin(ws)(1 - s/dt) = 1/w - S/(w^2 dt)
    #   int_0^dt cos(ws) s/dt = S/w - (1 - C)/(w^2 dt)  int_0^dt sin(ws) s/dt = S/(w^2 dt) - C/w
    #   hat on [0, 2 dt] (FT of a triangle, 2(1 - cos w dt)/(w^2 dt), shifted by dt): cos -> C x, sin -> S x
    C, S = np.cos(w * dt), np.sin(w * dt)
    tri = 2 * (1 - C) / (w * w * dt)
    pairs = [((1 - C) / (w * w * dt), 1 / w - S / (w * w * dt)), (C * tri, S * tri),
             (S / w - (1 - C) / (w * w * dt), S / (w * w * dt) - C / w)]
    scale = dt * np.array([[1, 1 / w], [w, 1]])  # int |e^{As}_ij| p <= dt max |e^{As}_ij|
    for got, (ic, isn) in zip(foh_weights([w * w], [0.0], dt), pairs):
        want = np.array([[ic, isn / w], [-w * isn, ic]])
        # w dt up to 150: 300 sub-intervals of oscillating terms cancel, so entries are exact to round-off of
        # the scale, not of themselves (seen <= 4e-16 of the scale)
        ratio = np.abs(got[0] - want) / scale
        assert ratio.max() <= 1e-14, ratio


def _moment(m, part, dt):
    """``int s^m p(s) ds`` for p = 1 - s/dt on [0, dt] (part 0), the hat on [0, 2 dt] (1), s/dt on [0, dt] (2)."""
    if part == 0:
        return dt ** (m + 1) / ((m + 1) * (m + 2))
    if part == 2:
        return dt ** (m + 1) / (m + 2)
    # s/dt on [0, dt] plus 2 - s/dt on [dt, 2 dt]
    return dt ** (m + 1) * (1 / (m + 2) + 2 * (2.0 ** (m + 1) - 1) / (m + 1) - (2.0 ** (m + 2) - 1) / (m + 2))


@pytest.mark.parametrize("k", [0.0, 1e-6, 1e-2])
@pytest.mark.parametrize("dt", [1e-5, 0.1])
def test_foh_weights_rigid_and_nearly_rigid(k, dt):
    # c = 0, k dt^2 <= 1e-4: Taylor series cos(ws) = sum (-k)^n s^(2n)/(2n)!, sin(ws)/w = sum (-k)^n s^(2n+1)/(2n+1)!,
    # -w sin(ws) = sum (-k)^(n+1) s^(2n+1)/(2n+1)! term by term against the moments (8 terms: remainder < 1e-40)
    def series(odd, part):
        return sum((-k) ** n * _moment(2 * n + odd, part, dt) / math.factorial(2 * n + odd) for n in range(8))

    for part, got in enumerate(foh_weights([k], [0.0], dt)):
        even, odd = series(0, part), series(1, part)
        want = np.array([[even, odd], [-k * odd, even]])
        # no cancellation in any entry: round-off only
        np.testing.assert_allclose(got[0], want, rtol=1e-14, atol=0)


@pytest.mark.parametrize("k, c, dt", [
    (100.0, 2 * 0.3 * 10, 0.05),             # under-damped, w dt = 0.5
    (1e4, 2 * 0.999 * 100, 1e-2),            # nearly critical, w dt = 1
    (1e4, 2 * 5.0 * 100, 1e-2),              # zeta = 5, |l2| dt = 9.9
    (TIRE, 2 * 5.0 * np.sqrt(TIRE), 1e-3),   # stiff zeta = 5: |l2| dt = 1.5e3 (e^{l2 s} gone after 1 % of dt)
    (0.0, 3.0, 0.1),                         # rigid body with damping
])
def test_foh_weights_against_quad(k, c, dt):
    hat_parts = [(lambda s: 1 - s / dt, 0.0, dt), (lambda s: 2 - s / dt, dt, 2 * dt), (lambda s: s / dt, 0.0, dt)]
    q0, q, q1 = (w[0] for w in foh_weights([k], [c], dt))
    l1, l2 = _roots(k, c)
    # e^{As}_ij by Sylvester's formula (distinct roots): (e^{l1 s} (A - l2 I) - e^{l2 s} (A - l1 I))_ij / (l1 - l2)
    a = np.array([[0.0, 1.0], [-k, -c]])
    rate = max(abs(l1), abs(l2))
    breaks = np.geomspace(min(0.5, 1 / (rate * dt)), 0.5, 8) * dt  # where the fast exponential decays

    def integral(i, j, weight, lo, hi, absolute=False):
        m1, m2 = a[i, j] - l2 * (i == j), a[i, j] - l1 * (i == j)

        def f(s):
            value = ((m1 * cmath.exp(l1 * s) - m2 * cmath.exp(l2 * s)) / (l1 - l2)).real * weight(s)
            return abs(value) if absolute else value

        return quad(f, lo, hi, points=list(lo + breaks[:-1]), epsabs=0.0, epsrel=1e-13, limit=500)[0]

    for got, parts in ((q0, hat_parts[:1]), (q, hat_parts[2:] + hat_parts[1:2]), (q1, hat_parts[2:])):
        for i in range(2):
            for j in range(2):
                want = sum(integral(i, j, *p) for p in parts)
                scale = sum(integral(i, j, *p, absolute=True) for p in parts)
                # quad (epsrel 1e-13) and the Sylvester form carry ~1e-14 of round-off (seen <= 1e-14)
                assert abs(got[i, j] - want) <= 1e-12 * scale, (i, j, got[i, j], want)


# ---------------------------------------------------------------------------------------------
# foh_convolution: closed-form responses
# ---------------------------------------------------------------------------------------------


def _ramp_and_step(k, c, t):
    """Responses from rest of ``r'' + c r' + k r = f`` for ``f = t`` and ``f = 1`` (r and r'), k > 0.

    Ramp: ``r = t/k - c/k^2 + Re[a1 e^{l1 t} + a2 e^{l2 t}]``, step: ``r = 1/k + Re[b1 e^{l1 t} + b2 e^{l2 t}]``,
    with ``l1, l2`` the roots; the homogeneous parts fit ``r(0) = r'(0) = 0``.
    """
    l1, l2 = _roots(k, c)
    e1, e2 = np.exp(l1 * t), np.exp(l2 * t)
    # fit a1 + a2 = -r_p(0), l1 a1 + l2 a2 = -r_p'(0)
    def fit(r0, v0):
        a1 = (-v0 + l2 * r0) / (l1 - l2)
        return a1, -r0 - a1
    a1, a2 = fit(-c / k**2, 1 / k)
    b1, b2 = fit(1 / k, 0.0)
    ramp = (t / k - c / k**2 + (a1 * e1 + a2 * e2).real, 1 / k + (l1 * a1 * e1 + l2 * a2 * e2).real)
    step = (1 / k + (b1 * e1 + b2 * e2).real, (l1 * b1 * e1 + l2 * b2 * e2).real)
    return ramp, step


@pytest.mark.parametrize("zeta", [0.0, 0.1, 2.5])
def test_ramp_input_is_exact_at_coarse_step(zeta):
    # s' = A s + b u with b = [b0, b1] means r'' + c r' + k r = (b1 + c b0) u + b0 u' and w = r' - b0 u;
    # for u = t that is (b1 + c b0) x ramp + b0 x step. FOH of a ramp is exact, so only round-off remains
    w, dt = 10.0, 0.05
    k, c = w * w, 2 * zeta * w
    t = dt * np.arange(201)
    b0, b1 = 0.3, -1.2
    got = foh_convolution([k], [c], dt, [[[b0], [b1]]], t[None])[0]
    (rr, rv), (sr, sv) = _ramp_and_step(k, c, t)
    r = (b1 + c * b0) * rr + b0 * sr
    v = (b1 + c * b0) * rv + b0 * sv - b0 * t
    # round-off of exp/sin at w t <= 100 and of the FFT sum: ~1e-14 of the peak (seen <= 5e-15)
    for g, want in zip(got, (r, v)):
        np.testing.assert_allclose(g, want, rtol=0, atol=1e-13 * np.abs(want).max())


@pytest.mark.parametrize("k, c", [(100.0, 1.0), (100.0, 20.0), (100.0, 60.0), (0.0, 0.0)])
def test_step_from_rest(k, c):
    # u = 1 is exactly piecewise linear; b = [0, 1]: r'' + c r' + k r = 1 from rest
    dt = 0.01
    t = dt * np.arange(400)
    got = foh_convolution([k], [c], dt, [[[0.0], [1.0]]], np.ones((1, t.size)))[0]
    if k == 0:  # free mass: r = t^2/2, r' = t
        want = (t * t / 2, t)
    elif c * c == 4 * k:  # critical (w = 10): r = (1 - e^{-wt}(1 + wt))/k, r' = t e^{-wt}
        want = ((1 - np.exp(-10 * t) * (1 + 10 * t)) / k, t * np.exp(-10 * t))
    else:
        want = _ramp_and_step(k, c, t)[1]
    for g, w in zip(got, want):
        np.testing.assert_allclose(g, w, rtol=0, atol=1e-12 * np.abs(w).max())


@pytest.mark.parametrize("k, c", [(400.0, 2.0), (400.0, 100.0), (400.0, 40.0), (0.0, 0.0), (0.0, 2.0)])
def test_free_vibration(k, c):
    # u = 0: [r, r'] = e^{At} [r0, v0] with the eigen closed form (Sylvester / repeated-root) written above,
    # or for k = 0: r = r0 + v0 (1 - e^{-ct})/c (r0 + v0 t when c = 0), r' = v0 e^{-ct}
    dt, r0, v0 = 2e-3, 0.02, -1.5
    t = dt * np.arange(1000)
    got = foh_convolution([k], [c], dt, np.zeros((1, 2, 1)), np.zeros((1, t.size)), [[r0, v0]])[0]
    if k == 0:
        growth = t if c == 0 else -np.expm1(-c * t) / c
        want = (r0 + v0 * growth, v0 * np.exp(-c * t))
    else:
        phi = _expm_closed(k, c, t)
        want = (phi[0, 0] * r0 + phi[0, 1] * v0, phi[1, 0] * r0 + phi[1, 1] * v0)
    for g, w in zip(got, want):
        np.testing.assert_allclose(g, w, rtol=0, atol=1e-13 * np.abs(w).max())


def test_single_sample_is_the_initial_state():
    got = foh_convolution([4.0, 0.0], [0.1, 0.0], 0.1, np.ones((2, 2, 3)), np.ones((3, 1)), [[1.0, 2.0], [3.0, 4.0]])
    np.testing.assert_array_equal(got[..., 0], [[1.0, 2.0], [3.0, 4.0]])


# ---------------------------------------------------------------------------------------------
# foh_convolution against python-control
# ---------------------------------------------------------------------------------------------

_RNG = np.random.default_rng(20240611)


def _modes(k, zeta):
    """(k, c) arrays from stiffnesses and damping ratios: c = 2 zeta sqrt(k)."""
    k = np.asarray(k, float)
    return k, 2 * np.asarray(zeta, float) * np.sqrt(k)


REGIMES = {
    # name: (k, c, dt)
    "soft, tiny k, dt=1e-5": (*_modes(10 ** _RNG.uniform(-6, 0, 3), _RNG.uniform(0, 1, 3)), 1e-5),
    "moderate, dt=1e-3": (*_modes(10 ** _RNG.uniform(1, 5, 3), [0.0, _RNG.uniform(0, 0.5), 5.0]), 1e-3),
    "tire + rigid, dt=1e-3": (*_modes([TIRE, 0.0, 100.0], [0.05, 0.0, 5.0]), 1e-3),
    "tire + rigid, dt=1e-2": (*_modes([TIRE, 0.0, 100.0], [0.05, 0.0, 5.0]), 1e-2),
    "tire zeta=5, critical, dt=1e-2": (*_modes([TIRE, 1e4, 25.0], [5.0, 1.0, 0.3]), 1e-2),
    "undamped tire, dt=1e-2": (np.array([TIRE]), np.array([0.0]), 1e-2),
    "coarse dt=1e-1, damped rigid": (np.array([0.0, 1.0, 100.0]), np.array([1.0, 5.0, 2.0]), 1e-1),
}


@pytest.mark.parametrize("name", list(REGIMES))
def test_agrees_with_control_forced_response(name):
    k, c, dt = REGIMES[name]
    n_modes, n_inputs, n_samples = k.size, 2, 1500
    b = _RNG.standard_normal((n_modes, 2, n_inputs))
    u = _RNG.standard_normal((n_inputs, n_samples))  # white samples: the hardest FOH input
    x0 = _RNG.standard_normal((n_modes, 2))
    got = foh_convolution(k, c, dt, b, u, x0)
    a = block_diag(*[[[0.0, 1.0], [-ki, -ci]] for ki, ci in zip(k, c)])
    system = control.ss(a, b.reshape(2 * n_modes, n_inputs), np.eye(2 * n_modes), 0.0)
    ref = control.forced_response(system, dt * np.arange(n_samples), u, X0=x0.ravel()).states
    ref = ref.reshape(n_modes, 2, n_samples)
    error = np.abs(got - ref).max(-1) / np.abs(ref).max(-1)
    # both are exact FOH up to round-off. Seen: <= 8e-13 for every regime but the undamped tire, where w t
    # reaches 2.3e5 rad and the phase round-off (float64 floor eps w t ~ 5e-11; forced_response's expm
    # recursion accumulates ~4x that, checked against an extended-precision recursion) gives ~2e-10
    assert error.max() <= 1e-9, error


# ---------------------------------------------------------------------------------------------
# validation
# ---------------------------------------------------------------------------------------------

_K, _C, _B, _U = np.ones(2), np.zeros(2), np.ones((2, 2, 1)), np.ones((1, 5))


@pytest.mark.parametrize("kwargs, match", [
    (dict(input_matrix=np.ones((2, 3, 1))), r"input_matrix: shape \(2, 3, 1\), expected \(N, 2, J\) = \(2, 2, J\)"),
    (dict(input_matrix=np.ones((3, 2, 1))), r"input_matrix: shape \(3, 2, 1\), expected \(N, 2, J\) = \(2, 2, J\)"),
    (dict(u=np.ones((2, 5))), r"u: shape \(2, 5\), expected \(J, T\) = \(1, T\)"),
    (dict(u=np.ones(5)), r"u: shape \(5,\), expected \(J, T\) = \(1, T\)"),
    (dict(u=np.ones((1, 0))), r"u: shape \(1, 0\), expected \(1, T\) with T >= 1"),
    (dict(state0=np.ones(2)), r"state0: shape \(2,\), expected \(N, 2\) = \(2, 2\)"),
    (dict(damping=np.zeros(3)), r"damping: shape \(3,\), expected \(2,\)"),
    (dict(stiffness=np.ones((2, 1)), damping=np.zeros((2, 1))), r"stiffness: shape \(2, 1\), expected"),
    (dict(stiffness=np.array([1.0, -1.0])), r"stiffness=.*expected finite values >= 0"),
    (dict(dt=0.0), r"dt=0.0: expected a finite scalar > 0"),
])
def test_bad_parameters_raise(kwargs, match):
    args = dict(stiffness=_K, damping=_C, dt=0.1, input_matrix=_B, u=_U) | kwargs
    with pytest.raises(InvalidParameterError, match=match):
        foh_convolution(**args)


def test_weights_and_impulse_response_validate():
    with pytest.raises(InvalidParameterError, match=r"stiffness: shape \(\), expected \(N,\)"):
        foh_weights(1.0, 0.0, 0.1)
    with pytest.raises(InvalidParameterError, match=r"damping=.*expected finite values >= 0"):
        impulse_response(1.0, np.nan, [0.0])


@pytest.mark.parametrize("dt", ["a", [0.1, "b"], None])
def test_non_numeric_step_is_a_typed_error(dt):
    # fixed: a step that numpy cannot convert raised its raw ValueError/TypeError
    with pytest.raises(InvalidParameterError, match="dt="):
        foh_weights([1.0], [0.1], dt)
