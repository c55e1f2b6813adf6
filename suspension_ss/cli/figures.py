"""PNG figures of a scenario's results (drawn only when ``--figures`` is given): :mod:`suspension_ss.report.figures`."""

from __future__ import annotations

from ..report.figures import figures

__all__ = ["figures"]
