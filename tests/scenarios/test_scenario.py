"""Scenario files: the shipped studies give the library's numbers; cars round-trip through dicts and TOML."""

import json
import warnings
from pathlib import Path

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import iso2631
from suspension_ss.roads import ISO8608Road, paper_road
from suspension_ss.scenarios import (
    Scenario,
    ScenarioKeyError,
    ScenarioSyntaxError,
    ScenarioTypeError,
    ScenarioUnitError,
    ScenarioValueError,
)

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenarios"


def _write(tmp_path, text, name="s.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


BASE = """
[vehicle]
model = "quarter_car"
preset = "mini_baja"

[road]
type = "paper"

[run]
analyses = ["modes"]
"""


def test_paper_scenario_equals_the_library():
    result = Scenario.from_toml(EXAMPLES / "mini_baja_paper.toml").run()
    car = ss.QuarterCar.mini_baja()
    model = car.modal((0.5, 0.15))
    s = {k: v.value for k, v in result.scalars.items()}
    assert s["mode_1_undamped_natural_frequency_rad_s"] == model.natural_frequencies[0]  # 8.705 rad/s, the paper's
    assert round(s["mode_1_undamped_natural_frequency_rad_s"], 3) == 8.705
    t = np.arange(4001) * 1e-3
    resp = ss.simulate(model, paper_road("10 mph", "4 s"), speed="10 mph", t=t)
    assert s["peak_body"] == resp.peak("body")[0]
    comfort = iso2631.evaluate(resp, output="body_accel", weighting="Wk", settle=0.0)
    assert s["a_w"] == comfort.a_w and result.labels["comfort"] == comfort.comfort
    assert s["tire_force_rms"] == ss.road_holding(resp).rms
    assert s["tire_load_rms"] == ss.road_holding(resp).rms_ratio
    assert s["travel_peak"] == ss.working_space(resp).peak
    f = np.logspace(-1, 2, 400)
    mag = np.abs(ss.transmissibility(model, f, output="body_accel", input="road", speed=4.4704))
    assert s["peak_body_accel_transmissibility"] == mag.max()
    np.testing.assert_array_equal(result.tables["time"].column("body"), resp.output("body"))
    assert result.scalars["a_w"].unit == "m/s^2"


def test_damping_sweep_scenario_equals_sweep():
    result = Scenario.from_toml(EXAMPLES / "damping_sweep.toml").run()
    car = ss.QuarterCar(300, 40, 2e4, 2e5, 1500.0)
    values = [500.0, 1000.0, 1500.0, 2000.0, 3000.0, 4000.0]
    ds = ss.sweep(car.replace, {"suspension_damping": values}, road=ISO8608Road("C", seed=2), speed=20.0,
                  metrics=["a_w", "tire_load_rms", "travel_rms"], domain="spectral", progress=False)
    np.testing.assert_array_equal(result.tables["sweep"].column("a_w"), ds["a_w"].values)
    assert result.scalars["sweep_a_w_min"].value == ds["a_w"].values.min()


@pytest.mark.parametrize("car", [ss.QuarterCar.mini_baja(), ss.QuarterCar(300, 40, 2e4, 2e5, 900.0, 50.0, zeta=0.3),
                                 ss.HalfCar.mini_baja(), ss.HalfCar.mini_baja(tires=False),
                                 ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3, force_position=0.5)],
                         ids=["mini_baja", "plain", "half", "half_rigid", "half_force"])
def test_cars_round_trip_through_dicts_json_and_a_scenario(car, tmp_path):
    data = car.to_dict()
    assert type(car).from_dict(data) == car
    assert type(car).from_dict(json.loads(json.dumps(data))) == car
    body = "\n".join(f"{k} = {json.dumps(v)}" for k, v in data.items())
    path = _write(tmp_path, f"[vehicle]\n{body}\n[road]\ntype = 'flat'\n[run]\nanalyses = ['modes']\n")
    assert Scenario.from_toml(path).car == car


def test_to_dict_carries_units():
    data = ss.QuarterCar.mini_baja().to_dict()
    assert data["shock_stiffness"].endswith(" N/m") and data["convention"] == "paper"
    assert ss.to_si(data["sprung_mass"], "mass", "m") == ss.to_si("5.4 slug", "mass", "m")


def test_from_dict_rejects_unknown_and_conflicting_keys():
    with pytest.raises(ss.InvalidParameterError, match="wheel_base"):
        ss.QuarterCar.from_dict({"wheel_base": 1.0})
    data = ss.QuarterCar.mini_baja().to_dict() | {"suspension_stiffness": "1 N/m"}
    with pytest.raises(ss.InvalidParameterError, match="suspension_stiffness"):
        ss.QuarterCar.from_dict(data)
    with pytest.raises(ss.InvalidParameterError, match="body_mass is missing"):
        ss.HalfCar.from_dict({"pitch_inertia": 1.0})


def test_preset_overrides_and_unit_strings(tmp_path):
    path = _write(tmp_path, BASE.replace('preset = "mini_baja"', 'preset = "mini_baja"\nsprung_mass = "6 slug"'))
    car = Scenario.from_toml(path).car
    assert car.sprung_mass == ss.to_si("6 slug", "mass", "m") and car.linkage is not None


@pytest.mark.parametrize("text, error, words", [
    (BASE.replace('preset = "mini_baja"', 'sprung_mass = "5 N/m"'), ScenarioUnitError, ("s.toml:4:", "sprung_mass")),
    (BASE.replace('preset = "mini_baja"', "sprung_mass = true"), ScenarioTypeError, ("s.toml:4:", "sprung_mass")),
    (BASE.replace('preset = "mini_baja"', "wheelbase = 3"), ScenarioKeyError, ("s.toml:4:", "wheelbase")),
    (BASE.replace('type = "paper"', 'type = "expression"'), ScenarioValueError, ("s.toml:7:", "type")),
    (BASE + "[sweep]\nparameter = 'sprung_mass'\n", ScenarioKeyError, ("[sweep]", "values")),
    (BASE.replace("[run]", "[run]\ndt = '1 us'\nduration = '100 s'"), ScenarioValueError, ("[run] dt",)),
    (BASE.replace('preset = "mini_baja"', "sprung_mass = -3"), ScenarioValueError, ("sprung_mass",)),
    ("[vehicle\nmodel = 1", ScenarioSyntaxError, ("s.toml:1:", "malformed TOML")),
    (BASE.replace('preset = "mini_baja"', 'sprung_mass = "9**9**9 kg"'), ScenarioUnitError, ("sprung_mass",)),
])
def test_errors_name_file_line_and_key(tmp_path, text, error, words):
    path = _write(tmp_path, text)
    with pytest.raises(error) as info:
        Scenario.from_toml(path)
    message = str(info.value)
    assert "\n" not in message and isinstance(info.value, ss.SuspensionError)
    for word in words:
        assert word in message, message


def test_csv_road_relative_to_the_file(tmp_path):
    (tmp_path / "road.csv").write_text("s,y\n0,0\n10,0.01\n20,0\n30,0\n")
    text = BASE.replace('type = "paper"', 'type = "csv"\npath = "road.csv"').replace(
        'analyses = ["modes"]', 'analyses = ["simulate"]\nspeed = "10 m/s"\nduration = "2 s"')
    result = Scenario.from_toml(_write(tmp_path, text)).run()
    assert result.tables["time"].columns[-1] == "road_elevation"
    assert np.max(result.tables["time"].column("road_elevation")) == pytest.approx(0.01)
    missing = _write(tmp_path, text.replace("road.csv", "nothere.csv"), "m.toml")
    with pytest.raises(ScenarioValueError, match=r"\[road\] path"):
        Scenario.from_toml(missing)


def test_result_is_frozen_and_has_units():
    result = Scenario.from_toml(EXAMPLES / "half_car_class_c.toml").only("modes").run()
    with pytest.raises(TypeError):
        result.scalars["x"] = 1
    assert all(isinstance(s.unit, str) for s in result.scalars.values())
    assert result.summary()["scenario"]["sha256"] == Scenario.from_toml(EXAMPLES / "half_car_class_c.toml").sha256


def test_preset_vertical_rate_keeps_the_linkage_damping(tmp_path):
    # Overriding one vertical rate of the linkage car must keep the other at the linkage's wheel value,
    # not silently drop the damper (suspension_damping = 0) or refuse the file.
    preset = ss.QuarterCar.mini_baja()
    car = Scenario.from_toml(_write(tmp_path, BASE.replace(
        'preset = "mini_baja"', 'preset = "mini_baja"\nsuspension_stiffness = "20000 N/m"'))).car
    assert car.suspension_stiffness == 20000.0 and car.suspension_damping == preset.suspension_damping > 0
    car = Scenario.from_toml(_write(tmp_path, BASE.replace(
        'preset = "mini_baja"', 'preset = "mini_baja"\nsuspension_damping = "500 N*s/m"'), "d.toml")).car
    assert car.suspension_damping == 500.0 and car.suspension_stiffness == preset.suspension_stiffness


def test_sweep_of_a_vertical_rate_on_the_preset_keeps_its_damper(tmp_path):
    text = BASE.replace('analyses = ["modes"]', 'analyses = ["sweep"]\nduration = "0.5 s"') + (
        "[damping]\nphysical = true\n[sweep]\nparameter = 'suspension_stiffness'\nvalues = [1.0e4, 2.0e4]\n"
        "metrics = ['travel_rms']\n")
    result = Scenario.from_toml(_write(tmp_path, text)).run()
    preset = ss.QuarterCar.mini_baja()
    cars = [preset.replace(suspension_stiffness=k, linkage=None) for k in (1e4, 2e4)]
    assert all(c.suspension_damping == preset.suspension_damping for c in cars)
    t = np.arange(501) * 1e-3
    with warnings.catch_warnings():  # the soft spring lets the tire lift on the paper's bumps: not the point here
        warnings.simplefilter("ignore", ss.LinearityWarning)
        expected = [ss.working_space(ss.simulate(c.system(), paper_road("10 mph", "4 s"), speed=4.4704, t=t)).rms
                    for c in cars]
    np.testing.assert_allclose(result.tables["sweep"].column("travel_rms"), expected, rtol=1e-9)


def test_damper_sweep_with_modal_ratios_is_refused(tmp_path):
    # With zeta set the modal model ignores the dampers: every swept value would give the same metrics.
    text = BASE.replace('type = "paper"', 'type = "iso8608"\nclass = "C"').replace(
        'analyses = ["modes"]', 'analyses = ["sweep"]') + (
        "[sweep]\nparameter = 'shock_damping'\nvalues = ['300 N*s/m', '3000 N*s/m']\nmetrics = ['a_w']\n")
    with pytest.raises(ScenarioValueError, match=r"\[sweep\] parameter.*physical = true"):
        Scenario.from_toml(_write(tmp_path, text))
    result = Scenario.from_toml(_write(tmp_path, text + "[damping]\nphysical = true\n", "p.toml")).run()
    a_w = result.tables["sweep"].column("a_w")
    assert a_w[0] != a_w[1]


@pytest.mark.parametrize("name", ["body", "pitch_accel"])
def test_comfort_of_a_non_acceleration_is_refused(tmp_path, name):
    # a_w of a displacement (m) or an angular acceleration (rad/s^2) would be reported in m/s^2 without a word.
    model = "half_car" if name == "pitch_accel" else "quarter_car"
    text = BASE.replace("quarter_car", model) + f"[outputs]\ncomfort = '{name}'\n"
    with pytest.raises(ScenarioValueError, match=r"\[outputs\] comfort.*m/s\^2"):
        Scenario.from_toml(_write(tmp_path, text))


def test_csv_road_with_a_header_and_no_data_is_a_typed_error(tmp_path):
    (tmp_path / "road.csv").write_text("distance,elevation\n")
    text = BASE.replace('type = "paper"', 'type = "csv"\npath = "road.csv"')
    with pytest.raises(ScenarioValueError, match=r"\[road\].*at least 2 points"):
        Scenario.from_toml(_write(tmp_path, text))


def test_duration_must_be_a_whole_number_of_steps():
    # 1 s at 0.3 s steps would end at 0.9 s: refused at [run] dt rather than silently cut short
    data = {"vehicle": {"model": "quarter_car", "preset": "mini_baja"}, "road": {"type": "paper"},
            "run": {"duration": "1 s", "dt": "0.3 s", "analyses": ["modes"]}}
    with pytest.raises(ScenarioValueError, match=r"\[run\] dt.*not a whole number of steps.*end at 0.9 s"):
        Scenario.from_dict(data)


def test_summary_json_is_strict_json():
    # a NaN result is written as null: strict readers (json.loads with parse_constant raising) accept the file
    from suspension_ss.scenarios.scenario import _strict_json

    doc = {"scalars": {"a": {"value": float("nan")}, "b": {"value": 1.5}}, "list": [float("inf"), 2.0]}
    text = json.dumps(_strict_json(doc), allow_nan=False)
    back = json.loads(text, parse_constant=lambda c: pytest.fail(f"non-standard constant {c}"))
    assert back == {"scalars": {"a": {"value": None}, "b": {"value": 1.5}}, "list": [None, 2.0]}
