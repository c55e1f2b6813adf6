"""``to_xarray()``/``to_pandas()`` of the analysis results: the values are the result's own, dims and
units are named, a stack's design axis comes first, and one value per result against an independent truth.
"""

import math
import warnings

import numpy as np
import pytest
import scipy.linalg

import suspension_ss as ss
from suspension_ss.analysis import iso2631
from suspension_ss.analysis.fourier import FourierSeries, fourier_series
from suspension_ss.analysis.modal_error import modal_error
from suspension_ss.analysis.periodic import PeriodicResponse, periodic_response
from suspension_ss.analysis.ride import road_holding, working_space
from suspension_ss.analysis.spectral import spectral_response
from suspension_ss.roads import SineWave

G0 = 9.80665  # standard gravity (m/s^2), CGPM 1901


def _units(var):
    return var.attrs["units"]


# ---------------------------------------------------------------- SpectralResponse
# A 1-DOF base-excited oscillator m x'' + c (x' - y') + k (x - y) = 0 on the ISO 8608 road of
# waviness 2, G_d(n) = G_d0 (n/n0)^-2, at speed v: the road velocity y' is white with one-sided PSD
# G_u = (2 pi f)^2 G_d(f/v)/v = 4 pi^2 G_d0 n0^2 v =: 4 pi^2 c.  The body velocity x' = H(s) y' with
#     H(s) = (2 zeta w_n s + w_n^2) / (s^2 + 2 zeta w_n s + w_n^2),
# and for H = (b1 s + b0)/(s^2 + a1 s + a0), integral_0^inf |H(j 2 pi f)|^2 df = (b1^2 a0 + b0^2) / (4 a0 a1)
# (James, Nichols and Phillips' table, half of the two-sided integral), here w_n (1 + 4 zeta^2) / (8 zeta):
#     sigma^2(x') = 4 pi^2 c w_n (1 + 4 zeta^2) / (8 zeta) = pi^2 c w_n (1 + 4 zeta^2) / (2 zeta).
# Error budget over f = 1e-6 .. 1e6 Hz (spatial band 1e-7 .. 1e5 cycles/m at 10 m/s): the missing low
# tail is 4 pi^2 c f_min (2e-7 relative), the high tail c (2 zeta w_n)^2 / f_max (2e-7 relative);
# Simpson's rule on 24001 log-spaced points (~2000 per decade; the resonance of half-width zeta = 0.3 in
# ln f gets ~400) is below 1e-10.  So rtol = 2e-6 (measured: -3.4e-7, the two tails).
M, ZETA, F_N = 100.0, 0.3, 1.5  # kg, -, Hz
W_N = 2 * np.pi * F_N
V = 10.0
GD0, N0 = ss.roads.CLASSES["C"], 0.1


def _one_dof():
    k, c = M * W_N**2, 2 * ZETA * W_N * M
    return ss.MechanicalSystem(mass=[[M]], stiffness=[[k]], damping=[[c]], dof_names=["body"],
                               road_inputs={"road": {"stiffness": {"body": k}, "damping": {"body": c}}},
                               name="1-DOF")


def test_spectral_response_to_xarray_values_units_and_the_closed_form():
    res = spectral_response(_one_dof(), lambda n: GD0 * (n / N0) ** -2.0, spatial_band=(1e-7, 1e5), speed=V,
                            n_points=24001, outputs=["body", "body_vel"])
    ds = res.to_xarray()
    assert ds["psd"].dims == ("output", "frequency")
    assert list(ds["output"].values) == ["body", "body_vel"]
    assert list(ds["output_units"].values) == ["m", "m/s"]
    assert ds["frequency"].attrs["units"] == "Hz"
    assert _units(ds["psd"]) == ["m^2/Hz", "(m/s)^2/Hz"]
    assert _units(ds["rms"]) == ["m", "m/s"] and _units(ds["variance"]) == ["m^2", "(m/s)^2"]
    assert _units(ds["road_psd"]) == "m^2/Hz"
    assert ds.attrs["speed"] == V and ds.attrs["speed_units"] == "m/s"
    np.testing.assert_array_equal(ds["frequency"].values, res.f)
    np.testing.assert_array_equal(ds["psd"].values, res.density)
    np.testing.assert_array_equal(ds["variance"].values, res.variance)
    np.testing.assert_array_equal(ds["road_psd"].values, res.road_psd)
    assert ds["rms"].sel(output="body_vel").item() == res.rms("body_vel")
    assert ds["rms_error"].sel(output="body_vel").item() == res.rms_error("body_vel")
    c = GD0 * N0**2 * V
    sigma2 = np.pi**2 * c * W_N * (1 + 4 * ZETA**2) / (2 * ZETA)
    assert ds["variance"].sel(output="body_vel").item() == pytest.approx(sigma2, rel=2e-6)


def test_spectral_stack_has_the_design_dim_first():
    car = ss.QuarterCar.mini_baja()
    res = spectral_response(ss.stack([car.modal(), car.modal((0.3, 0.1))]), ss.ISO8608Road("C"), speed=V,
                            n_points=401, outputs=["body_accel", "stroke"])
    ds = res.to_xarray()
    assert ds["psd"].dims == ("design", "output", "frequency")
    assert ds["rms"].dims == ("design", "output")
    np.testing.assert_array_equal(ds["design"].values, [0, 1])
    np.testing.assert_array_equal(ds["rms"].sel(output="stroke").values, res.rms("stroke"))
    frame = res.to_pandas()
    assert frame.index.names == ["design", "output", "frequency"] and len(frame) == 2 * 2 * res.f.size


def test_spectral_renamed_names_warn_and_still_work():
    road = ss.ISO8608Road("C")
    model = ss.QuarterCar.mini_baja().modal()
    res = spectral_response(model, road, speed=V, n_points=101)
    with pytest.warns(FutureWarning, match="renamed f"):
        assert res.frequency is res.f
    with pytest.warns(FutureWarning, match="renamed spatial_band"):
        assert res.band == res.spatial_band == (road.n_min, road.n_max)
    with pytest.warns(FutureWarning, match="renamed spatial_band="):
        old = spectral_response(model, lambda n: GD0 * (n / N0) ** -2.0, band=(0.011, 2.83), speed=V, n_points=101)
    new = spectral_response(model, lambda n: GD0 * (n / N0) ** -2.0, spatial_band=(0.011, 2.83), speed=V,
                            n_points=101)
    np.testing.assert_array_equal(old.variance, new.variance)
    with pytest.raises(ss.errors.InvalidParameterError, match="band=.* and spatial_band=.* were both given"):
        spectral_response(model, road, speed=V, band=(0.1, 1.0), spatial_band=(0.1, 1.0))


# ---------------------------------------------------------------- ComfortResult
# A 1 Hz sine of amplitude A: its r.m.s. is A/sqrt(2), weighted by |Wk(1 Hz)| = 0.482 (ISO 2631-1
# Table 3, x1000 = 482, rounded to +-0.0005).  The record's evaluated part (after settle = 10 s, where
# Wk's slowest pole, 0.4 Hz with Q = 1/sqrt(2), has decayed by e^-18) spans whole periods, so the
# sample mean of sin^2 is 1/2 to ~1e-5: abs tolerance 6e-4 on the factor.
def test_comfort_result_to_xarray_and_the_weighted_sine():
    t = np.arange(0, 70001) * 1e-3
    amps = np.array([1.0, 2.0])
    a = amps[:, None] * np.sin(2 * np.pi * t)
    single = iso2631.evaluate((t, a[0]), settle=10.0)
    ds = single.to_xarray()
    assert ds.sizes == {} and ds["a_w"].item() == single.a_w and ds["comfort"].item() == single.comfort
    assert _units(ds["a_w"]) == "m/s^2" and _units(ds["vdv"]) == "m/s^1.75" and _units(ds["crest_factor"]) == ""
    assert ds.attrs["weighting"] == "Wk" and ds.attrs["settle"] == 10.0
    assert ds["a_w"].item() * math.sqrt(2) == pytest.approx(0.482, abs=6e-4)
    stacked = iso2631.evaluate((t, a), settle=10.0).to_xarray()
    assert stacked["a_w"].dims == ("design",) and stacked["comfort"].dims == ("design",)
    np.testing.assert_allclose(stacked["a_w"].values, amps * single.a_w, rtol=1e-12)  # linear in A
    assert list(single.to_pandas().columns)[:2] == ["a_w", "vdv"] and len(single.to_pandas()) == 1


# ---------------------------------------------------------------- RoadHolding, WorkingSpace
# The road_elevation output of a quarter car on SineWave(Y, lambda) at speed v is exactly
# y = Y sin(2 pi v t / lambda).  On t = linspace(0, K P, n) with (n - 1) samples per K whole periods
# plus the closing sample (sin = 0), sum sin^2 = (n - 1)/2 exactly (discrete orthogonality), so the
# sample r.m.s. is Y sqrt((n - 1) / (2 n)).  Past a level L = s Y (0 < s < 1) the sine spends the
# fraction (pi - 2 arcsin s) / (2 pi) of each period; a linearly interpolated crossing is off by about
# (w dt)^2 / (8 w) tan(arcsin s) in time, 6e-8 s here (w dt = 3.1e-3), so abs 2e-6 s over the 8 crossings
# (measured: 4e-7 s).
Y, WAVE, K = 0.02, 5.0, 4  # m, m, periods


def _sine_response(model):
    period = WAVE / V
    t = np.linspace(0.0, K * period, K * 2000 + 1)
    return ss.simulate(model, SineWave(Y, WAVE), speed=V, t=t), period


def test_working_space_and_limit_exceedance_to_xarray_on_an_exact_sine():
    resp, period = _sine_response(ss.QuarterCar.mini_baja().modal())
    s = 0.5
    ws = working_space(resp, "road_elevation", limits=(1.5 * Y, s * Y))
    ds = ws.to_xarray()
    for name in ("rms", "peak", "minimum", "maximum", "rebound_margin", "bump_margin", "margin"):
        assert _units(ds[name]) == "m", name
    for name in ("peak_time", "rebound_time", "exceedance_time"):
        assert _units(ds[name]) == "s", name
    assert ds["rms"].item() == ws.rms and ds["margin"].item() == ws.margin
    assert ds["rebound_exceeded"].item() and not ds["bump_exceeded"].item()
    n = resp.time.size
    assert ds["rms"].item() == pytest.approx(Y * math.sqrt((n - 1) / (2 * n)), rel=1e-12)
    expected = K * period * (math.pi - 2 * math.asin(s)) / (2 * math.pi)
    assert ds["rebound_time"].item() == pytest.approx(expected, abs=2e-6)
    rebound = ws.rebound.to_xarray()
    assert rebound.attrs["side"] == "rebound" and rebound["n_events"].item() == K
    assert rebound["limit"].item() == s * Y and _units(rebound["limit"]) == "m"
    assert rebound["time"].item() == ds["rebound_time"].item()


def test_road_holding_to_xarray_static_load_and_stacks():
    car = ss.QuarterCar.mini_baja()
    resp, _ = _sine_response(car.modal())
    rh = road_holding(resp)
    ds = rh.to_xarray()
    assert ds.attrs["output"] == "tire_force"
    assert _units(ds["static_load"]) == "N" and _units(ds["rms"]) == "N" and _units(ds["rms_ratio"]) == ""
    assert _units(ds["minimum_time"]) == "s" and _units(ds["airborne_time"]) == "s"
    assert ds["rms"].item() == rh.rms and ds["minimum"].item() == rh.minimum
    # the static load is the weight of the corner: (m_s + m_u) g0
    assert ds["static_load"].item() == pytest.approx((car.sprung_mass + car.unsprung_mass) * G0, rel=1e-12)
    assert ds["minimum_ratio"].item() == pytest.approx(rh.minimum / ((car.sprung_mass + car.unsprung_mass) * G0))
    stacked, _ = _sine_response(ss.stack([car.modal(), car.modal((0.3, 0.1))]))
    sds = road_holding(stacked).to_xarray()
    assert sds["rms"].dims == ("design",) and sds.sizes["design"] == 2
    assert sds["rms"].values[0] == pytest.approx(rh.rms, rel=1e-12)  # design 0 is the same car
    assert sds["n_lift_offs"].dims == ("design",)
    frame = working_space(stacked, limits=(0.05, 0.05)).to_pandas()
    assert frame.index.name == "design" and len(frame) == 2


# ---------------------------------------------------------------- FourierSeries, PeriodicResponse
def test_fourier_series_to_xarray_amplitude_of_a_sine():
    amp, period = 0.3, 0.5
    g = fourier_series(lambda t: amp * np.sin(2 * np.pi * t / period + 0.4), period, 4)
    ds = g.to_xarray()
    assert ds["a"].dims == ("harmonic",) and list(ds["harmonic"].values) == [0, 1, 2, 3, 4]
    assert ds["omega"].attrs["units"] == "rad/s" and ds["f"].attrs["units"] == "Hz"
    np.testing.assert_array_equal(ds["a"].values, g.a)
    np.testing.assert_array_equal(ds["phasor"].values, g.phasors)
    np.testing.assert_allclose(ds["f"].values, np.arange(5) / period, rtol=1e-15)
    assert ds["omega"].values[1] == pytest.approx(2 * np.pi / period, rel=1e-15)
    assert ds["amplitude"].values[1] == pytest.approx(amp, rel=1e-12)  # a sine of amplitude A: |c_1| = A
    assert ds.attrs["period"] == period and ds.attrs["period_units"] == "s"
    exact = FourierSeries(a=[2.0, 0.0, 1.0], b=[0.0, 3.0, 0.0], period=2 * np.pi).to_pandas()
    assert list(exact["amplitude"]) == [1.0, 3.0, 1.0]


def test_periodic_response_to_xarray_against_transmissibility():
    car = ss.QuarterCar.mini_baja().modal()
    t = np.linspace(0.0, 0.5, 11)
    resp = periodic_response(car, lambda tt: np.sin(4 * np.pi * tt), 0.5, t, n_max=2)
    assert isinstance(resp, PeriodicResponse)
    ds = resp.to_xarray()
    assert ds["outputs"].dims == ("output", "time") and ds["inputs"].dims == ("input", "time")
    assert ds["time"].attrs["units"] == "s" and ds.attrs["period"] == 0.5
    assert _units(ds["outputs"]) == list(car.output_matrices.units) and _units(ds["inputs"]) == ["m"]
    np.testing.assert_array_equal(ds["outputs"].values, resp.outputs)
    # the steady state of a 2 Hz sine is |T| sin(w t + arg T), T from the frequency response
    h = ss.transmissibility(car, 2.0, output="body")
    np.testing.assert_allclose(ds["outputs"].sel(output="body").values,
                               abs(h) * np.sin(4 * np.pi * t + np.angle(h)), atol=1e-12)


# ---------------------------------------------------------------- ModalError
def test_modal_error_to_xarray_and_the_undamped_frequencies():
    system = ss.QuarterCar.mini_baja().system()
    err = modal_error(system, f=np.geomspace(0.5, 50.0, 31), t=np.linspace(0.0, 1.0, 501))
    ds = err.to_xarray()
    assert ds["frf_full"].dims == ("output", "input", "frequency")
    assert ds["response_full"].dims == ("output", "time")
    assert ds["frequency"].attrs["units"] == "Hz" and _units(ds["frf_error_db"]) == "dB"
    assert _units(ds["natural_frequencies_modal"]) == "rad/s"
    names = list(err.outputs)
    i = names.index("tire_force")
    assert _units(ds["frf_full"])[i] == ["N/m"] and _units(ds["response_full"])[i] == "N"
    np.testing.assert_array_equal(ds["frf_modal"].values, err.frf_modal)
    np.testing.assert_array_equal(ds["frequency"].values, err.f)
    assert ds["peak_error"].sel(output="body").item() == err.peak_error["body"]
    # the modal model's frequencies are the undamped ones: sqrt of the eigenvalues of (K, M)
    w2 = scipy.linalg.eigh(np.asarray(system.stiffness), np.asarray(system.mass), eigvals_only=True)
    np.testing.assert_allclose(np.sort(ds["natural_frequencies_modal"].values), np.sqrt(w2), rtol=1e-12)
    with pytest.warns(FutureWarning, match="renamed f"):
        assert err.frequencies_hz is err.f


def test_weighting_factor_f_hz_is_deprecated():
    with pytest.warns(FutureWarning, match="renamed f="):
        old = iso2631.weighting_factor("Wk", f_hz=1.0)
    assert old == iso2631.weighting_factor("Wk", 1.0) == iso2631.weighting_factor("Wk", f=1.0)
    with pytest.raises(ss.errors.ParameterTypeError, match="f_hz is the old name of f"):
        iso2631.weighting_factor("Wk", 1.0, f_hz=1.0)
    with pytest.raises(ss.errors.ParameterTypeError, match="needs the frequencies f"):
        iso2631.weighting_factor("Wk")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        iso2631.weighting_factor("Wk", [1.0, 2.0])  # the new name is silent
