"""The command line never loses a result file and never prints a traceback.

Every command that writes files (``run``, ``modes``/``simulate``/... with ``-o``,
``demo``, ``half``) goes through the one atomic writer: all files into a
temporary sibling folder, then a rename.  Each case below runs the real command
(``main([...])`` or a subprocess), asserts the exit status and the one-line
message, and after a failure that the folder holding the output is unchanged
byte for byte (so no partial result and no temporary folder is left).
"""

import errno
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.cli import EXIT_FILESYSTEM, EXIT_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_PIPE, main
from suspension_ss.cli import demo as demo_module
from suspension_ss.cli import output
from suspension_ss.cli.demo import DEFAULT_OUTPUT, DEMO_FIGURES

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenarios"
PAPER = str(EXAMPLES / "mini_baja_paper.toml")
SWEEP = str(EXAMPLES / "damping_sweep.toml")
CAR = ["--sprung-mass", "250 kg", "--unsprung-mass", "30 kg", "--tire-stiffness", "100 kN/m"]
ENV = {**os.environ, "MPLBACKEND": "Agg", "OPENBLAS_NUM_THREADS": "1"}


def snapshot(folder: Path) -> dict:
    """Every entry under *folder*, hidden ones included: bytes of files, targets of links, None for folders."""
    found = {}
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            path = Path(root) / name
            key = path.relative_to(folder).as_posix()
            if path.is_symlink():
                found[key] = ("link", os.readlink(path))
            elif path.is_dir():
                found[key] = None
            else:
                found[key] = path.read_bytes()
    return found


def cli(capsys, *args):
    """Run ``main(args)``: (status, stdout, stderr)."""
    status = main([str(a) for a in args])
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def one_line(err: str) -> str:
    assert err.count("\n") == 1 and err.endswith("\n"), err
    assert err.startswith("suspension-ss") and "Traceback" not in err, err
    return err


def run_cli(*args, cwd=None, **kw):
    return subprocess.run([sys.executable, "-m", "suspension_ss.cli", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, env=ENV, **kw)


@pytest.fixture
def results(tmp_path, capsys):
    """An earlier result folder (``modes`` of the paper's car with its figure) and the snapshot of tmp_path."""
    out = tmp_path / "results"
    assert main(["modes", PAPER, "-o", str(out), "--figures"]) == 0
    capsys.readouterr()
    return out


# ------------------------------------------------------------------ refusals before any work

@pytest.mark.parametrize("command", [["modes", PAPER, "-o"], ["run", SWEEP, "--output-dir"], ["demo", "-o"],
                                     ["half", "--output-dir"]], ids=lambda c: c[0])
def test_empty_output_folder_is_bad_input_and_writes_nothing(command, tmp_path, monkeypatch, capsys):
    # "--output-dir ''" used to mean the current folder
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine.txt").write_text("mine")
    before = snapshot(tmp_path)
    status, out, err = cli(capsys, *command, "")
    assert status == EXIT_INPUT and out == ""
    assert "empty path" in one_line(err)
    assert snapshot(tmp_path) == before


def test_empty_output_folder_in_a_subprocess(tmp_path):
    proc = run_cli("demo", "--output-dir", "", cwd=tmp_path)
    assert proc.returncode == EXIT_INPUT and proc.stdout == ""
    assert "empty path" in one_line(proc.stderr)
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("command", [["modes", PAPER], ["demo"], ["half"]], ids=lambda c: c[0])
def test_output_folder_that_is_a_file(command, tmp_path, capsys):
    target = tmp_path / "taken"
    target.write_bytes(b"not a folder")
    before = snapshot(tmp_path)
    status, out, err = cli(capsys, *command, "-o", target, "--force")
    assert status == EXIT_FILESYSTEM and out == ""
    assert f"{target}: exists and is not a folder" in one_line(err)
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("command", [["modes", PAPER], ["demo"]], ids=lambda c: c[0])
def test_missing_parent_folder(command, tmp_path, capsys):
    target = tmp_path / "no" / "such" / "results"
    status, out, err = cli(capsys, *command, "-o", target)
    assert status == EXIT_FILESYSTEM and out == ""
    assert f"its parent folder {target.parent} does not exist" in one_line(err)
    assert not list(tmp_path.iterdir())  # no parents created on the way


def test_parent_that_is_a_file(tmp_path, capsys):
    (tmp_path / "file").write_text("x")
    before = snapshot(tmp_path)
    status, _, err = cli(capsys, "run", SWEEP, "-o", tmp_path / "file" / "results")
    assert status == EXIT_FILESYSTEM and "is not a folder" in one_line(err)
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("command", [["modes", PAPER], ["run", SWEEP], ["demo"], ["half"]], ids=lambda c: c[0])
def test_existing_results_are_refused_without_force(command, results, tmp_path, capsys):
    before = snapshot(tmp_path)
    status, out, err = cli(capsys, *command, "-o", results)
    assert status == EXIT_FILESYSTEM and out == ""
    assert f"{results}: exists and is not empty; pass --force" in one_line(err)
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("force", [[], ["--force"]], ids=["plain", "force"])
@pytest.mark.parametrize("command", [["modes", PAPER], ["demo"]], ids=lambda c: c[0])
def test_symlinked_output_folder_is_never_written_through(command, force, tmp_path, capsys):
    real = tmp_path / "real"
    real.mkdir()
    (real / "mode_shapes.png").write_bytes(b"theirs")
    os.symlink(real, tmp_path / "link")
    before = snapshot(tmp_path)
    status, _, err = cli(capsys, *command, "-o", tmp_path / "link", *force)
    assert status == EXIT_FILESYSTEM and "is a symbolic link; refusing to write through it" in one_line(err)
    assert snapshot(tmp_path) == before


def test_symlinked_output_folder_in_a_subprocess(tmp_path):
    real = tmp_path / "real"
    real.mkdir()
    os.symlink(real, tmp_path / "link")
    proc = run_cli("run", SWEEP, "-o", tmp_path / "link", "--force")
    assert proc.returncode == EXIT_FILESYSTEM and "symbolic link" in one_line(proc.stderr)
    assert not list(real.iterdir())


def test_symlinked_result_file_is_never_followed(results, tmp_path, capsys):
    victim = tmp_path / "victim.txt"
    victim.write_bytes(b"precious")
    (results / "summary.json").unlink()
    os.symlink(victim, results / "summary.json")
    before = snapshot(tmp_path)
    status, _, err = cli(capsys, "modes", PAPER, "-o", results)
    assert status == EXIT_FILESYSTEM and "--force" in one_line(err)
    status, _, err = cli(capsys, "modes", PAPER, "-o", results, "--force")
    assert status == EXIT_FILESYSTEM
    assert f"{results / 'summary.json'}: is a symbolic link" in one_line(err) and "--force" in err
    assert snapshot(tmp_path) == before and victim.read_bytes() == b"precious"


def test_hard_linked_result_file_is_refused_even_with_force(results, tmp_path, capsys):
    os.link(results / "summary.json", tmp_path / "kept.json")
    before = snapshot(tmp_path)
    status, _, err = cli(capsys, "modes", PAPER, "-o", results, "--force")
    assert status == EXIT_FILESYSTEM and "has 2 hard links" in one_line(err)
    assert snapshot(tmp_path) == before


# ------------------------------------------------------------------ failures while writing

def _disk_full_after(n):
    """A writer that writes *n* files, then half of the next one and runs out of space."""
    calls = []

    def write(folder, name, data):
        calls.append(name)
        if len(calls) > n:
            (folder / name).write_bytes(data[: len(data) // 2])
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(folder / name))
        real_write(folder, name, data)

    real_write = output._write
    return write


@pytest.mark.parametrize("force", [False, True], ids=["new", "replace"])
def test_disk_full_leaves_everything_as_it_was(force, results, tmp_path, monkeypatch, capsys):
    target = results if force else tmp_path / "new"
    before = snapshot(tmp_path)
    monkeypatch.setattr(output, "_write", _disk_full_after(1))
    status, out, err = cli(capsys, "modes", PAPER, "-o", target, "--figures", *(["--force"] if force else []))
    assert status == EXIT_FILESYSTEM and out == ""
    assert f"{target / 'mode_shapes.png'}: cannot be written (No space left on device)" in one_line(err)
    assert snapshot(tmp_path) == before  # no partial folder, no temporary folder


def test_permission_denied_is_one_line(tmp_path, monkeypatch, capsys):
    def denied(*args, **kw):
        raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), kw.get("dir"))

    monkeypatch.setattr(output.tempfile, "mkdtemp", denied)
    status, _, err = cli(capsys, "run", SWEEP, "-o", tmp_path / "results")
    assert status == EXIT_FILESYSTEM
    assert f"cannot create a folder in {tmp_path} (Permission denied)" in one_line(err)
    assert not list(tmp_path.iterdir())


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() == 0,
                    reason="root writes into read-only folders; the monkeypatched case above covers it")
def test_read_only_parent_folder(tmp_path, capsys):
    parent = tmp_path / "ro"
    parent.mkdir()
    parent.chmod(0o555)
    try:
        status, _, err = cli(capsys, "run", SWEEP, "-o", parent / "results")
        assert status == EXIT_FILESYSTEM and "Permission denied" in one_line(err)
        assert not list(parent.iterdir())
    finally:
        parent.chmod(0o755)


@pytest.mark.parametrize("force", [False, True], ids=["new", "replace"])
def test_failed_rename_leaves_everything_as_it_was(force, results, tmp_path, monkeypatch, capsys):
    def fails(*args):
        raise OSError(errno.EIO, os.strerror(errno.EIO))

    target = results if force else tmp_path / "new"
    before = snapshot(tmp_path)
    monkeypatch.setattr(output.os, "rename", fails)
    monkeypatch.setattr(output, "_exchange", fails)
    status, _, err = cli(capsys, "modes", PAPER, "-o", target, *(["--force"] if force else []))
    assert status == EXIT_FILESYSTEM and f"{target}: Input/output error" in one_line(err)
    assert snapshot(tmp_path) == before


def test_force_replaces_the_whole_set_atomically(results, tmp_path, capsys):
    (results / "old.csv").write_text("stale")
    status, out, err = cli(capsys, "run", SWEEP, "-o", results, "--force")
    assert status == 0 and err == ""
    names = {p.name for p in results.iterdir()}
    assert "old.csv" not in names and "mode_shapes.png" not in names and {"summary.json", "sweep.csv"} <= names
    assert [p.name for p in tmp_path.iterdir()] == ["results"]
    assert f"wrote {results / 'sweep.csv'}" in out


def test_interrupt_and_internal_error_are_one_line(results, tmp_path, monkeypatch, capsys):
    before = snapshot(tmp_path)
    for raised, status in ((KeyboardInterrupt, EXIT_INTERRUPTED), (RuntimeError("boom"), EXIT_INTERNAL)):
        def fail(self, raised=raised):
            raise raised

        monkeypatch.setattr(ss.Scenario, "run", fail)
        got, out, err = cli(capsys, "modes", PAPER, "-o", results, "--force")
        assert got == status and out == ""
        assert ("interrupted" if status == EXIT_INTERRUPTED else "RuntimeError: boom") in one_line(err)
        assert snapshot(tmp_path) == before


# ------------------------------------------------------------------ demo and half

def test_demo_failing_halfway_leaves_no_partial_set(tmp_path, monkeypatch, capsys):
    out = tmp_path / "figures"
    out.mkdir()
    before = snapshot(tmp_path)

    def fail(*args, **kw):
        raise RuntimeError("figure 9 failed")

    monkeypatch.setattr(demo_module, "paper_figure9", fail)  # after the mode shapes were drawn
    status, stdout, err = cli(capsys, "demo", "-o", out)
    assert status == EXIT_INTERNAL and stdout == "" and "figure 9 failed" in one_line(err)
    assert snapshot(tmp_path) == before


def test_demo_disk_full_leaves_the_earlier_figures(tmp_path, monkeypatch, capsys):
    out = tmp_path / "figures"
    out.mkdir()
    for name in DEMO_FIGURES:
        (out / name).write_bytes(b"earlier " + name.encode())
    before = snapshot(tmp_path)
    monkeypatch.setattr(demo_module, "_figure9", lambda car, out: {"figure9_time_response.png": b"png"})
    monkeypatch.setattr(demo_module, "_transmissibility", lambda car, out: {"transmissibility.png": b"png"})
    monkeypatch.setattr(output, "_write", _disk_full_after(2))
    status, stdout, err = cli(capsys, "demo", "-o", out, "--force")
    assert status == EXIT_FILESYSTEM and stdout == ""
    assert "transmissibility.png: cannot be written (No space left on device)" in one_line(err)
    assert snapshot(tmp_path) == before


def test_half_disk_full_writes_nothing(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(output, "_write", _disk_full_after(3))
    status, stdout, err = cli(capsys, "half", "-o", tmp_path / "half")
    assert status == EXIT_FILESYSTEM and stdout == ""
    assert "half_car_excitation.png: cannot be written (No space left on device)" in one_line(err)
    assert not list(tmp_path.iterdir())


def test_quick_start_demo_runs_twice_in_its_own_folder(tmp_path):
    # The README's Quick start runs "suspension-ss demo" in a fresh clone; running it again must work
    # too: the default folder is the demos' own and is replaced while it holds only their figures.
    first = run_cli("demo", cwd=tmp_path)
    assert first.returncode == 0 and first.stderr == ""
    folder = tmp_path / DEFAULT_OUTPUT
    assert sorted(p.name for p in folder.iterdir()) == sorted(DEMO_FIGURES)
    assert f"wrote {DEFAULT_OUTPUT}/transmissibility.png" in first.stdout
    second = run_cli("demo", cwd=tmp_path)
    assert second.returncode == 0 and second.stderr == "" and second.stdout == first.stdout
    assert [p.name for p in tmp_path.iterdir()] == [DEFAULT_OUTPUT]  # no temporary folder left
    # anything else in it is somebody's: refused, named, with the way out
    (folder / "notes.txt").write_text("mine")
    before = snapshot(tmp_path)
    third = run_cli("demo", cwd=tmp_path)
    assert third.returncode == EXIT_FILESYSTEM and third.stdout == ""
    assert f"{DEFAULT_OUTPUT}: holds files an earlier run did not write; pass --force" in one_line(third.stderr)
    assert snapshot(tmp_path) == before


def test_demo_default_folder_with_a_link_in_it_is_refused(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    victim = tmp_path / "victim.png"
    victim.write_bytes(b"precious")
    (tmp_path / DEFAULT_OUTPUT).mkdir()
    os.symlink(victim, tmp_path / DEFAULT_OUTPUT / "mode_shapes.png")
    before = snapshot(tmp_path)
    status, _, err = cli(capsys, "demo")
    assert status == EXIT_FILESYSTEM and "pass --force" in one_line(err)
    status, _, err = cli(capsys, "demo", "--force")
    assert status == EXIT_FILESYSTEM and "is a symbolic link" in one_line(err)
    assert snapshot(tmp_path) == before


# ------------------------------------------------------------------ standard output closed early

def test_closed_pipe_ends_quietly(tmp_path):
    proc = subprocess.Popen([sys.executable, "-m", "suspension_ss.cli", "modes", *CAR,
                             "--suspension-stiffness", "20 kN/m"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV)
    proc.stdout.close()  # closed before the command prints: its first write meets a broken pipe
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == EXIT_PIPE
    assert err == ""


def test_head_of_the_help_is_quiet():
    cmd = f"{sys.executable} -m suspension_ss.cli modes --help | head -c 10"
    proc = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True, env=ENV)
    assert len(proc.stdout) == 10 and proc.stderr == ""
    assert proc.returncode in (0, EXIT_PIPE)


def test_closed_stdout_is_quiet():
    proc = subprocess.run(["bash", "-c", f"{sys.executable} -m suspension_ss.cli --version >&-"],
                          capture_output=True, text=True, env=ENV)
    assert proc.returncode == 0 and proc.stderr == ""


# ------------------------------------------------------------------ bare SI numbers

def _modes_json(capsys, *args):
    status, out, err = cli(capsys, "modes", *args, "--json")
    assert status == 0, err
    return {k: v["value"] for k, v in json.loads(out)["scalars"].items()}


@pytest.mark.parametrize("with_units, bare", [
    (["--sprung-mass", "250 kg", "--unsprung-mass", "30 kg"], ["--sprung-mass", "250", "--unsprung-mass", "30"]),
    (["--tire-stiffness", "100 kN/m", "--tire-damping", "50 N*s/m"],
     ["--tire-stiffness", "1e5", "--tire-damping", "50"]),
    (["--suspension-stiffness", "20 kN/m", "--suspension-damping", "1.5 kN*s/m"],
     ["--suspension-stiffness", "20000", "--suspension-damping", "1500.0"]),
], ids=["masses", "tire", "suspension"])
def test_bare_numbers_are_si(with_units, bare, capsys):
    base = {"--sprung-mass": "250", "--unsprung-mass": "30", "--tire-stiffness": "1e5",
            "--suspension-stiffness": "2e4"}

    def full(args):
        given = dict(zip(args[::2], args[1::2]))
        return [x for k, v in {**base, **given}.items() for x in (k, v)]

    a, b = _modes_json(capsys, *full(with_units)), _modes_json(capsys, *full(bare))
    assert a.keys() == b.keys()
    for key in a:
        np.testing.assert_allclose(b[key], a[key], rtol=1e-14, atol=0, err_msg=key)


def test_bare_numbers_are_si_for_the_linkage(capsys):
    inch = 0.0254
    with_units = ["--sprung-mass", "5.4 slug", "--unsprung-mass", "0.3 slug", "--tire-stiffness", "75 lbf/in",
                  "--shock-stiffness", "200 lbf/in", "--mount-distance", "8 in", "--arm-length", "14 in",
                  "--shock-angle", "56 deg", "--convention", "paper", "--zeta", "0.5", "0.15"]
    slug, lbf_in = 14.593902937206364, 4.4482216152605 / inch
    bare = ["--sprung-mass", repr(5.4 * slug), "--unsprung-mass", repr(0.3 * slug), "--tire-stiffness",
            repr(75 * lbf_in), "--shock-stiffness", repr(200 * lbf_in), "--mount-distance", repr(8 * inch),
            "--arm-length", repr(14 * inch), "--shock-angle", repr(math.radians(56)), "--convention", "paper",
            "--zeta", "0.5", "0.15"]
    a, b = _modes_json(capsys, *with_units), _modes_json(capsys, *bare)
    for key in a:
        np.testing.assert_allclose(b[key], a[key], rtol=1e-12, atol=0, err_msg=key)
    assert round(a["mode_1_undamped_natural_frequency_rad_s"], 3) == 8.705  # the paper's car


def test_a_bare_number_that_is_not_finite_is_bad_input(capsys):
    status, _, err = cli(capsys, "modes", *CAR, "--suspension-stiffness", "inf")
    assert status == EXIT_INPUT and "suspension_stiffness" in one_line(err)


# ------------------------------------------------------------------ conflicting options

@pytest.mark.parametrize("extra, named", [
    (["--suspension-stiffness", "2e4", "--shock-stiffness", "3e4", "--mount-distance", "0.2", "--arm-length",
      "0.35"], ["--suspension-stiffness", "--shock-stiffness"]),
    (["--suspension-stiffness", "2e4", "--mount-distance", "0.2"], ["--mount-distance", "--shock-stiffness"]),
    (["--suspension-stiffness", "2e4", "--arm-length", "0.35"], ["--arm-length", "--shock-stiffness"]),
    (["--suspension-stiffness", "2e4", "--shock-angle", "56 deg"], ["--shock-angle", "--shock-stiffness"]),
    (["--suspension-stiffness", "2e4", "--convention", "paper"], ["--convention", "--shock-stiffness"]),
    (["--suspension-stiffness", "2e4", "--shock-damping", "700"], ["--shock-damping", "--shock-stiffness"]),
    (["--shock-stiffness", "3e4", "--mount-distance", "0.2", "--arm-length", "0.35", "--suspension-damping", "9"],
     ["--suspension-damping", "--shock-stiffness"]),
    (["--suspension-stiffness", "2e4", "--suspension-damping", "900", "--zeta", "0.3"],
     ["--zeta", "--suspension-damping"]),
    (["--suspension-stiffness", "2e4", "--tire-damping", "50", "--zeta", "0.3"], ["--zeta", "--tire-damping"]),
    (["--shock-stiffness", "3e4", "--mount-distance", "0.2"], ["--shock-stiffness", "--arm-length"]),
    (["--suspension-stiffness", "2e4", "--force"], ["--force", "-o"]),
    (["--suspension-stiffness", "2e4", "--figures"], ["--figures", "-o"]),
], ids=["wheel-and-shock", "mount", "arm", "angle", "convention", "shock-damping", "wheel-damping-with-shock",
        "zeta-and-damper", "zeta-and-tire-damper", "shock-without-arm", "force", "figures"])
def test_conflicting_options_are_refused(extra, named, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    status, out, err = cli(capsys, "modes", *CAR, *extra)
    assert status == EXIT_INPUT and out == ""
    for flag in named:
        assert flag in one_line(err)
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("command", [["run", SWEEP], ["simulate", PAPER]], ids=lambda c: c[0])
def test_force_without_an_output_folder_is_refused(command, capsys):
    status, out, err = cli(capsys, *command, "--force")
    assert status == EXIT_INPUT and out == "" and "--force needs -o DIR" in one_line(err)


def test_a_file_with_car_options_is_refused(capsys):
    status, _, err = cli(capsys, "modes", PAPER, "--zeta", "0.3")
    assert status == EXIT_INPUT and "not both" in one_line(err)
