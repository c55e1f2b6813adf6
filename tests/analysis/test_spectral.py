"""Random-road spectral response against independent truths.

(a) the stationary covariance of the state-space model (Lyapunov equation),
(b) Monte Carlo time simulation of seeded ISO 8608 roads,
(c) an explicit hand sum of the delayed half-car inputs and the wheelbase-filtering zeros,
(d) typed errors for bad inputs.
"""

import types

import control
import numpy as np
import pytest
import scipy.integrate

import suspension_ss as ss
from suspension_ss.analysis import spectral
from suspension_ss.analysis.spectral import SpectralResponse, spectral_response
from suspension_ss.errors import InvalidParameterError, ParameterTypeError
from suspension_ss.roads import N0, iso8608_psd, iso8608_time_psd

V = 10.0  # m/s
GD0 = ss.roads.CLASSES["C"]  # 256e-6 m^3 at n0 = 0.1 cycles/m

# ---------------------------------------------------------------- (a) Lyapunov
# Road with ISO 8608 waviness w = 2: G_d(n) = G_d0 (n/n0)^-2, so at speed v
#     G_y(f) = G_d(f/v)/v = G_d0 n0^2 v / f^2 =: c / f^2        (one-sided, m^2/Hz).
# The road *velocity* u = y' has the one-sided PSD (2 pi f)^2 G_y(f) = 4 pi^2 c: white.
# White noise with E[u(t) u(t + tau)] = W delta(tau) has the two-sided PSD S(f) = W per Hz
# (the Fourier transform of W delta), i.e. the one-sided G_u = 2 S = 2 W, so
#     W = G_u / 2 = 2 pi^2 c = 2 pi^2 G_d0 n0^2 v.
# For x' = A x + B_u u the stationary covariance solves A P + P A^T + B_u W B_u^T = 0
# (control.lyap(A, Q) solves A X + X A^T + Q = 0) and var(o) = C_o P C_o^T when o has no
# direct term in u.
#
# Road velocity as the input: the model reads x' = A x + B y, o = C x + D y.  With the
# deviation from the static equilibrium of the current road height, x~ = x + A^-1 B y,
#     x~' = A x~ + A^-1 B u,     o = C x~ + H(0) y,     H(0) = D - C A^-1 B.
# Outputs with H(0) = 0 (suspension travel, tire deflection, body velocity and acceleration)
# are o = C x~: a stable system driven by white u with B_u = A^-1 B, and their variance over
# the whole band 0 < f < inf is finite.  The spectral integral approaches it as the band
# widens: near 0 the integrand tends to |H'(0)|^2 (2 pi)^2 c (missing power ~ f_min), at
# infinity to |H(inf)|^2 c / f^2 (missing power ~ 1/f_max); with f = 1e-11 .. 1e11 Hz both
# tails are below 1e-10 relative.
#
# Body displacement (H(0) = 1) follows the road height, whose variance integral c/f^2 diverges
# at f -> 0; the shock stroke (H(0) = 0: the A-arm pivots on the body, erratum 8) is checked with
# it.  Both are checked on the
# Ornstein-Uhlenbeck road G_d(n) = G_d0 n0^2 / (n^2 + a^2) (the ISO shape above n = a, flat
# below), a callable PSD: y' = -alpha y + u with alpha = 2 pi a v has the one-sided PSD
# 2 W / ((2 pi f)^2 + alpha^2) = G_d0 n0^2 v / (f^2 + (a v)^2) = G_d(f/v)/v for the same W, so
# the augmented state [x, y] has A_a = [[A, B], [0, -alpha]], B_a = [0; 1], C_a = [C, D].

WIDE = (1e-12, 1e10)  # cycles/m: f = 1e-11 .. 1e11 Hz at 10 m/s
WIDE_POINTS = 40001  # ~830 points per decade: the 12 Hz wheel hop (zeta 0.15) gets ~100
INTENSITY = 2 * np.pi**2 * GD0 * N0**2 * V  # W of the white road velocity, (m/s)^2 s
OU_A = 0.05  # cycles/m


def _iso_psd(n):
    return GD0 * (n / N0) ** -2.0


def _ou_psd(n):
    return GD0 * N0**2 / (n**2 + OU_A**2)


def _matrices(model):
    sys = model.state_space()
    return [np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D)], list(sys.output_labels)


def _lyapunov_white_velocity(model, outputs):
    """Stationary RMS of outputs with H(0) = 0 for a white road velocity (see above)."""
    (a, b, c, d), labels = _matrices(model)
    b_u = np.linalg.solve(a, b)
    p = control.lyap(a, INTENSITY * b_u @ b_u.T)
    rms = {}
    for name in outputs:
        i = labels.index(name)
        static = d[i] - c[i] @ b_u
        assert np.allclose(static, 0.0, atol=1e-9), f"{name} has H(0) = {static}"
        rms[name] = float(np.sqrt(c[i] @ p @ c[i]))
    return rms


def _lyapunov_ou(model, outputs):
    """Stationary RMS on the Ornstein-Uhlenbeck road (see above)."""
    (a, b, c, d), labels = _matrices(model)
    n = a.shape[0]
    alpha = 2 * np.pi * OU_A * V
    a_a = np.block([[a, b], [np.zeros((1, n)), -alpha * np.ones((1, 1))]])
    b_a = np.vstack([np.zeros((n, 1)), np.ones((1, 1))])
    c_a = np.hstack([c, d])
    p = control.lyap(a_a, INTENSITY * b_a @ b_a.T)
    return {o: float(np.sqrt(c_a[labels.index(o)] @ p @ c_a[labels.index(o)])) for o in outputs}


WHITE_OUTPUTS = ["suspension_travel", "tire_deflection", "body_accel", "body_vel"]
OU_OUTPUTS = ["body", "stroke", "tire_deflection", "body_accel"]


def _designs():
    car = ss.QuarterCar.mini_baja()
    return [car.modal(), car.modal((0.3, 0.1)), car.modal((0.7, 0.25)), car.system()]


def test_white_road_velocity_matches_lyapunov():
    models = _designs()
    res = spectral_response(ss.stack(models[:3]), _iso_psd, spatial_band=WIDE, speed=V, n_points=WIDE_POINTS,
                            outputs=WHITE_OUTPUTS)
    single = spectral_response(models[0], _iso_psd, spatial_band=WIDE, speed=V, n_points=WIDE_POINTS,
                               outputs=WHITE_OUTPUTS)
    full = spectral_response(models[3], _iso_psd, spatial_band=WIDE, speed=V, n_points=WIDE_POINTS,
                             outputs=WHITE_OUTPUTS)
    worst = 0.0
    for k, model in enumerate(models):
        truth = _lyapunov_white_velocity(model, WHITE_OUTPUTS)
        for o in WHITE_OUTPUTS:
            got = full.rms(o) if k == 3 else res.rms(o)[k]
            worst = max(worst, abs(got / truth[o] - 1))
            assert got == pytest.approx(truth[o], rel=1e-8), (k, o)
    for o in WHITE_OUTPUTS:  # a stack's design is the single model's result
        assert single.rms(o) == pytest.approx(res.rms(o)[0], rel=1e-13)
    assert worst < 1e-8


def test_ornstein_uhlenbeck_road_matches_lyapunov_for_body_and_stroke():
    models = _designs()
    res = spectral_response(ss.stack(models[:3]), _ou_psd, spatial_band=WIDE, speed=V, n_points=WIDE_POINTS,
                            outputs=OU_OUTPUTS)
    full = spectral_response(models[3], _ou_psd, spatial_band=WIDE, speed=V, n_points=WIDE_POINTS, outputs=OU_OUTPUTS)
    for k, model in enumerate(models):
        truth = _lyapunov_ou(model, OU_OUTPUTS)
        for o in OU_OUTPUTS:
            got = full.rms(o) if k == 3 else res.rms(o)[k]
            assert got == pytest.approx(truth[o], rel=1e-8), (k, o)
            err = full.rms_error(o) if k == 3 else res.rms_error(o)[k]
            assert err < 1e-9 * got


def _wk_cascade():
    """ISO 2631-1 Annex A Wk as a cascade of its second-order blocks (README parameters).

    Built here from the standard's block formulas, not from the package: the high-pass
    s^2/(s^2 + w1 s/Q1 + w1^2), the low-pass w2^2/(s^2 + w2 s/Q1 + w2^2) (Q1 = 1/sqrt 2), the
    a-v transition (1 + s/w3)/(1 + s/(Q4 w4) + s^2/w4^2) and the upward step
    (w5/w6)^2 (1 + s/(Q5 w5) + s^2/w5^2)/(1 + s/(Q6 w6) + s^2/w6^2), which is
    (s^2 + w5 s/Q5 + w5^2)/(s^2 + w6 s/Q6 + w6^2).  One state-space block
    per factor keeps the realisation well conditioned (the degree-8 companion form of the
    product loses three digits in the Lyapunov solve).
    """
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * f for f in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    q1, q4, q5, q6 = 1 / np.sqrt(2), 0.63, 0.91, 0.91
    blocks = [([1.0, 0.0, 0.0], [1.0, w1 / q1, w1**2]),
              ([w2**2], [1.0, w2 / q1, w2**2]),
              ([1 / w3, 1.0], [1 / w4**2, 1 / (q4 * w4), 1.0]),
              (np.array([1 / w5**2, 1 / (q5 * w5), 1.0]) * (w5 / w6) ** 2, [1 / w6**2, 1 / (q6 * w6), 1.0])]
    tfs = [control.tf(b, a) for b, a in blocks]
    gain = lambda f: abs(np.prod([tf(2j * np.pi * f) for tf in tfs]))  # noqa: E731
    # README: |Wk| is about 0.482 at 1 Hz, 1.054 at 6.3 Hz, 0.132 at 80 Hz
    assert [round(gain(f), 3) for f in (1.0, 6.3, 80.0)] == [0.482, 1.054, 0.132]
    return [control.ss(tf) for tf in tfs]


def test_weighted_rms_matches_lyapunov_of_the_weighting_in_series():
    # a_w^2 = integral |W_k|^2 G_accel df: the Wk filter in series with the body-acceleration
    # channel o = C x~ driven by the white road velocity has no direct term, so its variance
    # is again C P C^T of the series system.
    model = ss.QuarterCar.mini_baja().modal()
    (a, b, c, _), labels = _matrices(model)
    series = control.ss(a, np.linalg.solve(a, b), c[[labels.index("body_accel")]], 0.0)
    for block in _wk_cascade():
        series = control.series(series, block)
    p = control.lyap(series.A, INTENSITY * series.B @ series.B.T)
    truth = float(np.sqrt(series.C @ p @ series.C.T)[0, 0])
    res = spectral_response(model, _iso_psd, spatial_band=WIDE, speed=V, n_points=WIDE_POINTS, outputs=["body_accel"])
    assert res.weighted_rms("body_accel", "Wk") == pytest.approx(truth, rel=1e-8)
    assert res.weighted_rms() < res.rms("body_accel")


def test_default_grid_is_converged_and_error_estimate_is_honest():
    # The default 4001 log-spaced points over the ISO band: RMS agrees with a 16x finer grid
    # to round-off, and a coarse grid's reported error bounds its actual error.
    model = ss.QuarterCar.mini_baja().modal()
    road = ss.ISO8608Road("C")
    res = spectral_response(model, road, speed=V)
    fine = spectral_response(model, road, speed=V, n_points=64001)
    coarse = spectral_response(model, road, speed=V, n_points=201)
    assert res.f.size == spectral.DEFAULT_POINTS
    assert res.f[0] == pytest.approx(V * 0.011) and res.f[-1] == pytest.approx(V * 2.83)
    for o in ("body", "stroke", "tire_deflection", "body_accel", "tire_force"):
        assert res.rms(o) == pytest.approx(fine.rms(o), rel=1e-12)
        # the estimate is |I_h - I_2h| (no 1/15 since issue 17): at round-off, gamma_n of the two
        # 4001- and 2001-term sums, ~4001 eps = 9e-13 of the variance
        assert res.rms_error(o) < 1e-11 * res.rms(o)
        assert abs(coarse.rms(o) - fine.rms(o)) <= 2 * coarse.rms_error(o)
    # an ISO8608Road is its level and band: the same as the callable iso8608_psd with that band
    same = spectral_response(model, lambda n: iso8608_psd(n, "C"), spatial_band=(0.011, 2.83), speed=V)
    np.testing.assert_allclose(same.density, res.density, rtol=1e-14)
    np.testing.assert_allclose(res.road_psd, iso8608_time_psd(res.f, V, "C"), rtol=1e-14)


# ---------------------------------------------------------------- (b) Monte Carlo
# 100 seeded ISO8608Road realisations (L = 50 m), class C, 10 m/s, dt = 2 ms, 5 s records; the
# first 1.5 s are dropped (the slowest mode, the body at 1.39 Hz with zeta 0.5, decays as
# exp(-4.35 t): 1.5e-3 in amplitude by 1.5 s, so the start-up transient is negligible).
# The road is a sum of harmonics n_k = k/L with power G_d(n_k)/L each.  Its band is put on
# the harmonic grid, n_min = (k_min - 1/2)/L and n_max = (k_max + 1/2)/L, so the road's
# synthesis and the spectral integral use the same band limits: each harmonic carries the
# power of its own cell (midpoint rule).
#
# Why the bias is negligible: over random phases the expected mean square of the simulated,
# sampled steady-state output over ANY window is exactly sum_k |H_d(e^{j w_k dt})|^2 A_k^2 / 2
# (the cross terms have zero mean whatever the record length), with H_d the first-order-hold
# discretisation that the recursive solver realises exactly.  The test computes this sum and
# requires its difference from the spectral variance (band grid + FOH) to be below 0.25
# standard errors.  The comparison is made on the mean *square* (unbiased); the mean of the
# per-record RMS is biased low by Jensen's inequality (~CV^2/8, comparable to the SE).
# Outputs: the relative motions and the body acceleration.  Body displacement (which follows the
# road height, H(0) = 1) is dominated by the lowest harmonics, and
# for the n^-2 law harmonic k carries (k^2 - 1/4)/k^2 of its cell's integral whatever L is
# (0.75 for k_min = 1): a bias of -18 % in its variance; it and the stroke are checked against Lyapunov
# in (a) instead.
MC_LENGTH, MC_T, MC_SETTLE, MC_DT, MC_SEEDS = 50.0, 5.0, 1.5, 0.002, 100
MC_OUTPUTS = ["suspension_travel", "tire_deflection", "body_accel"]


def test_monte_carlo_time_domain_agrees_with_spectral_rms():
    model = ss.QuarterCar.mini_baja().modal()
    k_min, k_max = int(np.ceil(0.011 * MC_LENGTH)), int(np.floor(2.83 * MC_LENGTH))
    grid = {"n_min": (k_min - 0.5) / MC_LENGTH, "n_max": (k_max + 0.5) / MC_LENGTH}
    t = np.arange(0.0, MC_T + MC_DT / 2, MC_DT)
    keep = t >= MC_SETTLE
    ms = np.empty((MC_SEEDS, len(MC_OUTPUTS)))
    for seed in range(MC_SEEDS):
        road = ss.ISO8608Road("C", length=MC_LENGTH, seed=seed, **grid)
        # The solver sees the road through its samples y(v t) (first-order hold); the exact
        # road rate a profile also supplies enters only outputs with a direct road-rate term,
        # none of these.  Passing the samples halves the cost (no slope evaluation); the first
        # realisation checks that the profile driven at speed gives the same records.
        samples = road.elevation(V * t)
        resp = ss.simulate(model, samples, t=t, outputs=MC_OUTPUTS, return_states=False)
        if seed == 0:
            direct = ss.simulate(model, road, speed=V, t=t, outputs=MC_OUTPUTS, return_states=False)
            for o in MC_OUTPUTS:
                np.testing.assert_allclose(resp.output(o), direct.output(o), rtol=1e-12,
                                           atol=1e-12 * np.abs(direct.output(o)).max())
        ms[seed] = [np.mean(resp.output(o)[keep] ** 2) for o in MC_OUTPUTS]
    spec = spectral_response(model, road, speed=V)
    assert spec.spatial_band == pytest.approx((road.n_min, road.n_max))

    sys_d = control.sample_system(model.state_space(), MC_DT, method="foh")
    w = 2 * np.pi * V * road.frequencies
    h_d = np.asarray(sys_d(np.exp(1j * w * MC_DT), squeeze=False))[:, 0, :]
    labels = list(sys_d.output_labels)
    for j, o in enumerate(MC_OUTPUTS):
        var = spec.rms(o) ** 2
        mean, se = ms[:, j].mean(), ms[:, j].std(ddof=1) / np.sqrt(MC_SEEDS)
        expected = np.sum(np.abs(h_d[labels.index(o)]) ** 2 * road.amplitudes**2 / 2)
        assert abs(expected - var) < 0.25 * se, o  # the bias is negligible against the noise
        assert abs(mean - var) < 3 * se, (o, (mean - var) / se)
        assert se < 0.02 * var  # and the check has teeth: 3 SE is within 6 %


# ---------------------------------------------------------------- (c) half car, wheelbase delay


def _half_car(a=1.2, b=1.2, kf=10e3, kr=10e3, ctf=0.0, ctr=0.0):
    return ss.HalfCar(200, 150, a, b, kf, kr, front_damping=800, rear_damping=800, front_unsprung_mass=20,
                      rear_unsprung_mass=20, front_tire_stiffness=80e3, rear_tire_stiffness=80e3,
                      front_tire_damping=ctf, rear_tire_damping=ctr)


def _by_hand(model, f, outputs, delay):
    """|H_f + H_r e^{-j w tau}|^2 and |H_f|^2 + |H_r|^2 from python-control's frequency response."""
    resp = ss.frequency_response(model, 2 * np.pi * f)  # second route: control's state-space evaluation
    labels = list(resp.output_labels)
    h = np.asarray(resp.frdata)
    hf, hr = (h[[labels.index(o) for o in outputs], model.system.input_names.index(r)]
              for r in ("road_front", "road_rear"))
    coherent = np.abs(hf + hr * np.exp(-1j * 2 * np.pi * f * delay)) ** 2
    return coherent, np.abs(hf) ** 2 + np.abs(hr) ** 2


def test_half_car_delay_matches_explicit_sum():
    car = _half_car(a=1.0, b=1.5, kf=9e3, kr=13e3, ctf=40.0, ctr=60.0)  # asymmetric, with tire dampers
    model = car.modal()
    L = car.wheelbase
    road = ss.ISO8608Road("C")
    res = spectral_response(model, road, speed=V, wheelbase=L)
    f = res.f
    outputs = ["heave", "pitch", "suspension_travel_front", "tire_force_rear"]
    coherent, incoherent = _by_hand(model, f, outputs, L / V)
    g_y = iso8608_time_psd(f, V, "C")
    for j, o in enumerate(outputs):
        by_hand = coherent[j] * g_y
        np.testing.assert_allclose(res.psd(o)[1], by_hand, rtol=1e-9, err_msg=o)
        assert not np.allclose(by_hand, incoherent[j] * g_y, rtol=0.05)  # the cross term matters
        rms = np.sqrt(scipy.integrate.simpson(by_hand * f, x=np.log(f)))
        assert res.rms(o) == pytest.approx(rms, rel=1e-9)
    # delays= is the same as wheelbase=; zero delay is a different (in-phase) excitation
    same = spectral_response(model, road, speed=V, delays={"road_rear": L, "road_front": 0.0})
    np.testing.assert_array_equal(same.density, res.density)
    assert dict(same.delays) == {"road_front": 0.0, "road_rear": L}
    assert spectral_response(model, road, speed=V, wheelbase=0.0).rms("pitch") < 0.5 * res.rms("pitch")


def test_symmetric_half_car_wheelbase_filtering():
    # Symmetric car: H_f = H_r for heave and H_f = -H_r for pitch, so with the delay L/v
    # heave ~ |1 + e^{-j w L/v}|^2 = 2 + 2 cos(w L/v): zero at f = v (2k+1) / (2L), where pitch
    # ~ |1 - e^{-j w L/v}|^2 is at its comb maximum, twice the incoherent sum; and the other
    # way round at f = k v / L.
    car = _half_car()
    model = car.modal()
    L = car.wheelbase
    f_lo, f_hi = V * 0.011, V * 2.83
    heave_zeros = V * (2 * np.arange(6) + 1) / (2 * L)  # 2.08, 6.25, ... 22.9 Hz
    pitch_zeros = V * np.arange(1, 6) / L
    assert heave_zeros[-1] < f_hi
    f = np.unique(np.r_[np.geomspace(f_lo, f_hi, 2001), heave_zeros, pitch_zeros])
    res = spectral_response(model, ss.ISO8608Road("C"), speed=V, wheelbase=L, f=f)
    at = lambda x: np.searchsorted(f, x)  # noqa: E731
    heave, pitch = res.psd("heave")[1], res.psd("pitch")[1]
    g_y = res.road_psd
    _, incoherent = _by_hand(model, f, ["heave", "pitch"], L / V)
    i_h, i_p = at(heave_zeros), at(pitch_zeros)
    assert np.all(heave[i_h] < 1e-20 * (incoherent[0] * g_y)[i_h])
    assert np.all(pitch[i_p] < 1e-20 * (incoherent[1] * g_y)[i_p])
    np.testing.assert_allclose(pitch[i_h], 2 * (incoherent[1] * g_y)[i_h], rtol=1e-9)
    np.testing.assert_allclose(heave[i_p], 2 * (incoherent[0] * g_y)[i_p], rtol=1e-9)
    for i in i_h:  # each zero is a dip of the heave PSD
        assert heave[i] < heave[i - 1] and heave[i] < heave[i + 1]
    # the same car in phase (no delay) has no heave zeros and no pitch at all
    flat = spectral_response(model, ss.ISO8608Road("C"), speed=V, wheelbase=0.0, f=f)
    np.testing.assert_allclose(flat.psd("heave")[1][i_h], 2 * (incoherent[0] * g_y)[i_h], rtol=1e-9)
    assert flat.rms("pitch") < 1e-12 * res.rms("pitch")


def test_stack_of_half_cars_with_a_wheelbase_per_design():
    cars = [_half_car(), _half_car(a=1.0, b=1.5, kf=9e3, kr=13e3)]
    road = ss.ISO8608Road("B")
    bases = np.array([c.wheelbase for c in cars])
    res = spectral_response(ss.stack([c.modal() for c in cars]), road, speed=V,
                            delays={"road_front": 0.0, "road_rear": bases}, outputs=["heave", "pitch"])
    assert res.n_designs == 2 and res.density.shape == (2, 2, spectral.DEFAULT_POINTS)
    for k, car in enumerate(cars):
        # the stack's grid is graded around both designs' resonances: the same PSD on the same
        # frequencies, and the same rms to the two integrations' reported errors (issue 17, class 5)
        one = spectral_response(car.modal(), road, speed=V, wheelbase=car.wheelbase, outputs=["heave", "pitch"])
        on_grid = spectral_response(car.modal(), road, speed=V, wheelbase=car.wheelbase, outputs=["heave", "pitch"],
                                    f=res.f)
        np.testing.assert_allclose(res.density[k], on_grid.density, rtol=1e-10)
        budget = res.rms_error("pitch")[k] + one.rms_error("pitch") + 1e-12 * one.rms("pitch")
        assert abs(res.rms("pitch")[k] - one.rms("pitch")) <= budget
    # full-state half car: the system's own dampers, the same machinery
    full = spectral_response(cars[0].system(), road, speed=V, wheelbase=cars[0].wheelbase)
    assert np.isfinite(full.rms("heave")) and full.rms("heave") > 0


def test_result_interface():
    model = ss.QuarterCar.mini_baja().modal()
    road = ss.ISO8608Road("C")
    res = spectral_response(model, road, speed="10 m/s", outputs=["body", "body_accel"])
    assert isinstance(res, SpectralResponse)
    assert res.output_names == ("body", "body_accel") and res.output_units == ("m", "m/s^2")
    assert res.speed == 10.0 and res.road is road and res.n_designs is None
    f, g = res.psd("body")
    assert f is res.f and g.shape == f.shape and not g.flags.writeable
    assert isinstance(res.rms("body"), float) and isinstance(res.weighted_rms(), float)
    assert res.variance_error("body") >= 0
    with pytest.raises(AttributeError):
        res.speed = 3.0  # frozen
    # an object with a psd(n) method and its own band
    obj = types.SimpleNamespace(psd=lambda n: iso8608_psd(n, "C"), n_min=0.011, n_max=2.83)
    np.testing.assert_allclose(spectral_response(model, obj, speed=V, outputs=["body", "body_accel"]).density,
                               res.density, rtol=1e-14)
    # the system may carry its own road offsets (the HalfCar does): read by name
    system = types.SimpleNamespace(road_names=("road_front", "road_rear"), name="x",
                                   road_offsets={"road_front": 0.0, "road_rear": 2.0})
    assert spectral._offsets(system, None, None, None) == {"road_front": 0.0, "road_rear": 2.0}


# ---------------------------------------------------------------- (d) bad inputs


@pytest.mark.parametrize("kwargs, error, match", [
    ({"road": ss.paper_road()}, ParameterTypeError, "has no displacement PSD"),
    ({"road": None}, ParameterTypeError, "has no displacement PSD"),
    ({"road": 3.0}, ParameterTypeError, "has no displacement PSD"),
    ({"speed": 0.0}, InvalidParameterError, "speed=0: expected a positive speed"),
    ({"speed": -5.0}, InvalidParameterError, "speed=-5"),
    ({"speed": lambda t: 10.0}, ParameterTypeError, "speed="),
    ({"road": _iso_psd}, InvalidParameterError, r"spatial_band=None: the callable road .* pass spatial_band=\(n_min, n_max\)"),
    ({"road": _iso_psd, "spatial_band": (2.0, 1.0)}, InvalidParameterError, r"band=\(2, 1\): expected finite 0 < n_min"),
    ({"road": _iso_psd, "spatial_band": (0.0, 1.0)}, InvalidParameterError, r"band=\(0, 1\)"),
    ({"road": _iso_psd, "spatial_band": (0.1,)}, ParameterTypeError, r"band=\(0.1,\): expected a pair"),
    ({"spatial_band": (0.1, np.inf)}, InvalidParameterError, "band.1.=inf"),
    ({"road": lambda n: -np.ones_like(n), "spatial_band": (0.1, 1.0)}, InvalidParameterError,
     "its PSD is -1 at n=0.1 cycles/m"),
    ({"road": lambda n: np.ones(3), "spatial_band": (0.1, 1.0)}, InvalidParameterError, "returned shape"),
    ({"road": lambda n: 1 / 0, "spatial_band": (0.1, 1.0)}, InvalidParameterError, "raised ZeroDivisionError"),
    ({"n_points": 3}, InvalidParameterError, "n_points=3"),
    ({"n_points": 100.0}, ParameterTypeError, "n_points=100.0: expected an int"),
    ({"f": np.linspace(0.05, 5, 9)}, InvalidParameterError, "keep f inside it"),
    ({"f": [2.0, 1.0, 3.0, 4.0, 5.0]}, InvalidParameterError, "strictly increasing"),
    ({"f": [1.0, 2.0]}, InvalidParameterError, "f has 2 frequencies"),
    ({"outputs": ["nope"]}, InvalidParameterError, r"outputs=\['nope'\]"),
    ({"wheelbase": 2.0}, InvalidParameterError, "wheelbase needs exactly two"),
    ({"delays": {"road": 0.0, "road_rear": 1.0}}, InvalidParameterError, r"unknown: \['road_rear'\]"),
])
def test_bad_inputs_raise_typed_errors(kwargs, error, match):
    args = {"road": ss.ISO8608Road("C"), "speed": V, **kwargs}
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(error, match=match):
        spectral_response(model, args.pop("road"), **args)


def test_bad_models_and_delays():
    car = _half_car()
    road = ss.ISO8608Road("C")
    # a system with two road inputs and no road_offsets of its own needs delays (the HalfCar has offsets)
    bare = car.system().replace(road_offsets={}, default_input=None)
    with pytest.raises(InvalidParameterError, match=r"road inputs \['road_front', 'road_rear'\] .* wheelbase=L"):
        spectral_response(bare.modal(), road, speed=V)
    with pytest.raises(InvalidParameterError, match=r"missing: \['road_rear'\]"):
        spectral_response(car.modal(), road, speed=V, delays={"road_front": 0.0})
    with pytest.raises(InvalidParameterError, match="were both given"):
        spectral_response(car.modal(), road, speed=V, delays={"road_front": 0.0, "road_rear": 1.0}, wheelbase=1.0)
    with pytest.raises(ParameterTypeError, match="expected a mapping"):
        spectral_response(car.modal(), road, speed=V, delays=[0.0, 2.4])
    with pytest.raises(InvalidParameterError, match=r"delays\['road_rear'\].*one per design"):
        spectral_response(car.modal(), road, speed=V, delays={"road_front": 0.0, "road_rear": [1.0, 2.0]})
    with pytest.raises(ParameterTypeError, match="pass model.modal()"):
        spectral_response(ss.QuarterCar.mini_baja(), road, speed=V)
    res = spectral_response(ss.QuarterCar.mini_baja().modal(), road, speed=V, outputs="body")
    with pytest.raises(InvalidParameterError, match="output='stroke' is not an output of this response"):
        res.rms("stroke")
    with pytest.raises(ParameterTypeError, match="expected a str"):
        res.psd(0)
    with pytest.raises(InvalidParameterError, match="weighting='Wz'"):
        res.weighted_rms("body", "Wz")
