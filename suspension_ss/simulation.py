"""Time responses over arbitrary roads: ``simulate`` by lsim or by impulse convolution.

:func:`simulate` drives a :class:`~suspension_ss.ModalModel` (or the full-state
model of a :class:`~suspension_ss.MechanicalSystem`) over a road profile at a
speed, with optional direct forces and initial conditions, and returns a
:class:`SimulationResponse` (a :class:`control.TimeResponseData`) whose outputs
are every physical output of the system plus the road elevation.

Two independent solvers:

* ``method="lsim"``: :func:`control.forced_response` on the named state space
  (block-diagonal for the modal model).  It holds the inputs linear between
  samples (first-order hold) and steps the state exactly, so its error is
  O(dt^2) for a smooth road.
* ``method="convolution"``: the paper's impulse convolution per mode
  (:mod:`suspension_ss.convolution`), trapezoidal rule, also O(dt^2) (or
  O(dt^4) with ``order=4``).

Time-step rule: ``dt <= 1 / (10 f_max)``, ``f_max = max |lambda(A)| / 2 pi`` the
fastest pole of the model in Hz (11.93 Hz, i.e. dt <= 8.38 ms, for the paper's
car).  A coarser step raises :class:`TimeStepWarning`.
"""

from __future__ import annotations

import functools
import warnings
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from ._checks import real_array
from ._quantity import magnitude
from ._statespace import output_matrices, resolve_model
from .errors import (
    InvalidParameterError,
    ParameterTypeError,
    TimeStepWarning,
    describe,
)
from .roads import as_profile, distance_travelled
from .units import to_si

__all__ = [
    "METHODS",
    "STEPS_PER_PERIOD",
    "SimulationResponse",  # noqa: F822 - provided lazily by __getattr__
    "simulate",
    "time_grid",
]

#: Solvers accepted by :func:`simulate`.
METHODS = ("lsim", "convolution")

#: The time-step rule: at least this many steps per period of the fastest pole.
STEPS_PER_PERIOD = 10

#: Relative tolerance on the spacing of a "uniform" time grid.
UNIFORM_RTOL = 1e-6


@functools.cache
def _response_class():
    """Build :class:`SimulationResponse` on first use (python-control imports matplotlib)."""
    import control as ct

    class SimulationResponse(ct.TimeResponseData):
        """A :class:`control.TimeResponseData` with the simulation's context.

        Outputs are every output of the system (``body``, ``wheel``, ``stroke``,
        ``tire_deflection``, ``body_accel``, ``tire_force``, ...) plus
        ``<road>_elevation`` for each road input (``road_elevation`` for the quarter
        car); inputs are the road displacements, their rates ``<road>_rate`` and
        the forces.  Index signals by name: ``resp.outputs["body"]``.

        Extra attributes: ``model``, ``method``, ``roads`` (profile per road
        input), ``speed`` (m/s or the callable), ``distance`` (m travelled at each
        time), ``dt`` (s).
        """

        def output(self, name: str) -> np.ndarray:
            """The output *name* as a 1-D array over :attr:`time`.

            Parameters
            ----------
            name : str
                An entry of ``output_labels``.

            Returns
            -------
            numpy.ndarray
            """
            try:
                i = self.output_labels.index(name)
            except ValueError:
                raise InvalidParameterError(
                    f"output={name!r} is not an output of this response; outputs are {self.output_labels}"
                ) from None
            return np.asarray(self.y[i])

        def peak(self, name: str) -> tuple[float, float]:
            """``(value, time)`` of the largest magnitude of output *name*.

            Parameters
            ----------
            name : str
                An entry of ``output_labels``.

            Returns
            -------
            (float, float)
                The signed value at the peak and its time (s).
            """
            y = self.output(name)
            i = int(np.argmax(np.abs(y)))
            return float(y[i]), float(self.time[i])

    SimulationResponse.__module__ = __name__
    SimulationResponse.__qualname__ = "SimulationResponse"  # importable by this name
    return SimulationResponse


def __getattr__(name):
    if name == "SimulationResponse":  # lazily, so importing suspension_ss does not import control
        return _response_class()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


# ---------------------------------------------------------------- validation
def time_grid(t, name: str = "t") -> np.ndarray:
    """Validate a simulation time grid: 1-D, at least 2 points, increasing, uniform.

    Parameters
    ----------
    t : array_like or pint.Quantity
        Times (s).
    name : str
        Parameter name for the messages.

    Returns
    -------
    numpy.ndarray
        The grid as floats in seconds.

    Raises
    ------
    InvalidParameterError
        Naming *name*, for an empty, too short, non-increasing or non-uniform grid.
    UnitError
        For a quantity that is not a time.
    """
    arr = np.asarray(real_array(magnitude(t, "s", name, "time"), name), float)
    if arr.ndim != 1 or arr.size < 2:
        raise InvalidParameterError(
            f"{name} has shape {arr.shape}: expected a 1-D array of at least 2 times, "
            "e.g. numpy.linspace(0, 2, 2001)"
        )
    steps = np.diff(arr)
    if np.any(steps <= 0):
        i = int(np.flatnonzero(steps <= 0)[0])
        raise InvalidParameterError(
            f"{name} must be strictly increasing: {name}[{i}]={arr[i]:g} s, {name}[{i + 1}]={arr[i + 1]:g} s"
        )
    dt = (arr[-1] - arr[0]) / (arr.size - 1)
    if np.max(np.abs(steps - dt)) > UNIFORM_RTOL * dt:
        raise InvalidParameterError(
            f"{name} is not uniformly spaced (steps from {steps.min():.6g} to {steps.max():.6g} s): "
            "both solvers need equal steps; use numpy.linspace(t0, t1, n)"
        )
    return arr


def _fastest_pole_hz(model) -> float:
    form, _, _ = output_matrices(model)
    n = form.size
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-form.stiffness, -form.damping]])
    return float(np.max(np.abs(np.linalg.eigvals(a)))) / (2 * np.pi) if n else 0.0


def _check_step(model, dt: float) -> None:
    f_max = _fastest_pole_hz(model)
    if f_max > 0 and dt > 1.0 / (STEPS_PER_PERIOD * f_max):
        warnings.warn(
            f"time step dt={dt:.4g} s is coarse for the fastest mode ({f_max:.4g} Hz): the rule is "
            f"dt <= 1/({STEPS_PER_PERIOD} f_max) = {1 / (STEPS_PER_PERIOD * f_max):.4g} s; "
            "use a finer time grid",
            TimeStepWarning,
            stacklevel=3,
        )


def _road_signals(system, road, speed, t):
    names = system.road_names
    if road is None:
        zeros = np.zeros((len(names), t.size))
        return {}, zeros, zeros.copy(), None
    if not names:
        raise InvalidParameterError(
            f"road={describe(road)} was given but {system.name} has no road inputs; pass road=None"
        )
    if isinstance(road, Mapping):
        unknown = set(road) - set(names)
        if unknown:
            raise InvalidParameterError(
                f"road names the inputs {sorted(unknown)}, which do not exist; the road inputs are {list(names)}"
            )
        profiles = {n: as_profile(road[n], f"road[{n!r}]") if n in road else None for n in names}
    elif len(names) == 1:
        profiles = {names[0]: as_profile(road)}
    else:
        first, second = names[0], names[1]
        raise InvalidParameterError(
            f"{system.name} has road inputs {list(names)}: pass road as a mapping "
            f"{{input_name: profile}}, e.g. {{{first!r}: p, {second!r}: p.shifted(wheelbase)}} "
            "(a tire behind another meets the road a wheelbase later)"
        )
    if speed is None:
        raise InvalidParameterError("speed=None: a road needs a vehicle speed, e.g. speed='10 mph'")
    distance, _ = distance_travelled(t, speed)
    y = np.zeros((len(names), t.size))
    yd = np.zeros_like(y)
    for i, n in enumerate(names):
        if profiles[n] is not None:
            y[i], yd[i] = profiles[n].time_signal(t, speed)
    return profiles, y, yd, distance


def _force_signals(system, forces, t):
    names = system.force_names
    f = np.zeros((len(names), t.size))
    if forces is None:
        return f
    if not isinstance(forces, Mapping):
        raise ParameterTypeError(
            f"forces={describe(forces)}: expected a mapping {{input_name: callable of time or samples}}"
        )
    for key, value in forces.items():
        if key not in names:
            raise InvalidParameterError(
                f"forces names the input {key!r}, which is not a force input; the force inputs are {list(names)}"
            )
        label = f"forces[{key!r}]"
        samples = value(t.copy()) if callable(value) else value
        arr = np.asarray(real_array(samples, label), float)
        if arr.shape == ():
            arr = np.full(t.shape, float(arr))
        if arr.shape != t.shape:
            raise InvalidParameterError(
                f"{label} has shape {arr.shape}: expected one sample per time ({t.shape})"
            )
        f[names.index(key)] = arr
    return f


# ---------------------------------------------------------------- simulation
def simulate(model, road=None, *, speed=None, t, method: str = "lsim", x0=None, v0=None,
             forces: Mapping[str, Callable | Any] | None = None, order: int = 2):
    """Time response of a suspension model driven over a road.

    Parameters
    ----------
    model : ModalModel or MechanicalSystem
        The decoupled modal model (``car.modal()``) or a physical system, simulated
        with its full-state model (``car.system()``).
    road : RoadProfile, callable, mapping or None
        Elevation (m) as a function of distance (m): a
        :class:`~suspension_ss.roads.RoadProfile`, any vectorised callable, or a
        mapping ``{road_input_name: profile}`` for several road inputs (inputs left
        out of the mapping stay flat).  ``None``: no road motion (forced or free
        response).
    speed : float, quantity, str or callable
        Vehicle speed (m/s, or e.g. ``"10 mph"``), or a callable ``v(t)`` in m/s.
        The tire is at distance ``s = v t`` at time ``t`` (``s(0) = 0``).
    t : array_like or quantity
        Uniform, increasing time grid (s).
    method : {"lsim", "convolution"}
        Solver; both are second order in dt for a smooth road (see module notes).
        ``"convolution"`` needs decoupled modes: a ModalModel, or a proportionally
        damped MechanicalSystem.
    x0, v0 : array_like, shape (n_dof,), optional
        Initial physical displacements (m) and velocities (m/s) at ``t[0]``.
    forces : mapping, optional
        ``{force_input_name: f}`` with ``f`` a callable of time (s) returning
        newtons, or an array of samples on *t*.
    order : {2, 4}
        Quadrature order of ``method="convolution"``: 2 (default) the
        trapezoidal rule, 4 Gregory's end corrections
        (:func:`~suspension_ss.convolution.trapezoid_convolution`).  Ignored by lsim,
        which is second order.

    Returns
    -------
    SimulationResponse
        A :class:`control.TimeResponseData`: ``resp.outputs["stroke"]``,
        ``resp.to_pandas()``.  Outputs with a direct road-velocity term (the tire
        damper's share of ``tire_force``, ``wheel_accel``) use the **exact** road
        rate ``y'(t) = (dy/ds)(s(t)) v(t)`` from the profile's
        :meth:`~suspension_ss.roads.RoadProfile.slope`, never a finite difference
        of the time samples.  ``<road>_elevation`` is the road under the tire.

    Raises
    ------
    InvalidParameterError
        For a bad time grid, zero or negative speed, a road returning NaN or the
        wrong shape, initial conditions of the wrong length, unknown input names,
        or ``method="convolution"`` on a non-proportionally damped system.
    ParameterTypeError
        For a model or road of the wrong type (a QuarterCar: pass ``car.modal()``).

    Warns
    -----
    TimeStepWarning
        When ``dt > 1/(10 f_max)``.

    Examples
    --------
    >>> from suspension_ss.quarter_car import QuarterCar
    >>> from suspension_ss.roads import paper_road
    >>> car = QuarterCar.mini_baja()
    >>> resp = simulate(car.modal(), paper_road(), speed="10 mph", t=np.linspace(0, 2, 2001))
    >>> resp.output_labels[:3]
    ['body', 'body_vel', 'body_accel']
    """
    from .modal import ModalModel

    model = resolve_model(model)
    if method not in METHODS:
        raise InvalidParameterError(f"method={method!r}: expected one of {list(METHODS)}")
    if order not in (2, 4) or isinstance(order, bool):
        raise InvalidParameterError(f"order={order!r}: the convolution's quadrature order is 2 or 4")
    t = time_grid(t)
    dt = (t[-1] - t[0]) / (t.size - 1)
    _check_step(model, dt)
    system = model.system if isinstance(model, ModalModel) else model
    profiles, y, yd, distance = _road_signals(system, road, speed, t)
    f = _force_signals(system, forces, t)
    state0 = model.initial_state(x0, v0, road0=y[:, 0] if y.shape[0] else None)
    if method == "lsim":
        outputs, states, state_names = _lsim(model, t, y, yd, f, state0)
    else:
        outputs, states, state_names = _convolution(model, t, y, yd, f, x0, v0, order)
    _, om, _ = output_matrices(model)
    names = list(om.names) + [f"{r}_elevation" for r in system.road_names]
    outputs = np.vstack([outputs, y])
    inputs = np.vstack([y, yd, f])
    input_names = list(system.road_names) + [f"{r}_rate" for r in system.road_names] + list(system.force_names)
    cls = _response_class()
    resp = cls(t, outputs, states, inputs, issiso=False, output_labels=names, state_labels=state_names,
               input_labels=input_names, title=f"{system.name}: {method}", sysname=system.name,
               plot_inputs=False)
    resp.model = model
    resp.method = method
    resp.roads = profiles
    resp.speed = speed if callable(speed) and not isinstance(speed, str) else (
        None if speed is None else to_si(speed, "speed", "speed"))
    resp.distance = distance
    resp.dt = dt
    return resp


def _lsim(model, t, y, yd, f, state0):
    import control as ct

    has_roads = y.shape[0] > 0
    sys = model.state_space(road_rate_inputs=has_roads)
    u = np.vstack([y, yd, f]) if has_roads else f
    if u.shape[0] == 0:
        u = np.zeros((sys.ninputs, t.size))
    res = ct.forced_response(sys, t, u, state0, return_states=True, squeeze=False)
    return np.asarray(res.outputs), np.asarray(res.states), list(sys.state_labels)


def _convolution(model, t, y, yd, f, x0, v0, order):
    from .convolution import modal_convolution
    from .mechanical import MechanicalSystem
    from .modal import ModalModel

    physical = isinstance(model, MechanicalSystem)
    if physical:
        if not model.is_proportionally_damped:
            raise InvalidParameterError(
                f"method='convolution' needs decoupled modes but {model.name} is not proportionally "
                "damped: use method='lsim', or simulate its modal model system.modal(zeta)"
            )
        modal = model.modal()
    else:
        modal = model
    form, om, system = output_matrices(modal)
    state0 = modal.initial_state(x0, v0, road0=y[:, 0] if y.shape[0] else None)
    n = modal.n_modes
    r0, w0 = state0[0::2], state0[1::2]
    rdot0 = w0 + form.road_rate_gain @ y[:, 0] if y.shape[0] else w0
    k = np.diag(form.stiffness)
    c = np.diag(form.damping)
    r, rdot = modal_convolution(k, c, t, road=y, road_gain=form.road_gain, road_rate_gain=form.road_rate_gain,
                                force=f, force_gain=form.force_gain, r0=r0, rdot0=rdot0, order=order)
    outputs = om.position @ r + om.velocity @ rdot + om.road @ y + om.road_rate @ yd + om.force @ f
    w = rdot - form.road_rate_gain @ y
    if physical:  # x = S r and w_x = x' - M^-1 B_c y = S w (since S S^T = M^-1)
        s = modal.mode_shapes
        states = np.vstack([s @ r, s @ w])
        names = [f"x_{d}" for d in system.dof_names] + [f"w_{d}" for d in system.dof_names]
        return outputs, states, names
    states = np.empty((2 * n, t.size))
    states[0::2], states[1::2] = r, w
    assert isinstance(modal, ModalModel)
    return outputs, states, list(modal.state_names)
