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
import re
from typing import Any

import numpy as np
import pint

from .errors import InvalidParameterError, ParameterTypeError, UnitError, describe

__all__ = ["unit_registry", "to_si", "unit_factor", "DIMENSIONS"]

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


#: A quantity string starts with its magnitude: a number (``nan``/``inf`` are refused later as non-finite).
_STARTS_WITH_NUMBER = re.compile(r"^\s*[+-]?(\d|\.\d|nan\b|inf)", re.IGNORECASE)

#: Two numbers in a row ("1 2 m"): pint multiplies them, a person meant one of them.
#: (A number followed by a unit written ``1/m`` ("0.1 1/m") is not two numbers.)
_TWO_NUMBERS = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?\s+[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?"
                          r"(?![\d.e])(?!\s*/)", re.IGNORECASE)


def _parse(text: str, name: str):
    if not _STARTS_WITH_NUMBER.match(text):
        # pint reads a bare unit as 1 of it ("a" is a year, "" is 1): never what a parameter meant
        raise UnitError(
            f"{name}={text!r}: expected a number followed by a unit, e.g. '200 lbf/in' or '0.3 m'"
            + ("" if text.strip() else " (the string is empty)")
        )
    if _TWO_NUMBERS.match(text):
        raise UnitError(f"{name}={text!r}: two numbers in a row; write one number and a unit, e.g. '0.3 m'")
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
        ``"0.1 cycle/m"`` give 0.1, an angular ``"1 rad/m"`` gives ``1/(2 pi)``;
        likewise a ``"frequency"`` is in Hz (``"1 rad/s"`` gives ``1/(2 pi)``,
        ``"60 rpm"`` gives 1), and an angle is not ``"dimensionless"``.
    name : str
        The parameter's name, used in error messages.

    Returns
    -------
    float
        The value in the SI unit of *dimension*.

    Raises
    ------
    UnitError
        If the unit is unknown or of the wrong dimension (an angle for a
        ``"dimensionless"`` value included), or a string does not
        start with a number (pint would read a bare ``"a"`` as one year and
        ``""`` as 1).
    ParameterTypeError
        If *value* is neither a real number, a quantity nor a string (a complex
        number or a quantity with a complex magnitude included).
    InvalidParameterError
        If the value is NaN, infinite or too large for a float, or *dimension*
        is not a key of :data:`DIMENSIONS` (a programming error of the caller).

    Examples
    --------
    >>> to_si("200 lbf/in", "stiffness", "k")
    35025.36704929...
    >>> to_si(3.0, "mass", "m")
    3.0
    """
    si_unit = _si_unit(dimension)
    if isinstance(value, str):
        value = _parse(value, name)
    if isinstance(value, (bool, np.bool_)):
        raise ParameterTypeError(f"{name}={value!r}: expected a number or a quantity, not a bool")
    if hasattr(value, "magnitude") and hasattr(value, "dimensionality"):
        try:
            angular = any(a in str(value.units) for a in _ANGLES)
            if dimension == "spatial frequency" and angular:
                # pint takes the radian as 1: read an angle per metre as cycles per metre (ISO 8608's n)
                si_unit = "turn/m"
            elif dimension == "frequency" and angular:
                # likewise rad/s and rpm as cycles per second: 1 rad/s is 1/(2 pi) Hz, 60 rpm is 1 Hz
                si_unit = "turn/s"
            elif dimension == "dimensionless" and angular:
                raise UnitError(
                    f"{name}={value!s} is an angle: expected a pure number (pint takes 1 rad as 1, 1 deg as 0.017)"
                )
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
    try:
        value = float(value)
    except OverflowError:  # an int beyond the float range
        raise InvalidParameterError(f"{name}={describe(value)}: too large; expected a finite {dimension}") from None
    if not math.isfinite(value):
        raise InvalidParameterError(f"{name}={value}: expected a finite {dimension}")
    return value


def _si_unit(dimension: str) -> str:
    if not isinstance(dimension, str) or dimension not in DIMENSIONS:
        raise InvalidParameterError(
            f"dimension={describe(dimension)}: not a dimension suspension_ss knows; expected one of "
            f"{list(DIMENSIONS)}"
        )
    return DIMENSIONS[dimension]


def unit_factor(unit: Any, dimension: str, name: str) -> float:
    """The SI value of one *unit*: ``unit_factor("ft", "length", "u")`` is 0.3048.

    Parameters
    ----------
    unit : str
        A unit alone, e.g. ``"ft"`` or ``"mm"``: no number (``"2 m"`` is refused,
        not read as a factor of 2).
    dimension : str
        A key of :data:`DIMENSIONS`.
    name : str
        The parameter's name, used in error messages.

    Returns
    -------
    float
        The factor from *unit* to the SI unit of *dimension*.

    Raises
    ------
    ParameterTypeError
        If *unit* is not a string.
    UnitError
        If *unit* is empty, has a number, is unknown or is not a *dimension*.
    """
    if not isinstance(unit, str):
        raise ParameterTypeError(f"{name}={describe(unit)}: expected a unit name such as 'm' or 'ft'")
    if not unit.strip() or _STARTS_WITH_NUMBER.match(unit) or any(c.isdigit() for c in unit.split("**")[0]):
        raise UnitError(f"{name}={unit!r}: expected a unit alone, such as 'm', 'mm' or 'ft' (no number)")
    return to_si(f"1 {unit}", dimension, name)
