"""Fourier decomposition: the paper's Figure 4, closed-form coefficients, quadrature, bad input."""

import math
from fractions import Fraction

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import iv

import suspension_ss as ss
from suspension_ss import InvalidParameterError, ParameterTypeError, UnitError
from suspension_ss.analysis.fourier import (
    FIGURE4_PERIOD,
    FourierSeries,
    figure4_forcing,
    fourier_series,
)

T = np.pi  # the paper's period
W = 2 * np.pi / T


def paper_F(t):
    # Figure 4, written out again: F(t) = 100 (sin(w t)^3 cos(w t))^4 with w = 2 pi / T, T = pi
    return 100 * (np.sin(W * t) ** 3 * np.cos(W * t)) ** 4


def exact_figure4_coefficients(n_max):
    """a_n of 100 sin^12(x) cos^4(x) by binomial expansion, in exact rational arithmetic.

    sin^12 x cos^4 x = (2i)^-12 (e^ix - e^-ix)^12 2^-4 (e^ix + e^-ix)^4 and (2i)^12 = 2^12, so the
    coefficient of e^{imx} is sum C(12,j) (-1)^j C(4,l) / 2^16 over 16 - 2j - 2l = m; it is real and
    symmetric in m, hence a_n = 2 c_n (n >= 1), a_0 = 2 c_0 and every b_n = 0.
    """
    c = {}
    for j in range(13):
        for k in range(5):
            m = 16 - 2 * j - 2 * k
            c[m] = c.get(m, Fraction(0)) + Fraction(math.comb(12, j) * (-1) ** j * math.comb(4, k), 2**16)
    return np.array([float(100 * 2 * c.get(n, 0)) for n in range(n_max + 1)])


def test_figure4_forcing_is_the_paper_formula():
    t = np.linspace(0, 2 * T, 97)
    np.testing.assert_array_equal(figure4_forcing(t), paper_F(t))
    assert FIGURE4_PERIOD == T


def test_figure4_coefficients_exact_and_by_quadrature():
    g = fourier_series(paper_F, T, 20)
    exact = exact_figure4_coefficients(20)
    # FFT with N = 4096 samples is exact for a degree-16 polynomial (aliases sit at n = N - 16):
    # only rounding remains, ~ N eps max|F| / N ~ 1e-15
    np.testing.assert_allclose(g.a, exact, rtol=0, atol=1e-14)
    np.testing.assert_allclose(g.b, 0.0, rtol=0, atol=1e-14)
    # mean = 100 * 11!! 3!! / 16!! = 100 * 10395 * 3 / 10321920 (Wallis-type integral)
    assert g.mean == pytest.approx(100 * 10395 * 3 / 10321920, rel=1e-14)
    # top harmonic: 100 * 2 / 2^16 = 100 / 2^15
    assert g.a[16] == pytest.approx(100 / 2**15, rel=1e-12)
    # the paper's definitions integrated numerically (scipy quad with its cos/sin weight, QAWO;
    # ~1e-14 accurate here, so 1e-12 leaves margin)
    for n in range(21):
        a_n = 2 / T * quad(paper_F, 0, T, weight="cos", wvar=n * W, limit=200)[0]
        b_n = 2 / T * quad(paper_F, 0, T, weight="sin", wvar=n * W, limit=200)[0]
        assert g.a[n] == pytest.approx(a_n, abs=1e-12)
        assert g.b[n] == pytest.approx(b_n, abs=1e-12)


def test_figure4_reconstruction_exact_at_16_and_not_below():
    t = np.linspace(0, 3 * T, 3001)
    f = paper_F(t)
    for n_max in (16, 20):
        # machine precision: the residual is rounding of a 21-term sum of size ~1, ~ few eps
        assert np.max(np.abs(fourier_series(paper_F, T, n_max)(t) - f)) < 1e-13
    for n_max in (15, 12, 8):
        err = np.max(np.abs(fourier_series(paper_F, T, n_max)(t) - f))
        # at least the dropped 16th harmonic, 100 / 2^15 = 3.05e-3: ~0.3 % of max F = 1.112
        assert err >= 100 / 2**15 * (1 - 1e-9)
    # peak at sin^2 = 3/4: 100 (3/4)^6 (1/4)^2; the grid of step 3T/3000 misses it by O(step^2) ~ 1e-4
    assert np.max(f) == pytest.approx(100 * (3 / 4) ** 6 / 16, rel=2e-4)


@pytest.mark.parametrize("phi", [0.0, 0.7, -2.0])
def test_smooth_non_polynomial_signal_bessel_coefficients(phi):
    # exp(cos(x - phi)) = I0(1) + 2 sum I_n(1) cos(n (x - phi))  (Abramowitz & Stegun 9.6.34)
    # so a_n = 2 I_n(1) cos(n phi), b_n = 2 I_n(1) sin(n phi); a0 = 2 I0(1).  Spectral accuracy:
    # aliasing ~ I_N(1) with N = 4096, nothing; rounding ~ 1e-15.
    period = 0.8
    w = 2 * np.pi / period
    g = fourier_series(lambda t: np.exp(np.cos(w * t - phi)), period, 12)
    n = np.arange(13)
    np.testing.assert_allclose(g.a, 2 * iv(n, 1.0) * np.cos(n * phi), rtol=0, atol=1e-14)
    np.testing.assert_allclose(g.b, 2 * iv(n, 1.0) * np.sin(n * phi), rtol=0, atol=1e-14)
    # truncation error of the reconstruction ~ 2 I_13(1) ~ 1e-14 relative to e
    t = np.linspace(0, period, 301)
    np.testing.assert_allclose(g(t), np.exp(np.cos(w * t - phi)), rtol=0, atol=1e-13)


def test_sign_conventions_and_samples():
    period = 2.0
    w = np.pi
    f = lambda t: 3 + 2 * np.cos(w * t) - 5 * np.sin(3 * w * t)
    g = fourier_series(f, period, 4)
    np.testing.assert_allclose(g.a, [6, 2, 0, 0, 0], atol=1e-14)
    np.testing.assert_allclose(g.b, [0, 0, 0, -5, 0], atol=1e-14)
    np.testing.assert_allclose(g.phasors[:4], [3, 2, 0, 5j], atol=1e-14)
    np.testing.assert_allclose(g.amplitudes[:4], [3, 2, 0, 5], atol=1e-14)
    # the same from samples of one period, end point excluded
    t = period * np.arange(64) / 64
    gs = fourier_series(f(t), period, 4)
    np.testing.assert_allclose(gs.a, g.a, atol=1e-14)
    np.testing.assert_allclose(gs.b, g.b, atol=1e-14)
    # a scalar time gives a float, arrays keep their shape; truncation drops terms
    assert isinstance(g(0.25), float)
    assert g(np.zeros((2, 3))).shape == (2, 3)
    assert g.truncate(2).n_max == 2 and g.truncate(2)(0.0) == pytest.approx(5.0)
    # non-vectorised callables and pint periods work
    gm = fourier_series(lambda t: 3 + 2 * math.cos(w * t) - 5 * math.sin(3 * w * t), "2 s", 4, n_samples=64)
    np.testing.assert_allclose(gm.a, g.a, atol=1e-14)
    assert gm.period == 2.0 and g.omega == pytest.approx(np.pi)


def test_not_periodic_is_detected():
    with pytest.raises(InvalidParameterError, match=r"not periodic with period=2 s.*true period"):
        fourier_series(np.sin, 2.0, 5)
    with pytest.raises(InvalidParameterError, match="not periodic"):
        fourier_series(lambda t: t, 1.0, 3)  # a ramp
    # the paper's road bump sin^11(pi x / P) changes sign every P: its period is 2P, not P
    bump = lambda t: np.sin(np.pi * t / 3.0) ** 11
    with pytest.raises(InvalidParameterError, match="period=3 s"):
        fourier_series(bump, 3.0, 20)
    assert fourier_series(bump, 6.0, 20).mean == pytest.approx(0.0, abs=1e-15)
    assert fourier_series(lambda t: np.abs(bump(t)), 3.0, 20).mean > 0
    # asked explicitly, one period of a ramp is decomposed as a sawtooth t = 1/2 - sum sin(2 pi n t)/(n pi)
    saw = fourier_series(lambda t: t, 1.0, 3, check_periodic=False, n_samples=2**16)
    np.testing.assert_allclose(saw.b[1:], -1 / (np.pi * np.arange(1, 4)), rtol=1e-4)  # O(1/N): the jump
    assert saw.mean == pytest.approx(0.5, rel=1e-4)


def test_bad_input():
    with pytest.raises(InvalidParameterError, match=r"period=0.*positive"):
        fourier_series(np.cos, 0.0, 3)
    with pytest.raises(InvalidParameterError, match=r"period=-1.*positive"):
        fourier_series(np.cos, -1.0, 3)
    with pytest.raises(UnitError, match="period"):
        fourier_series(np.cos, "2 m", 3)
    with pytest.raises(InvalidParameterError, match=r"n_max=-1: expected an integer >= 0"):
        fourier_series(np.cos, 2 * np.pi, -1)
    for bad in (2.5, "3", True, None):
        with pytest.raises(ParameterTypeError, match="n_max=.*expected an integer"):
            fourier_series(np.cos, 2 * np.pi, bad)
    assert fourier_series(np.cos, 2 * np.pi, np.int64(3)).n_max == 3
    with pytest.raises(InvalidParameterError, match=r"8 samples per period cannot resolve n_max=4"):
        fourier_series(np.cos, 2 * np.pi, 4, n_samples=8)
    with pytest.raises(InvalidParameterError, match="cannot resolve"):
        fourier_series(np.ones(6), 1.0, 3)
    with pytest.raises(InvalidParameterError, match="must be finite"):
        fourier_series(lambda t: np.where(t > 1.0, np.nan, 1.0), 2 * np.pi, 3)
    with pytest.raises(ParameterTypeError, match="signal"):
        fourier_series("bump", 1.0, 3)
    with pytest.raises(ParameterTypeError, match="could not be evaluated"):
        fourier_series(lambda t: "x", 1.0, 3)
    with pytest.raises(InvalidParameterError, match=r"b\[0\]"):
        FourierSeries([1.0, 0.0], [1.0, 0.0], 1.0)
    with pytest.raises(InvalidParameterError, match="n_max \\+ 1"):
        FourierSeries([1.0, 0.0], [0.0], 1.0)
    with pytest.raises(InvalidParameterError, match="exceeds"):
        fourier_series(np.cos, 2 * np.pi, 3).truncate(4)


def test_public_names():
    assert ss.fourier_series is fourier_series and ss.FourierSeries is FourierSeries


def test_times_with_units_and_complex_signals():
    # G(t) of a quantity used to strip the unit (250 ms read as 250 s): here sin(2 pi t) at 1/4 s = 1
    g = fourier_series(lambda t: np.sin(2 * np.pi * t), 1.0, 3)
    q = ss.unit_registry().Quantity
    assert g(q(250.0, "ms")) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(g(q([0.25, 0.5], "s")), g(np.array([0.25, 0.5])), rtol=0, atol=0)
    with pytest.raises(UnitError, match="t=.*expected a time"):
        g(q(1.0, "m"))
    # a complex signal used to lose its imaginary part silently
    with pytest.raises(ParameterTypeError, match="complex"):
        fourier_series(lambda t: np.exp(2j * np.pi * t), 1.0, 3)
