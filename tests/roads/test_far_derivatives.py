"""Issue 17, class 3: the slope of a user's callable road is accurate kilometres from the origin.

The old slope was a fourth-order difference with the step ``eps^0.2 |s|``, which grows with the
distance: 14 % off for a 3 m sine at 1 km, 98 % at 10 km, and the tire force 16 % off at 3 km.
The slope is now the complex step where the callable allows it, else Richardson-extrapolated
differences of an absolute step (``roads.numerical_slope``).  Each value below is checked against
the analytic derivative.

Error budgets (eps = 2.2e-16; a wave A sin(k s), k = 2 pi / lambda):

* the reference itself: ``A k cos(k s)`` evaluated in floats has the phase ``k s`` rounded,
  an error ``~ eps k |s|`` in the phase, so ``A k eps k |s|`` in the slope; the callable's
  elevation has the same rounding, which the complex step passes on unchanged: both together
  stay below ``4 A k eps k |s|`` (8e-11 of ``A k`` at 100 km for lambda = 3 m);
* the differences (a callable that refuses complex input): truncation
  ``(4/315) (k h)^6 A k`` (3e-13 of ``A k`` at h = 2^-8 m, lambda = 3 m) and round-off
  ``1.65 delta / h`` with ``delta <= 4 eps (A + A k |s|)``, the elevation's rounding:
  2.6e-8 of ``A k`` at 100 km.  The tolerances below are ten times these sums.
"""

from __future__ import annotations

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, UnitError
from suspension_ss.roads import SLOPE_STEP, CallableProfile, as_profile, numerical_slope

EPS = np.finfo(float).eps
FAR = (1e3, 3e3, 1e4, 1e5)
A, WAVE = 0.01, 3.0
K = 2 * np.pi / WAVE


def sine(s):
    return A * np.sin(K * s)


def real_only(func):
    """*func*, refusing complex input (as np.interp and the math module's functions do)."""
    def wrapped(s):
        if np.iscomplexobj(s):
            raise TypeError("real distances only")
        return func(s)

    return wrapped


real_only_sine = real_only(sine)


def _budget_step(s):
    return 10 * 4 * EPS * A * K * K * np.abs(s) + 1e-15


def _budget_difference(s, h=SLOPE_STEP):
    truncation = 4 / 315 * (K * h) ** 6 * A * K
    roundoff = 1.65 * 4 * EPS * (A + A * K * np.abs(s)) / h
    return 10 * (truncation + roundoff) + _budget_step(s)


@pytest.mark.parametrize("s0", FAR)
def test_sine_slope_far_from_the_origin_by_complex_step(s0):
    s = s0 + np.linspace(0.0, WAVE, 37)  # a whole wave, every phase
    got = as_profile(sine).slope(s)
    np.testing.assert_allclose(got, A * K * np.cos(K * s), rtol=0, atol=_budget_step(s0 + WAVE))


@pytest.mark.parametrize("s0", FAR)
def test_sine_slope_far_from_the_origin_by_differences(s0):
    s = s0 + np.linspace(0.0, WAVE, 37)
    got = as_profile(real_only_sine).slope(s)
    np.testing.assert_allclose(got, A * K * np.cos(K * s), rtol=0, atol=_budget_difference(s0 + WAVE))


def bump(s0, height=0.05, width=0.4):
    """A smooth (Gaussian) bump centred at *s0*, its elevation and exact slope."""
    def y(s):
        return height * np.exp(-(((s - s0) / width) ** 2))

    def dy(s):
        return -2 * (s - s0) / width**2 * y(s)

    return y, dy


@pytest.mark.parametrize("s0", FAR)
@pytest.mark.parametrize("wrap", ["analytic", "real only"])
def test_a_smooth_bump_placed_far_away(s0, wrap):
    y, dy = bump(s0)
    func = y if wrap == "analytic" else real_only(y)
    s = s0 + np.linspace(-1.0, 1.0, 41)
    # budget: the bump's slope scale H / w = 0.125; its phase (s - s0) / w is exact to eps |s| / w, so
    # the elevation's rounding is delta <= 4 eps (H + |s| H / w); the differences' round-off is
    # 1.65 delta / h, their truncation (h / w)^6 H / w ~ 1e-12; ten times the sum
    scale = 0.05 / 0.4
    delta = 4 * EPS * (0.05 + abs(s0 + 1) * scale)
    atol = 10 * (1.65 * delta / SLOPE_STEP + 1e-12 * scale)
    np.testing.assert_allclose(as_profile(func).slope(s), dy(s), rtol=0, atol=atol)


def test_the_tire_force_through_simulate_3_km_from_the_start():
    # The quoted case: a bump 3 km down the road; the tire damper's share of the tire force,
    # c_t y'(s) v, comes from the callable's slope.  Reference: the same road with its exact slope
    # (slope_func), through the same solver on the same grid, so the two differ only by the slope.
    car = ss.QuarterCar.mini_baja()
    s0, v = 3000.0, 100.0
    y, dy = bump(s0, height=0.03, width=1.0)
    t = np.arange(s0 / v - 0.3, s0 / v + 0.3, 1e-3)  # at rest at 29.7 s (y = 0 to 1e-39 m); the bump at 30 s
    exact = ss.simulate(car.modal(), CallableProfile(y, dy), speed=v, t=t).output("tire_force")
    numeric = ss.simulate(car.modal(), CallableProfile(y), speed=v, t=t).output("tire_force")
    # budget: the slope's error (complex step, delta / (H / w) ~ eps s / w ~ 1e-12 relative) times
    # c_t v; the tire force peaks at ~ k_t H ~ 400 N; 1e-9 N is far above the slope's share
    # (c_t v * 1e-12 * 0.03 ~ 3e-10 N) and 1e8 below the old 16 % error
    assert np.max(np.abs(exact)) > 100.0
    np.testing.assert_allclose(numeric, exact, rtol=0, atol=1e-9 * np.max(np.abs(exact)) + 1e-9)
    # the same with a callable that refuses complex input: the differences' error, 1.65 delta / h with
    # delta ~ 4 eps |s| H / w, is 1e-9 of the slope scale; times c_t v ~ 1e4 N s/m: < 1e-5 N
    diff = ss.simulate(car.modal(), CallableProfile(real_only(y)), speed=v, t=t).output("tire_force")
    np.testing.assert_allclose(diff, exact, rtol=0, atol=1e-5)


def test_a_callable_that_is_not_analytic_for_complex_input_falls_back():
    # |s| inside: np.abs of a complex number is real, so the complex step drops d|s|/ds; the check
    # against the differences catches it and the differences are used (budget as above)
    func = lambda s: 1e-6 * np.abs(s) * np.sin(K * s)  # noqa: E731
    s = -1e4 - np.linspace(0.0, WAVE, 13)  # negative distances: d|s|/ds = -1
    exact = 1e-6 * (-np.sin(K * s) + np.abs(s) * K * np.cos(K * s))
    amplitude = 1e-6 * 1e4  # the wave's amplitude there, A_eff
    atol = 10 * (1.65 * 4 * EPS * amplitude * (1 + K * 1e4) / SLOPE_STEP) + 10 * 4 * EPS * amplitude * K * K * 1e4
    np.testing.assert_allclose(as_profile(func).slope(s), exact, rtol=0, atol=atol)
    # the complex step alone would have been wrong by the dropped term, 1e-6 sin(k s)
    wrong = np.imag(func(s + 1e-20j)) / 1e-20
    assert np.max(np.abs(wrong - exact)) > 1e-7


def test_slope_step_sets_the_difference_step_for_a_short_wave():
    # a 5 cm wave (shorter than any a tire follows) refusing complex input: at the default h = 3.9 mm the
    # truncation (4/315) (k h)^6 is 2e-3 of the slope; at slope_step=1e-4 (rounded to 2^-14 m) it is 1e-12
    wave = 0.05
    k = 2 * np.pi / wave
    func = real_only(lambda s: A * np.sin(k * s))
    s = 2e3 + np.linspace(0.0, wave, 17)
    exact = A * k * np.cos(k * s)
    coarse = CallableProfile(func).slope(s)
    fine = CallableProfile(func, slope_step=1e-4)
    assert fine.slope_step == 2.0**-14
    err_coarse = np.max(np.abs(coarse - exact)) / (A * k)
    assert 1e-4 < err_coarse < 10 * 4 / 315 * (k * SLOPE_STEP) ** 6
    # fine: round-off 1.65 * 4 eps (1 + k s) A / h relative to A k; ten times it
    h = 2.0**-14
    np.testing.assert_allclose(fine.slope(s), exact, rtol=0,
                               atol=10 * 1.65 * 4 * EPS * A * (1 + k * 2e3) / h + 1e-12 * A * k)
    np.testing.assert_allclose(numerical_slope(func, s, 1e-4), fine.slope(s), rtol=0, atol=0)
    with pytest.raises(InvalidParameterError, match="slope_step"):
        CallableProfile(func, slope_step=0.0)
    with pytest.raises(UnitError, match="slope_step"):
        CallableProfile(func, slope_step="1 s")


def test_rate_in_time_is_slope_times_speed_far_away():
    # time_signal's rate, y'(s(t)) v, at 10 km: the same complex-step slope (budget as the sine's)
    road = as_profile(sine)
    t = 1e3 + np.linspace(0.0, 0.3, 31)
    _, rate = road.time_signal(t, 10.0)
    s = 10.0 * t
    np.testing.assert_allclose(rate, 10.0 * A * K * np.cos(K * s), rtol=0, atol=10.0 * _budget_step(1e4 + 3))
