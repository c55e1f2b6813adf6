"""Kernel branches: impulse response overdamped/near-critical, chunked FOH weights, last lag.

Moved verbatim from tests/core/test_mutation_gaps.py (issue 16: tests laid out like the package)."""

import math

import mpmath
import numpy as np
import pytest

from suspension_ss.core import kernels
from suspension_ss.core.kernels import foh_convolution, foh_weights, impulse_response
from suspension_ss.errors import InvalidParameterError
from tests.tolerances import round_off

# ---------------------------------------------------------------------------------------------
# references
# ---------------------------------------------------------------------------------------------

def _overdamped_truth(k, c, t, dps=50):
    """h, h', h'' of ``1/(s^2 + c s + k)`` (d = c^2/4 - k > 0) in mpmath at *dps* digits.

    ``h^(p) = (l1^p e^{l1 t} - l2^p e^{l2 t}) / (2 mu)``, ``mu = sqrt(c^2/4 - k)``,
    ``l1,2 = -c/2 +- mu``; k and c are taken as the exact binary values of the floats given.
    """
    with mpmath.workdps(dps):
        s = mpmath.mpf(c) / 2
        mu = mpmath.sqrt(s * s - mpmath.mpf(k))
        l1, l2 = -s + mu, -s - mu
        out = np.empty((3, len(t)))
        for j, x in enumerate(t):
            x = mpmath.mpf(float(x))
            e1, e2 = mpmath.exp(l1 * x), mpmath.exp(l2 * x)
            for p in range(3):
                out[p, j] = float((l1**p * e1 - l2**p * e2) / (2 * mu))
    return out


def _van_loan(k, c, dt):
    """``e^{A dt}``, ``F1 = int_0^dt e^{As} ds`` and ``F2 = int_0^dt e^{As} (dt - s) ds`` by one expm.

    ``exp([[A, I, 0], [0, 0, I], [0, 0, 0]] dt) = [[e^{A dt}, F1, F2], [0, I, dt I], [0, 0, I]]``.
    (In mpmath at 40 digits, from the exact binary values of k, c and dt, so the reference carries no
    round-off of a double-precision, BLAS-dependent expm.)
    """
    with mpmath.workdps(40):
        aug = mpmath.zeros(6, 6)
        aug[0, 1] = 1
        aug[1, 0], aug[1, 1] = -mpmath.mpf(float(k)), -mpmath.mpf(float(c))
        for i in range(2):
            aug[i, 2 + i] = aug[2 + i, 4 + i] = 1
        ex = mpmath.expm(aug * mpmath.mpf(float(dt)))
        ex = np.array([[float(ex[i, j]) for j in range(6)] for i in range(6)])
    return ex[0:2, 0:2], ex[0:2, 2:4], ex[0:2, 4:6]


def _foh_weights_truth(k, c, dt):
    """Q0, Q, Q1 from Van Loan: ``Q0 = F2/dt``, ``Q1 = F1 - F2/dt``, ``Q = Q1 + e^{A dt} Q0``.

    (``int_0^dt e^{As} s ds = dt F1 - F2``; the second half of the hat of Q is
    ``int_dt^{2dt} e^{As} (2 - s/dt) ds = e^{A dt} Q0``.)
    """
    phi, f1, f2 = _van_loan(k, c, dt)
    q0 = f2 / dt
    q1 = f1 - q0
    return q0, q1 + phi @ q0, q1


def _foh_states_truth(k, c, dt, b, u):
    """States (2, T) of ``s' = A s + b u`` (u linear between samples) by the exact FOH step.

    ``s_{n+1} = e^{A dt} s_n + (F1 - F2/dt) b u_n + (F2/dt) b u_{n+1}`` from :func:`_van_loan`.
    """
    phi, f1, f2 = _van_loan(k, c, dt)
    g1 = f2 / dt
    g0 = f1 - g1
    s = np.zeros((2, u.shape[1]))
    for n in range(u.shape[1] - 1):
        s[:, n + 1] = phi @ s[:, n] + g0 @ (b @ u[:, n]) + g1 @ (b @ u[:, n + 1])
    return s


# ---------------------------------------------------------------------------------------------
# core.kernels
# ---------------------------------------------------------------------------------------------

def test_impulse_response_rejects_two_dimensional_stiffness():
    # kills x__modal_parameters__mutmut_12 (k.ndim > 2): a (1, 1) stiffness must be refused
    with pytest.raises(InvalidParameterError, match="stiffness: shape"):
        impulse_response([[1.0]], [[0.0]], [0.0, 1.0])


@pytest.mark.parametrize("zeta", [1.05, 1.15])
def test_impulse_response_slightly_overdamped_branch(zeta):
    # 1 < zeta < 2/sqrt(3): mu <= sigma/2, the branch h' = (e^{l1 t} + e^{l2 t})/2 - sigma h,
    # h'' = -c h' - k h.  No cancellation there (mu/sigma >= 0.3), so every sample agrees with
    # the 50-digit closed form to a few ulp: rtol 1e-13 (measured <= 7e-15) pointwise, with an
    # atol of 1e-15 x peak for the samples near the zero crossing of h' and h''.
    w = 7.0
    k, c = w * w, 2.0 * zeta * w
    assert math.sqrt(0.25 * c * c - k) <= 0.25 * c  # this branch indeed
    t = np.linspace(0.0, 3.0, 61)
    ref = _overdamped_truth(k, c, t)
    got = impulse_response(k, c, t)
    for p in range(3):
        np.testing.assert_allclose(got[p], ref[p], rtol=1e-13, atol=1e-15 * np.max(np.abs(ref[p])))


@pytest.mark.parametrize("zeta", [10.0, 30.0])
def test_impulse_response_strongly_overdamped_large_t(zeta):
    # mu > sigma/2: h^(p) = (l1^p e^{l1 t} - l2^p e^{l2 t})/(2 mu), free of cancellation, so
    # pointwise rtol 1e-13 holds at every t (measured 6e-15).  The cancelling formulas of the
    # other branch lose ~ (2 zeta)^2 in h' and ~ (2 zeta)^4 in h'' (3e-11 in h'' at zeta = 10).
    w = 7.0
    k, c = w * w, 2.0 * zeta * w
    t = np.linspace(0.0, 200.0, 41)
    ref = _overdamped_truth(k, c, t)
    got = impulse_response(k, c, t)
    for p in range(3):
        np.testing.assert_allclose(got[p], ref[p], rtol=1e-13, atol=0.0)


def test_impulse_response_nearly_critical_stiff_mode_uses_cancellation_free_branch():
    # zeta = 1 + 1e-12, w = 1000: mu = 1.4e-3 << sigma, (mu > 0.5/sigma = 5e-4).  The split
    # formula (l1^p e^{l1 t} - l2^p e^{l2 t})/(2 mu) would cancel by sigma/mu ~ 7e5 (error 2.6e-11
    # of the peak); the chosen branch is exact to round-off (1.1e-16 of the peak): atol 1e-14 x peak.
    w = 1000.0
    k, c = w * w, 2.0 * (1.0 + 1e-12) * w
    t = np.linspace(0.0, 0.01, 41)
    ref = _overdamped_truth(k, c, t)
    got = impulse_response(k, c, t)
    for p in range(3):
        np.testing.assert_allclose(got[p], ref[p], rtol=0.0, atol=1e-14 * np.max(np.abs(ref[p])))


def test_foh_weights_chunked_quadrature_matches_van_loan(monkeypatch):
    # _CHUNK = 3 with n_sub = ceil(rate dt / SPAN) = 7 sub-intervals: batches of 3, 3 and 1.
    # Reference: Van Loan's expm in mpmath (see _van_loan), exact to double.  The package's
    # quadrature sums 7 sub-intervals of a GAUSS_POINTS-point rule, each term a few roundings:
    # round_off(7 * GAUSS_POINTS) of max|Q| (tests/tolerances.py).  (Was atol 1e-13 against
    # scipy's double expm, measured 4e-14 = 180 eps -- the reference's error; against mpmath
    # the package is within 2 eps.)  A missing or repeated batch is off by O(|Q|).
    monkeypatch.setattr(kernels, "_CHUNK", 3)
    k = np.array([49.0, 4.0])
    c = np.array([0.7, 0.0])
    dt = 0.5
    rate = 7.0  # |lambda|_max of the first mode ~ sqrt(49) (under-damped)
    assert math.ceil(rate * dt / kernels.SPAN) == 7
    got = foh_weights(k, c, dt)
    for i in range(2):
        ref = _foh_weights_truth(k[i], c[i], dt)
        for g, r in zip(got, ref):
            np.testing.assert_allclose(g[i], r, rtol=0.0,
                                       atol=round_off(7 * kernels.GAUSS_POINTS) * np.max(np.abs(r)))


def test_foh_convolution_last_lag_not_aliased():
    # T = 10 samples, 9 convolution terms: linear convolution needs 2*9 - 1 = 17 FFT points;
    # 16 (= next_fast_len(16)) would wrap the last lag onto lag 0.  An undamped mode keeps
    # h(8 dt) large.  Reference: the exact FOH step by Van Loan expm; both round-off only
    # (~ eps x peak x few): atol 1e-12 x peak.
    k, c, dt = 4.0, 0.0, 0.3
    b = np.array([[0.0], [1.0]])
    rng = np.random.default_rng(11)
    u = rng.standard_normal((1, 10))
    got = foh_convolution([k], [c], dt, b[None], u)[0]
    ref = _foh_states_truth(k, c, dt, b, u)
    np.testing.assert_allclose(got, ref, rtol=0.0, atol=1e-12 * np.max(np.abs(ref)))
