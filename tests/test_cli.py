"""The command line: a thin layer over the library."""

import io
import subprocess
import sys

import numpy as np

import suspension_ss as ss
from suspension_ss.cli import main, run_demo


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
               "--zeta", "0.3", "--output-dir", str(tmp_path)])
    assert rc == 0
    text = capsys.readouterr().out
    expected = ss.QuarterCar(300, 40, 2e4, 2e5).modal().natural_frequencies
    assert f"{expected[0]:.5g}" in text
    assert (tmp_path / "mode_shapes.png").exists()


def test_modes_command_linkage_matches_library(tmp_path, capsys):
    rc = main(["modes", "--sprung-mass", "5.4 slug", "--unsprung-mass", "0.3 slug", "--tire-stiffness",
               "75 lbf/in", "--shock-stiffness", "200 lbf/in", "--mount-distance", "8 in", "--arm-length",
               "14 in", "--shock-angle", "56 deg", "--convention", "paper", "--zeta", "0.5", "0.15",
               "--output-dir", str(tmp_path)])
    assert rc == 0
    assert "8.7049" in capsys.readouterr().out  # 8.705 rad/s, the paper's first mode


def test_modes_command_bad_unit_is_clear(tmp_path, capsys):
    rc = main(["modes", "--sprung-mass", "300 kg", "--unsprung-mass", "40 kg",
               "--suspension-stiffness", "20 kg", "--tire-stiffness", "200 kN/m", "--output-dir", str(tmp_path)])
    assert rc == 2
    assert "suspension_stiffness=20 kilogram has dimension [mass]" in capsys.readouterr().err


def test_console_script_entry_point_runs():
    proc = subprocess.run([sys.executable, "-m", "suspension_ss.cli", "--help"], capture_output=True, text=True)
    assert proc.returncode == 0 and "demo" in proc.stdout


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
