"""ISO 2631-1 weightings and ride-comfort metrics against the standard's tables and closed forms."""

import dataclasses
import math
import pickle

import control
import numpy as np
import pytest

from suspension_ss.analysis import iso2631
from suspension_ss.analysis.iso2631 import (
    ComfortResult,
    WeightingParameters,
    comfort_label,
    evaluate,
    settling_time,
    weighted_signal,
    weighting,
    weighting_factor,
)
from suspension_ss.errors import InvalidParameterError, ParameterTypeError

# ---------------------------------------------------------------- the standard's tables
# ISO 2631-1:1997 Table 3 (principal weightings Wk, Wd, Wf) and Table 4 (additional
# weightings Wc, We, Wj): weighting factor x 1000 at the nominal one-third-octave
# band centres (the tables are the band-limited weightings at the *nominal*
# frequencies).  Transcribed from public copies of the tables: an "ISO2631Analyzer"
# script ("Exact frequency weightings from ISO 2631-1 Tables 3 and 4"), and for Wf
# also a MATLAB script comparing Wf approximations with the table; Wk 0.482 / 1.054 /
# 0.132, Wd 1.011 and Wf 1.006 are the checked values of /work/shared/reference/README.md.
# Two entries of that copy are transcription slips, corrected here:
#   Wd 10 Hz: the copy has 212; a second public copy of Table 3 (a Wk/Wd lookup table
#     "ISO 2631-1 and VDI 2057") has 0.202, and 212 would break the column's smooth
#     1/f fall (253 at 8 Hz, 161 at 12.5 Hz).
#   Wj 4 Hz: the copy has 528, which would make the rising step non-monotonic
#     (524 at 3.15 Hz, 793 at 5 Hz); 628 (one digit) is monotonic.
BANDS = [0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15,
         4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0]
WF_BANDS = [0.02, 0.025, 0.0315, 0.04, 0.05, 0.063, 0.08, 0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4,
            0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0]
TABLES = {
    "Wk": (BANDS, [31.2, 48.6, 79.0, 121, 182, 263, 352, 418, 459, 477, 482, 484, 494, 531, 631, 804,
                   967, 1039, 1054, 1036, 988, 902, 768, 636, 513, 405, 314, 246, 186, 132]),
    "Wd": (BANDS, [62.4, 97.3, 158, 243, 365, 530, 713, 853, 944, 992, 1011, 1008, 968, 890, 776, 642,
                   512, 409, 323, 253, 202, 161, 125, 100, 80.0, 63.2, 49.4, 38.8, 29.5, 21.1]),
    "Wf": (WF_BANDS, [24.2, 37.7, 59.7, 97.1, 157, 267, 461, 695, 895, 1006, 992, 854, 619, 384, 224,
                      116, 53.0, 23.5, 9.98, 3.77, 1.55, 0.64, 0.25, 0.097]),
    "Wc": (BANDS, [62.4, 97.2, 158, 243, 364, 527, 708, 843, 929, 972, 991, 1000, 1007, 1012, 1017,
                   1022, 1024, 1013, 974, 891, 776, 647, 512, 409, 325, 256, 199, 156, 118, 84.4]),
    "We": (BANDS, [62.5, 97.5, 159, 245, 368, 536, 723, 862, 939, 941, 880, 772, 632, 512, 409, 323,
                   253, 202, 160, 125, 100, 80.1, 62.5, 50.0, 39.9, 31.6, 24.7, 19.4, 14.8, 10.5]),
    "Wj": (BANDS, [31.0, 48.3, 78.5, 120, 181, 262, 351, 417, 458, 478, 484, 485, 483, 482, 489, 524,
                   628, 793, 946, 1017, 1030, 1026, 1018, 1012, 1007, 1001, 991, 972, 931, 843]),
}


@pytest.mark.parametrize("name", sorted(TABLES))
def test_weighting_factors_reproduce_the_iso_tables(name):
    f, factor = TABLES[name]
    table = np.array(factor) / 1000.0
    ours = weighting_factor(name, f)
    # Tables give 3 significant figures (2 for Wf's smallest): 1 % covers the rounding.
    np.testing.assert_allclose(ours, table, rtol=0.01)
    small = table < 0.2
    np.testing.assert_allclose(ours[small], table[small], atol=0.002, rtol=0)


@pytest.mark.parametrize(
    "name, f, value",
    [("Wk", 1.0, 0.482), ("Wk", 6.3, 1.054), ("Wk", 80.0, 0.132), ("Wd", 1.0, 1.011), ("Wf", 0.16, 1.006)],
)
def test_checked_reference_values(name, f, value):
    # /work/shared/reference/README.md, "Facts from the field".
    assert weighting_factor(name, f) == pytest.approx(value, abs=6e-4)


@pytest.mark.parametrize("name", list(iso2631.WEIGHTINGS))
def test_transfer_function_is_the_product_of_the_blocks(name):
    W = weighting(name)
    assert isinstance(W, control.TransferFunction)
    assert W.input_labels == ["a"] and W.output_labels == ["a_w"]
    f = np.logspace(-2, 2.5, 40)
    np.testing.assert_allclose(np.abs(W(2j * np.pi * f)), weighting_factor(name, f), rtol=1e-8)


def test_band_limiting_off_leaves_the_weighting_proper():
    # Without the Butterworth band limits Wk -> (f5/f6)^2 = 0.5005 at DC (ISO 2631-1 A.2).
    assert weighting_factor("Wk", 1e-4, band_limiting=False) == pytest.approx((2.37 / 3.35) ** 2, rel=1e-6)
    assert weighting_factor("Wk", 1e-4) < 1e-6
    assert weighting("Wd", band_limiting=False).ninputs == 1


def test_wm_transition_is_a_first_order_lag():
    # Q4 = 0.5 and f3 = f4 make H_t = 1/(1 + s/w3) exactly: with the band limits divided
    # out, |Wm| = 1/sqrt(1 + (f/f3)^2) (ISO 2631-2:2003's "velocity above 5.6 Hz").
    p = iso2631.WEIGHTINGS["Wm"]
    f = np.array([0.5, 5.684, 30.0])
    band = np.abs([(1j * x / p.f1) ** 2 / (1 + 1j * x / (p.f1 * iso2631.Q1) - (x / p.f1) ** 2)
                   / (1 + 1j * x / (p.f2 * iso2631.Q1) - (x / p.f2) ** 2) for x in f])
    np.testing.assert_allclose(weighting_factor("Wm", f) / band, 1 / np.sqrt(1 + (f / p.f3) ** 2), rtol=1e-12)


def test_parameters_are_frozen():
    p = iso2631.WEIGHTINGS["Wk"]
    assert isinstance(p, WeightingParameters) and (p.f1, p.f2, p.f5, p.q6) == (0.4, 100.0, 2.37, 0.91)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.f1 = 1.0


def test_settling_time_from_slowest_pole():
    # Slowest pole: the 0.4 Hz Butterworth high-pass, sigma = 2 pi 0.4 / sqrt 2.
    assert settling_time("Wk") == pytest.approx(math.log(1000) / (2 * math.pi * 0.4 / math.sqrt(2)))
    assert settling_time("Wf") == pytest.approx(math.log(1000) / (2 * math.pi * 0.08 / math.sqrt(2)))


@pytest.mark.parametrize("name", ["Wk", "Wf", "Wm"])
def test_filter_is_the_exact_first_order_hold_response(name):
    # python-control's forced_response integrates the state exactly for an input
    # linearly interpolated between samples, from rest (an independent implementation).
    t = np.arange(0, 2.0, 2e-3)
    u = np.random.default_rng(1).standard_normal(t.size)
    ref = control.forced_response(control.ss(weighting(name)), t, u).y[0]
    np.testing.assert_allclose(weighted_signal(t, u, name), ref, atol=1e-7 * np.max(np.abs(ref)))


# ---------------------------------------------------------------- metrics of a sine


@pytest.mark.parametrize("name, f, dt, settle, keep", [
    ("Wk", 1.0, 1e-3, 5.0, 10.0),
    ("Wk", 6.3, 1e-3, 5.0, 10.0),
    ("Wd", 2.0, 1e-3, 5.0, 10.0),
    ("Wf", 0.16, 1e-2, 25.0, 50.0),
])
def test_sine_metrics(name, f, dt, settle, keep):
    A = 1.7
    t = np.arange(round((settle + keep) / dt)) * dt
    r = evaluate((t, A * np.sin(2 * np.pi * f * t)), weighting=name, settle=settle)
    W = weighting_factor(name, f)
    # `keep` holds a whole number of periods, so the sample means of sin^2 and sin^4
    # are exactly 1/2 and 3/8.  What is left: the start-up transient after `settle`
    # (e^{-sigma settle}: 1.4e-4 for Wk/Wd, 1e-4 for Wf), the first-order hold of a
    # sampled sine (gain sinc^2(f dt), 1 - 1.3e-4 at 6.3 Hz, 1 ms) and its images
    # near the sampling rate (< 1e-4): 1e-3 covers them.
    assert r.duration == pytest.approx(keep)
    assert r.exposure == pytest.approx(settle + keep)
    assert r.a_w == pytest.approx(W * A / math.sqrt(2), rel=1e-3)
    # The VDV is a dose over the whole exposure (issue 17, class 4): its fourth power less the
    # settled part's is the kept part's, |W| A (3 keep / 8)^(1/4), to the same 1e-3.
    aw = weighted_signal(t, A * np.sin(2 * np.pi * f * t), name)
    head = np.sum(aw[:round(settle / dt)] ** 4) * dt
    assert (r.vdv**4 - head) ** 0.25 == pytest.approx(W * A * (3 * keep / 8) ** 0.25, rel=1e-3)
    # Sampled peak misses the true peak by at most 1 - cos(pi f dt) < 2e-4.
    assert r.crest_factor == pytest.approx(math.sqrt(2), rel=1e-3)
    assert r.ratios.vdv == pytest.approx(r.vdv / (r.a_w * r.exposure**0.25), rel=1e-12)
    assert not r.additional_evaluation
    assert r.comfort == comfort_label(r.a_w)


@pytest.mark.parametrize("f", [1.0, 2.0, 6.3])
def test_mtvv_of_a_stationary_sine_is_its_rms(f):
    t = np.arange(15000) * 1e-3
    r = evaluate((t, np.sin(2 * np.pi * f * t)), weighting="Wk", settle=5.0)
    # A 1 s window holds f periods: exact for whole f; otherwise the windowed mean of
    # sin^2 departs from 1/2 by at most 1/(2 w tau), the r.m.s. by half that.
    slack = 0.0 if f == round(f) else 1 / (4 * np.pi * f)
    assert r.a_w * (1 - 1e-3) <= r.mtvv <= r.a_w * (1 + slack + 1e-3)


def test_default_settle_and_partial_periods():
    f, dt = 1.3, 1e-3
    t = np.arange(round(14.0 / dt)) * dt
    r = evaluate((t, np.sin(2 * np.pi * f * t)), weighting="Wk")
    assert r.settle == pytest.approx(settling_time("Wk"))
    T = r.duration
    assert T == pytest.approx(14.0 - math.ceil(r.settle / dt) * dt)
    # Mean of sin^2 over T not a whole number of periods: off 1/2 by <= 1/(2 w T),
    # the r.m.s. by <= 1/(4 w T); plus the 1e-3 start-up residue at the default settle.
    tol = 1 / (4 * np.pi * f * T) + 1e-3
    assert r.a_w == pytest.approx(weighting_factor("Wk", f) / math.sqrt(2), rel=tol)


def test_shock_asks_for_the_additional_methods():
    t = np.arange(12000) * 1e-3
    a = 0.05 * np.sin(2 * np.pi * 4 * t)
    a[8000:8010] += 30.0  # a 10 ms, 30 m/s^2 pulse
    r = evaluate((t, a), settle=4.0)
    assert r.crest_factor > 9 and r.ratios.mtvv > 1.5 and r.additional_evaluation


# ---------------------------------------------------------------- design axis


class _Response:
    """Duck-typed response: .time and .output(name)."""

    def __init__(self, t, outputs):
        self.time = t
        self._outputs = outputs

    def output(self, name):
        return self._outputs[name]


def test_two_design_stack_equals_each_design_alone():
    t = np.arange(9000) * 1e-3
    a = np.vstack([np.sin(2 * np.pi * 5 * t), 0.3 * np.random.default_rng(2).standard_normal(t.size)])
    both = evaluate(_Response(t, {"body_accel": a}))
    assert isinstance(both, ComfortResult) and both.a_w.shape == (2,)
    for i in range(2):
        one = evaluate((t, a[i]))
        for field in ("a_w", "vdv", "mtvv", "crest_factor"):
            assert getattr(both, field)[i] == pytest.approx(getattr(one, field), rel=1e-12)
        assert both.comfort[i] == one.comfort
        assert both.additional_evaluation[i] == one.additional_evaluation
        assert both.ratios.vdv[i] == pytest.approx(one.ratios.vdv, rel=1e-12)
    assert pickle.loads(pickle.dumps(both)).a_w[1] == both.a_w[1]


@pytest.mark.parametrize("a_w, label", [
    (0.0, "not uncomfortable"), (0.3, "not uncomfortable"), (0.315, "a little uncomfortable"),
    (0.55, "fairly uncomfortable"), (0.63, "fairly uncomfortable"), (0.9, "uncomfortable"),
    (1.3, "very uncomfortable"), (2.2, "extremely uncomfortable"),
])
def test_comfort_label_reports_the_more_severe_overlapping_band(a_w, label):
    # ISO 2631-1 Annex C bands; in an overlap (0.5-0.63, 0.8-1, 1.25-1.6, 2-2.5) the more severe.
    assert comfort_label(a_w) == label


# ---------------------------------------------------------------- errors

T_OK = np.arange(6000) * 1e-3
A_OK = np.sin(2 * np.pi * 3 * T_OK)


def test_unknown_weighting_lists_the_valid_ones():
    with pytest.raises(InvalidParameterError, match=r"weighting='Wx'.*'Wk', 'Wd'"):
        evaluate((T_OK, A_OK), weighting="Wx")
    with pytest.raises(InvalidParameterError, match="Wz"):
        weighting("Wz")
    with pytest.raises(ParameterTypeError, match="weighting must be a str"):
        weighting_factor(3, 1.0)


def test_non_uniform_time_is_refused():
    t = T_OK.copy()
    t[100:] += 2e-4
    with pytest.raises(InvalidParameterError, match=r"t must be uniformly spaced.*resample"):
        evaluate((t, A_OK))


def test_non_increasing_time_is_refused():
    t = T_OK.copy()
    t[50] = t[49]
    with pytest.raises(InvalidParameterError, match=r"t must be strictly increasing; t\[50\]"):
        evaluate((t, A_OK))


def test_nan_in_the_record_is_refused():
    a = np.vstack([A_OK, A_OK])
    a[1, 77] = np.nan
    with pytest.raises(InvalidParameterError, match=r"a contains nan .* at index \(1, 77\)"):
        evaluate((T_OK, a))


def test_mismatched_shapes_are_refused():
    with pytest.raises(InvalidParameterError, match=r"a has shape \(5999,\) but t has 6000 samples"):
        evaluate((T_OK, A_OK[:-1]))
    with pytest.raises(InvalidParameterError, match="a has shape"):
        evaluate((T_OK, A_OK[None, None, :]))


def test_output_not_in_the_response_is_refused():
    with pytest.raises(InvalidParameterError, match=r"output='body_acc' is not an output.*output="):
        evaluate(_Response(T_OK, {"body_accel": A_OK}), output="body_acc")
    with pytest.raises(ParameterTypeError, match=r"response must have \.time and \.output"):
        evaluate(np.zeros(3))
    with pytest.raises(ParameterTypeError, match=r"pair \(t, a\)"):
        evaluate((T_OK, A_OK, A_OK))


def test_record_shorter_than_settle_plus_one_second_is_refused():
    t = np.arange(4500) * 1e-3  # 4.5 s < 3.89 s + 1 s
    with pytest.raises(InvalidParameterError, match=r"record is 4\.5 s long.*settle \+ 1 s = 4\.88\d* s"):
        evaluate((t, np.sin(t)))
    with pytest.raises(InvalidParameterError, match="settle must be finite and >= 0"):
        evaluate((T_OK, A_OK), settle=-1.0)
    with pytest.raises(ParameterTypeError, match="settle must be a number"):
        evaluate((T_OK, A_OK), settle="2")


@pytest.mark.parametrize("a", [[[1.0, 2.0], [3.0]], ["x"] * 6000])
def test_ragged_or_non_numeric_record_is_a_typed_error(a):
    # fixed: a ragged record raised numpy's raw ValueError from np.iscomplexobj
    t = np.arange(6000) * 1e-3
    with pytest.raises(ParameterTypeError, match="a must be an array of real numbers"):
        evaluate((t, a))
