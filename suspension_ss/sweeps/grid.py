"""Design grids: parameter axes, their outer product and the builder's parameter names.

A grid maps builder parameter names to the values to try::

    {"suspension_damping": np.linspace(200, 2000, 20) * ureg("N s/m"),   # a quantity axis
     "tire_damping": [0.0, 50.0, 110.0],                                  # plain numbers (SI)
     "zeta": [(0.3, 0.1), (0.5, 0.15)]}                                   # a tuple-valued axis

Separate axes combine as an outer product in C order (the last axis varies
fastest): design ``k`` is ``numpy.unravel_index(k, shape)``.  The builder
receives each value as it was given: a pint quantity for a quantity axis, a
float (or int) for a numeric axis, a tuple of floats for a tuple axis, the
object itself for a categorical axis (strings, booleans).

Values cross process boundaries encoded (:class:`EncodedQuantity`: magnitude and
unit text), and are decoded with the package's registry
(:func:`~suspension_ss.unit_registry`) where the builder runs, so a builder
never sees a quantity from a foreign registry.
"""

from __future__ import annotations

import dataclasses
import inspect
import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from .._quantity import is_quantity
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..units import unit_registry

__all__ = [
    "Axis",
    "EncodedQuantity",
    "parse_grid",
    "grid_designs",
    "decode_params",
    "encode_value",
    "accepted_names",
    "check_names",
    "builder_name",
    "object_array",
]

#: Axis kinds.
KINDS = ("number", "quantity", "tuple", "category")


@dataclass(frozen=True)
class EncodedQuantity:
    """A quantity as plain data: its magnitude and its unit (pint syntax).

    Attributes
    ----------
    magnitude : float
        The number.
    units : str
        The unit, e.g. ``"newton * second / meter"``.
    """

    magnitude: float
    units: str

    def decode(self):
        """The quantity in the package's registry.

        Returns
        -------
        pint.Quantity
        """
        return unit_registry().Quantity(self.magnitude, self.units)


def encode_value(value):
    """*value* with a pint quantity replaced by an :class:`EncodedQuantity`.

    Parameters
    ----------
    value : object
        A parameter value.

    Returns
    -------
    object
    """
    if is_quantity(value):
        return EncodedQuantity(float(np.asarray(value.magnitude)), str(value.units))
    return value


def decode_params(params: Mapping) -> dict:
    """The parameters as the builder receives them (encoded quantities decoded).

    Parameters
    ----------
    params : mapping
        Parameter name to encoded value.

    Returns
    -------
    dict
    """
    return {k: (v.decode() if isinstance(v, EncodedQuantity) else v) for k, v in params.items()}


def object_array(items) -> np.ndarray:
    """A 1-D object array holding *items* one per cell (tuples stay tuples).

    Parameters
    ----------
    items : sequence

    Returns
    -------
    numpy.ndarray
    """
    items = list(items)
    out = np.empty(len(items), dtype=object)
    for i, item in enumerate(items):
        out[i] = item
    return out


@dataclass(frozen=True, eq=False)
class Axis:
    """One swept parameter.

    Attributes
    ----------
    name : str
        The builder's parameter name; also the dataset dimension.
    kind : {"number", "quantity", "tuple", "category"}
        How the values were given.
    coord : numpy.ndarray
        The dimension coordinate: the numbers (magnitudes for a quantity axis),
        ``0..n-1`` for a tuple axis, the objects for a categorical axis.
    units : str or None
        Pint unit of a quantity axis.
    label : str
        Short unit label (``"N * s / m"``) for the ``units`` attribute; ``""`` if none.
    tuples : tuple or None
        The values of a tuple axis, one tuple per index.
    """

    name: str
    kind: str
    coord: np.ndarray
    units: str | None = None
    label: str = ""
    tuples: tuple | None = None

    def __len__(self) -> int:
        """Number of values of the axis."""
        return int(self.coord.shape[0])

    def value(self, i: int):
        """The encoded value at index *i*.

        Parameters
        ----------
        i : int

        Returns
        -------
        object
            A float or int, an :class:`EncodedQuantity`, a tuple or the category.
        """
        if self.kind == "tuple":
            return self.tuples[i]
        if self.kind == "quantity":
            return EncodedQuantity(float(self.coord[i]), self.units)
        item = self.coord[i]
        return item.item() if isinstance(item, np.generic) else item

    def coordinates(self) -> dict:
        """The xarray coordinates of this axis: ``{name: (dim, values, attrs)}``.

        Returns
        -------
        dict
            The dimension coordinate, plus ``<name>_value`` holding the tuples of a tuple axis.
        """
        attrs = {"units": self.label} if self.label else {}
        if self.kind == "tuple":
            attrs = {"long_name": f"index into {self.name}_value"}
            return {self.name: (self.name, self.coord, attrs),
                    f"{self.name}_value": (self.name, object_array(self.tuples))}
        return {self.name: (self.name, self.coord, attrs)}


def _is_number(v) -> bool:
    """True for a real number that is not a bool."""
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def _finite(label: str, values) -> None:
    """Refuse a NaN or infinite number among *values* (``label[i]`` in the message)."""
    for i, v in enumerate(values):
        if _is_number(v) and not math.isfinite(float(v)):
            raise InvalidParameterError(
                f"{label}[{i}]={v!r}: every value of an axis must be finite; remove it"
            )


def _unique(name: str, keys) -> None:
    """Refuse a value repeated along axis *name* (unhashable values are not checked)."""
    seen = {}
    for i, k in enumerate(keys):
        try:
            j = seen.setdefault(k, i)
        except TypeError:
            return  # unhashable categories: nothing to check
        if j != i:
            raise InvalidParameterError(
                f"grid[{name!r}] repeats the value {k!r} (at {j} and {i}): give each value of an axis once"
            )


def _as_tuple(name: str, i: int, item) -> tuple:
    """Item *i* of a tuple-valued axis as a tuple of floats (numbers) or objects."""
    arr = item.magnitude if is_quantity(item) else item
    if is_quantity(item):
        raise ParameterTypeError(
            f"grid[{name!r}][{i}]={describe(item)}: a tuple-valued axis takes plain numbers (SI), not quantities"
        )
    values = tuple(arr.tolist()) if isinstance(arr, np.ndarray) else tuple(arr)
    if not values:
        raise InvalidParameterError(f"grid[{name!r}][{i}] is an empty tuple: give the values, e.g. (0.3, 0.1)")
    return tuple(float(v) if _is_number(v) else v for v in values)


def _axis(name, values) -> Axis:
    """The :class:`Axis` of grid entry *name*."""
    if not isinstance(name, str) or not name.isidentifier():
        raise ParameterTypeError(
            f"grid key {describe(name)}: expected the name of a builder parameter (a str identifier)"
        )
    if is_quantity(values):
        mags = np.asarray(values.magnitude, dtype=float)
        if mags.ndim == 0:
            raise ParameterTypeError(
                f"grid[{name!r}]={describe(values)} is a single value: an axis needs a sequence, "
                f"e.g. [{values}] (or fix the parameter inside the builder)"
            )
        if mags.ndim != 1:
            raise InvalidParameterError(
                f"grid[{name!r}] is a quantity of shape {mags.shape}: expected a 1-D array of values"
            )
        if mags.size == 0:
            raise InvalidParameterError(f"grid[{name!r}] is empty: give at least one value")
        _finite(f"grid[{name!r}]", mags)
        _unique(name, mags.tolist())
        return Axis(name, "quantity", mags, str(values.units), f"{values.units:~}")
    if isinstance(values, (str, bytes, Mapping)) or not hasattr(values, "__iter__"):
        raise ParameterTypeError(
            f"grid[{name!r}]={describe(values)} is a single value: an axis needs a sequence of values, "
            f"e.g. [{values!r}] (or fix the parameter inside the builder)"
        )
    items = list(values)
    if not items:
        raise InvalidParameterError(f"grid[{name!r}] is empty: give at least one value")
    if all(is_quantity(v) for v in items):
        unit = items[0].units
        try:
            mags = np.array([float(np.asarray(v.m_as(unit))) for v in items])
        except Exception as err:  # pint's DimensionalityError, or an array quantity
            raise InvalidParameterError(
                f"grid[{name!r}] mixes quantities that do not convert to {unit} ({err}): use one dimension"
            ) from None
        return _axis(name, mags * unit_registry().Quantity(1.0, str(unit)))
    if any(isinstance(v, (tuple, list, np.ndarray)) for v in items):
        tuples = tuple(_as_tuple(name, i, v) for i, v in enumerate(items))
        for i, tup in enumerate(tuples):
            _finite(f"grid[{name!r}][{i}]", tup)
        _unique(name, tuples)
        return Axis(name, "tuple", np.arange(len(tuples)), tuples=tuples)
    if any(is_quantity(v) for v in items):
        raise ParameterTypeError(
            f"grid[{name!r}] mixes quantities and plain values: give every value with units or none"
        )
    if all(_is_number(v) for v in items):
        _finite(f"grid[{name!r}]", items)
        _unique(name, [float(v) for v in items])
        integral = all(isinstance(v, numbers.Integral) for v in items)
        return Axis(name, "number", np.asarray(items, dtype=np.int64 if integral else float))
    _unique(name, items)
    if all(isinstance(v, str) for v in items):
        return Axis(name, "category", np.asarray(items, dtype=str))
    return Axis(name, "category", object_array(items))


def parse_grid(grid) -> tuple[Axis, ...]:
    """The axes of a grid mapping.

    Parameters
    ----------
    grid : mapping
        Parameter name to the values to try (a sequence, an array, a pint array
        quantity, or a sequence of tuples).

    Returns
    -------
    tuple of Axis
        In the mapping's order.

    Raises
    ------
    ParameterTypeError
        For a grid that is not a mapping, a key that is not a name, or a single value instead of a sequence.
    InvalidParameterError
        For an empty grid or axis, a NaN or repeated value.
    """
    if not isinstance(grid, Mapping):
        raise ParameterTypeError(
            f"grid={describe(grid)}: expected a mapping {{parameter name: values}}, "
            "e.g. {'suspension_damping': numpy.linspace(200, 2000, 20)}"
        )
    if not grid:
        raise InvalidParameterError(
            "grid={} sweeps nothing: give at least one axis {parameter name: values}"
        )
    return tuple(_axis(name, values) for name, values in grid.items())


def grid_designs(axes) -> list[dict]:
    """The encoded parameters of every design of the outer product, in C order.

    Parameters
    ----------
    axes : sequence of Axis

    Returns
    -------
    list of dict
        ``designs[k]`` for the flat index ``k``.
    """
    shape = tuple(len(a) for a in axes)
    n = int(np.prod(shape))
    index = np.unravel_index(np.arange(n), shape)
    return [{a.name: a.value(int(index[j][k])) for j, a in enumerate(axes)} for k in range(n)]


def builder_name(builder) -> str:
    """A readable name of the builder for messages.

    Parameters
    ----------
    builder : callable

    Returns
    -------
    str
    """
    func = getattr(builder, "func", builder)  # functools.partial
    return getattr(func, "__qualname__", None) or type(func).__name__


def accepted_names(builder):
    """The keyword parameters *builder* accepts, or ``None`` when it takes any (``**kwargs``).

    A bound ``replace`` method of a dataclass instance (``car.replace``) accepts
    the dataclass's init fields.

    Parameters
    ----------
    builder : callable

    Returns
    -------
    (list of str, list of str) or None
        The accepted names and those without a default, or ``None`` if unknown.
    """
    owner = getattr(builder, "__self__", None)
    if (getattr(builder, "__name__", "") == "replace" and dataclasses.is_dataclass(owner)
            and not isinstance(owner, type)):
        return [f.name for f in dataclasses.fields(owner) if f.init], []
    try:
        sig = inspect.signature(builder)
    except (TypeError, ValueError):
        return None
    params = list(sig.parameters.values())
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params):
        return None
    usable = [p for p in params if p.kind in (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)]
    return [p.name for p in usable], [p.name for p in usable if p.default is inspect.Parameter.empty]


def check_names(builder, names, what: str = "grid") -> None:
    """Check that *builder* accepts every name in *names* and gets every parameter it requires.

    Parameters
    ----------
    builder : callable
        The design builder.
    names : sequence of str
        The parameters the sweep gives it.
    what : str
        The argument holding the names, for the messages (``"grid"``, ``"bounds"``, ``"nominal"``).

    Raises
    ------
    ParameterTypeError
        If *builder* is not callable.
    InvalidParameterError
        For a name the builder does not take, or a required parameter not given.
    """
    if not callable(builder):
        raise ParameterTypeError(
            f"builder={describe(builder)}: expected a callable builder(**params) returning a car, "
            "a MechanicalSystem or a ModalModel"
        )
    found = accepted_names(builder)
    if found is None:
        return
    accepted, required = found
    label = builder_name(builder)
    for name in names:
        if name not in accepted:
            raise InvalidParameterError(
                f"{what} names {name!r}, which is not a parameter of the builder {label}(); "
                f"its parameters are {accepted}: rename the {what} entry or add the parameter to the builder"
            )
    for name in required:
        if name not in names:
            raise InvalidParameterError(
                f"the builder {label}() needs the parameter {name!r}, which the {what} does not give: "
                f"add {what}[{name!r}] or give the parameter a default"
            )
