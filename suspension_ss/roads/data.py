"""Road profiles from data and code: measured samples and Python callables.

* :class:`SampledProfile`: elevations at distances (arrays, or a CSV file with
  :meth:`SampledProfile.from_csv`), interpolated linearly or by cubic splines;
* :class:`CallableProfile`: any vectorised Python function of distance, with
  its exact slope or a fourth-order central difference of the function.
"""

from __future__ import annotations

import csv
import numbers
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.interpolate import CubicSpline, PchipInterpolator

from .._checks import call_user, real_array
from .._quantity import magnitude
from ..errors import InvalidParameterError, MissingFileError, ParameterTypeError, describe
from ..units import unit_factor
from .base import RoadProfile, _checked, _distance_array

__all__ = ["CallableProfile", "SampledProfile", "as_profile"]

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
    def from_csv(cls, path, *, distance_column=0, elevation_column=1, distance_unit="m",
                 elevation_unit="m", delimiter=",", skip_header=None, **kwargs) -> SampledProfile:
        """Read distance and elevation columns from a CSV file.

        Parameters
        ----------
        path : str or path-like
            The file.  A first line that is not numeric is taken as a header.
        distance_column, elevation_column : int or str
            Column indices, or header names.
        distance_unit, elevation_unit : str
            Units of the columns, e.g. ``"ft"`` or ``"mm"``.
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
            For a unit that is not a length (or not a unit alone).
        """
        if not isinstance(path, (str, os.PathLike)):
            raise ParameterTypeError(f"path={describe(path)}: expected a file name (str or pathlib.Path)")
        if not isinstance(delimiter, str) or len(delimiter) != 1:
            raise InvalidParameterError(f"delimiter={describe(delimiter)}: expected a single character, e.g. ','")
        if skip_header is not None and (isinstance(skip_header, bool) or not isinstance(skip_header, numbers.Integral)
                                        or skip_header < 0):
            raise InvalidParameterError(f"skip_header={describe(skip_header)}: expected a non-negative integer or None")
        # the units first: a bad option is reported before the file is read
        sx = unit_factor(distance_unit, "length", "distance_unit")
        sy = unit_factor(elevation_unit, "length", "elevation_unit")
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
                if header is None or col not in header:
                    raise InvalidParameterError(
                        f"{label}={col!r} is not a column of {str(path)!r}; its header is {header}"
                    )
                col = header.index(col)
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
        return cls(data[:, 0] * sx, data[:, 1] * sy, **kwargs)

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
        Its exact derivative ``dy/ds``.  If omitted, the slope is a fourth-order
        central difference *of the function itself* (evaluated off the grid, not a
        difference of samples) with step ``h = eps^(1/5) max(1 m, |s|)`` (about
        7e-4 m): error near 1e-11 m/m for a smooth road.  Give *slope_func* for a
        function with kinks.

    Raises
    ------
    ParameterTypeError
        If *func* or *slope_func* is not callable.
    """

    func: Callable
    slope_func: Callable | None = None

    def __post_init__(self):
        if not callable(self.func):
            raise ParameterTypeError(f"road={describe(self.func)}: expected a callable of distance")
        if self.slope_func is not None and not callable(self.slope_func):
            raise ParameterTypeError(
                f"slope_func={describe(self.slope_func)}: expected a callable of distance returning dy/ds, or None"
            )

    def _elevation(self, s):
        return call_user(self.func, s, "road callable")

    def _slope(self, s):
        if self.slope_func is not None:
            return call_user(self.slope_func, s, "slope_func")
        h = np.finfo(float).eps ** 0.2 * np.maximum(1.0, np.abs(s))
        f = lambda x: _checked(call_user(self.func, x, "road callable"), x, self, "elevation")
        return (8 * (f(s + h) - f(s - h)) - (f(s + 2 * h) - f(s - 2 * h))) / (12 * h)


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
