"""Review of issue 20: element inputs that passed the point checks yet were physically wrong.

A :class:`~suspension_ss.DamperCurve` whose interpolant carries a force at zero velocity (a table
not through ``(0, 0)``: every point passive, but the PCHIP / linear extrapolation between or beyond
them is not) made the car at rest on a flat road move by millimetres, silently: the nonlinear model
no longer starts in static equilibrium.  It is refused, typed, naming the force met and the fix.
"""

import warnings

import numpy as np
import pytest

import suspension_ss as ss

CAR = ss.QuarterCar(250.0, 35.0, 2.0e4, 1.8e5, 1500.0, 100.0)


@pytest.mark.parametrize("velocity, force, at_rest", [
    ([0.1, 1.0], [50.0, 100.0], 44.4444),  # rebound only, extrapolated to 0: 50 - 0.1 * 500 / 9
    ([-1.0, -0.1], [-100.0, -50.0], -44.4444),  # bump only
    ([-1.0, 1.0], [-900.0, 1500.0], 300.0),  # asymmetric two-point table: a line through (0, 300)
])
def test_damper_curve_with_a_force_at_rest_is_refused(velocity, force, at_rest):
    with pytest.raises(ss.InvalidParameterError, match=rf"force={at_rest:g} N at velocity=0.*add the point \(0, 0\)"):
        ss.DamperCurve(velocity, force)


def test_damper_curve_through_zero_keeps_the_car_at_rest():
    curve = ss.DamperCurve([-1.0, 0.0, 1.0], [-900.0, 0.0, 1500.0])
    assert curve(0.0) == 0.0
    model = CAR.with_limits(damper=curve)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        resp = ss.simulate(model, t=np.arange(0.0, 0.2, 1e-3))
    # at rest in static equilibrium, no input: nothing moves (round-off of the integrator's zero state)
    assert np.max(np.abs(resp.output("body"))) <= 1e-12
    # a symmetric linear table (no 0 point) passes: its line goes through the origin
    assert ss.DamperCurve([-1.0, 1.0], [-1000.0, 1000.0])(0.0) == pytest.approx(0.0, abs=1e-12)
