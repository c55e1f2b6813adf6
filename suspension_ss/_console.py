"""The ``suspension-ss`` console script: ``--version`` answered before the numerics are imported.

``suspension-ss --version`` only needs the installed distribution's metadata, so
:func:`main` answers it with :func:`importlib.metadata.version` and returns;
any other command line goes to :func:`suspension_ss.cli.main`, imported only
then (its import brings numpy, scipy, numba, matplotlib and python-control,
about 4 s on a loaded 2-core machine against a few milliseconds here).
"""

from __future__ import annotations

import importlib.metadata
import sys

__all__ = ["main", "version"]


def version() -> str:
    """The installed distribution's version, as ``suspension-ss --version`` prints it.

    Returns
    -------
    str
        E.g. ``"0.1.0"``; ``"unknown"`` when the package is not installed (run
        from a source tree), as :func:`suspension_ss.cli.main` says too.
    """
    try:
        return importlib.metadata.version("suspension_ss")
    except importlib.metadata.PackageNotFoundError:  # pragma: no cover - a source tree, not installed
        return "unknown"


def main(argv=None) -> int:
    """Entry point of the ``suspension-ss`` console script.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status of :func:`suspension_ss.cli.main` (0 for ``--version``).
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv == ["--version"]:
        print(f"suspension-ss {version()}")
        return 0
    from .cli import main as cli_main  # the numerics, only for a real command: see the module docstring

    return cli_main(argv)
