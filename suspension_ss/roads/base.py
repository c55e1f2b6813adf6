"""The road-profile base class, its algebra and distance along the road.

A :class:`RoadProfile` gives the road elevation ``y(s)`` (m, upward) at the
distance ``s`` (m) along the path of a tire, and its slope ``dy/ds``.  Driven at
a speed ``v`` it becomes the time signal ``y(t) = y(s(t))`` with rate
``y'(t) = (dy/ds)(s(t)) v(t)``; :func:`suspension_ss.simulate` uses both, so the
tire damper's share of the tire force comes from the exact derivative of the
road the solver sees, never from a finite difference of samples.

This module holds the base class, :func:`distance_travelled`, and the
combinators: sums ``p + q`` and differences ``p - q`` (:class:`SumProfile`),
scaling ``2 * p``, ``-p`` and ``p / 2`` by a finite real factor
(:class:`ScaledProfile`), shifts :meth:`RoadProfile.shifted`
(:class:`ShiftedProfile`) and :func:`sequence`.  The
profiles themselves are in :mod:`suspension_ss.roads.obstacles` (bumps, steps,
the paper's road), :mod:`suspension_ss.roads.data` (sampled data and Python
callables) and :mod:`suspension_ss.roads.iso8608` (random roads).

A constant is not a road: ``p + 0.01`` raises :class:`ParameterTypeError` (a
road raised everywhere would meet the car, at rest on level ground at ``s = 0``,
as a step; use :class:`~suspension_ss.roads.Step` or
:class:`~suspension_ss.roads.Ramp`), as does any operand that is not a road or,
for ``*`` and ``/``, a finite real number.

Profiles are frozen dataclasses; they are evaluated vectorised on numpy arrays.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

import numpy as np

from .._checks import call_user, positive, real_array
from .._quantity import magnitude
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..units import to_si

__all__ = [
    "RoadProfile",
    "ScaledProfile",
    "ShiftedProfile",
    "SumProfile",
    "distance_travelled",
    "sequence",
]


def _length(value, name, *, allow_zero=False, signed=False) -> float:
    if signed:
        return to_si(value, "length", name)
    return positive(value, "length", name, allow_zero=allow_zero)


def _distance_array(distance) -> np.ndarray:
    distance = magnitude(distance, "m", "distance", "length")
    return np.asarray(real_array(distance, "distance"), dtype=float)


class RoadProfile:
    """Base class of road profiles: ``elevation(s)`` and ``slope(s)`` in SI units.

    Subclasses implement :meth:`_elevation` and :meth:`_slope` on float arrays.
    At a kink (a slope discontinuity) :meth:`slope` returns the mean of the left
    and right slopes, the value a Fourier series converges to; at a jump in
    elevation (:class:`~suspension_ss.roads.Step`, :class:`~suspension_ss.roads.Pothole` edges) the slope ignores the Dirac
    impulse of the true derivative.

    Profiles combine exactly, slope included: ``p + q``, ``p - q``, ``k * p``,
    ``p * k``, ``p / k`` and ``-p`` for another profile ``q`` and a finite real
    ``k``.  Any other operand raises :class:`ParameterTypeError` naming it, a
    constant included (``p + 0.01`` would be a step at the start: use
    :class:`~suspension_ss.roads.Step`), and a non-finite ``k`` or ``p / 0``
    raises :class:`InvalidParameterError`.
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
        ParameterTypeError
            If the profile returns complex or non-numeric values.
        """
        s = _distance_array(distance)
        with np.errstate(all="ignore"):  # an overflow shows as inf or NaN, refused by _checked
            values = self._elevation(s)
        return _checked(values, s, self, "elevation")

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
        with np.errstate(all="ignore"):  # as in elevation
            values = self._slope(s)
        return _checked(values, s, self, "slope")

    __call__ = elevation

    @property
    def shortest_wavelength(self) -> float | None:
        """The shortest wavelength (m) the profile carries, or None where it has no such scale.

        A solver sees the road through its samples ``v dt`` apart, linear between
        them: a wavelength ``lambda`` is then passed with the error
        ``1 - sinc^2(v dt / lambda)`` (3.2 % at ``v dt = lambda / 10``), and one
        shorter than two samples is aliased or skipped altogether.
        :func:`~suspension_ss.simulate` checks ``v dt`` against this value.  A
        bump of length ``L`` counts as the wavelength ``2 L`` of its half sine, a
        cosine bump or pothole as ``L``; a step or a callable has no scale (None).
        """
        return None

    def _elevation(self, s: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _slope(self, s: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    # ------------------------------------------------------------ algebra
    #: numpy defers to the reflected operators below (``np.float64(2) * p``, ``array + p``).
    __array_ufunc__ = None

    def __add__(self, other) -> RoadProfile:
        return SumProfile((self, _profile_operand(other, "+")))

    def __radd__(self, other) -> RoadProfile:
        if isinstance(other, (int, float)) and not isinstance(other, bool) and other == 0:  # sum([...]) starts from 0
            return self
        return SumProfile((_profile_operand(other, "+"), self))

    def __sub__(self, other) -> RoadProfile:
        return SumProfile((self, ScaledProfile(_profile_operand(other, "-"), -1.0)))

    def __rsub__(self, other) -> RoadProfile:
        return SumProfile((_profile_operand(other, "-"), ScaledProfile(self, -1.0)))

    def __mul__(self, factor) -> RoadProfile:
        return ScaledProfile(self, _factor(factor, "factor", "*"))

    __rmul__ = __mul__

    def __truediv__(self, divisor) -> RoadProfile:
        value = _factor(divisor, "divisor", "/")
        if value == 0:
            raise InvalidParameterError(f"divisor={divisor!r}: a road profile cannot be divided by zero")
        return ScaledProfile(self, _factor(1.0 / value, "divisor", "/"))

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

        Raises
        ------
        UnitError
            If *t* is a quantity that is not a time.
        """
        t = np.asarray(real_array(magnitude(t, "s", "t", "time"), "t"), float)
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
        If the speed is zero, negative or not finite anywhere, or a speed profile
        returns the wrong shape.
    ParameterTypeError
        If *t* is not real numbers (complex times included), or a speed profile
        returns complex or non-numeric values.
    """
    t = np.asarray(real_array(magnitude(t, "s", "t", "time"), "t"), float)
    if callable(speed) and not isinstance(speed, str):
        refine = 8
        t0 = min(0.0, float(t[0]))
        grid = np.unique(np.concatenate([[t0, 0.0], t]))
        frac = np.arange(refine) / refine
        fine = np.append((grid[:-1, None] + np.diff(grid)[:, None] * frac).ravel(), grid[-1])
        raw = np.asarray(call_user(speed, fine, "speed callable"))
        if np.iscomplexobj(raw) or raw.dtype.kind not in "biuf":
            raise ParameterTypeError(
                f"speed(t) returned {describe(raw)} ({raw.dtype}): a speed profile must return real speeds in m/s"
            )
        if raw.shape not in ((), fine.shape):
            raise InvalidParameterError(
                f"speed(t) returned shape {raw.shape} for times of shape {fine.shape}: a speed profile must "
                "be vectorised, returning one speed (m/s) per time"
            )
        vf = np.broadcast_to(raw.astype(float), fine.shape)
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


def _profile_operand(other, op: str) -> RoadProfile:
    """*other* as the second road of ``p + q`` or ``p - q``, or a typed error naming the operand."""
    if isinstance(other, RoadProfile):
        return other
    if isinstance(other, (numbers.Number, np.generic)) and not isinstance(other, (bool, np.bool_)):
        raise ParameterTypeError(
            f"operand {describe(other)} of road {op}: a constant added to a road raises it everywhere, which "
            "the car meets as a step at the start; add a Step(height, at=...) or Ramp profile instead"
        )
    raise ParameterTypeError(
        f"operand {describe(other)} ({type(other).__name__}) of road {op}: roads add to and subtract "
        "from other RoadProfiles only"
    )


def _profile_field(profile) -> None:
    if not isinstance(profile, RoadProfile):
        raise ParameterTypeError(f"profile={describe(profile)}: expected a RoadProfile")


def _factor(value, name: str, op: str) -> float:
    """A finite real scale factor of a road, or a typed error naming the operand."""
    if isinstance(value, np.generic) and value.shape == () and not isinstance(value, np.complexfloating):
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterTypeError(
            f"operand {describe(value)} ({type(value).__name__}) of road {op}: a road scales by a real "
            "number only (a dimensionless factor)"
        )
    try:
        out = float(value)
    except OverflowError:
        out = math.inf
    if not math.isfinite(out):
        raise InvalidParameterError(f"{name}={describe(value)} of road {op}: a road's scale factor must be finite")
    return out


def _checked(values, s: np.ndarray, profile, what: str) -> np.ndarray:
    raw = np.asarray(values)
    if np.iscomplexobj(raw) or raw.dtype.kind not in "biuf":
        raise ParameterTypeError(
            f"road {describe(profile)} returned {what} {describe(raw)} of type {raw.dtype}: "
            f"a road callable must return real {what}s (m, or m/m for a slope) as floats"
        )
    arr = raw.astype(float)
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
            f"every {what} must be finite"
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


# ----------------------------------------------------------------- combinators
@dataclass(frozen=True)
class SumProfile(RoadProfile):
    """The sum of several profiles (superposed obstacles); also made by ``p + q``.

    Parameters
    ----------
    profiles : tuple of RoadProfile
        The terms, at least one.

    Raises
    ------
    ParameterTypeError
        If a term is not a :class:`RoadProfile`.
    InvalidParameterError
        If there is none.
    """

    profiles: tuple

    def __post_init__(self):
        if isinstance(self.profiles, (str, bytes)) or not isinstance(self.profiles, (tuple, list)):
            raise ParameterTypeError(f"profiles={describe(self.profiles)}: expected a tuple of RoadProfiles")
        for i, p in enumerate(self.profiles):
            if not isinstance(p, RoadProfile):
                raise ParameterTypeError(f"profiles[{i}]={describe(p)}: expected a RoadProfile")
        if not self.profiles:
            raise InvalidParameterError("profiles is empty: a sum needs at least one RoadProfile")
        object.__setattr__(self, "profiles", tuple(self.profiles))

    @property
    def shortest_wavelength(self) -> float | None:
        """The shortest of the terms' (None if none has one)."""
        scales = [p.shortest_wavelength for p in self.profiles if p.shortest_wavelength is not None]
        return min(scales) if scales else None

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
        The factor, a finite real number.

    Raises
    ------
    ParameterTypeError
        For a *profile* that is not a :class:`RoadProfile` or a factor that is
        not a real number (complex included).
    InvalidParameterError
        For a non-finite factor.
    """

    profile: RoadProfile
    factor: float

    def __post_init__(self):
        _profile_field(self.profile)
        object.__setattr__(self, "factor", _factor(self.factor, "factor", "*"))

    @property
    def shortest_wavelength(self) -> float | None:
        """That of the profile scaled."""
        return self.profile.shortest_wavelength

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
    offset : float or quantity
        Distance (m); see :meth:`RoadProfile.shifted`.

    Raises
    ------
    ParameterTypeError
        For a *profile* that is not a :class:`RoadProfile`.
    InvalidParameterError, UnitError
        For an offset that is not a finite length.
    """

    profile: RoadProfile
    offset: float

    def __post_init__(self):
        _profile_field(self.profile)
        object.__setattr__(self, "offset", _length(self.offset, "offset", signed=True))

    @property
    def shortest_wavelength(self) -> float | None:
        """That of the profile shifted."""
        return self.profile.shortest_wavelength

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
    >>> from suspension_ss.roads import CosineBump, Pothole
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
