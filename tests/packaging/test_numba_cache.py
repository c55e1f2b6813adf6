"""The compiled kernels' cache folder: a per-user folder, the user's NUMBA_CACHE_DIR respected (issue 18, item 2)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from suspension_ss import _cache

CHILD_ENV = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}


def test_user_cache_dir_follows_xdg(tmp_path):
    if sys.platform in ("win32", "darwin"):
        pytest.skip("the XDG rule is the Linux/BSD one")
    assert _cache.user_cache_dir({"XDG_CACHE_HOME": str(tmp_path)}) == tmp_path / "suspension_ss" / "numba"
    # unset or relative XDG_CACHE_HOME: ~/.cache (the XDG base directory specification ignores relative paths)
    home = Path.home() / ".cache" / "suspension_ss" / "numba"
    assert _cache.user_cache_dir({}) == home
    assert _cache.user_cache_dir({"XDG_CACHE_HOME": "relative/cache"}) == home


def test_configure_sets_the_user_folder(tmp_path):
    environ = {"XDG_CACHE_HOME": str(tmp_path)}
    folder = _cache.configure(environ)
    assert folder == environ[_cache.ENV] == str(tmp_path / "suspension_ss" / "numba")
    assert Path(folder).is_dir()


def test_configure_respects_the_users_choice(tmp_path):
    environ = {_cache.ENV: str(tmp_path / "mine"), "XDG_CACHE_HOME": str(tmp_path)}
    assert _cache.configure(environ) == str(tmp_path / "mine")
    assert environ[_cache.ENV] == str(tmp_path / "mine")
    assert not (tmp_path / "suspension_ss").exists()  # nothing created for a folder not used


def test_configure_falls_back_when_not_writable(tmp_path, monkeypatch):
    blocked = tmp_path / "file"
    blocked.write_text("a file where the cache folder would go")
    monkeypatch.setattr(_cache.tempfile, "tempdir", str(tmp_path / "tmp"))
    environ = {"XDG_CACHE_HOME": str(blocked), "USER": "someone"}
    assert _cache.configure(environ) == str(tmp_path / "tmp" / "suspension_ss-someone" / "numba")


def test_configure_leaves_numba_alone_when_nothing_is_writable(tmp_path, monkeypatch):
    blocked = tmp_path / "file"
    blocked.write_text("in the way")
    monkeypatch.setattr(_cache.tempfile, "tempdir", str(blocked))
    environ = {"XDG_CACHE_HOME": str(blocked)}
    assert _cache.configure(environ) is None
    assert _cache.ENV not in environ


def _child(code: str, env: dict) -> list[str]:
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.split()


def test_importing_the_package_points_numba_at_the_user_folder(tmp_path):
    # numba reads NUMBA_CACHE_DIR when it is imported: the package sets it first, and numba sees it
    env = {**CHILD_ENV, "XDG_CACHE_HOME": str(tmp_path)}
    out = _child("import suspension_ss.core.foh, numba.core.config as c; print(c.CACHE_DIR)", env)
    assert out == [str(tmp_path / "suspension_ss" / "numba")]


def test_numba_imported_first_still_sees_the_folder(tmp_path):
    env = {**CHILD_ENV, "XDG_CACHE_HOME": str(tmp_path)}
    out = _child("import numba, suspension_ss.core.foh, numba.core.config as c; print(c.CACHE_DIR)", env)
    assert out == [str(tmp_path / "suspension_ss" / "numba")]


def test_the_users_numba_cache_dir_wins(tmp_path):
    env = {**CHILD_ENV, "XDG_CACHE_HOME": str(tmp_path / "xdg"), "NUMBA_CACHE_DIR": str(tmp_path / "mine")}
    out = _child("import suspension_ss.core.foh, numba.core.config as c; print(c.CACHE_DIR)", env)
    assert out == [str(tmp_path / "mine")]


def test_a_bare_import_touches_no_file_and_the_iso_filter_configures_too(tmp_path):
    # `import suspension_ss` (and --version) writes nothing: the folder appears with the first compiled module,
    # whichever comes first (core, or the ISO 2631 filter in analysis)
    env = {**CHILD_ENV, "XDG_CACHE_HOME": str(tmp_path)}
    out = _child("import os, suspension_ss; print(os.environ.get('NUMBA_CACHE_DIR', 'unset'))", env)
    assert out == ["unset"] and not (tmp_path / "suspension_ss").exists()
    out = _child("import suspension_ss.analysis.iso2631, numba.core.config as c; print(c.CACHE_DIR)", env)
    assert out == [str(tmp_path / "suspension_ss" / "numba")]
