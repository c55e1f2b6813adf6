"""The exact event-driven kernel (core/events.py) against closed forms, unit-free.

Error budget shared by the checks: between events the kernel is the exact FOH
recursion (round-off ~1e-16 per step, drifting at most linearly: < 1e-12 over
the 1e3-2e4 steps here); an event time is located by brentq to
``XTOL_FRACTION * dt`` = 1e-15 s at dt = 1 ms, plus the guard's round-off over
its slope (1e-16 m / 1 m/s); a peak value is found where the derivative
vanishes, so its time error enters squared.  Every 1e-10 or 1e-12 below has two
or more orders of margin over that budget.
"""

import numpy as np
import pytest
import scipy.linalg

from suspension_ss.core.dense import dense_foh_coefficients, dense_foh_recursion
from suspension_ss.core.events import (ChatteringError, PiecewiseAffineSystem, expm_small, integrate_events)
from suspension_ss.errors import InvalidParameterError

G = 9.81


def _stop(k, c, m=1.0, gravity=0.0, top=None):
    """A mass on a stop engaged at ``x < 0`` (``p = -x``, ``F = k p + c p'``), optionally a top-out.

    Guards ``[p, F]`` per contact (``top = (clearance, k2)``: ``p2 = x - clearance``, ``F2 = k2 p2``);
    a contact is engaged iff both of its guards are positive.
    """
    ga = [[-1.0, 0.0], [-k, -c]]
    gc = [0.0, 0.0]
    if top is not None:
        ga += [[1.0, 0.0], [top[1], 0.0]]
        gc += [-top[0], -top[1] * top[0]]

    def matrices(key):
        a = np.array([[0.0, 1.0], [0.0, 0.0]])
        q = np.array([0.0, -gravity])
        if key[0]:
            a[1] += [-k / m, -c / m]
        if len(key) > 1 and key[1]:
            a[1, 0] -= top[1] / m
            q[1] += top[1] * top[0] / m
        return a, np.zeros((2, 1)), q

    return PiecewiseAffineSystem(
        guard_state=ga, guard_input=np.zeros((len(gc), 1)), guard_constant=gc,
        regime_of=lambda s: tuple(bool(s[2 * i] and s[2 * i + 1]) for i in range(len(s) // 2)),
        matrices=matrices)


def test_free_fall_is_g_t2_over_2():
    # a mass released at rest 1 m above a stop: x = 1 - g t^2 / 2 at every sample before contact;
    # budget: |x| <= 1, 450 steps of round-off ~1e-16 each -> 1e-13, so 1e-12
    dt, n = 1e-3, 450
    run = integrate_events(_stop(1e4, 0.0, gravity=G), np.zeros((1, n + 1)), dt, [1.0, 0.0])
    t = np.arange(n + 1) * dt
    assert np.max(np.abs(run.states[0] - (1 - G * t ** 2 / 2))) <= 1e-12
    assert np.max(np.abs(run.states[1] + G * t)) <= 1e-12
    assert run.info["n_events"] == 0


@pytest.mark.parametrize("c", [0.0, 3.0])
def test_contact_time_and_peak_force_on_a_linear_stop(c):
    # a unit mass hits the stop (k = 1e4, omega = 100 rad/s) at v0 = 2 m/s, no gravity.  Closed form from
    # contact, a = zeta omega, wd = omega sqrt(1 - zeta^2):  p = (v0/wd) e^{-a t} sin(wd t),
    # F = k p + c p' = v0 e^{-a t} (A sin + c cos), A = (k - c a)/wd; F = 0 at wd t = pi - atan2(c wd, k - c a)
    # (pi/omega, peak k v0/omega undamped), and F' = 0 at wd t = atan2(A wd - a c, a A + c wd).
    k, v0, x0 = 1e4, 2.0, 0.01234
    omega = np.sqrt(k)
    a = c / 2
    wd = np.sqrt(omega ** 2 - a ** 2)
    amp = (k - c * a) / wd
    t_end = (np.pi - np.arctan2(c * wd, k - c * a)) / wd
    t_pk = np.arctan2(amp * wd - a * c, a * amp + c * wd) / wd
    f_pk = v0 * np.exp(-a * t_pk) * (amp * np.sin(wd * t_pk) + c * np.cos(wd * t_pk))
    if c == 0.0:
        assert t_end == pytest.approx(np.pi / omega, rel=1e-15) and f_pk == pytest.approx(k * v0 / omega, rel=1e-14)
    run = integrate_events(_stop(k, c), np.zeros((1, 201)), 1e-3, [x0, -v0])
    t_on = x0 / v0
    on = run.event_time[run.event_side & (run.event_guard == 0)][0]
    engaged = np.array([run.regimes[i][0] for i in run.event_regime])
    off = run.event_time[~engaged & (run.event_time > on)][0]
    assert abs(on - t_on) <= 1e-10 * t_on
    assert abs((off - on) - t_end) <= 1e-10 * t_end
    t_peak, peak = run.guard_peak(1, on, off)
    assert abs(peak - f_pk) <= 1e-10 * f_pk
    assert abs(t_peak - on - t_pk) <= 1e-7 * t_end  # a maximum's time is set to sqrt(round-off) only


def test_energy_constant_across_100_contacts():
    # undamped: a mass dropped 5 cm onto a stop under gravity, its rebound caught by a top-out 4 cm up;
    # E = v^2/2 + g x + k p^2/2 + k2 p2^2/2 conserved.  Budget: 2.4e4 steps of ~1e-16 relative round-off
    # (linear drift at worst 2.4e-12) plus the events (1e-15 s x 1 m/s x 1e4 N/m / 1 J ~ 1e-11 at worst
    # per event, not cumulative since the state is continuous): 1e-9 of E0.
    k, k2, dt = 1e4, 5e3, 1e-3
    sys = _stop(k, 0.0, gravity=G, top=(0.04, k2))
    n = 24000
    run = integrate_events(sys, np.zeros((1, n + 1)), dt, [0.05, 0.0])
    x, v = run.states
    energy = v ** 2 / 2 + G * x + k * np.maximum(-x, 0) ** 2 / 2 + k2 * np.maximum(x - 0.04, 0) ** 2 / 2
    e0 = energy[0]
    contacts = int(np.sum(run.event_side & (run.event_guard == 0)))
    assert contacts >= 100
    assert np.max(np.abs(energy - e0)) <= 1e-9 * e0


def test_nothing_engaged_equals_the_dense_recursion():
    # a damped 2-DOF chain with a far-off stop: the kernel is the linear FOH recursion (core/dense.py);
    # both exact, they differ by round-off (~1e-15 of peak per step, 2e3 steps): 1e-12 of peak
    rng = np.random.default_rng(3)
    a = np.array([[0, 0, 1, 0], [0, 0, 0, 1], [-200.0, 100, -2, 1], [50, -1500, 0.5, -5]])
    b = np.array([[0.0], [0.0], [0.0], [1400.0]])
    u = np.cumsum(rng.normal(0, 1e-3, 2001))[None]
    sys = PiecewiseAffineSystem(guard_state=[[1.0, 0, 0, 0]], guard_input=[[0.0]], guard_constant=[-10.0],
                                regime_of=lambda s: bool(s[0]), matrices=lambda key: (a, b, np.zeros(4)))
    run = integrate_events(sys, u, 1e-3, np.zeros(4))
    phi, g0, g1 = dense_foh_coefficients(a[None], b[None], 1e-3)
    _, ref, _ = dense_foh_recursion(phi, g0, g1, np.eye(4)[None], u, np.zeros((1, 4)), return_states=True)
    peak = np.max(np.abs(ref[0]), axis=1, keepdims=True)
    assert np.max(np.abs(run.states - ref[0]) / peak) <= 1e-12
    assert run.info["n_regimes"] == 1 and run.info["n_event_steps"] == 0


def test_a_double_crossing_inside_one_step_is_found():
    # x = x0 - v0 t + g t^2/2 (pushed away from the stop by q = +g) grazes 1e-6 into it and leaves within
    # one 20 ms step: no sign change at the step ends; the tangent test flags it and both crossings are
    # located (closed form: the roots of the parabola, the stop being soft enough, k = 1e-3, to leave
    # them to 1e-12 s: its impulse over the 1 ms graze is ~1e-12 N s).
    x0, v0, dt = 0.0105, 1.0, 0.02
    t_min = v0 / G
    x_min = x0 - v0 ** 2 / (2 * G)
    x0 += -1e-6 - x_min  # shift so that the deepest point is 1e-6 below the stop
    sys = _stop(1e-3, 0.0, gravity=-G)
    run = integrate_events(sys, np.zeros((1, 11)), dt, [x0, -v0])
    disc = np.sqrt(v0 ** 2 - 2 * G * x0)
    roots = np.array([(v0 - disc) / G, (v0 + disc) / G])
    assert int(t_min // dt) == int(roots[0] // dt) == int(roots[1] // dt)  # one step holds both
    entered = run.event_time[run.event_guard == 0]
    assert entered.size == 2
    assert np.max(np.abs(entered - roots)) <= 1e-10
    assert run.info["n_double_crossings"] == 2  # p and F = k p, each found twice-crossing


def test_state_is_exact_between_samples():
    # evaluate() inside a step of free fall and inside the undamped contact (closed forms)
    k, v0, x0 = 1e4, 2.0, 0.01234
    run = integrate_events(_stop(k, 0.0), np.zeros((1, 101)), 1e-3, [x0, -v0])
    t = 0.0043456  # before contact at x0 / v0 = 6.17 ms
    assert run.evaluate(t)[0, 0] == pytest.approx(x0 - v0 * t, abs=1e-14)
    t_on = x0 / v0
    t = t_on + 0.0111
    assert run.evaluate(t)[0, 0] == pytest.approx(-v0 / 100 * np.sin(100 * (t - t_on)), abs=1e-13)


def test_chattering_is_refused():
    # x' = -1 above the guard and +1 below: the state slides on x = 0, which no regime can follow
    sys = PiecewiseAffineSystem(guard_state=[[1.0]], guard_input=[[0.0]], guard_constant=[0.0],
                                regime_of=lambda s: bool(s[0]),
                                matrices=lambda up: ([[0.0]], [[0.0]], [-1.0 if up else 1.0]))
    with pytest.raises(ChatteringError, match="switches in the step"):
        integrate_events(sys, np.zeros((1, 11)), 0.1, [0.25])


@pytest.mark.parametrize("scale", [1e-3, 0.1, 0.5, 1.5, 4.0, 40.0])
def test_expm_small_matches_scipy(scale):
    # each Pade branch (degree 3..13, with squaring); backward error <= eps ||a|| per Higham 2005,
    # so the two agree to ~1e-15 e^{||a||} relative: 1e-12 relative to the largest entry
    a = np.random.default_rng(1).normal(size=(6, 6)) * scale / 6
    ref = scipy.linalg.expm(a)
    assert np.max(np.abs(expm_small(a) - ref)) <= 1e-12 * np.max(np.abs(ref))


def test_bad_input_is_refused():
    sys = _stop(1e4, 0.0)
    with pytest.raises(InvalidParameterError, match="u: shape"):
        integrate_events(sys, np.zeros((2, 10)), 1e-3, [0.0, 0.0])
    with pytest.raises(InvalidParameterError, match="dt="):
        integrate_events(sys, np.zeros((1, 10)), -1e-3, [0.0, 0.0])
    with pytest.raises(InvalidParameterError, match="z0"):
        integrate_events(sys, np.zeros((1, 10)), 1e-3, [0.0])
    with pytest.raises(InvalidParameterError, match="guard_input"):
        PiecewiseAffineSystem([[1.0, 0.0]], np.zeros((2, 1)), [0.0], lambda s: 0, lambda k: None)


def test_a_rate_guard_jumps_at_the_sample_where_the_slope_changes():
    # inputs [y, y']: the guard is y' (the rate column), which the kernel reads as the step's slope of y;
    # y = 0, 1, 2, 1, 0 rises then falls, so the guard jumps from +1/h to -1/h at the sample t = 2 h exactly
    h = 0.1
    u = np.array([[0.0, 1.0, 2.0, 1.0, 0.0], [9.0, 9.0, 9.0, 9.0, 9.0]])  # rate samples unused (see `rates`)
    sys = PiecewiseAffineSystem(guard_state=[[0.0]], guard_input=[[0.0, 1.0]], guard_constant=[0.0],
                                regime_of=lambda s: bool(s[0]),
                                matrices=lambda up: ([[0.0]], [[0.0, 0.0]], [1.0 if up else -1.0]), rates=((1, 0),))
    run = integrate_events(sys, u, h, [0.0])
    assert run.event_time.tolist() == [2 * h] and run.info["n_jumps"] == 1
    assert [run.regimes[i] for i in run.sample_regime] == [True, True, False, False, False]  # from each sample on
    # x' = +1 up to 2 h, then -1: x = 0, 0.1, 0.2, 0.1, 0.0 to rounding
    np.testing.assert_allclose(run.states[0], [0.0, 0.1, 0.2, 0.1, 0.0], rtol=0, atol=1e-15)
