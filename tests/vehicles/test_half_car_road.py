"""One road, both axles, in the time domain: a single profile drives the rear a wheelbase behind the front."""

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, LinearityWarning
from suspension_ss.roads import CosineBump, SineWave, distance_travelled

# a half car with tires and tire dampers (the road rate matters), and its wheelbase
CAR = ss.HalfCar(220, 160, 1.1, 1.3, 16e3, 19e3, 900, 1000, 22, 26, 1.4e5, 1.5e5, 40, 50)
L = CAR.wheelbase
BUMP = CosineBump(0.03, 0.8, start=0.5)


def _quiet(fn, *args, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LinearityWarning)
        return fn(*args, **kw)


def test_road_offsets_of_the_half_car():
    sysm = CAR.system()
    assert dict(sysm.road_offsets) == {"road_front": 0.0, "road_rear": pytest.approx(2.4, rel=1e-15)}
    assert dict(CAR.road_offsets) == dict(sysm.road_offsets)
    # kept by the modal model, replace() and a copy of the system
    assert CAR.modal().system.road_offsets == sysm.road_offsets
    assert sysm.replace(name="copy").road_offsets == sysm.road_offsets


@pytest.mark.parametrize("kind", ["modal", "system"])
@pytest.mark.parametrize("speed", [8.0, lambda t: 4.0 + 3.0 * t])
def test_single_profile_equals_the_shifted_mapping(kind, speed):
    # the definition: input k sees profile.shifted(offset_k); both runs see the same samples, so 1e-12
    model = CAR.modal(0.3) if kind == "modal" else CAR.system()
    t = np.linspace(0.0, 2.0, 2001)
    one = _quiet(ss.simulate, model, BUMP, speed=speed, t=t)
    two = _quiet(ss.simulate, model, {"road_front": BUMP, "road_rear": BUMP.shifted(L)}, speed=speed, t=t)
    assert one.roads["road_rear"].offset == L
    for name in model.output_names + ("road_front_elevation", "road_rear_elevation"):
        a, b = one.output(name), two.output(name)
        assert np.max(np.abs(a - b)) <= 1e-12 * max(np.max(np.abs(b)), 1e-300), name
    np.testing.assert_array_equal(one.input_signals[1], two.input_signals[1])


def test_speed_profile_rear_is_where_the_front_was():
    # v(t) = 4 + 3 t: s(t) = 4 t + 1.5 t^2 (the trapezoidal rule is exact for a linear speed).  The rear
    # at time t meets the road the front met at t' with s(t') = s(t) - L, t' = (-4 + sqrt(16 + 6 (s - L))) / 3:
    # not a constant delay (L / v at the speed of the moment, roughly).
    t = np.linspace(0.0, 2.0, 4001)
    resp = _quiet(ss.simulate, CAR.modal(0.3), BUMP, speed=lambda tt: 4.0 + 3.0 * tt, t=t)
    s, _ = distance_travelled(t, lambda tt: 4.0 + 3.0 * tt)
    np.testing.assert_allclose(s, 4 * t + 1.5 * t**2, rtol=0, atol=1e-12)
    front, rear = resp.output("road_front_elevation"), resp.output("road_rear_elevation")
    inside = s >= L
    t_prime = (-4.0 + np.sqrt(16.0 + 6.0 * (s[inside] - L))) / 3.0
    # the front's samples, linearly interpolated at t': error <= dt^2/8 max|y''(t)|, y'' = y_ss v^2 + y_s a
    dt = t[1] - t[0]
    k = 2 * np.pi / 0.8
    y_tt = 0.5 * 0.03 * (k**2 * 10.0**2 + k * 3.0)  # |y_ss| <= h k^2 / 2, |y_s| <= h k / 2, v <= 10, a = 3
    np.testing.assert_allclose(rear[inside], np.interp(t_prime, t, front), rtol=0, atol=dt**2 / 8 * y_tt)
    # the time lag shrinks as the car speeds up (0.50 s at first, 0.25 s at t = 2 s): no constant delay
    lag = t[inside] - t_prime
    assert np.all(np.diff(lag) < 0) and lag[0] > 1.9 * lag[-1]
    # and the rate is the exact slope at s - L times v(t)
    names, values = resp.input_signals
    rate = values[names.index("road_rear_rate")]
    np.testing.assert_allclose(rate, BUMP.slope(s - L) * (4.0 + 3.0 * t), rtol=0, atol=1e-12)


def test_rear_delay_at_constant_speed_in_samples():
    # at 12 m/s with dt = 1 ms the rear lags 2.4 / 12 = 0.2 s, i.e. exactly 200 samples
    t = np.linspace(0.0, 1.0, 1001)
    resp = _quiet(ss.simulate, CAR.modal(0.3), BUMP, speed=12.0, t=t, outputs=["heave"])
    front, rear = resp.output("road_front_elevation"), resp.output("road_rear_elevation")
    np.testing.assert_allclose(rear[200:], front[:-200], rtol=0, atol=1e-15)


def test_samples_need_a_mapping_and_profiles_a_speed():
    t = np.linspace(0.0, 1.0, 1001)
    with pytest.raises(InvalidParameterError, match=r"pass road as a mapping .*or a road profile \(not samples\)"):
        ss.simulate(CAR.modal(0.3), np.zeros(t.size), t=t)
    with pytest.raises(InvalidParameterError, match="speed=None"):
        ss.simulate(CAR.modal(0.3), BUMP, t=t)


def test_periodic_single_road_equals_the_shifted_mapping_and_a_long_simulation():
    model = CAR.modal(0.3)
    wave = SineWave(0.01, 3.0)  # a sine road, 3 m wavelength: the steady state is one harmonic
    t = np.linspace(10.0, 11.0, 101)
    one = ss.periodic_response(model, wave, 3.0, t, n_max=3, speed=9.0)
    two = ss.periodic_response(model, {"road_front": wave, "road_rear": wave.shifted(L)}, 3.0, t, n_max=3,
                               speed=9.0)
    np.testing.assert_allclose(one.outputs, two.outputs, rtol=0, atol=1e-12 * np.max(np.abs(one.outputs)))
    # independent truth: |H_road| sin(w t + arg H_road) with H_road = H_f + H_r exp(-j w L / v)
    f = 9.0 / 3.0
    h = ss.transmissibility(model, f, "heave", "road", speed=9.0)
    hf, hr = (ss.transmissibility(model, f, "heave", r) for r in ("road_front", "road_rear"))
    assert h == pytest.approx(hf + hr * np.exp(-2j * np.pi * f * L / 9.0), rel=1e-12)
    w = 2 * np.pi * f
    expected = 0.01 * abs(h) * np.sin(w * t + np.angle(h))
    np.testing.assert_allclose(one.outputs[list(one.output_labels).index("heave")], expected, rtol=0, atol=1e-14)
    # the inputs applied are each axle's delayed copy of the road
    np.testing.assert_allclose(one.inputs[1], wave.elevation(9.0 * t - L), rtol=0, atol=1e-15)


def test_bump_train_starting_at_zero_is_not_refused_for_the_rear():
    # a bump train from s = 0 is zero before it, so its shifted copy is not periodic on [0, lambda) ...
    train = ss.roads.SineBumpTrain(0.02, 1.5, power=2)  # sin^2: period 1.5 m
    model = CAR.modal(0.3)
    t = np.linspace(20.0, 21.0, 11)
    single = ss.periodic_response(model, train, 1.5, t, speed=6.0)
    mapping = ss.periodic_response(model, {"road_front": train, "road_rear": train.shifted(L)}, 1.5, t, speed=6.0)
    np.testing.assert_allclose(mapping.outputs, single.outputs, rtol=0, atol=1e-12 * np.max(np.abs(single.outputs)))
    # ... but it is periodic once the rear is on it: the steady state equals a long simulation from rest
    tt = np.arange(0.0, 21.0 + 5e-4, 1e-3)
    sim = _quiet(ss.simulate, model, train, speed=6.0, t=tt, outputs=["heave", "pitch"])
    for name in ("heave", "pitch"):
        a = sim.output(name)[20000::100]
        b = single.outputs[list(single.output_labels).index(name)]
        # FOH at dt = 1 ms on a 4 Hz road: (w dt)^2/12 ~ 5e-5 of the motion; the transient is gone by 20 s
        assert np.max(np.abs(a - b)) < 2e-4 * np.ptp(b), name


def test_periodic_single_road_needs_a_speed():
    model = CAR.modal(0.3)
    with pytest.raises(InvalidParameterError, match="input='road' on .* give speed="):
        ss.periodic_response(model, lambda s: np.sin(s), 2 * np.pi, [0.0], input="road")
    with pytest.raises(InvalidParameterError, match=r"say which one the signal drives .*input='road'"):
        ss.periodic_response(model, lambda t: np.sin(t), 2 * np.pi, [0.0])
    with pytest.raises(InvalidParameterError, match="speed=0"):
        ss.periodic_response(model, lambda s: np.sin(s), 2 * np.pi, [0.0], speed=0.0)


def test_spectral_response_reads_the_offsets():
    road = ss.ISO8608Road("B")
    model = CAR.modal(0.3)
    auto = ss.spectral_response(model, road, speed=10.0, outputs=["heave", "pitch"])
    given = ss.spectral_response(model, road, speed=10.0, wheelbase=L, outputs=["heave", "pitch"])
    np.testing.assert_array_equal(auto.density, given.density)
    # a stack of cars of different wheelbases: each design at its own offsets
    cars = [CAR.replace(rear_distance=b) for b in (1.1, 1.3, 1.6)]
    stack = ss.stack([c.modal(0.3) for c in cars])
    res = ss.spectral_response(stack, road, speed=10.0, outputs=["pitch"])
    for i, c in enumerate(cars):
        alone = ss.spectral_response(c.modal(0.3), road, speed=10.0, outputs=["pitch"])
        assert res.rms("pitch")[i] == pytest.approx(alone.rms("pitch"), rel=1e-12)
