"""Road profiles: values, exact slopes, combinators, sampled data, bad input."""

import numpy as np
import pytest

from suspension_ss.errors import InvalidParameterError, ParameterTypeError, UnitError
from suspension_ss.roads import (
    CallableProfile,
    CosineBump,
    Flat,
    HalfSineBump,
    Log,
    Pothole,
    Ramp,
    SampledProfile,
    SineBumpTrain,
    SineWave,
    Step,
    as_profile,
    distance_travelled,
    paper_road,
    sequence,
)

from tests.references import FT, MPH  # exact unit factors


def central_difference(profile, s, h=1e-6):
    # Independent check of slope(): O(h^2) ~ 1e-12 truncation, ~1e-10 round-off for these scales.
    return (profile.elevation(s + h) - profile.elevation(s - h)) / (2 * h)


def test_paper_road_is_the_sheets_formula():
    # Figure 6: y(t) = Ampl sin(2 pi / Period * speed * t / 2)^11 for 0 <= t < 4 s, zero after.
    road = paper_road()
    t = np.linspace(0, 6, 6001)
    speed = 10 * MPH
    expected = np.where(t < 4, 0.3 * FT * np.sin(2 * np.pi / (10 * FT) * speed * t / 2) ** 11, 0.0)
    y, ydot = road.time_signal(t, "10 mph")
    # the phase is formed in a different order (pi s / P vs 2 pi / P v t / 2): round-off only
    np.testing.assert_allclose(y, expected, rtol=0, atol=1e-14)
    assert road.length == pytest.approx(4 * speed)
    # peaks of +-0.3 ft every 10 ft of distance (odd power: bump, dip, bump, ...)
    np.testing.assert_allclose(road.elevation(np.array([5, 15, 25]) * FT), [0.3 * FT, -0.3 * FT, 0.3 * FT])
    # exact rate = slope * speed; checked against a central difference of the formula in time
    h = 1e-6
    fd = 0.3 * FT * (np.sin(2 * np.pi / (10 * FT) * speed * (t + h) / 2) ** 11
                     - np.sin(2 * np.pi / (10 * FT) * speed * (t - h) / 2) ** 11) / (2 * h)
    inside = t < 3.99
    np.testing.assert_allclose(ydot[inside], fd[inside], rtol=0, atol=1e-8)


PROFILES = [
    SineBumpTrain("0.3 ft", "10 ft", 11, length="40 ft"),
    SineBumpTrain(0.1, 2.0, 3, start=1.0),
    HalfSineBump(0.1, 0.8, start=1.0),
    CosineBump("4 in", "1 m", start=0.5),
    Ramp(0.2, 2.0, start=1.0),
    Log("0.2 m", at=2.0),
    Pothole(0.05, 0.6, start=1.0, rounded=True),
    SineWave(0.02, 3.0, phase=0.3),
    CallableProfile(lambda s: 0.01 * np.sin(s) ** 2),
]


@pytest.mark.parametrize("profile", PROFILES, ids=lambda p: type(p).__name__)
def test_slope_matches_central_difference(profile):
    s = np.linspace(-0.5, 6.0, 1301) + 1.3e-3  # off the kinks and the log's vertical faces
    np.testing.assert_allclose(profile.slope(s), central_difference(profile, s), rtol=1e-6, atol=1e-7)


def test_bump_shapes_and_heights():
    assert float(HalfSineBump(0.1, 0.8, 1.0).elevation(1.4)) == pytest.approx(0.1)
    assert float(CosineBump(0.1, 1.0, 0.0).elevation(0.5)) == pytest.approx(0.1)
    assert float(CosineBump(0.1, 1.0, 0.0).elevation(1.5)) == 0.0
    np.testing.assert_allclose(Step("2 in", at=1.0).elevation([0.99, 1.0, 5.0]), [0, 2 * 0.0254, 2 * 0.0254])
    np.testing.assert_allclose(Ramp(0.2, 2.0, 1.0).elevation([0.0, 2.0, 3.0, 9.0]), [0, 0.1, 0.2, 0.2])
    # a log of diameter D lying on the road: top at D, faces of height D/2
    log = Log(0.2, at=2.0)
    np.testing.assert_allclose(log.elevation([2.0, 2.0 + 0.1 * np.sqrt(0.75), 2.2]), [0.2, 0.15, 0.0])
    np.testing.assert_allclose(Pothole(0.05, 0.6, 1.0).elevation([0.9, 1.3, 1.7]), [0, -0.05, 0])
    assert float(SineWave(0.02, 4.0).elevation(1.0)) == pytest.approx(0.02)


def test_kinks_take_the_mean_slope():
    # at a kink the one-sided slopes differ; slope() returns their mean
    bump = HalfSineBump(0.1, 0.8, start=1.0)
    k = np.pi / 0.8 * 0.1
    np.testing.assert_allclose(bump.slope([1.0, 1.8]), [k / 2, -k / 2])
    ramp = Ramp(0.2, 2.0, start=1.0)
    np.testing.assert_allclose(ramp.slope([1.0, 2.0, 3.0]), [0.05, 0.1, 0.05])


def test_sum_scale_shift_sequence():
    a, b = CosineBump(0.1, 1.0), SineWave(0.01, 2.0)
    s = np.linspace(0, 3, 31)
    np.testing.assert_allclose((a + b).elevation(s), a.elevation(s) + b.elevation(s))
    np.testing.assert_allclose((a + b).slope(s), a.slope(s) + b.slope(s))
    np.testing.assert_allclose((2 * a).elevation(s), 2 * a.elevation(s))
    np.testing.assert_allclose((-a).slope(s), -a.slope(s))
    np.testing.assert_allclose(a.shifted("1 m").elevation(s + 1), a.elevation(s))
    assert sum([a, b]).elevation(0.5) == pytest.approx(0.1 + 0.01 * np.sin(np.pi / 2))
    road = sequence((0.0, CosineBump(0.05, 1.0)), ("5 m", Pothole(0.03, 0.5)))
    np.testing.assert_allclose(road.elevation([0.5, 5.25, 7.0]), [0.05, -0.03, 0.0])
    with pytest.raises(ParameterTypeError, match="expected \\(start, RoadProfile\\)"):
        sequence((0.0, "bump"))
    with pytest.raises(InvalidParameterError, match="at least one"):
        sequence()


def test_sampled_linear_and_cubic():
    x = np.array([0.0, 1.0, 2.0, 4.0])
    y = np.array([0.0, 0.1, 0.0, 0.2])
    lin = SampledProfile(x, y)
    np.testing.assert_allclose(lin.elevation([0.5, 3.0]), [0.05, 0.1])
    # slopes 0.1, -0.1, 0.1 between knots; the mean at interior knots, one-sided at the ends
    np.testing.assert_allclose(lin.slope([0.5, 1.0, 1.5, 2.0, 4.0]), [0.1, 0.0, -0.1, 0.0, 0.1])
    # a not-a-knot cubic spline reproduces a cubic exactly, so its slope is exact
    xs = np.linspace(0, 2, 9)
    cub = SampledProfile(xs, 0.01 * xs**3, kind="cubic")
    s = np.linspace(0, 2, 37)
    np.testing.assert_allclose(cub.slope(s), 0.03 * s**2, atol=1e-13)
    pch = SampledProfile(xs, 0.01 * xs**3, kind="pchip")
    np.testing.assert_allclose(pch.elevation(xs), 0.01 * xs**3, atol=1e-15)
    with pytest.raises(InvalidParameterError, match="covers 0 to 4 m.*outside='hold'"):
        lin.elevation([5.0])
    np.testing.assert_allclose(SampledProfile(x, y, outside="hold").elevation([9.0]), [0.2])
    np.testing.assert_allclose(SampledProfile(x, y, outside="zero").elevation([-1.0, 9.0]), [0.0, 0.0])
    with pytest.raises(InvalidParameterError, match="strictly increasing"):
        SampledProfile([0, 2, 1], [0, 0, 0])
    with pytest.raises(InvalidParameterError, match="same length"):
        SampledProfile([0, 1, 2], [0, 0])
    with pytest.raises(InvalidParameterError, match="kind="):
        SampledProfile(x, y, kind="quadratic")


def test_sampled_from_csv(tmp_path):
    path = tmp_path / "road.csv"
    path.write_text("distance_ft,height_in\n0,0\n10,6\n20,0\n")
    road = SampledProfile.from_csv(path, distance_column="distance_ft", elevation_column="height_in",
                                   distance_unit="ft", elevation_unit="in")
    assert float(road.elevation(5 * FT)) == pytest.approx(3 * 0.0254)
    assert float(road.slope(5 * FT)) == pytest.approx(6 * 0.0254 / (10 * FT))
    plain = tmp_path / "plain.csv"
    plain.write_text("0,0\n1,0.1\n")
    assert float(SampledProfile.from_csv(plain).elevation(0.5)) == pytest.approx(0.05)
    with pytest.raises(InvalidParameterError, match="is not a column"):
        SampledProfile.from_csv(path, distance_column="x")


def test_callable_profile_slope_and_errors():
    road = as_profile(lambda s: 0.05 * np.sin(2.0 * s))
    s = np.linspace(0, 5, 51)
    # fourth-order difference of the function itself: error ~ h^4 y^(5) ~ 1e-12
    np.testing.assert_allclose(road.slope(s), 0.1 * np.cos(2.0 * s), atol=1e-9)
    with pytest.raises(InvalidParameterError, match="returned elevation nan at distance 1"):
        as_profile(lambda s: np.where(s > 0.5, np.nan, 0.0)).elevation(np.array([0.0, 1.0]))
    with pytest.raises(InvalidParameterError, match="shape \\(\\) for distances of shape \\(3,\\).*vectorised"):
        as_profile(lambda s: 1.0).elevation(np.zeros(3))
    with pytest.raises(ParameterTypeError, match="road=.*expected"):
        as_profile(3.0)


def test_speed_and_distance():
    t = np.linspace(0, 2, 201)
    s, _ = distance_travelled(t, "10 mph")
    np.testing.assert_allclose(s, 10 * MPH * t)
    # a speed profile v = 1 + t integrates to s = t + t^2/2; trapezoid error is zero for linear v
    s2, v2 = distance_travelled(t, lambda tt: 1.0 + tt)
    np.testing.assert_allclose(s2, t + t**2 / 2, atol=1e-12)
    np.testing.assert_allclose(v2, 1 + t)
    for bad in (0.0, -3.0, "-5 mph"):
        with pytest.raises(InvalidParameterError, match="speed=.*positive"):
            distance_travelled(t, bad)
    with pytest.raises(UnitError, match="speed"):
        distance_travelled(t, "10 kg")
    with pytest.raises(InvalidParameterError, match="speed\\(t\\) returned"):
        distance_travelled(t, lambda tt: 1.0 - tt)


def test_profile_parameter_validation():
    with pytest.raises(InvalidParameterError, match="period=0: expected a positive length"):
        SineBumpTrain(0.1, 0.0)
    with pytest.raises(InvalidParameterError, match="power"):
        SineBumpTrain(0.1, 1.0, power=0)
    with pytest.raises(UnitError, match="length"):
        CosineBump(0.1, "1 s")
    assert np.all(Flat().elevation(np.ones(4)) == 0)


# ------------------------------------------------------------------ ISO 8608
from suspension_ss.roads import CLASSES, ISO8608Road, iso8608_psd, iso8608_time_psd


def test_iso8608_levels():
    # ISO 8608 geometric means at n0 = 0.1 cycles/m, 1e-6 m^3: A 16 ... H 262144 (factor 4 per class)
    expected = {"A": 16, "B": 64, "C": 256, "D": 1024, "E": 4096, "F": 16384, "G": 65536, "H": 262144}
    for cls, value in expected.items():
        assert CLASSES[cls] == pytest.approx(value * 1e-6)
        assert float(iso8608_psd(0.1, cls)) == pytest.approx(value * 1e-6)
    # G_d(n) = G_d(n0) (n/n0)^-2: a decade up in n is 100x down
    assert float(iso8608_psd(1.0, "D")) == pytest.approx(1024e-6 / 100)
    assert float(iso8608_psd(0.1, 3e-4)) == pytest.approx(3e-4)


@pytest.mark.parametrize("cls", ["A", "C", "E"])
def test_iso8608_psd_matches_class_by_welch(cls):
    from scipy.signal import welch

    road = ISO8608Road(cls, length=400, seed=3)
    dx = 0.05  # Nyquist 10 cycles/m > n_max = 2.83
    s = np.arange(0, 400, dx)
    y = road.elevation(s)
    # mean square over one period is exactly sum A_k^2 / 2 (discrete orthogonality)
    assert np.mean(y**2) == pytest.approx(road.variance, rel=1e-9)
    # ... which approximates the integral of G_d over the band: G_d(n0) n0^2 (1/n_min - 1/n_max)
    band_power = CLASSES[cls] * 0.1**2 * (1 / 0.011 - 1 / 2.83)
    assert road.variance == pytest.approx(band_power, rel=0.05)
    f, p = welch(y, fs=1 / dx, nperseg=int(50 / dx))
    band = (f >= 0.05) & (f <= 1.5)
    ratio = p[band] / iso8608_psd(f[band], cls)
    # random phases give a Welch estimate within ~30% per bin (8 segments x several harmonics a bin);
    # the median over the band is much tighter
    assert np.median(ratio) == pytest.approx(1.0, abs=0.1)
    assert np.all((ratio > 0.6) & (ratio < 1.6))
    slope = np.polyfit(np.log(f[band]), np.log(p[band]), 1)[0]
    assert slope == pytest.approx(-2.0, abs=0.1)


def test_iso8608_time_domain_psd():
    from scipy.signal import welch

    speed = 20.0
    road = ISO8608Road("D", length=800, seed=11)
    t = np.arange(0, 40, 1 / 200)  # one period of road at 20 m/s
    y, ydot = road.time_signal(t, speed)
    f, p = welch(y, fs=200, nperseg=1000)
    band = (f >= 1.0) & (f <= 30.0)
    # G_d(f) = G_d(f/v) / v
    ratio = p[band] / iso8608_time_psd(f[band], speed, "D")
    assert np.median(ratio) == pytest.approx(1.0, abs=0.1)
    # the exact slope: ydot against a central difference of the profile in distance
    s = speed * t[:200]
    fd = (road.elevation(s + 1e-6) - road.elevation(s - 1e-6)) / 2e-6
    np.testing.assert_allclose(ydot[:200], speed * fd, rtol=0, atol=1e-6 * np.max(np.abs(ydot)))


def test_iso8608_reproducible_and_validated():
    a = ISO8608Road("B", seed=42).elevation(np.linspace(0, 50, 101))
    b = ISO8608Road("B", seed=42).elevation(np.linspace(0, 50, 101))
    c = ISO8608Road("B", seed=43).elevation(np.linspace(0, 50, 101))
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    g1 = ISO8608Road("B", seed=np.random.default_rng(5))
    g2 = ISO8608Road("B", seed=np.random.default_rng(5))
    np.testing.assert_array_equal(g1.phases, g2.phases)
    # periodic with period L
    road = ISO8608Road("C", length=100, seed=1)
    np.testing.assert_allclose(road.elevation([3.0]), road.elevation([103.0]), atol=1e-12)
    with pytest.raises(InvalidParameterError, match="road_class='Z'.*'A'"):
        ISO8608Road("Z")
    with pytest.raises(ParameterTypeError, match="seed="):
        ISO8608Road("A", seed="abc")
    with pytest.raises(InvalidParameterError, match="n_min=.*n_max="):
        ISO8608Road("A", n_min=3.0, n_max=1.0)
    with pytest.raises(InvalidParameterError, match="road_class=-1"):
        ISO8608Road(-1.0)


def test_quantities_and_callables_found_in_review():
    from suspension_ss.units import unit_registry

    q = unit_registry().Quantity
    bump = CosineBump(0.1, 1.0)
    # times in ms are converted, not stripped (250 ms at 2 m/s is the bump's crest at 0.5 m)
    y, ydot = bump.time_signal(q([250.0, 100.0], "ms"), 2.0)
    np.testing.assert_allclose(y, bump.elevation([0.5, 0.2]))
    np.testing.assert_allclose(ydot, 2.0 * bump.slope([0.5, 0.2]))
    with pytest.raises(UnitError, match="t=.*expected a time"):
        bump.time_signal(q([1.0], "m"), 2.0)
    # sampled elevations with units: mm converted, kg refused with the package's error
    np.testing.assert_allclose(SampledProfile([0, 1, 2], q([0, 10, 0], "mm")).elevation([0.5]), [0.005])
    with pytest.raises(UnitError, match="elevation=.*expected a length"):
        SampledProfile([0, 1, 2], q([0, 10, 0], "kg"))
    with pytest.raises(ParameterTypeError, match="slope_func=3"):
        CallableProfile(np.sin, 3)
    with pytest.raises(ParameterTypeError, match="complex"):
        as_profile(lambda s: 1j * s).elevation([1.0])
    with pytest.raises(InvalidParameterError, match="waviness=nan"):
        ISO8608Road("C", waviness=float("nan"))
