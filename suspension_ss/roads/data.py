"""Road profiles from data and code: measured samples and Python callables.

* :class:`SampledProfile`: elevations at distances (arrays, or a CSV file with
  :meth:`SampledProfile.from_csv`), interpolated linearly or by cubic splines;
* :class:`CallableProfile`: any vectorised Python function of distance, with
  its exact slope, or the function's derivative by complex step or by
  Richardson-extrapolated central differences of an absolute step
  (:func:`numerical_slope`, accurate at any distance from the origin).
"""

from __future__ import annotations

import csv
import math
import numbers
import os
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.interpolate import CubicSpline, PchipInterpolator

from .._checks import call_user, positive, real_array
from .._quantity import magnitude
from ..errors import InvalidParameterError, MissingFileError, ParameterTypeError, describe
from ..units import column_unit, header_unit, unit_factor
from .base import RoadProfile, _checked, _distance_array

__all__ = ["CallableProfile", "SampledProfile", "SLOPE_STEP", "as_profile", "numerical_slope"]

#: The default difference step (m) of a callable road's slope: 2^-8 m = 3.9 mm, absolute
#: (the error does not grow with the distance; see :func:`numerical_slope`).
SLOPE_STEP = 2.0**-8

#: The complex step (m): tiny, since nothing cancels (the imaginary part is computed on its own).
_COMPLEX_STEP = 1e-20

_EPS = float(np.finfo(float).eps)

_KINDS = ("linear", "cubic", "pchip")
_OUTSIDE = ("error", "hold", "zero")


@dataclass(frozen=True, eq=False)
class SampledProfile(RoadProfile):
    """A measured road: elevations at distances, interpolated.

    Parameters
    ----------
    distance, elevation_data : array_like or pint.Quantity
        Strictly increasing distances (m) and elevations (m), at least 2 points
        (``elevation_data``, because :meth:`elevation` is the interpolant).
    kind : {"linear", "cubic", "pchip"}
        ``"linear"`` (default): piecewise linear, slope piecewise constant with the
        mean of the two neighbouring slopes at a data point (the derivative of the
        interpolant is undefined there; the mean is its Fourier-series value and a
        second-order estimate where the road is smooth).  ``"cubic"``: a
        not-a-knot cubic spline (:class:`scipy.interpolate.CubicSpline`);
        ``"pchip"``: monotone cubic (:class:`scipy.interpolate.PchipInterpolator`).
        Both have a continuous exact derivative.
    outside : {"error", "hold", "zero"}
        Beyond the data: raise (default), hold the end values, or use 0.

    Raises
    ------
    InvalidParameterError
        For mismatched, non-finite, too short or non-increasing data.
    UnitError
        For quantities that are not lengths.
    """

    distance: Any
    elevation_data: Any
    kind: str = "linear"
    outside: str = "error"
    _interp: Any = field(init=False, repr=False, default=None)

    def __post_init__(self):
        x = _distance_array(self.distance)
        y = np.asarray(real_array(magnitude(self.elevation_data, "m", "elevation", "length"), "elevation"), float)
        if x.ndim != 1 or x.shape != y.shape or x.size < 2:
            raise InvalidParameterError(
                f"distance has shape {x.shape} and elevation {y.shape}: expected two 1-D arrays "
                "of the same length, at least 2 points"
            )
        if np.any(np.diff(x) <= 0):
            i = int(np.flatnonzero(np.diff(x) <= 0)[0])
            raise InvalidParameterError(
                f"distance must be strictly increasing: distance[{i}]={x[i]:g} m, distance[{i + 1}]={x[i + 1]:g} m; "
                "sort the data and remove duplicates"
            )
        if not isinstance(self.kind, str) or self.kind not in _KINDS:
            raise InvalidParameterError(f"kind={describe(self.kind)}: expected one of {list(_KINDS)}")
        if not isinstance(self.outside, str) or self.outside not in _OUTSIDE:
            raise InvalidParameterError(f"outside={describe(self.outside)}: expected one of {list(_OUTSIDE)}")
        x.setflags(write=False)
        y.setflags(write=False)
        object.__setattr__(self, "distance", x)
        object.__setattr__(self, "elevation_data", y)
        if self.kind != "linear":
            cls = CubicSpline if self.kind == "cubic" else PchipInterpolator
            object.__setattr__(self, "_interp", cls(x, y))

    @classmethod
    def from_csv(cls, path, *, distance_column=0, elevation_column=1, distance_unit=None,
                 elevation_unit=None, delimiter=",", skip_header=None, **kwargs) -> SampledProfile:
        """Read distance and elevation columns from a CSV file.

        A header may state each column's unit, ``elevation (mm)``, ``elevation [in]``,
        ``elevation / m`` or ``distance {ft}`` (:func:`~suspension_ss.units.header_unit`):
        the column is then read in that unit.  An explicit *distance_unit* or
        *elevation_unit* must agree with it; a header unit of another dimension
        (``time (s)`` in the distance column) is refused, and so is a bracket that
        is not a unit when no explicit unit is given, and a header stating two
        (``elevation [mm] [m]``).  A unit glued to the label (``elevation_mm``,
        ``s-ft``) is not read silently as metres: without an explicit unit it is
        refused unless it is the metre, and an explicit unit must agree with it.
        A column whose header states no unit is in the explicit unit, else in metres.

        Parameters
        ----------
        path : str or path-like
            The file.  A first line that is not numeric is taken as a header.
        distance_column, elevation_column : int or str
            Column indices, or header names (the whole header, ``"elevation (mm)"``,
            or its label without the unit, ``"elevation"``).
        distance_unit, elevation_unit : str, optional
            Units of the columns, e.g. ``"ft"`` or ``"mm"``; default: the unit the
            header states, else metres.
        delimiter : str
            Column separator.
        skip_header : int, optional
            Lines to skip; default: 1 if the first line is a header, else 0.
        **kwargs
            ``kind`` and ``outside``, as for the constructor.

        Returns
        -------
        SampledProfile

        Raises
        ------
        MissingFileError
            If *path* does not exist (also a :class:`FileNotFoundError`).
        InvalidParameterError
            If the file cannot be read (a directory, no permission, not UTF-8
            text), has no data rows, a non-numeric, missing or non-finite cell,
            distances that do not increase, or a column or ``skip_header`` out of
            range; or for a bad option.
        ParameterTypeError
            For a *path* that is not a string or path-like, or an option of the wrong type.
        UnitError
            For a unit that is not a length (or not a unit alone), a header unit
            that disagrees with *distance_unit* or *elevation_unit* or is not a
            length, or a header bracket that is not a unit (with no explicit unit);
            the message names the column, the header and the fix.
        """
        if not isinstance(path, (str, os.PathLike)):
            raise ParameterTypeError(f"path={describe(path)}: expected a file name (str or pathlib.Path)")
        if not isinstance(delimiter, str) or len(delimiter) != 1:
            raise InvalidParameterError(f"delimiter={describe(delimiter)}: expected a single character, e.g. ','")
        if skip_header is not None and (isinstance(skip_header, bool) or not isinstance(skip_header, numbers.Integral)
                                        or skip_header < 0):
            raise InvalidParameterError(f"skip_header={describe(skip_header)}: expected a non-negative integer or None")
        # the units first: a bad option is reported before the file is read
        for unit, label in ((distance_unit, "distance_unit"), (elevation_unit, "elevation_unit")):
            if unit is not None:
                unit_factor(unit, "length", label)
        where = f"path={os.fspath(path)!r}"
        try:
            with open(path, newline="", encoding="utf-8-sig") as fh:
                rows = [r for r in csv.reader(fh, delimiter=delimiter) if r and any(c.strip() for c in r)]
        except FileNotFoundError:
            raise MissingFileError(f"{where}: no such file; check the name and the working directory") from None
        except UnicodeDecodeError as err:
            raise InvalidParameterError(
                f"{where}: not UTF-8 text ({err.reason} at byte {err.start}); save the CSV as UTF-8"
            ) from None
        except (OSError, csv.Error) as err:
            raise InvalidParameterError(f"{where}: cannot be read as a CSV file ({err})") from None
        if not rows:
            raise InvalidParameterError(f"{where}: the CSV file has no data")
        header = None
        if skip_header is None:
            try:
                [float(c) for c in rows[0]]
                skip_header = 0
            except ValueError:
                skip_header = 1
        if skip_header > len(rows):
            raise InvalidParameterError(f"skip_header={skip_header}: {where} has only {len(rows)} non-empty lines")
        if skip_header:
            header = [c.strip() for c in rows[skip_header - 1]]
        if len(rows) == skip_header:
            raise InvalidParameterError(
                f"{where}: the CSV file has a header ({header}) but no data rows; a road needs at least 2 points"
            )
        cols = []
        for col, label in ((distance_column, "distance_column"), (elevation_column, "elevation_column")):
            if isinstance(col, str):
                labels = [] if header is None else [header_unit(h)[0] for h in header]
                if header is not None and col.strip() in header:
                    col = header.index(col.strip())
                elif col.strip() in labels:
                    col = labels.index(col.strip())
                else:
                    raise InvalidParameterError(
                        f"{label}={col!r} is not a column of {str(path)!r}; its header is {header}"
                    )
            elif isinstance(col, bool) or not isinstance(col, numbers.Integral):
                raise ParameterTypeError(f"{label}={describe(col)}: expected a column index (int) or a header name")
            else:
                width = min(len(r) for r in rows[skip_header:])
                if not -width <= col < width:
                    raise InvalidParameterError(
                        f"{label}={col}: {where} has {width} columns in its shortest row, numbered 0 to {width - 1}"
                    )
            cols.append(int(col))
        try:
            data = np.array([[float(r[c]) for c in cols] for r in rows[skip_header:]], float).reshape(-1, 2)
        except (ValueError, IndexError) as err:
            raise InvalidParameterError(f"{where}: could not read numeric columns {cols} ({err})") from None
        if not np.all(np.isfinite(data)):
            i, j = (int(v) for v in np.argwhere(~np.isfinite(data))[0])
            raise InvalidParameterError(
                f"{where}: data row {i} has {data[i, j]} in column {cols[j]}: every cell must be a finite number"
            )
        factors = []
        for col, what, unit, argument in ((cols[0], "distance", distance_unit, "distance_unit"),
                                          (cols[1], "elevation", elevation_unit, "elevation_unit")):
            cell = None if header is None or not -len(header) <= col < len(header) else header[col]
            factors.append(column_unit(cell, unit, "length", f"{where}: the {what} column {col}", argument))
        return cls(data[:, 0] * factors[0], data[:, 1] * factors[1], **kwargs)

    @property
    def shortest_wavelength(self) -> float:
        """Twice the smallest spacing of the data (m): the shortest wavelength samples can hold."""
        return 2 * float(np.min(np.diff(self.distance)))

    def _outside(self, s):
        lo, hi = self.distance[0], self.distance[-1]
        out = (s < lo) | (s > hi)
        if self.outside == "error" and np.any(out):
            bad = s[out]
            raise InvalidParameterError(
                f"the road data covers {lo:g} to {hi:g} m but distances {bad.min():g} to {bad.max():g} m "
                "were asked for: shorten the simulation, extend the data, or pass outside='hold' or 'zero'"
            )
        return out

    def _elevation(self, s):
        out = self._outside(s)
        sc = np.clip(s, self.distance[0], self.distance[-1])
        y = np.interp(sc, self.distance, self.elevation_data) if self._interp is None else self._interp(sc)
        return np.where(out & (self.outside == "zero"), 0.0, y)

    def _slope(self, s):
        out = self._outside(s)
        x, y = self.distance, self.elevation_data
        if self._interp is not None:
            d = self._interp(np.clip(s, x[0], x[-1]), 1)
        else:
            g = np.diff(y) / np.diff(x)
            i = np.clip(np.searchsorted(x, s, side="right") - 1, 0, g.size - 1)
            d = g[i]
            at = np.searchsorted(x, s)
            on_knot = (at < x.size) & (x[np.minimum(at, x.size - 1)] == s)
            k = np.minimum(at, x.size - 1)
            left = g[np.clip(k - 1, 0, g.size - 1)]
            right = g[np.clip(k, 0, g.size - 1)]
            mean = np.where(k == 0, 0.5 * right if self.outside != "error" else right,
                            np.where(k == x.size - 1, 0.5 * left if self.outside != "error" else left,
                                     0.5 * (left + right)))
            d = np.where(on_knot, mean, d)
        return np.where(out, 0.0, d)


@dataclass(frozen=True, eq=False)
class CallableProfile(RoadProfile):
    """Any vectorised Python function of distance (m) returning elevation (m).

    Parameters
    ----------
    func : callable
        ``func(s)`` for a float array ``s``, returning an array of the same shape.
    slope_func : callable, optional
        Its exact derivative ``dy/ds``.  If omitted, the slope is the derivative of
        *func* itself (evaluated off the grid, never a difference of samples) by
        :func:`numerical_slope`, accurate at any distance from the origin: the
        complex step where *func* allows it, else Richardson-extrapolated central
        differences of the absolute step *slope_step* (methods and errors there).
        Give *slope_func* for a function with kinks (a difference across a kink
        is wrong within ``4 h`` of it).
    slope_step : float or quantity, optional
        The difference step ``h`` (m) where the complex step is not available,
        rounded down to a power of two; default :data:`SLOPE_STEP` (2^-8 m =
        3.9 mm).  Take at most about 1/100 of the shortest wavelength *func* holds.

    Raises
    ------
    ParameterTypeError
        If *func* or *slope_func* is not callable.
    InvalidParameterError, UnitError
        If *slope_step* is not a positive finite length.
    """

    func: Callable
    slope_func: Callable | None = None
    slope_step: Any = None

    def __post_init__(self):
        if not callable(self.func):
            raise ParameterTypeError(f"road={describe(self.func)}: expected a callable of distance")
        if self.slope_func is not None and not callable(self.slope_func):
            raise ParameterTypeError(
                f"slope_func={describe(self.slope_func)}: expected a callable of distance returning dy/ds, or None"
            )
        step = SLOPE_STEP if self.slope_step is None else positive(self.slope_step, "length", "slope_step")
        object.__setattr__(self, "slope_step", float(2.0 ** math.floor(math.log2(step))))

    def _elevation(self, s):
        return call_user(self.func, s, "road callable")

    def _slope(self, s):
        if self.slope_func is not None:
            return call_user(self.slope_func, s, "slope_func")
        return numerical_slope(self.func, s, self.slope_step, self)


def numerical_slope(func, s, step: float = SLOPE_STEP, owner=None) -> np.ndarray:
    """The derivative ``dy/ds`` of a user's function of distance, accurate far from the origin.

    Two methods, the first where it is valid:

    * **complex step**, where *func* accepts complex distances and is analytic
      (numpy's ``sin``, ``exp``, polynomials, ``where`` on a comparison):
      ``Im func(s + i h_c) / h_c`` with ``h_c = 1e-20`` m.  No difference is taken,
      so nothing cancels: the truncation error ``h_c^2 |y'''| / 6`` is below
      1e-40, and the result carries *func*'s own rounding only, about
      ``eps |s| |y''|`` (the argument rounded inside *func*): 1e-10 of the slope
      for a 3 m wave 100 km from the origin.  It is used only if it agrees, at
      every point, with the differences below within their error estimate (ten
      times it), and its real part with ``func(s)``; so a function that is not
      analytic for complex input (``abs``, ``.real``, ``interp``), rejects it or
      returns real numbers falls back to the differences.
    * **Richardson-extrapolated central differences** otherwise: the
      fourth-order ``D(h) = [8 (y(s+h) - y(s-h)) - (y(s+2h) - y(s-2h))] / 12 h``
      at ``h`` and ``2h``, combined as ``(16 D(h) - D(2h)) / 15`` (sixth order).
      The step *h* is absolute, not relative to ``|s|``, so the error does not
      grow with the distance: the truncation error is ``(4/315) (2 pi h /
      lambda)^6`` of the slope of a wave of wavelength ``lambda`` (3e-12 for
      ``lambda = 1`` m at the default 3.9 mm, 3e-6 for 0.1 m), the round-off
      ``1.65 delta / h`` for *func*'s absolute rounding error ``delta ~ eps
      (|y| + |s y'|)``: 1e-8 of the slope 100 km from the origin.  *h* is a
      power of two, so ``s +- h``, ``s +- 2h``, ``s +- 4h`` are exact floats
      for ``|s| < 2^50 h``.

    Parameters
    ----------
    func : callable
        ``func(s)`` for a float array, returning elevations (m) of the same shape.
    s : array_like
        Distances (m).
    step : float
        The difference step ``h`` (m), rounded down to a power of two; default
        :data:`SLOPE_STEP`.
    owner : RoadProfile, optional
        The profile named in error messages (default *func*).

    Returns
    -------
    numpy.ndarray
        ``dy/ds`` at *s*, the shape of *s*.

    Raises
    ------
    InvalidParameterError, ParameterTypeError
        If *func* raises, or returns non-finite, complex or misshapen elevations
        for real distances.
    """
    h = float(2.0 ** math.floor(math.log2(step)))
    owner = func if owner is None else owner
    s = np.asarray(s, float)
    f = lambda x: _checked(call_user(func, x, "road callable"), x, owner, "elevation")  # noqa: E731
    y0 = f(s)
    p1, m1, p2, m2, p4, m4 = (f(s + k * h) for k in (1, -1, 2, -2, 4, -4))
    with np.errstate(all="ignore"):
        d1 = (8 * (p1 - m1) - (p2 - m2)) / (12 * h)
        d2 = (8 * (p2 - m2) - (p4 - m4)) / (24 * h)
        rich = (16 * d1 - d2) / 15
        # the error estimate: |R - D(h)| bounds D(h)'s truncation error (so, conservatively, R's), plus the
        # round-off 1.65 delta / h of the stencil for a rounding delta of a few eps (|y| + |s y'|)
        estimate = np.abs(rich - d1) + 16 * _EPS * (np.abs(y0) + np.abs(s) * np.abs(rich)) / h
    step_c = _complex_step(func, s, y0)
    if step_c is not None and np.all(np.abs(step_c - rich) <= 10 * estimate + 1e-12 * np.abs(rich)):
        return step_c
    return rich


def _complex_step(func, s: np.ndarray, y0: np.ndarray):
    """``Im func(s + i h_c) / h_c``, or None where *func* refuses, or mangles, complex input."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", np.exceptions.ComplexWarning)  # the imaginary part discarded
            with np.errstate(all="ignore"):
                raw = np.asarray(func(s + 1j * _COMPLEX_STEP))
    except Exception:  # noqa: BLE001 - any refusal of complex input means: fall back to differences
        return None
    if not np.iscomplexobj(raw) or raw.shape != s.shape or raw.dtype.kind != "c":
        return None
    with np.errstate(all="ignore"):
        out = raw.imag / _COMPLEX_STEP
        # the real part is y(s) - h_c^2 y''/2, i.e. y(s) exactly: anything else treated complex input otherwise
        scale = np.abs(y0) + np.max(np.abs(y0), initial=0.0)
        same = np.abs(raw.real - y0) <= 1e-9 * scale
    if not (np.all(np.isfinite(out)) and np.all(same)):
        return None
    return out


def as_profile(road, name: str = "road") -> RoadProfile:
    """Return *road* as a :class:`RoadProfile` (a plain callable is wrapped in :class:`~suspension_ss.roads.CallableProfile`).

    Parameters
    ----------
    road : RoadProfile or callable
        The road.
    name : str
        Parameter name for the error message.

    Returns
    -------
    RoadProfile
    """
    if isinstance(road, RoadProfile):
        return road
    if callable(road):
        return CallableProfile(road)
    raise ParameterTypeError(
        f"{name}={describe(road)}: expected a suspension_ss.roads.RoadProfile or a callable of distance (m)"
    )
