"""FOH coefficients: fields, memory order, phi - I of slow and long steps, default state.

Moved verbatim from tests/core/test_mutation_gaps.py (issue 16: tests laid out like the package)."""

import math

import mpmath
import numpy as np
import pytest

from suspension_ss.core.foh import FOHCoefficients, foh_coefficients, foh_recursion
from suspension_ss.errors import InvalidParameterError

# ---------------------------------------------------------------------------------------------
# core.foh
# ---------------------------------------------------------------------------------------------

def test_foh_coefficients_normalisation_of_fields():
    # documented: phi, gamma0, gamma1, phi_minus_identity are read-only float64 C arrays; dt a float
    phi = [[[1, 2], [3, 4]]]
    g0 = [[[5, 6], [7, 8]]]
    g1 = [[[9, 10], [11, 12]]]
    delta = [[[0, 2], [3, 3]]]
    co = FOHCoefficients(phi, g0, g1, 1, phi_minus_identity=delta)
    for name, value in (("phi", phi), ("gamma0", g0), ("gamma1", g1), ("phi_minus_identity", delta)):
        arr = getattr(co, name)
        assert isinstance(arr, np.ndarray), name
        assert arr.dtype == np.float64, name
        assert not arr.flags.writeable, name
        assert arr.flags.c_contiguous, name
        np.testing.assert_array_equal(arr, np.array(value, float))
        with pytest.raises(ValueError):
            arr[0, 0, 0] = 1.0
    assert type(co.dt) is float and co.dt == 1.0


def test_foh_coefficients_copies_fortran_input_to_c_order():
    phi = np.asfortranarray(np.arange(8.0).reshape(2, 2, 2))
    assert not phi.flags.c_contiguous
    co = FOHCoefficients(phi, np.asfortranarray(phi + 1), np.asfortranarray(phi + 2), 0.1,
                         phi_minus_identity=np.asfortranarray(phi - 1))
    for name in ("phi", "gamma0", "gamma1", "phi_minus_identity"):
        assert getattr(co, name).flags.c_contiguous, name
    np.testing.assert_array_equal(co.phi, np.arange(8.0).reshape(2, 2, 2))


def test_foh_coefficients_default_phi_minus_identity():
    phi = np.array([[0.5, 0.25], [-0.125, 0.75]])
    co = FOHCoefficients(phi, np.zeros((2, 2)), np.zeros((2, 2)), 0.1)
    np.testing.assert_array_equal(co.phi_minus_identity, [[-0.5, 0.25], [-0.125, -0.25]])  # exact in binary


def test_foh_coefficients_rejects_wrong_trailing_shape():
    z = np.zeros((1, 3, 3))
    with pytest.raises(InvalidParameterError, match="phi: shape"):
        FOHCoefficients(z, z, z, 0.1, phi_minus_identity=z)


def test_phi_minus_identity_of_a_slow_mode():
    # k = 1e-6 (w = 1e-3 rad/s), c = 0, h = 0.01: w h = 1e-5.  e^{hA} - I in closed form:
    # [[cos(wh) - 1, sin(wh)/w], [-w sin(wh), cos(wh) - 1]], cos(wh) - 1 = -2 sin^2(wh/2).
    # Forming e^{hA} - I by subtraction would lose ~8 digits of the diagonal (-5e-11);
    # hA phi1(hA) keeps them: rtol 1e-13 (round-off of a few ulp).
    w, h = 1e-3, 0.01
    co = foh_coefficients([[w * w]], [[0.0]], h)
    d = -2.0 * math.sin(0.5 * w * h) ** 2
    ref = np.array([[d, math.sin(w * h) / w], [-w * math.sin(w * h), d]])
    np.testing.assert_allclose(co.phi_minus_identity[0, 0], ref, rtol=1e-13, atol=0.0)


def _expm_minus_identity_mp(k, c, h, dps=40):
    """``e^{hA} - I`` for ``A = [[0, 1], [-k, -c]]`` by mpmath's expm at *dps* digits."""
    with mpmath.workdps(dps):
        a = mpmath.matrix([[0, 1], [-mpmath.mpf(k), -mpmath.mpf(c)]])
        e = mpmath.expm(a * mpmath.mpf(h)) - mpmath.eye(2)
        return np.array([[float(e[i, j]) for j in range(2)] for i in range(2)])


def test_phi_minus_identity_of_a_long_heavily_damped_step():
    # w = 1000 rad/s, zeta = 2, h = 0.1: h (w + c) = 500 > 1, a long step where phi - I is formed
    # by subtraction (error ~1e-23 of max|phi - I| = 1 here, measured); hA phi1(hA) would carry
    # the expm round-off of phi1 times |hA| ~ 400: 1.7e-12 of the peak.  Reference: mpmath expm
    # at 40 digits; atol 1e-14 x peak.
    k, c, h = 1e6, 4000.0, 0.1
    co = foh_coefficients([[k]], [[c]], h)
    ref = _expm_minus_identity_mp(k, c, h)
    np.testing.assert_allclose(co.phi_minus_identity[0, 0], ref, rtol=0.0, atol=1e-14 * np.max(np.abs(ref)))


def test_foh_recursion_default_state0_is_rest():
    # two designs x two undamped modes (k = 0, 4; 1, 9), unit force from rest on the rate:
    # r = t^2/2 (k = 0) or (1 - cos(w t))/w^2, w-state r' = t or sin(w t)/w.  FOH is exact
    # for a constant input; round-off only (~ eps per step, 20 steps): rtol 1e-12 x peak.
    k = np.array([[0.0, 4.0], [1.0, 9.0]])
    h, n_t = 0.05, 21
    co = foh_coefficients(k, np.zeros_like(k), h)
    b = np.zeros((2, 2, 2, 1))
    b[..., 1, 0] = 1.0
    u = np.ones((1, n_t))
    res = foh_recursion(co, b, u, return_states=True)
    t = h * np.arange(n_t)
    ref = np.empty((2, 2, 2, n_t))
    for d in range(2):
        for i in range(2):
            if k[d, i] == 0:
                ref[d, i] = [t * t / 2, t]
            else:
                w = math.sqrt(k[d, i])
                ref[d, i] = [(1 - np.cos(w * t)) / w**2, np.sin(w * t) / w]
    assert res.final_state.shape == (2, 2, 2)
    np.testing.assert_allclose(res.states, ref, rtol=0, atol=1e-12 * np.max(np.abs(ref)))
    np.testing.assert_allclose(res.final_state, ref[..., -1], rtol=0, atol=1e-12 * np.max(np.abs(ref)))
