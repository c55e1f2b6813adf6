"""The exact engine for piecewise-linear nonlinear models: FOH in each regime, events by root finding.

A :class:`~suspension_ss.NonlinearSystem` whose elements are all
:class:`~suspension_ss.models.nonlinear.Contact` (bump stops, top-outs,
unilateral tires) is linear with a constant term in each regime (the set of
engaged contacts, ``model.regime_matrices``).  This engine hands it to the
unit-free kernel :func:`suspension_ss.core.events.integrate_events`:

* the guards are each contact's penetration ``p = sigma (g.x + h.y - offset)``
  and force ``F = k p + c p'`` (engaged iff both are positive), affine in the
  state ``z = [x; x']`` and the inputs ``u = [y; y'; f]``;
* between events the state is stepped by the exact FOH recursion of the regime
  -- the linear engine's discretisation, with the road rate folded into the
  state exactly as there (``w = x' - G_c y``), so that with no element switching
  this engine **is** the linear ``simulate`` to round-off;
* each crossing is located by :func:`scipy.optimize.brentq` on the exact
  in-step solution, to ``1e-12`` of the step, and the regime switches there.

The outputs are formed after the loop, vectorised, by ``model.outputs`` with
the regime of every sample; each contact's peak force is located exactly
(the zero of ``F'`` on the exact in-step solution next to the largest sample).

What the engine assumes is the linear engine's assumption -- inputs linear
between samples -- plus the limits stated in :mod:`suspension_ss.core.events`
(two crossings of one guard within a step are caught by a tangent test, three
are not; chattering is refused).
"""

from __future__ import annotations

import numpy as np

from ..core.events import PiecewiseAffineSystem, integrate_events
from ..errors import InvalidParameterError
from ..models.nonlinear import Event

__all__ = ["run", "piecewise_affine", "contact_events", "check_regime_steps", "REVERSAL_FRACTION", "StepTooCoarseError"]

#: The largest ``f_n dt`` (a regime's fastest undamped natural frequency times the step) at which the
#: kernel's guarantee holds: a guard of a mode at ``f_n`` reverses every half period ``1 / (2 f_n)``, so
#: below ``f_n dt = 1/2`` it reverses at most once within a step, and the kernel's tangent test
#: catches the double crossing that one reversal can make; at or past it a guard can cross and cross
#: back unseen (a whole contact missed, or a stop left engaged and pulling).  The same number as the
#: linear engine's Nyquist limit (``solvers.simulate.NYQUIST_FRACTION``).
REVERSAL_FRACTION = 0.5


def piecewise_affine(model) -> PiecewiseAffineSystem:
    """The kernel's view of a piecewise-linear model: guards ``[p_1, F_1, p_2, F_2, ...]`` and regimes.

    Parameters
    ----------
    model : NonlinearSystem
        With contacts only (``model.is_piecewise_linear``).

    Returns
    -------
    PiecewiseAffineSystem
        ``regime_of(sides)`` is the tuple of engaged flags (the key of
        ``model.regime_matrices``).

    Raises
    ------
    InvalidParameterError
        When the model has force laws (they need the solve_ivp engine).
    """
    if not model.is_piecewise_linear:
        raise InvalidParameterError(
            f"method='exact' on {model.name}: its force laws {[law.name for law in model.laws]} are not piecewise "
            "linear; use method='radau' (or 'auto', which chooses it)")
    n, r, n_f = model.n_dof, len(model.road_names), len(model.force_names)
    n_c = len(model.contacts)
    ga = np.zeros((2 * n_c, 2 * n))
    gb = np.zeros((2 * n_c, 2 * r + n_f))
    gc = np.zeros(2 * n_c)
    for i, c in enumerate(model.contacts):
        s, k, d = c.sigma, c.stiffness, c.damping
        ga[2 * i, :n] = s * c.g  # p = s (g.x + h.y - offset)
        gb[2 * i, :r] = s * c.h
        gc[2 * i] = -s * c.offset
        ga[2 * i + 1, :n] = k * s * c.g  # F = k p + c s (g.x' + h.y')
        ga[2 * i + 1, n:] = d * s * c.g
        gb[2 * i + 1, :r] = k * s * c.h
        gb[2 * i + 1, r:2 * r] = d * s * c.h
        gc[2 * i + 1] = -k * s * c.offset
    return PiecewiseAffineSystem(
        guard_state=ga, guard_input=gb, guard_constant=gc,
        regime_of=lambda sides: tuple((sides[0::2] & sides[1::2]).tolist()),
        matrices=model.regime_matrices, rates=tuple((r + j, j) for j in range(r)))


def _peak(run, forces, guard: int, start: float, end: float, t: np.ndarray) -> float:
    """The largest value of a guard on ``[start, end]``: best sample, then located exactly around it.

    *forces* ``(2, n_t)``: each sample's value from the right (the step starting there) and from the left
    (the step ending there); they differ when the guard has a rate term.
    """
    inside = np.flatnonzero((t > start) & (t < end))
    if inside.size:
        k = inside[int(np.argmax(np.max(forces[:, inside], axis=0)))]
        lo, hi = max(start, t[max(k - 1, 0)]), min(end, t[min(k + 1, t.size - 1)])
    else:
        lo, hi = start, end
    return run.guard_peak(guard, lo, hi)[1]


def contact_events(model, run, t: np.ndarray, u: np.ndarray) -> tuple[Event, ...]:
    """The :class:`~suspension_ss.models.nonlinear.Event` list of a kernel run, in time order.

    A stop or top-out gives one event per engaged interval, with its peak force;
    a tire (``kind="lift_off"``) one per airborne interval (lift-off to landing),
    with the peak of the landing impact that ends it (its first maximum of the
    tire load after landing, up to the first sample where the load falls, as the
    solve_ivp engine reports it).

    Parameters
    ----------
    model : NonlinearSystem
    run : EventRun
        From :func:`suspension_ss.core.events.integrate_events`.
    t : numpy.ndarray
        The time grid.
    u : numpy.ndarray
        The inputs ``[y; y'; f]`` on it.

    Returns
    -------
    tuple of Event
    """
    # the forces applied from each sample on: the road rate is the slope of the step starting there (a force
    # with a rate term jumps at a sample), as the solve_ivp engine evaluates them
    # (from the left: the slope of the step ending there, for the peaks)
    u_step, u_left = np.array(u, float), np.array(u, float)
    r = len(model.road_names)
    if u.shape[1] > 1 and r:
        slope = np.diff(u[:r], axis=1) / run.dt
        u_step[r:2 * r, :-1], u_step[r:2 * r, -1] = slope, slope[:, -1]
        u_left[r:2 * r, 1:], u_left[r:2 * r, 0] = slope, slope[:, 0]
    _, forces = model.contact_state(run.states, u_step)
    _, forces_left = model.contact_state(run.states, u_left)
    keys = np.array(run.regimes, dtype=bool).reshape(len(run.regimes), len(model.contacts))
    first = keys[run.sample_regime[0]]
    after = keys[run.event_regime] if run.event_time.size else np.zeros((0, len(model.contacts)), bool)
    out = []
    for i, c in enumerate(model.contacts):
        flags = np.concatenate([[first[i]], after[:, i]])
        times = np.concatenate([[t[0]], run.event_time])
        change = np.flatnonzero(np.diff(flags.astype(np.int8)) != 0) + 1
        on_times = [times[j] for j in change if flags[j]]
        off_times = [times[j] for j in change if not flags[j]]
        if first[i]:
            on_times = [float(t[0])] + on_times
        else:
            off_times = [float(t[0])] + off_times
        if c.in_base:  # airborne intervals: from each lift-off to the next landing
            for start in off_times:
                if start == t[0] and first[i]:
                    continue
                land = next((x for x in on_times if x > start), None)
                peak = None
                if land is not None:
                    lift = next((x for x in off_times if x > land), t[-1])
                    after_land = np.flatnonzero((t > land) & (t < lift))
                    stop = lift
                    if after_land.size > 1:  # the first maximum of the load after landing
                        falling = np.flatnonzero(np.diff(forces[i, after_land]) < 0)
                        if falling.size:
                            stop = min(lift, t[after_land[falling[0] + 1]])
                    peak = _peak(run, np.stack([forces[i], forces_left[i]]), 2 * i + 1, land, stop, t)
                out.append(Event(c.kind, c.name, c.location, float(start), None if land is None else float(land),
                                 peak))
        else:
            for start in on_times:
                end = next((x for x in off_times if x > start), None)
                peak = _peak(run, np.stack([forces[i], forces_left[i]]), 2 * i + 1, start, t[-1] if end is None else end, t)
                out.append(Event(c.kind, c.name, c.location, float(start), None if end is None else float(end),
                                 peak))
    return tuple(sorted(out, key=lambda e: (e.start, e.name)))


class StepTooCoarseError(InvalidParameterError):
    """The time step is too coarse for a regime the exact engine met (:func:`check_regime_steps`).

    ``method="auto"`` then runs the stiff integrator instead, which resolves a contact inside each step.
    """


def check_regime_steps(model, regimes, dt: float) -> None:
    """Refuse a step too long for a regime the run met (see :data:`REVERSAL_FRACTION`).

    The linear model's time-step rule (``simulate``) sees only the linear modes; an engaged stiff stop
    makes a regime far faster (a 2e7 N/m stop on a quarter car: 120 Hz against the car's 12 Hz), whose
    contacts then fit inside one step.

    Parameters
    ----------
    model : NonlinearSystem
    regimes : sequence of tuple of bool
        The regimes met (``EventRun.regimes``).
    dt : float
        The step (s).

    Raises
    ------
    StepTooCoarseError
        (an :class:`~suspension_ss.errors.InvalidParameterError`) when ``f_n dt >= REVERSAL_FRACTION``
        in a regime met, naming the regime, its frequency and the fix.
    """
    n = model.n_dof
    for key in regimes:
        a = model.regime_matrices(tuple(key))[0]
        f_n = float(np.sqrt(np.max(np.abs(np.linalg.eigvals(-a[n:, :n]))))) / (2 * np.pi)
        if f_n * dt >= REVERSAL_FRACTION:
            engaged = [c.name for c, on in zip(model.contacts, key) if on ^ c.in_base]
            raise StepTooCoarseError(
                f"dt={dt:.4g} s is too coarse for method='exact': with {engaged or 'no contact'} switched from the "
                f"linear model the fastest mode is {f_n:.4g} Hz, {1 / (f_n * dt):.3g} steps per period (fewer "
                f"than {1 / REVERSAL_FRACTION:g}), so a contact can begin and end unseen inside one step; use "
                f"dt <= {0.1 / f_n:.4g} s (ten steps per period), or method='radau'"
            )


def run(model, t: np.ndarray, signals, outputs=None, *, initial=None):
    """Simulate a piecewise-linear :class:`~suspension_ss.NonlinearSystem` exactly on the grid *t*.

    Parameters
    ----------
    model : NonlinearSystem
        Contacts only (``model.is_piecewise_linear``); starts from ``model.initial``.
    t : numpy.ndarray
        Uniform time grid (s), validated.
    signals : InputSignals
        Roads, road rates and forces on *t* (``solvers.signals.road_signals``,
        ``force_signals``).
    outputs : sequence of str, optional
        Output names (of ``model.output_names``, already checked) to form; default all.
    initial : (array_like, array_like), optional
        ``(x0, v0)`` at ``t[0]``; default ``model.initial``.

    Returns
    -------
    y : numpy.ndarray, shape (len(outputs), n_t)
    states : numpy.ndarray, shape (2N, n_t)
        ``z = [x; x']`` (m, m/s from static equilibrium).
    events : tuple of Event
    info : dict
        ``method="exact"``, the kernel's counters (``n_events``, ``n_regimes``,
        ``n_event_steps``, ``n_flagged``, ``n_double_crossings``).

    Raises
    ------
    InvalidParameterError
        For a model with force laws, a grid of fewer than two samples, or a step too long for a
        regime met (:func:`check_regime_steps`).
    ChatteringError
        When a contact chatters (see :mod:`suspension_ss.core.events`).
    """
    system = piecewise_affine(model)
    t = np.asarray(t, float)
    if t.size < 2:
        raise InvalidParameterError(f"t has {t.size} samples: the exact engine needs at least 2")
    dt = (t[-1] - t[0]) / (t.size - 1)
    u = np.vstack([signals.road, signals.road_rate, signals.force])
    x0, v0 = model.initial if initial is None else initial
    z0 = np.concatenate([np.asarray(x0, float), np.asarray(v0, float)])
    res = integrate_events(system, u, dt, z0, t0=float(t[0]))
    check_regime_steps(model, res.regimes, dt)
    engaged = np.array(res.regimes, dtype=bool).reshape(len(res.regimes), len(model.contacts))[res.sample_regime].T
    names = list(model.output_names if outputs is None else outputs)
    y = model.outputs(res.states, u, names, engaged=engaged)
    events = contact_events(model, res, t, u)
    info = {"method": "exact", **res.info}
    return y, res.states, events, info
