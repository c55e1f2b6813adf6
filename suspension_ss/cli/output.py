"""Writing a result folder atomically: a temporary folder beside the target, then a rename.

The target is never written through a symbolic link, an existing non-empty
folder is refused unless ``force`` (then it is swapped for the new one in one
``renameat2(RENAME_EXCHANGE)`` where Linux offers it, else by two renames), and
every filesystem problem raises :class:`OutputError` with a one-line message.
"""

from __future__ import annotations

import ctypes
import errno
import os
import shutil
import tempfile
from collections.abc import Mapping
from pathlib import Path

from ..errors import SuspensionError

__all__ = ["OutputError", "write_folder"]

_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


class OutputError(SuspensionError, OSError):
    """A result folder cannot be written (exists, is a link, permissions, disk...)."""


def _why(err: OSError) -> str:
    return err.strerror or err.__class__.__name__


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
    if "/" in name or name.startswith("."):
        raise OutputError(f"{name!r}: not a plain file name")
    fd = os.open(folder / name, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o644)
    with os.fdopen(fd, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())


def check_target(target) -> Path:
    """Check that *target* can receive results before any work is done.

    Parameters
    ----------
    target : str or path-like
        The result folder.

    Returns
    -------
    Path

    Raises
    ------
    OutputError
        If it is a symbolic link, exists and is not a folder, or is (or
        contains) the current folder.
    """
    target = Path(target)
    if target.is_symlink():
        raise OutputError(f"{target}: is a symbolic link; refusing to write through it (give a real folder)")
    if target.exists() and not target.is_dir():
        raise OutputError(f"{target}: exists and is not a folder")
    try:
        here, cwd = Path(os.path.abspath(target)), Path.cwd()
    except OSError as err:
        raise OutputError(f"{target}: {_why(err)}") from None
    if here == cwd or here in cwd.parents:
        raise OutputError(f"{target}: is the current folder or contains it; the result folder is replaced as "
                          "a whole, so give a folder of its own, e.g. -o results")
    return target


def is_nonempty(target: Path) -> bool:
    """Whether *target* is an existing folder with something in it.

    Parameters
    ----------
    target : Path

    Returns
    -------
    bool
    """
    try:
        return target.is_dir() and any(target.iterdir())
    except OSError as err:
        raise OutputError(f"{target}: cannot be read ({_why(err)})") from None


def write_folder(target, files: Mapping[str, bytes], *, force: bool = False) -> Path:
    """Write *files* into the folder *target* atomically.

    Parameters
    ----------
    target : str or path-like
        The result folder; created (with its parents) if needed.
    files : Mapping of str to bytes
        File name to contents.
    force : bool
        Replace an existing non-empty folder (atomically).

    Returns
    -------
    Path
        The folder written.

    Raises
    ------
    OutputError
        For an existing non-empty folder without *force*, a symbolic link, a
        file in the way, or any error of the filesystem.
    """
    target = check_target(target)
    if is_nonempty(target) and not force:
        raise OutputError(f"{target}: exists and is not empty; pass --force to replace it")
    here = Path(os.path.abspath(target))  # "." and ".." named as the folders they are (target.name is "" for ".")
    parent = here.parent
    tmp = None
    try:
        parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{here.name}.", suffix=".tmp", dir=parent))
        os.chmod(tmp, 0o755)
        for name, data in files.items():
            _write(tmp, name, data)
        final = here
        check_target(final)
        if is_nonempty(final):
            if not force:
                raise OutputError(f"{target}: exists and is not empty; pass --force to replace it")
            if not _exchange(tmp, final):
                old = Path(tempfile.mkdtemp(prefix=f".{here.name}.", suffix=".old", dir=parent))
                os.rmdir(old)
                os.rename(final, old)
                os.rename(tmp, final)
                tmp = old
        else:
            os.rename(tmp, final)  # replaces an empty folder
            tmp = None
    except OutputError:
        raise
    except OSError as err:
        where = err.filename or target
        raise OutputError(f"{where}: {_why(err)}") from None
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
    return target
