"""``python -m suspension_ss``: the ``suspension-ss`` command (``--version`` without the numerics)."""

from ._console import main

if __name__ == "__main__":  # pragma: no cover - importing this module (e.g. for doctests) runs nothing
    raise SystemExit(main())
