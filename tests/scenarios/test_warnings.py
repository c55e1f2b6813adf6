"""Scenario warnings: recorded in the result and summary.json, printed by the CLI on stderr, never silenced.

The case: the paper's Mini-Baja quarter car over a 0.15 m half-sine bump 0.5 m long at 10 m/s.  The
bump lifts the wheel (its upward acceleration, about ``h (pi v / L)^2 / 2 = 0.15 * 62.8^2 / 2 = 296 m/s^2``,
is far above g), so :func:`suspension_ss.simulate` raises a :class:`~suspension_ss.LinearityWarning`.
The independent value each check compares with is the warning that the same ``simulate`` call
raises outside any scenario.
"""

import json
import warnings

import pytest

import suspension_ss as ss
from suspension_ss.cli import main
from suspension_ss.scenarios import RecordedWarning, Scenario
from suspension_ss.scenarios.scenario import _recorded

LIFT_OFF = """
name = "Mini-Baja over a big bump"

[vehicle]
model = "quarter_car"
preset = "mini_baja"

[damping]
zeta = [0.5, 0.15]

[road]
type = "bump"
height = "0.15 m"
length = "0.5 m"

[run]
speed = "10 m/s"
duration = "1 s"
dt = "1 ms"
analyses = ["simulate", "road_holding"]
"""

QUIET = LIFT_OFF.replace('height = "0.15 m"', 'height = "1 mm"')


@pytest.fixture(scope="module")
def lift_off_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("warnings") / "lift_off.toml"
    path.write_text(LIFT_OFF)
    return path


@pytest.fixture(scope="module")
def expected(lift_off_file):
    """The LinearityWarning messages of the same simulate call, made directly."""
    scenario = Scenario.from_toml(lift_off_file)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ss.simulate(scenario.model(), scenario.road, speed=scenario.speed, t=scenario.t, method=scenario.method)
    messages = list(dict.fromkeys(str(w.message) for w in caught if w.category is ss.LinearityWarning))
    assert messages, "the case must lift the tire off"
    return messages


def test_run_records_and_raises_the_lift_off_warning(lift_off_file, expected):
    with pytest.warns(ss.LinearityWarning) as caught:
        result = Scenario.from_toml(lift_off_file).run()
    linear = [w for w in result.warnings if w.category == "LinearityWarning"]
    assert [w.message for w in linear] == expected
    # raised again to the caller, once each: not silenced
    assert [str(w.message) for w in caught if w.category is ss.LinearityWarning] == expected
    assert result.scalars["tire_airborne_time"].value > 0
    summary = json.loads(result.to_json())
    assert {"category": "LinearityWarning", "message": expected[0]} in summary["warnings"]
    assert summary["warnings"] == [{"category": w.category, "message": w.message} for w in result.warnings]


def test_quiet_scenario_has_an_empty_warning_list(tmp_path):
    path = tmp_path / "quiet.toml"
    path.write_text(QUIET)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # nothing raised again either
        result = Scenario.from_toml(path).run()
    assert result.warnings == ()
    assert json.loads(result.to_json())["warnings"] == []


def test_cli_prints_each_warning_on_stderr_and_writes_summary(lift_off_file, expected, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["run", str(lift_off_file), "-o", str(out)]) == 0
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    for message in expected:
        assert f"suspension-ss: warning: LinearityWarning: {' '.join(message.split())}" in lines
    assert all(line.startswith("suspension-ss: warning: ") for line in lines)  # one line each, nothing else
    assert len(lines) == len(set(lines))  # deduplicated
    summary = json.loads((out / "summary.json").read_text())
    assert [w["message"] for w in summary["warnings"] if w["category"] == "LinearityWarning"] == expected


def test_recorded_warnings_are_deduplicated_in_order():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        for text, category in (("b", ss.LinearityWarning), ("a", UserWarning), ("b", ss.LinearityWarning),
                               ("a", ss.LinearityWarning)):
            warnings.warn(text, category)
    assert list(_recorded(caught)) == [RecordedWarning("LinearityWarning", "b"), RecordedWarning("UserWarning", "a"),
                                       RecordedWarning("LinearityWarning", "a")]
    assert str(RecordedWarning("LinearityWarning", "b")) == "LinearityWarning: b"
