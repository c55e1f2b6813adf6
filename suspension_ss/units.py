"""Units at the boundary: one pint registry, conversion to SI floats.

The numerical core of suspension_ss works on SI floats only.  Public
constructors accept, for every physical parameter,

* a plain number, taken to be in SI units already (kg, N/m, N s/m, m, rad, m/s, s);
* a :class:`pint.Quantity` from any registry, converted to SI;
* a string such as ``"200 lbf/in"`` or ``"56 deg"``, parsed by the package's
  registry (:func:`unit_registry`).

A quantity of the wrong dimension, such as a stiffness given in kg, raises
:class:`~suspension_ss.errors.UnitError` naming the parameter.
"""

from __future__ import annotations

import functools
import math
import numbers
from typing import Any

import numpy as np
import pint

from .errors import InvalidParameterError, ParameterTypeError, UnitError, describe

__all__ = ["unit_registry", "to_si", "DIMENSIONS"]

#: The SI unit of each physical dimension the package understands.
DIMENSIONS: dict[str, str] = {
    "mass": "kg",
    "stiffness": "N/m",
    "damping": "N*s/m",
    "length": "m",
    "angle": "rad",
    "speed": "m/s",
    "time": "s",
    "frequency": "Hz",
    "inertia": "kg*m**2",
    "spatial frequency": "1/m",
    "dimensionless": "",
}

_ANGLES = ("radian", "turn", "cycle", "degree", "revolution")


@functools.cache
def unit_registry():
    """Return the package's single :class:`pint.UnitRegistry`, created on first use.

    Returns
    -------
    pint.UnitRegistry
        The shared registry; quantities made from it interoperate with the package.
    """
    return pint.UnitRegistry()


def _parse(text: str, name: str):
    try:
        return unit_registry()(text)
    except (pint.errors.UndefinedUnitError, pint.errors.DefinitionSyntaxError) as err:
        raise UnitError(
            f"{name}={text!r}: unknown unit or malformed quantity ({err}); "
            "write a number and a unit pint knows, e.g. '200 lbf/in'"
        ) from None
    except Exception as err:  # pint's tokenizer raises assorted errors on junk
        raise UnitError(
            f"{name}={text!r} could not be parsed as a quantity ({err}); "
            "write a number and a unit pint knows, e.g. '200 lbf/in'"
        ) from None


def to_si(value: Any, dimension: str, name: str) -> float:
    """Convert a scalar parameter to a float in SI units.

    Parameters
    ----------
    value : float, int, pint.Quantity or str
        The value.  A bare number is taken to be SI already.
    dimension : str
        One of the keys of :data:`DIMENSIONS`, e.g. ``"stiffness"``.  A
        ``"spatial frequency"`` is returned in cycles per metre: ``"0.1 1/m"`` and
        ``"0.1 cycle/m"`` give 0.1, an angular ``"1 rad/m"`` gives ``1/(2 pi)``.
    name : str
        The parameter's name, used in error messages.

    Returns
    -------
    float
        The value in the SI unit of *dimension*.

    Raises
    ------
    UnitError
        If the unit is unknown or of the wrong dimension.
    ParameterTypeError
        If *value* is neither a number, a quantity nor a string.
    InvalidParameterError
        If the value is NaN or infinite.

    Examples
    --------
    >>> to_si("200 lbf/in", "stiffness", "k")
    35025.36704929...
    >>> to_si(3.0, "mass", "m")
    3.0
    """
    si_unit = DIMENSIONS[dimension]
    if isinstance(value, str):
        value = _parse(value, name)
    if isinstance(value, (bool, np.bool_)):
        raise ParameterTypeError(f"{name}={value!r}: expected a number or a quantity, not a bool")
    if hasattr(value, "magnitude") and hasattr(value, "dimensionality"):
        try:
            if dimension == "spatial frequency" and any(a in str(value.units) for a in _ANGLES):
                # pint takes the radian as 1: read an angle per metre as cycles per metre (ISO 8608's n)
                si_unit = "turn/m"
            magnitude = value.m_as(si_unit) if si_unit else value.m_as("")
        except pint.errors.DimensionalityError:
            raise UnitError(
                f"{name}={value!s} has dimension {value.dimensionality}; "
                f"expected a {dimension} (convertible to {si_unit or 'a pure number'})"
            ) from None
        value = magnitude
    if isinstance(value, np.ndarray) and value.shape == ():
        value = value.item()
    if not isinstance(value, numbers.Real):
        raise ParameterTypeError(
            f"{name}={describe(value)} ({type(value).__name__}): expected a number, "
            f"a pint quantity or a string with units for a {dimension}"
        )
    value = float(value)
    if not math.isfinite(value):
        raise InvalidParameterError(f"{name}={value}: expected a finite {dimension}")
    return value
