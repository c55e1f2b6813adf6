"""``sweep(..., settle=)``: the sweep's time metrics on the window of iso2631.evaluate (issue 17, class 4).

Each design of the stack is checked against the same design simulated alone and evaluated by
:func:`~suspension_ss.iso2631.evaluate` and :func:`~suspension_ss.analysis.ride.road_holding`
(themselves checked against scipy's lsim of the standard's weighting in tests/analysis/test_settle.py).
"""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis import iso2631
from suspension_ss.analysis.ride import road_holding, working_space
from suspension_ss.errors import InvalidParameterError, ParameterTypeError
from suspension_ss.roads import HalfSineBump

SPEED = 4.4704
T = np.arange(0.0, 4.0 + 5e-4, 1e-3)
ROAD = HalfSineBump(0.05, 0.5, start=0.5 * SPEED)  # reached at 0.5 s, inside the old 3.89 s settle
DAMPING = [600.0, 1200.0]
METRICS = ["a_w", "vdv", "mtvv", "crest_factor", "tire_load_rms", "travel_rms", "travel_peak"]

# A stack row and its design alone run the same recursion with the same inputs; the batched kernel may
# order the floating-point sums differently: round-off of a few ulps per step over 4000 steps, ~1e-12.
RTOL = 1e-9


def _car(suspension_damping):
    return ss.QuarterCar.mini_baja().replace(zeta=None, linkage=None, suspension_damping=suspension_damping)


def _alone(c, settle):
    resp = ss.simulate(_car(c).system(), ROAD, speed=SPEED, t=T)
    e = iso2631.evaluate(resp, settle=settle)
    rh = road_holding(resp, settle=settle)
    ws = working_space(resp, "suspension_travel", settle=settle)
    return {"a_w": e.a_w, "vdv": e.vdv, "mtvv": e.mtvv, "crest_factor": e.crest_factor,
            "tire_load_rms": rh.rms_ratio, "travel_rms": ws.rms, "travel_peak": abs(ws.peak)}


@pytest.mark.parametrize("settle", [None, 1.0])
def test_sweep_metrics_equal_each_design_evaluated_alone_with_the_same_settle(settle):
    ds = ss.sweep(_car, {"suspension_damping": DAMPING}, road=ROAD, speed=SPEED, metrics=METRICS,
                  t=T, progress=False, settle=settle)
    assert ds.attrs["settle"] == ("default" if settle is None else settle)
    for i, c in enumerate(DAMPING):
        for name, value in _alone(c, settle).items():
            assert float(ds[name][i]) == pytest.approx(value, rel=RTOL), (name, c)
    # the bump is counted: the default from rest is the whole record, not 3.89 s after a 0.5 s bump
    if settle is None:
        assert float(ds["a_w"][0]) > 0.1


def test_the_sweeps_vdv_is_over_the_whole_record_whatever_the_settle():
    kw = dict(road=ROAD, speed=SPEED, metrics=["a_w", "vdv"], t=T, progress=False)
    whole = ss.sweep(_car, {"suspension_damping": DAMPING}, **kw)
    late = ss.sweep(_car, {"suspension_damping": DAMPING}, settle=1.0, **kw)
    np.testing.assert_array_equal(late["vdv"].values, whole["vdv"].values)
    assert np.all(late["a_w"].values != whole["a_w"].values)


@pytest.mark.parametrize("bad, error, match", [
    (-0.5, InvalidParameterError, r"settle must be finite and >= 0 s, got -0\.5"),
    ("1 s", ParameterTypeError, r"settle must be a number of seconds"),
])
def test_a_bad_settle_is_refused_before_any_design_runs(bad, error, match):
    with pytest.raises(error, match=match):
        ss.sweep(_car, {"suspension_damping": DAMPING}, road=ROAD, speed=SPEED, metrics=["a_w"], t=T,
                 progress=False, settle=bad)


def test_a_settle_with_the_spectral_domain_is_refused_not_ignored():
    with pytest.raises(InvalidParameterError, match=r"settle=1 s with domain='spectral'.*leave settle out"):
        ss.sweep(_car, {"suspension_damping": DAMPING}, road=ss.ISO8608Road("C", seed=1), speed=SPEED,
                 metrics=["a_w"], domain="spectral", progress=False, settle=1.0)


def test_monte_carlo_and_optimize_take_the_same_settle():
    base = ss.QuarterCar.mini_baja().replace(zeta=None, linkage=None)
    kw = dict(tolerances={"suspension_damping": "10%"}, seeds=[0], road_factory=lambda seed: ROAD, speed=SPEED,
              metrics=["a_w", "vdv"], t=T, n=2, progress=False)
    whole = ss.monte_carlo(base.replace, {"suspension_damping": 700.0}, **kw)
    late = ss.monte_carlo(base.replace, {"suspension_damping": 700.0}, settle=1.0, **kw)
    np.testing.assert_array_equal(late.samples["vdv"].values, whole.samples["vdv"].values)  # a dose: unchanged
    # each draw's a_w is that design evaluated alone after the same 1 s
    for value, c in zip(late.samples["a_w"].values.ravel(), late.samples["suspension_damping"].values.ravel()):
        resp = ss.simulate(base.replace(suspension_damping=float(c)).system(), ROAD, speed=SPEED, t=T)
        assert value == pytest.approx(iso2631.evaluate(resp, settle=1.0).a_w, rel=RTOL)
    with pytest.raises(InvalidParameterError, match=r"settle must be finite and >= 0 s"):
        ss.optimize(base.replace, {"suspension_damping": (200.0, 3000.0)}, objective="a_w", road=ROAD,
                    speed=SPEED, t=T, settle=-1.0)
