"""Impulse convolution: exact kernels, trapezoid order, agreement with lsim on the paper's road."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suspension_ss.convolution import (
    QUADRATURE_ORDER,
    impulse_response,
    modal_convolution,
    trapezoid_convolution,
)
from suspension_ss.errors import InvalidParameterError
from suspension_ss.quarter_car import QuarterCar
from suspension_ss.roads import paper_road
from suspension_ss.simulation import simulate

T = np.linspace(0, 3, 3001)


@pytest.mark.parametrize("zeta", [0.0, 0.15, 0.5, 0.999999, 1.0, 1.000001, 3.0, 50.0])
def test_impulse_response_matches_scipy(zeta):
    from scipy import signal

    w = 8.705
    k, c = w**2, 2 * zeta * w
    h, hd, hdd = impulse_response(k, c, T)
    # second way: scipy's impulse response of 1/(s^2 + c s + k) and of s/(...) (its derivative)
    _, ref = signal.impulse(([1.0], [1.0, c, k]), T=T)
    _, refd = signal.impulse(([1.0, 0.0], [1.0, c, k]), T=T)
    scale = np.max(np.abs(ref))
    np.testing.assert_allclose(h, ref, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(hd, refd, rtol=0, atol=1e-9 * np.max(np.abs(refd)))
    assert h[0] == 0.0 and hd[0] == 1.0 and hdd[0] == pytest.approx(-c)
    # h'' from a central difference of h' with step e = 1e-6 s off the grid:
    # truncation e^2 |h''''| / 6 and round-off 1e-16 / e, both far below 1e-7 of max |h''|
    e = 1e-6
    tt = T[1:]
    fd = (impulse_response(k, c, tt + e)[1] - impulse_response(k, c, tt - e)[1]) / (2 * e)
    np.testing.assert_allclose(hdd[1:], fd, rtol=0, atol=1e-7 * np.max(np.abs(hdd)))


def test_impulse_response_closed_forms():
    t = np.linspace(0, 2, 201)
    # critically damped: t e^{-wt}
    np.testing.assert_allclose(impulse_response(4.0, 4.0, t)[0], t * np.exp(-2 * t), atol=1e-15)
    # over-damped, roots -1 and -4: (e^{-t} - e^{-4t}) / 3
    np.testing.assert_allclose(impulse_response(4.0, 5.0, t)[0], (np.exp(-t) - np.exp(-4 * t)) / 3, atol=1e-15)
    # rigid-body modes: h = t (undamped), (1 - e^{-ct})/c (damped)
    np.testing.assert_allclose(impulse_response(0.0, 0.0, t)[0], t)
    np.testing.assert_allclose(impulse_response(0.0, 2.0, t)[0], (1 - np.exp(-2 * t)) / 2, atol=1e-15)
    # no overflow for a stiff over-damped mode over a long time
    h = impulse_response(1.0, 1e4, np.linspace(0, 1e3, 11))[0]
    assert np.all(np.isfinite(h))


def test_trapezoid_is_second_order():
    # int_0^t e^{-tau} cos(t - tau) dtau = (cos t + sin t - e^{-t}) / 2; kernel nonzero at tau = 0
    errors = []
    for n in (100, 200, 400):
        t = np.linspace(0, 5, n + 1)
        got = trapezoid_convolution(np.exp(-t), np.cos(t), t[1])
        exact = (np.cos(t) + np.sin(t) - np.exp(-t)) / 2
        errors.append(np.max(np.abs(got - exact)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert QUADRATURE_ORDER == 2
    np.testing.assert_allclose(orders, 2.0, atol=0.05)
    # Gregory's end corrections: fourth order on the same integral, and on a step signal
    # (u(0) != 0, so the first interval's three-point rule matters)
    for signal, exact_of in (
        (np.cos, lambda t: (np.cos(t) + np.sin(t) - np.exp(-t)) / 2),
        (np.ones_like, lambda t: 1 - np.exp(-t)),
    ):
        errs4 = []
        for n in (100, 200, 400):
            t = np.linspace(0, 5, n + 1)
            errs4.append(np.max(np.abs(trapezoid_convolution(np.exp(-t), signal(t), t[1], order=4) - exact_of(t))))
        np.testing.assert_allclose(np.log2(np.array(errs4[:-1]) / np.array(errs4[1:])), 4.0, atol=0.1)
    with pytest.raises(InvalidParameterError, match="order=3: expected one of \\[2, 4\\]"):
        trapezoid_convolution(np.ones(5), np.ones(5), 0.1, order=3)
    # a rectangle rule on the same integral would be first order: check that we are not one
    t = np.linspace(0, 5, 201)
    rect = t[1] * np.convolve(np.exp(-t), np.cos(t))[:201]
    assert np.max(np.abs(rect - (np.cos(t) + np.sin(t) - np.exp(-t)) / 2)) > 50 * errors[1]


def test_modal_convolution_free_and_forced():
    # one mode, force f = 1 from rest: r = (1 - e^{-st}(cos wd t + s/wd sin wd t)) / k
    k, c = 25.0, 2.0
    s, wd = 1.0, np.sqrt(24.0)
    t = np.linspace(0, 4, 4001)
    r, rdot = modal_convolution([k], [c], t, force=np.ones((1, t.size)), force_gain=[[1.0]])
    exact = (1 - np.exp(-s * t) * (np.cos(wd * t) + s / wd * np.sin(wd * t))) / k
    exact_d = np.exp(-s * t) * np.sin(wd * t) * (s * s + wd * wd) / (wd * k)
    # Euler-Maclaurin: the trapezoid rule errs by dt^2/12 [F'(t) - F'(0)] + O(dt^4) with F = h
    # (for r) or F = h' (for r'); bound |F'(t) - F'(0)| by 2 max|F'|
    _, hd, hdd = impulse_response(k, c, t)
    dt = t[1]
    np.testing.assert_allclose(r[0], exact, rtol=0, atol=dt**2 / 6 * np.max(np.abs(hd)))
    np.testing.assert_allclose(rdot[0], exact_d, rtol=0, atol=dt**2 / 6 * np.max(np.abs(hdd)))


def _paper(n):
    car = QuarterCar.mini_baja()
    t = np.linspace(0, 2, n + 1)
    a = simulate(car.modal(), paper_road(), speed="10 mph", t=t)
    b = simulate(car.modal(), paper_road(), speed="10 mph", t=t, method="convolution")
    return a, b


NAMES = ("body", "wheel", "stroke", "tire_deflection", "body_accel", "tire_force")


def test_convolution_agrees_with_lsim_on_paper_road():
    # dt = 1e-3: both methods are O(dt^2); the trapezoid's leading error is
    # ~ (w2 dt)^2 / 12 = 4.7e-4 relative (w2 = 75 rad/s, the wheel-hop mode); allow 2.5x that
    errs = {}
    for n in (2000, 4000):
        a, b = _paper(n)
        errs[n] = {name: np.max(np.abs(a.output(name) - b.output(name))) / np.max(np.abs(a.output(name)))
                   for name in NAMES}
    bound = 2.5 * (75.0 * 1e-3) ** 2 / 12
    for name in NAMES:
        assert errs[2000][name] < bound, (name, errs[2000][name])
        # halving dt divides the difference by 2^2 = 4 (second order)
        order = np.log2(errs[2000][name] / errs[4000][name])
        assert abs(order - QUADRATURE_ORDER) < 0.15, (name, order)


def test_both_methods_converge_to_the_same_answer():
    # against a fine lsim reference (dt = 6.25e-5): each method's own error is second order
    car = QuarterCar.mini_baja()
    ref = simulate(car.modal(), paper_road(), speed="10 mph", t=np.linspace(0, 1, 16001))
    for method in ("lsim", "convolution"):
        errs = []
        for n in (1000, 2000):
            r = simulate(car.modal(), paper_road(), speed="10 mph", t=np.linspace(0, 1, n + 1), method=method)
            y, yr = r.output("stroke"), ref.output("stroke")[:: 16000 // n]
            errs.append(np.max(np.abs(y - yr)))
        assert abs(np.log2(errs[0] / errs[1]) - 2) < 0.15, method


def test_convolution_with_initial_conditions_and_proportional_system():
    # a proportionally damped physical system goes through its modes; states are physical
    car = QuarterCar.mini_baja()
    sysm = car.modal().full_state_system()
    t = np.linspace(0, 1, 2001)
    kw = {"speed": "10 mph", "t": t, "x0": [0.01, -0.005], "v0": [0.0, 0.2]}
    a = simulate(sysm, paper_road(), **kw)
    b = simulate(sysm, paper_road(), method="convolution", **kw)
    assert a.state_labels == b.state_labels
    for name in NAMES:
        ya, yb = a.output(name), b.output(name)
        assert np.max(np.abs(ya - yb)) < 2e-3 * np.max(np.abs(ya)), name
    np.testing.assert_allclose(b.states[:, 0], a.states[:, 0], atol=1e-14)


@settings(max_examples=15, deadline=None)
@given(zeta=st.floats(0.0, 4.0), omega=st.floats(1.0, 60.0), forcing=st.floats(0.2, 3.0))
def test_convolution_vs_lsim_any_damping(zeta, omega, forcing):
    # an SDOF under a smooth force sin(W t) (W = forcing * omega), from rest: two independent
    # second-order methods, so their difference falls by ~4 when dt halves
    from suspension_ss import MechanicalSystem

    c = 2 * zeta * omega
    sysm = MechanicalSystem([[1.0]], [[omega**2]], [[c]], force_inputs={"F": "x1"})
    fast = max(omega, zeta * omega + omega * np.sqrt(max(zeta**2 - 1, 0.0)), forcing * omega)
    diffs = []
    for refine in (1, 2):
        dt = 2 * np.pi / (40 * fast) / refine
        t = np.arange(0, 2000 * refine + 1) * dt
        f = np.sin(forcing * omega * t)
        a = simulate(sysm, None, t=t, forces={"F": f})
        b = simulate(sysm, None, t=t, forces={"F": f}, method="convolution")
        ya, yb = a.output("x1"), b.output("x1")
        diffs.append(np.max(np.abs(ya - yb)) / np.max(np.abs(ya)))
    # (lambda dt)^2 = (2 pi / 40)^2 = 0.025: both errors are a small multiple of it over 12
    assert diffs[0] < 0.025
    assert 2.5 < diffs[0] / diffs[1] < 5.5


def test_fourth_order_convolution_on_paper_road():
    # reference: order 4 at dt = 62.5 us (its own error ~ 1e-12 of peak by the rate measured here)
    car = QuarterCar.mini_baja()
    kw = {"speed": "10 mph", "method": "convolution", "order": 4}
    ref = simulate(car.modal(), paper_road(), t=np.linspace(0, 2, 32001), **kw)
    errs4, errs_lsim = [], []
    for n in (1000, 2000):
        t = np.linspace(0, 2, n + 1)
        y4 = simulate(car.modal(), paper_road(), t=t, **kw).output("stroke")
        yl = simulate(car.modal(), paper_road(), speed="10 mph", t=t).output("stroke")
        yr = ref.output("stroke")[:: 32000 // n]
        errs4.append(np.max(np.abs(y4 - yr)) / np.max(np.abs(yr)))
        errs_lsim.append(np.max(np.abs(yl - yr)) / np.max(np.abs(yr)))
    assert abs(np.log2(errs4[0] / errs4[1]) - 4) < 0.25  # Gregory: fourth order
    assert abs(np.log2(errs_lsim[0] / errs_lsim[1]) - 2) < 0.1  # lsim (FOH): second order
    assert errs4[0] < 1e-5 < errs_lsim[0]
