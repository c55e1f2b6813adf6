"""The named sweep metrics on the half car: per axle, against single simulations and the metrics by hand.

Each metric of ``ss.sweep`` (a stack of designs) is recomputed from one ``ss.simulate``
of each design alone: the r.m.s. with numpy, the static tire loads from the car's
masses and geometry (``m g b / L + m_u g`` at the front, ``m g a / L + m_u g`` at the
rear, g = 9.80665 m/s^2, CGPM 1901), and ``a_w`` through the ISO 2631 weighting of
:func:`suspension_ss.iso2631.weighted_signal` after the settling time.

Tolerance budget: the stack and the single design run the same first-order-hold
recursion on the same form; they differ only in the rounding of batched matrix
products, ~1e-16 per step relative, growing at most linearly over 4 000 steps:
< 1e-12 relative.  ``RTOL = 1e-10`` leaves a factor 100 of margin.
"""

import dataclasses
import math

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import iso2631

RTOL = 1e-10
G = 9.80665  # standard gravity, CGPM 1901 (exact)
METRICS = ["a_w", "tire_load_rms", "travel_rms"]
DAMPERS = [300.0, 900.0]  # front wheel dampers (N s/m)
ROAD = ss.ISO8608Road("C", length=200.0, seed=1)
SPEED = 15 / 3.6
T = np.arange(4001) * 2e-3  # 8 s: the Wk settling time (3.89 s) plus the 1 s MTVV window, with room


def _car(front_damping):
    return dataclasses.replace(ss.HalfCar.mini_baja(), zeta=None, front_damping=front_damping)


def _static_loads(car):
    weight, length = car.body_mass * G, car.front_distance + car.rear_distance
    return {"front": weight * car.rear_distance / length + car.front_unsprung_mass * G,
            "rear": weight * car.front_distance / length + car.rear_unsprung_mass * G}


def _by_hand(car, road=ROAD, speed=SPEED, t=T):
    """The three metrics of one design from its own simulation."""
    resp = ss.simulate(car.system(), road, speed=speed, t=t)
    dt = t[1] - t[0]
    weighted = iso2631.weighted_signal(t, resp.output("body_accel_seat"), "Wk")
    start = math.ceil(iso2631.settling_time("Wk") / dt - 1e-9)
    loads = _static_loads(car)
    rms = {name: float(np.sqrt(np.mean(resp.output(name) ** 2))) for name in resp.output_labels}
    return {"a_w": float(np.sqrt(np.mean(weighted[start:] ** 2))),
            "tire_load_rms": {axle: rms[f"tire_force_{axle}"] / loads[axle] for axle in ("front", "rear")},
            "travel_rms": {axle: rms[f"suspension_travel_{axle}"] for axle in ("front", "rear")}}


@pytest.fixture(scope="module")
def ds():
    return ss.sweep(_car, {"front_damping": DAMPERS}, road=ROAD, speed=SPEED, t=T, metrics=METRICS,
                    progress=False)


def test_half_car_sweep_has_an_axle_dimension(ds):
    assert ds["a_w"].dims == ("front_damping",)  # comfort is at the seat: one value per design
    for name in ("tire_load_rms", "travel_rms"):
        assert ds[name].dims == ("front_damping", "axle")
    assert list(ds["axle"].values) == ["front", "rear"]
    assert ds["tire_load_rms"].attrs["units"] == "" and ds["travel_rms"].attrs["units"] == "m"


@pytest.mark.parametrize("i", range(len(DAMPERS)))
def test_half_car_sweep_matches_single_simulations_per_axle(ds, i):
    hand = _by_hand(_car(DAMPERS[i]))
    assert ds["a_w"].values[i] == pytest.approx(hand["a_w"], rel=RTOL)
    for axle in ("front", "rear"):
        cell = {"front_damping": DAMPERS[i], "axle": axle}
        assert float(ds["tire_load_rms"].sel(cell)) == pytest.approx(hand["tire_load_rms"][axle], rel=RTOL)
        assert float(ds["travel_rms"].sel(cell)) == pytest.approx(hand["travel_rms"][axle], rel=RTOL)
    # the front damper matters more at the front: the two axles are not one number repeated
    assert ds["travel_rms"].values[i, 0] != ds["travel_rms"].values[i, 1]


def test_half_car_spectral_sweep_per_axle():
    ds = ss.sweep(_car, {"front_damping": DAMPERS}, road=ROAD, speed=SPEED, metrics=METRICS, method="spectral",
                  progress=False)
    for i, c in enumerate(DAMPERS):
        car = _car(c)
        spec = ss.spectral_response(car.system(), ROAD, speed=SPEED)
        loads = _static_loads(car)
        # the same spectral integrals, one design alone: rounding only (budget as above)
        assert ds["a_w"].values[i] == pytest.approx(spec.weighted_rms("body_accel_seat", "Wk"), rel=RTOL)
        for j, axle in enumerate(("front", "rear")):
            assert ds["tire_load_rms"].values[i, j] == pytest.approx(
                spec.rms(f"tire_force_{axle}") / loads[axle], rel=RTOL)
            assert ds["travel_rms"].values[i, j] == pytest.approx(spec.rms(f"suspension_travel_{axle}"), rel=RTOL)


SCENARIO = """
name = "Half-car front damper sweep"

[vehicle]
model = "half_car"
preset = "mini_baja"
tires = true

[damping]
physical = true

[road]
type = "iso8608"
class = "C"
length = "200 m"
seed = 1

[run]
speed = "15 km/h"
duration = "8 s"
dt = "2 ms"
analyses = ["sweep"]

[sweep]
parameter = "front_damping"
values = ["300 N*s/m", "900 N*s/m"]
metrics = ["a_w", "tire_load_rms", "travel_rms"]
method = "time"
"""


def test_half_car_scenario_sweep_per_axle(tmp_path):
    path = tmp_path / "half_car_sweep.toml"
    path.write_text(SCENARIO)
    scenario = ss.Scenario.from_toml(path)
    result = scenario.run()
    table = result.tables["sweep"]
    assert table.columns == ("front_damping", "a_w", "tire_load_rms_front", "tire_load_rms_rear",
                             "travel_rms_front", "travel_rms_rear")
    assert table.units == ("N*s/m", "m/s^2", "", "", "m", "m")
    np.testing.assert_array_equal(table.data[:, 0], DAMPERS)
    for i, c in enumerate(DAMPERS):
        car = dataclasses.replace(scenario.car, zeta=None, front_damping=c)
        hand = _by_hand(car, scenario.road, scenario.speed, np.asarray(scenario.t))
        row = dict(zip(table.columns, table.data[i]))
        assert row["a_w"] == pytest.approx(hand["a_w"], rel=RTOL)
        for axle in ("front", "rear"):
            assert row[f"tire_load_rms_{axle}"] == pytest.approx(hand["tire_load_rms"][axle], rel=RTOL)
            assert row[f"travel_rms_{axle}"] == pytest.approx(hand["travel_rms"][axle], rel=RTOL)
    k = int(np.argmin(table.data[:, 2]))
    assert result.scalars["sweep_tire_load_rms_front_min"].value == table.data[k, 2]


def test_half_car_monte_carlo_keeps_the_axle_and_optimize_refuses_it():
    result = ss.monte_carlo(_car, {"front_damping": 600.0}, tolerances={"front_damping": "10%"}, seeds=2, n=3,
                            road_factory=lambda seed: ss.ISO8608Road("C", length=200.0, seed=seed), speed=SPEED,
                            metrics=["a_w", "travel_rms"], method="spectral", progress=False)
    samples, summary = result.samples, result.summary
    assert samples["travel_rms"].dims == ("seed", "draw", "axle") and samples["a_w"].dims == ("seed", "draw")
    # the summary is per axle: the mean over the six samples of each axle, by numpy
    for axle in ("front", "rear"):
        mean = float(summary["travel_rms"].sel(statistic="mean", axle=axle))
        assert mean == pytest.approx(float(np.mean(samples["travel_rms"].sel(axle=axle).values)), rel=1e-14)
    with pytest.raises(ss.InvalidParameterError, match=r"metric 'travel_rms' has one value per axle"):
        ss.optimize(_car, {"front_damping": (300.0, 1500.0)}, objective="travel_rms", road=ROAD, speed=SPEED,
                    method="spectral")
