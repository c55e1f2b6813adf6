"""SimulationResponse.rms and .peak against a sine of known amplitude, for one model and a stack."""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.results import Peak, SimulationResponse

# The trapezoidal rule is exact for a trigonometric polynomial of degree < N over whole periods of N uniform
# steps, so the r.m.s. is A / sqrt(2) to rounding: a sum of ~1e4 squares, gamma_n ~ 1e4 eps ~ 2e-12.
RMS_RTOL = 1e-11


def sine_response(amplitudes, periods=7, per_period=64, stack=False):
    f = 3.0
    t = np.linspace(0.0, periods / f, periods * per_period + 1)
    y = np.array([a * np.sin(2 * np.pi * f * t + 0.3) for a in amplitudes])  # (D, T)
    if stack:
        return SimulationResponse(t, y[:, None, :], single=False, output_labels=["s"], issiso=False), t
    return SimulationResponse(t, y[:1], single=True, output_labels=["s"], issiso=False), t


def test_rms_of_a_sine_over_whole_periods():
    resp, _ = sine_response([2.5])
    assert isinstance(resp.rms("s"), float)
    np.testing.assert_allclose(resp.rms("s"), 2.5 / np.sqrt(2), rtol=RMS_RTOL)


def test_rms_and_peak_over_a_stack():
    amps = [1.0, 2.0, 0.5]
    resp, t = sine_response(amps, stack=True)
    np.testing.assert_allclose(resp.rms("s"), np.array(amps) / np.sqrt(2), rtol=RMS_RTOL)
    peak = resp.peak("s")
    assert isinstance(peak, Peak) and peak.value.shape == (3,)
    # the largest sample of a 64-per-period sine is within 1 - cos(pi / 64) ~ 1.2e-3 of A
    np.testing.assert_allclose(peak.magnitude, amps, rtol=1.3e-3)
    value, time = peak  # unpacks like the (value, time) it always returned
    y = resp.output("s")
    for d in range(3):
        assert value[d] == y[d][np.argmax(np.abs(y[d]))] and time[d] == t[np.argmax(np.abs(y[d]))]


def test_peak_single_is_floats():
    resp, _ = sine_response([-1.5])
    value, time = resp.peak("s")
    assert isinstance(value, float) and isinstance(time, float)
    assert resp.peak("s").magnitude == abs(value)


def test_rms_on_a_simulation_matches_the_definition():
    car = ss.QuarterCar.mini_baja()
    t = np.linspace(0, 2, 2001)
    resp = ss.simulate(car.modal(), ss.paper_road(), speed=5.0, t=t)
    y = resp.output("body")
    expected = np.sqrt(np.trapezoid(y**2, t) / 2.0)
    np.testing.assert_allclose(resp.rms("body"), expected, rtol=1e-14)


def test_rms_errors():
    resp, _ = sine_response([1.0])
    with pytest.raises(ss.InvalidParameterError, match="nope"):
        resp.rms("nope")
    one = SimulationResponse(np.array([0.0]), np.zeros((1, 1, 1)), single=True, output_labels=["s"], issiso=False)
    with pytest.raises(ss.InvalidParameterError, match="two increasing times"):
        one.rms("s")
