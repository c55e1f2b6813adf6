"""ss.monte_carlo: samples equal their designs alone; statistics; errors and partial results."""

import numpy as np
import pytest
import scipy.stats

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, ParameterTypeError
from suspension_ss.sweeps import SweepError, monte_carlo
from suspension_ss.sweeps.montecarlo import STATISTICS


def build(sprung_mass, suspension_damping, tire_damping=110.0):
    return ss.QuarterCar(sprung_mass, "0.30 slug", 11192.0, "75 lbf/in", suspension_damping, tire_damping)


def test_time_samples_equal_each_design_alone_and_the_statistics_are_right(t):
    nominal = {"sprung_mass": "5.4 slug", "suspension_damping": 700.0}
    res = monte_carlo(build, nominal, tolerances={"sprung_mass": "5%", "suspension_damping": 50.0},
                      seeds=[1, 2], road_factory=lambda s: ss.ISO8608Road("C", seed=s), speed=10.0, t=t,
                      metrics=["a_w", "tire_load_rms"], n=3, progress=False)
    samples = res.samples
    assert samples["a_w"].dims == ("seed", "draw") and samples["a_w"].shape == (2, 3)
    assert samples["sprung_mass"].attrs["units"] == "slug" and res.n_samples == 6
    for i, s in enumerate([1, 2]):
        for j in range(3):
            car = build(samples["sprung_mass"].values[j] * ss.unit_registry()("slug"),
                        float(samples["suspension_damping"].values[j]))
            resp = ss.simulate(car.system(), ss.ISO8608Road("C", seed=s), speed=10.0, t=t)
            assert samples["a_w"].values[i, j] == pytest.approx(ss.iso2631.evaluate(resp).a_w, rel=1e-12)
    v = samples["a_w"].values.ravel()
    half = scipy.stats.t.ppf(0.975, v.size - 1) * v.std(ddof=1) / np.sqrt(v.size)
    summary = res.summary["a_w"]
    assert list(res.summary["statistic"].values) == list(STATISTICS)
    np.testing.assert_allclose(summary.values[:4], [v.mean(), v.std(ddof=1), v.mean() - half, v.mean() + half],
                               rtol=1e-12)
    assert res.interval("a_w") == pytest.approx((v.mean() - half, v.mean() + half))
    assert summary.attrs["units"] == "m/s^2"


def test_draws_are_reproducible_and_scatter_as_asked(base):
    kwargs = dict(tolerances={"suspension_damping": 70.0}, seeds=[0], speed=10.0, metrics=["a_w"],
                  domain="spectral", n=200, progress=False)
    a = monte_carlo(base.replace, {"suspension_damping": 700.0}, seed=5, **kwargs)
    b = monte_carlo(base.replace, {"suspension_damping": 700.0}, seed=5, **kwargs)
    np.testing.assert_array_equal(a.samples["a_w"].values, b.samples["a_w"].values)
    draws = a.samples["suspension_damping"].values
    assert abs(draws.mean() - 700.0) < 3 * 70.0 / np.sqrt(200) and 0.8 < draws.std() / 70.0 < 1.2


def test_road_variability_only(base, t_modal, modal_car):
    res = monte_carlo(lambda zeta: modal_car.replace(zeta=zeta), {"zeta": (0.3, 0.15)}, seeds=3, speed=10.0,
                      t=t_modal, metrics=["a_w"], progress=False)
    assert res.samples["a_w"].shape == (3, 1) and np.ptp(res.samples["a_w"].values) > 0


def test_bad_inputs(base):
    kwargs = dict(speed=10.0, metrics=["a_w"], domain="spectral", progress=False)
    with pytest.raises(InvalidParameterError, match="tolerances names \\['tire_damping'\\]"):
        monte_carlo(base.replace, {"suspension_damping": 700.0}, tolerances={"tire_damping": 1.0}, **kwargs)
    with pytest.raises(InvalidParameterError, match="seeds is empty"):
        monte_carlo(base.replace, {"suspension_damping": 700.0}, seeds=[], **kwargs)
    with pytest.raises(ParameterTypeError, match="expected a mapping"):
        monte_carlo(base.replace, [700.0], **kwargs)
    with pytest.raises(InvalidParameterError, match="confidence=1.5"):
        monte_carlo(base.replace, {"suspension_damping": 700.0}, confidence=1.5, **kwargs)
    with pytest.raises(InvalidParameterError, match="standard deviation >= 0"):
        monte_carlo(base.replace, {"suspension_damping": 700.0}, tolerances={"suspension_damping": -1.0}, **kwargs)


def test_failing_draw_keeps_the_completed_samples(flaky):
    with pytest.raises(SweepError, match="no damper that stiff") as info:
        monte_carlo(flaky, {"suspension_damping": 1000.0}, tolerances={"suspension_damping": "30%"}, seeds=[0],
                    speed=10.0, metrics=["a_w"], domain="spectral", n=40, batch_size=5, seed=4, progress=False)
    partial = info.value.partial
    done = partial["completed"].values.ravel()
    assert done[:15].all() and not done[15:].any()  # draw 15 is the first above 1500 N s/m (seed 4)
    assert info.value.design == 15
    assert np.isfinite(partial["a_w"].values.ravel()[done]).all()


def test_plain_string_nominals_reach_the_builder_as_strings(base):
    # fixed: every nominal string went through pint, so a categorical "C" reached the builder as
    # 1 coulomb (and "m" as 1 metre); only a number with a unit ("5.4 slug") is a quantity
    seen = []

    def build(suspension_damping, label):
        seen.append(label)
        return base.replace(suspension_damping=suspension_damping)

    monte_carlo(build, {"suspension_damping": "700 N s/m", "label": "C"}, seeds=[0], speed=10.0,
                metrics=["a_w"], domain="spectral", progress=False)
    assert seen and all(label == "C" and isinstance(label, str) for label in seen)
