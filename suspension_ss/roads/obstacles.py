"""Deterministic road profiles: the paper's bump train and single obstacles.

Lengths accept SI floats, pint quantities or strings such as ``"10 ft"``:

* :class:`SineBumpTrain` and :func:`paper_road`: the paper's windowed sin^11 bumps;
* :class:`HalfSineBump`, :class:`CosineBump`, :class:`Log`, :class:`Pothole`:
  single obstacles;
* :class:`Step` (a kerb), :class:`Ramp`, :class:`SineWave`, :class:`Flat`.

Combine them with ``p + q``, ``2 * p``, :meth:`~suspension_ss.roads.RoadProfile.shifted`
and :func:`~suspension_ss.roads.sequence` (:mod:`suspension_ss.roads.base`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._checks import positive
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..units import to_si
from .base import RoadProfile, _at_kinks, _length, _window

__all__ = [
    "CosineBump",
    "Flat",
    "HalfSineBump",
    "Log",
    "Pothole",
    "Ramp",
    "SineBumpTrain",
    "SineWave",
    "Step",
    "paper_road",
]


#: The largest exponent of :class:`SineBumpTrain`.
MAX_POWER = 1000


def _flag(value, name: str) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise ParameterTypeError(f"{name}={describe(value)}: expected True or False")
    return bool(value)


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
        Exponent (the paper uses 11); a positive integer up to ``MAX_POWER`` (1000).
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
            raise InvalidParameterError(f"power={describe(self.power)}: expected a positive integer exponent")
        if self.power > MAX_POWER:
            raise InvalidParameterError(
                f"power={describe(self.power)}: expected at most {MAX_POWER} (the paper uses 11; a sin^p bump "
                f"narrows as 1/sqrt(p), to about 2 % of the period at p = {MAX_POWER})"
            )
        set_(self, "power", int(self.power))
        if self.length is not None:
            set_(self, "length", _length(self.length, "length"))
        set_(self, "start", _length(self.start, "start", signed=True))

    @property
    def shortest_wavelength(self) -> float:
        """Twice the bumps' width at half height, ``2 period (1 - (2/pi) asin(2^(-1/power)))`` (m)."""
        return 2 * self.period * (1 - 2 / np.pi * math.asin(0.5 ** (1 / self.power)))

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
class _Feature(RoadProfile):
    """A feature of signed *height* over a positive *length* from *start* (shared fields)."""

    height: Any
    length: Any
    start: Any = 0.0

    def __post_init__(self):
        object.__setattr__(self, "height", _length(self.height, "height", signed=True))
        object.__setattr__(self, "length", _length(self.length, "length"))
        object.__setattr__(self, "start", _length(self.start, "start", signed=True))


@dataclass(frozen=True)
class HalfSineBump(_Feature):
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

    @property
    def shortest_wavelength(self) -> float:
        """The half sine's wavelength, ``2 length`` (m)."""
        return 2 * self.length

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
class CosineBump(_Feature):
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

    @property
    def shortest_wavelength(self) -> float:
        """The cosine's wavelength, ``length`` (m)."""
        return self.length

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
class Ramp(_Feature):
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

    @property
    def shortest_wavelength(self) -> float:
        """``2 length`` (m): the ramp as half a period of a triangle wave."""
        return 2 * self.length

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
    ``y = R + sqrt(...)`` and the profile has vertical faces of height ``R``.
    The slope returned is the arc's exact ``-u / sqrt(R^2 - u^2)``, which grows
    without bound (as ``1/sqrt(R - |u|)``) toward the faces, so a tire damper's
    force spikes there; like :class:`Step`, the jump at a face itself carries no
    impulse in the slope.  A real tire envelops the log; this point-follower
    model is the worst case.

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
        object.__setattr__(self, "base", _flag(self.base, "base"))

    @property
    def shortest_wavelength(self) -> float:
        """The log's diameter (m)."""
        return self.diameter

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
        object.__setattr__(self, "rounded", _flag(self.rounded, "rounded"))

    @property
    def shortest_wavelength(self) -> float:
        """The pothole's length (m)."""
        return self.length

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

    @property
    def shortest_wavelength(self) -> float:
        """The wavelength (m)."""
        return self.wavelength

    def _elevation(self, s):
        return self.amplitude * np.sin(2 * np.pi * s / self.wavelength + self.phase)

    def _slope(self, s):
        k = 2 * np.pi / self.wavelength
        return self.amplitude * k * np.cos(k * s + self.phase)
