"""A script without ``if __name__ == "__main__":`` gets one clear MainGuardError, not a traceback per worker.

Workers started by spawn (a Dask local cluster; a process pool on macOS and
Windows, or given ``mp_context=get_context("spawn")``) import the user's script
again.  Each case runs a small script in a fresh interpreter, as a user would,
and reads its exit status and standard error.
"""

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.sweeps.executors import check_main_guard

ROOT = Path(__file__).resolve().parents[2]

HEADER = """\
import concurrent.futures
import multiprocessing

import suspension_ss as ss

GRID = {"zeta": [(0.3, 0.1), (0.5, 0.15)]}
"""

SWEEP = """\
ds = ss.sweep(ss.QuarterCar.mini_baja().replace, GRID, road=ss.ISO8608Road("C", seed=1), speed=10.0,
              metrics=["a_w"], domain="spectral", executor={executor}, progress=False, batch_size=1)
print("a_w", *[repr(float(v)) for v in ds["a_w"].values])
"""

SPAWN_POOL = 'concurrent.futures.ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn"))'


def _run(tmp_path, body: str):
    """Run *body* as the script ``user_study.py``; return the completed process."""
    script = tmp_path / "user_study.py"
    script.write_text(HEADER + body)
    env = {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, str(script)], capture_output=True, text=True, env=env, timeout=300,
                          cwd=tmp_path)


def _serial_a_w():
    """The same sweep in-process: the reference values (the executors agree to the last bit)."""
    ds = ss.sweep(ss.QuarterCar.mini_baja().replace, {"zeta": [(0.3, 0.1), (0.5, 0.15)]},
                  road=ss.ISO8608Road("C", seed=1), speed=10.0, metrics=["a_w"], domain="spectral",
                  progress=False, batch_size=1)
    return ds["a_w"].values


def _assert_one_clear_error(proc):
    """Non-zero exit; one traceback, ending in one MainGuardError line that says to add the guard."""
    assert proc.returncode != 0, proc.stdout
    assert "a_w" not in proc.stdout
    lines = proc.stderr.strip().splitlines()
    last = lines[-1]
    assert last.startswith("suspension_ss.errors.MainGuardError: "), proc.stderr
    assert 'if __name__ == "__main__":' in last
    assert "user_study.py" in last
    assert proc.stderr.count("Traceback") == 1, proc.stderr
    assert "bootstrapping phase" not in proc.stderr


def test_spawned_pool_without_guard_is_one_error(tmp_path):
    proc = _run(tmp_path, SWEEP.format(executor=SPAWN_POOL))
    _assert_one_clear_error(proc)


def test_dask_without_guard_is_one_error_before_any_worker_starts(tmp_path):
    pytest.importorskip("distributed")
    proc = _run(tmp_path, SWEEP.format(executor='"dask"'))
    _assert_one_clear_error(proc)
    assert "distributed.nanny" not in proc.stderr  # refused before the cluster started


def test_spawned_pool_with_guard_works(tmp_path):
    body = "\n\ndef main():\n" + textwrap.indent(SWEEP.format(executor=SPAWN_POOL), "    ")
    body += '\n\nif __name__ == "__main__":\n    main()\n'
    proc = _run(tmp_path, body)
    assert proc.returncode == 0, proc.stderr
    values = [float(v) for v in proc.stdout.split("a_w", 1)[1].split()]
    # the same batches through the same run_batch: identical to the in-process sweep, bit for bit
    np.testing.assert_array_equal(values, _serial_a_w())


def test_sweep_outside_the_guard_gives_one_line_per_worker(tmp_path):
    # the guard is there, but the sweep is not under it: each spawned worker exits with one line
    # (no traceback), and the parent raises one MainGuardError
    body = 'if __name__ == "__main__":\n    print("start")\n' + SWEEP.format(executor=SPAWN_POOL)
    proc = _run(tmp_path, body)
    assert proc.returncode != 0
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("suspension_ss.errors.MainGuardError: the worker processes died"), proc.stderr
    assert 'if __name__ == "__main__":' in last
    worker_lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("suspension_ss: MainGuardError:")]
    assert 1 <= len(worker_lines) <= 2  # at most one per worker of the pool of 2
    assert proc.stderr.count("Traceback") == 1, proc.stderr
    assert "bootstrapping phase" not in proc.stderr


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="executor='processes' forks only on Linux")
def test_forked_processes_need_no_guard(tmp_path):
    # forked workers do not import the script: no false alarm for a script that works
    proc = _run(tmp_path, SWEEP.format(executor='"processes"'))
    assert proc.returncode == 0, proc.stderr
    values = [float(v) for v in proc.stdout.split("a_w", 1)[1].split()]
    np.testing.assert_array_equal(values, _serial_a_w())


@pytest.mark.parametrize("kind", ["serial", "client"])
def test_in_process_and_given_clients_are_not_checked(kind):
    assert check_main_guard(kind) is None
