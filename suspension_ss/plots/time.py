"""Time-response plots: any outputs of a simulation, and the paper's Figure 9."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..errors import InvalidParameterError
from ..paper.figure9 import paper_figure9
from ..units import to_si

__all__ = ["plot_figure9", "plot_response"]


def _scale(unit: str) -> float:
    return to_si(f"1 {unit}", "length", "unit")


def plot_response(response, outputs=("body", "wheel", "road_elevation"), ax=None, *, unit: str = "m"):
    """Plot length outputs of a :class:`~suspension_ss.solvers.simulate.SimulationResponse` against time.

    Parameters
    ----------
    response : SimulationResponse
        From :func:`suspension_ss.simulate`.
    outputs : sequence of str
        Output names; all must be lengths (unit m) for one axis.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; default a new figure.
    unit : str
        Length unit of the axis, e.g. ``"m"``, ``"mm"``, ``"ft"``, ``"in"``.

    Returns
    -------
    matplotlib.axes.Axes

    Raises
    ------
    InvalidParameterError
        For an unknown output or one that is not a length.
    """
    scale = _scale(unit)
    outputs = [outputs] if isinstance(outputs, str) else list(outputs)
    model = response.model
    system = model.system
    for name in outputs:
        response.output(name)  # an unknown name fails here, naming the outputs
        out_unit = "m" if name.endswith("_elevation") else system.output_unit(name)
        if out_unit != "m":
            raise InvalidParameterError(
                f"outputs includes {name!r}, which is in {out_unit}, not a length: plot_response draws "
                f"lengths on one axis in {unit}; plot {name!r} on its own axes from response.output({name!r})"
            )
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 4))
    for name in outputs:
        ax.plot(response.time, response.output(name) / scale, label=name.replace("_", " "))
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"displacement [{unit}]")
    ax.set_title(getattr(response, "title", None) or "time response")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    return ax


def plot_figure9(data=None, ax=None, *, unit: str = "ft", window=(0.0, 2.0)):
    """The paper's Figure 9: chassis, wheel centre, road, shock extension and its limit.

    Draws, as the Mathcad sheet does, the chassis position ``b = x_body + 0.75 ft``,
    the wheel centre ``x_wheel + wheel radius``, the road profile, the shock
    extension ``b - a`` with ``a = (l1/l2) x_wheel``, and the maximum-extension
    line ``0.75 ft + 2 in``.  Where the shock passes the line the excess is shaded
    red and annotated: the linear model is then being asked too much.

    Parameters
    ----------
    data : Figure9, optional
        From :func:`suspension_ss.paper.figure9.paper_figure9`; default the paper's case.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; default a new figure.
    unit : str
        Length unit of the vertical axis (default the sheet's feet).
    window : (float, float)
        Time range shown (s); default the sheet's 0-2 s.

    Returns
    -------
    matplotlib.axes.Axes
    """
    if data is None:
        data = paper_figure9()
    if len(window) != 2 or not window[0] < window[1]:
        raise InvalidParameterError(f"window={window!r}: expected (start, end) with start < end, in seconds")
    scale = _scale(unit)
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 5.2), layout="constrained")
    t = data.time
    ax.plot(t, data.chassis / scale, color="C0", lw=1.8, label="chassis position b")
    ax.plot(t, data.wheel_centre / scale, color="C2", lw=1.5, label="wheel centre")
    ax.plot(t, data.road / scale, color="0.35", lw=1.2, ls="--", label="road profile")
    ax.plot(t, data.shock / scale, color="C1", lw=1.5, label="shock extension b - a")
    ax.axhline(data.max_extension / scale, color="C3", lw=1.2, ls="-.", label="maximum shock extension")
    ax.axhline(data.equilibrium / scale, color="0.6", lw=0.8, ls=":", label="equilibrium")
    ex = data.exceedance
    if ex.exceeded:
        over = data.shock > data.max_extension
        ax.fill_between(t, data.max_extension / scale, data.shock / scale, where=over, color="C3", alpha=0.35,
                        label="beyond the limit")
        ax.annotate(f"{ex.excess / 0.0254:.3g} in ({ex.excess * 1e3:.3g} mm) past the limit, t = {ex.peak_time:.2f} s",
                    (ex.peak_time, ex.peak / scale), xytext=(8, 10), textcoords="offset points", color="C3",
                    fontsize=9)
    else:
        ax.annotate(f"margin {-ex.excess / 0.0254:.3g} in ({-ex.excess * 1e3:.3g} mm)", (ex.peak_time, ex.peak / scale),
                    xytext=(8, 10), textcoords="offset points", color="C1", fontsize=9)
    ax.set_xlim(*window)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"position [{unit}]")
    speed = getattr(data.response, "speed", None)
    where = f" at {speed / 0.44704:.3g} mph" if isinstance(speed, float) else ""
    ax.set_title(f"Quarter-car response over the road{where} (paper's Figure 9)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), fontsize=8, ncol=4, frameon=False)
    lo = min(np.min(data.road), np.min(data.wheel_centre), np.min(data.shock)) / scale
    hi = max(np.max(data.chassis), np.max(data.max_extension), np.max(data.shock)) / scale
    pad = 0.1 * (hi - lo)
    ax.set_ylim(lo - pad, hi + pad)
    return ax
