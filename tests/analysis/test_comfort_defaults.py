"""Comfort analyses pick the rider's acceleration on either car when no output is named."""

import numpy as np
import pytest

import suspension_ss as ss

T = np.arange(0.0, 6.0, 2e-3)
ROAD = ss.ISO8608Road("C", length=60.0, seed=3)


@pytest.mark.parametrize("car, expected", [(ss.QuarterCar.mini_baja(), "body_accel"),
                                           (ss.HalfCar.mini_baja(), "body_accel_seat")])
def test_default_comfort_output(car, expected):
    model = car.modal()
    resp = ss.simulate(model, ROAD, speed=10.0, t=T, return_states=False)
    by_default = ss.iso2631.evaluate(resp)
    named = ss.iso2631.evaluate(resp, output=expected)
    assert by_default.a_w == named.a_w and by_default.vdv == named.vdv
    # and it is that output's weighted RMS, not another's (the seat differs from the front corner)
    other = "body_accel_front" if expected == "body_accel_seat" else "wheel_accel"
    assert abs(ss.iso2631.evaluate(resp, output=other).a_w - named.a_w) > 0.01 * named.a_w
    spec = ss.spectral_response(model, ROAD, speed=10.0)
    assert spec.weighted_rms() == spec.weighted_rms(expected)
