"""A nonlinear model as a python-control :class:`control.NonlinearIOSystem`, with named signals.

:func:`to_nlsys` wraps the model's own right-hand side and outputs
(:meth:`NonlinearSystem.rhs`, :meth:`NonlinearSystem.outputs`), so the system
python-control integrates is the very one :func:`~suspension_ss.simulate`
steps, evaluated from the state at every call (the regime -- which contacts
are engaged -- follows from ``p > 0`` and ``F > 0``, with no memory):

* **states** ``x_<dof>`` then ``v_<dof>``: ``z = [x; x']`` from the linear
  model's static equilibrium (velocities, not the linear state space's
  ``w_<dof>``);
* **inputs** ``<road>`` (elevations, m), ``<road>_rate`` (their rates, m/s, named
  as the linear ``state_space(road_rate_inputs=True)`` names them), then the
  force inputs (``heave_force``, ...);
* **outputs** the model's :attr:`~NonlinearSystem.output_names`: the linear
  outputs with their meaning kept (dynamic, about static equilibrium), then
  ``tire_load``, ``bump_stop_force``, ``top_out_force``, ... .

The system can be interconnected with controllers (:func:`control.interconnect`
by signal names) and run by :func:`control.input_output_response`, which
integrates it with :func:`scipy.integrate.solve_ivp` and no event location: a
contact switching inside a step is met by the step-size control only, so that
path is an independent check, and slower, not the package's engine.
"""

from __future__ import annotations

import control as ct
import numpy as np

from ..errors import ParameterTypeError, describe

__all__ = ["to_nlsys"]


def _checked_name(name, model) -> str:
    if name is None:
        return str(model.name)
    if not isinstance(name, str) or not name:
        raise ParameterTypeError(f"name={describe(name)}: expected a non-empty string naming the system")
    return name


def to_nlsys(model, *, name: str | None = None) -> ct.NonlinearIOSystem:
    """The nonlinear model as a :class:`control.NonlinearIOSystem` (``control.nlsys``) with named signals.

    Parameters
    ----------
    model : NonlinearSystem
        The model (``car.with_limits(...)``).
    name : str, optional
        The system's name (default the model's).

    Returns
    -------
    control.NonlinearIOSystem
        ``updfcn(t, z, u, params) = model.rhs(t, z, u)`` and ``outfcn(t, z, u, params) =
        model.outputs(z, u)``; states ``x_<dof>``, ``v_<dof>``; inputs ``<road>``,
        ``<road>_rate``, forces; outputs ``model.output_names``.  Start it from
        ``numpy.concatenate(model.initial)`` (zeros: at rest in static equilibrium).

    Raises
    ------
    ParameterTypeError
        For a model that is not nonlinear (a linear model is already a
        :class:`control.StateSpace`: ``system.state_space(road_rate_inputs=True)``),
        or a *name* that is not a string.

    Examples
    --------
    >>> import control as ct
    >>> import numpy as np
    >>> import suspension_ss as ss
    >>> model = ss.QuarterCar.mini_baja().with_limits(lift_off=True)
    >>> sys = model.to_nlsys()
    >>> sys.input_labels, sys.state_labels
    (['road', 'road_rate'], ['x_body', 'x_wheel', 'v_body', 'v_wheel'])
    >>> resp = ct.input_output_response(sys, np.linspace(0, 1, 101), np.zeros((2, 101)),
    ...                                 initial_state=np.concatenate(model.initial))
    >>> float(np.max(np.abs(resp.outputs[sys.find_output("tire_force")]))) < 1e-9  # at rest on the road
    True
    """
    if not getattr(model, "is_nonlinear", False):
        raise ParameterTypeError(
            f"model={describe(model)}: to_nlsys takes a nonlinear model (car.with_limits(...)); a linear model is "
            "already a control.StateSpace: system.state_space(road_rate_inputs=True)"
        )
    label = _checked_name(name, model)
    outputs = tuple(model.output_names)
    rhs, out = model.rhs, model.outputs

    def update(t, z, u, params):
        """``z'`` of the regime the state is in."""
        return rhs(t, z, np.atleast_1d(u))

    def output(t, z, u, params):
        """Every output, for one state and input."""
        return out(z, np.atleast_1d(u), outputs)

    return ct.nlsys(update, output, inputs=list(model.input_names), outputs=list(outputs),
                    states=list(model.state_names), name=label)
