"""Renamed result attributes (issue 18, item 3): the new names, and the old ones with a FutureWarning.

``RoadHolding.airborne_time`` (total time off the ground, the sum of the lift-off durations) was
``lift_off_time``; ``ModalError.rms_difference`` (``rms(y_modal - y_full) / rms(y_full)``, the r.m.s.
of the difference, not a difference of r.m.s.) was ``rms_error``.
"""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis.modal_error import modal_error

# rms of a sum of 2001 squares, computed twice from the same arrays in the same order: bit-identical;
# 1e-12 leaves room for a different summation order
RTOL_SUM = 1e-12


@pytest.fixture(scope="module")
def lifting():
    # the Mini-Baja with its physical dampers on the paper's road at 10 m/s leaves the ground near 0.80 s
    car = ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None, suspension_damping=1588.7)
    t = np.linspace(0.0, 2.0, 2001)
    with pytest.warns(ss.LinearityWarning, match="leaves the ground"):
        return ss.simulate(car.system(), ss.paper_road(10.0), speed=10.0, t=t)


def test_airborne_time_is_the_sum_of_the_lift_offs(lifting):
    rh = ss.road_holding(lifting)
    assert rh.lift_offs  # the case lifts off: the total is not trivially 0
    total = sum(e.end_time - e.start_time for e in rh.lift_offs)
    assert rh.airborne_time == pytest.approx(total, abs=1e-12)
    # it is a duration, not the time of the first lift-off
    assert rh.airborne_time < rh.lift_offs[0].start_time
    ds = rh.to_xarray()
    assert "airborne_time" in ds and "lift_off_time" not in ds and ds["airborne_time"].attrs["units"] == "s"


def test_old_road_holding_name_warns(lifting):
    rh = ss.road_holding(lifting)
    with pytest.warns(FutureWarning, match="renamed airborne_time"):
        assert rh.lift_off_time == rh.airborne_time


def test_rms_difference_is_the_rms_of_the_difference_and_the_old_name_warns():
    err = modal_error(ss.QuarterCar.mini_baja())
    for i, name in enumerate(err.outputs):
        yf, ym = err.response_full[i], err.response_modal[i]
        expected = np.sqrt(np.mean((ym - yf) ** 2)) / np.sqrt(np.mean(yf**2))
        assert err.rms_difference[name] == pytest.approx(expected, rel=RTOL_SUM)
        # not the difference of the two r.m.s. values, which is smaller here by the triangle inequality
        diff_of_rms = abs(np.sqrt(np.mean(ym**2)) - np.sqrt(np.mean(yf**2))) / np.sqrt(np.mean(yf**2))
        assert diff_of_rms <= err.rms_difference[name] + 1e-15
    with pytest.warns(FutureWarning, match="renamed rms_difference"):
        assert dict(err.rms_error) == dict(err.rms_difference)
    assert "rms(diff)/rms(full) %" in err.table() and "rms err %" not in err.table()
    assert "rms_difference" in err.to_xarray()
