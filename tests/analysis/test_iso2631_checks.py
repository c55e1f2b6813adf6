"""ISO 2631 evaluation: which outputs may be weighted, record resolution, flags.

Moved verbatim from tests/test_probe_analysis.py (issue 16: tests laid out like the package)."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
import scipy.integrate
import scipy.optimize
import scipy.special

import suspension_ss as ss
from suspension_ss import iso2631
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, TimeStepWarning

MS, MU, KS, KT, CS = 300.0, 40.0, 20000.0, 200000.0, 1500.0


V = 10.0


ROAD = ss.ISO8608Road("C")


def _car():
    return ss.QuarterCar(MS, MU, KS, KT, CS)


def _half_car():
    return ss.HalfCar(600, 800, 1.2, 1.4, 20000, 22000, 1500, 1500, 40, 40, 200000, 200000)


# ------------------------------------------------------------ 5. weighting a non-acceleration

def test_weighting_a_displacement_is_refused():
    res = ss.spectral_response(_car().modal(), ROAD, speed=V)
    message = r"output='body' is in m, not m/s\^2: frequency weighting Wk applies to accelerations, e\.g\."
    with pytest.raises(InvalidParameterError, match=message):
        res.weighted_rms("body", "Wk")
    t = np.arange(0.0, 6.0, 1e-3)
    resp = ss.simulate(_car().system(), ss.ISO8608Road("C", seed=1), speed=V, t=t)
    with pytest.raises(InvalidParameterError, match=message):
        iso2631.evaluate(resp, "body")
    assert iso2631.evaluate(resp, "body_accel").a_w > 0


def test_rotational_weighting_wants_an_angular_acceleration():
    res = ss.spectral_response(_half_car().modal(), ROAD, speed=V, outputs=["pitch_accel", "heave_accel"])
    assert res.weighted_rms("pitch_accel", "We") > 0
    with pytest.raises(InvalidParameterError, match=r"'pitch_accel' is in rad/s\^2, not m/s\^2"):
        res.weighted_rms("pitch_accel", "Wk")
    with pytest.raises(InvalidParameterError, match=r"'heave_accel' is in m/s\^2, not rad/s\^2"):
        res.weighted_rms("heave_accel", "We")


# ------------------------------------------------------------ 6. coarse records

def _wk_by_hand(f):
    """|Wk(j 2 pi f)| from ISO 2631-1 Table A.2 (band limiting 0.4 / 100 Hz, f3 = f4 = 12.5 Hz, ...)."""
    s = 2j * np.pi * f
    q1 = 1 / math.sqrt(2)
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * x for x in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    hh = s**2 / (s**2 + w1 * s / q1 + w1**2)
    hl = w2**2 / (s**2 + w2 * s / q1 + w2**2)
    ht = (1 + s / w3) / (1 + s / (0.63 * w4) + (s / w4) ** 2)
    hs = (1 + s / (0.91 * w5) + (s / w5) ** 2) / (1 + s / (0.91 * w6) + (s / w6) ** 2) * (w5 / w6) ** 2
    return abs(hh * hl * ht * hs)


def test_record_past_nyquist_of_the_band_limit_is_refused():
    # before: a_w 0.506 for a unit 8 Hz sine at dt = 50 ms, exact |Wk(8)|/sqrt 2 = 0.733
    assert _wk_by_hand(8.0) / math.sqrt(2) == pytest.approx(0.733, abs=1e-3)
    t = np.arange(0.0, 20.0, 0.05)
    a = np.sin(2 * np.pi * 8.0 * t)
    with pytest.raises(InvalidParameterError, match=r"dt=0\.05 s .*f_m=12\.5 Hz.*1/\(2 f_m\) = 0\.04 s"):
        iso2631.evaluate((t, a))
    with pytest.raises(InvalidParameterError, match=r"dt=0\.05 s"):
        iso2631.weighted_signal(t, a)
    # Wf's main band tops out at 0.25 Hz: Nyquist allows up to 1 / 0.5 = 2 s
    t = np.arange(0.0, 400.0, 2.5)
    with pytest.raises(InvalidParameterError, match=r"weighting Wf.*f_m=0\.25 Hz"):
        iso2631.evaluate((t, np.sin(0.1 * t)), weighting="Wf")


def test_coarse_record_warns_and_fine_record_does_not():
    # Wf: the main band tops out at f4 = 0.25 Hz; sinc^2(0.25 dt) < 0.98 from dt = 0.313 s (Nyquist: 0.79 s)
    x = scipy.optimize.brentq(lambda u: np.sinc(u) ** 2 - 0.98, 1e-6, 0.5)
    assert iso2631.coarse_step("Wf") == pytest.approx(x / 0.25, rel=1e-12)
    f, settle, keep = 0.16, 25.0, 50.0  # 8 whole periods kept

    def a_w(dt):
        t = np.arange(round((settle + keep) / dt)) * dt
        return iso2631.evaluate((t, np.sin(2 * np.pi * f * t)), weighting="Wf", settle=settle).a_w

    with pytest.warns(TimeStepWarning, match=r"dt=0\.5 s, coarse for weighting Wf.*f=0\.25 Hz.*dt <= 0\.313 s"):
        coarse = a_w(0.5)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        fine = a_w(0.01)
    # the first-order hold passes the sine at sinc^2(f dt); images near 2 Hz +- f are weighted out
    assert coarse / fine == pytest.approx(np.sinc(f * 0.5) ** 2 / np.sinc(f * 0.01) ** 2, rel=5e-4)


def test_wk_record_at_5_ms_is_silent_and_close_and_at_20_ms_warns():
    # Wk warns past 6.26 ms (2 % lost at 12.5 Hz): 5 ms (used by the sweeps) stays silent
    f = 8.0
    t = np.arange(0.0, 20.0, 5e-3)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        r = iso2631.evaluate((t, np.sin(2 * np.pi * f * t)), settle=5.0)
    assert r.a_w == pytest.approx(_wk_by_hand(f) / math.sqrt(2) * np.sinc(f * 5e-3) ** 2, rel=5e-4)
    t = np.arange(0.0, 20.0, 0.02)  # 2.5 samples per period of 12.5 Hz: warned, and low by sinc^2(0.16)
    with pytest.warns(TimeStepWarning, match=r"dt=0\.02 s, coarse for weighting Wk"):
        r = iso2631.evaluate((t, np.sin(2 * np.pi * f * t)), settle=5.0)
    # the hold passes the sine at sinc^2(f dt) = 0.918; its images near 1/dt - f = 42 Hz, weighted
    # down by Wk, are what is left (measured 1 %): 2 %
    assert r.a_w == pytest.approx(_wk_by_hand(f) / math.sqrt(2) * np.sinc(f * 0.02) ** 2, rel=2e-2)


# ------------------------------------------------------------ 7. bool flags

@pytest.mark.parametrize("call", [
    lambda: iso2631.weighting("Wk", band_limiting="no"),
    lambda: iso2631.weighting_factor("Wk", 1.0, band_limiting=0),
    lambda: ss.spectral_response(_car().modal(), ROAD, speed=V).weighted_rms("body_accel", band_limiting="no"),
])
def test_band_limiting_must_be_a_bool(call):
    with pytest.raises(ParameterTypeError, match=r"band_limiting=('no'|0): expected True or False"):
        call()
