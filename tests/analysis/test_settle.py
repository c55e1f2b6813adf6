"""One evaluation window everywhere (issue 17, class 4): a record from rest is evaluated whole.

The ISO 2631 weighting filter starts at rest at ``t[0]``; a simulation from static
equilibrium starts at rest too, so nothing in it is a start-up transient and the
whole record is the event.  The default settle of 3.89 s (``Wk``) threw away a bump
at 0.5 s (VDV 9e-6 instead of 1.8).  The independent value here is the weighted
signal computed by :func:`scipy.signal.lsim` of ISO 2631-1 Annex A's own transfer
function, typed in below from Table A.2 (not from the package), and the fourth-power
integral ``VDV = (sum a_w^4 dt)^(1/4)`` written out.
"""

import math

import numpy as np
import pytest
import scipy.signal

import suspension_ss as ss
from suspension_ss.analysis import iso2631
from suspension_ss.analysis.ride import road_holding, working_space
from suspension_ss.errors import InvalidParameterError, ParameterTypeError
from suspension_ss.roads import HalfSineBump

SPEED = 4.4704  # 10 mph
DT = 1e-3
T = np.arange(0.0, 5.0 + DT / 2, DT)


def _wk_by_the_standard():
    """ISO 2631-1:1997 Annex A, Table A.2 ``Wk``: band limits, a-v transition, upward step (rad/s)."""
    w = [2 * math.pi * f for f in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35)]
    q1, q4, q5, q6 = 1 / math.sqrt(2), 0.63, 0.91, 0.91
    blocks = [([1.0, 0.0, 0.0], [1.0, w[0] / q1, w[0] ** 2]),              # high-pass H_h
              ([w[1] ** 2], [1.0, w[1] / q1, w[1] ** 2]),                   # low-pass H_l
              ([1 / w[2], 1.0], [1 / w[3] ** 2, 1 / (q4 * w[3]), 1.0]),     # transition H_t
              ([1.0, w[4] / q5, w[4] ** 2], [1.0, w[5] / q6, w[5] ** 2])]  # upward step H_s
    num, den = np.array([1.0]), np.array([1.0])
    for b, a in blocks:
        num, den = np.polymul(num, b), np.polymul(den, a)
    return num / den[0], den / den[0]


def _weighted_by_lsim(t, a):
    """``a_w`` by scipy's lsim (linear between samples, the hold the package's filter is exact for)."""
    num, den = _wk_by_the_standard()
    # transcription guard: Table 3 gives Wk = 0.482 at 1 Hz (x1000 = 482, rounded to +-0.0005)
    assert abs(np.polyval(num, 2j * math.pi) / np.polyval(den, 2j * math.pi)) == pytest.approx(0.482, abs=5e-4)
    _, y, _ = scipy.signal.lsim(scipy.signal.tf2ss(num, den), a, t)
    return y


# Both computations are exact for the straight line through the samples; what separates them is
# round-off: eps ~ 2e-16 times the companion realisation's conditioning (~1e4) per step, carried over the
# slowest pole's memory (1 / (sigma dt) ~ 560 steps): ~1e-9 (measured 1e-13).
RTOL = 1e-9


@pytest.fixture(scope="module")
def bump():
    """The Mini-Baja quarter car over a 5 cm, 0.5 m half-sine bump reached at 0.5 s, from rest."""
    car = ss.QuarterCar.mini_baja()
    return ss.simulate(car.modal(), HalfSineBump(0.05, 0.5, start=0.5 * SPEED), speed=SPEED, t=T)


def test_a_bump_at_half_a_second_from_rest_is_evaluated_whole(bump):
    assert bump.starts_at_rest is True
    r = iso2631.evaluate(bump)
    assert r.settle == 0.0 and r.duration == pytest.approx(T.size * DT) and r.exposure == r.duration
    aw = _weighted_by_lsim(T, bump.output("body_accel"))
    assert r.vdv == pytest.approx((np.sum(aw**4) * DT) ** 0.25, rel=RTOL)
    assert r.a_w == pytest.approx(math.sqrt(np.mean(aw**2)), rel=RTOL)
    assert r.crest_factor == pytest.approx(np.max(np.abs(aw)) / math.sqrt(np.mean(aw**2)), rel=RTOL)
    # the quoted case: 1.8 m/s^1.75 (the probe: 1.78), not the 9e-6 of the discarded bump
    assert 1.7 < r.vdv < 1.9


def test_the_vdv_is_a_dose_over_the_whole_exposure_whatever_the_settle(bump):
    whole, late = iso2631.evaluate(bump), iso2631.evaluate(bump, settle=2.0)
    assert late.vdv == whole.vdv  # not shortened by the settle
    aw = _weighted_by_lsim(T, bump.output("body_accel"))
    start = round(2.0 / DT)
    assert late.settle == 2.0 and late.duration == pytest.approx((T.size - start) * DT)
    assert late.a_w == pytest.approx(math.sqrt(np.mean(aw[start:] ** 2)), rel=RTOL)
    # the ratio against the standard's VDV / (a_w T^(1/4)) uses the exposure T the dose is over
    assert late.ratios.vdv == pytest.approx(late.vdv / (late.a_w * (T.size * DT) ** 0.25), rel=1e-12)
    assert late.to_xarray().attrs["exposure"] == pytest.approx(T.size * DT)


def test_a_record_not_at_rest_keeps_the_settling_time():
    car = ss.QuarterCar.mini_baja()
    t = np.arange(0.0, 6.0, DT)
    released = ss.simulate(car.modal(), None, t=t, x0=[0.01, 0.0])  # held 1 cm up, let go at t[0]
    assert released.starts_at_rest is False
    assert iso2631.evaluate(released).settle == pytest.approx(iso2631.settling_time("Wk"))
    road = ss.ISO8608Road("C", length=200.0, seed=0)  # its first elevation is 1 cm: the car is dropped onto it
    assert road.elevation(0.0) != 0.0
    dropped = ss.simulate(car.modal(), road, speed=SPEED, t=t)
    assert dropped.starts_at_rest is False
    assert iso2631.default_settle(dropped) == pytest.approx(iso2631.settling_time("Wk"))
    # a (t, a) pair's history is unknown: the settling time unless it is asked for
    pair = (t, dropped.output("body_accel"))
    assert iso2631.evaluate(pair).settle == pytest.approx(iso2631.settling_time("Wk"))
    assert iso2631.default_settle(pair, "Wf") == pytest.approx(iso2631.settling_time("Wf"))
    assert iso2631.default_settle(pair, settle=0.25) == 0.25
    # the settle asked for wins over the default, in both directions
    assert iso2631.evaluate(dropped, settle=0.0).settle == 0.0


def test_a_pair_from_rest_evaluated_with_settle_zero_equals_the_response(bump):
    pair = iso2631.evaluate((T, bump.output("body_accel")), settle=0.0)
    response = iso2631.evaluate(bump)
    assert (pair.a_w, pair.vdv, pair.mtvv) == (response.a_w, response.vdv, response.mtvv)


def test_the_ride_metrics_honour_the_same_settle(bump):
    y = bump.output("tire_force")
    s = bump.output("stroke")
    start = math.ceil(1.2 / DT - 1e-9)  # the index rule of iso2631.evaluate
    assert iso2631.evaluate(bump, settle=1.2).duration == pytest.approx((T.size - start) * DT)
    rh = road_holding(bump, settle=1.2)
    assert rh.rms == pytest.approx(math.sqrt(np.mean(y[start:] ** 2)), rel=1e-12)
    assert rh.minimum == np.min(y[start:]) and rh.minimum_time >= 1.2
    ws = working_space(bump, settle=1.2)
    assert ws.rms == pytest.approx(math.sqrt(np.mean(s[start:] ** 2)), rel=1e-12)
    assert ws.maximum == np.max(s[start:])
    # default: the whole record (no filter is involved), the same as settle=0
    assert road_holding(bump).rms == road_holding(bump, settle=0.0).rms == pytest.approx(
        math.sqrt(np.mean(y**2)), rel=1e-12)


@pytest.mark.parametrize("bad, error, match", [
    (-1.0, InvalidParameterError, r"settle must be finite and >= 0 s, got -1\.0"),
    (math.inf, InvalidParameterError, r"settle must be finite"),
    ("2 s", ParameterTypeError, r"settle must be a number of seconds or None"),
    (True, ParameterTypeError, r"settle must be a number of seconds or None"),
])
def test_a_bad_settle_is_refused_alike_everywhere(bump, bad, error, match):
    for call in (lambda: iso2631.evaluate(bump, settle=bad), lambda: road_holding(bump, settle=bad),
                 lambda: working_space(bump, settle=bad), lambda: iso2631.default_settle(bump, settle=bad)):
        with pytest.raises(error, match=match):
            call()


def test_a_settle_longer_than_the_record_is_refused_by_the_ride_metrics(bump):
    with pytest.raises(InvalidParameterError, match=r"settle=6 s discards the whole record .*smaller settle="):
        road_holding(bump, settle=6.0)
