"""A rational model of a car on one road: each wheelbase delay by a Padé approximant.

The exact single-road response ``sum_k H_k exp(-j w d_k / v)`` (see
:mod:`suspension_ss.solvers.frequency`) is not rational; :func:`pade_road_model`
replaces each delay by a cascade of all-pass Padé sections and connects them to
the car's named state space with python-control, reporting the phase error over
a band.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import control as ct
import numpy as np

from .._checks import integer
from ..errors import InvalidParameterError, ParameterTypeError, describe
from ..models.mechanical import SINGLE_ROAD
from ..models.protocol import resolve_model
from ..units import to_si
from .frequency import frequency_array, single_road_speed

__all__ = ["pade_road_model", "PadeRoadModel"]


#: The default band of :func:`pade_road_model` reaches this multiple of the highest natural frequency.
PADE_BAND_FACTOR = 2.0

#: At most this many Padé sections per delay.
PADE_MAX_SECTIONS = 400


@dataclass(frozen=True, eq=False)
class PadeRoadModel:
    """A rational model of a car on one road: each wheelbase delay by a Padé approximant.

    Built by :func:`pade_road_model`.  Each delay ``T_k = d_k / v`` is a cascade of
    *sections* ``[order/order]`` Padé approximants of ``T_k / sections``: all-pass
    (``|P(j w)| = 1`` exactly), so the only error is in phase, and for every
    output ``|H_pade - H_exact| <= sum_k |H_k| |P_k - e^{-j w T_k}| = sum_k |H_k| 2 sin(e_k / 2)``
    with ``e_k`` the phase error of delay ``k``.

    Attributes
    ----------
    state_space : control.StateSpace
        Inputs ``"road"`` (and ``"road_rate"`` with ``road_rate_inputs=True``)
        then the force inputs; outputs as ``model.state_space()``; states the car's
        then ``delay_<road>_<i>``.
    speed : float
        Vehicle speed (m/s).
    delays : Mapping of str to float
        ``d_k / v`` per road input (s).
    order, sections : int
        Padé order per section and number of sections per delay.
    band : (float, float)
        The frequencies (Hz) over which the phase error is reported.
    phase_error : float
        The largest ``|arg P_k(j w) + w T_k|`` over the band and the delays (rad).
    delay_error : float
        The largest ``|P_k(j w) - e^{-j w T_k}| = 2 sin(phase_error / 2)``: the
        relative error of each delayed road input, and so of its share of every response.
    """

    state_space: object
    speed: float
    delays: Mapping
    order: int
    sections: int
    band: tuple
    phase_error: float
    delay_error: float


def _pade_section(tau: float, order: int):
    num, den = ct.pade(tau, order)
    return np.asarray(num, float), np.asarray(den, float)


def _pade_phase_error(tau_total: float, order: int, sections: int, omega: np.ndarray) -> float:
    """``max |sections arg P(j w) + w T|`` for the cascade, with the phase unwrapped from w = 0."""
    if tau_total == 0:
        return 0.0
    num, den = _pade_section(tau_total / sections, order)
    jw = 1j * omega
    phase = np.unwrap(np.angle(np.polyval(num, jw) / np.polyval(den, jw)))
    return float(np.max(np.abs(sections * phase + omega * tau_total)))


def _cascade(tau: float, order: int, sections: int):
    """``(A, B, C, D)`` of *sections* Padé sections of ``tau / sections`` in series (SISO)."""
    num, den = _pade_section(tau / sections, order)
    one = ct.tf2ss(num, den)
    a1, b1, c1, d1 = (np.asarray(one.A), np.asarray(one.B), np.asarray(one.C), np.asarray(one.D))
    n1 = a1.shape[0]
    n = n1 * sections
    a, b = np.zeros((n, n)), np.zeros((n, 1))
    c, d = np.zeros((1, n)), np.eye(1)
    for i in range(sections):  # u -> section 0 -> section 1 -> ...
        sl = slice(i * n1, (i + 1) * n1)
        a[sl, sl] = a1
        # the input of section i is the output of section i - 1: c x + d u
        a[sl, :] += b1 @ c
        b[sl] = b1 @ d
        c, d = d1 @ c, d1 @ d
        c[:, sl] += c1
    return a, b, c, d


def pade_road_model(model, speed=None, *, band=None, order: int = 4, sections: int | None = None,
                    tol: float = 1e-3, road_rate_inputs: bool = False) -> PadeRoadModel:
    """A rational :class:`control.StateSpace` of a car on one road, the delays by Padé approximants.

    The exact single-road response ``sum_k H_k exp(-j w d_k / v)`` is not
    rational (:func:`transmissibility` evaluates it exactly); for time-domain
    design tools that need a finite state space, each delay is replaced by a
    cascade of ``[order/order]`` Padé approximants, and the phase error over
    *band* is reported.

    Parameters
    ----------
    model : ModalModel or MechanicalSystem
        A model whose system has ``road_offsets`` (non-negative: a delay, not an
        advance), e.g. ``HalfCar(...).modal()``.
    speed : float, quantity or str, optional
        Vehicle speed; default the system's ``reference_speed``.
    band : (float, float), optional
        Frequencies (Hz) over which the error is measured (and, with
        ``sections=None``, kept below *tol*); default 0 to twice the highest
        natural frequency.
    order : int
        Padé order of each section (default 4; high orders are ill-conditioned,
        more sections are not).
    sections : int, optional
        Sections per delay; default the fewest that keep the phase error below *tol*.
    tol : float
        Phase error aimed at (rad) when *sections* is ``None``.
    road_rate_inputs : bool
        Add the input ``"road_rate"`` (the road's velocity, entering the outputs
        only) so that outputs with a direct road-rate term are kept, as
        :meth:`MechanicalSystem.state_space`.

    Returns
    -------
    PadeRoadModel
        ``.state_space``, ``.phase_error`` (rad) and ``.delay_error`` over ``.band``.

    Raises
    ------
    InvalidParameterError
        For a system without road offsets, negative offsets, a speed that is not
        positive, a bad band or order, or a phase error that *tol* cannot reach
        within :data:`PADE_MAX_SECTIONS` sections.
    ParameterTypeError
        For a model stack or parameters of the wrong type.

    Examples
    --------
    >>> from suspension_ss import HalfCar
    >>> pade = pade_road_model(HalfCar.mini_baja().modal(), "10 mph")
    >>> pade.state_space.input_labels, pade.sections, bool(pade.phase_error <= 1e-3)
    (['road', 'heave_force', 'pitch_moment'], 30, True)
    """
    model = resolve_model(model)
    if not model.batch.single:
        raise ParameterTypeError("model=ModelStack: build one PadeRoadModel per design (for design in stack)")
    system = model.system
    if not system.road_offsets:
        raise InvalidParameterError(
            f"{system.name!r} has no road_offsets: there is no delay between its road inputs to approximate"
        )
    v = single_road_speed(system, speed)
    delays = {n: system.road_offsets[n] / v for n in system.road_names}
    if any(tau < 0 for tau in delays.values()):
        raise InvalidParameterError(
            f"road_offsets {dict(system.road_offsets)}: a negative offset is an advance, which no causal "
            "rational model has; measure the offsets from the foremost axle"
        )
    order = integer(order, "order", minimum=1)
    tol = float(to_si(tol, "angle", "tol"))
    if not tol > 0:
        raise InvalidParameterError(f"tol={tol:g}: expected a positive phase error (rad)")
    if band is None:
        f_hi = PADE_BAND_FACTOR * float(np.max(_modal(model).natural_frequencies_hz))
        band = (0.0, f_hi)
    if isinstance(band, (str, bytes)) or not hasattr(band, "__len__") or len(band) != 2:
        raise ParameterTypeError(f"band={describe(band)}: expected (f_low, f_high) in Hz")
    lo, hi = (float(x) for x in frequency_array(list(band), "band", "Hz"))
    if not hi > lo:
        raise InvalidParameterError(f"band=({lo:g}, {hi:g}): expected f_low < f_high (Hz)")
    longest = max(delays.values())
    # the phase of one section changes by at most about pi over the grid's step: 64 points per section radian
    n_grid = int(min(2_000_000, max(2001, 64 * 2 * np.pi * hi * longest)))
    omega = 2 * np.pi * np.linspace(lo, hi, n_grid)
    if sections is None:
        count = 1
        while _pade_phase_error(longest, order, count, omega) > tol:
            count = math.ceil(count * 1.25) if count >= 4 else count + 1
            if count > PADE_MAX_SECTIONS:
                raise InvalidParameterError(
                    f"tol={tol:g} rad over {lo:g}..{hi:g} Hz needs more than {PADE_MAX_SECTIONS} Padé sections of "
                    f"order {order} for the {longest:.4g} s delay: raise order or tol, or narrow band"
                )
        sections = count
    sections = integer(sections, "sections", minimum=1)
    error = max(_pade_phase_error(tau, order, sections, omega) for tau in delays.values())
    car = model.state_space(road_rate_inputs=road_rate_inputs)
    state_space = _series_with_delays(car, system, delays, order, sections, road_rate_inputs)
    return PadeRoadModel(state_space, v, delays, order, sections, (lo, hi), error,
                         float(2 * np.sin(min(error, np.pi) / 2)))


def _modal(model):
    return model if model.form.modal else model.modal()


def _series_with_delays(car, system, delays, order, sections, rates):
    """The car fed by one road through a delay per road input: ``car o splitter``."""
    roads, forces = list(system.road_names), list(system.force_names)
    outer = [SINGLE_ROAD] + (["road_rate"] if rates else []) + forces
    car_in = list(car.input_labels)
    blocks = [_cascade(delays[r], order, sections) if delays[r] > 0 else None for r in roads]
    n_s = sum(b[0].shape[0] for b in blocks if b is not None)
    a_s = np.zeros((n_s, n_s))
    b_s = np.zeros((n_s, len(outer)))
    c_s = np.zeros((len(car_in), n_s))
    d_s = np.zeros((len(car_in), len(outer)))
    states, at = [], 0
    for r, blk in zip(roads, blocks):
        row, rate_row = car_in.index(r), (car_in.index(f"{r}_rate") if rates else None)
        if blk is None:
            d_s[row, 0] = 1.0
            if rates:
                d_s[rate_row, 1] = 1.0
            continue
        a, b, c, d = blk
        sl = slice(at, at + a.shape[0])
        a_s[sl, sl] = a
        b_s[sl, 0] = b[:, 0]
        c_s[row, sl] = c[0]
        d_s[row, 0] = d[0, 0]
        if rates:  # the derivative of the delayed road: c (a x + b u) + d u'
            c_s[rate_row, sl] = (c @ a)[0]
            d_s[rate_row, 0] = (c @ b)[0, 0]
            d_s[rate_row, 1] = d[0, 0]
        states += [f"delay_{r}_{i}" for i in range(a.shape[0])]
        at += a.shape[0]
    for j, name in enumerate(forces):
        d_s[car_in.index(name), outer.index(name)] = 1.0
    a_c, b_c, c_c, d_c = (np.asarray(m) for m in (car.A, car.B, car.C, car.D))
    n_c = a_c.shape[0]
    a = np.block([[a_c, b_c @ c_s], [np.zeros((n_s, n_c)), a_s]])
    b = np.vstack([b_c @ d_s, b_s])
    c = np.hstack([c_c, d_c @ c_s])
    d = d_c @ d_s
    return ct.ss(a, b, c, d, inputs=outer, outputs=list(car.output_labels),
                 states=list(car.state_labels) + states, name=f"{car.name}_pade")
