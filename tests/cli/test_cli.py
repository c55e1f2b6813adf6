"""The command line: a thin layer over the library."""

import hashlib
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.cli import EXIT_FILESYSTEM, EXIT_INPUT, main, run_demo

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenarios"
SCENARIOS = sorted(EXAMPLES.glob("*.toml"))


def test_demo_prints_worksheet_and_writes_mode_shapes(tmp_path):
    out = io.StringIO()
    written = run_demo(tmp_path / "out", out=out)
    text = out.getvalue()
    assert "Y = M^-1/2 K M^-1/2" in text and "S = M^-1/2 P" in text
    w = ss.QuarterCar.mini_baja().modal().natural_frequencies
    assert f"{w[0]:.5g}" in text and f"{w[1]:.5g}" in text  # 8.7049 and 74.984, printed by the sheet
    assert (tmp_path / "out" / "mode_shapes.png") in written
    assert all(p.exists() and p.stat().st_size > 1000 for p in written)


def test_modes_command_with_units(tmp_path, capsys):
    rc = main(["modes", "--sprung-mass", "300 kg", "--unsprung-mass", "40 kg",
               "--suspension-stiffness", "20 kN/m", "--tire-stiffness", "200 kN/m",
               "--zeta", "0.3", "--output-dir", str(tmp_path / "out"), "--figures"])
    assert rc == 0
    text = capsys.readouterr().out
    expected = ss.QuarterCar(300, 40, 2e4, 2e5).modal().natural_frequencies
    assert f"{expected[0]:.5g}" in text
    assert (tmp_path / "out" / "mode_shapes.png").exists()  # figures only when asked
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["scalars"]["mode_1_undamped_natural_frequency_rad_s"] == {
        "value": expected[0], "unit": "rad/s",
        "description": "undamped natural frequency of mode 1, sqrt of an eigenvalue of M^-1 K"}


def test_modes_command_linkage_matches_library(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc = main(["modes", "--sprung-mass", "5.4 slug", "--unsprung-mass", "0.3 slug", "--tire-stiffness",
               "75 lbf/in", "--shock-stiffness", "200 lbf/in", "--mount-distance", "8 in", "--arm-length",
               "14 in", "--shock-angle", "56 deg", "--convention", "paper", "--zeta", "0.5", "0.15",
               ])
    assert rc == 0
    assert "8.7049" in capsys.readouterr().out
    assert not list(tmp_path.iterdir())  # nothing written without -o  # 8.705 rad/s, the paper's first mode


def test_modes_command_bare_numbers_are_si(capsys):
    # The help says "bare numbers are SI": --sprung-mass 300 is 300 kg, not a dimensionless error.
    rc = main(["modes", "--sprung-mass", "300", "--unsprung-mass", "40", "--suspension-stiffness", "2e4",
               "--tire-stiffness", "200 kN/m", "--zeta", "0.3", "--json"])
    captured = capsys.readouterr()
    assert rc == 0, captured.err
    expected = ss.QuarterCar(300, 40, 2e4, 2e5).modal().natural_frequencies
    assert json.loads(captured.out)["scalars"]["mode_2_undamped_natural_frequency_rad_s"]["value"] == expected[1]
    assert main(["modes", "--sprung-mass", "nan", "--unsprung-mass", "40", "--suspension-stiffness", "2e4",
                 "--tire-stiffness", "2e5"]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "sprung_mass" in err


def test_modes_command_bad_unit_is_clear(tmp_path, capsys):
    rc = main(["modes", "--sprung-mass", "300 kg", "--unsprung-mass", "40 kg",
               "--suspension-stiffness", "20 kg", "--tire-stiffness", "200 kN/m", "--output-dir", str(tmp_path)])
    assert rc == EXIT_INPUT
    err = capsys.readouterr().err
    assert "suspension_stiffness: 20 kilogram has dimension [mass]" in err and err.count("\n") == 1


def test_console_script_entry_point_runs():
    proc = subprocess.run([sys.executable, "-m", "suspension_ss.cli", "--help"], capture_output=True, text=True)
    assert proc.returncode == 0 and "demo" in proc.stdout
    assert "exit status" in proc.stdout and "3  filesystem problem" in proc.stdout


def test_worksheet_steps_carry_values_and_units():
    model = ss.QuarterCar.mini_baja().modal()
    sheet = ss.modal_worksheet(model)
    np.testing.assert_array_equal(sheet.step("Y =").value, model.stiffness_normalized)
    assert sheet.step("S =").unit == "kg^-1/2"
    projected = ss.modal_worksheet(ss.QuarterCar.mini_baja().system().modal())
    assert "offdiag(S^T C S)" in str(projected)


def test_worksheet_of_a_half_car_names_rotational_units():
    car = ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3)
    text = str(ss.modal_worksheet(car.modal(0.3)))
    assert "pitch [rad]" in text and "kg m^2 for rotations" in text


def test_version(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"suspension-ss {ss.__version__}"


def _values(summary):
    return {k: v["value"] for k, v in summary["scalars"].items()}


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_each_shipped_scenario_runs_through_the_cli_and_equals_the_library(path, tmp_path, capsys):
    out = tmp_path / "results"
    assert main(["run", str(path), "-o", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    expected = ss.Scenario.from_toml(path).run()
    values = _values(summary)
    assert values.keys() == expected.scalars.keys()
    for key, scalar in expected.scalars.items():
        np.testing.assert_allclose(values[key], scalar.value, rtol=1e-12, atol=0, err_msg=key)
        assert summary["scalars"][key]["unit"] == scalar.unit
    assert summary["suspension_ss_version"] == ss.__version__
    assert summary["scenario"]["sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
    for name, table in expected.tables.items():
        data = np.loadtxt(out / f"{name}.csv", delimiter=",", skiprows=1, ndmin=2)
        np.testing.assert_array_equal(data, table.data)
    assert not list(out.glob("*.png"))  # figures only with --figures
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary folder left


def test_second_run_refuses_then_force_replaces(tmp_path, capsys):
    path = EXAMPLES / "damping_sweep.toml"
    out = tmp_path / "results"
    assert main(["run", str(path), "-o", str(out)]) == 0
    (out / "extra.txt").write_text("mine")
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    capsys.readouterr()
    assert main(["run", str(path), "-o", str(out)]) == EXIT_FILESYSTEM
    err = capsys.readouterr().err
    assert "--force" in err and err.count("\n") == 1
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert main(["run", str(path), "-o", str(out), "--force", "--figures"]) == 0
    names = {p.name for p in out.iterdir()}
    assert "extra.txt" not in names and {"summary.json", "sweep.csv", "sweep.png"} <= names
    assert [p.name for p in tmp_path.iterdir()] == ["results"]


def test_refuses_symlinks_and_files_in_the_way(tmp_path, capsys):
    path = str(EXAMPLES / "damping_sweep.toml")
    real = tmp_path / "real"
    real.mkdir()
    link = tmp_path / "link"
    os.symlink(real, link)
    assert main(["run", path, "-o", str(link), "--force"]) == EXIT_FILESYSTEM
    assert "symbolic link" in capsys.readouterr().err and not list(real.iterdir())
    (tmp_path / "file").write_text("x")
    assert main(["run", path, "-o", str(tmp_path / "file")]) == EXIT_FILESYSTEM
    assert main(["run", path, "-o", "/proc/no/such/dir"]) == EXIT_FILESYSTEM
    errors = capsys.readouterr().err.splitlines()
    assert len(errors) == 2 and all(e.startswith("suspension-ss: error:") for e in errors)


def test_one_off_commands(tmp_path, capsys):
    paper = str(EXAMPLES / "mini_baja_paper.toml")
    assert main(["modes", paper, "--json"]) == 0
    modes = json.loads(capsys.readouterr().out)
    w1 = modes["scalars"]["mode_1_undamped_natural_frequency_rad_s"]["value"]
    assert round(w1, 3) == 8.705  # the paper's 8.705 rad/s
    assert main(["simulate", paper, "-o", str(tmp_path / "sim")]) == 0
    assert sorted(p.name for p in (tmp_path / "sim").iterdir()) == ["summary.json", "time.csv"]
    assert main(["transmissibility", paper, "-o", str(tmp_path / "tr")]) == 0
    assert (tmp_path / "tr" / "transmissibility.csv").exists()
    assert main(["sweep", paper]) == EXIT_INPUT  # no [sweep] table
    assert "[sweep]" in capsys.readouterr().err


def test_bad_scenario_is_one_line_with_status_2(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[vehicle]\nmodel = "quarter_car"\nsprung_mass = "__import__(\'os\')"\n')
    assert main(["run", str(bad), "-o", str(tmp_path / "out")]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "bad.toml:3:" in err and "sprung_mass" in err
    assert not (tmp_path / "out").exists()


def test_output_cannot_be_the_current_folder_or_its_parent(tmp_path, monkeypatch, capsys):
    # The result folder is replaced as a whole: "-o ." would swap out the folder the user stands in
    # (Path(".").name is "", so it used to aim the rename at the parent folder).
    path = str(EXAMPLES / "mini_baja_paper.toml")
    work = tmp_path / "work"
    work.mkdir()
    (work / "mine.txt").write_text("mine")
    monkeypatch.chdir(work)
    for target in (".", "..", str(work), "./"):
        for extra in ([], ["--force"]):
            assert main(["modes", path, "-o", target, *extra]) == EXIT_FILESYSTEM
            err = capsys.readouterr().err
            assert "current folder" in err and err.count("\n") == 1, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["work"]
    assert [p.name for p in work.iterdir()] == ["mine.txt"]
    assert main(["modes", path, "-o", "results"]) == 0
    assert (work / "results" / "summary.json").exists()


def test_half_command_reads_a_bare_speed_as_si(tmp_path, capsys):
    # 10 mph = 4.4704 m/s exactly: the same report either way
    assert main(["half", "--speed", "10 mph", "--output-dir", str(tmp_path / "a")]) == 0
    with_unit = capsys.readouterr().out.replace(str(tmp_path / "a"), "DIR")
    assert main(["half", "--speed", "4.4704", "--output-dir", str(tmp_path / "b")]) == 0
    bare = capsys.readouterr().out.replace(str(tmp_path / "b"), "DIR")
    assert bare == with_unit and "Olley" in bare


def test_python_dash_m_suspension_ss_is_the_command():
    done = subprocess.run([sys.executable, "-m", "suspension_ss", "--version"], capture_output=True, text=True,
                          check=False)
    assert done.returncode == 0 and done.stdout.strip().endswith(ss.__version__)
