"""The half car in heave and pitch, with or without tires (the paper's second model).

Coordinates: ``heave`` z (m, up, at the centre of mass), ``pitch`` theta (rad,
nose up), and, with tires, ``wheel_front`` and ``wheel_rear`` (m, up).  The
front axle is a distance ``a`` ahead of the centre of mass and the rear axle
``b`` behind, so the body moves ``z + a theta`` over the front axle and
``z - b theta`` over the rear.  Two road inputs, ``road_front`` and
``road_rear``; the wheelbase delay between them (``(a + b) / speed``) belongs
to the road signal, not to the model.

The tire-force outputs ``tire_force_<axle>`` are the dynamic contact forces,
compression positive; under gravity ``g = 9.80665 m/s^2`` each tire also carries
its static load (the axle's share of the body weight, ``m g b / L`` at the front
and ``m g a / L`` at the rear with ``L = a + b``, plus the axle's unsprung
weight), given in ``system().static_outputs``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from .._checks import positive
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..models import MechanicalSystem, Output, RoadInput
from .base import GRAVITY, CarModel, DampingCheck, DamperFamily

__all__ = ["HalfCar"]

_AXLES = ("front", "rear")

#: The damper choices of :meth:`HalfCar.with_damping_ratio`.
DAMPER_AXLES = ("front", "rear", "both")


@dataclass(frozen=True)
class HalfCar(CarModel):
    """A heave/pitch half car, optionally with unsprung masses and tires.

    Every physical parameter takes an SI float, a pint quantity or a string with
    units; it is stored as an SI float.  Give all four of ``front_unsprung_mass``,
    ``rear_unsprung_mass``, ``front_tire_stiffness`` and ``rear_tire_stiffness``
    for the four-degree-of-freedom model with tires, or none of them for the
    two-degree-of-freedom body on its suspension springs.

    Parameters
    ----------
    body_mass : float or quantity
        Sprung mass m (kg).
    pitch_inertia : float or quantity
        Pitch moment of inertia J about the centre of mass (kg m^2).
    front_distance, rear_distance : float or quantity
        ``a`` and ``b``: centre of mass to the front and rear axle (m).
    front_stiffness, rear_stiffness : float or quantity
        Vertical wheel rates of the front and rear suspension (N/m, both axle sides together).
    front_damping, rear_damping : float or quantity, optional
        Vertical wheel damping rates (N s/m); default 0.
    front_unsprung_mass, rear_unsprung_mass : float or quantity, optional
        Unsprung masses per axle (kg).
    front_tire_stiffness, rear_tire_stiffness : float or quantity, optional
        Tire rates per axle (N/m).
    front_tire_damping, rear_tire_damping : float or quantity, optional
        Tire damping per axle (N s/m); default 0.
    zeta : float or sequence of float, optional
        Modal damping ratios for :meth:`modal`; ``None`` projects the dampers.
    name : str
        Label for reports and plots.

    Examples
    --------
    With ``k_f a = k_r b`` heave and pitch decouple: ``w_h^2 = (k_f + k_r)/m``.

    >>> car = HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3)
    >>> bool(np.isclose(car.modal().natural_frequencies[0], np.sqrt(22e3 / 200)))
    True
    """

    body_mass: float
    pitch_inertia: float
    front_distance: float
    rear_distance: float
    front_stiffness: float
    rear_stiffness: float
    front_damping: float = 0.0
    rear_damping: float = 0.0
    front_unsprung_mass: float | None = None
    rear_unsprung_mass: float | None = None
    front_tire_stiffness: float | None = None
    rear_tire_stiffness: float | None = None
    front_tire_damping: float = 0.0
    rear_tire_damping: float = 0.0
    zeta: tuple[float, ...] | float | None = None
    name: str = "half car"
    _system: MechanicalSystem = field(init=False, repr=False, compare=False, default=None)

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        dims = {"body_mass": "mass", "pitch_inertia": "inertia", "front_distance": "length",
                "rear_distance": "length", "front_stiffness": "stiffness", "rear_stiffness": "stiffness"}
        for key, dim in dims.items():
            set_(self, key, positive(getattr(self, key), dim, key))
        for key in ("front_damping", "rear_damping", "front_tire_damping", "rear_tire_damping"):
            set_(self, key, positive(getattr(self, key), "damping", key, allow_zero=True))
        optional = {"front_unsprung_mass": "mass", "rear_unsprung_mass": "mass",
                    "front_tire_stiffness": "stiffness", "rear_tire_stiffness": "stiffness"}
        given = [k for k in optional if getattr(self, k) is not None]
        if given and len(given) != len(optional):
            missing = sorted(set(optional) - set(given))
            raise InvalidParameterError(
                f"the tire model needs all of {sorted(optional)}; missing {missing} "
                "(give none of them for the body on its springs alone)"
            )
        for key in given:
            set_(self, key, positive(getattr(self, key), optional[key], key))
        if not self.with_tires and (self.front_tire_damping or self.rear_tire_damping):
            raise InvalidParameterError(
                "front_tire_damping/rear_tire_damping given without tires: add the unsprung masses "
                "and tire stiffnesses, or drop the tire damping"
            )
        if isinstance(self.zeta, (list, np.ndarray)):
            set_(self, "zeta", tuple(float(z) for z in self.zeta))
        set_(self, "_system", self._build_system())
        if self.zeta is not None:
            self._system.modal(self.zeta)  # validate now

    @property
    def with_tires(self) -> bool:
        """True for the four-degree-of-freedom model with unsprung masses and tires."""
        return self.front_tire_stiffness is not None

    @property
    def wheelbase(self) -> float:
        """``a + b`` (m)."""
        return self.front_distance + self.rear_distance

    @property
    def dynamic_index(self) -> float:
        """Olley's dynamic index ``r^2 / (a b)`` with ``r^2 = J / m``.

        At 1 the front and rear ride motions are uncoupled and the oscillation
        centres sit over the axles.
        """
        return self.pitch_inertia / (self.body_mass * self.front_distance * self.rear_distance)

    def _build_system(self) -> MechanicalSystem:
        a, b = self.front_distance, self.rear_distance
        k = {"front": self.front_stiffness, "rear": self.rear_stiffness}
        c = {"front": self.front_damping, "rear": self.rear_damping}
        lever = {"front": a, "rear": -b}
        tires = self.with_tires
        dofs = ["heave", "pitch"] + (["wheel_front", "wheel_rear"] if tires else [])
        n = len(dofs)
        kk, cc = np.zeros((n, n)), np.zeros((n, n))
        roads, outputs = {}, {}
        for i, axle in enumerate(_AXLES):
            body_point = np.zeros(n)
            body_point[:2] = [1.0, lever[axle]]
            outputs[f"body_{axle}"] = Output(displacement=body_point,
                                             description=f"body displacement over the {axle} axle")
            road = f"road_{axle}"
            if tires:
                wheel = f"wheel_{axle}"
                deflect = body_point.copy()
                deflect[2 + i] = -1.0
                kt = self.front_tire_stiffness if axle == "front" else self.rear_tire_stiffness
                ct = self.front_tire_damping if axle == "front" else self.rear_tire_damping
                kk[2 + i, 2 + i] += kt
                cc[2 + i, 2 + i] += ct
                roads[road] = RoadInput({wheel: kt}, {wheel: ct})
                outputs[f"travel_{axle}"] = Output(displacement=deflect,
                                                   description=f"{axle} suspension travel, body minus wheel")
                outputs[f"tire_deflection_{axle}"] = Output(displacement={wheel: -1.0}, road={road: 1.0},
                                                            description=f"{axle} tire compression")
                outputs[f"tire_force_{axle}"] = Output(
                    displacement={wheel: -kt}, velocity={wheel: -ct}, road={road: kt}, road_rate={road: ct},
                    unit="N", description=f"dynamic {axle} tire force, compression positive")
            else:
                deflect = body_point
                roads[road] = RoadInput(k[axle] * body_point, c[axle] * body_point)
                outputs[f"travel_{axle}"] = Output(displacement=body_point, road={road: -1.0},
                                                   description=f"{axle} suspension travel, body minus road")
            kk += k[axle] * np.outer(deflect, deflect)
            cc += c[axle] * np.outer(deflect, deflect)
        masses = [self.body_mass, self.pitch_inertia]
        static = {}
        if tires:
            masses += [self.front_unsprung_mass, self.rear_unsprung_mass]
            loads = self.static_tire_loads
            kt = {"front": self.front_tire_stiffness, "rear": self.rear_tire_stiffness}
            for axle in _AXLES:
                static[f"tire_force_{axle}"] = loads[axle]
                static[f"tire_deflection_{axle}"] = loads[axle] / kt[axle]
        return MechanicalSystem(np.diag(masses), kk, cc, dof_names=dofs, road_inputs=roads, outputs=outputs,
                                name=self.name, dof_units=["m", "rad"] + ["m"] * (n - 2), static_outputs=static)

    # -------------------------------------------------------- static loads
    @property
    def static_axle_loads(self) -> Mapping[str, float]:
        """The body weight on each axle's suspension (N): ``m g b / L`` front, ``m g a / L`` rear.

        From the balance of forces and of moments about the centre of mass,
        ``F_f + F_r = m g`` and ``F_f a = F_r b``.
        """
        weight, length = self.body_mass * GRAVITY, self.wheelbase
        return MappingProxyType({"front": weight * self.rear_distance / length,
                                 "rear": weight * self.front_distance / length})

    @property
    def static_tire_loads(self) -> Mapping[str, float]:
        """Static compression force of each tire (N): the axle load plus the axle's unsprung weight.

        Empty for the model without tires.
        """
        if not self.with_tires:
            return MappingProxyType({})
        axle = self.static_axle_loads
        return MappingProxyType({"front": axle["front"] + self.front_unsprung_mass * GRAVITY,
                                 "rear": axle["rear"] + self.rear_unsprung_mass * GRAVITY})

    def static_sag(self) -> Mapping[str, float]:
        """Static deflection of each spring under gravity (m, compression positive).

        ``"suspension_front"``/``"suspension_rear"``: the axle load over the wheel
        rate; with tires also ``"tire_front"``/``"tire_rear"``: the tire load over
        the tire rate.  With ``g = 9.80665 m/s^2``.

        Returns
        -------
        Mapping of str to float
            Read-only.

        Examples
        --------
        >>> sag = HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3).static_sag()
        >>> print(f"{sag['suspension_front']:.5f} {sag['suspension_rear']:.5f}")
        0.08915 0.08915
        """
        axle = self.static_axle_loads
        out = {"suspension_front": axle["front"] / self.front_stiffness,
               "suspension_rear": axle["rear"] / self.rear_stiffness}
        if self.with_tires:
            tire = self.static_tire_loads
            out["tire_front"] = tire["front"] / self.front_tire_stiffness
            out["tire_rear"] = tire["rear"] / self.rear_tire_stiffness
        return MappingProxyType(out)

    # --------------------------------------------- dampers from damping ratios
    def _damper_family(self, axle) -> DamperFamily:
        if not isinstance(axle, str):
            raise ParameterTypeError(f"axle={describe(axle)}: expected one of {list(DAMPER_AXLES)}")
        if axle not in DAMPER_AXLES:
            raise InvalidParameterError(f"axle={axle!r}: expected one of {list(DAMPER_AXLES)}")
        base = dataclasses.replace(self, zeta=None)
        share = {"front": self.rear_distance / self.wheelbase, "rear": self.front_distance / self.wheelbase}
        if axle == "both":
            omega = np.sqrt((self.front_stiffness + self.rear_stiffness) / self.body_mass)
            return DamperFamily(
                lambda beta: dataclasses.replace(base, front_damping=beta * self.front_stiffness,
                                                 rear_damping=beta * self.rear_stiffness),
                2.0 / omega, "beta (front_damping = beta front_stiffness, rear_damping = beta rear_stiffness)", "s")
        k = getattr(self, f"{axle}_stiffness")
        return DamperFamily(lambda c: dataclasses.replace(base, **{f"{axle}_damping": c}),
                            2.0 * np.sqrt(k * self.body_mass * share[axle]), f"{axle}_damping")

    def with_damping_ratio(self, zeta, mode: int = 0, axle: str = "both") -> HalfCar:
        """The car whose suspension dampers give the full-state model's mode *mode* the ratio *zeta*.

        Solves ``complex_modes().damping_ratios[mode] = zeta`` with
        :func:`scipy.optimize.brentq` for the smallest damper that gives it.
        ``axle="front"`` or ``"rear"`` changes that axle's damper only;
        ``"both"`` sets both in proportion to the wheel rates,
        ``c_f = beta k_f`` and ``c_r = beta k_r`` (damping the axles alike; for the
        body on its springs alone that is the proportional ``C = beta K``, with
        ``zeta_i = beta w_i / 2``).  The modal ratios ``zeta`` are cleared, so
        ``modal()`` of the returned car projects the new dampers; every other field is kept.

        Parameters
        ----------
        zeta : float
            Damping ratio wanted, non-negative.
        mode : int
            Mode index, ascending in frequency.
        axle : {"both", "front", "rear"}
            Which damper(s) to change.

        Returns
        -------
        HalfCar

        Raises
        ------
        InvalidParameterError
            When no damper value gives that ratio (the message gives the
            attainable range), for a negative ratio, a mode out of range or an
            unknown axle.
        ParameterTypeError
            For a ratio, mode or axle of the wrong type.

        Examples
        --------
        >>> car = HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3).with_damping_ratio(0.3)
        >>> round(float(car.system().complex_modes().damping_ratios[0]), 10)
        0.3
        """
        return self._with_ratio(self._damper_family(axle), zeta, mode)

    def damping_ratio_range(self, mode: int = 0, axle: str = "both") -> tuple[float, float]:
        """The smallest and largest full-state damping ratio the damper(s) can give a mode.

        Parameters
        ----------
        mode : int
            Mode index, ascending in frequency.
        axle : {"both", "front", "rear"}
            Which damper(s) vary, as for :meth:`with_damping_ratio`.

        Returns
        -------
        (float, float)
        """
        return self._ratio_range(self._damper_family(axle), mode)

    def check_modal_zeta(self, zeta=None, *, axle: str = "both", rtol: float = 0.05) -> DampingCheck:
        """Whether the suspension damper(s) can build a set of modal damping ratios; warn if not.

        Parameters
        ----------
        zeta : float or sequence of float, optional
            Modal damping ratios, one per mode (default: the car's ``zeta``).
        axle : {"both", "front", "rear"}
            Which damper(s) vary, as for :meth:`with_damping_ratio`.
        rtol : float
            Relative tolerance for "gives the requested ratio".

        Returns
        -------
        DampingCheck

        Warns
        -----
        SuspensionWarning
            When no single damper value gives every mode its ratio within *rtol*.
        """
        return self._check_zeta(self._damper_family(axle), zeta, rtol)

    def oscillation_centres(self, zeta=None) -> np.ndarray:
        """Position of each mode's node along the body, ahead of the centre of mass (m).

        The node of a mode with heave ``z`` and pitch ``theta`` is where
        ``z + x theta = 0``, i.e. ``x = -z / theta``: Olley's bounce and pitch
        centres for the two body modes.  A mode without pitch has its node at
        infinity (``inf``).

        Parameters
        ----------
        zeta : optional
            Passed to :meth:`modal` (it does not change the undamped shapes).

        Returns
        -------
        numpy.ndarray
            One position per mode, ascending in frequency.
        """
        s = self.modal(zeta).mode_shapes
        with np.errstate(divide="ignore"):
            x = -s[0] / s[1]
        x[s[1] == 0] = np.inf
        return x
