"""Review of issue 17, class 4: the sweep's ``settle`` reaches the generic metrics too.

``sweep(..., settle=0.4)`` dropped 0.4 s before ``a_w`` and the ride metrics but computed
``"rms:<output>"`` and ``"peak:<output>"`` over the whole record, silently.  Independent
value: the same response simulated alone, its samples from ``ceil(settle / dt)`` on (the
index rule of ``iso2631.evaluate`` and the ride metrics), the trapezoidal r.m.s. by numpy
and the largest magnitude.  The sweep runs the same simulation (the recursive FOH solver on
the same matrices): round-off only, 1e-12 relative.
"""

import math

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.roads import HalfSineBump

T = np.linspace(0.0, 2.0, 2001)
ROAD = HalfSineBump(0.03, 0.4, 1.0)
HALF = ss.HalfCar.mini_baja()


def _builder(front_distance):
    return HALF.replace(front_distance=front_distance).system()


@pytest.mark.parametrize("settle", [0.4, 1.2])
def test_generic_metrics_honour_settle(settle):
    values = [0.6, 1.3]
    ds = ss.sweep(_builder, {"front_distance": values}, road=ROAD, speed=5.0, t=T, settle=settle,
                  metrics=["rms:pitch", "peak:stroke_front"], progress=False)
    start = math.ceil(settle / (T[1] - T[0]) - 1e-9)
    for fd in values:
        r = ss.simulate(_builder(fd), ROAD, speed=5.0, t=T)
        p, t = r.output("pitch")[start:], T[start:]
        rms = np.sqrt(np.trapezoid(p * p, t) / (t[-1] - t[0]))
        peak = np.max(np.abs(r.output("stroke_front")[start:]))
        assert float(ds["rms:pitch"].sel(front_distance=fd)) == pytest.approx(rms, rel=1e-12)
        assert float(ds["peak:stroke_front"].sel(front_distance=fd)) == pytest.approx(peak, rel=1e-12)
        # and settle changed something: the bump at 1 s is inside both windows, the record's start is not
        assert rms != pytest.approx(r.rms("pitch"), rel=1e-6)


def test_generic_metrics_without_settle_are_the_whole_record():
    ds = ss.sweep(_builder, {"front_distance": [0.9]}, road=ROAD, speed=5.0, t=T,
                  metrics=["rms:pitch", "peak:pitch"], progress=False)
    r = ss.simulate(_builder(0.9), ROAD, speed=5.0, t=T)
    assert float(ds["rms:pitch"][0]) == pytest.approx(r.rms("pitch"), rel=1e-12)
    assert float(ds["peak:pitch"][0]) == pytest.approx(r.peak("pitch").magnitude, rel=1e-12)
