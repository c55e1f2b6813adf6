"""Reproducible ISO 8608 random road profiles (classes A-H).

ISO 8608 gives the one-sided displacement PSD of a road as

.. math::

    G_d(n) = G_d(n_0) (n / n_0)^{-w}, \\qquad n_0 = 0.1 \\text{ cycles/m}, \\; w = 2,

with ``n`` the spatial frequency in cycles/m.  The geometric-mean levels
``G_d(n_0)`` per class, in 1e-6 m^3, are A 16, B 64, C 256, D 1024, E 4096,
F 16384, G 65536, H 262144 (:data:`CLASSES`).  These are at ``n0 = 0.1
cycles/m``; tables quoted at ``Omega_0 = 1 rad/m`` use other numbers, and
mixing the two is a 16x error.  Driven at speed ``v`` the road's time-domain PSD
is ``G_d(f) = G_d(n = f/v) / v``.

A profile is synthesised as a sum of harmonics (Shinozuka's spectral
representation) with exactly the class's power in each band:

.. math::

    y(s) = \\sum_k \\sqrt{2 G_d(n_k) \\Delta n} \\cos(2 \\pi n_k s + \\varphi_k),
    \\qquad n_k = k \\Delta n, \\; \\Delta n = 1 / L,

for ``n_min <= n_k <= n_max`` and independent uniform phases ``phi_k`` drawn from
a seeded generator.  It is periodic with period ``L``, evaluated exactly at any
distance, and its exact slope is the term-by-term derivative.

Each line carries the power ``G_d(n_k) / L`` of a band ``1/L`` wide (a
rectangle-rule sum of the PSD), and the lines start at the first multiple of
``1/L`` at or above ``n_min``, ``ceil(n_min L) / L``, so the realised band,
:attr:`ISO8608Road.realised_band`, can start well above ``n_min``: for
the default ``L = 200`` m it is 0.015 .. 2.83 cycles/m, not 0.011 .. 2.83, and
:attr:`ISO8608Road.variance` (2.01e-4 m^2 for class C) is 13 % less than the
PSD's integral over the nominal band, :attr:`ISO8608Road.band_variance`
(``G_d(n0) n0^2 (1/n_min - 1/n_max)`` = 2.32e-4 m^2).  A road of
``L >= 1 / (n_min * 0.01)`` ~ 9 km realises the nominal variance within ~1 %.
:func:`~suspension_ss.spectral_response` integrates the PSD over the nominal
band.
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from .._checks import positive, real_array, seed as check_seed
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..units import to_si
from .base import RoadProfile, _length

__all__ = ["CLASSES", "N0", "ISO8608Road", "iso8608_psd", "iso8608_time_psd", "WAVINESS_MAX", "MAX_HARMONICS"]

#: Reference spatial frequency n0 (cycles/m).
N0 = 0.1

#: Geometric-mean displacement PSD G_d(n0) of each class (m^3), at n0 = 0.1 cycles/m.
CLASSES = MappingProxyType({c: 16e-6 * 4**i for i, c in enumerate("ABCDEFGH")})

#: Elements of the harmonic sum evaluated at once (memory bound of an evaluation chunk).
_CHUNK = 2_000_000

#: Accepted range of the waviness ``w``, ``0 < w <= WAVINESS_MAX``.  ISO 8608 fixes
#: ``w = 2``; measured roads fit ``w`` between about 1.5 and 3.5 (two-slope fits
#: included).  ``w <= 0`` is not a road (the PSD would grow with frequency), and
#: at ``w = -50`` the synthesised road was 1e34 m high; ``w = 5`` already gives the
#: longest wave 1.6e5 times the power density at ``n0``.
WAVINESS_MAX = 5.0

#: Most harmonics a road synthesises (``length * (n_max - n_min)``): 1e6 harmonics
#: hold 24 MB and cover 350 km of road over ISO 8608's band.
MAX_HARMONICS = 1_000_000


def _level(road_class) -> float:
    if isinstance(road_class, str):
        key = road_class.strip().upper()
        if key not in CLASSES:
            raise InvalidParameterError(
                f"road_class={road_class!r}: expected one of {list(CLASSES)} or a level G_d(n0) in m^3"
            )
        return CLASSES[key]
    if isinstance(road_class, bool) or not isinstance(road_class, numbers.Real):
        raise ParameterTypeError(
            f"road_class={describe(road_class)}: expected a class letter 'A'-'H' or a level G_d(n0) in m^3"
        )
    try:
        value = float(road_class)
    except OverflowError:  # an int beyond the float range
        value = np.inf
    if not np.isfinite(value) or value <= 0:
        raise InvalidParameterError(
            f"road_class={describe(road_class)}: a PSD level G_d(n0) must be positive and finite (m^3)"
        )
    return value


def _waviness(value) -> float:
    """The PSD exponent ``w``, checked to lie in ``(0, WAVINESS_MAX]``."""
    w = to_si(value, "dimensionless", "waviness")
    if not 0 < w <= WAVINESS_MAX:
        raise InvalidParameterError(
            f"waviness={w:g}: expected 0 < w <= {WAVINESS_MAX:g} (ISO 8608 uses w = 2; measured "
            "roads lie between about 1.5 and 3.5)"
        )
    return w


def _frequencies(values, name: str, unit: str) -> np.ndarray:
    """Positive, finite, real frequencies as a float array (the PSD is defined for ``n > 0`` only)."""
    arr = np.asarray(real_array(values, name), float)
    if np.any(arr <= 0):
        raise InvalidParameterError(
            f"{name} contains {arr[arr <= 0].ravel()[0]:g} {unit}: the ISO 8608 PSD is defined for positive "
            "frequencies only (it is infinite at 0)"
        )
    return arr


def iso8608_psd(n, road_class="C", waviness: float = 2.0) -> np.ndarray:
    """ISO 8608 displacement PSD ``G_d(n) = G_d(n0) (n/n0)^-w`` (m^3) at spatial frequencies *n*.

    Parameters
    ----------
    n : array_like
        Spatial frequencies (cycles/m), positive.
    road_class : str or float
        ``"A"`` ... ``"H"`` (the geometric-mean level of :data:`CLASSES`) or ``G_d(n0)`` in m^3.
    waviness : float
        The exponent ``w`` (2 in ISO 8608), ``0 < w <= 5``.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    InvalidParameterError
        For a non-positive or non-finite frequency, a bad class or level, or a
        waviness outside ``(0, 5]``.
    ParameterTypeError
        For complex or non-numeric frequencies.

    Examples
    --------
    >>> float(iso8608_psd(0.1, "C")), float(iso8608_psd(1.0, "A"))
    (0.000256, 1.6e-07)
    """
    return _level(road_class) * (_frequencies(n, "n", "cycles/m") / N0) ** (-_waviness(waviness))


def iso8608_time_psd(f, speed, road_class="C", waviness: float = 2.0) -> np.ndarray:
    """Time-domain PSD ``G_d(f) = G_d(f / v) / v`` (m^2/Hz) of the road driven at *speed*.

    Parameters
    ----------
    f : array_like
        Temporal frequencies (Hz), positive.
    speed : float, quantity or str
        Vehicle speed (m/s or with units).
    road_class : str or float
        As for :func:`iso8608_psd`.
    waviness : float
        As for :func:`iso8608_psd`.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    InvalidParameterError, ParameterTypeError, UnitError
        As for :func:`iso8608_psd`, naming ``f``, and for a bad speed.
    """
    v = positive(speed, "speed", "speed")
    return iso8608_psd(_frequencies(f, "f", "Hz") / v, road_class, waviness) / v


@dataclass(frozen=True, eq=False)
class ISO8608Road(RoadProfile):
    """A random road of an ISO 8608 class, reproducible from a seed.

    Parameters
    ----------
    road_class : str or float
        ``"A"`` (very good) ... ``"H"`` (very poor), or a level ``G_d(n0)`` in m^3.
    length : float or quantity
        Period ``L`` of the synthesised road (m), default 200 m; it also sets the
        frequency spacing ``1/L``.  Longer roads repeat after ``L``.
    seed : int, numpy.random.Generator or None
        The phases' source: the same integer gives the same road.  ``None`` draws
        fresh entropy (not reproducible).
    n_min, n_max : float
        Nominal band of spatial frequencies (cycles/m); default ISO 8608's
        0.011 to 2.83.  The harmonics synthesised are the multiples of ``1/L``
        inside it, so the band actually realised, :attr:`realised_band`, starts
        at ``ceil(n_min L) / L``: for the default 200 m road 0.015 cycles/m,
        which leaves out the longest (most powerful) waves: the realised
        :attr:`variance` is then 13 % below :attr:`band_variance`, the PSD's
        integral over ``n_min .. n_max`` (2.01e-4 vs 2.32e-4 m^2 for class C).
        Lengthen the road to close the gap.
    waviness : float
        PSD exponent ``w`` (2 in ISO 8608), ``0 < w <= 5`` (``WAVINESS_MAX``).

    Raises
    ------
    InvalidParameterError
        For an unknown class or a non-positive level, a non-positive length, a
        band that is not ``0 < n_min < n_max`` or holds no harmonic or more than
        ``MAX_HARMONICS`` (1e6), a waviness outside ``(0, 5]``, a negative seed, or
        a road whose amplitudes overflow.
    ParameterTypeError
        For a seed that is not an int, a Generator or None, or a value of the
        wrong type.
    UnitError
        For a quantity of the wrong dimension (a length in seconds, say).

    Attributes
    ----------
    level : float
        ``G_d(n0)`` in m^3.
    frequencies, amplitudes, phases : numpy.ndarray
        The harmonics ``n_k`` (cycles/m), ``sqrt(2 G_d(n_k)/L)`` (m) and ``phi_k`` (rad).

    Examples
    --------
    >>> road = ISO8608Road("C", seed=1)
    >>> bool(np.allclose(road.elevation([0.0, 3.0]), ISO8608Road("C", seed=1).elevation([0.0, 3.0])))
    True
    """

    road_class: Any = "C"
    length: Any = 200.0
    seed: Any = None
    n_min: float = 0.011
    n_max: float = 2.83
    waviness: float = 2.0
    level: float = field(init=False)
    frequencies: np.ndarray = field(init=False, repr=False)
    amplitudes: np.ndarray = field(init=False, repr=False)
    phases: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        set_ = object.__setattr__
        level = _level(self.road_class)
        length = _length(self.length, "length")
        n_min = to_si(self.n_min, "spatial frequency", "n_min")
        n_max = to_si(self.n_max, "spatial frequency", "n_max")
        waviness = _waviness(self.waviness)
        if not 0 < n_min < n_max:
            raise InvalidParameterError(
                f"n_min={n_min:g}, n_max={n_max:g}: expected 0 < n_min < n_max (cycles/m)"
            )
        if (n_max - n_min) * length > MAX_HARMONICS:
            raise InvalidParameterError(
                f"length={length:g} m with n_min={n_min:g} to n_max={n_max:g} cycles/m needs "
                f"{(n_max - n_min) * length:.3g} harmonics, more than {MAX_HARMONICS:g}: shorten the road "
                "(it repeats after length) or narrow the band"
            )
        k = np.arange(np.ceil(n_min * length), np.floor(n_max * length) + 1)
        if k.size == 0:
            raise InvalidParameterError(
                f"length={length:g} m holds no harmonic between n_min={n_min:g} and n_max={n_max:g} cycles/m: "
                "make the road longer"
            )
        seed = check_seed(self.seed, "seed", generator=True)
        rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
        n = k / length
        with np.errstate(over="ignore"):
            amp = np.sqrt(2.0 * level * (n / N0) ** (-waviness) / length)
        if not np.all(np.isfinite(amp)):
            raise InvalidParameterError(
                f"road_class={describe(self.road_class)} (level {level:g} m^3) with waviness={waviness:g}: "
                "the harmonics' amplitudes overflow a float; give a class 'A'-'H' or a physical level"
            )
        phases = rng.uniform(0.0, 2.0 * np.pi, n.size)
        for name, value in (("level", level), ("length", length), ("n_min", n_min), ("n_max", n_max),
                            ("waviness", waviness),
                            ("frequencies", n), ("amplitudes", amp), ("phases", phases)):
            if isinstance(value, np.ndarray):
                value.setflags(write=False)
            set_(self, name, value)

    @property
    def variance(self) -> float:
        """``sum A_k^2 / 2`` (m^2): the realised profile's mean square over one period.

        The power of the harmonics actually synthesised, ``sum G_d(n_k) / L``
        over :attr:`realised_band`; not the PSD's integral over the nominal band
        ``n_min .. n_max`` (:attr:`band_variance`), which it undershoots when the
        first harmonic ``ceil(n_min L) / L`` lies above ``n_min`` (13 % for class C
        at the default ``L = 200`` m).
        """
        return float(np.sum(self.amplitudes**2) / 2)

    @property
    def realised_band(self) -> tuple[float, float]:
        """``(n_1, n_K)``: the lowest and highest harmonic synthesised (cycles/m).

        ``ceil(n_min L) / L`` and ``floor(n_max L) / L``: the band the profile
        actually holds, inside the nominal ``(n_min, n_max)`` (0.015 .. 2.83
        for the default 200 m road, against the nominal 0.011 .. 2.83).
        """
        return float(self.frequencies[0]), float(self.frequencies[-1])

    @property
    def band_variance(self) -> float:
        """``integral G_d(n) dn`` over the nominal band ``n_min .. n_max`` (m^2), in closed form.

        ``G_d(n0) n0^w (n_max^(1-w) - n_min^(1-w)) / (1 - w)``, or
        ``G_d(n0) n0 ln(n_max / n_min)`` for ``w = 1``; for ISO 8608's ``w = 2``
        ``G_d(n0) n0^2 (1/n_min - 1/n_max)``.  The mean square the PSD promises
        over the band; compare :attr:`variance`, the synthesised profile's.
        """
        w, lo, hi = self.waviness, self.n_min, self.n_max
        if w == 1.0:
            return float(self.level * N0 * np.log(hi / lo))
        return float(self.level * N0**w * (hi ** (1.0 - w) - lo ** (1.0 - w)) / (1.0 - w))

    def _sum(self, s, derivative):
        flat = s.ravel()
        out = np.empty_like(flat)
        w = 2 * np.pi * self.frequencies
        step = max(1, _CHUNK // max(1, w.size))
        for i in range(0, flat.size, step):
            arg = np.outer(flat[i:i + step], w) + self.phases
            if derivative:
                out[i:i + step] = -(np.sin(arg) * (self.amplitudes * w)).sum(axis=1)
            else:
                out[i:i + step] = (np.cos(arg) * self.amplitudes).sum(axis=1)
        return out.reshape(s.shape)

    @property
    def shortest_wavelength(self) -> float:
        """``1 / n_max`` of the harmonics synthesised (m)."""
        return 1.0 / float(np.max(self.frequencies))

    def _elevation(self, s):
        return self._sum(s, derivative=False)

    def _slope(self, s):
        return self._sum(s, derivative=True)
