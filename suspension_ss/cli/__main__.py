"""``python -m suspension_ss.cli``: the ``suspension-ss`` command."""

from . import main

if __name__ == "__main__":  # pragma: no cover - importing this module (e.g. for doctests) runs nothing
    raise SystemExit(main())
