"""PNG figures of a scenario's results, drawn with the package's plots (for --figures and the HTML report)."""

from __future__ import annotations

import io

import matplotlib
import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from ..errors import ParameterTypeError, describe
from ..plots.modes import plot_mode_shapes

__all__ = ["figures", "check_result"]


def check_result(result, name: str = "result"):
    """Return *result* if it is a :class:`~suspension_ss.ScenarioResult`, else raise naming *name*.

    Parameters
    ----------
    result : object
        The value given.
    name : str
        The parameter's name, for the message.

    Returns
    -------
    ScenarioResult

    Raises
    ------
    ParameterTypeError
        For anything else (a model, a stack, a simulation response, ...).
    """
    # by what the report reads (a ScenarioResult's scenario and tables): the report does not import the scenarios
    if not all(hasattr(result, name) for name in ("scenario", "tables", "scalars", "summary")):
        raise ParameterTypeError(
            f"{name}={describe(result)} ({type(result).__name__}): expected a ScenarioResult, from "
            "suspension_ss.Scenario.from_toml(path).run(); for a model or a response use the plots "
            "(suspension_ss.plots) directly"
        )
    return result


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    return buf.getvalue()


def _label(name: str, unit: str) -> str:
    return f"{name.replace('_', ' ')} [{unit}]" if unit and unit != "-" else name.replace("_", " ")


def _table_figure(table, *, log: bool) -> Figure:
    n = len(table.columns) - 1
    fig = Figure(figsize=(8, 1.8 * n + 1), layout="constrained")
    axes = fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]
    x = table.data[:, 0]
    for i, ax in enumerate(axes, 1):
        y = table.data[:, i]
        (ax.loglog if log else ax.plot)(x, y, marker="o" if table.kind == "sweep" else None)
        ax.set_ylabel(_label(table.columns[i], table.units[i]), fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
    axes[-1].set_xlabel(_label(table.columns[0], table.units[0]))
    return fig


def figures(result) -> dict[str, bytes]:
    """PNG bytes of the figures of *result*, by file name.

    Parameters
    ----------
    result : ScenarioResult
        From :meth:`Scenario.run`.

    Returns
    -------
    dict of str to bytes

    Raises
    ------
    ParameterTypeError
        If *result* is not a ScenarioResult.
    """
    check_result(result)
    matplotlib.use("Agg")
    out = {}
    if "modes" in result.scenario.analyses:
        fig = plot_mode_shapes(result.scenario.car.modal(result.scenario.zeta))
        out["mode_shapes.png"] = _png(fig)
        plt.close(fig)
    for name, table in result.tables.items():
        out[f"{name}.png"] = _png(_table_figure(table, log=table.kind == "frequency"))
    return out
