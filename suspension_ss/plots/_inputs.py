"""Input checks shared by the plotting functions (private): responses, models and axes."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes

from ..errors import ParameterTypeError, describe
from ..models.protocol import is_single_model, resolve_model
from ..paper.figure9 import check_response

__all__ = ["check_ax", "check_axes", "check_modal", "check_response"]

_AXES_HINT = "a matplotlib.axes.Axes (e.g. from matplotlib.pyplot.subplots()), or None for a new figure"


def check_ax(ax, name: str = "ax"):
    """Return *ax* if it is None or a :class:`matplotlib.axes.Axes`, else raise naming *name*.

    Parameters
    ----------
    ax : object
        The value given.
    name : str
        The parameter's name, for the message.

    Returns
    -------
    matplotlib.axes.Axes or None

    Raises
    ------
    ParameterTypeError
        For anything else (a number, a figure, an array of axes, ...).
    """
    if ax is not None and not isinstance(ax, Axes):
        raise ParameterTypeError(f"{name}={describe(ax)} ({type(ax).__name__}): expected {_AXES_HINT}")
    return ax


def check_axes(axes, name: str = "axes") -> np.ndarray | None:
    """*axes* (one Axes or any nesting of them) flattened to a 1-D object array, or None for None.

    Parameters
    ----------
    axes : object
        The value given.
    name : str
        The parameter's name, for the message.

    Returns
    -------
    numpy.ndarray or None

    Raises
    ------
    ParameterTypeError
        When *axes* is not iterable axes, or any entry is not a :class:`matplotlib.axes.Axes`.
    """
    if axes is None:
        return None
    if isinstance(axes, (str, bytes)):
        raise ParameterTypeError(f"{name}={describe(axes)}: expected {_AXES_HINT} (or a sequence of them)")
    flat = np.ravel(np.asarray(axes, dtype=object))
    for i, a in enumerate(flat):
        if not isinstance(a, Axes):
            where = name if flat.size == 1 and not np.ndim(axes) else f"{name}[{i}]"
            raise ParameterTypeError(
                f"{where}={describe(a)} ({type(a).__name__}): expected {_AXES_HINT} (or a sequence of them)"
            )
    return flat


def check_modal(model, name: str = "model"):
    """Return *model* if it is a :class:`~suspension_ss.ModalModel`, else raise naming *name*.

    Parameters
    ----------
    model : object
        The value given.
    name : str
        The parameter's name, for the message.

    Returns
    -------
    ModalModel

    Raises
    ------
    ParameterTypeError
        For a car (pass ``car.modal()``), a full-state MechanicalSystem or a stack
        (pass ``.modal()`` or one design), or anything else.
    """
    model = resolve_model(model, name)  # a car gets the "pass car.modal()" message
    if not is_single_model(model, modal=True):
        raise ParameterTypeError(
            f"{name}={type(model).__name__}: mode shapes are a ModalModel's; pass {name}.modal() "
            "(for a ModelStack, one design: stack[i].modal())"
        )
    return model
