"""Tests closing the "G" (real test gap) survivors of the mutmut run (issue 11, report section 5).

Modules: suspension_ss.core.form, core.kernels, core.foh and models.modal.  Every value is checked
against an independent reference written out here: a closed form, an mpmath evaluation at 50
digits, or scipy.linalg.expm (Van Loan augmented matrices); never the function against itself.
Where the gap is a documented normalisation (read-only float64 C arrays, a float dt, names), the
flags/dtype/names are the contract and are asserted directly.
"""

import math
import re

import mpmath
import numpy as np
import pytest
import scipy.linalg

import suspension_ss as ss
from suspension_ss.core import kernels
from suspension_ss.core.foh import FOHCoefficients, foh_coefficients, foh_recursion
from suspension_ss.core.form import OutputMatrices, SecondOrderForm, select_outputs, stack_forms, stack_outputs
from suspension_ss.core.kernels import foh_convolution, foh_weights, impulse_response
from suspension_ss.errors import InvalidParameterError
from suspension_ss.models.modal import Rayleigh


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
    """
    aug = np.zeros((6, 6))
    aug[0:2, 0:2] = [[0.0, 1.0], [-k, -c]]
    aug[0:2, 2:4] = aug[2:4, 4:6] = np.eye(2)
    ex = scipy.linalg.expm(aug * dt)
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
    # Reference: Van Loan expm (see _foh_weights_truth).  Both are exact to round-off of
    # ~ |Q| (expm of a 6x6 matrix of norm ~ 25, the k entry): atol 1e-13 x max|Q| (measured
    # 4e-14 x max|Q| on Q[1, 0] of the k = 4 mode); a missing or repeated batch is off by O(|Q|).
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
            np.testing.assert_allclose(g[i], r, rtol=0.0, atol=1e-13 * np.max(np.abs(r)))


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


# ---------------------------------------------------------------------------------------------
# core.form
# ---------------------------------------------------------------------------------------------

def _outputs(names, units, rate):
    o, n = len(names), 2
    rate = np.asarray(rate, float)
    return OutputMatrices(names=tuple(names), units=tuple(units),
                          position=np.arange(o * n, dtype=float).reshape(o, n),
                          velocity=np.ones((o, n)), road=np.zeros((o, rate.shape[-1])),
                          road_rate=rate, force=np.zeros((o, 1)))


def test_stack_of_one_design_equals_the_design():
    mats = {f: np.arange(4.0).reshape(2, 2) + i for i, f in enumerate(
        ("transform", "stiffness", "damping", "road_gain", "road_rate_gain", "force_gain"))}
    form = SecondOrderForm(**mats, modal=True)
    stacked = stack_forms([form])
    assert stacked.modal is True
    for f, value in mats.items():
        np.testing.assert_array_equal(getattr(stacked, f), value[None])
    out = _outputs(("a", "b"), ("m", "N"), [[0.0, 1.0], [0.0, 0.0]])
    so = stack_outputs([out])
    assert so.names == ("a", "b") and so.units == ("m", "N")
    np.testing.assert_array_equal(so.position, out.position[None])
    np.testing.assert_array_equal(so.road_rate, out.road_rate[None])
    # names and units of the first (documented) for a stack of two
    so2 = stack_outputs([out, _outputs(("x", "y"), ("s", "Pa"), [[0.0, 0.0], [0.0, 0.0]])])
    assert so2.names == ("a", "b") and so2.units == ("m", "N")
    assert stack_forms([form, SecondOrderForm(**mats, modal=False)]).modal is True


def test_select_outputs_names_and_units():
    out = _outputs(("a", "b", "c"), ("m", "N", "s"), np.zeros((3, 2)))
    sel = select_outputs(out, [2, 0])
    assert sel.names == ("c", "a") and sel.units == ("s", "m")
    np.testing.assert_array_equal(sel.position, out.position[[2, 0]])


def test_rate_dependent_of_a_two_design_stack_is_the_or_of_the_designs():
    # 3 outputs, 2 road inputs: design 0 has a road-rate term in output 1, design 1 in output 2
    rate0 = np.zeros((3, 2))
    rate0[1, 0] = 5.0
    rate1 = np.zeros((3, 2))
    rate1[2, 1] = -2.0
    first = _outputs(("a", "b", "c"), ("m",) * 3, rate0)
    second = _outputs(("a", "b", "c"), ("m",) * 3, rate1)
    np.testing.assert_array_equal(first.rate_dependent(), [False, True, False])
    np.testing.assert_array_equal(second.rate_dependent(), [False, False, True])
    np.testing.assert_array_equal(stack_outputs([first, second]).rate_dependent(), [False, True, True])


# ---------------------------------------------------------------------------------------------
# models.modal
# ---------------------------------------------------------------------------------------------

def _inman(**kw):
    # Inman: M = diag(9, 1), K = [[27, -3], [-3, 3]] -> w = sqrt(2), 2 rad/s
    return ss.MechanicalSystem([[9.0, 0.0], [0.0, 1.0]], [[27.0, -3.0], [-3.0, 3.0]], name="inman", **kw)


@pytest.mark.parametrize("w1, w2", [(0.0, 5.0), (5.0, 0.0), (-1.0, 5.0), (5.0, -1.0), (2.0, 2.0)])
def test_rayleigh_from_ratios_rejects_bad_frequencies(w1, w2):
    with pytest.raises(InvalidParameterError, match="two different positive frequencies"):
        Rayleigh.from_ratios(0.1, w1, 0.1, w2)


@pytest.mark.parametrize("z1, w1, z2, w2", [(0.05, 0.5, 0.1, 20.0), (0.1, 20.0, 0.05, 0.5)])
def test_rayleigh_from_ratios_below_one_rad_per_s(z1, w1, z2, w2):
    # closed form of zeta_i = alpha/(2 w_i) + beta w_i/2 at two points:
    # alpha = 2 w1 w2 (z1 w2 - z2 w1)/(w2^2 - w1^2), beta = 2 (z2 w2 - z1 w1)/(w2^2 - w1^2)
    ray = Rayleigh.from_ratios(z1, w1, z2, w2)
    alpha = 2 * w1 * w2 * (z1 * w2 - z2 * w1) / (w2**2 - w1**2)
    beta = 2 * (z2 * w2 - z1 * w1) / (w2**2 - w1**2)
    assert ray.alpha == pytest.approx(alpha, rel=1e-13)  # a 2x2 solve: round-off only
    assert ray.beta == pytest.approx(beta, rel=1e-13)
    np.testing.assert_allclose(ray.ratios([w1, w2]), [z1, z2], rtol=1e-13)


def test_damping_source_ratios_and_values():
    model = _inman().modal(zeta=0.1)
    assert model.damping_source == "ratios"
    np.testing.assert_allclose(model.modal_damping, 2 * 0.1 * np.array([math.sqrt(2.0), 2.0]), rtol=1e-14)


def test_modal_model_arrays_are_read_only():
    model = _inman().modal(zeta=0.1)
    for name in ("eigenvalues", "modal_matrix", "mass_inv_sqrt", "modal_damping", "damping_coupling",
                 "mode_shapes"):
        arr = getattr(model, name)
        assert not arr.flags.writeable, name
        with pytest.raises(ValueError):
            arr[(0,) * arr.ndim] = 1.0


def test_modal_model_repr_shows_frequencies_in_hz_and_ratios():
    model = _inman().modal(zeta=0.1)
    text = repr(model)
    hz = re.search(r"natural_frequencies_hz=\[([^\]]*)\]", text)
    zeta = re.search(r"damping_ratios=\[([^\]]*)\]", text)
    assert hz and zeta, text
    # sqrt(2)/(2 pi) = 0.22508, 2/(2 pi) = 0.31831, printed to 4 decimals: half a unit in the last place
    np.testing.assert_allclose([float(v) for v in hz.group(1).split()],
                               [math.sqrt(2) / (2 * math.pi), 1 / math.pi], rtol=0, atol=5e-5)
    np.testing.assert_allclose([float(v) for v in zeta.group(1).split()], [0.1, 0.1], rtol=0, atol=5e-5)
    assert "system='inman'" in text and "damping_source='ratios'" in text


def test_modal_state_space_name():
    assert _inman().modal(zeta=0.1).state_space().name == "inman_modal"
