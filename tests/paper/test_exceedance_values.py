"""exceedance: open intervals and interpolated crossings.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import numpy as np
import pytest

import suspension_ss as ss

# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


# ------------------------------------------------------------ exceedance intervals (mutation gaps)
def test_exceedance_open_intervals_and_interpolated_crossings():
    """Intervals that start at t0 and end at the last sample, and a crossing interpolated linearly."""
    car = ss.QuarterCar.mini_baja()
    t = np.linspace(0.0, 0.5, 501)
    resp = ss.simulate(car.modal(), t=t, v0=[-1.0, 0.0], outputs=["body", "stroke"])
    y = resp.output("body")
    # the body falls from 0: above a limit halfway between its first two samples from t0, and the
    # crossing, on the straight line between those samples, is exactly at dt / 2
    lim = 0.5 * (y[0] + y[1])
    ex = ss.exceedance(resp, "body", lim, upper=True)
    assert ex.output == "body" and ex.upper is True
    assert ex.intervals[0] == pytest.approx((0.0, 0.0005), abs=1e-15)  # linear crossing: exactly dt/2
    # a limit the output never reaches from below: beyond it over the whole record, an open interval
    whole = ss.exceedance(resp, "stroke", -1.0, upper=True)
    assert whole.intervals == ((0.0, 0.5),)
    low = ss.exceedance(resp, "body", 1.0, upper=False)
    assert low.upper is False and low.intervals == ((0.0, 0.5),)
