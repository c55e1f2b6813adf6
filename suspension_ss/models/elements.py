"""Nonlinear suspension elements: bump stops, top-out stops, measured damper and spring curves.

Each element is a frozen dataclass, converted to SI and checked once, at construction
(units at the boundary: ``"1 in"``, ``"2000 lbf/in"``); it knows nothing of where it sits.
A vehicle's ``with_limits(...)`` or :meth:`~suspension_ss.NonlinearSystem.from_system` places
it on a **relative coordinate** ``delta`` (the suspension travel, body minus wheel, extension
positive, measured from static equilibrium; or any two degrees of freedom, or one and ground,
through :meth:`~BumpStop.between`).

* :class:`BumpStop` engages when ``delta < -clearance`` (bump), :class:`TopOut` when
  ``delta > +clearance`` (rebound).  Penetration ``p >= 0``, force ``k p + c p'`` pushing out of the
  penetration, never pulling (a damped stop lets go when its force reaches zero).  Optionally a
  progressive force-penetration *table* in place of the linear rate ``k``.
* :class:`DamperCurve`: the force resisting the extension rate ``delta'`` (rebound positive), a
  measured table interpolated by PCHIP (see below); it **replaces** the linear damper on its
  coordinate.
* :class:`SpringCurve`: the spring's force against its compression from its free length, PCHIP;
  it replaces the linear spring, keeping the static equilibrium (its static compression is where
  the curve carries the static load the linear spring carried).

The interpolation law of every table is the monotone piecewise-cubic Hermite interpolant (PCHIP,
Fritsch and Carlson 1980, :class:`scipy.interpolate.PchipInterpolator`): continuous with a
continuous slope (so the stiff integrator meets no kink inside the table), monotone between the
points and exact for a linear table (a linear table's PCHIP slopes are the table's own slope, so the
interpolant is that line to round-off).  Outside the table, ``extrapolate="linear"`` (default)
continues the end point's value with the PCHIP end slope (the slope of the table's last secant for a
table of two points), and ``extrapolate="refuse"`` makes the simulation raise
:class:`~suspension_ss.InvalidParameterError` naming the value met outside the table.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
from scipy.interpolate import PchipInterpolator
from scipy.optimize import brentq

from .. import _checks
from .._quantity import magnitude
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..units import to_si
from .roles import Role, as_role

__all__ = ["BumpStop", "TopOut", "DamperCurve", "SpringCurve", "Mount", "Table", "EXTRAPOLATIONS",
           "PAPER_TOP_OUT_CLEARANCE", "COORDINATES"]

#: What a table does outside its points: continue linearly with the end slope, or refuse.
EXTRAPOLATIONS = ("linear", "refuse")

#: The car coordinates a stop may bound, by role: the suspension travel or the shock's extension.
COORDINATES = (Role.TRAVEL, Role.STROKE)

#: The paper car's shock extension limit: the maximum-extension line of Figure 9 at 2 in above the
#: static shock extension (the line ``0.75 ft + 2 in`` over the chassis at ``0.75 ft``), on the
#: ``stroke`` coordinate (the shock's extension along its axis, ``(l1/l2) cos(theta) (x_body - x_wheel)``).
PAPER_TOP_OUT_CLEARANCE = 2 * 0.0254


def _array(value, name: str, unit: str, dimension: str) -> np.ndarray:
    arr = _checks.real_array(magnitude(value, unit, name, dimension), name, ndim=1)
    return arr


@dataclass(frozen=True, eq=False)
class Table:
    """A monotone table ``y(x)``, interpolated by PCHIP, extrapolated linearly or refused.

    Parameters
    ----------
    x, y : numpy.ndarray
        The points (SI), ``x`` strictly increasing, ``y`` non-decreasing, at least two.
    extrapolate : {"linear", "refuse"}
        Outside ``[x[0], x[-1]]``: the end value continued with the end slope, or an error.
    what : str
        The quantity ``x`` is, with its unit, for the message of a refused value.
    owner : str
        The element's name, for that message.
    """

    x: np.ndarray
    y: np.ndarray
    extrapolate: str = "linear"
    what: str = "x"
    owner: str = "table"
    _pchip: Any = field(init=False, repr=False, default=None)
    _slopes: tuple[float, float] = field(init=False, repr=False, default=(0.0, 0.0))
    _bounds: tuple[float, float] = field(init=False, repr=False, default=(0.0, 0.0))

    def __post_init__(self) -> None:
        pchip = PchipInterpolator(self.x, self.y, extrapolate=False)
        d = pchip.derivative()
        object.__setattr__(self, "_pchip", pchip)
        object.__setattr__(self, "_bounds", (float(self.x[0]), float(self.x[-1])))
        object.__setattr__(self, "_slopes", (float(d(self.x[0])), float(d(self.x[-1]))))

    def __call__(self, x):
        """The table's value at *x* (array or float), PCHIP inside, linear or refused outside.

        Parameters
        ----------
        x : float or numpy.ndarray

        Returns
        -------
        float or numpy.ndarray
        """
        lo, hi = self._bounds
        if isinstance(x, float) and lo <= x <= hi:  # the integrators' scalar calls, inside the table
            return float(self._pchip(x))
        x = np.asarray(x, dtype=float)
        inside = np.clip(x, lo, hi)
        out = self._pchip(inside)
        below, above = x < lo, x > hi
        if np.any(below) or np.any(above):
            if self.extrapolate == "refuse":
                bad = float(x[below][0] if np.any(below) else x[above][0])
                raise InvalidParameterError(
                    f"{self.owner}: the simulation met {self.what}={bad:.6g}, outside the table "
                    f"[{lo:.6g}, {hi:.6g}] (extrapolate='refuse'); extend the table, or pass "
                    "extrapolate='linear' to continue it with its end slopes"
                )
            out = np.where(below, self.y[0] + self._slopes[0] * (x - lo), out)
            out = np.where(above, self.y[-1] + self._slopes[1] * (x - hi), out)
        return out if out.ndim else float(out)

    def slope(self, x) -> np.ndarray:
        """The table's slope ``dy/dx`` at *x* (the end slopes outside).

        Parameters
        ----------
        x : float or numpy.ndarray

        Returns
        -------
        numpy.ndarray
        """
        x = np.asarray(x, dtype=float)
        d = self._pchip.derivative()(np.clip(x, self.x[0], self.x[-1]))
        d = np.where(x < self.x[0], self._slopes[0], d)
        return np.where(x > self.x[-1], self._slopes[1], d)


def _table(x, y, *, names: tuple[str, str], units: tuple[str, str], dims: tuple[str, str], owner: str,
           extrapolate, increasing: str) -> Table:
    """Both columns converted and checked: same length >= 2, finite, x strictly increasing, y monotone."""
    if not isinstance(extrapolate, str) or extrapolate not in EXTRAPOLATIONS:
        raise InvalidParameterError(
            f"extrapolate={describe(extrapolate)}: expected one of {list(EXTRAPOLATIONS)} (what the table does "
            "outside its points: continue with its end slopes, or refuse)"
        )
    xs = _array(x, names[0], units[0], dims[0])
    ys = _array(y, names[1], units[1], dims[1])
    if xs.shape != ys.shape:
        raise InvalidParameterError(
            f"{names[0]} has {xs.size} points and {names[1]} {ys.size}: give one {names[1]} per {names[0]} point"
        )
    if xs.size < 2:
        raise InvalidParameterError(f"{names[0]} has {xs.size} point(s): a table needs at least two")
    steps = np.diff(xs)
    if np.any(steps <= 0):
        i = int(np.argmax(steps <= 0))
        raise InvalidParameterError(
            f"{names[0]} is not strictly increasing: {names[0]}[{i}]={xs[i]:g} then {names[0]}[{i + 1}]={xs[i + 1]:g}; "
            "sort the table and remove repeated points"
        )
    rises = np.diff(ys)
    if np.any(rises < 0):
        i = int(np.argmax(rises < 0))
        raise InvalidParameterError(
            f"{names[1]} is not monotonic: {names[1]}[{i}]={ys[i]:g} then {names[1]}[{i + 1}]={ys[i + 1]:g} "
            f"while {names[0]} increases; {increasing}"
        )
    return Table(xs, ys, extrapolate, f"{names[0][:-1] if names[0].endswith('s') else names[0]} ({units[0]})",
                 owner)


@dataclass(frozen=True, eq=False)
class Mount:
    """Where an element sits: a relative coordinate of a :class:`~suspension_ss.MechanicalSystem`.

    Built by an element's :meth:`BumpStop.between` or :meth:`BumpStop.on`; read by
    :meth:`~suspension_ss.NonlinearSystem.from_system`.

    Parameters
    ----------
    element : BumpStop, TopOut, DamperCurve or SpringCurve
        The element.
    dofs : (str, str or None) or None
        ``(a, b)``: the coordinate is ``x_a - x_b`` (``b`` ``None``: ``x_a``, against ground).
    output : str or None
        Or a displacement output of the system (e.g. ``"suspension_travel"``): the coordinate is that
        output's displacement and road rows (``dofs`` then ``None``).
    name : str or None
        The element's force output (default: ``bump_stop_force``, ``top_out_force``, ``damper_force``,
        ``spring_force``, with ``_<location>`` for a located one).
    location : str or None
        The axle or corner (``"front"``, ...), or ``None``.
    replaces : float or quantity or None
        For a :class:`DamperCurve` (N s/m) or :class:`SpringCurve` (N/m): the linear rate on the same
        coordinate that the curve replaces (the linear model's own damper or spring); default 0 (the
        curve acts on top of the linear model).
    """

    element: Any
    dofs: tuple | None = None
    output: str | None = None
    name: str | None = None
    location: str | None = None
    replaces: Any = None

    def __post_init__(self) -> None:
        if not isinstance(self.element, _ELEMENT_TYPES):
            raise ParameterTypeError(
                f"element={describe(self.element)}: expected a BumpStop, TopOut, DamperCurve or SpringCurve"
            )
        if (self.dofs is None) == (self.output is None):
            raise InvalidParameterError(
                "a Mount needs either dofs=(a, b) or output=...: name the two degrees of freedom (or one and "
                "ground, b=None) or the travel output the element acts on"
            )
        if self.dofs is not None:
            dofs = tuple(self.dofs)
            if len(dofs) != 2 or not isinstance(dofs[0], str) or not (dofs[1] is None or isinstance(dofs[1], str)):
                raise ParameterTypeError(
                    f"dofs={describe(self.dofs)}: expected (dof, other dof or None for ground)"
                )
            if dofs[0] == dofs[1]:
                raise InvalidParameterError(f"dofs={dofs}: an element acts between two different degrees of freedom")
            object.__setattr__(self, "dofs", dofs)
        if self.output is not None and not isinstance(self.output, str):
            raise ParameterTypeError(f"output={describe(self.output)}: expected the name of a displacement output")
        if self.name is not None:
            _checks.signal_name(self.name, "name")
        if self.location is not None and (not isinstance(self.location, str) or not self.location.isidentifier()):
            raise ParameterTypeError(f"location={describe(self.location)}: expected None or a name such as 'front'")
        if self.replaces is not None:
            if not isinstance(self.element, (DamperCurve, SpringCurve)):
                raise InvalidParameterError(
                    f"replaces={describe(self.replaces)} given for a {type(self.element).__name__}: only a "
                    "DamperCurve or SpringCurve replaces a linear rate"
                )
            dim = "damping" if isinstance(self.element, DamperCurve) else "stiffness"
            object.__setattr__(self, "replaces", _checks.positive(self.replaces, dim, "replaces", allow_zero=True))

    @property
    def rate(self) -> float:
        """The linear rate replaced (SI), 0 for none."""
        return 0.0 if self.replaces is None else self.replaces


class _Placeable:
    """``between`` and ``on``: the element placed on a coordinate (a :class:`Mount`)."""

    def between(self, dof: str, other: str | None = None, *, name: str | None = None,
                location: str | None = None, replaces=None) -> Mount:
        """The element acting between two degrees of freedom, or one and ground.

        The coordinate is ``delta = x_dof - x_other`` (``x_dof`` against ground for ``other=None``):
        a bump stop engages when ``dof`` comes ``clearance`` closer to ``other`` than at static
        equilibrium, a top-out when it moves ``clearance`` away.

        Parameters
        ----------
        dof : str
            A degree of freedom of the system.
        other : str or None
            Another one, or ``None`` for ground.
        name : str, optional
            The element's force output (see :class:`Mount`).
        location : str, optional
            The axle or corner.
        replaces : float or quantity, optional
            The linear rate the curve replaces (see :class:`Mount`).

        Returns
        -------
        Mount
        """
        return Mount(self, dofs=(dof, other), name=name, location=location, replaces=replaces)

    def on(self, output: str, *, name: str | None = None, location: str | None = None, replaces=None) -> Mount:
        """The element acting on a displacement output of the system (e.g. ``"suspension_travel"``).

        Parameters
        ----------
        output : str
            An output with displacement (and road) coefficients only, e.g. a travel.
        name : str, optional
            The element's force output (see :class:`Mount`).
        location : str, optional
            The axle or corner.
        replaces : float or quantity, optional
            The linear rate the curve replaces (see :class:`Mount`).

        Returns
        -------
        Mount
        """
        return Mount(self, output=output, name=name, location=location, replaces=replaces)


@dataclass(frozen=True, eq=False)
class BumpStop(_Placeable):
    """A bump stop: engages when the travel falls below ``-clearance``; pushes body and wheel apart.

    Penetration ``p = -clearance - delta`` (``delta`` the travel from static equilibrium, extension
    positive); when ``p > 0`` and the force ``F = k p + c p'`` (or ``table(p) + c p'``) is positive it
    acts between body and wheel, never pulling: a damped stop lets go when ``F`` reaches zero.

    Parameters
    ----------
    clearance : float or quantity
        Travel from static equilibrium to first contact (m, or ``"1 in"``), zero or positive.
    stiffness : float or quantity, optional
        The stop's rate ``k`` (N/m), positive; give it or *table*.
    damping : float or quantity
        The stop's damping ``c`` (N s/m), non-negative; default 0.
    table : (penetration, force), optional
        A progressive force-penetration curve (m, N; arrays or quantity arrays) in place of
        *stiffness*: ``penetration`` strictly increasing from 0, ``force`` non-decreasing from 0,
        interpolated by PCHIP and extrapolated as *extrapolate* says (see the module notes).
        A stop with a table is a smooth law (the stiff integrator runs it); one with a
        stiffness is piecewise linear (the exact engine runs it).
    extrapolate : {"linear", "refuse"}
        Past the table's last penetration (default: continue with the end slope).
    coordinate : Role, optional
        On a car, the travel the stop bounds, by its role: the suspension travel (``None``, default,
        or ``Role.TRAVEL``: body minus wheel) or the shock's extension (``Role.STROKE``, the
        ``stroke`` output, through the linkage; the stiffness is then along the shock).  Ignored by
        :meth:`between` and :meth:`on`.

    Raises
    ------
    InvalidParameterError
        For a negative clearance, a non-positive stiffness, a negative damping, both or neither
        of *stiffness* and *table*, or a table that is not monotonic, of mismatched lengths, with
        NaN, or that does not start at zero penetration and zero force.
    ParameterTypeError, UnitError
        For a value that is not a number or a quantity of the right dimension.

    Examples
    --------
    >>> import suspension_ss as ss
    >>> stop = ss.BumpStop("1 in", "2000 lbf/in")
    >>> round(stop.clearance, 4), round(stop.stiffness)
    (0.0254, 350254)
    """

    kind: ClassVar[str] = "bump_stop"
    #: ``+1`` for a stop in rebound (top-out), ``-1`` in bump: the sign of the penetration on ``delta``.
    sigma: ClassVar[float] = -1.0

    clearance: float
    stiffness: float | None = None
    damping: float = 0.0
    table: Any = None
    extrapolate: str = "linear"
    coordinate: Role | None = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        label = type(self).__name__
        clearance = to_si(self.clearance, "length", "clearance")
        if clearance < 0:
            side = "below" if self.sigma < 0 else "above"
            raise InvalidParameterError(
                f"clearance={clearance:g} m: a {label}'s clearance is a distance, zero or positive (it engages "
                f"{side} {'-' if self.sigma < 0 else '+'}clearance from static equilibrium); give its magnitude"
            )
        set_(self, "clearance", clearance)
        set_(self, "damping", _checks.positive(self.damping, "damping", "damping", allow_zero=True))
        if (self.stiffness is None) == (self.table is None):
            raise InvalidParameterError(
                f"{label}(stiffness={describe(self.stiffness)}, table={describe(self.table)}): give either a "
                "stiffness (a linear stop) or a force-penetration table (a progressive one)"
            )
        if self.stiffness is not None:
            set_(self, "stiffness", _checks.positive(self.stiffness, "stiffness", "stiffness"))
        else:
            pair = self.table
            if isinstance(pair, Table):
                table = pair
            else:
                if isinstance(pair, (str, bytes)) or not hasattr(pair, "__len__") or len(pair) != 2:
                    raise ParameterTypeError(
                        f"table={describe(pair)}: expected (penetration, force), two arrays (m, N)"
                    )
                table = _table(pair[0], pair[1], names=("penetration", "force"), units=("m", "N"),
                               dims=("length", "force"), owner=label, extrapolate=self.extrapolate,
                               increasing="a stop's force grows with its penetration")
            if table.x[0] != 0.0 or table.y[0] != 0.0:
                raise InvalidParameterError(
                    f"table starts at penetration={table.x[0]:g} m, force={table.y[0]:g} N: a stop's table "
                    "starts at (0, 0), the first contact"
                )
            set_(self, "table", table)
        if not isinstance(self.extrapolate, str) or self.extrapolate not in EXTRAPOLATIONS:
            raise InvalidParameterError(
                f"extrapolate={describe(self.extrapolate)}: expected one of {list(EXTRAPOLATIONS)}"
            )
        if self.coordinate is not None:
            role = as_role(self.coordinate, "coordinate")
            if role not in COORDINATES:
                raise InvalidParameterError(
                    f"coordinate={describe(self.coordinate)}: expected None, Role.TRAVEL or Role.STROKE (the car's "
                    "suspension travel, or its shock extension through the linkage)"
                )
            set_(self, "coordinate", role)

    @property
    def is_piecewise_linear(self) -> bool:
        """True for a linear stop (a stiffness), False for a table."""
        return self.table is None

    def force(self, penetration, rate):
        """The force (N) at a penetration (m) and its rate (m/s), zero where it would pull or not touch.

        Parameters
        ----------
        penetration, rate : float or numpy.ndarray

        Returns
        -------
        numpy.ndarray
        """
        p = np.asarray(penetration, dtype=float)
        elastic = self.stiffness * p if self.table is None else self.table(np.maximum(p, 0.0))
        f = elastic + self.damping * np.asarray(rate, dtype=float)
        return np.where((p > 0) & (f > 0), f, 0.0)


@dataclass(frozen=True, eq=False)
class TopOut(BumpStop):
    """A top-out (extension) stop: engages past ``+clearance`` in extension; pulls body and wheel together.

    Penetration ``p = delta - clearance``; otherwise as :class:`BumpStop` (same parameters, checks
    and force law).

    Parameters
    ----------
    clearance : float or quantity
        Extension from static equilibrium to the limit (m), zero or positive.
    stiffness : float or quantity, optional
        Rate (N/m); give it or *table*.
    damping : float or quantity
        Damping (N s/m), default 0.
    table : (penetration, force), optional
        A progressive force-penetration curve, as for :class:`BumpStop`.
    extrapolate : {"linear", "refuse"}
        Past the table's last penetration.
    coordinate : Role, optional
        On a car, the travel the stop bounds, as for :class:`BumpStop`.

    Examples
    --------
    The paper car's 2 in shock-extension limit (Figure 9), on the shock's extension (``Role.STROKE``):

    >>> import suspension_ss as ss
    >>> car = ss.QuarterCar.mini_baja()
    >>> model = car.with_limits(top_out=ss.TopOut.paper())
    >>> round(ss.TopOut.paper().clearance / 0.0254, 6)
    2.0
    """

    kind: ClassVar[str] = "top_out"
    sigma: ClassVar[float] = 1.0

    @classmethod
    def paper(cls, stiffness="2000 lbf/in", damping=0.0) -> TopOut:
        """The paper car's extension limit: 2 in of shock extension above static (Figure 9's line).

        The paper gives the limit, not the stop's rate: the default ``2000 lbf/in`` (ten times the
        shock spring's 200 lbf/in) is an assumption, stated; pass the measured one.  On the quarter
        car, :meth:`~suspension_ss.QuarterCar.with_limits` places this stop on the output with
        ``Role.STROKE`` (the shock's extension, the coordinate the paper's line bounds).

        Parameters
        ----------
        stiffness : float or quantity
            The stop's rate along the shock's extension (N/m).
        damping : float or quantity
            Its damping (N s/m).

        Returns
        -------
        TopOut
        """
        return cls(PAPER_TOP_OUT_CLEARANCE, stiffness, damping, coordinate=Role.STROKE)


@dataclass(frozen=True, eq=False)
class DamperCurve(_Placeable):
    """A measured damper: force against the extension rate, interpolated monotonically (PCHIP).

    ``velocity`` is the rate of the coordinate, **rebound (extension) positive**; ``force`` the
    damper's force resisting it, positive in rebound (tension), negative in bump: a non-decreasing
    curve, digressive or asymmetric as measured.  On a car it replaces the suspension damper (at
    the wheel: vertical wheel velocity and force, the wheel rate's convention).  PCHIP inside the
    table; outside, *extrapolate* (see the module notes).

    Parameters
    ----------
    velocity : array_like or quantity
        Rates (m/s), strictly increasing, at least two.
    force : array_like or quantity
        Forces (N), non-decreasing, one per velocity; passive: ``force * velocity >= 0`` at every point
        and no force at rest (the interpolant through ``(0, 0)``).
    extrapolate : {"linear", "refuse"}
        Outside the table (default: continue with the end slopes).

    Raises
    ------
    InvalidParameterError
        For tables of different lengths, fewer than two points, NaN, velocities not strictly
        increasing, forces not monotonic, a point that is not passive (``force * velocity < 0``),
        or a curve with a force at zero velocity (the table must pass through ``(0, 0)``).
    ParameterTypeError, UnitError
        For non-numeric tables or quantities of the wrong dimension.

    Examples
    --------
    >>> import suspension_ss as ss
    >>> curve = ss.DamperCurve([-1.0, -0.1, 0.0, 0.1, 1.0], [-800.0, -300.0, 0.0, 500.0, 1500.0])
    >>> round(float(curve(0.1)), 6)
    500.0
    """

    kind: ClassVar[str] = "damper"

    velocity: Any
    force: Any
    extrapolate: str = "linear"
    table: Table = field(init=False, repr=False, default=None)

    def __post_init__(self) -> None:
        table = _table(self.velocity, self.force, names=("velocity", "force"), units=("m/s", "N"),
                       dims=("speed", "force"), owner="DamperCurve", extrapolate=self.extrapolate,
                       increasing="a damper's force grows with its rebound velocity (rebound positive)")
        bad = table.x * table.y < 0
        if np.any(bad):
            i = int(np.argmax(bad))
            raise InvalidParameterError(
                f"DamperCurve point velocity={table.x[i]:g} m/s, force={table.y[i]:g} N is not passive: a damper's "
                "force has the sign of its velocity (rebound positive for both)"
            )
        # at rest the interpolant (PCHIP inside, linear outside, as simulated) must carry no force: a
        # table such as ([0.1, 1], [50, 100]) or ([-1, 1], [-900, 1500]) passes the point test above yet
        # pushes 44 N or 300 N at zero velocity, so the car would not start in static equilibrium.
        # Zero to the interpolant's round-off: a few eps of the largest force; 1e-12 of it is ample.
        at_rest = float(Table(table.x, table.y, "linear")(0.0))
        if abs(at_rest) > 1e-12 * float(np.max(np.abs(table.y))):
            raise InvalidParameterError(
                f"DamperCurve(velocity={describe(self.velocity)}, force={describe(self.force)}) gives "
                f"force={at_rest:.6g} N at velocity=0 (interpolated or extrapolated): a damper carries no force "
                "at rest, else the car does not start in static equilibrium; add the point (0, 0) to the table"
            )
        object.__setattr__(self, "velocity", table.x)
        object.__setattr__(self, "force", table.y)
        object.__setattr__(self, "table", table)

    def __call__(self, velocity):
        """The damper force (N) at *velocity* (m/s, rebound positive).

        Parameters
        ----------
        velocity : float or numpy.ndarray

        Returns
        -------
        float or numpy.ndarray
        """
        return self.table(velocity)

    @classmethod
    def linear(cls, rate, max_velocity="5 m/s") -> DamperCurve:
        """The table of a linear damper ``F = c v`` on ``[-max_velocity, max_velocity]``.

        Parameters
        ----------
        rate : float or quantity
            ``c`` (N s/m).
        max_velocity : float or quantity
            The table's half width (m/s).

        Returns
        -------
        DamperCurve
        """
        c = _checks.positive(rate, "damping", "rate", allow_zero=True)
        v = _checks.positive(max_velocity, "speed", "max_velocity")
        return cls([-v, 0.0, v], [-c * v, 0.0, c * v])


@dataclass(frozen=True, eq=False)
class SpringCurve(_Placeable):
    """A progressive spring: force against compression from its free length, interpolated by PCHIP.

    ``deflection`` is the spring's compression from its **free length** (m, bump positive) and
    ``force`` its force (N, compression positive), non-decreasing.  On a car it replaces the
    suspension spring at the wheel (vertical wheel travel and force); the model keeps the car's
    static equilibrium: the spring's static compression ``s0`` is where the curve carries the
    static load the linear spring carried, and the travel ``delta`` (extension positive) compresses
    it to ``s0 - delta``.  Outside the table, *extrapolate* (see the module notes).

    Parameters
    ----------
    deflection : array_like or quantity
        Compressions (m), strictly increasing, at least two.
    force : array_like or quantity
        Forces (N), non-decreasing, one per deflection.
    extrapolate : {"linear", "refuse"}
        Outside the table (default: continue with the end slopes).

    Raises
    ------
    InvalidParameterError
        For tables of different lengths, fewer than two points, NaN, deflections not strictly
        increasing or forces not monotonic.
    ParameterTypeError, UnitError
        For non-numeric tables or quantities of the wrong dimension.

    Examples
    --------
    >>> import suspension_ss as ss
    >>> spring = ss.SpringCurve([0.0, 0.05, 0.1], [0.0, 1000.0, 2500.0])
    >>> round(float(spring(0.05)), 6)
    1000.0
    """

    kind: ClassVar[str] = "spring"

    deflection: Any
    force: Any
    extrapolate: str = "linear"
    table: Table = field(init=False, repr=False, default=None)

    def __post_init__(self) -> None:
        table = _table(self.deflection, self.force, names=("deflection", "force"), units=("m", "N"),
                       dims=("length", "force"), owner="SpringCurve", extrapolate=self.extrapolate,
                       increasing="a spring's force grows with its compression")
        object.__setattr__(self, "deflection", table.x)
        object.__setattr__(self, "force", table.y)
        object.__setattr__(self, "table", table)

    def __call__(self, deflection):
        """The spring force (N) at a compression (m) from the free length.

        Parameters
        ----------
        deflection : float or numpy.ndarray

        Returns
        -------
        float or numpy.ndarray
        """
        return self.table(deflection)

    def static_deflection(self, load: float) -> float:
        """The compression (m) at which the curve carries *load* (N), by bracketing on the table.

        Parameters
        ----------
        load : float
            The static load (N).

        Returns
        -------
        float

        Raises
        ------
        InvalidParameterError
            When the curve never carries that load (a flat end, or a refused extrapolation).
        """
        from_table = self.table
        lo, hi = from_table.x[0], from_table.x[-1]
        f_lo, f_hi = float(from_table(lo)), float(from_table(hi))
        # the linear extrapolation reaches any load if its end slope is positive: widen the bracket there
        span = hi - lo
        while f_lo > load and from_table.extrapolate == "linear" and from_table.slope(lo) > 0:
            lo -= span
            f_lo = float(from_table(lo))
        while f_hi < load and from_table.extrapolate == "linear" and from_table.slope(hi) > 0:
            hi += span
            f_hi = float(from_table(hi))
        if not f_lo <= load <= f_hi:
            raise InvalidParameterError(
                f"SpringCurve: no compression carries the static load {load:.6g} N (the curve spans "
                f"{f_lo:.6g} to {f_hi:.6g} N); extend the table to the static load"
            )
        if f_lo == f_hi:
            return float(lo)
        return float(brentq(lambda s: float(from_table(s)) - load, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps))


_ELEMENT_TYPES = (BumpStop, DamperCurve, SpringCurve)
