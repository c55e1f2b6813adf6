"""ISO 2631 Wk factor, VDV and RMS against the formula, the table and closed forms.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import math

import numpy as np
import pytest

from suspension_ss.analysis import iso2631

# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


# ------------------------------------------------------- ISO 2631 (m16, m17)
def _wk_by_hand(f):
    """|W_k(j 2 pi f)| from the ISO 2631-1 Table A.2 parameters, block by block."""
    s = 2j * np.pi * np.asarray(f, float)
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * x for x in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    q1, q4, q5, q6 = 1 / math.sqrt(2), 0.63, 0.91, 0.91
    hh = s**2 / (s**2 + w1 / q1 * s + w1**2)
    hl = w2**2 / (s**2 + w2 / q1 * s + w2**2)
    ht = (1 + s / w3) / (1 + s / (q4 * w4) + s**2 / w4**2)
    hs = (1 + s / (q5 * w5) + s**2 / w5**2) / (1 + s / (q6 * w6) + s**2 / w6**2) * (w5 / w6) ** 2
    return np.abs(hh * hl * ht * hs)


def test_wk_weighting_factor_is_the_iso_formula_and_table():
    """Mutant: the band-limiting low-pass with ``w2 Q1`` for ``w2 / Q1`` (m17).

    Independent values: the ISO 2631-1 Annex A formula evaluated here from the
    standard's Table A.2 parameters (rtol 1e-12), and Table 3's printed factor
    at 1 Hz (482 / 1000), to its 3-digit rounding.
    """
    f = np.array([0.1, 0.5, 1.0, 4.0, 8.0, 16.0, 50.0, 80.0, 100.0, 200.0, 400.0])
    np.testing.assert_allclose(iso2631.weighting_factor("Wk", f), _wk_by_hand(f), rtol=1e-12)
    assert iso2631.weighting_factor("Wk", 1.0) * 1000 == pytest.approx(482, abs=0.6)


def test_vdv_and_rms_of_a_weighted_sinusoid():
    """Mutant: the fourth root of VDV as a square root (m16).

    Independent value: for a steady sinusoid ``A sin(2 pi f t)`` the weighted
    signal is ``|W(f)| A sin(.)``, so ``a_w = |W| A / sqrt 2`` and
    ``VDV = |W| A (3 T / 8)^(1/4)`` over ``T``.  Tolerance rtol 2e-3: the
    filter's start-up transient left after the default settling (1e-3 of the
    slowest pole) and the part period at the end of the ~20 s evaluated
    record, at most ``1/(4 w) / (T/2) = 1e-3`` of the mean square and
    ``1.3e-3`` of ``VDV^4`` (measured: 9e-5).
    """
    f0, amp, dt = 4.0, 1.5, 1e-3
    t = np.arange(0.0, 24.0 + dt / 2, dt)
    res = iso2631.evaluate((t, amp * np.sin(2 * np.pi * f0 * t)), weighting="Wk")
    gain = _wk_by_hand(f0)
    assert res.a_w == pytest.approx(gain * amp / math.sqrt(2), rel=2e-3)
    # the VDV is a dose over the whole exposure (issue 17): less the settled head, the evaluated part's
    a_w = iso2631.weighted_signal(t, amp * np.sin(2 * np.pi * f0 * t), "Wk")
    head = np.sum(a_w[:t.size - round(res.duration / dt)] ** 4) * dt
    assert (res.vdv**4 - head) ** 0.25 == pytest.approx(gain * amp * (3 * res.duration / 8) ** 0.25, rel=2e-3)
