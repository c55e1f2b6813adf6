"""Every script in examples/ runs, with the Agg backend, writing only into a temporary folder."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "examples").glob("*.py"))


@pytest.mark.parametrize("script", EXAMPLES, ids=lambda p: p.name)
def test_example_runs(script, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg", SUSPENSION_SS_EXAMPLE_SMALL="1")  # examples shrink their sweeps
    proc = subprocess.run([sys.executable, str(script), "--output-dir", str(tmp_path)],
                          capture_output=True, text=True, env=env, timeout=300, cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert any(tmp_path.iterdir()), f"{script.name} wrote nothing into --output-dir"
