"""Issue 17, class 7: the ISO 8608 road by inverse FFT, any length at a bounded cost.

The road used to be summed harmonic by harmonic at every distance (cost K x P: a 100 km road
"hung" a 20 s simulation).  It is now one inverse FFT of its lines, cached, and a Gaussian
convolution of 2 SPREAD grid points per distance (a type-2 non-uniform FFT), the same
realisation as the harmonic sum for the same seed.

Error budget (module notes of suspension_ss.roads.iso8608): the Gaussian gridding's error is
below ~2e-13 of ``sum_k A_k`` for the elevation and of ``sum_k 2 pi n_k A_k`` for the slope;
the tolerances below are ``GRID = 1e-12`` of those sums (5x the bound).  The references are
independent: the harmonic sum written out here, with the phase ``2 pi k j / N`` reduced exactly
in integers at the distances ``s = L j / N``, so the reference carries no phase rounding; the
float ``s`` differs from ``L j / N`` by at most ``eps L``, worth ``eps L sum 2 pi n A`` more.
No wall-clock asserts: the cost is checked by counting the FFTs and their size
(benchmarks/bench_iso8608.py times it).
"""

from __future__ import annotations

import pickle
import warnings

import numpy as np
import pytest
import scipy.fft

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, SuspensionWarning
from suspension_ss.roads import ISO8608Road, iso8608_psd
from suspension_ss.roads import iso8608 as iso

GRID = 1e-12
EPS = np.finfo(float).eps


def exact_sum(road, j, n, derivative=False):
    """The harmonic sum at ``s = L j / n`` with the phases reduced in integers (no rounding)."""
    k = np.rint(road.frequencies * road.length).astype(np.int64)
    phase = 2 * np.pi * ((np.outer(j, k) % n) / n) + road.phases
    if derivative:
        return -(np.sin(phase) * (road.amplitudes * 2 * np.pi * road.frequencies)).sum(axis=1)
    return (np.cos(phase) * road.amplitudes).sum(axis=1)


def _scales(road):
    return float(np.sum(road.amplitudes)), float(np.sum(road.amplitudes * 2 * np.pi * road.frequencies))


@pytest.mark.parametrize("kwargs", [dict(road_class="C", length=200.0, seed=3),
                                    dict(road_class="A", length=50.0, seed=1, waviness=2.5),
                                    dict(road_class="E", length=9000.0, seed=5)])
def test_the_realised_psd_line_by_line(kwargs):
    # sampled on a uniform grid over one period (N > 2 k_max), the road's DFT lines are its harmonics:
    # 2 |Y_k| / N = A_k and the realised one-sided PSD (2|Y_k|/N)^2 / 2 / (1/L) = G_d(n_k), exactly for the
    # sum.  Budget: each sample within GRID sum A; the DFT / N of that error is within it too, per line
    road = ISO8608Road(**kwargs)
    length, k = road.length, np.rint(road.frequencies * road.length).astype(int)
    n = int(scipy.fft.next_fast_len(4 * k[-1]))
    y = road.elevation(length * np.arange(n) / n)
    lines = scipy.fft.rfft(y) / n
    amp = 2 * np.abs(lines)
    err = GRID * _scales(road)[0] + EPS * n * np.max(np.abs(y))  # gridding + the FFT's own rounding
    psd = amp[k] ** 2 / 2 * length
    expected = iso8608_psd(k / length, road.road_class, road.waviness)
    np.testing.assert_allclose(psd, expected, rtol=0, atol=float(np.max(2 * 2 * err / road.amplitudes * expected)))
    # the amplitudes are the ISO 8608 formula's, sqrt(2 G_d(n_k) / L) (rounding only)
    np.testing.assert_allclose(road.amplitudes, np.sqrt(2 * expected / length), rtol=4 * EPS)
    # and the phases the seed's; every other line is empty
    np.testing.assert_allclose(np.angle(lines[k] * np.exp(-1j * road.phases)), 0.0, atol=float(np.max(2 * err / road.amplitudes)))
    others = np.setdiff1d(np.arange(lines.size), k)
    assert np.max(amp[others]) <= 2 * err


@pytest.mark.parametrize("length, seed", [(200.0, 1), (9000.0, 2), (1e5, 3)])
def test_the_same_realisation_as_the_harmonic_sum(length, seed):
    # the phases are the seed's draws, as before; the evaluation matches the sum off the FFT grid
    # (n = 100003 is prime: no distance s = L j / n but 0 falls on the FFT grid) and far from the start
    road = ISO8608Road("C", length=length, seed=seed)
    np.testing.assert_array_equal(road.phases, np.random.default_rng(seed).uniform(0, 2 * np.pi, road.phases.size))
    n = 100_003
    j = np.concatenate([np.random.default_rng(seed).integers(0, n, 24), [0, 1, n - 1]])
    s = length * j / n
    scale_y, scale_d = _scales(road)
    atol_y = GRID * scale_y + EPS * length * scale_d
    np.testing.assert_allclose(road.elevation(s), exact_sum(road, j, n), rtol=0, atol=atol_y)
    # the slope: the same budget, one derivative up (eps L times sum (2 pi n)^2 A for the float s)
    atol_d = GRID * scale_d + EPS * length * float(np.sum(road.amplitudes * (2 * np.pi * road.frequencies) ** 2))
    np.testing.assert_allclose(road.slope(s), exact_sum(road, j, n, derivative=True), rtol=0, atol=atol_d)


def test_far_from_the_start_the_road_repeats_exactly():
    # s and s + q L (exact floats: s a multiple of 1/64, q L < 2^24): the period is taken by an exact fmod,
    # so the values agree bit for bit, 20 000 km from the start included
    road = ISO8608Road("C", seed=4)
    s = np.arange(0, 200 * 64, 37) / 64
    for q in (5, 500, 50_000):
        np.testing.assert_array_equal(road.elevation(s + q * 200.0), road.elevation(s))
        np.testing.assert_array_equal(road.slope(s + q * 200.0), road.slope(s))
    np.testing.assert_array_equal(road.elevation(s - 200.0), road.elevation(s))


def test_the_slope_is_the_derivative_of_the_elevation():
    # the rate the tire damper sees is the derivative of the elevation the solver sees: against
    # Richardson-extrapolated differences of the elevation itself (h = 2^-10 m: truncation
    # (4/315) (2 pi n_max h)^6 = 3e-13 of the slope scale; round-off 1.65 GRID sum A / h, 2e-9 of it)
    road = ISO8608Road("D", length=400.0, seed=8)
    s = np.random.default_rng(1).uniform(0, 400, 200)
    numeric = ss.roads.numerical_slope(road.elevation, s, 2.0**-10)
    scale_y, scale_d = _scales(road)
    np.testing.assert_allclose(road.slope(s), numeric, rtol=0,
                               atol=10 * (1.65 * GRID * scale_y / 2.0**-10 + 3e-13 * scale_d))


class _CountFFT:
    def __init__(self, monkeypatch):
        self.sizes = []
        real = scipy.fft.ifft

        def counted(x, *args, **kwargs):
            self.sizes.append(np.size(x))
            return real(x, *args, **kwargs)

        monkeypatch.setattr(iso.scipy.fft, "ifft", counted)


def test_cost_is_one_fft_per_road_linear_in_its_length(monkeypatch):
    count = _CountFFT(monkeypatch)
    road = ISO8608Road("C", length=1e5, seed=1)
    assert count.sizes == []  # nothing synthesised until evaluated (spectral analyses never evaluate it)
    s = np.linspace(0.0, 1e5, 10_000)
    road.elevation(s), road.slope(s), road.elevation(s[:7])
    k = road.frequencies.size
    assert k == int(np.floor(2.83e5) - np.ceil(1.1e3) + 1)
    assert count.sizes == [road.fft_size]  # one FFT, cached for every later evaluation
    assert 2 * k <= road.fft_size <= 2.2 * k + 2  # oversampled twice, rounded up to a fast length
    # the 1e6 m road of the issue: its FFT is 2.2 x its 2.8e6 harmonics, not harmonics x samples
    big = ISO8608Road("C", length=1e6, seed=1)
    assert big.fft_size == scipy.fft.next_fast_len(2 * (big.frequencies.size + big.frequencies.size % 2))
    assert big.fft_size < 6.3e6


def test_a_100_km_road_simulates(monkeypatch):
    # the quoted hang: ISO8608Road("C", length=100e3) driven 20 s.  The road the solver sees is the
    # harmonic sum (budget as above at s <= 400 m: the reference's float phase 2 pi n s rounds to
    # eps 2 pi n_max 400 = 2e-12 rad, times sum A)
    count = _CountFFT(monkeypatch)
    road = ISO8608Road("C", length=100e3, seed=1)
    t = np.arange(0.0, 20.0, 1e-3)
    resp = ss.simulate(ss.QuarterCar.mini_baja().modal(), road, speed=20.0, t=t)
    assert np.all(np.isfinite(resp.output("body")))
    assert len(count.sizes) == 1
    s = 20.0 * t[::997]
    w = 2 * np.pi * road.frequencies
    direct = (np.cos(np.outer(s, w) + road.phases) * road.amplitudes).sum(axis=1)
    scale_y, _ = _scales(road)
    np.testing.assert_allclose(road.elevation(s), direct, rtol=0, atol=GRID * scale_y + 2e-12 * scale_y)


def test_too_long_is_refused_with_the_estimated_cost_and_long_warns(monkeypatch):
    with pytest.raises(InvalidParameterError, match=r"length=1e\+07 m .* more than MAX_HARMONICS .* MB \(estimated"):
        ISO8608Road("C", length=1e7)  # 2.8e7 harmonics: refused before anything is allocated
    monkeypatch.setattr(iso, "WARN_HARMONICS", 1000)  # the mechanism, cheaply: 9 km holds 2.5e4 harmonics
    with pytest.warns(SuspensionWarning, match=r"2\.54e\+04 harmonics.*MB and takes an estimated .* s"):
        ISO8608Road("C", length=9000.0, seed=1)
    monkeypatch.setattr(iso, "_WARN_SECONDS", 1e-6)  # and the evaluation's estimate
    with pytest.warns(SuspensionWarning, match=r"at 10 distances takes an estimated"):
        ISO8608Road("C", seed=1).elevation(np.zeros(10))


def test_defaults_do_not_warn_and_the_9_km_road_realises_its_band():
    # the docs' 9 km road: the nominal variance within ~1 % (n_min L = 99 lines below the first,
    # missing the power g0 n0^2 (1/n_min - 1/n_1) ~ 1 %); its evaluation is as cheap as a short one's
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        road = ISO8608Road("C", length=9000.0, seed=1)
        road.elevation(np.linspace(0, 100, 1001))
    assert road.variance == pytest.approx(road.band_variance, rel=0.012)


def test_a_pickled_road_is_small_and_the_same():
    road = ISO8608Road("C", length=2000.0, seed=6)
    s = np.linspace(0, 50, 101)
    before = road.elevation(s)
    copy = pickle.loads(pickle.dumps(road))
    assert len(pickle.dumps(road)) < 3 * road.phases.nbytes + 4096  # the FFT grid is rebuilt, not shipped
    np.testing.assert_array_equal(copy.elevation(s), before)
    np.testing.assert_array_equal(copy.slope(s), road.slope(s))
