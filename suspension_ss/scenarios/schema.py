"""A small schema layer for scenario files: tables, keys, types and unit strings.

A scenario file is TOML read with :mod:`tomllib`; nothing in it is ever
evaluated.  Each table of the file is checked against a :class:`Table` of
:class:`Key` specifications: unknown keys, missing keys, wrong types, unit
strings of the wrong dimension (checked by :func:`suspension_ss.units.to_si`)
and values out of range all raise a :class:`ScenarioError` subclass whose
one-line message names the file, the line and the key::

    study.toml:7: [vehicle] sprung_mass = '5.4 N/m': has dimension ...

Unit strings are screened by a strict pattern (a number, then unit names joined
by ``*``, ``/``, spaces and small integer powers) before pint sees them, so
that no expression (``9**9**9``, ``__import__``, attribute access) reaches a
parser.
"""

from __future__ import annotations

import math
import numbers
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ..errors import SuspensionError, UnitError
from ..units import DIMENSIONS, to_si

__all__ = [
    "ScenarioError",
    "ScenarioSyntaxError",
    "ScenarioKeyError",
    "ScenarioTypeError",
    "ScenarioUnitError",
    "ScenarioValueError",
    "Key",
    "Table",
    "Location",
    "check_table",
    "check_unique",
]

#: The longest unit string accepted (characters).
MAX_QUANTITY_CHARS = 64

_NUMBER = r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d{1,3})?"
_NAME = r"[A-Za-z\u00b5\u00b0][A-Za-z0-9\u00b5\u00b0]*"
_POWER = r"(?:(?:\*\*|\^)-?[1-4])?"
_FACTOR = _NAME + _POWER
_UNIT = rf"(?:1\s*/\s*)?{_FACTOR}(?:\s*[*/]\s*{_FACTOR}|\s+{_FACTOR})*"
_QUANTITY = re.compile(rf"\s*(?P<number>{_NUMBER})\s*(?P<unit>{_UNIT})?\s*")


class ScenarioError(SuspensionError, ValueError):
    """A scenario file cannot be used; the message names the file, the line and the key.

    Attributes
    ----------
    path : str
        The file (or ``"<dict>"`` for a scenario given as a mapping).
    line : int or None
        The line of the key in the file, when found.
    key : str or None
        The dotted key, e.g. ``"vehicle.sprung_mass"``.
    """

    def __init__(self, message: str, path: str = "<dict>", line: int | None = None, key: str | None = None):
        self.path, self.line, self.key, self.problem = path, line, key, message
        where = f"{path}:{line}" if line else f"{path}"
        what = f" {key}:" if key else ""
        super().__init__(" ".join(f"{where}:{what} {message}".split()))


class ScenarioSyntaxError(ScenarioError):
    """The file is not valid TOML, or cannot be read."""


class ScenarioKeyError(ScenarioError):
    """An unknown key, a missing required key, or a table where a value belongs."""


class ScenarioTypeError(ScenarioError, TypeError):
    """A value of the wrong type (a string where a number belongs, ...)."""


class ScenarioUnitError(ScenarioError, UnitError):
    """A quantity with an unknown unit, the wrong dimension or a malformed unit string."""


class ScenarioValueError(ScenarioError):
    """A value of the right type that cannot be used (out of range, not a choice, ...)."""


@dataclass(frozen=True)
class Location:
    """Where keys sit in a scenario file: the path and its raw text, to find lines.

    Parameters
    ----------
    path : str
        The file's name as shown in messages.
    text : str
        The file's text (empty for a scenario given as a mapping).
    """

    path: str = "<dict>"
    text: str = ""

    def line(self, table: str, key: str | None = None) -> int | None:
        """The line of ``key =`` under the header ``[table]`` (or of the header), 1-based.

        Parameters
        ----------
        table : str
            The dotted table name, e.g. ``"vehicle"``.
        key : str, optional
            The key; ``None`` for the header's own line.

        Returns
        -------
        int or None
            ``None`` when not found (e.g. for a mapping).
        """
        current = ""
        header = None
        for number, raw in enumerate(self.text.splitlines(), 1):
            stripped = raw.strip()
            match = re.match(r"^\[\s*([^\[\]]+?)\s*\]", stripped)
            if match:
                current = match.group(1).replace('"', "").replace(" ", "")
                if current == table and header is None:
                    header = number
                continue
            if key is not None and current == table and re.match(rf'^"?{re.escape(key)}"?\s*=', stripped):
                return number
            if key is not None and current == "" and re.match(rf'^{re.escape(table)}\.{re.escape(key)}\s*=',
                                                              stripped):
                return number
        return header

    def error(self, cls: type, message: str, table: str, key: str | None = None) -> ScenarioError:
        """An error of class *cls* located at ``[table] key``.

        Parameters
        ----------
        cls : type
            A :class:`ScenarioError` subclass.
        message : str
            What is wrong and what to do.
        table : str
            The table.
        key : str, optional
            The key in it.

        Returns
        -------
        ScenarioError
        """
        name = f"[{table}]" + (f" {key}" if key is not None else "")
        return cls(message, self.path, self.line(table, key), name)


@dataclass(frozen=True)
class Key:
    """The specification of one key of a table.

    Parameters
    ----------
    kind : str
        ``"quantity"`` (number or unit string, converted to SI by ``dimension``),
        ``"number"``, ``"int"``, ``"bool"``, ``"str"``, ``"numbers"`` (an array of
        numbers, or one number), ``"strs"`` (an array of strings), ``"quantities"`` (an array of
        quantities), ``"any_list"`` (an array of numbers or strings) or ``"any"`` (a number or string passed on after checks of its own).
    dimension : str, optional
        For quantities: a key of :data:`suspension_ss.units.DIMENSIONS`.
    required : bool
        Whether the key must be given.
    choices : tuple, optional
        The values allowed (for ``"str"`` and ``"strs"``).
    minimum, maximum : float, optional
        Bounds on the SI value (inclusive).
    max_items : int
        Longest array accepted.
    unique : bool
        For arrays: refuse an item given twice (``analyses = ["modes", "modes"]``).
    help : str
        One line on what the key means (for messages and documentation).
    default : object, optional
        The value used when the key is left out, written as in a file (``"10 mph"``,
        ``500``, ``"recursive"``); ``None`` when there is none, or when it is
        derived from other keys (the *help* then says from what).  A run records
        every default it used in ``summary.json`` under ``"defaults"``.
    """

    kind: str
    dimension: str | None = None
    required: bool = False
    choices: tuple | None = None
    minimum: float | None = None
    maximum: float | None = None
    max_items: int = 10_000
    unique: bool = False
    help: str = ""
    default: Any = None


@dataclass(frozen=True)
class Table:
    """The specification of a table: its keys.

    Parameters
    ----------
    name : str
        The table's dotted name, e.g. ``"vehicle"``.
    keys : Mapping of str to Key
        The keys allowed.
    help : str
        One line on what the table holds.
    """

    name: str
    keys: Mapping = field(default_factory=dict)
    help: str = ""


def _number(value, where: Location, table: str, key: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise where.error(ScenarioTypeError, f"{_show(value)} ({_type(value)}): expected a number", table, key)
    try:
        out = float(value)
    except OverflowError:
        raise where.error(ScenarioValueError, f"{_show(value)} is too large for a float", table, key) from None
    if not math.isfinite(out):
        raise where.error(ScenarioValueError, f"{out}: expected a finite number", table, key)
    return out


def _show(value) -> str:
    text = repr(value)
    text = " ".join(text.split())
    return text if len(text) <= 40 else text[:37] + "..."


def _type(value) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string", list: "an array",
            dict: "a table"}.get(type(value), type(value).__name__)


def quantity(value, dimension: str, where: Location, table: str, key: str) -> float:
    """A number (SI) or a unit string converted to SI, screened before pint sees it.

    Parameters
    ----------
    value : float, int or str
        The value from the file.
    dimension : str
        A key of :data:`suspension_ss.units.DIMENSIONS`.
    where : Location
        For messages.
    table, key : str
        For messages.

    Returns
    -------
    float
        The value in SI units.
    """
    if isinstance(value, str):
        if len(value) > MAX_QUANTITY_CHARS or not _QUANTITY.fullmatch(value):
            raise where.error(
                ScenarioUnitError,
                f"{_show(value)} is not a quantity: write a number and a unit, e.g. '5.4 slug' or '200 lbf/in' "
                f"(a {dimension} in {DIMENSIONS[dimension] or 'pure numbers'}); no expressions",
                table, key)
        try:
            return to_si(value, dimension, key)
        except SuspensionError as err:
            raise where.error(ScenarioUnitError, _strip(str(err), key), table, key) from None
    number = _number(value, where, table, key)
    return number


def _strip(message: str, key: str) -> str:
    message = message.split("; write a number")[0]
    return message[len(key) + 1:] if message.startswith(key + "=") else message


def check_value(spec: Key, value, where: Location, table: str, key: str):
    """Check one value against its :class:`Key`; return it converted (quantities to SI floats).

    Parameters
    ----------
    spec : Key
        The key's specification.
    value : object
        The value read from the file.
    where : Location
        For messages.
    table, key : str
        For messages.

    Returns
    -------
    object
        ``float`` for quantities and numbers, ``list`` for arrays, else the value.
    """
    if isinstance(value, dict):
        raise where.error(ScenarioKeyError, "is a table: expected a value", table, key)
    kind = spec.kind
    if kind == "numbers" and not isinstance(value, (list, bool)) and isinstance(value, numbers.Real):
        return check_value(Key("number", minimum=spec.minimum, maximum=spec.maximum), value, where, table, key)
    if kind in ("numbers", "strs", "quantities", "any_list"):
        if not isinstance(value, list):
            raise where.error(ScenarioTypeError, f"{_show(value)} ({_type(value)}): expected an array", table, key)
        if not value or len(value) > spec.max_items:
            raise where.error(ScenarioValueError,
                              f"has {len(value)} items: expected 1 to {spec.max_items}", table, key)
        item = Key({"numbers": "number", "strs": "str", "quantities": "quantity", "any_list": "any"}[kind],
                   spec.dimension,
                   choices=spec.choices, minimum=spec.minimum, maximum=spec.maximum)
        out = [check_value(item, v, where, table, key) for v in value]
        if spec.unique:
            check_unique(out, where, table, key)
        return out
    if kind == "quantity":
        out = quantity(value, spec.dimension, where, table, key)
    elif kind == "number":
        out = _number(value, where, table, key)
    elif kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            raise where.error(ScenarioTypeError, f"{_show(value)} ({_type(value)}): expected an integer", table, key)
        out = value
    elif kind == "bool":
        if not isinstance(value, bool):
            raise where.error(ScenarioTypeError, f"{_show(value)} ({_type(value)}): expected true or false",
                              table, key)
        return value
    elif kind == "str":
        if not isinstance(value, str):
            raise where.error(ScenarioTypeError, f"{_show(value)} ({_type(value)}): expected a string", table, key)
        if spec.choices is not None and value not in spec.choices:
            raise where.error(ScenarioValueError, f"{_show(value)}: expected one of {list(spec.choices)}",
                              table, key)
        return value
    elif kind == "any":
        if isinstance(value, bool) or not isinstance(value, (str, int, float)):
            raise where.error(ScenarioTypeError, f"{_show(value)} ({_type(value)}): expected a number or a string",
                              table, key)
        if isinstance(value, str):
            if len(value) > MAX_QUANTITY_CHARS:
                raise where.error(ScenarioValueError, f"{_show(value)}: too long", table, key)
            return value
        out = _number(value, where, table, key) if not isinstance(value, int) else value
    else:  # pragma: no cover - a schema bug
        raise AssertionError(kind)
    if spec.minimum is not None and out < spec.minimum:
        raise where.error(ScenarioValueError, f"{out:g}: expected at least {spec.minimum:g}", table, key)
    if spec.maximum is not None and out > spec.maximum:
        raise where.error(ScenarioValueError, f"{out:g}: expected at most {spec.maximum:g}", table, key)
    return out


def check_unique(values, where: Location, table: str, key: str) -> None:
    """Refuse an item repeated in the array *values* of ``[table] key`` (as sweep grids refuse a repeated value).

    Parameters
    ----------
    values : list
        The converted items.
    where : Location
        For messages.
    table, key : str
        For messages.

    Raises
    ------
    ScenarioValueError
        Naming the repeated item and its two positions.
    """
    seen = {}
    for i, v in enumerate(values):
        j = seen.setdefault(v, i)
        if j != i:
            raise where.error(ScenarioValueError, f"repeats {_show(v)} (items {j} and {i}): give each once",
                              table, key)


def check_table(spec: Table, data, where: Location) -> dict:
    """Check a table against its specification and return its values converted.

    Parameters
    ----------
    spec : Table
        The table's specification.
    data : Mapping or None
        The table read from the file (``None`` when absent: an empty table).
    where : Location
        For messages.

    Returns
    -------
    dict
        Key to converted value, for the keys given.
    """
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise where.error(ScenarioKeyError, f"{_show(data)}: [{spec.name}] must be a table", spec.name)
    out = {}
    for key, value in data.items():
        if key not in spec.keys:
            raise where.error(ScenarioKeyError,
                              f"unknown key {_show(key)}; [{spec.name}] takes {sorted(spec.keys)}",
                              spec.name, key)
        out[key] = check_value(spec.keys[key], value, where, spec.name, key)
    for key, item in spec.keys.items():
        if item.required and key not in data:
            raise where.error(ScenarioKeyError, f"missing required key {key!r} ({item.help})", spec.name)
    return out
