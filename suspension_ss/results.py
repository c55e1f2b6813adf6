"""Result types of the time-domain solvers.

:class:`SimulationResponse` is a :class:`control.TimeResponseData` (so
``.outputs``, ``.to_pandas()`` and ``.plot()`` work as in python-control) with
the simulation's context and a design axis: a response of one model has outputs
of shape ``(n_outputs, n_t)``; a response of a :class:`~suspension_ss.ModelStack`
is python-control's multi-trace form, ``(n_outputs, n_designs, n_t)``, one trace
per design.
"""

from __future__ import annotations

import control as ct
import numpy as np

from .errors import InvalidParameterError

__all__ = ["SimulationResponse"]


class SimulationResponse(ct.TimeResponseData):
    """A :class:`control.TimeResponseData` with the simulation's context.

    Outputs are the outputs asked for (by default every output of the system:
    ``body``, ``wheel``, ``stroke``, ``tire_deflection``, ``body_accel``,
    ``tire_force``, ...) plus ``<road>_elevation`` for each road input
    (``road_elevation`` for the quarter car).  For one model the inputs are the
    road displacements, their rates ``<road>_rate`` and the forces; for a stack
    the inputs, shared by every design, are in :attr:`input_signals`.  Index
    signals by name: ``resp.output("body")``.

    Extra attributes: ``model``, ``method``, ``roads`` (profile per road input,
    ``None`` for road samples), ``speed`` (m/s, the callable, or ``None``),
    ``distance`` (m travelled at each time, or ``None``), ``dt`` (s),
    ``n_designs`` (``None`` for a single model), ``input_signals``
    (``(names, array)`` of the inputs) and ``final_state`` (the state at the
    last time, shape ``(n_states,)`` or ``(n_designs, n_states)``).

    Built by :func:`~suspension_ss.simulate`, not by hand.

    Parameters
    ----------
    time, outputs, states, inputs : array_like
        As for :class:`control.TimeResponseData` (outputs ``(n_outputs, n_t)``, or
        ``(n_outputs, n_designs, n_t)`` with *multi_trace*).
    issiso, output_labels, state_labels, input_labels, title, transpose, return_x, squeeze : optional
        As for :class:`control.TimeResponseData`.
    multi_trace, trace_labels, trace_types, plot_inputs, sysname, params, success, message : optional
        As for :class:`control.TimeResponseData`.
    """

    model = None
    method = None
    roads = None
    speed = None
    distance = None
    dt = None
    n_designs = None
    input_signals = None
    final_state = None

    @property
    def states(self):
        """The state trajectories, or ``None`` when simulated with ``return_states=False``."""
        return None if self.x is None else super().states

    def output(self, name: str) -> np.ndarray:
        """The output *name* over :attr:`time`.

        Parameters
        ----------
        name : str
            An entry of ``output_labels``.

        Returns
        -------
        numpy.ndarray
            Shape ``(n_t,)`` for one model, ``(n_designs, n_t)`` for a stack.
        """
        try:
            i = self.output_labels.index(name)
        except ValueError:
            raise InvalidParameterError(
                f"output={name!r} is not an output of this response; outputs are {self.output_labels}"
            ) from None
        return np.asarray(self.y[i])

    def peak(self, name: str):
        """``(value, time)`` of the largest magnitude of output *name*.

        Parameters
        ----------
        name : str
            An entry of ``output_labels``.

        Returns
        -------
        (float, float) or (numpy.ndarray, numpy.ndarray)
            The signed value at the peak and its time (s); arrays over designs for a stack.
        """
        y = self.output(name)
        i = np.argmax(np.abs(y), axis=-1)
        value = np.take_along_axis(y, np.asarray(i)[..., None], axis=-1)[..., 0]
        if y.ndim == 1:
            return float(value), float(self.time[int(i)])
        return value, self.time[i]
