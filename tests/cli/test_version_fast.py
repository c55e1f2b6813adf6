"""``suspension-ss --version`` answers without importing the numerics (issue 18, item 5)."""

import subprocess
import sys
import tomllib
from pathlib import Path

from suspension_ss import _console
from suspension_ss.cli import main

HEAVY = ("numba", "scipy", "matplotlib", "numpy", "control", "xarray", "pandas", "pint")


def test_version_prints_the_full_clis_answer(capsys):
    assert _console.main(["--version"]) == 0
    fast = capsys.readouterr().out
    assert main(["--version"]) == 0
    assert fast == capsys.readouterr().out
    assert fast.startswith("suspension-ss ") and fast.strip().split()[-1] == _console.version()


def test_version_imports_no_numerics():
    # the console script's own path: suspension_ss._console:main (pyproject [project.scripts])
    code = ("import sys; from suspension_ss._console import main; status = main(['--version']); "
            f"print(sorted({{m.split('.')[0] for m in sys.modules}} & set({HEAVY!r})), status)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "[] 0"
    assert done.stdout.startswith("suspension-ss ")


def test_python_m_version_imports_no_numerics():
    code = ("import runpy, sys; sys.argv = ['suspension_ss', '--version']\n"
            "try:\n    runpy.run_module('suspension_ss', run_name='__main__')\nexcept SystemExit as e:\n"
            f"    print(sorted({{m.split('.')[0] for m in sys.modules}} & set({HEAVY!r})), e.code)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "[] 0"


def test_other_commands_reach_the_full_cli(capsys):
    assert _console.main(["modes", "--no-such-option"]) == 2  # argparse's bad input, from cli.main
    assert "unrecognized arguments" in capsys.readouterr().err


def test_console_script_entry_point():
    data = tomllib.loads((Path(__file__).resolve().parents[2] / "pyproject.toml").read_text())
    assert data["project"]["scripts"]["suspension-ss"] == "suspension_ss._console:main"
