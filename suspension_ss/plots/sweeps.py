"""Plots of design sweeps: carpet plots and Pareto fronts.

:func:`carpet` draws a two-parameter sweep either in the plane of two
**metrics** -- one line per value of each parameter, the classic carpet of a
trade study (e.g. ``a_w`` against ``tire_load_rms`` with lines of constant
damping and of constant stiffness) -- or in the plane of two **parameters**,
as filled contours of one metric.  :func:`pareto` draws every design of a
sweep in the plane of two metrics with its Pareto front.  Both take ``ax=None``
(a new figure), ``label=`` and ``chosen=`` (a design to mark) and return the axes.
"""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from .._checks import boolean
from .._quantity import is_quantity
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..sweeps.pareto import flatten, pareto_front
from ._inputs import check_ax

__all__ = ["carpet", "pareto"]


def _label(dataset, name: str) -> str:
    """Axis label of variable *name*: its description in words (``long_name``) and its units."""
    attrs = dataset[name].attrs
    units = attrs.get("units", "")
    text = attrs.get("long_name") or name.replace("_", " ")
    return f"{text} [{units}]" if units else text


def _check(dataset) -> None:
    """Refuse anything but an xarray Dataset."""
    if not isinstance(dataset, xr.Dataset):
        raise ParameterTypeError(f"dataset={describe(dataset)}: expected an xarray.Dataset from suspension_ss.sweep")


def _value(item, unit: str):
    """A float from a number or a quantity (converted to *unit*)."""
    if is_quantity(item):
        return float(np.asarray(item.m_as(unit))) if unit else float(np.asarray(item.magnitude))
    return float(np.asarray(item))


def _chosen_xy(chosen, x: str, y: str, dataset) -> tuple[float, float]:
    """``(x, y)`` of a design given as an optimisation result, a mapping or a one-design dataset."""
    ux, uy = (dataset[n].attrs.get("units", "") if n in dataset.variables else "" for n in (x, y))
    if isinstance(chosen, xr.Dataset):
        return _value(chosen[x].values, ux), _value(chosen[y].values, uy)
    for attr in ("metrics", "parameters"):  # an OptimizationResult has both
        mapping = getattr(chosen, attr, None)
        if isinstance(mapping, Mapping) and x in mapping and y in mapping:
            return _value(mapping[x], ux), _value(mapping[y], uy)
    if isinstance(chosen, Mapping) and x in chosen and y in chosen:
        return _value(chosen[x], ux), _value(chosen[y], uy)
    if hasattr(chosen, "metrics") and hasattr(chosen, "parameters"):
        both = {**chosen.parameters, **chosen.metrics}
        if x in both and y in both:
            return _value(both[x], ux), _value(both[y], uy)
    raise InvalidParameterError(
        f"chosen={describe(chosen)} does not give {x!r} and {y!r}: pass an OptimizationResult, a mapping "
        f"{{{x!r}: ..., {y!r}: ...}} or one design of a Pareto front (front.isel(design=i))"
    )


def _mark(ax, chosen, x, y, dataset) -> None:
    """Mark the chosen design with a star."""
    cx, cy = _chosen_xy(chosen, x, y, dataset)
    ax.plot([cx], [cy], marker="*", markersize=16, color="crimson", markeredgecolor="k", linestyle="none",
            label="chosen design", zorder=5)


def _fmt(value) -> str:
    """A short text for a parameter value in a line label."""
    if isinstance(value, (float, np.floating)):
        return f"{value:.4g}"
    return str(value)


def carpet(dataset, x: str, y: str, *, metric: str | None = None, ax=None, label: str | None = None,
           chosen=None, levels: int = 12, annotate: bool = True):
    """A carpet plot of a two-parameter sweep.

    With *x* and *y* two **metrics** (variables of *dataset*): one solid line
    per value of the first swept parameter and one dashed line per value of the
    second, through the designs' ``(x, y)`` -- the trade-off mapped by the two
    parameters.  With *x* and *y* two **parameters** (dimensions): filled
    contours of *metric* over the grid.

    Parameters
    ----------
    dataset : xarray.Dataset
        A :func:`~suspension_ss.sweep` result with one or two dimensions (select
        the others first, e.g. ``ds.isel(zeta=0)``).
    x, y : str
        Two metrics, or two swept parameters.
    metric : str, optional
        The metric contoured when *x* and *y* are parameters.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; default a new figure.
    label : str, optional
        Legend label of the carpet (default none) or the colour bar's label (default the metric's).
    chosen : OptimizationResult, mapping or xarray.Dataset, optional
        A design to mark with a star: its values of *x* and *y* are read from
        the result's metrics/parameters, the mapping or the one-design dataset.
    levels : int
        Contour levels (parameter plane).
    annotate : bool
        Write each line's parameter value at its end (metric plane).

    Returns
    -------
    matplotlib.axes.Axes

    Raises
    ------
    InvalidParameterError
        For names that are neither variables nor dimensions, a mix of the two,
        more than two dimensions, or a parameter plane without *metric*.
    ParameterTypeError
        For a *dataset* that is not an :class:`xarray.Dataset`, *ax* not a
        matplotlib Axes, or *annotate* not a bool.
    """
    _check(dataset)
    ax = check_ax(ax)
    annotate = boolean(annotate, "annotate")
    if x in dataset.data_vars and y in dataset.data_vars:
        sweep_dims = list(dataset[x].dims)
        if len(sweep_dims) > 2 or not sweep_dims:
            raise InvalidParameterError(
                f"{x!r} has dimensions {sweep_dims}: a carpet shows one or two swept parameters; select the "
                f"others first, e.g. dataset.isel({sweep_dims[-1]}=0)" if sweep_dims else
                f"{x!r} has no dimension: nothing to draw"
            )
        if ax is None:
            _, ax = plt.subplots(figsize=(7, 5))
        xv = dataset[x].transpose(*sweep_dims).values
        yv = dataset[y].transpose(*sweep_dims).values
        styles = [dict(color="tab:blue", linestyle="-"), dict(color="tab:orange", linestyle="--")]
        first = True
        for k, dim in enumerate(sweep_dims):
            xs = np.moveaxis(xv, k, -1).reshape(-1, xv.shape[k])
            ys = np.moveaxis(yv, k, -1).reshape(-1, yv.shape[k])
            other = [d for d in sweep_dims if d != dim]
            values = dataset[other[0]].values if other else [None]
            for line, (row_x, row_y) in enumerate(zip(xs, ys)):
                ax.plot(row_x, row_y, marker="o", markersize=2.5, linewidth=1.1, **styles[k],
                        label=label if (label and first) else None)
                first = False
                if annotate and other and np.isfinite(row_x[-1]) and np.isfinite(row_y[-1]):
                    ax.annotate(f"{other[0]}={_fmt(values[line])}", (row_x[-1], row_y[-1]), fontsize=6,
                                color=styles[k]["color"], xytext=(3, 0), textcoords="offset points")
        ax.set_xlabel(_label(dataset, x))
        ax.set_ylabel(_label(dataset, y))
        if len(sweep_dims) == 2:
            ax.set_title(f"carpet: lines of constant {sweep_dims[1]} (solid) and of constant {sweep_dims[0]} "
                         "(dashed)", fontsize=9)
        else:
            ax.set_title(f"over {sweep_dims[0]}", fontsize=9)
    elif x in dataset.dims and y in dataset.dims:
        if metric is None or metric not in dataset.data_vars:
            raise InvalidParameterError(
                f"metric={describe(metric)}: x={x!r} and y={y!r} are parameters, so name the metric to contour, "
                f"one of {[str(v) for v in dataset.data_vars if v != 'completed']}"
            )
        field = dataset[metric]
        if set(field.dims) != {x, y}:
            raise InvalidParameterError(
                f"{metric!r} has dimensions {list(field.dims)}: select all but {x!r} and {y!r} first"
            )
        if ax is None:
            _, ax = plt.subplots(figsize=(7, 5))
        z = field.transpose(y, x).values
        filled = ax.contourf(dataset[x].values, dataset[y].values, z, levels=levels, cmap="viridis")
        ax.contour(dataset[x].values, dataset[y].values, z, levels=filled.levels, colors="k", linewidths=0.4)
        ax.figure.colorbar(filled, ax=ax, label=label or _label(dataset, metric))
        ax.set_xlabel(_label(dataset, x))
        ax.set_ylabel(_label(dataset, y))
        ax.set_title(metric.replace("_", " "), fontsize=9)
    else:
        names = [str(v) for v in dataset.data_vars if v != "completed"]
        raise InvalidParameterError(
            f"x={x!r}, y={y!r}: give two metrics {names} (a carpet in the metric plane) or two swept "
            f"parameters {list(dataset.dims)} with metric= (contours)"
        )
    if chosen is not None:
        _mark(ax, chosen, x, y, dataset)
    if chosen is not None or label:
        ax.legend(fontsize=8)
    return ax


def pareto(dataset, x: str, y: str, *, front=None, chosen=None, ax=None, label: str | None = "Pareto front",
           maximize=None):
    """Every design of a sweep in the plane of two metrics, with the Pareto front.

    Parameters
    ----------
    dataset : xarray.Dataset
        A :func:`~suspension_ss.sweep` result.
    x, y : str
        Two metrics.
    front : xarray.Dataset, optional
        Its front (default ``pareto_front(dataset, minimize=[x, y])``, or with *maximize*).
    chosen : OptimizationResult, mapping, int or xarray.Dataset, optional
        A design to mark with a star: an index into *front*, one design of it
        (``front.isel(design=i)``), a mapping or an optimisation result.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; default a new figure.
    label : str, optional
        Legend label of the front.
    maximize : str or sequence of str, optional
        Those of *x*, *y* to maximise when the front is computed here.

    Returns
    -------
    matplotlib.axes.Axes

    Raises
    ------
    InvalidParameterError
        For names that are not metrics of the dataset.
    ParameterTypeError
        For a *dataset* that is not an :class:`xarray.Dataset` or *ax* not a matplotlib Axes.
    """
    _check(dataset)
    ax = check_ax(ax)
    for name in (x, y):
        if name not in dataset.data_vars:
            raise InvalidParameterError(
                f"{name!r} is not a metric of the dataset; its metrics are "
                f"{[str(v) for v in dataset.data_vars if v != 'completed']}"
            )
    high = [] if maximize is None else ([maximize] if isinstance(maximize, str) else list(maximize))
    if front is None:
        front = pareto_front(dataset, minimize=[n for n in (x, y) if n not in high], maximize=high or None)
    flat = flatten(dataset)
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 5))
    ax.plot(flat[x].values, flat[y].values, "o", color="0.7", markersize=3, label="designs")
    order = np.argsort(front[x].values)
    ax.plot(front[x].values[order], front[y].values[order], "o-", color="tab:red", markersize=4, label=label)
    if chosen is not None:
        if isinstance(chosen, (int, np.integer)) and not isinstance(chosen, bool):
            chosen = front.isel(design=int(chosen))
        _mark(ax, chosen, x, y, dataset)
    ax.set_xlabel(_label(dataset, x))
    ax.set_ylabel(_label(dataset, y))
    ax.legend(fontsize=8)
    return ax
