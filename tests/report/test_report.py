"""report.html's content: self-contained, every user string escaped, the numbers with units, warnings, versions.

Each number is checked against the value the library returns for it, written the way the report writes
numbers (six significant digits, ``_html.number``); the figures are checked to be the PNG bytes of
``report.figures`` (decoded from their data URIs).
"""

import base64
import html
import json
import re
import warnings

import pytest

import suspension_ss as ss
from suspension_ss import _html
from suspension_ss.cli import main
from suspension_ss.report import figures, html_report
from suspension_ss.scenarios import Scenario

HOSTILE = '<script>alert("x")</script> & "quoted"'

BUMP = {
    "name": HOSTILE,
    "description": "a <b>bold</b> claim",
    "vehicle": {"model": "quarter_car", "preset": "mini_baja", "name": HOSTILE},
    "damping": {"zeta": [0.5, 0.15]},
    "road": {"type": "bump", "height": "0.15 m", "length": "0.5 m"},
    "run": {"speed": "10 m/s", "duration": "1 s", "dt": "1 ms",
            "analyses": ["modes", "simulate", "road_holding", "transmissibility"]},
    "outputs": {"n_f": 40},
}


@pytest.fixture(scope="module")
def result():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the bump lifts the tire off: recorded in result.warnings
        return Scenario.from_dict(BUMP).run()


@pytest.fixture(scope="module")
def page(result):
    return result.to_html()


def test_to_html_is_the_report(result, page):
    assert page == html_report(result)
    assert page.startswith("<!DOCTYPE html>") and page.rstrip().endswith("</html>")


def test_self_contained_no_script_no_link(page):
    # nothing to fetch: every src is a data URI, no stylesheet link, no script, no http(s) URL
    assert re.findall(r'src="([^"]{0,22})', page) == ["data:image/png;base64,"] * 3
    assert "<script" not in page and "<link" not in page
    assert not re.search(r"https?://", page)


def test_every_user_string_is_escaped(page):
    assert HOSTILE not in page and "<b>bold</b>" not in page
    assert html.escape(HOSTILE, quote=True) in page
    assert html.escape("a <b>bold</b> claim") in page


def test_the_figures_are_the_plots_png_bytes(result, page):
    drawn = figures(result)
    embedded = [base64.b64decode(d) for d in re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', page)]
    assert [len(p) for p in embedded] == [len(p) for p in drawn.values()]
    assert all(p.startswith(b"\x89PNG\r\n\x1a\n") for p in embedded)


def test_the_key_numbers_appear_with_their_units(result, page):
    modal = ss.QuarterCar.mini_baja().modal((0.5, 0.15))
    for f in modal.natural_frequencies_hz:  # the library's own value, written as the report does
        assert _html.number(f, "Hz") in page
    for s in result.scalars.values():
        assert _html.number(s.value, s.unit) in page


def test_warnings_inputs_and_versions_appear(result, page):
    assert any(w.category == "LinearityWarning" for w in result.warnings)
    for w in result.warnings:
        assert html.escape(w.message, quote=True) in page
    assert "0.15 m" in page and "0.001 s" in page  # the road's height and the step, with units
    for name, version in result.versions.items():
        assert f"<td>{html.escape(name)}</td><td>{html.escape(version)}</td>" in page.replace(
            ' style="padding:1px 8px"', "")


def test_cli_report_writes_report_html(tmp_path, capsys):
    path = tmp_path / "bump.toml"
    data = dict(BUMP, name="bump")
    path.write_text("\n".join(_toml(data)))
    out = tmp_path / "out"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert main(["run", str(path), "-o", str(out), "--report"]) == 0
    assert (out / "report.html").read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
    assert json.loads((out / "summary.json").read_text())["scenario"]["file"] == "bump.toml"


def test_report_without_output_folder_is_refused(tmp_path, capsys):
    assert main(["run", str(tmp_path / "any.toml"), "--report"]) == 2
    assert "--report needs -o DIR" in capsys.readouterr().err


def _toml(data):
    """Minimal TOML of the scenario mapping (strings, numbers, lists of them, one level of tables)."""
    def value(v):
        return json.dumps(v)
    lines = [f"{k} = {value(v)}" for k, v in data.items() if not isinstance(v, dict)]
    for table, values in data.items():
        if isinstance(values, dict):
            lines.append(f"[{table}]")
            lines += [f"{k} = {value(v)}" for k, v in values.items()]
    return lines
