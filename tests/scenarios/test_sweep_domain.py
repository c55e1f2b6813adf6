"""The [sweep] table names its domain ``domain`` (``method`` names the [run] solver); the old key still reads."""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.roads import ISO8608Road
from suspension_ss.scenarios import Scenario, ScenarioValueError

BASE = """
[vehicle]
model = "quarter_car"
preset = "mini_baja"
[road]
type = "iso8608"
class = "C"
seed = 2
[run]
speed = "10 m/s"
analyses = ["sweep"]
[sweep]
parameter = "sprung_mass"
values = [150.0, 200.0]
metrics = ["a_w"]
"""


def _run(tmp_path, extra):
    path = tmp_path / "s.toml"
    path.write_text(BASE + extra)
    return Scenario.from_toml(path)


@pytest.mark.parametrize("key", ["domain", "method"])
def test_sweep_domain_key_and_its_old_name(tmp_path, key):
    scenario = _run(tmp_path, f'{key} = "spectral"\n')
    result = scenario.run()
    car = scenario.car
    ds = ss.sweep(lambda sprung_mass: car.replace(sprung_mass=sprung_mass), {"sprung_mass": [150.0, 200.0]},
                  road=ISO8608Road("C", seed=2), speed=10.0, metrics=["a_w"], domain="spectral", progress=False)
    # the same builder inputs and the same spectral integral: identical floats
    np.testing.assert_array_equal(result.tables["sweep"].column("a_w"), ds["a_w"].values)


def test_sweep_domain_and_method_together_are_refused(tmp_path):
    with pytest.raises(ScenarioValueError, match="give domain only"):
        _run(tmp_path, 'domain = "spectral"\nmethod = "spectral"\n')
