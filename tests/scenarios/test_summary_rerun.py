"""summary.json describes its study: the resolved inputs, grids, versions and file identity rerun it alone.

The rerun builds the scenario from ``summary.json`` only (``Scenario.from_summary``), in another working
folder, and compares every number with the first run's.  The same inputs take the same code path on the
same machine, so the numbers are the same floats: compared exactly (``==`` on the floats ``repr`` wrote
to JSON, which round-trip), with no tolerance to budget.
"""

import hashlib
import json
import platform
import warnings
from pathlib import Path

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.cli import main
from suspension_ss.scenarios import Scenario, ScenarioKeyError, ScenarioSyntaxError

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenarios"

CSV_ROAD = """
name = "csv road"
[vehicle]
model = "quarter_car"
preset = "mini_baja"
sprung_mass = "180 lb"
[road]
type = "csv"
path = "road.csv"
[run]
speed = "3 m/s"
duration = "2 s"
dt = "2 ms"
analyses = ["modes", "simulate", "comfort", "road_holding", "working_space", "transmissibility"]
[outputs]
n_f = 50
settle = "0.5 s"
"""


def _run_cli(scenario: Path, out: Path) -> dict:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the run's own warnings are recorded in the summary
        assert main(["run", str(scenario), "-o", str(out)]) == 0
    return json.loads((out / "summary.json").read_text())


def _rerun(summary_path: Path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return Scenario.from_summary(summary_path).run()


def _cases(tmp_path):
    (tmp_path / "road.csv").write_text("s,y\n0,0\n2,0\n2.5,0.02\n3,0\n20,0\n")
    (tmp_path / "csv_road.toml").write_text(CSV_ROAD)
    return {"paper": EXAMPLES / "mini_baja_paper.toml", "sweep": EXAMPLES / "damping_sweep.toml",
            "half": EXAMPLES / "half_car_class_c.toml", "csv": tmp_path / "csv_road.toml"}


@pytest.mark.parametrize("case", ["paper", "sweep", "half", "csv"])
def test_summary_alone_reruns_the_study_to_the_same_floats(case, tmp_path, monkeypatch, capsys):
    scenario = _cases(tmp_path)[case]
    out = tmp_path / "out"
    summary = _run_cli(scenario, out)
    capsys.readouterr()
    # only summary.json, moved elsewhere and read from another working folder
    alone = tmp_path / "elsewhere" / "summary.json"
    alone.parent.mkdir()
    alone.write_text((out / "summary.json").read_text())
    monkeypatch.chdir(alone.parent)
    again = _rerun(alone)
    assert again.summary()["inputs"] == summary["inputs"]
    first = summary["scalars"]
    assert set(again.scalars) == set(first)
    for key, scalar in again.scalars.items():
        value = first[key]["value"]
        assert (value is None and not np.isfinite(scalar.value)) or scalar.value == value, key
        assert scalar.unit == first[key]["unit"], key
    assert dict(again.labels) == summary["labels"]
    for name, table in again.tables.items():  # every table to the last digit of its CSV
        assert table.to_csv() == (out / f"{name}.csv").read_text(), name


def test_summary_records_the_file_inputs_grid_and_versions(tmp_path, capsys):
    scenario = _cases(tmp_path)["csv"]
    summary = _run_cli(scenario, tmp_path / "out")
    sc = summary["scenario"]
    # the file: an absolute path, its name, and the sha256 of its bytes (independently hashed here)
    assert Path(sc["path"]).is_absolute() and Path(sc["path"]) == scenario.resolve()
    assert sc["file"] == "csv_road.toml"
    assert sc["sha256"] == hashlib.sha256(scenario.read_bytes()).hexdigest()
    inputs = summary["inputs"]
    # the car resolved with units: 180 lb = 180 * 0.45359237 kg (the pound's definition); pint's conversion
    # and this product each round once, so they agree to a few ulp (4 eps budgeted)
    number, unit = inputs["vehicle"]["sprung_mass"].split()
    assert unit == "kg" and float(number) == pytest.approx(180 * 0.45359237, rel=4 * np.finfo(float).eps)
    assert inputs["vehicle"] == ss.QuarterCar.from_dict(inputs["vehicle"]).to_dict()
    assert inputs["run"] == {"speed": "3.0 m/s", "duration": "2.0 s", "dt": "0.002 s", "method": "recursive",
                             "analyses": ["modes", "simulate", "comfort", "road_holding", "working_space",
                                          "transmissibility"]}
    # the road: its data file by absolute path and hash
    road_csv = (tmp_path / "road.csv").resolve()
    assert inputs["road"]["path"] == str(road_csv)
    assert summary["road"]["sha256"] == hashlib.sha256(road_csv.read_bytes()).hexdigest()
    # the grids: 2 s at 2 ms is 1001 samples; the transmissibility's 50 points from 0.1 to 100 Hz
    assert summary["grid"]["time"] == {"start": 0.0, "dt": 0.002, "samples": 1001, "end": 2.0, "unit": "s"}
    assert summary["grid"]["frequency"] == {"f_min": 0.1, "f_max": 100.0, "points": 50,
                                            "spacing": "logarithmic", "unit": "Hz"}
    versions = summary["versions"]
    assert set(versions) == {"suspension_ss", "numpy", "scipy", "control", "python", "platform"}
    assert versions["numpy"] == np.__version__
    assert versions["python"] == platform.python_version()
    assert versions["suspension_ss"] == summary["suspension_ss_version"]


def test_an_iso8608_road_records_its_seed_and_defaults(tmp_path, capsys):
    summary = _run_cli(EXAMPLES / "damping_sweep.toml", tmp_path / "out")
    road = summary["inputs"]["road"]
    # the file gives class C and seed 2; the length and band are ISO8608Road's defaults, written out
    assert road["seed"] == 2 == summary["road"]["seed"]
    road_object = ss.roads.ISO8608Road("C")
    assert road["length"] == f"{road_object.length!r} m" and road["n_max"] == f"{road_object.n_max!r} 1/m"
    assert summary["inputs"]["sweep"]["values"][0] == "500.0 N*s/m"


def test_a_summary_without_inputs_is_a_typed_error(tmp_path):
    old = tmp_path / "summary.json"
    old.write_text(json.dumps({"scalars": {}}))
    with pytest.raises(ScenarioKeyError, match="no 'inputs' table"):
        Scenario.from_summary(old)
    with pytest.raises(ScenarioSyntaxError, match="cannot read the summary"):
        Scenario.from_summary(tmp_path / "missing.json")
