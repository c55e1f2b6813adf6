"""simulate's time-step rules: FOH input error, Nyquist refusals and warnings.

Moved verbatim from tests/test_hardening_numerics.py (issue 16: tests laid out like the package)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, TimeStepWarning
from suspension_ss.solvers.simulate import foh_input_error

# ------------------------------------------------------------------ 6. the dt rule
def test_foh_input_error_is_one_minus_sinc_squared():
    # sinc(0.1) = sin(0.1 pi) / (0.1 pi)
    assert foh_input_error(0.1) == pytest.approx(1 - (np.sin(0.1 * np.pi) / (0.1 * np.pi)) ** 2, rel=1e-14)
    assert foh_input_error(0.5) == pytest.approx(1 - 4 / np.pi**2, rel=1e-14)


def test_profile_past_nyquist_of_the_wheel_hop_is_refused():
    """dt = 50 ms against the paper car's 11.93 Hz wheel hop: 1.68 steps per period."""
    model = ss.QuarterCar.mini_baja().modal()
    t = np.arange(41) * 0.05
    with pytest.raises(InvalidParameterError, match=r"dt=0.05 s is too coarse: 1.68 steps per period.*"
                                                    r"11.93 Hz.*Nyquist.*dt <= 0.008379 s"):
        ss.simulate(model, ss.paper_road(), speed="10 mph", t=t)


def test_force_function_past_nyquist_is_refused_but_its_samples_only_warn():
    sysm = ss.MechanicalSystem([[1.0]], [[(2 * np.pi * 10) ** 2]], force_inputs={"f": [1.0]})
    model = sysm.modal(0.05)
    t = np.arange(20) * 0.08  # 10 Hz mode, 1.25 steps per period
    with pytest.raises(InvalidParameterError, match="too coarse"):
        ss.simulate(model, t=t, forces={"f": np.sin})
    # the samples are the input (FOH exact at any step): the response is still the exact one
    with pytest.warns(TimeStepWarning, match="cannot show that mode's motion"):
        resp = ss.simulate(model, t=t, forces={"f": np.ones_like(t)}, outputs=["x1"])
    # a unit step force on m x'' + c x' + k x: x = (1 - e^{-zeta w t}(cos wd t + zeta w / wd sin wd t)) / k
    w, zeta = 2 * np.pi * 10, 0.05
    wd = w * np.sqrt(1 - zeta**2)
    exact = (1 - np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta * w / wd * np.sin(wd * t))) / w**2
    np.testing.assert_allclose(resp.output("x1"), exact, rtol=0, atol=1e-12 / w**2)


def test_between_rule_and_nyquist_a_profile_warns_with_its_error():
    model = ss.QuarterCar.mini_baja().modal()
    t = np.arange(201) * 0.02  # f dt = 0.2386 (11.93 Hz): 1 - sinc^2 = 17 %
    with pytest.warns(TimeStepWarning, match=r"is 17 % off at that mode"):
        ss.simulate(model, ss.paper_road(), speed="10 mph", t=t)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        ss.simulate(model, ss.paper_road(), speed="10 mph", t=np.arange(201) * 0.008)


# ------------------------------------------------- the road's own scale, and simulate's arguments
def test_bump_shorter_than_two_samples_is_refused_not_skipped():
    """0.1 m bump at 30 m/s and 5 ms: 0.15 m per step; the old answer was exactly zero."""
    model = ss.QuarterCar.mini_baja().modal()
    bump = ss.roads.HalfSineBump(0.05, 0.1, 0.91)
    assert bump.shortest_wavelength == 0.2  # the half sine's wavelength, 2 x 0.1 m
    with pytest.raises(InvalidParameterError, match=r"moves the tire 0.15 m per step.*\(0.2 m\).*dt <= 0.0006667 s"):
        ss.simulate(model, bump, speed=30.0, t=np.arange(0, 0.4, 0.005))
    with pytest.raises(InvalidParameterError, match="moves the tire"):
        ss.simulate(model, ss.paper_road().shifted(2.0) + bump, speed=30.0, t=np.arange(0, 0.4, 0.005))
    # within a tenth of the wavelength: no warning, and the response is not zero
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        warnings.simplefilter("ignore", ss.LinearityWarning)
        resp = ss.simulate(model, bump, speed=30.0, t=np.arange(0, 0.4, 0.0005))
        fine = ss.simulate(model, bump, speed=30.0, t=np.arange(0, 0.4, 0.000125))
    peak = np.max(np.abs(resp.output("body")))
    assert peak > 1e-4  # the body feels the bump (it read exactly 0 before)
    # and the allowed step is converged: the road error is O(ds^2), 1 - sinc^2(0.015/0.2) = 1.8 % at most
    assert np.max(np.abs(fine.output("body")[::4] - resp.output("body"))) <= 0.02 * peak
