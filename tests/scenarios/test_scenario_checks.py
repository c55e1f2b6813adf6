"""Scenario files: repeated analyses and sweep values and empty names refused.

Moved verbatim from tests/test_probe_api.py (issue 16: tests laid out like the package)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

import suspension_ss as ss  # noqa: E402
from suspension_ss.scenarios.schema import ScenarioValueError  # noqa: E402

@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def model():
    return ss.QuarterCar.mini_baja().modal()


# ------------------------------------------------------------- 8: scenarios
_SCENARIO = {"vehicle": {"model": "quarter_car", "preset": "mini_baja"}, "road": {"type": "paper"},
             "run": {"analyses": ["modes"]}}


def test_scenario_refuses_repeated_analyses():
    data = {**_SCENARIO, "run": {"analyses": ["modes", "modes"]}}
    with pytest.raises(ScenarioValueError, match=r"\[run\] analyses: repeats 'modes' \(items 0 and 1\)"):
        ss.Scenario.from_dict(data)
    assert ss.Scenario.from_dict(_SCENARIO).analyses == ("modes",)


def test_scenario_refuses_repeated_sweep_values():
    data = {**_SCENARIO, "run": {"analyses": ["sweep"]}, "damping": {"physical": True},
            "sweep": {"parameter": "sprung_mass", "values": [100.0, "100 kg"], "metrics": ["a_w"]}}
    with pytest.raises(ScenarioValueError, match=r"\[sweep\] values: repeats 100.0"):
        ss.Scenario.from_dict(data)


@pytest.mark.parametrize("name", ["", "   "])
def test_scenario_refuses_an_empty_name(name):
    with pytest.raises(ScenarioValueError, match=r"name=.* is empty"):
        ss.Scenario.from_dict({**_SCENARIO, "name": name})
    assert ss.Scenario.from_dict({**_SCENARIO, "name": "study"}).name == "study"
