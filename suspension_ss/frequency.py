"""Frequency responses of the modal and full-state models.

Every physical output ``o`` of a model is ``o = O_z z + O_v z' + D_y y + D_yd y'
+ D_f f`` with ``z'' = -K_z z - C_z z' + G_k y + G_c y' + G_f f`` (see
:func:`suspension_ss._statespace.output_matrices`).  For harmonic motion at
``omega`` the road rate is exactly ``j omega`` times the road, so in the
frequency domain *every* output has a proper, finite response, including those
(such as a tire force with a tire damper) that the time-domain realisation can
only give with an extra ``<road>_rate`` input.  The functions here therefore
return all outputs:

* :func:`frequency_response` wraps :func:`control.frequency_response` on
  ``model.state_space(road_rate_inputs=True)`` and folds each rate input into
  its road input, ``H_road + j omega H_road_rate``;
* :func:`modal_frf` evaluates the modal sum
  ``H(j w) = sum_k (O_z[:,k] + j w O_v[:,k]) (G_k[k] + j w G_c[k]) / (w_k^2 - w^2 + j w c_k)
  + D_y + j w D_yd`` directly with numpy: an independent check of python-control;
* :func:`transmissibility` gives one complex output/input ratio against
  frequency in Hz.
"""

from __future__ import annotations

import numpy as np

from ._statespace import output_matrices, resolve_model
from .errors import InvalidParameterError, ParameterTypeError, UnitError, describe

__all__ = ["frequency_array", "frequency_response", "modal_frf", "transmissibility"]


def frequency_array(value, name: str, unit: str, *, positive: bool = False) -> np.ndarray:
    """Return frequencies as a finite, non-negative 1-D float array in *unit*.

    Parameters
    ----------
    value : array_like, pint.Quantity or str
        Frequencies; a bare number or array is taken to be in *unit* already, a
        string such as ``"2 Hz"`` or ``"600 rpm"`` is parsed with its unit.
    name : str
        Parameter name for error messages.
    unit : {"rad/s", "Hz"}
        The unit of the returned values.
    positive : bool
        Require every frequency to be strictly positive (log axes).

    Returns
    -------
    numpy.ndarray
        Shape ``(n,)`` for any input of ``n`` values (a scalar gives ``(1,)``).

    Raises
    ------
    UnitError
        If a quantity is not a frequency.
    InvalidParameterError
        If a frequency is negative (or zero with *positive*), not finite, or none is given.
    ParameterTypeError
        If the values are not numbers.
    """
    if isinstance(value, str):  # "2 Hz", "600 rpm": a quantity, as everywhere at the boundary
        value = _parse_frequency(value, name, unit)
    if hasattr(value, "m_as") and hasattr(value, "dimensionality"):
        value = _quantity_frequency(value, name, unit)
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterTypeError(f"{name}={describe(value)}: expected real frequencies in {unit}") from None
    arr = np.atleast_1d(arr)
    if arr.ndim != 1:
        raise InvalidParameterError(f"{name} has shape {arr.shape}: expected a 1-D array of frequencies")
    if arr.size == 0:
        raise InvalidParameterError(f"{name} is empty: give at least one frequency in {unit}")
    if not np.all(np.isfinite(arr)):
        raise InvalidParameterError(
            f"{name} contains {arr[~np.isfinite(arr)][0]}: every frequency must be finite"
        )
    low = float(arr.min())
    if low < 0 or (positive and low <= 0):
        need = "positive (a log axis cannot show 0 or below)" if positive else "non-negative"
        raise InvalidParameterError(
            f"{name} contains {low:g} {unit}: frequencies must be {need}; "
            "use numpy.logspace for a log-spaced range"
        )
    return arr


def _parse_frequency(text: str, name: str, unit: str):
    """A string with a unit as a pint quantity; anything else is not a frequency."""
    from .units import unit_registry

    try:
        quantity = unit_registry()(text)
    except Exception:  # noqa: BLE001 - pint's parser raises assorted errors on junk
        quantity = None
    if not (hasattr(quantity, "m_as") and hasattr(quantity, "dimensionality")):
        raise ParameterTypeError(
            f"{name}={text!r}: expected real frequencies in {unit}, or a string with a unit such as '2 Hz'"
        )
    return quantity


def _quantity_frequency(value, name: str, unit: str):
    """Magnitude of a pint frequency in *unit*, keeping cycles (Hz) and radians apart.

    pint takes the radian as 1, so it would convert 1 Hz to "1 rad/s"; a unit
    containing ``hertz`` is read as cycles per second, any other (rad/s, rpm,
    deg/s, 1/s) as an angular frequency.
    """
    import pint

    try:
        if "hertz" in str(value.units):
            hz = np.asarray(value.m_as("Hz"), dtype=float)
            return hz * 2 * np.pi if unit == "rad/s" else hz
        rad = np.asarray(value.m_as("rad/s"), dtype=float)
    except pint.errors.DimensionalityError:
        raise UnitError(
            f"{name}={value!s} has dimension {value.dimensionality}; expected a frequency in {unit}"
        ) from None
    return rad if unit == "rad/s" else rad / (2 * np.pi)


def _combine_rates(system, h_aug: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """Fold ``<road>_rate`` input columns into their road columns: ``H_y + j w H_yd``."""
    n_road = len(system.road_names)
    road = h_aug[:, :n_road, :]
    rate = h_aug[:, n_road:2 * n_road, :]
    force = h_aug[:, 2 * n_road:, :]
    return np.concatenate([road + 1j * omega * rate, force], axis=1)


def _check_finite(h: np.ndarray, omega: np.ndarray, model) -> None:
    bad = ~np.all(np.isfinite(h), axis=(0, 1))
    if np.any(bad):
        w = omega[bad][0]
        name = output_matrices(model)[2].name
        if w == 0:
            raise InvalidParameterError(
                f"omega=0 rad/s (the static or mean term) meets a rigid-body mode of {name!r}: a free "
                "mode has no static response, so there is no static gain and no unique periodic steady "
                "state; restrain the mode (a spring to ground) or use simulate() from initial conditions"
            )
        raise InvalidParameterError(
            f"omega={w:g} rad/s hits an undamped resonance or a rigid-body mode of {name!r}: "
            "the response is unbounded there; add damping or leave that frequency out"
        )


#: The dynamic stiffness ``K_z - w^2 I + j w C_z`` with a condition number above this is singular
#: to working precision: the frequency sits on an undamped resonance or a rigid-body mode.
SINGULAR_COND = 1e15


def _check_singular(model, omega: np.ndarray) -> None:
    """Raise before python-control meets a pole on the imaginary axis (it fails on non-square systems)."""
    form = output_matrices(model)[0]
    dyn = (form.stiffness[None] - (omega**2)[:, None, None] * np.eye(form.size)[None]
           + 1j * omega[:, None, None] * form.damping[None])
    with np.errstate(all="ignore"):
        cond = np.linalg.cond(dyn)
    bad = ~(cond < SINGULAR_COND)
    if np.any(bad):
        _check_finite(np.where(bad, np.inf, 0.0)[None, None, :], omega, model)


def _evaluate(model, omega: np.ndarray) -> np.ndarray:
    """All outputs x all inputs at *omega* (rad/s, any order) via python-control, shape (n_out, n_in, n_w)."""
    model = resolve_model(model)
    system = output_matrices(model)[2]
    _check_singular(model, omega)
    sys_aug = model.state_space(road_rate_inputs=True)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # poles on the axis: reported below
        h_aug = np.asarray(sys_aug(1j * omega, squeeze=False, warn_infinite=False)).reshape(
            sys_aug.noutputs, sys_aug.ninputs, omega.size)
    h = _combine_rates(system, h_aug, omega)
    _check_finite(h, omega, model)
    return h


def frequency_response(model, omega):
    """Frequency response of every output to every input of a model.

    Wraps :func:`control.frequency_response` on
    ``model.state_space(road_rate_inputs=True)`` and folds each ``<road>_rate``
    input into its road input (``H_road + j omega H_road_rate``, exact for
    harmonic motion), so outputs with a direct road-rate term, such as
    ``tire_force`` with a tire damper, are included.

    Parameters
    ----------
    model : ModalModel or MechanicalSystem
        The modal model (``car.modal()``) or the full-state model (``car.system()``).
    omega : array_like or pint.Quantity
        Angular frequencies (rad/s), non-negative.  Always treated as an array
        of points (python-control reads a 2-element *list* as limits; this
        function does not).

    Returns
    -------
    control.FrequencyResponseData
        Outputs named as ``model.output_names`` and inputs as the system's
        ``input_names``; frequencies sorted ascending (as python-control does).
        ``.frdata`` has shape (n_outputs, n_inputs, n_omega); index by name,
        e.g. ``resp["body", "road"]``, and plot with :func:`control.bode_plot`.

    Raises
    ------
    ParameterTypeError
        If *model* is not a ModalModel or MechanicalSystem (e.g. a QuarterCar).
    InvalidParameterError
        For negative or non-finite frequencies, or a frequency at which an
        undamped or rigid-body mode makes the response unbounded.

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_ss.quarter_car import QuarterCar
    >>> resp = frequency_response(QuarterCar.mini_baja().modal(), np.array([0.0, 1.0]))
    >>> round(float(abs(resp.frdata[resp.output_labels.index("body"), 0, 0])), 12)  # static gain
    1.0
    """
    import control as ct

    model = resolve_model(model)
    w = np.sort(frequency_array(omega, "omega", "rad/s"))
    system = output_matrices(model)[2]
    _check_singular(model, w)
    sys_aug = model.state_space(road_rate_inputs=True)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # poles on the axis: reported below
        resp = ct.frequency_response(sys_aug, w, squeeze=False)
    h_aug = np.asarray(resp.frdata).reshape(sys_aug.noutputs, sys_aug.ninputs, w.size)
    h = _combine_rates(system, h_aug, np.asarray(resp.omega))
    _check_finite(h, w, model)
    return ct.FrequencyResponseData(
        h, np.asarray(resp.omega), inputs=list(system.input_names), outputs=list(sys_aug.output_labels),
        name=sys_aug.name, plot_type="bode",
    )


def modal_frf(model, omega) -> np.ndarray:
    """The modal FRF sum, evaluated directly with numpy (independent of python-control).

    ``H(j w) = sum_k (O_z[:,k] + j w O_v[:,k]) (G[k] + j w G_c[k]) / (w_k^2 - w^2 + j w c_k)
    + D + j w D_c``, with ``c_k = 2 zeta_k w_k``, ``G``/``G_c`` the modal road
    gains (or force gains, with ``G_c = 0``) and ``D``/``D_c`` the direct terms.

    Parameters
    ----------
    model : ModalModel
        A modal model (``car.modal()``).
    omega : array_like
        Angular frequencies (rad/s), non-negative, in any order.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(model.output_names), len(model.system.input_names), len(omega))``,
        in the order given.

    Raises
    ------
    ParameterTypeError
        If *model* is not a ModalModel.
    InvalidParameterError
        For bad frequencies or a frequency on an undamped resonance.
    """
    from .modal import ModalModel

    model = resolve_model(model)
    if not isinstance(model, ModalModel):
        raise ParameterTypeError(
            f"model={type(model).__name__}: modal_frf needs a ModalModel; call model.modal(zeta) first"
        )
    w = frequency_array(omega, "omega", "rad/s")
    form, out, _ = output_matrices(model)
    jw = 1j * w  # (n_w,)
    wk2 = np.diag(form.stiffness)  # w_k^2
    ck = np.diag(form.damping)  # 2 zeta_k w_k
    _check_singular(model, w)
    den = wk2[:, None] - w[None, :] ** 2 + jw[None, :] * ck[:, None]  # (n_modes, n_w)
    obs = out.position[:, :, None] + jw * out.velocity[:, :, None]  # (n_out, n_modes, n_w)
    road_in = (form.road_gain[:, :, None] + jw * form.road_rate_gain[:, :, None]) / den[:, None, :]
    force_in = form.force_gain[:, :, None] / den[:, None, :]
    h_road = np.einsum("okw,kiw->oiw", obs, road_in) + out.road[:, :, None] + jw * out.road_rate[:, :, None]
    h_force = np.einsum("okw,kiw->oiw", obs, force_in) + out.force[:, :, None]
    return np.concatenate([h_road, h_force], axis=1)


def transmissibility(model, f, output: str = "body", input: str = "road"):
    """Complex ratio of one output to one input against frequency in Hz.

    Parameters
    ----------
    model : ModalModel or MechanicalSystem
        The model.
    f : float, array_like or pint.Quantity
        Frequencies (Hz), non-negative.
    output : str
        One of ``model.output_names``: e.g. ``"body"``, ``"wheel"``, ``"stroke"``,
        ``"tire_deflection"``, ``"body_accel"``, ``"tire_force"``.
    input : str
        A road or force input name (default ``"road"``).

    Returns
    -------
    numpy.ndarray or complex
        ``H(j 2 pi f)`` in the order and shape of *f* (a complex scalar for a
        scalar *f*).  Its unit is the output's unit per the input's (m/m for
        ``body``/``road``, (m/s^2)/m for ``body_accel``, N/m for ``tire_force``).

    Raises
    ------
    InvalidParameterError
        For an unknown output or input name or bad frequencies.

    Examples
    --------
    Displacement transmissibility of the paper's car well above the body mode:

    >>> from suspension_ss.quarter_car import QuarterCar
    >>> abs(transmissibility(QuarterCar.mini_baja().modal(), 5.0)) < 0.3
    True
    """
    model = resolve_model(model)
    system = output_matrices(model)[2]
    names = list(model.output_names)
    if output not in names:
        raise InvalidParameterError(
            f"output={output!r} is not an output of {system.name}; choose one of {names}"
        )
    inputs = list(system.input_names)
    if input not in inputs:
        raise InvalidParameterError(
            f"input={input!r} is not an input of {system.name}; choose one of {inputs}"
        )
    scalar = np.ndim(getattr(f, "magnitude", f)) == 0
    hz = frequency_array(f, "f", "Hz")
    h = _evaluate(model, 2 * np.pi * hz)[names.index(output), inputs.index(input)]
    return complex(h[0]) if scalar else h


def ratio_unit(system, output: str, input: str) -> str:
    """Unit of ``output / input`` for axis labels (``"m/m"`` is written ``"-"``)."""
    out_unit = system.output_unit(output)
    in_unit = "m" if input in system.road_names else "N"
    if out_unit == in_unit:
        return "-"
    return f"({out_unit})/{in_unit}" if "/" in out_unit else f"{out_unit}/{in_unit}"
