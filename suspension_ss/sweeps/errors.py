"""The errors and warnings of design sweeps.

:class:`SweepError` is raised when a sweep cannot finish: a builder raising for
one design, a metric that cannot be computed or returns NaN, a stack that
cannot be formed.  Its :attr:`~SweepError.partial` dataset holds every cell
computed before the failure (NaN elsewhere) and a boolean ``completed``
variable marking them, so a long sweep that fails near its end is not lost.
"""

from __future__ import annotations

from ..errors import SuspensionError, SuspensionWarning

__all__ = ["SweepError", "MetricError", "ModalRatioWarning"]


class SweepError(SuspensionError, RuntimeError):
    """A sweep (or an optimisation, a Monte Carlo run) failed part-way.

    Parameters
    ----------
    message : str
        What failed, for which design (its parameters) and how to fix it.
    partial : xarray.Dataset, optional
        The cells completed before the failure, NaN elsewhere, with a boolean
        ``completed`` variable; ``None`` when nothing was computed.
    design : int, optional
        Flat index of the failing design (C order over the grid's axes).
    parameters : dict, optional
        The failing design's parameters, as the builder received them.

    Attributes
    ----------
    partial : xarray.Dataset or None
        As given.
    design : int or None
        As given.
    parameters : dict or None
        As given.
    """

    def __init__(self, message: str, *, partial=None, design=None, parameters=None) -> None:
        """Store the message and the partial results."""
        super().__init__(message)
        self.partial = partial
        self.design = design
        self.parameters = parameters

    @property
    def completed(self):
        """The boolean mask of completed cells of :attr:`partial` (``None`` without a partial result)."""
        return None if self.partial is None else self.partial["completed"]


class MetricError(SweepError):
    """A metric could not be computed for a design, or returned NaN or an infinite value.

    Parameters
    ----------
    message : str
        Names the metric, the design and the fix.
    metric : str, optional
        The metric's name.
    partial : xarray.Dataset, optional
        As for :class:`SweepError`.
    design : int, optional
        As for :class:`SweepError`.
    parameters : dict, optional
        As for :class:`SweepError`.

    Attributes
    ----------
    metric : str or None
        As given.
    """

    def __init__(self, message: str, *, metric=None, partial=None, design=None, parameters=None) -> None:
        """Store the message and the partial results."""
        super().__init__(message, partial=partial, design=design, parameters=parameters)
        self.metric = metric


class ModalRatioWarning(SuspensionWarning):
    """An optimum's modal damping ratios cannot be realised by a physical damper."""
