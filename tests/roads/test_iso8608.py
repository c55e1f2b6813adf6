"""ISO 8608 roads: realised band and variances against the PSD integral.

Moved verbatim from tests/test_probe_analysis.py (issue 16: tests laid out like the package)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.optimize
import scipy.special

import suspension_ss as ss

# ------------------------------------------------------------ 9. ISO 8608 realised band and variance

def test_iso8608_realised_band_and_both_variances():
    road = ss.ISO8608Road("C", length=200, seed=3)
    g0, n0, lo, hi, L = 256e-6, 0.1, 0.011, 2.83, 200.0
    k1, k2 = math.ceil(lo * L), math.floor(hi * L)  # 3, 566
    assert road.realised_band == pytest.approx((k1 / L, k2 / L), rel=1e-15)
    assert road.realised_band[0] == pytest.approx(0.015)
    band = g0 * n0**2 * (1 / lo - 1 / hi)
    assert road.band_variance == pytest.approx(band, rel=1e-12)
    # realised: sum_k G(k/L) / L = g0 n0^2 L sum_{k=3}^{566} 1/k^2, the sum by the trigamma function
    tail = np.pi**2 / 6 - 1 - 1 / 4 - scipy.special.polygamma(1, k2 + 1)
    assert road.variance == pytest.approx(g0 * n0**2 * L * tail, rel=1e-12)
    assert 1 - road.variance / road.band_variance == pytest.approx(0.13, abs=0.005)


@pytest.mark.parametrize("w", [1.0, 1.5, 2.5])
def test_iso8608_band_variance_for_any_waviness(w):
    road = ss.ISO8608Road("C", waviness=w, seed=0)
    quad, _ = scipy.integrate.quad(lambda n: 256e-6 * (n / 0.1) ** (-w), 0.011, 2.83, limit=200)
    assert road.band_variance == pytest.approx(quad, rel=1e-9)
