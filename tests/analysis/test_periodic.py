"""Harmonic superposition: the periodic steady state against long simulations and closed forms."""

import control as ct
import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import InvalidParameterError, MechanicalSystem, ParameterTypeError
from suspension_ss.analysis.fourier import figure4_forcing, fourier_series
from suspension_ss.analysis.periodic import periodic_response
from suspension_ss.vehicles.quarter_car import QuarterCar
from suspension_ss.units import to_si

T = np.pi  # the paper's Figure 4 period
W0 = 2.0  # its fundamental, 2 pi / T (rad/s)
SCALE = 1e-3  # use the paper's F (peak 1.11) as a road of peak 1.1 mm


def road(t):
    return SCALE * figure4_forcing(t)


def road_rate(t):
    # d/dt 100 (s^3 c)^4 with s = sin(w t), c = cos(w t): 400 (s^3 c)^3 w (3 s^2 c^2 - s^4)
    s, c = np.sin(W0 * t), np.cos(W0 * t)
    return SCALE * 400 * (s**3 * c) ** 3 * W0 * (3 * s**2 * c**2 - s**4)


@pytest.fixture(scope="module")
def car():
    return QuarterCar.mini_baja().modal()


def settle_time(model, residual=1e-11):
    """Time after which every free mode has decayed below *residual* of its start.

    The free response of mode k decays as exp(-zeta_k w_k t) (zeta < 1) - for the Mini-Baja the
    body mode, zeta w = 0.5 * 8.705 = 4.35 1/s, is the slowest - so after
    t = ln(1/residual) / min(zeta w) = 25.3 / 4.35 = 5.8 s the transient of a simulation started
    from rest is below 1e-11 of the steady state's size: far below the FOH error checked here.
    """
    return np.log(1 / residual) / np.min(model.modal_damping / 2)


def lsim_vs_harmonic(model, dt):
    t0 = settle_time(model)
    t = np.arange(0.0, t0 + T + dt / 2, dt)
    sim = ct.forced_response(model.state_space(road_rate_inputs=True), T=t,
                             U=np.vstack([road(t), road_rate(t)]), squeeze=False)
    ss_resp = periodic_response(model, road, T, t, n_max=20)
    keep = t >= t0
    errors = {}
    for name in model.output_names:
        a = np.asarray(sim.outputs)[list(sim.output_labels).index(name), keep]
        b = ss_resp.outputs[list(ss_resp.output_labels).index(name)][keep]
        errors[name] = np.max(np.abs(a - b)) / np.ptp(b)
    return errors


def foh_bounds(model, dt):
    """Bound on the first-order-hold error of each output, relative to its peak-to-peak.

    forced_response holds the input linear between samples and steps the state exactly, so after
    the transient the only error is the response to the interpolation error e(t) = u - u_lin,
    |e| <= dt^2 / 8 max|u''| (max|u''| <= sum_n (n w0)^2 |c_n|).  At the samples the direct terms
    D u are exact, so the output error is at most ||g_o||_1 max|e|, with g_o the impulse response
    from road to output o without D (its L1 norm by the trapezoid rule over the settling time).
    """
    sys = model.state_space(road_rate_inputs=True)
    series = fourier_series(road, T, 20)
    u_pp = np.sum(series.harmonics**2 * series.amplitudes)
    tt = np.arange(0.0, settle_time(model), 1e-4)
    imp = ct.impulse_response(ct.ss(sys.A, sys.B[:, :1], sys.C, 0), T=tt, squeeze=False)
    l1 = np.trapezoid(np.abs(np.asarray(imp.outputs)[:, 0, :]), tt, axis=1)
    ptp = np.ptp(periodic_response(model, road, T, np.linspace(0, T, 2001)).outputs, axis=1)
    return dict(zip(sys.output_labels, l1 * u_pp * dt**2 / 8 / ptp))


def test_harmonic_steady_state_equals_long_simulation(car):
    # The harmonic steady state against forced_response (first-order hold) started from rest and
    # run until the transient has died away (settle_time: 5.8 s).  What remains is the FOH error:
    # below the bound of foh_bounds (from 3e-5 for body to 2.5e-3 for wheel_accel at dt = 1 ms), and
    # falling as dt^2 (Richardson: halving dt divides it by 4, which no transient or truncation
    # error would do).  The rate-dependent outputs (tire_force, wheel_accel) are simulated with the
    # exact road rate as a second input.
    coarse, fine = lsim_vs_harmonic(car, 2e-3), lsim_vs_harmonic(car, 1e-3)
    bounds = foh_bounds(car, 1e-3)
    assert set(fine) == set(car.output_names) == set(bounds)  # every output, tire_force included
    for name in car.output_names:
        assert fine[name] <= bounds[name], (name, fine[name], bounds[name])
        assert 3.6 <= coarse[name] / fine[name] <= 4.4, (name, coarse[name] / fine[name])
    assert fine["body"] < 1e-5  # the headline number: body motion to 1e-5 of its range at 1 ms


def test_full_state_model_and_named_result(car):
    t = np.linspace(0.0, 2 * T, 400)
    modal = periodic_response(car, road, T, t)
    full = periodic_response(car.full_state_system(), road, T, t)
    np.testing.assert_allclose(full.outputs, modal.outputs, rtol=0, atol=1e-12 * np.abs(modal.outputs).max())
    assert isinstance(modal, ct.TimeResponseData)
    assert list(modal.output_labels) == list(car.output_names)
    assert list(modal.input_labels) == ["road"]
    # the applied input is the series G(t), here F itself (degree 16 <= n_max = 20)
    np.testing.assert_allclose(modal.inputs[0], road(t), rtol=0, atol=1e-16)
    # it is periodic: one period later everything repeats
    later = periodic_response(car, road, T, t + T)
    np.testing.assert_allclose(later.outputs, modal.outputs, rtol=0, atol=1e-12 * np.abs(modal.outputs).max())
    frame = modal.to_pandas()
    assert {"time", "road", "body", "tire_force", "body_accel"} <= set(frame.columns)
    # a FourierSeries may be given instead of the signal
    series = fourier_series(road, T, 20)
    again = periodic_response(car, series, None, t)
    np.testing.assert_allclose(again.outputs, modal.outputs, rtol=0, atol=1e-15)
    # a shorter series is used as it is; a smaller n_max truncates it
    short = periodic_response(car, series.truncate(8), None, t)
    np.testing.assert_allclose(short.outputs, periodic_response(car, series, T, t, n_max=8).outputs, atol=1e-15)
    np.testing.assert_allclose(short.inputs[0], series.truncate(8)(t), atol=1e-16)


@pytest.mark.parametrize("zeta", [0.1, 0.7])
def test_sdof_sine_closed_form(zeta):
    # base excitation y = Y sin(w t): steady state x = Y |T| sin(w t - phi) with the textbook
    # |T| and phase lag phi = atan2(2 zeta r^3, 1 + (4 zeta^2 - 1) r^2) (Inman sec. 2.4)
    m, k, amp = 300.0, 2.0e4, 0.02
    c = 2 * zeta * np.sqrt(k * m)
    sdof = MechanicalSystem(m, k, c, dof_names=["body"], road_inputs={"road": {"stiffness": [k], "damping": [c]}})
    wn = np.sqrt(k / m)
    t = np.linspace(0, 3, 301)
    for r in (0.5, 1.0, 3.0):
        w = r * wn
        resp = periodic_response(sdof, lambda t, w=w: amp * np.sin(w * t), 2 * np.pi / w, t, n_max=3)
        mag = np.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r**2) ** 2 + (2 * zeta * r) ** 2))
        lag = np.arctan2(2 * zeta * r**3, 1 + (4 * zeta**2 - 1) * r**2)
        body = resp.outputs[list(resp.output_labels).index("body")]
        np.testing.assert_allclose(body, amp * mag * np.sin(w * t - lag), rtol=0, atol=1e-14)


def test_road_profile_and_speed(car):
    # a periodic version of the paper's bumps: |sin(pi x / P)|^11, P = 10 ft, 0.3 ft high, at 10 mph
    period, speed, height = to_si("10 ft", "length", "P"), to_si("10 mph", "speed", "v"), to_si("0.3 ft", "length", "A")
    profile = lambda x: height * np.abs(np.sin(np.pi * x / period)) ** 11
    t = np.linspace(0, 2, 201)
    by_distance = periodic_response(car, profile, "10 ft", t, speed="10 mph")
    by_time = periodic_response(car, lambda t: profile(speed * t), period / speed, t)
    np.testing.assert_allclose(by_distance.outputs, by_time.outputs, rtol=0,
                               atol=1e-14 * np.abs(by_time.outputs).max())
    # |sin|^11 is not a trigonometric polynomial: its coefficients fall as n^-12, and at n_max = 20
    # the series reproduces the profile to 5e-12 of its height
    np.testing.assert_allclose(by_distance.inputs[0], profile(speed * t), rtol=0, atol=1e-11 * height)
    # the signed sin^11 changes sign every bump: its period is 2P, and P is refused
    with pytest.raises(InvalidParameterError, match=r"not periodic with period=3.048 m.*x="):
        periodic_response(car, lambda x: np.sin(np.pi * x / period) ** 11, period, t, speed=speed)


def test_several_inputs():
    # a 2-DOF system with two road inputs: a mapping drives both; superposition holds
    k, c = 1.0e4, 200.0
    two = MechanicalSystem(np.diag([50.0, 80.0]), [[2 * k, -k], [-k, 2 * k]], [[c, 0], [0, c]],
                           dof_names=["front", "rear"],
                           road_inputs={"road_f": {"stiffness": {"front": k}, "damping": {"front": c}},
                                        "road_r": {"stiffness": {"rear": k}, "damping": {"rear": c}}})
    model = two.modal(0.2)
    t = np.linspace(0, 1, 50)
    f = lambda t: 0.01 * np.sin(2 * np.pi * 2 * t)
    r = lambda t: 0.01 * np.sin(2 * np.pi * 2 * (t - 0.1))
    both = periodic_response(model, {"road_f": f, "road_r": r}, 0.5, t, n_max=2)
    front = periodic_response(model, f, 0.5, t, n_max=2, input="road_f")
    rear = periodic_response(model, r, 0.5, t, n_max=2, input="road_r")
    np.testing.assert_allclose(both.outputs, front.outputs + rear.outputs, rtol=0, atol=1e-15)
    np.testing.assert_allclose(both.inputs[1], r(t), atol=1e-15)
    assert np.all(front.inputs[1] == 0)
    with pytest.raises(InvalidParameterError, match=r"has inputs \['road_f', 'road_r'\].*input="):
        periodic_response(model, f, 0.5, t)
    with pytest.raises(InvalidParameterError, match="input='road' is not an input"):
        periodic_response(model, f, 0.5, t, input="road")


def test_bad_input(car):
    t = np.linspace(0, 1, 11)
    with pytest.raises(InvalidParameterError, match=r"period=0.*positive"):
        periodic_response(car, road, 0.0, t)
    with pytest.raises(InvalidParameterError, match=r"period=-3.*positive"):
        periodic_response(car, road, -3.0, t)
    with pytest.raises(InvalidParameterError, match=r"n_max=-2"):
        periodic_response(car, road, T, t, n_max=-2)
    with pytest.raises(ParameterTypeError, match=r"n_max=20.0.*integer"):
        periodic_response(car, road, T, t, n_max=20.0)
    with pytest.raises(InvalidParameterError, match=r"not periodic with period=3 s"):
        periodic_response(car, road, 3.0, t)
    with pytest.raises(InvalidParameterError, match=r"speed=0.*positive"):
        periodic_response(car, road, 3.0, t, speed=0.0)
    with pytest.raises(ss.UnitError, match="period"):
        periodic_response(car, road, "3 s", t, speed=5.0)  # a profile's period is a length
    with pytest.raises(InvalidParameterError, match="must be finite"):
        periodic_response(car, road, T, [0.0, np.inf])
    with pytest.raises(InvalidParameterError, match="FourierSeries .* has period"):
        periodic_response(car, fourier_series(road, T, 20), 1.0, t)
    with pytest.raises(ParameterTypeError, match="road profile"):
        periodic_response(car, 0.1, 3.0, t, speed=5.0)
    with pytest.raises(ParameterTypeError, match=r"pass model.modal\(\)"):
        periodic_response(QuarterCar.mini_baja(), road, T, t)
    # a harmonic on an undamped resonance has no steady state
    undamped = QuarterCar.mini_baja().modal(0.0)
    w1 = undamped.natural_frequencies[0]
    with pytest.raises(InvalidParameterError, match="undamped resonance"):
        periodic_response(undamped, lambda t: np.sin(w1 * t), 2 * np.pi / w1, t, n_max=1)


def test_public_name():
    assert ss.periodic_response is periodic_response


def test_times_with_units(car):
    # times in ms used to be stripped to their magnitude (read as seconds): a wrong steady state
    q = ss.unit_registry().Quantity
    t = np.linspace(0.0, 1.0, 11)
    in_s = periodic_response(car, road, T, t)
    in_ms = periodic_response(car, road, T, q(1000 * t, "ms"))
    np.testing.assert_allclose(in_ms.outputs, in_s.outputs, rtol=0, atol=1e-15 * np.abs(in_s.outputs).max())
    np.testing.assert_allclose(in_ms.time, t)
    with pytest.raises(ss.UnitError, match="t=.*expected a time"):
        periodic_response(car, road, T, q(t, "m"))


def test_free_mode_has_no_periodic_steady_state():
    # a free-free pair of masses pushed periodically drifts: the n = 0 term meets the rigid-body mode
    free = ss.MechanicalSystem(np.diag([1.0, 2.0]), [[5.0, -5.0], [-5.0, 5.0]], np.diag([0.1, 0.1]),
                               force_inputs={"F": "x1"})
    with pytest.raises(ss.InvalidParameterError, match="no unique periodic steady state"):
        ss.periodic_response(free.modal(), np.sin, 2 * np.pi, np.linspace(0, 1, 11))
