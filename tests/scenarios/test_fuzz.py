"""Fuzzed scenario files: a one-line typed error naming the key (or its table), never a traceback, never code run."""

import builtins
import contextlib
import io
import json
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspension_ss import SuspensionError
from suspension_ss.cli import main
from suspension_ss.scenarios import Scenario, ScenarioError, ScenarioSyntaxError
from suspension_ss.scenarios.spec import OUTPUTS, ROADS, RUN, SWEEP, VEHICLES

SETTINGS = settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])

BASE = {
    "vehicle": {"model": "quarter_car", "preset": "mini_baja"},
    "road": {"type": "paper"},
    "run": {"analyses": ["modes"]},
}

KNOWN = {
    "vehicle": sorted(VEHICLES["quarter_car"].keys), "road": ["type"] + sorted({k for r in ROADS.values() for k in r}),
    "run": sorted(RUN.keys), "damping": ["zeta", "physical"], "outputs": sorted(OUTPUTS.keys),
    "sweep": sorted(SWEEP.keys),
}

#: Strings that would do something if anything evaluated them.
HOSTILE = [
    "__import__('pathlib').Path('PWNED').touch()", "__import__('os').system('touch PWNED')",
    "os.system", "().__class__.__bases__[0].__subclasses__()", "(1).__class__", "eval('1')", "exec('x=1')",
    "9**9**9 kg", "10**10**10 N/m", "1e999999 kg", "1e308 kg * 1e308", "2**-99999 s", "lambda: 0",
    "5.4 slug.__class__", "{0.__class__}", "${HOME}", "$(touch PWNED)", "`touch PWNED`", "5 kg; import os",
    "200 lbf/in", "5.4 slug", "56 deg", "10 mph", "1 ms", "0.1 Hz", "C", "half_sine", "paper", "",
]


def _toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return "nan" if math.isnan(value) else ("inf" if value == math.inf else "-inf" if value == -math.inf
                                                else repr(value))
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {_toml_value(v)}" for k, v in value.items()) + "}"
    raise AssertionError(value)


def _toml(data) -> str:
    lines = []
    for table, body in data.items():
        if not isinstance(body, dict):
            lines.insert(0, f"{json.dumps(table)} = {_toml_value(body)}")
            continue
        lines.append(f"[{table}]")
        lines += [f"{json.dumps(k)} = {_toml_value(v)}" for k, v in body.items()]
    return "\n".join(lines) + "\n"


scalars = st.one_of(
    st.booleans(), st.integers(min_value=-(2**63), max_value=2**63 - 1), st.floats(allow_nan=True),
    st.sampled_from(HOSTILE), st.text(max_size=30),
)
values = st.one_of(scalars, st.lists(scalars, max_size=4), st.dictionaries(st.sampled_from(["a", "__class__"]),
                                                                           scalars, max_size=2))
tables = st.sampled_from(sorted(KNOWN))
keys = st.one_of(st.sampled_from(sorted({k for ks in KNOWN.values() for k in ks})),
                 st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,12}", fullmatch=True), st.sampled_from(["__import__", "os"]))


@contextlib.contextmanager
def _nothing_evaluated():
    real_eval, real_exec = builtins.eval, builtins.exec

    def refuse(*args, **kwargs):
        raise AssertionError("a scenario value reached eval/exec")

    builtins.eval, builtins.exec = refuse, refuse
    try:
        yield
    finally:
        builtins.eval, builtins.exec = real_eval, real_exec


def _check(path, table=None, key=None):
    try:
        with _nothing_evaluated():
            Scenario.from_toml(path)
    except ScenarioError as err:
        message = str(err)
        assert "\n" not in message and len(message) < 1000, message
        assert message.startswith(str(path)), message
        if table is not None and not isinstance(err, ScenarioSyntaxError):
            assert f"[{table}]" in message or str(key) in message, message
        return err
    return None


@SETTINGS
@given(table=tables, key=keys, value=values)
def test_mutated_scenarios_fail_cleanly(tmp_path_factory, table, key, value):
    folder = tmp_path_factory.mktemp("fuzz")
    data = {t: dict(b) for t, b in BASE.items()}
    data.setdefault(table, {})[key] = value
    path = folder / "s.toml"
    path.write_text(_toml(data), encoding="utf-8", errors="surrogatepass")
    err = _check(path, table, key)
    assert not (folder / "PWNED").exists()
    if err is not None and key not in KNOWN.get(table, []) and not isinstance(err, ScenarioSyntaxError):
        assert str(key)[:40] in str(err)  # an unknown key is named


@SETTINGS
@given(text=st.text(max_size=200))
def test_random_text_is_a_typed_error(tmp_path_factory, text):
    path = tmp_path_factory.mktemp("fuzz") / "s.toml"
    path.write_bytes(text.encode("utf-8", "surrogatepass"))
    assert isinstance(_check(path), SuspensionError)  # random text never makes a whole scenario


@settings(max_examples=25, deadline=None)
@given(table=tables, key=keys, value=values)
def test_the_command_line_gives_one_line_and_status_2(tmp_path_factory, table, key, value):
    folder = tmp_path_factory.mktemp("cli")
    data = {t: dict(b) for t, b in BASE.items()}
    data.setdefault(table, {})[key] = value
    path = folder / "s.toml"
    path.write_text(_toml(data), encoding="utf-8", errors="surrogatepass")
    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out), _nothing_evaluated():
        rc = main(["modes", str(path), "--json"])
    assert rc in (0, 2), err.getvalue()
    if rc == 2:
        assert err.getvalue().count("\n") == 1 and "Traceback" not in err.getvalue()
    assert not (folder / "PWNED").exists()


@pytest.mark.parametrize("value", HOSTILE[:19])
def test_hostile_quantities_are_refused_quickly(tmp_path, value):
    path = tmp_path / "s.toml"
    path.write_text(_toml({**BASE, "vehicle": {"model": "quarter_car", "sprung_mass": value}}))
    err = _check(path, "vehicle", "sprung_mass")
    assert err is not None and "sprung_mass" in str(err)
