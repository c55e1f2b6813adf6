"""simulate against closed forms and solve_ivp.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import suspension_ss as ss
from suspension_ss.roads import SineWave

# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


# ---------------------------------------- solvers against closed forms (m5-m9)
@pytest.mark.parametrize("method", ["recursive", "convolution", "lsim"])
def test_step_force_response_of_one_dof_is_the_textbook_closed_form(method):
    """Mutants: FOH ``2 zeta w -> zeta w`` (m5) and ``Gamma_0`` sign (m6); the impulse response's
    ``h'`` sign (m7) and the convolution's end-term sign (m8).

    Independent value: ``x(t) = F/k (1 - e^{-zeta w t} (cos w_d t + zeta w / w_d sin w_d t))``
    for a constant force from rest.  A constant input is exactly linear between
    samples, so every method is exact: tolerance 1e-9 of ``F/k``.
    """
    m, k, c, force = 1.5, 6000.0, 18.0, 30.0
    wn = math.sqrt(k / m)
    zeta = c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - zeta**2)
    t = np.linspace(0.0, 1.0, 2001)
    model = ss.MechanicalSystem([[m]], [[k]], [[c]], force_inputs={"f": "x1"})
    resp = ss.simulate(model.modal() if method != "lsim" else model, t=t, forces={"f": force}, method=method)
    expected = force / k * (1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta * wn / wd * np.sin(wd * t)))
    np.testing.assert_allclose(resp.output("x1"), expected, rtol=0, atol=1e-9 * force / k)
    np.testing.assert_allclose(resp.output("x1_vel"), force / (m * wd) * np.exp(-zeta * wn * t) * np.sin(wd * t),
                               rtol=0, atol=1e-9 * force / (m * wd))


@pytest.mark.parametrize("method", ["convolution", "recursive", "lsim"])
def test_free_vibration_of_two_dof_from_x0_against_solve_ivp(method):
    """Mutant: the convolution's physical-to-modal initial state with ``S`` for ``S^T`` (m9).

    Independent value: ``solve_ivp`` of ``M x'' + C x' + K x = 0`` from
    ``x0``, with proportional ``C = alpha M + beta K`` (so the system itself is
    simulated on its modes).  Tolerance 1e-8 of ``|x0|``: exact free response,
    integrated to rtol 1e-11.
    """
    mass = np.diag([2.0, 0.5])
    stiffness = np.array([[3000.0, -1000.0], [-1000.0, 1000.0]])
    damping = 0.8 * mass + 0.002 * stiffness
    x0 = np.array([0.01, -0.02])
    t = np.linspace(0.0, 0.8, 1601)
    sysm = ss.MechanicalSystem(mass, stiffness, damping)
    resp = ss.simulate(sysm, t=t, x0=x0, method=method)
    minv = np.linalg.inv(mass)
    sol = scipy.integrate.solve_ivp(lambda _, s: np.concatenate([s[2:], -minv @ (damping @ s[2:] + stiffness @ s[:2])]),
                                    (0.0, 0.8), np.concatenate([x0, [0.0, 0.0]]), method="DOP853", t_eval=t,
                                    rtol=1e-12, atol=1e-15)
    for i, name in enumerate(("x1", "x2")):
        np.testing.assert_allclose(resp.output(name), sol.y[i], rtol=0, atol=1e-8 * np.max(np.abs(x0)), err_msg=name)


def test_quarter_car_on_a_sine_road_against_solve_ivp():
    """Mutant: the initial state built from the road's second sample (m12), and the
    realisation sign (m3) through the tire damper's ``c_t y'``.

    Independent value: ``solve_ivp`` of the quarter car's equations written out
    here (sprung, unsprung mass, spring, damper, tire spring and damper) on the
    road ``y = A sin(2 pi v t / lambda)`` with its exact rate.  The wheel starts
    at rest (``v0 = 0``), so ``wheel_vel(0) = 0``.  Tolerance 2e-4 of each
    peak: the package holds the road and its rate linear between samples, an
    input error ``dt^2/8 W^2 = 2e-5`` of their amplitudes at dt = 2e-4 s,
    W = 62.8 rad/s (measured: 1.3e-5 of the peaks).
    """
    ms, mu, ks, kt, cs, ct = 250.0, 30.0, 16e3, 160e3, 1000.0, 500.0
    amp, wavelength, v = 0.02, 1.0, 10.0
    om = 2 * np.pi * v / wavelength
    t = np.linspace(0.0, 0.6, 3001)
    resp = ss.simulate(ss.QuarterCar(ms, mu, ks, kt, cs, ct).system(), SineWave(amp, wavelength), speed=v, t=t,
                       method="lsim")

    def rhs(time, s):
        xb, xw, vb, vw = s
        y, yd = amp * np.sin(om * time), amp * om * np.cos(om * time)
        fs = ks * (xb - xw) + cs * (vb - vw)
        return [vb, vw, -fs / ms, (fs - kt * (xw - y) - ct * (vw - yd)) / mu]

    sol = scipy.integrate.solve_ivp(rhs, (0.0, 0.6), np.zeros(4), method="DOP853", t_eval=t, rtol=1e-11,
                                    atol=1e-13, max_step=1e-3)
    for name, value in (("body", sol.y[0]), ("wheel", sol.y[1]), ("wheel_vel", sol.y[3]),
                        ("suspension_travel", sol.y[0] - sol.y[1])):
        np.testing.assert_allclose(resp.output(name), value, rtol=0, atol=2e-4 * np.max(np.abs(value)), err_msg=name)
    assert resp.output("wheel_vel")[0] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("method", ["recursive", "convolution", "lsim"])
def test_proportionally_damped_quarter_car_on_a_sine_road_by_every_method(method):
    """Mutant: the realisation's input row ``G_k - C G_c`` with ``+`` (m3), in the modal blocks
    the recursive and convolution solvers step.

    With ``c_s / k_s = c_t / k_t = beta`` the quarter car's ``C = beta K`` is
    proportional, so every method solves the physical system exactly on its
    modes.  Independent value: ``solve_ivp`` of the quarter car's equations
    written out here, on the exact sine road.  Tolerance 2e-4 of each peak:
    the first-order hold of the road and of its rate, an input error
    ``dt^2/8 W^2 = 2e-5`` of their amplitudes at dt = 2e-4 s, W = 62.8 rad/s
    (measured: 1.3e-5 of the peaks, the same for all three methods).
    """
    ms, mu, ks, kt, beta = 250.0, 30.0, 16e3, 160e3, 0.01
    amp, wavelength, v = 0.02, 1.0, 10.0
    om = 2 * np.pi * v / wavelength
    t = np.linspace(0.0, 0.6, 3001)
    car = ss.QuarterCar(ms, mu, ks, kt, beta * ks, beta * kt).system()
    assert car.is_proportionally_damped
    resp = ss.simulate(car, SineWave(amp, wavelength), speed=v, t=t, method=method)

    def rhs(time, s):
        xb, xw, vb, vw = s
        y, yd = amp * np.sin(om * time), amp * om * np.cos(om * time)
        fs = ks * (xb - xw) + beta * ks * (vb - vw)
        return [vb, vw, -fs / ms, (fs - kt * (xw - y) - beta * kt * (vw - yd)) / mu]

    sol = scipy.integrate.solve_ivp(rhs, (0.0, 0.6), np.zeros(4), method="DOP853", t_eval=t, rtol=1e-11,
                                    atol=1e-13, max_step=1e-3)
    for name, value in (("body", sol.y[0]), ("wheel", sol.y[1]), ("wheel_vel", sol.y[3])):
        np.testing.assert_allclose(resp.output(name), value, rtol=0, atol=2e-4 * np.max(np.abs(value)), err_msg=name)


def test_sampled_road_rate_is_the_derivative_of_the_samples():
    """Mutant: the central difference of road samples without its 1/2 (m10).

    Independent value: ``A W cos(W t)`` of the sampled ``A sin(W t)``.
    Tolerance: the central difference's truncation error ``(W dt)^2 / 6`` of
    ``A W`` inside, and the one-sided ``W dt / 2`` at the two ends (x 1.1).
    """
    amp, om, dt = 0.01, 2 * np.pi * 3.0, 1e-3
    t = np.arange(0.0, 1.0 + dt / 2, dt)
    resp = ss.simulate(ss.QuarterCar(250.0, 30.0, 16e3, 160e3, 1000.0).system(), amp * np.sin(om * t), t=t,
                       method="lsim")
    names, inputs = resp.input_signals
    rate = inputs[names.index("road_rate")]
    exact = amp * om * np.cos(om * t)
    np.testing.assert_allclose(rate[1:-1], exact[1:-1], rtol=0, atol=1.1 * amp * om * (om * dt) ** 2 / 6)
    np.testing.assert_allclose(rate[[0, -1]], exact[[0, -1]], rtol=0, atol=1.1 * amp * om * om * dt / 2)
