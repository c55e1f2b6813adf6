"""Road profiles: elevation as a function of distance, and its exact slope.

A :class:`RoadProfile` gives the road elevation ``y(s)`` (m, upward) at the
distance ``s`` (m) along the path of a tire, and its slope ``dy/ds``.  Driven at
a speed ``v`` it becomes the time signal ``y(t) = y(s(t))`` with rate
``y'(t) = (dy/ds)(s(t)) v(t)``; :func:`suspension_ss.simulate` uses both, so the
tire damper's share of the tire force comes from the exact derivative of the
road the solver sees, never from a finite difference of samples.

Built-in profiles (lengths accept SI floats, pint quantities or strings such
as ``"10 ft"``):

* :class:`SineBumpTrain` and :func:`paper_road`: the paper's windowed sin^11 bumps;
* :class:`HalfSineBump`, :class:`CosineBump`, :class:`Log`, :class:`Pothole`:
  single obstacles;
* :class:`Step` (a kerb), :class:`Ramp`, :class:`SineWave`;
* :class:`SampledProfile` (arrays or a CSV file, interpolated) and
  :class:`CallableProfile` (any vectorised Python function of distance);
* sums ``p + q``, scaling ``2 * p``, shifts :meth:`RoadProfile.shifted` and
  :func:`sequence`;
* :class:`~suspension_ss.roads.ISO8608Road` random roads (:mod:`suspension_ss.roads.iso8608`).

Profiles are frozen dataclasses; they are evaluated vectorised on numpy arrays.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .._checks import positive, real_array
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..units import to_si

__all__ = [
    "CallableProfile",
    "CosineBump",
    "Flat",
    "HalfSineBump",
    "Log",
    "Pothole",
    "Ramp",
    "RoadProfile",
    "SampledProfile",
    "ScaledProfile",
    "ShiftedProfile",
    "SineBumpTrain",
    "SineWave",
    "Step",
    "SumProfile",
    "as_profile",
    "distance_travelled",
    "paper_road",
    "sequence",
]


def _length(value, name, *, allow_zero=False, signed=False) -> float:
    if signed:
        return to_si(value, "length", name)
    return positive(value, "length", name, allow_zero=allow_zero)


def _distance_array(distance) -> np.ndarray:
    if hasattr(distance, "magnitude") and hasattr(distance, "dimensionality"):
        import pint

        try:
            distance = distance.m_as("m")
        except pint.errors.DimensionalityError:
            from ..errors import UnitError

            raise UnitError(f"distance={distance!s}: expected a length") from None
    return np.asarray(real_array(distance, "distance"), dtype=float)


class RoadProfile:
    """Base class of road profiles: ``elevation(s)`` and ``slope(s)`` in SI units.

    Subclasses implement :meth:`_elevation` and :meth:`_slope` on float arrays.
    At a kink (a slope discontinuity) :meth:`slope` returns the mean of the left
    and right slopes, the value a Fourier series converges to; at a jump in
    elevation (:class:`Step`, :class:`Pothole` edges) the slope ignores the Dirac
    impulse of the true derivative.
    """

    def elevation(self, distance) -> np.ndarray:
        """Road elevation (m) at *distance*.

        Parameters
        ----------
        distance : array_like or pint.Quantity
            Distances along the road (m).

        Returns
        -------
        numpy.ndarray
            Elevations (m), the shape of *distance*.

        Raises
        ------
        InvalidParameterError
            If the profile returns a non-finite value or the wrong shape.
        """
        s = _distance_array(distance)
        return _checked(self._elevation(s), s, self, "elevation")

    def slope(self, distance) -> np.ndarray:
        """Exact road slope ``dy/ds`` (dimensionless) at *distance*.

        Parameters
        ----------
        distance : array_like or pint.Quantity
            Distances along the road (m).

        Returns
        -------
        numpy.ndarray
            Slopes (m/m), the shape of *distance*.
        """
        s = _distance_array(distance)
        return _checked(self._slope(s), s, self, "slope")

    __call__ = elevation

    def _elevation(self, s: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _slope(self, s: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    # ------------------------------------------------------------ algebra
    def __add__(self, other) -> RoadProfile:
        if not isinstance(other, RoadProfile):
            return NotImplemented
        return SumProfile((self, other))

    def __radd__(self, other) -> RoadProfile:
        if isinstance(other, (int, float)) and other == 0:  # sum([...]) starts from 0
            return self
        return NotImplemented

    def __mul__(self, factor) -> RoadProfile:
        if isinstance(factor, bool) or not isinstance(factor, (int, float, np.floating, np.integer)):
            return NotImplemented
        return ScaledProfile(self, float(factor))

    __rmul__ = __mul__

    def __neg__(self) -> RoadProfile:
        return ScaledProfile(self, -1.0)

    def shifted(self, offset) -> RoadProfile:
        """The same profile moved *offset* further along the road: ``q(s) = p(s - offset)``.

        Parameters
        ----------
        offset : float or quantity
            Distance (m); negative moves the profile towards the start.  A rear
            tire a wheelbase ``L`` behind the front one is at ``s - L`` when the
            front is at ``s``: it sees ``p.shifted(L)``.

        Returns
        -------
        RoadProfile
        """
        return ShiftedProfile(self, _length(offset, "offset", signed=True))

    # ------------------------------------------------------------ in time
    def time_signal(self, t, speed) -> tuple[np.ndarray, np.ndarray]:
        """Elevation ``y(t)`` (m) and rate ``y'(t)`` (m/s) driven at *speed* from s = 0 at t = 0.

        Parameters
        ----------
        t : array_like
            Times (s), increasing.
        speed : float, quantity or callable
            Constant speed (m/s, or e.g. ``"10 mph"``), or a callable ``v(t)`` in m/s;
            see :func:`distance_travelled`.

        Returns
        -------
        y, ydot : numpy.ndarray
            ``y(s(t))`` and ``(dy/ds)(s(t)) * v(t)``: the exact slope, not a finite difference.
        """
        t = np.asarray(t, float)
        s, v = distance_travelled(t, speed)
        return self.elevation(s), self.slope(s) * v


def distance_travelled(t, speed) -> tuple[np.ndarray, np.ndarray]:
    """Distance ``s(t)`` (m) and speed ``v(t)`` (m/s) on the time grid *t*.

    A constant *speed* gives ``s = v t`` exactly.  A callable ``v(t)`` (m/s) is
    integrated from ``s(0) = 0`` by the trapezoidal rule on *t*, refined 8 times
    between samples (error O((dt/8)^2) times ``v''``); the speed must stay positive.

    Parameters
    ----------
    t : array_like
        Times (s).
    speed : float, quantity, str or callable
        Constant speed, or ``v(t)`` in m/s.

    Returns
    -------
    s, v : numpy.ndarray
        Distance (m) and speed (m/s) at each time.

    Raises
    ------
    InvalidParameterError
        If the speed is zero or negative anywhere.
    """
    t = np.asarray(t, float)
    if callable(speed) and not isinstance(speed, str):
        refine = 8
        t0 = min(0.0, float(t[0]))
        grid = np.unique(np.concatenate([[t0, 0.0], t]))
        frac = np.arange(refine) / refine
        fine = np.append((grid[:-1, None] + np.diff(grid)[:, None] * frac).ravel(), grid[-1])
        vf = np.broadcast_to(np.asarray(speed(fine), float), fine.shape)
        if not np.all(np.isfinite(vf)) or np.any(vf <= 0):
            bad = fine[~(np.isfinite(vf) & (vf > 0))][0]
            raise InvalidParameterError(
                f"speed(t) returned {float(np.broadcast_to(speed(np.array([bad])), (1,))[0])} at t={bad:g} s: "
                "a speed profile must be positive and finite (reverse by mirroring the road instead)"
            )
        sf = np.concatenate([[0.0], np.cumsum(0.5 * (vf[1:] + vf[:-1]) * np.diff(fine))])
        sf -= np.interp(0.0, fine, sf)
        return np.interp(t, fine, sf), np.interp(t, fine, vf)
    v = positive(speed, "speed", "speed")
    return v * t, np.full(t.shape, v)


def _checked(values, s: np.ndarray, profile, what: str) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if arr.shape != s.shape:
        raise InvalidParameterError(
            f"road {describe(profile)} returned {what} of shape {arr.shape} for distances of shape "
            f"{s.shape}: a road callable must be vectorised (numpy functions, or wrap it in numpy.vectorize)"
        )
    bad = ~np.isfinite(arr)
    if np.any(bad):
        i = np.flatnonzero(bad.ravel())[0]
        raise InvalidParameterError(
            f"road {describe(profile)} returned {what} {arr.ravel()[i]} at distance {s.ravel()[i]:g} m: "
            "every elevation must be finite"
        )
    return arr


def _window(s, start, length):
    return (s >= start) & (s < start + length)


def _at_kinks(s, slope, kinks):
    """*slope* with the value at each kink ``(position, left, right)`` set to the mean of the sides."""
    out = np.array(slope, dtype=float)
    for pos, left, right in kinks:
        out = np.where(s == pos, 0.5 * (left + right), out)
    return out


# ------------------------------------------------------------------ profiles
@dataclass(frozen=True)
class Flat(RoadProfile):
    """A flat road, elevation 0 everywhere."""

    def _elevation(self, s):
        return np.zeros_like(s)

    def _slope(self, s):
        return np.zeros_like(s)


@dataclass(frozen=True)
class SineBumpTrain(RoadProfile):
    """The paper's bump train ``y = A sin(pi (s - start) / period)^power`` on ``[start, start + length)``.

    With an odd *power* the profile alternates bumps and dips, one every *period*
    of distance (the sheet's ``Period of Peaks``), each of half-peak amplitude
    *amplitude*.  *length* ``None`` means an endless train.

    Parameters
    ----------
    amplitude, period : float or quantity
        ``A`` and the distance between peaks (m).
    power : int
        Exponent (the paper uses 11); must be a positive integer.
    length : float or quantity, optional
        Extent of the train (m); the paper's "first 4 s" at 10 mph is 17.88 m.
    start : float or quantity
        Where the train begins (m).
    """

    amplitude: Any
    period: Any
    power: int = 11
    length: Any = None
    start: Any = 0.0

    def __post_init__(self):
        set_ = object.__setattr__
        set_(self, "amplitude", _length(self.amplitude, "amplitude", signed=True))
        set_(self, "period", _length(self.period, "period"))
        if isinstance(self.power, bool) or not isinstance(self.power, (int, np.integer)) or self.power < 1:
            raise InvalidParameterError(f"power={self.power!r}: expected a positive integer exponent")
        set_(self, "power", int(self.power))
        if self.length is not None:
            set_(self, "length", _length(self.length, "length"))
        set_(self, "start", _length(self.start, "start", signed=True))

    def _inside(self, s):
        end = math.inf if self.length is None else self.start + self.length
        return (s >= self.start) & (s < end)

    def _elevation(self, s):
        phase = np.pi * (s - self.start) / self.period
        return np.where(self._inside(s), self.amplitude * np.sin(phase) ** self.power, 0.0)

    def _slope(self, s):
        phase = np.pi * (s - self.start) / self.period
        d = self.amplitude * self.power * np.sin(phase) ** (self.power - 1) * np.cos(phase) * np.pi / self.period
        return np.where(self._inside(s), d, 0.0)


def paper_road(speed="10 mph", duration="4 s") -> SineBumpTrain:
    """The road of the paper's Figure 6: sin^11 bumps, period 10 ft, half-peak 0.3 ft.

    The sheet writes ``y(t) = Ampl sin(2 pi/Period speed t/2)^11`` for
    ``0 <= t < 4 s``; in distance ``s = speed t`` that is ``A sin(pi s / Period)^11``
    over the first ``speed * duration`` of road (17.88 m at 10 mph).

    Parameters
    ----------
    speed : float, quantity or str
        The speed that fixes the window's length (default the paper's 10 mph).
    duration : float, quantity or str
        The window in time (default the paper's 4 s).

    Returns
    -------
    SineBumpTrain

    Examples
    --------
    >>> road = paper_road()
    >>> round(road.length, 4), round(float(road.elevation(5 * 0.3048)), 4)
    (17.8816, 0.0914)
    """
    v = positive(speed, "speed", "speed")
    return SineBumpTrain("0.3 ft", "10 ft", 11, length=v * positive(duration, "time", "duration"))


@dataclass(frozen=True)
class HalfSineBump(RoadProfile):
    """A half-sine bump ``y = height sin(pi (s - start)/length)`` on ``[start, start + length]``.

    Its slope jumps at both ends (the mean value is returned there).

    Parameters
    ----------
    height : float or quantity
        Peak height (m); negative makes a dip.
    length : float or quantity
        Base length along the road (m).
    start : float or quantity
        Where the bump begins (m).
    """

    height: Any
    length: Any
    start: Any = 0.0

    def __post_init__(self):
        object.__setattr__(self, "height", _length(self.height, "height", signed=True))
        object.__setattr__(self, "length", _length(self.length, "length"))
        object.__setattr__(self, "start", _length(self.start, "start", signed=True))

    def _elevation(self, s):
        inside = (s >= self.start) & (s <= self.start + self.length)
        return np.where(inside, self.height * np.sin(np.pi * (s - self.start) / self.length), 0.0)

    def _slope(self, s):
        k = np.pi / self.length
        inside = _window(s, self.start, self.length)
        d = np.where(inside, self.height * k * np.cos(k * (s - self.start)), 0.0)
        end = self.start + self.length
        return _at_kinks(s, d, [(self.start, 0.0, self.height * k), (end, -self.height * k, 0.0)])


@dataclass(frozen=True)
class CosineBump(RoadProfile):
    """A smooth (1 - cos) bump ``y = height/2 (1 - cos(2 pi (s - start)/length))``.

    Slope continuous everywhere; the standard "haversine" test bump.

    Parameters
    ----------
    height : float or quantity
        Peak height (m); negative makes a dip.
    length : float or quantity
        Base length (m).
    start : float or quantity
        Where the bump begins (m).
    """

    height: Any
    length: Any
    start: Any = 0.0

    def __post_init__(self):
        object.__setattr__(self, "height", _length(self.height, "height", signed=True))
        object.__setattr__(self, "length", _length(self.length, "length"))
        object.__setattr__(self, "start", _length(self.start, "start", signed=True))

    def _elevation(self, s):
        inside = _window(s, self.start, self.length)
        return np.where(inside, 0.5 * self.height * (1 - np.cos(2 * np.pi * (s - self.start) / self.length)), 0.0)

    def _slope(self, s):
        k = 2 * np.pi / self.length
        inside = _window(s, self.start, self.length)
        return np.where(inside, 0.5 * self.height * k * np.sin(k * (s - self.start)), 0.0)


@dataclass(frozen=True)
class Step(RoadProfile):
    """A kerb: elevation jumps from 0 to *height* at distance *at* (``y = height`` for ``s >= at``).

    The slope is 0 everywhere: the Dirac impulse of the true derivative at the
    jump is not represented (a tire damper would transmit an infinite force).
    Sampled in time the solver sees a one-step ramp, so results converge only
    at first order in dt; use :class:`Ramp` for a finite ramp.

    Parameters
    ----------
    height : float or quantity
        Kerb height (m); negative steps down.
    at : float or quantity
        Where the step is (m).
    """

    height: Any
    at: Any = 0.0

    def __post_init__(self):
        object.__setattr__(self, "height", _length(self.height, "height", signed=True))
        object.__setattr__(self, "at", _length(self.at, "at", signed=True))

    def _elevation(self, s):
        return np.where(s >= self.at, self.height, 0.0)

    def _slope(self, s):
        return np.zeros_like(s)


@dataclass(frozen=True)
class Ramp(RoadProfile):
    """A linear ramp rising *height* over *length* from *start*, level afterwards.

    Parameters
    ----------
    height : float or quantity
        Total rise (m); negative descends.
    length : float or quantity
        Horizontal length of the ramp (m).
    start : float or quantity
        Where the ramp begins (m).
    """

    height: Any
    length: Any
    start: Any = 0.0

    def __post_init__(self):
        object.__setattr__(self, "height", _length(self.height, "height", signed=True))
        object.__setattr__(self, "length", _length(self.length, "length"))
        object.__setattr__(self, "start", _length(self.start, "start", signed=True))

    def _elevation(self, s):
        return self.height * np.clip((s - self.start) / self.length, 0.0, 1.0)

    def _slope(self, s):
        g = self.height / self.length
        d = np.where(_window(s, self.start, self.length), g, 0.0)
        return _at_kinks(s, d, [(self.start, 0.0, g), (self.start + self.length, g, 0.0)])


@dataclass(frozen=True)
class Log(RoadProfile):
    """A log of *diameter* lying across the road at *at* (its axis), seen by a point contact.

    The upper half of the log's circular section: ``y = sqrt(R^2 - (s - at)^2)``
    for ``|s - at| < R`` with ``R = diameter/2``; the log rests on the road, so its
    top is at elevation *diameter* when ``base=True`` (default): then
    ``y = R + sqrt(...)`` and the profile has vertical faces of height ``R``
    (slope infinite there; the slope returned is that of the arc, clipped where it
    would be infinite).  A real tire envelops the log; this point-follower model
    is the worst case.

    Parameters
    ----------
    diameter : float or quantity
        Log diameter (m).
    at : float or quantity
        Position of the log's axis along the road (m).
    base : bool
        True: the log lies on the road (top at *diameter*); False: only the
        upper half-circle above road level.
    """

    diameter: Any
    at: Any = 0.0
    base: bool = True

    def __post_init__(self):
        object.__setattr__(self, "diameter", _length(self.diameter, "diameter"))
        object.__setattr__(self, "at", _length(self.at, "at", signed=True))

    def _elevation(self, s):
        r = 0.5 * self.diameter
        u = s - self.at
        inside = np.abs(u) < r
        arc = np.sqrt(np.clip(r * r - u * u, 0.0, None))
        return np.where(inside, arc + (r if self.base else 0.0), 0.0)

    def _slope(self, s):
        r = 0.5 * self.diameter
        u = s - self.at
        inside = np.abs(u) < r
        root = np.sqrt(np.clip(r * r - u * u, 0.0, None))
        with np.errstate(divide="ignore", invalid="ignore"):
            d = np.where(root > 0, -u / root, 0.0)
        return np.where(inside, d, 0.0)


@dataclass(frozen=True)
class Pothole(RoadProfile):
    """A pothole of *depth* and *length* from *start*: a flat-bottomed rectangular dip.

    Parameters
    ----------
    depth : float or quantity
        Depth (m), positive.
    length : float or quantity
        Length along the road (m).
    start : float or quantity
        Where the pothole begins (m).
    rounded : bool
        False (default): vertical edges (slope 0, jumps ignored); True: a smooth
        (1 - cos) dip of the same depth and length.
    """

    depth: Any
    length: Any
    start: Any = 0.0
    rounded: bool = False

    def __post_init__(self):
        object.__setattr__(self, "depth", _length(self.depth, "depth"))
        object.__setattr__(self, "length", _length(self.length, "length"))
        object.__setattr__(self, "start", _length(self.start, "start", signed=True))

    def _elevation(self, s):
        if self.rounded:
            return CosineBump(-self.depth, self.length, self.start)._elevation(s)
        return np.where(_window(s, self.start, self.length), -self.depth, 0.0)

    def _slope(self, s):
        if self.rounded:
            return CosineBump(-self.depth, self.length, self.start)._slope(s)
        return np.zeros_like(s)


@dataclass(frozen=True)
class SineWave(RoadProfile):
    """A periodic road ``y = amplitude sin(2 pi s / wavelength + phase)``.

    Parameters
    ----------
    amplitude : float or quantity
        Amplitude (m).
    wavelength : float or quantity
        Wavelength (m); the tire sees the frequency ``speed / wavelength``.
    phase : float or quantity
        Phase (rad, or e.g. ``"90 deg"``).
    """

    amplitude: Any
    wavelength: Any
    phase: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "amplitude", _length(self.amplitude, "amplitude", signed=True))
        object.__setattr__(self, "wavelength", _length(self.wavelength, "wavelength"))
        object.__setattr__(self, "phase", to_si(self.phase, "angle", "phase"))

    def _elevation(self, s):
        return self.amplitude * np.sin(2 * np.pi * s / self.wavelength + self.phase)

    def _slope(self, s):
        k = 2 * np.pi / self.wavelength
        return self.amplitude * k * np.cos(k * s + self.phase)


# -------------------------------------------------------------- data and code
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
    """

    distance: Any
    elevation_data: Any
    kind: str = "linear"
    outside: str = "error"
    _interp: Any = field(init=False, repr=False, default=None)

    def __post_init__(self):
        x = _distance_array(self.distance)
        y = np.asarray(real_array(self.elevation_data, "elevation"), float)
        if hasattr(self.elevation_data, "dimensionality"):
            y = np.asarray(self.elevation_data.m_as("m"), float)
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
        if self.kind not in _KINDS:
            raise InvalidParameterError(f"kind={self.kind!r}: expected one of {list(_KINDS)}")
        if self.outside not in _OUTSIDE:
            raise InvalidParameterError(f"outside={self.outside!r}: expected one of {list(_OUTSIDE)}")
        x.setflags(write=False)
        y.setflags(write=False)
        object.__setattr__(self, "distance", x)
        object.__setattr__(self, "elevation_data", y)
        if self.kind != "linear":
            from scipy.interpolate import CubicSpline, PchipInterpolator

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
        """
        import csv

        with open(path, newline="") as fh:
            rows = [r for r in csv.reader(fh, delimiter=delimiter) if r and any(c.strip() for c in r)]
        if not rows:
            raise InvalidParameterError(f"path={str(path)!r}: the CSV file has no data")
        header = None
        if skip_header is None:
            try:
                [float(c) for c in rows[0]]
                skip_header = 0
            except ValueError:
                skip_header = 1
        if skip_header:
            header = [c.strip() for c in rows[skip_header - 1]]
        cols = []
        for col, label in ((distance_column, "distance_column"), (elevation_column, "elevation_column")):
            if isinstance(col, str):
                if header is None or col not in header:
                    raise InvalidParameterError(
                        f"{label}={col!r} is not a column of {str(path)!r}; its header is {header}"
                    )
                col = header.index(col)
            cols.append(col)
        try:
            data = np.array([[float(r[c]) for c in cols] for r in rows[skip_header:]])
        except (ValueError, IndexError) as err:
            raise InvalidParameterError(f"path={str(path)!r}: could not read numeric columns {cols} ({err})") from None
        sx = to_si(f"1 {distance_unit}", "length", "distance_unit")
        sy = to_si(f"1 {elevation_unit}", "length", "elevation_unit")
        return cls(data[:, 0] * sx, data[:, 1] * sy, **kwargs)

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
    slope : callable, optional
        Its exact derivative ``dy/ds``.  If omitted, the slope is a fourth-order
        central difference *of the function itself* (evaluated off the grid, not a
        difference of samples) with step ``h = eps^(1/5) max(1 m, |s|)`` (about
        7e-4 m): error near 1e-11 m/m for a smooth road.  Give *slope_func* for a
        function with kinks.
    """

    func: Callable
    slope_func: Callable | None = None

    def __post_init__(self):
        if not callable(self.func):
            raise ParameterTypeError(f"road={describe(self.func)}: expected a callable of distance")

    def _elevation(self, s):
        return self.func(s)

    def _slope(self, s):
        if self.slope_func is not None:
            return self.slope_func(s)
        h = np.finfo(float).eps ** 0.2 * np.maximum(1.0, np.abs(s))
        f = lambda x: _checked(self.func(x), x, self, "elevation")
        return (8 * (f(s + h) - f(s - h)) - (f(s + 2 * h) - f(s - 2 * h))) / (12 * h)


# ----------------------------------------------------------------- combinators
@dataclass(frozen=True)
class SumProfile(RoadProfile):
    """The sum of several profiles (superposed obstacles); also made by ``p + q``.

    Parameters
    ----------
    profiles : tuple of RoadProfile
        The terms.
    """

    profiles: tuple

    def _elevation(self, s):
        return sum((p.elevation(s) for p in self.profiles), np.zeros_like(s))

    def _slope(self, s):
        return sum((p.slope(s) for p in self.profiles), np.zeros_like(s))


@dataclass(frozen=True)
class ScaledProfile(RoadProfile):
    """``factor * profile``; also made by ``factor * p``.

    Parameters
    ----------
    profile : RoadProfile
        The profile scaled.
    factor : float
        The factor.
    """

    profile: RoadProfile
    factor: float

    def _elevation(self, s):
        return self.factor * self.profile.elevation(s)

    def _slope(self, s):
        return self.factor * self.profile.slope(s)


@dataclass(frozen=True)
class ShiftedProfile(RoadProfile):
    """``profile(s - offset)``: the profile moved *offset* metres down the road.

    Parameters
    ----------
    profile : RoadProfile
        The profile moved.
    offset : float
        Distance (m); see :meth:`RoadProfile.shifted`.
    """

    profile: RoadProfile
    offset: float

    def _elevation(self, s):
        return self.profile.elevation(s - self.offset)

    def _slope(self, s):
        return self.profile.slope(s - self.offset)


def sequence(*items) -> RoadProfile:
    """Obstacles one after another: ``sequence((0, bump), (12, "3 m", log), ...)``.

    Each item is ``(start, profile)``: *profile* is shifted so that its own
    distance 0 falls at *start* (m or a quantity); the results are summed.  Build
    the obstacles with ``start=0`` and let :func:`sequence` place them.

    Parameters
    ----------
    *items : tuple of (float or quantity, RoadProfile)
        The obstacles and where each begins.

    Returns
    -------
    SumProfile

    Examples
    --------
    >>> road = sequence((0.0, CosineBump(0.05, 1.0)), (5.0, Pothole(0.03, 0.5)))
    >>> road.elevation([0.5, 5.25]).round(3)
    array([ 0.05, -0.03])
    """
    parts = []
    for k, item in enumerate(items):
        if not (isinstance(item, tuple) and len(item) == 2 and isinstance(item[1], RoadProfile)):
            raise ParameterTypeError(f"sequence item {k}={describe(item)}: expected (start, RoadProfile)")
        parts.append(item[1].shifted(_length(item[0], f"start of item {k}", signed=True)))
    if not parts:
        raise InvalidParameterError("sequence() needs at least one (start, profile) item")
    return SumProfile(tuple(parts))


def as_profile(road, name: str = "road") -> RoadProfile:
    """Return *road* as a :class:`RoadProfile` (a plain callable is wrapped in :class:`CallableProfile`).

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
