"""Defects a hostile probe found in the analysis modules, each pinned by a test.

Every test failed before its fix.  Values are checked against closed forms
written out here (natural frequencies from the quarter car's characteristic
polynomial, the FOH gain ``sinc^2``, the ISO 8608 PSD integrated by hand, the
memory of ``16 (n_max + 1)`` float64 samples), not against the package.
"""

from __future__ import annotations

import math
import re
import warnings

import numpy as np
import pytest
import scipy.integrate
import scipy.optimize
import scipy.special

import suspension_ss as ss
from suspension_ss import iso2631
from suspension_ss.analysis.periodic import periodic_response
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, TimeStepWarning
from suspension_ss.models.mechanical import Output

MS, MU, KS, KT, CS = 300.0, 40.0, 20000.0, 200000.0, 1500.0
V = 10.0
ROAD = ss.ISO8608Road("C")


def _car():
    return ss.QuarterCar(MS, MU, KS, KT, CS)


def _quarter_car_frequencies_hz():
    """Undamped natural frequencies (Hz): roots of ``ms mu w^4 - (ks mu + (ks + kt) ms) w^2 + ks kt = 0``."""
    a, b, c = MS * MU, -(KS * MU + (KS + KT) * MS), KS * KT
    w2 = np.sort(np.roots([a, b, c]).real)
    return np.sqrt(w2) / (2 * np.pi)


def _half_car():
    return ss.HalfCar(600, 800, 1.2, 1.4, 20000, 22000, 1500, 1500, 40, 40, 200000, 200000)


# ------------------------------------------------------------ 1. undamped resonance in the band

def test_undamped_mode_in_the_band_is_refused_not_sampled():
    # before: a finite RMS that depended on n_points (0.036 at 51 points, 0.136 at 1001)
    f_body, _ = _quarter_car_frequencies_hz()
    with pytest.raises(InvalidParameterError, match=r"mode 1 \(zero modal damping\).*inside the band.*add damping") \
            as info:
        ss.spectral_response(_car().modal(zeta=0.0), ROAD, speed=V, n_points=51).rms("body")
    f_n = float(re.search(r"f_n=([0-9.e+-]+) Hz", str(info.value)).group(1))
    assert f_n == pytest.approx(f_body, rel=1e-5)  # the message prints 6 digits
    # the band quoted is v n_min .. v n_max
    assert f"{V * 0.011:g}..{V * 2.83:g} Hz" in str(info.value)


def test_undamped_physical_system_and_stack_design_are_refused():
    undamped = ss.QuarterCar(MS, MU, KS, KT, 0.0).system()
    with pytest.raises(InvalidParameterError, match=r"undamped mode .*f_n=.*add damping"):
        ss.spectral_response(undamped, ROAD, speed=V)
    stack = ss.stack([_car().modal(zeta=0.1), _car().modal(zeta=0.0)])
    with pytest.raises(InvalidParameterError, match=r"mode 1 \(zero modal damping\) of design 1 "):
        ss.spectral_response(stack, ROAD, speed=V)


def test_undamped_mode_outside_the_f_grid_is_accepted():
    # both modes undamped, f = 0.2..1.2 Hz stops below the body mode (1.238 Hz): bounded
    f_body, _ = _quarter_car_frequencies_hz()
    assert f_body > 1.2
    res = ss.spectral_response(_car().modal(zeta=0.0), ROAD, speed=V, f=np.geomspace(0.2, 1.2, 9))
    assert np.isfinite(res.rms("body"))


def test_undamped_mode_the_road_does_not_excite_is_accepted():
    # dof "b" is an undamped 2 Hz oscillator on its own, not connected to the road or to "a":
    # the road cannot excite it, so the response is that of "a" alone and "b" stays at rest.
    ma, mb, kt, ct = 50.0, 10.0, 2e4, 500.0
    kb = mb * (2 * np.pi * 2.0) ** 2
    road_input = {"road": {"stiffness": {"a": kt}, "damping": {"a": ct}}}
    both = ss.MechanicalSystem(np.diag([ma, mb]), np.diag([kt, kb]), np.diag([ct, 0.0]), dof_names=["a", "b"],
                               road_inputs=road_input,
                               outputs={"xa": Output(displacement={"a": 1.0}), "xb": Output(displacement={"b": 1.0})})
    alone = ss.MechanicalSystem(np.diag([ma]), np.diag([kt]), np.diag([ct]), dof_names=["a"], road_inputs=road_input,
                                outputs={"xa": Output(displacement={"a": 1.0})})
    for model in (both, both.modal()):
        res = ss.spectral_response(model, ROAD, speed=V)
        assert res.rms("xb") == 0.0
        assert res.rms("xa") == pytest.approx(ss.spectral_response(alone, ROAD, speed=V).rms("xa"), rel=1e-12)


# ------------------------------------------------------------ 2. wheelbase and delays

def test_negative_wheelbase_or_delay_is_refused():
    model = _half_car().modal()
    with pytest.raises(InvalidParameterError, match=r"wheelbase=-2\.6: expected a distance >= 0"):
        ss.spectral_response(model, ROAD, speed=V, wheelbase=-2.6)
    with pytest.raises(InvalidParameterError, match=r"delays\['road_rear'\]=-2\.6: .* must be >= 0"):
        ss.spectral_response(model, ROAD, speed=V, delays={"road_front": 0, "road_rear": -2.6})
    with pytest.raises(InvalidParameterError, match=r"delays\['road_rear'\]=.*must be >= 0"):
        ss.spectral_response(ss.stack([model, model]), ROAD, speed=V,
                             delays={"road_front": 0.0, "road_rear": np.array([2.6, -1.0])})


def test_nan_wheelbase_names_wheelbase():
    # before: "delays['road_rear']=nan"
    with pytest.raises(InvalidParameterError, match=r"^wheelbase=nan"):
        ss.spectral_response(_half_car().modal(), ROAD, speed=V, wheelbase=float("nan"))


# ------------------------------------------------------------ 3, 4. f with n_points, repeated outputs

def test_f_and_n_points_together_are_refused():
    with pytest.raises(InvalidParameterError, match=r"f and n_points=7 were both given"):
        ss.spectral_response(_car().modal(), ROAD, speed=V, f=np.linspace(1, 10, 10), n_points=7)


def test_repeated_outputs_are_refused():
    with pytest.raises(InvalidParameterError, match=r"\['body'\] given more than once"):
        ss.spectral_response(_car().modal(), ROAD, speed=V, outputs=["body", "body"])


# ------------------------------------------------------------ 5. weighting a non-acceleration

def test_weighting_a_displacement_is_refused():
    res = ss.spectral_response(_car().modal(), ROAD, speed=V)
    message = r"output='body' is in m, not m/s\^2: frequency weighting Wk applies to accelerations, e\.g\."
    with pytest.raises(InvalidParameterError, match=message):
        res.weighted_rms("body", "Wk")
    t = np.arange(0.0, 6.0, 1e-3)
    resp = ss.simulate(_car().system(), ss.ISO8608Road("C", seed=1), speed=V, t=t)
    with pytest.raises(InvalidParameterError, match=message):
        iso2631.evaluate(resp, "body")
    assert iso2631.evaluate(resp, "body_accel").a_w > 0


def test_rotational_weighting_wants_an_angular_acceleration():
    res = ss.spectral_response(_half_car().modal(), ROAD, speed=V, outputs=["pitch_accel", "heave_accel"])
    assert res.weighted_rms("pitch_accel", "We") > 0
    with pytest.raises(InvalidParameterError, match=r"'pitch_accel' is in rad/s\^2, not m/s\^2"):
        res.weighted_rms("pitch_accel", "Wk")
    with pytest.raises(InvalidParameterError, match=r"'heave_accel' is in m/s\^2, not rad/s\^2"):
        res.weighted_rms("heave_accel", "We")


# ------------------------------------------------------------ 6. coarse records

def _wk_by_hand(f):
    """|Wk(j 2 pi f)| from ISO 2631-1 Table A.2 (band limiting 0.4 / 100 Hz, f3 = f4 = 12.5 Hz, ...)."""
    s = 2j * np.pi * f
    q1 = 1 / math.sqrt(2)
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * x for x in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    hh = s**2 / (s**2 + w1 * s / q1 + w1**2)
    hl = w2**2 / (s**2 + w2 * s / q1 + w2**2)
    ht = (1 + s / w3) / (1 + s / (0.63 * w4) + (s / w4) ** 2)
    hs = (1 + s / (0.91 * w5) + (s / w5) ** 2) / (1 + s / (0.91 * w6) + (s / w6) ** 2) * (w5 / w6) ** 2
    return abs(hh * hl * ht * hs)


def test_record_past_nyquist_of_the_band_limit_is_refused():
    # before: a_w 0.506 for a unit 8 Hz sine at dt = 50 ms, exact |Wk(8)|/sqrt 2 = 0.733
    assert _wk_by_hand(8.0) / math.sqrt(2) == pytest.approx(0.733, abs=1e-3)
    t = np.arange(0.0, 20.0, 0.05)
    a = np.sin(2 * np.pi * 8.0 * t)
    with pytest.raises(InvalidParameterError, match=r"dt=0\.05 s .*f_m=12\.5 Hz.*1/\(2 f_m\) = 0\.04 s"):
        iso2631.evaluate((t, a))
    with pytest.raises(InvalidParameterError, match=r"dt=0\.05 s"):
        iso2631.weighted_signal(t, a)
    # Wf's main band tops out at 0.25 Hz: Nyquist allows up to 1 / 0.5 = 2 s
    t = np.arange(0.0, 400.0, 2.5)
    with pytest.raises(InvalidParameterError, match=r"weighting Wf.*f_m=0\.25 Hz"):
        iso2631.evaluate((t, np.sin(0.1 * t)), weighting="Wf")


def test_coarse_record_warns_and_fine_record_does_not():
    # Wf: the main band tops out at f4 = 0.25 Hz; sinc^2(0.25 dt) < 0.98 from dt = 0.313 s (Nyquist: 0.79 s)
    x = scipy.optimize.brentq(lambda u: np.sinc(u) ** 2 - 0.98, 1e-6, 0.5)
    assert iso2631.coarse_step("Wf") == pytest.approx(x / 0.25, rel=1e-12)
    f, settle, keep = 0.16, 25.0, 50.0  # 8 whole periods kept

    def a_w(dt):
        t = np.arange(round((settle + keep) / dt)) * dt
        return iso2631.evaluate((t, np.sin(2 * np.pi * f * t)), weighting="Wf", settle=settle).a_w

    with pytest.warns(TimeStepWarning, match=r"dt=0\.5 s, coarse for weighting Wf.*f=0\.25 Hz.*dt <= 0\.313 s"):
        coarse = a_w(0.5)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        fine = a_w(0.01)
    # the first-order hold passes the sine at sinc^2(f dt); images near 2 Hz +- f are weighted out
    assert coarse / fine == pytest.approx(np.sinc(f * 0.5) ** 2 / np.sinc(f * 0.01) ** 2, rel=5e-4)


def test_wk_record_at_5_ms_is_silent_and_close_and_at_20_ms_warns():
    # Wk warns past 6.26 ms (2 % lost at 12.5 Hz): 5 ms (used by the sweeps) stays silent
    f = 8.0
    t = np.arange(0.0, 20.0, 5e-3)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        r = iso2631.evaluate((t, np.sin(2 * np.pi * f * t)), settle=5.0)
    assert r.a_w == pytest.approx(_wk_by_hand(f) / math.sqrt(2) * np.sinc(f * 5e-3) ** 2, rel=5e-4)
    t = np.arange(0.0, 20.0, 0.02)  # 2.5 samples per period of 12.5 Hz: warned, and low by sinc^2(0.16)
    with pytest.warns(TimeStepWarning, match=r"dt=0\.02 s, coarse for weighting Wk"):
        r = iso2631.evaluate((t, np.sin(2 * np.pi * f * t)), settle=5.0)
    # the hold passes the sine at sinc^2(f dt) = 0.918; its images near 1/dt - f = 42 Hz, weighted
    # down by Wk, are what is left (measured 1 %): 2 %
    assert r.a_w == pytest.approx(_wk_by_hand(f) / math.sqrt(2) * np.sinc(f * 0.02) ** 2, rel=2e-2)


# ------------------------------------------------------------ 7. bool flags

@pytest.mark.parametrize("call", [
    lambda: iso2631.weighting("Wk", band_limiting="no"),
    lambda: iso2631.weighting_factor("Wk", 1.0, band_limiting=0),
    lambda: ss.spectral_response(_car().modal(), ROAD, speed=V).weighted_rms("body_accel", band_limiting="no"),
])
def test_band_limiting_must_be_a_bool(call):
    with pytest.raises(ParameterTypeError, match=r"band_limiting=('no'|0): expected True or False"):
        call()


def test_check_periodic_must_be_a_bool():
    with pytest.raises(ParameterTypeError, match=r"check_periodic='no': expected True or False"):
        ss.fourier_series(np.cos, 2 * np.pi, 3, check_periodic="no")
    with pytest.raises(ParameterTypeError, match=r"check_periodic=1: expected True or False"):
        periodic_response(_car().modal(), np.sin, 2 * np.pi, [0.0], check_periodic=1)


# ------------------------------------------------------------ 8. huge Fourier series

def test_huge_n_max_is_refused_with_the_memory_it_would_take():
    # before: MemoryError allocating 16 (n_max + 1) float64 samples
    n_max = 10**9
    gib = 16 * (n_max + 1) * 8 / 2**30
    assert gib == pytest.approx(119.2, abs=0.05)
    with pytest.raises(InvalidParameterError, match=rf"n_max={n_max}: .*{gib:.3g} GiB") as info:
        ss.fourier_series(np.sin, 1.0, n_max)
    assert "n_max <= 499999" in str(info.value)
    with pytest.raises(InvalidParameterError, match=r"n_samples=10000000: would need 76\.3 MiB"):
        ss.fourier_series(np.sin, 1.0, 10, n_samples=10**7)  # 8e7 bytes = 76.3 MiB
    with pytest.raises(InvalidParameterError, match=r"n_samples=10000000"):
        periodic_response(_car().modal(), lambda s: np.sin(2 * np.pi * s), 1.0, [0.0], speed=V, n_samples=10**7)


def test_too_few_samples_names_n_samples():
    with pytest.raises(InvalidParameterError, match=r"n_samples=4: .*cannot resolve n_max=10.*> 2 \* n_max = 20"):
        ss.fourier_series(np.sin, 1.0, 10, n_samples=4)


def test_largest_n_max_still_runs_at_the_cap():
    g = ss.fourier_series(lambda t: np.cos(2 * np.pi * 3 * t), 1.0, 100000)
    assert g.a[3] == pytest.approx(1.0, abs=1e-12) and abs(g.a[4]) < 1e-12


# ------------------------------------------------------------ 9. ISO 8608 realised band and variance

def test_iso8608_realised_band_and_both_variances():
    road = ss.ISO8608Road("C", length=200, seed=3)
    g0, n0, lo, hi, L = 256e-6, 0.1, 0.011, 2.83, 200.0
    k1, k2 = math.ceil(lo * L), math.floor(hi * L)  # 3, 566
    assert road.realised_band == pytest.approx((k1 / L, k2 / L), rel=1e-15)
    assert road.realised_band[0] == pytest.approx(0.015)
    band = g0 * n0**2 * (1 / lo - 1 / hi)
    assert road.band_variance == pytest.approx(band, rel=1e-12)
    # realised: sum_k G(k/L) / L = g0 n0^2 L sum_{k=3}^{566} 1/k^2, the sum by the trigamma function
    tail = np.pi**2 / 6 - 1 - 1 / 4 - scipy.special.polygamma(1, k2 + 1)
    assert road.variance == pytest.approx(g0 * n0**2 * L * tail, rel=1e-12)
    assert 1 - road.variance / road.band_variance == pytest.approx(0.13, abs=0.005)


@pytest.mark.parametrize("w", [1.0, 1.5, 2.5])
def test_iso8608_band_variance_for_any_waviness(w):
    road = ss.ISO8608Road("C", waviness=w, seed=0)
    quad, _ = scipy.integrate.quad(lambda n: 256e-6 * (n / 0.1) ** (-w), 0.011, 2.83, limit=200)
    assert road.band_variance == pytest.approx(quad, rel=1e-9)
