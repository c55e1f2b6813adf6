"""Writing a result folder atomically: a temporary folder beside the target, then a rename.

The one writer of every command that writes files (``run``, the one-off
commands, ``demo`` and ``half``).  The whole set of files is written into a
temporary sibling folder, synced, and renamed onto the target in one step, so a
failure at any point leaves the target exactly as it was and no temporary folder
behind.  The target is never written through a symbolic link; an existing
non-empty folder is refused unless ``force`` (then it is swapped for the new one
in one ``renameat2(RENAME_EXCHANGE)`` where Linux offers it, else by two
renames), and even then a folder holding symbolic links or hard-linked files is
refused.  The parent folder must exist.  Every filesystem problem raises
:class:`OutputError` with a one-line message naming the path.
"""

from __future__ import annotations

import ctypes
import errno
import os
import shutil
import stat
import tempfile
from collections.abc import Collection, Mapping
from pathlib import Path

from ..errors import SuspensionError

__all__ = ["OutputError", "check_target", "write_folder"]

_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


class OutputError(SuspensionError, OSError):
    """A result folder cannot be written (exists, is a link, permissions, disk...)."""


def _why(err: OSError) -> str:
    return err.strerror or str(err) or err.__class__.__name__


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths atomically with Linux's renameat2; False where it is not available."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        func = libc.renameat2
    except (OSError, AttributeError):
        return False
    func.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    if func(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP):
        return False
    raise OSError(code, os.strerror(code), str(b))


def _write(folder: Path, name: str, data: bytes) -> None:
    fd = os.open(folder / name, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o644)
    with os.fdopen(fd, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())


def _sync_folder(folder: Path) -> None:
    """Make a folder's entries durable (where the platform can open a folder)."""
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:  # pragma: no cover - e.g. Windows
        return
    try:
        os.fsync(fd)
    except OSError:  # pragma: no cover - some filesystems cannot sync a folder
        pass
    finally:
        os.close(fd)


def _entries(target: Path) -> list[os.DirEntry]:
    try:
        with os.scandir(target) as it:
            return list(it)
    except OSError as err:
        raise OutputError(f"{target}: cannot be read ({_why(err)})") from None


def _lstat(entry: os.DirEntry) -> os.stat_result:
    try:
        return entry.stat(follow_symlinks=False)
    except OSError as err:
        raise OutputError(f"{entry.path}: cannot be read ({_why(err)})") from None


def _own(entry: os.DirEntry, replaceable: Collection[str]) -> bool:
    """Whether *entry* is one of the files a command replaces without ``--force`` (an earlier run's)."""
    if entry.name not in replaceable:
        return False
    info = _lstat(entry)
    return stat.S_ISREG(info.st_mode) and info.st_nlink == 1


def _refuse_links(entries: list[os.DirEntry]) -> None:
    for entry in entries:
        info = _lstat(entry)
        if stat.S_ISLNK(info.st_mode):
            raise OutputError(f"{entry.path}: is a symbolic link; refusing to replace the folder even with "
                              "--force (remove the link, or give another folder)")
        if stat.S_ISREG(info.st_mode) and info.st_nlink > 1:
            raise OutputError(f"{entry.path}: has {info.st_nlink} hard links; refusing to replace the folder "
                              "even with --force (remove the file, or give another folder)")


def check_target(target, *, force: bool = False, replaceable: Collection[str] = ()) -> Path:
    """Check that *target* can receive results, before any work is done.

    Parameters
    ----------
    target : str or path-like
        The result folder.
    force : bool
        Whether an existing non-empty folder may be replaced.
    replaceable : collection of str
        File names an existing folder may hold and still be replaced without
        *force* (the files an earlier run of the same command wrote); each must
        be a plain file with no other hard link.

    Returns
    -------
    Path

    Raises
    ------
    OutputError
        If *target* is empty, a symbolic link, exists and is not a folder, is
        (or contains) the current folder, has no parent folder, or is a
        non-empty folder and *force* is not given; with *force*, if the folder
        holds a symbolic link or a hard-linked file.
    """
    if not str(target):
        raise OutputError("the output folder is an empty path; give a folder, e.g. -o results")
    target = Path(target)
    try:
        here, cwd = Path(os.path.abspath(target)), Path.cwd()
        is_link, exists = target.is_symlink(), target.exists()
        parent_is_dir, parent_exists = here.parent.is_dir(), here.parent.exists()
    except OSError as err:
        raise OutputError(f"{target}: {_why(err)}") from None
    if is_link:
        raise OutputError(f"{target}: is a symbolic link; refusing to write through it (give a real folder)")
    if exists and not target.is_dir():
        raise OutputError(f"{target}: exists and is not a folder")
    if here == cwd or here in cwd.parents:
        raise OutputError(f"{target}: is the current folder or contains it; the result folder is replaced as "
                          "a whole, so give a folder of its own, e.g. -o results")
    if not parent_exists:
        raise OutputError(f"{target}: its parent folder {here.parent} does not exist (create it first)")
    if not parent_is_dir:
        raise OutputError(f"{target}: its parent {here.parent} is not a folder")
    if exists:
        entries = _entries(target)
        if entries and not force and not all(_own(e, replaceable) for e in entries):
            what = "holds files an earlier run did not write" if replaceable else "exists and is not empty"
            raise OutputError(f"{target}: {what}; pass --force to replace it, or give another folder")
        if force:
            _refuse_links(entries)
    return target


def write_folder(target, files: Mapping[str, bytes], *, force: bool = False,
                 replaceable: Collection[str] = ()) -> Path:
    """Write *files* into the folder *target* atomically: all of them, or nothing.

    Parameters
    ----------
    target : str or path-like
        The result folder; created if needed (its parent must exist).
    files : Mapping of str to bytes
        File name to contents.
    force : bool
        Replace an existing non-empty folder (atomically).
    replaceable : collection of str
        File names an existing folder may hold and still be replaced without
        *force*; see :func:`check_target`.

    Returns
    -------
    Path
        The folder written.

    Raises
    ------
    OutputError
        For any problem :func:`check_target` finds, a file name that is not a
        plain name, or any error of the filesystem (permissions, disk full...);
        the target is then as it was and no temporary folder is left.
    """
    for name in files:
        if not name or "/" in name or os.sep in name or name.startswith("."):
            raise OutputError(f"{name!r}: not a plain file name")
    target = check_target(target, force=force, replaceable=replaceable)
    here = Path(os.path.abspath(target))  # "." and ".." named as the folders they are (target.name is "" for ".")
    parent = here.parent
    tmp = None
    try:
        try:
            tmp = Path(tempfile.mkdtemp(prefix=f".{here.name}.", suffix=".tmp", dir=parent))
        except OSError as err:
            raise OutputError(f"{target}: cannot create a folder in {parent} ({_why(err)})") from None
        os.chmod(tmp, 0o755)
        for name, data in files.items():
            try:
                _write(tmp, name, data)
            except OSError as err:
                raise OutputError(f"{target / name}: cannot be written ({_why(err)})") from None
        _sync_folder(tmp)
        check_target(target, force=force, replaceable=replaceable)  # again: something may have appeared since
        if target.is_dir() and _entries(target):
            if not _exchange(tmp, here):
                old = Path(tempfile.mkdtemp(prefix=f".{here.name}.", suffix=".old", dir=parent))
                os.rmdir(old)
                os.rename(here, old)
                try:
                    os.rename(tmp, here)
                except OSError:
                    os.rename(old, here)
                    raise
            # tmp now names the old folder
        else:
            os.rename(tmp, here)  # creates the folder, or replaces an empty one; fails on anything else
            tmp = None
        _sync_folder(parent)
    except OutputError:
        raise
    except OSError as err:
        raise OutputError(f"{target}: {_why(err)}") from None
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
    return target
