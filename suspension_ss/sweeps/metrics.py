"""Named ride metrics of a stack of designs, and user metrics.

Every metric maps a response of a stack of designs to one number per design.
The named metrics, on the quarter car's outputs:

=================  =====================  ========  ===============================================================
name               output                 unit      value
=================  =====================  ========  ===============================================================
``a_w``            ``body_accel``         m/s^2     ISO 2631-1 ``Wk``-weighted r.m.s. (:func:`~suspension_ss.iso2631.evaluate`)
``vdv``            ``body_accel``         m/s^1.75  vibration dose value (``Wk``)
``mtvv``           ``body_accel``         m/s^2     maximum transient vibration value (``Wk``, 1 s)
``crest_factor``   ``body_accel``         1         peak over r.m.s. of the weighted acceleration
``tire_load_rms``  ``tire_force``         1         r.m.s. dynamic tire load over the static load
``tire_load_min``  ``tire_force``         1         most negative dynamic load over the static load (< -1: lift-off)
``lift_off_time``  ``tire_force``         s         total time off the ground
``travel_peak``    ``suspension_travel``  m         largest magnitude of the suspension travel
``travel_rms``     ``suspension_travel``  m         r.m.s. suspension travel
=================  =====================  ========  ===============================================================

With ``domain="time"`` they come from a simulated response (the ISO 2631
values after the weighting's settling time, :func:`~suspension_ss.iso2631.settling_time`;
the road-holding and working-space values over the whole record, as
:func:`~suspension_ss.analysis.ride.road_holding` and
:func:`~suspension_ss.analysis.ride.working_space` give them).  With
``domain="spectral"`` only the r.m.s. metrics exist -- ``a_w`` (``Wk``-weighted
r.m.s. of the acceleration PSD), ``tire_load_rms`` and ``travel_rms`` -- from
:func:`~suspension_ss.analysis.spectral.spectral_response`; peaks, doses and
times need a time history.

The static tire load is ``system.static_outputs["tire_force"]`` of each design;
for a system without one it is computed from gravity: the static deflection
``x_s = -K^-1 M g e`` (``e`` = 1 on translational degrees of freedom, 0 on
rotations) read through the output's displacement row.  For the quarter car
that is ``(m_s + m_u) g``.

A user metric is a callable ``f(response) -> array over designs``, given the
:class:`~suspension_ss.SimulationResponse` of the stack (``domain="time"``) or
its :class:`~suspension_ss.analysis.spectral.SpectralResponse`
(``domain="spectral"``); wrap it in :class:`Metric` to give it a unit and the
outputs it needs.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from ..analysis import iso2631
from ..analysis.ride import road_holding, working_space
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..models.modal import rigid_body_tolerance

__all__ = [
    "Metric",
    "METRICS",
    "STANDARD_GRAVITY",
    "resolve_metrics",
    "needed_outputs",
    "check_outputs",
    "static_loads",
]

#: Standard gravity (m/s^2), for static loads computed from the masses.
STANDARD_GRAVITY = 9.80665

#: Designs weighted together by the ISO 2631 filter (small blocks stay in cache; the values do not change).
COMFORT_BLOCK = 16


@dataclass(frozen=True, eq=False)
class Metric:
    """A metric: one number per design from the response of a stack of designs.

    Parameters
    ----------
    name : str
        The name of the dataset variable.
    function : callable, optional
        ``function(response) -> array of shape (n_designs,)``; *response* is the
        stack's SimulationResponse (``domain="time"``) or SpectralResponse
        (``domain="spectral"``).  ``None`` for the named metrics, which use their
        own implementations.
    units : str
        Unit of the values (the variable's ``units`` attribute); ``""`` for a ratio.
    outputs : tuple of str, optional
        The outputs the function reads (only these are simulated); ``None``: all.
    description : str
        One line for the variable's ``long_name`` attribute.

    Examples
    --------
    >>> import numpy as np
    >>> peak_accel = Metric("peak_accel", lambda r: np.abs(r.output("body_accel")).max(axis=-1),
    ...                     units="m/s^2", outputs=("body_accel",))
    >>> peak_accel.units
    'm/s^2'
    """

    name: str
    function: Callable | None = None
    units: str = ""
    outputs: tuple | None = None
    description: str = ""
    _time: Callable | None = field(default=None, repr=False)
    _spectral: Callable | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        """Validate the name and the function; store the outputs as a tuple."""
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise ParameterTypeError(
                f"Metric name={describe(self.name)}: expected an identifier, e.g. 'peak_accel'"
            )
        if self.function is not None and not callable(self.function):
            raise ParameterTypeError(
                f"Metric {self.name!r}: function={describe(self.function)} is not callable; "
                "pass f(response) -> array over designs"
            )
        if self.outputs is not None:
            outs = (self.outputs,) if isinstance(self.outputs, str) else tuple(self.outputs)
            object.__setattr__(self, "outputs", outs)

    @property
    def spectral(self) -> bool:
        """True if the metric can be computed from a spectral response."""
        return self.function is not None or self._spectral is not None

    def compute(self, response, stack, cache: dict, method: str) -> np.ndarray:
        """The metric of every design of *stack*.

        Parameters
        ----------
        response : SimulationResponse or SpectralResponse
            The stack's response.
        stack : ModelStack
            The designs.
        cache : dict
            Shared by the metrics of one batch (the ISO 2631 evaluation is done once).
        method : {"time", "spectral"}
            Which kind of response *response* is.

        Returns
        -------
        numpy.ndarray
            Whatever the implementation returns (checked by the caller).
        """
        if self.function is not None:
            return self.function(response)
        impl = self._time if method == "time" else self._spectral
        return impl(response, stack, cache)


# ------------------------------------------------------------------ static loads
def _gravity_static(system, output: str):
    """Static value of *output* under gravity, ``row . (-K^-1 M g e)``, or None."""
    spec = system.output_spec
    if output not in spec.names:
        return None
    e = np.array([1.0 if u == "m" else 0.0 for u in system.dof_units])
    tol, mu = rigid_body_tolerance(system.stiffness)
    if np.any(mu <= tol):  # a rigid-body mode has no static equilibrium under gravity
        return None
    x_static = np.linalg.solve(system.stiffness, -system.mass @ (STANDARD_GRAVITY * e))
    return float(spec.displacement[spec.names.index(output)] @ x_static)


def static_loads(stack, output: str) -> np.ndarray:
    """Static value of *output* of every design (``system.static_outputs``, else from gravity).

    Parameters
    ----------
    stack : ModelStack
        The designs.
    output : str
        A force output, e.g. ``"tire_force"``.

    Returns
    -------
    numpy.ndarray, shape (n_designs,)

    Raises
    ------
    InvalidParameterError
        If a design has no static value for *output* and none follows from gravity (a singular stiffness).
    """
    values = []
    for i, model in enumerate(stack.batch.designs):
        system = model.system
        value = dict(getattr(system, "static_outputs", {}) or {}).get(output)
        if value is None:
            value = _gravity_static(system, output)
        if value is None or not np.isfinite(value) or value <= 0:
            raise InvalidParameterError(
                f"design {i} ({system.name}) has no positive static load for output {output!r} "
                f"(static_outputs has none and gravity gives {value}): build the system with "
                f"static_outputs={{{output!r}: load_in_N}}"
            )
        values.append(float(value))
    return np.array(values)


# ------------------------------------------------------------------ named metrics
def _comfort(response, cache):
    """The ISO 2631 values of the body acceleration (``Wk``), computed once per batch.

    The weighting runs on blocks of :data:`COMFORT_BLOCK` designs: each row is
    filtered independently, so the values are those of the whole stack, to the
    bit, but the blocks stay in cache (about 40 % faster for 20 000 samples).
    """
    if "comfort" not in cache:
        acc = np.atleast_2d(response.output("body_accel"))
        parts = [iso2631.evaluate((response.time, acc[i:i + COMFORT_BLOCK]), weighting="Wk")
                 for i in range(0, acc.shape[0], COMFORT_BLOCK)]
        cache["comfort"] = {f: np.concatenate([getattr(p, f) for p in parts])
                            for f in ("a_w", "vdv", "mtvv", "crest_factor")}
    return cache["comfort"]


def _holding(response, stack, cache):
    """The road holding of the tire force against the static loads, computed once per batch."""
    if "holding" not in cache:
        cache["holding"] = road_holding(response, "tire_force", static_load=static_loads(stack, "tire_force"))
    return cache["holding"]


def _space(response, cache):
    """The working space of the suspension travel, computed once per batch."""
    if "space" not in cache:
        cache["space"] = working_space(response, "suspension_travel")
    return cache["space"]


def _a_w(response, stack, cache):
    """``a_w`` of every design of the stack."""
    return _comfort(response, cache)["a_w"]


def _vdv(response, stack, cache):
    """``vdv`` of every design of the stack."""
    return _comfort(response, cache)["vdv"]


def _mtvv(response, stack, cache):
    """``mtvv`` of every design of the stack."""
    return _comfort(response, cache)["mtvv"]


def _crest_factor(response, stack, cache):
    """``crest_factor`` of every design of the stack."""
    return _comfort(response, cache)["crest_factor"]


def _tire_load_rms(response, stack, cache):
    """``tire_load_rms`` of every design of the stack."""
    return _holding(response, stack, cache).rms_ratio


def _tire_load_min(response, stack, cache):
    """``tire_load_min`` of every design of the stack."""
    return _holding(response, stack, cache).minimum_ratio


def _lift_off_time(response, stack, cache):
    """``lift_off_time`` of every design of the stack."""
    return _holding(response, stack, cache).lift_off_time


def _travel_peak(response, stack, cache):
    """``travel_peak`` of every design of the stack."""
    return np.abs(_space(response, cache).peak)


def _travel_rms(response, stack, cache):
    """``travel_rms`` of every design of the stack."""
    return _space(response, cache).rms


def _a_w_spectral(response, stack, cache):
    """``a_w`` of every design from the spectral response."""
    return response.weighted_rms("body_accel", "Wk")


def _tire_load_rms_spectral(response, stack, cache):
    """``tire_load_rms`` of every design from the spectral response."""
    return response.rms("tire_force") / static_loads(stack, "tire_force")


def _travel_rms_spectral(response, stack, cache):
    """``travel_rms`` of every design from the spectral response."""
    return response.rms("suspension_travel")


_ACC, _TIRE, _TRAVEL = ("body_accel",), ("tire_force",), ("suspension_travel",)

#: The named metrics.
METRICS: dict[str, Metric] = {
    m.name: m
    for m in (
        Metric("a_w", None, "m/s^2", _ACC, "ISO 2631-1 Wk-weighted r.m.s. body acceleration", _a_w, _a_w_spectral),
        Metric("vdv", None, "m/s^1.75", _ACC, "ISO 2631-1 vibration dose value (Wk)", _vdv),
        Metric("mtvv", None, "m/s^2", _ACC, "ISO 2631-1 maximum transient vibration value (Wk, 1 s)", _mtvv),
        Metric("crest_factor", None, "", _ACC, "crest factor of the Wk-weighted body acceleration",
               _crest_factor),
        Metric("tire_load_rms", None, "", _TIRE, "r.m.s. dynamic tire load / static load", _tire_load_rms,
               _tire_load_rms_spectral),
        Metric("tire_load_min", None, "", _TIRE, "minimum dynamic tire load / static load (< -1: lift-off)",
               _tire_load_min),
        Metric("lift_off_time", None, "s", _TIRE, "total time with the tire off the ground", _lift_off_time),
        Metric("travel_peak", None, "m", _TRAVEL, "largest |suspension travel|", _travel_peak),
        Metric("travel_rms", None, "m", _TRAVEL, "r.m.s. suspension travel", _travel_rms, _travel_rms_spectral),
    )
}


def _one(item, key=None) -> Metric:
    """One entry of ``metrics`` as a :class:`Metric` (renamed to *key* when given)."""
    if isinstance(item, Metric):
        return item if key is None or key == item.name else Metric(
            key, item.function, item.units, item.outputs, item.description, item._time, item._spectral)
    if isinstance(item, str):
        if item not in METRICS:
            raise InvalidParameterError(
                f"metrics names {item!r}, which is not a known metric; the named metrics are {list(METRICS)}, "
                "or pass a callable f(response) -> array over designs"
            )
        return _one(METRICS[item], key)
    if callable(item):
        name = key if key is not None else getattr(item, "__name__", None)
        if not name or not name.isidentifier():
            raise InvalidParameterError(
                f"metric {describe(item)} has no usable name ({name!r}): pass it in a mapping, "
                "metrics={'my_metric': f}, or as Metric('my_metric', f, units=...)"
            )
        return Metric(name, item)
    raise ParameterTypeError(
        f"metric {describe(item)}: expected a metric name (one of {list(METRICS)}), a callable "
        "f(response) -> array over designs, or a Metric"
    )


def resolve_metrics(metrics, method: str) -> tuple[Metric, ...]:
    """The metrics asked for, as :class:`Metric` objects.

    Parameters
    ----------
    metrics : str, callable, Metric, sequence of them, or mapping of name to them
        The metrics; a mapping renames (``{"comfort": "a_w"}``) or names callables.
    method : {"time", "spectral"}
        The response the metrics will see.

    Returns
    -------
    tuple of Metric

    Raises
    ------
    InvalidParameterError
        For an unknown or repeated name, no metric at all, or a named metric that
        has no spectral form with ``domain="spectral"``.
    ParameterTypeError
        For an entry that is neither a name, a callable nor a Metric.
    """
    if isinstance(metrics, Mapping):
        resolved = [_one(v, k) for k, v in metrics.items()]
    elif isinstance(metrics, (str, Metric)) or callable(metrics):
        resolved = [_one(metrics)]
    elif isinstance(metrics, Sequence) or isinstance(metrics, (set, frozenset, tuple)):
        resolved = [_one(m) for m in metrics]
    else:
        raise ParameterTypeError(
            f"metrics={describe(metrics)}: expected a list of metric names or callables, e.g. ['a_w', 'tire_load_rms']"
        )
    if not resolved:
        raise InvalidParameterError(f"metrics is empty: name at least one, e.g. ['a_w']; known: {list(METRICS)}")
    names = [m.name for m in resolved]
    for name in names:
        if names.count(name) > 1:
            raise InvalidParameterError(f"metrics names {name!r} twice: give each metric once")
    if method == "spectral":
        spectral = [n for n, m in METRICS.items() if m.spectral]
        for m in resolved:
            if not m.spectral:
                raise InvalidParameterError(
                    f"metric {m.name!r} needs a time history: use domain='time', or with domain='spectral' "
                    f"choose among {spectral} (or a callable of the SpectralResponse)"
                )
    return tuple(resolved)


def needed_outputs(metrics) -> list[str] | None:
    """The outputs the metrics read, or ``None`` if one may read any.

    Parameters
    ----------
    metrics : sequence of Metric

    Returns
    -------
    list of str or None
    """
    out: list[str] = []
    for m in metrics:
        if m.outputs is None:
            return None
        out.extend(o for o in m.outputs if o not in out)
    return out


def check_outputs(metrics, system) -> None:
    """Check that *system* has every output the metrics read.

    Parameters
    ----------
    metrics : sequence of Metric
    system : MechanicalSystem

    Raises
    ------
    InvalidParameterError
        Naming the metric, the missing output and the system's outputs.
    """
    names = list(system.output_names)
    for m in metrics:
        for o in m.outputs or ():
            if o not in names:
                raise InvalidParameterError(
                    f"metric {m.name!r} reads output {o!r}, which {system.name!r} does not have; its outputs "
                    f"are {names}: pass a callable metric (a Metric with outputs=) for this model"
                )
