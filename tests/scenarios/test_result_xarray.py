"""``to_xarray()`` of a ScenarioResult and its tables, against the scenario file and the model."""

from pathlib import Path

import numpy as np
import pytest

import suspension_ss as ss

PAPER = Path(__file__).resolve().parents[2] / "examples" / "scenarios" / "mini_baja_paper.toml"


@pytest.fixture(scope="module")
def result():
    return ss.Scenario.from_toml(PAPER).run()


def test_tables_to_xarray(result):
    time = result.tables["time"].to_xarray()
    assert time["body"].dims == ("time",) and time["time"].attrs["units"] == "s"
    assert time["body_accel"].attrs["units"] == "m/s^2" and time["tire_force"].attrs["units"] == "N"
    np.testing.assert_array_equal(time["body"].values, result.tables["time"].column("body"))
    freq = result.tables["transmissibility"].to_xarray()
    assert freq["body_magnitude"].dims == ("frequency",) and freq["frequency"].attrs["units"] == "Hz"
    # the file asks for 400 log-spaced frequencies from 0.1 Hz to 100 Hz
    np.testing.assert_allclose(freq["frequency"].values, np.geomspace(0.1, 100.0, 400), rtol=1e-12)


def test_scenario_result_to_xarray(result):
    ds = result.to_xarray()
    assert ds["a_w"].dims == () and ds["a_w"].attrs["units"] == "m/s^2"
    assert ds["a_w"].item() == result.scalars["a_w"].value
    assert ds["comfort"].item() == result.labels["comfort"]
    assert ds["body"].dims == ("time",) and ds["body_magnitude"].dims == ("frequency",)
    assert ds.attrs["scenario"] == result.scenario.name
    # the first mode of the modal model (zeta = 0.5, 0.15 in the file) in Hz: sqrt(eig(K, M)) / 2 pi
    model = ss.QuarterCar.mini_baja().modal((0.5, 0.15))
    assert ds["mode_1_complex_natural_frequency_hz"].item() == pytest.approx(
        model.natural_frequencies[0] / (2 * np.pi), rel=1e-12)
    assert ds["mode_1_complex_natural_frequency_hz"].attrs["units"] == "Hz"
