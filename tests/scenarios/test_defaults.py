"""Scenario defaults are stated, recorded and used as stated; speeds that disagree are refused (issue 17, class 8).

A scenario without ``speed``, ``duration`` or ``dt`` ran at an unstated 10 mph for 2 s, and a paper
road's ``[road] speed`` could disagree with the ``[run] speed`` silently.  The defaults now live in the
schema (:attr:`Key.default`), are listed in the schema's docstring and the API page, and each one a
run uses is in ``summary.json`` under ``"defaults"``.
"""

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis import iso2631
from suspension_ss.roads import HalfSineBump, Pothole, SineWave, paper_road
from suspension_ss.scenarios import Scenario, ScenarioValueError, spec

API = Path(__file__).resolve().parents[2] / "docs" / "api.rst"
MPH = 0.44704  # m/s, exactly (1 mile = 1609.344 m, 1 h = 3600 s)
CAR = {"model": "quarter_car", "preset": "mini_baja"}


def _toml_value(value) -> str:
    """A default as a scenario file writes it: ``"10 mph"``, ``500``, ``false``, ``["modes", ...]``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    return repr(value)


def _schema_defaults():
    tables = [spec.RUN, spec.OUTPUTS, spec.SWEEP, *spec.ROAD_TYPES.values()]
    return sorted({(key, _toml_value(item.default)) for table in tables for key, item in table.keys.items()
                   if item.default is not None})


@pytest.mark.parametrize("key, text", _schema_defaults())
def test_every_schema_default_is_stated_in_the_schema_docs_and_the_api_page(key, text):
    stated = f"{key} = {text}"
    for where, doc in (("scenarios.spec", spec.__doc__), ("docs/api.rst", API.read_text(encoding="utf-8"))):
        assert stated in " ".join(doc.split()), f"{stated} is not stated in {where}"


def test_a_scenario_without_speed_duration_or_dt_records_the_defaults_it_ran_with():
    sc = Scenario.from_dict({"vehicle": CAR, "road": {"type": "paper"}})
    assert sc.speed == pytest.approx(10 * MPH, rel=1e-15)
    assert sc.t[0] == 0.0 and sc.t[-1] == pytest.approx(2.0) and np.diff(sc.t) == pytest.approx(1e-3)
    assert sc.method == "recursive" and sc.analyses == ("modes", "simulate", "transmissibility")
    d = json.loads(sc.run().to_json())["defaults"]
    assert d["run.speed"] == {"value": "4.4704 m/s", "default": "10 mph"}
    assert d["run.duration"] == {"value": "2.0 s", "default": "2 s"}
    assert d["run.dt"] == {"value": "0.001 s", "default": "1 ms"}
    assert d["run.method"] == {"value": "recursive", "default": "recursive"}
    assert d["road.duration"] == {"value": "4.0 s", "default": "4 s"}
    assert d["road.speed"] == {"value": "4.4704 m/s", "default": "the [run] speed"}
    assert d["outputs.comfort"]["value"] == "body_accel" and d["outputs.n_f"] == {"value": 500, "default": 500}
    # the settle rule, with the settle it gave: the simulation starts at rest, so none
    assert d["outputs.settle"]["value"] == "0.0 s" and "default_settle" in d["outputs.settle"]["default"]


def test_keys_given_are_not_listed_as_defaults():
    sc = Scenario.from_dict({"vehicle": CAR, "road": {"type": "paper"},
                             "run": {"speed": "15 mph", "duration": "1 s", "dt": "2 ms", "analyses": ["modes"]},
                             "outputs": {"settle": "0.5 s", "n_f": 20}})
    assert not {"run.speed", "run.duration", "run.dt", "run.analyses", "outputs.settle", "outputs.n_f"} & set(sc.defaults)
    assert sc.defaults["road.speed"]["value"] == "6.7056 m/s"  # the road takes the run's speed, recorded


def test_the_defaults_used_are_the_ones_stated():
    base = {"vehicle": CAR, "run": {"analyses": ["modes"]}}
    bump = Scenario.from_dict({**base, "road": {"type": "bump", "height": "2 cm", "length": "0.4 m"}})
    assert bump.road == HalfSineBump(0.02, 0.4, 0.0)
    assert bump.defaults["road.start"] == {"value": "0.0 m", "default": "0 m"}
    assert bump.defaults["road.shape"] == {"value": "half_sine", "default": "half_sine"}
    hole = Scenario.from_dict({**base, "road": {"type": "pothole", "depth": "3 cm", "length": "0.3 m"}})
    assert hole.road == Pothole(0.03, 0.3, 0.0, False)
    assert hole.defaults["road.rounded"] == {"value": False, "default": False}
    sine = Scenario.from_dict({**base, "road": {"type": "sine", "amplitude": "1 cm", "wavelength": "2 m"}})
    assert sine.road == SineWave(0.01, 2.0, 0.0)
    paper = Scenario.from_dict({**base, "road": {"type": "paper"}})
    assert paper.road == paper_road(10 * MPH, 4.0)
    iso = Scenario.from_dict({**base, "road": {"type": "iso8608", "class": "C"}})
    road = ss.ISO8608Road("C", length=200.0, seed=0)
    assert (iso.road.length, iso.road.seed, iso.road.n_min, iso.road.n_max) == (200.0, 0, road.n_min, road.n_max)
    assert iso.defaults["road.length"] == {"value": "200.0 m", "default": "200 m"}
    assert iso.defaults["road.n_max"]["default"] == "ISO8608Road's default"


def test_a_run_not_at_rest_records_the_settling_time_it_used():
    sc = Scenario.from_dict({"vehicle": CAR, "road": {"type": "iso8608", "class": "C", "seed": 1},
                             "run": {"duration": "6 s", "analyses": ["comfort"]}})
    result = sc.run()
    assert result.response.starts_at_rest is False  # the road's first elevation is not 0
    value = result.summary()["defaults"]["outputs.settle"]["value"]
    assert value == f"{iso2631.settling_time('Wk')!r} s"


def test_conflicting_speeds_are_refused_naming_both_and_the_fix(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text('[vehicle]\nmodel = "quarter_car"\npreset = "mini_baja"\n\n[road]\ntype = "paper"\n'
                    'speed = "10 mph"\n\n[run]\nspeed = "15 mph"\n')
    with pytest.raises(ScenarioValueError) as err:
        Scenario.from_toml(path)
    message = str(err.value)
    assert err.value.key == "[run] speed" and err.value.line == 10
    assert "'15 mph' (6.7056 m/s)" in message and "[road] speed = '10 mph' (4.4704 m/s)" in message
    assert re.search(r"Give the speed once, in \[run\] \(leave \[road\] speed out", message)


def test_the_same_speed_in_two_units_is_one_speed():
    sc = Scenario.from_dict({"vehicle": CAR, "road": {"type": "paper", "speed": "10 mph"},
                             "run": {"speed": "4.4704 m/s", "analyses": ["modes"]}})
    assert sc.speed == pytest.approx(10 * MPH, rel=1e-12) and "run.speed" not in sc.defaults


def test_a_road_speed_alone_is_the_runs_speed_and_says_so():
    sc = Scenario.from_dict({"vehicle": CAR, "road": {"type": "paper", "speed": "15 mph"},
                             "run": {"analyses": ["modes"]}})
    assert sc.speed == pytest.approx(15 * MPH, rel=1e-12)
    assert sc.road == paper_road(15 * MPH, 4.0)
    assert sc.defaults["run.speed"] == {"value": f"{15 * MPH!r} m/s", "default": "the [road] speed"}
    assert math.isclose(ss.units.to_si(sc.inputs["run"]["speed"], "speed", "speed"), 15 * MPH, rel_tol=1e-12)
