"""One road, both axles, in the frequency domain: the exact delayed sum, its zeros, and the Padé model."""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, ParameterTypeError

ASYM = ss.HalfCar(220, 160, 1.1, 1.3, 16e3, 19e3, 900, 1000, 22, 26, 1.4e5, 1.5e5, 40, 50)
# symmetric: a = b and equal axles, so heave and pitch decouple and H_heave,f = H_heave,r, H_pitch,f = -H_pitch,r
SYM = ss.HalfCar(200, 150, 1.2, 1.2, 15e3, 15e3, 800, 800, 20, 20, 1.5e5, 1.5e5, 30, 30)
# a body on its springs with k_f a = k_r b and c_f a = c_r b: decoupled, H_pitch,f = -H_pitch,r
BODY = ss.HalfCar(200, 150, 1.0, 1.5, 15e3, 10e3, 900, 600)


def _models(car):
    return {"modal": car.modal(0.25), "system": car.system()}


@pytest.mark.parametrize("kind", ["modal", "system"])
def test_single_road_is_the_delayed_sum(kind):
    model = _models(ASYM)[kind]
    f = np.linspace(0.0, 30.0, 301)
    v = 7.5
    for output in ("heave", "pitch", "body_accel_seat", "tire_force_rear", "suspension_travel_front"):
        hf = ss.transmissibility(model, f, output, "road_front")
        hr = ss.transmissibility(model, f, output, "road_rear")
        h = ss.transmissibility(model, f, output, "road", speed=v)
        expected = hf + hr * np.exp(-2j * np.pi * f * ASYM.wheelbase / v)
        assert np.max(np.abs(h - expected)) <= 1e-10 * np.max(np.abs(expected)), output
    # frequency_response with speed= adds the input "road" last, equal to transmissibility
    resp = ss.frequency_response(model, 2 * np.pi * f[1:], speed=v)
    assert resp.input_labels[-1] == "road" and resp.input_labels[:2] == ["road_front", "road_rear"]
    np.testing.assert_allclose(resp.frdata[resp.output_labels.index("pitch"), -1],
                               ss.transmissibility(model, f[1:], "pitch", "road", speed=v), rtol=1e-12)
    # without speed= the road column is not there (the inputs are the system's own)
    assert ss.frequency_response(model, [1.0]).input_labels == list(ASYM.system().input_names)


def test_speed_as_a_quantity_and_the_reference_speed():
    model = ASYM.modal(0.25)
    a = ss.transmissibility(model, 2.0, "heave", "road", speed="10 mph")
    b = ss.transmissibility(model, 2.0, "heave", "road", speed=10 * 0.44704)
    c = ss.transmissibility(model, 2.0)  # the defaults: heave over the road at the reference speed, 10 mph
    assert a == b == c
    faster = ASYM.replace(reference_speed="20 m/s").modal(0.25)
    assert ss.transmissibility(faster, 2.0) == ss.transmissibility(model, 2.0, speed=20.0)


@pytest.mark.parametrize("kind", ["modal", "system"])
def test_wheelbase_filtering_zeros(kind):
    # heave of the symmetric car vanishes where 1 + exp(-j w L/v) = 0, f = v (2k+1) / (2L); pitch where
    # 1 - exp(-j w L/v) = 0, f = v k / L.  Relative to the curve's maximum: round-off, 1e-12.
    v, length = 9.0, SYM.wheelbase
    model = _models(SYM)[kind]
    grid = np.linspace(0.05, 25.0, 2000)
    k = np.arange(6)
    for output, zeros in (("heave", v * (2 * k + 1) / (2 * length)), ("pitch", v * (k + 1) / length)):
        top = np.max(np.abs(ss.transmissibility(model, grid, output, speed=v)))
        at = np.abs(ss.transmissibility(model, zeros, output, speed=v))
        assert np.all(at <= 1e-12 * top), (output, at / top)
        # and the other family is no zero: heave is large where pitch vanishes and vice versa
        other = v * (k + 1) / length if output == "heave" else v * (2 * k + 1) / (2 * length)
        assert np.all(np.abs(ss.transmissibility(model, other[:3], output, speed=v)) > 1e-3 * top)
    # the decoupled body (k_f a = k_r b, c_f a = c_r b, no tires): pitch zeros at v k / L
    body = _models(BODY)[kind]
    zeros = v * (k + 1) / BODY.wheelbase
    top = np.max(np.abs(ss.transmissibility(body, grid, "pitch", speed=v)))
    assert np.all(np.abs(ss.transmissibility(body, zeros, "pitch", speed=v)) <= 1e-12 * top)


def test_stack_of_wheelbases():
    cars = [ASYM.replace(front_distance=a) for a in (0.9, 1.1, 1.4)]
    stack = ss.stack([c.modal(0.25) for c in cars])
    f = np.linspace(0.1, 20.0, 200)
    h = ss.transmissibility(stack, f, "pitch", "road", speed=8.0)
    assert h.shape == (3, f.size)
    for i, c in enumerate(cars):
        np.testing.assert_allclose(h[i], ss.transmissibility(c.modal(0.25), f, "pitch", "road", speed=8.0),
                                   rtol=1e-12)
    full = ss.frequency_response(stack, 2 * np.pi * f, speed=8.0)
    np.testing.assert_allclose(full[:, list(stack.output_names).index("pitch"), -1], h, rtol=1e-12)


@pytest.mark.parametrize("order, sections", [(4, None), (2, 3), (6, 1)])
def test_pade_matches_the_exact_delay_within_its_reported_error(order, sections):
    model = ASYM.modal(0.25)
    v = 6.0
    pade = ss.pade_road_model(model, v, order=order, sections=sections)
    lo, hi = pade.band
    assert pade.band == (0.0, pytest.approx(2 * np.max(model.natural_frequencies_hz)))
    assert pade.delays == {"road_front": 0.0, "road_rear": pytest.approx(ASYM.wheelbase / v)}
    if sections is None:
        assert pade.phase_error <= 1e-3
    f = np.linspace(lo, hi, 700)
    h_pade = np.asarray(pade.state_space(2j * np.pi * f))
    names = pade.state_space.output_labels
    for output in ("heave", "pitch", "body_accel_seat"):
        exact = ss.transmissibility(model, f, output, "road", speed=v)
        rear = np.abs(ss.transmissibility(model, f, output, "road_rear"))
        err = np.abs(h_pade[names.index(output), 0] - exact)
        # |P - e^{-jwT}| <= delay_error and |P| = 1: the error is the rear share times it; the slack is the
        # round-off of evaluating the 100-state realisation, 1e-9 of the response
        bound = rear * pade.delay_error + 1e-9 * np.max(np.abs(exact))
        assert np.all(err <= bound), (output, np.max(err / bound))
        # err / |H_rear| is |P - e^{-jwT}| itself: its largest value over the band is the reported one (the
        # grids differ: 700 points here, finer inside), so the report is neither loose nor optimistic
        seen = rear > 1e-6 * np.max(rear)  # where the rear share is above the round-off of err
        assert np.max(err[seen] / rear[seen]) == pytest.approx(pade.delay_error, rel=0.02)
    # |e^{-j e} - 1| = 2 sin(e / 2), up to 2 for an error past pi (one section of order 6 on a long delay)
    assert pade.delay_error == pytest.approx(2 * np.sin(min(pade.phase_error, np.pi) / 2), rel=1e-12)


def test_pade_with_road_rate_keeps_the_tire_force():
    model = ASYM.system()
    pade = ss.pade_road_model(model, 6.0, road_rate_inputs=True)
    assert pade.state_space.input_labels[:2] == ["road", "road_rate"]
    f = np.linspace(0.0, pade.band[1], 400)
    h = np.asarray(pade.state_space(2j * np.pi * f))
    i = pade.state_space.output_labels.index("tire_force_rear")
    got = h[i, 0] + 2j * np.pi * f * h[i, 1]  # the road's rate is j w times the road
    exact = ss.transmissibility(model, f, "tire_force_rear", "road", speed=6.0)
    rear = np.abs(ss.transmissibility(model, f, "tire_force_rear", "road_rear"))
    assert np.all(np.abs(got - exact) <= rear * pade.delay_error + 1e-9 * np.max(np.abs(exact)))
    # the force inputs pass through unchanged
    j = pade.state_space.input_labels.index("pitch_moment")
    np.testing.assert_allclose(h[pade.state_space.output_labels.index("pitch"), j],
                               ss.transmissibility(model, f, "pitch", "pitch_moment"), rtol=1e-9)


def test_delay_errors_are_typed():
    model = ASYM.modal(0.25)
    with pytest.raises(InvalidParameterError, match="speed=0 m/s: the delay d / v .* undefined at zero"):
        ss.transmissibility(model, 1.0, "heave", "road", speed=0.0)
    with pytest.raises(InvalidParameterError, match="speed=-3 m/s"):
        ss.transmissibility(model, 1.0, "heave", "road", speed=-3.0)
    with pytest.raises(InvalidParameterError, match="speed=0 m/s"):
        ss.pade_road_model(model, 0.0)
    with pytest.raises(InvalidParameterError, match="speed=0 m/s"):
        ss.road_delays(model, "0 mph")
    with pytest.raises(ParameterTypeError, match="constant speed"):
        ss.transmissibility(model, 1.0, "heave", "road", speed=lambda t: 5.0 + t)
    bare = ASYM.system().replace(road_offsets={}, default_input=None)
    with pytest.raises(InvalidParameterError, match="input='road' is not an input"):
        ss.transmissibility(bare, 1.0, "heave", "road", speed=5.0)
    with pytest.raises(InvalidParameterError, match="no road_offsets"):
        ss.pade_road_model(bare, 5.0)
    with pytest.raises(InvalidParameterError, match="no road_offsets"):
        ss.road_delays(bare, 5.0)
    ahead = ASYM.system().replace(road_offsets={"road_front": 0.5, "road_rear": -1.9})
    with pytest.raises(InvalidParameterError, match="negative offset is an advance"):
        ss.pade_road_model(ahead, 5.0)
    with pytest.raises(ParameterTypeError, match="ModelStack"):
        ss.pade_road_model(ss.stack([model, model]), 5.0)
    with pytest.raises(InvalidParameterError, match="order=0"):
        ss.pade_road_model(model, 5.0, order=0)
    with pytest.raises(InvalidParameterError, match="expected f_low < f_high"):
        ss.pade_road_model(model, 5.0, band=(3.0, 1.0))
    with pytest.raises(InvalidParameterError, match="needs more than"):
        ss.pade_road_model(model, 0.5, tol=1e-12, order=1)
    # a system without a reference speed needs speed= for the single road
    no_ref = ASYM.system().replace(reference_speed=None)
    with pytest.raises(InvalidParameterError, match="give speed="):
        ss.transmissibility(no_ref, 1.0, "heave", "road")
