"""Numbers checked against independent values (issue 11, "tests that catch wrong numbers").

Every test here compares a number the package computes with a value obtained
another way, from the physical parameters alone: a closed form worked out by
hand, a finite difference of the profile itself, a matrix assembled by hand, or
an independent ``scipy.integrate.solve_ivp`` / ``scipy.integrate.quad`` of the
physical equations written out here from masses, rates and geometry.  None
compares a function with itself, or two solvers fed the same matrices.

Each test was checked to fail with a realistic one-line bug in the code it
guards (the mutation named in its docstring) and to pass without it.
"""

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import suspension_ss as ss
from suspension_ss.analysis import iso2631
from suspension_ss.paper.figure9 import paper_figure9
from suspension_ss.roads import CosineBump, HalfSineBump, SineWave, sequence

G0 = 9.80665  # standard gravity (m/s^2), the package's g
LBF = 4.4482216152605  # N per pound-force (exact by definition)

# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


# --------------------------------------------------------------------- helpers
def cosine_bump(height, length, start):
    """``(y(s), dy/ds(s))`` of a (1 - cos) bump, written out independently of the package."""

    def y(s):
        x = s - start
        return np.where((x >= 0) & (x <= length), 0.5 * height * (1 - np.cos(2 * np.pi * x / length)), 0.0)

    def dy(s):
        x = s - start
        k = 2 * np.pi / length
        return np.where((x >= 0) & (x <= length), 0.5 * height * k * np.sin(k * x), 0.0)

    return y, dy


def central_difference(f, s, h=1e-6):
    return (f(s + h) - f(s - h)) / (2 * h)


# Half car parameters used by the time and frequency checks (SI).
HC = dict(m=400.0, J=500.0, a=1.1, b=1.4, kf=18e3, kr=22e3, cf=1200.0, cr=1500.0,
          muf=35.0, mur=40.0, ktf=180e3, ktr=200e3, ctf=400.0, ctr=600.0, rf=0.6, rr=0.8)


def half_car(tires=True):
    p = HC
    kw = dict(front_damping=p["cf"], rear_damping=p["cr"], front_motion_ratio=p["rf"], rear_motion_ratio=p["rr"])
    if tires:
        kw.update(front_unsprung_mass=p["muf"], rear_unsprung_mass=p["mur"], front_tire_stiffness=p["ktf"],
                  rear_tire_stiffness=p["ktr"], front_tire_damping=p["ctf"], rear_tire_damping=p["ctr"])
    return ss.HalfCar(p["m"], p["J"], p["a"], p["b"], p["kf"], p["kr"], **kw)


def half_car_matrices_by_hand():
    """M, K, C of the 4-DOF half car [heave, pitch, wheel_front, wheel_rear] assembled from the rates."""
    p = HC
    a, b = p["a"], p["b"]
    kf, kr, cf, cr = p["kf"], p["kr"], p["cf"], p["cr"]
    mass = np.diag([p["m"], p["J"], p["muf"], p["mur"]])

    def assemble(sf, sr, tf, tr):
        return np.array([
            [sf + sr, sf * a - sr * b, -sf, -sr],
            [sf * a - sr * b, sf * a**2 + sr * b**2, -sf * a, sr * b],
            [-sf, -sf * a, sf + tf, 0.0],
            [-sr, sr * b, 0.0, sr + tr],
        ])

    return mass, assemble(kf, kr, p["ktf"], p["ktr"]), assemble(cf, cr, p["ctf"], p["ctr"])


# ------------------------------------------------------------------ roads (a)
def test_shifted_profile_slope_is_the_derivative_of_the_shifted_elevation():
    """Mutant: ``ShiftedProfile._slope`` reading the slope at ``s`` instead of ``s - offset``.

    Independent value: the central difference of the shifted profile's own
    elevation.  Tolerance 1e-7 (slopes ~0.4): the difference's truncation error
    is ``h^2 max|y'''| / 6 ~ 4e-11`` and its round-off ``eps |y| / h ~ 1e-11``
    for ``h = 1e-6 m``.
    """
    bump = HalfSineBump(0.05, 0.4, start=0.3)
    moved = bump.shifted(1.7)
    s = np.linspace(2.01, 2.39, 17)  # inside the moved bump (2.0 .. 2.4 m), away from its kinks
    np.testing.assert_allclose(moved.slope(s), central_difference(moved.elevation, s), rtol=0, atol=1e-7)
    # by hand: y = 0.05 sin(pi (s - 2.0) / 0.4)
    np.testing.assert_allclose(moved.slope(s), 0.05 * np.pi / 0.4 * np.cos(np.pi * (s - 2.0) / 0.4), atol=1e-12)
    assert np.max(np.abs(moved.slope(s))) > 0.1  # the check is not vacuous


def test_sequence_slope_of_every_obstacle_is_the_derivative_of_its_elevation():
    """Mutant (a) again: every obstacle after the first in ``sequence`` is a shifted profile.

    Independent value: the central difference of the sequence's elevation, and
    the slope of the (1 - cos) bump written out here.  Tolerance as above.
    """
    road = sequence((0.0, CosineBump(0.04, 0.5)), (3.0, CosineBump(0.06, 0.8)), (7.0, HalfSineBump(0.03, 0.3)))
    s = np.concatenate([np.linspace(0.02, 0.48, 9), np.linspace(3.02, 3.78, 9), np.linspace(7.01, 7.29, 9)])
    np.testing.assert_allclose(road.slope(s), central_difference(road.elevation, s), rtol=0, atol=1e-7)
    _, dy2 = cosine_bump(0.06, 0.8, 3.0)
    np.testing.assert_allclose(road.slope(s[9:18]), dy2(s[9:18]), atol=1e-12)


def test_half_car_rear_road_is_the_front_road_one_wheelbase_later():
    """Mutants: the rear road's slope read at the wrong distance (a), and the rear offset's sign (m11).

    Independent value: the bump written out here, evaluated at ``v t`` (front)
    and ``v t - L`` (rear); the rate is ``v dy/ds``.  Tolerance 1e-12 (m, m/s):
    closed forms evaluated in floating point.
    """
    car = half_car(tires=True)
    v, length = 5.0, HC["a"] + HC["b"]
    y, dy = cosine_bump(0.03, 0.5, 1.0)
    t = np.linspace(0.0, 1.2, 1201)
    resp = ss.simulate(car.system(), CosineBump(0.03, 0.5, start=1.0), speed=v, t=t, method="lsim")
    names, inputs = resp.input_signals
    sig = dict(zip(names, inputs))
    np.testing.assert_allclose(sig["road_front"], y(v * t), atol=1e-12)
    np.testing.assert_allclose(sig["road_rear"], y(v * t - length), atol=1e-12)
    np.testing.assert_allclose(sig["road_front_rate"], v * dy(v * t), atol=1e-12)
    np.testing.assert_allclose(sig["road_rear_rate"], v * dy(v * t - length), atol=1e-12)
    assert np.max(np.abs(sig["road_rear_rate"])) > 0.5  # the rear axle does cross the bump


# -------------------------------------------------------------- Figure 9 (b)
def test_figure9_summary_lbf_is_newtons_over_4_448():
    """Mutant: N converted to lbf by multiplying in the Figure 9 summary.

    Independent value: the peak dynamic tire force found here from the
    response (largest magnitude, signed) divided by 4.4482216152605 N/lbf, to
    the summary's printed precision (0.1 lbf, exact string match); and the
    static load ``(m_s + m_u) g``.
    """
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fig = paper_figure9()
    force = fig.response.output("tire_force")
    peak = force[np.argmax(np.abs(force))]
    line = next(ln for ln in fig.summary().splitlines() if "dynamic tire force" in ln)
    assert f"({peak / LBF:+.1f} lbf)" in line
    assert abs(peak / LBF) > 10  # multiplying would give a number ~20x, not ~0.05x, the N value
    car = ss.QuarterCar.mini_baja()
    assert fig.static_tire_load == pytest.approx((car.sprung_mass + car.unsprung_mass) * G0, rel=1e-14)


# ------------------------------------------------------- half car C and K (d)
def test_half_car_damping_and_stiffness_matrices_assembled_by_hand():
    """Mutant: tire damping missing from the half car's damping matrix C.

    Independent value: M, K, C assembled here from the wheel rates, the tire
    rates and dampers and the axle distances a, b.  Tolerance rtol 1e-13 of the
    largest entry: one or two roundings per entry.
    """
    sysm = half_car(tires=True).system()
    mass, stiffness, damping = half_car_matrices_by_hand()
    np.testing.assert_allclose(sysm.mass, mass, rtol=0, atol=1e-13 * np.max(mass))
    np.testing.assert_allclose(sysm.stiffness, stiffness, rtol=0, atol=1e-13 * np.max(stiffness))
    np.testing.assert_allclose(sysm.damping, damping, rtol=0, atol=1e-13 * np.max(damping))
    # the road enters the wheels through the tire spring and damper
    np.testing.assert_allclose(sysm.road_stiffness, [[0, 0], [0, 0], [HC["ktf"], 0], [0, HC["ktr"]]])
    np.testing.assert_allclose(sysm.road_damping, [[0, 0], [0, 0], [HC["ctf"], 0], [0, HC["ctr"]]])


# ----------------------------------------- half car over a bump vs solve_ivp (c)
def _half_car_ivp(tires, v, y, dy, t):
    """Independent integration of the half car's equations of motion, written from the parameters."""
    p = HC
    a, b, length = p["a"], p["b"], p["a"] + p["b"]

    def roads(time):
        return y(v * time), y(v * time - length), v * dy(v * time), v * dy(v * time - length)

    def accelerations(time, x):
        yf, yr, yfd, yrd = roads(time)
        if tires:
            z, th, xf, xr, zd, thd, xfd, xrd = x
        else:
            z, th, zd, thd = x
            xf, xr, xfd, xrd = yf, yr, yfd, yrd
        ff = p["kf"] * (z + a * th - xf) + p["cf"] * (zd + a * thd - xfd)  # front spring + damper, compression
        fr = p["kr"] * (z - b * th - xr) + p["cr"] * (zd - b * thd - xrd)
        acc = [(-ff - fr) / p["m"], (-a * ff + b * fr) / p["J"]]
        if tires:
            acc.append((ff - p["ktf"] * (xf - yf) - p["ctf"] * (xfd - yfd)) / p["muf"])
            acc.append((fr - p["ktr"] * (xr - yr) - p["ctr"] * (xrd - yrd)) / p["mur"])
        return np.array(acc)

    def rhs(time, x):
        n = x.size // 2
        return np.concatenate([x[n:], accelerations(time, x)])

    n = 4 if tires else 2
    sol = scipy.integrate.solve_ivp(rhs, (t[0], t[-1]), np.zeros(2 * n), method="DOP853", t_eval=t,
                                    rtol=1e-11, atol=1e-13, max_step=1e-3)
    assert sol.success
    acc = accelerations(t, sol.y)  # elementwise: evaluates on the whole record at once
    return sol.y, acc, roads(t)


@pytest.mark.parametrize("tires", [True, False])
def test_half_car_travel_and_stroke_against_an_independent_integration(tires):
    """Mutants: travel as body + road without tires (c); tire damping missing from C (d); the
    realisation's ``G_k - C G_c`` sign (m3); the acceleration output's damping sign (m4).

    Independent value: ``solve_ivp`` of the half car's equations written out in
    ``_half_car_ivp`` from masses, rates and geometry; ``travel = body - wheel``
    (``body - road`` for rigid tires), ``stroke = body - r wheel``.  Tolerance
    2e-4 of each signal's peak: the package holds the road linear between
    samples (first-order hold), an input error ``dt^2/8 max|y''| = 3e-7 m``
    at dt = 2e-4 s (``y'' = v^2 max y_ss = 59 m/s^2``), 1e-5 of the 0.03 m
    bump, and the same for the rate (measured: at most 1.2e-5 of the peaks).
    """
    v = 5.0
    y, dy = cosine_bump(0.03, 0.5, 1.0)
    t = np.linspace(0.0, 1.5, 7501)
    car = half_car(tires=tires)
    resp = ss.simulate(car.system(), CosineBump(0.03, 0.5, start=1.0), speed=v, t=t, method="lsim")
    x, acc, (yf, yr, _, _) = _half_car_ivp(tires, v, y, dy, t)
    a, b = HC["a"], HC["b"]
    body_f, body_r = x[0] + a * x[1], x[0] - b * x[1]
    wheel_f, wheel_r = (x[2], x[3]) if tires else (yf, yr)
    expected = {
        "suspension_travel_front": body_f - wheel_f,
        "suspension_travel_rear": body_r - wheel_r,
        "stroke_front": body_f - HC["rf"] * wheel_f,
        "stroke_rear": body_r - HC["rr"] * wheel_r,
        "body_front": body_f,
        "body_accel_front": acc[0] + a * acc[1],
        "body_accel_rear": acc[0] - b * acc[1],
    }
    if tires:
        expected["tire_force_front"] = HC["ktf"] * (yf - x[2]) + HC["ctf"] * (v * dy(v * t) - x[6])
    for name, value in expected.items():
        peak = np.max(np.abs(value))
        assert peak > 0
        np.testing.assert_allclose(resp.output(name), value, rtol=0, atol=2e-4 * peak, err_msg=name)


# ------------------------------------------------------------ worksheet (e)
def test_worksheet_hz_line_is_sqrt_k_over_m_over_2pi():
    """Mutant: the worksheet's Hz line printing rad/s.

    Independent value: ``sqrt(k/m) / (2 pi)`` of a one-degree-of-freedom
    system, in the step's value and in the printed sheet (5 significant
    digits, as printed).  Tolerance rtol 1e-12: one square root and a division.
    """
    m, k = 3.0, 4800.0
    sheet = ss.modal_worksheet(ss.MechanicalSystem([[m]], [[k]], [[30.0]]).modal())
    f_hz = math.sqrt(k / m) / (2 * math.pi)  # 6.3662 Hz (40 rad/s)
    step = sheet.step("f =")
    assert step.unit == "Hz"
    np.testing.assert_allclose(step.value, [f_hz], rtol=1e-12)
    assert f"{f_hz:11.5g}".strip() in step.render()


# -------------------------------------------------------- coupling ratio (f)
def test_coupling_ratio_is_offdiagonal_over_root_of_diagonals():
    """Mutant: the coupling ratio without its square root.

    Independent value: with diagonal M and K the mass-normalised modes are
    ``e_i / sqrt(m_i)``, so the projected damping is ``c_ij / sqrt(m_i m_j)``
    and the ratio ``|c12| / sqrt(c11 c22)`` of the physical C; for a coupled
    system, ``|C~12| / sqrt(C~11 C~22)`` of ``C~ = Phi^T C Phi`` from
    ``scipy.linalg.eigh(K, M)``.  Tolerance rtol 1e-10 (eigenvectors to ~1e-13).
    """
    c = np.array([[90.0, -25.0], [-25.0, 40.0]])
    model = ss.MechanicalSystem(np.diag([2.0, 5.0]), np.diag([800.0, 9000.0]), c).modal()
    assert model.coupling_ratio == pytest.approx(25.0 / math.sqrt(90.0 * 40.0), rel=1e-10)

    mass = np.array([[3.0, 0.4], [0.4, 1.0]])
    stiffness = np.array([[4000.0, -1500.0], [-1500.0, 2500.0]])
    damping = np.array([[60.0, 10.0], [10.0, 5.0]])
    _, phi = scipy.linalg.eigh(stiffness, mass)
    proj = phi.T @ damping @ phi
    expected = abs(proj[0, 1]) / math.sqrt(proj[0, 0] * proj[1, 1])
    assert ss.MechanicalSystem(mass, stiffness, damping).modal().coupling_ratio == pytest.approx(expected, rel=1e-10)


# ------------------------------------------------------ static tire loads (g)
def test_static_tire_loads_include_the_unsprung_mass():
    """Mutant: a static tire load without the unsprung mass.

    Independent value: the moment balance about the centre of mass gives the
    body weight on each axle, ``m g b / L`` front and ``m g a / L`` rear; each
    tire carries that plus its own unsprung weight.  Tolerance rtol 1e-14.
    """
    p = HC
    car = half_car(tires=True)
    length = p["a"] + p["b"]
    front = p["m"] * G0 * p["b"] / length + p["muf"] * G0
    rear = p["m"] * G0 * p["a"] / length + p["mur"] * G0
    assert car.static_tire_loads["front"] == pytest.approx(front, rel=1e-14)
    assert car.static_tire_loads["rear"] == pytest.approx(rear, rel=1e-14)
    assert car.static_sag()["tire_front"] == pytest.approx(front / p["ktf"], rel=1e-14)
    assert car.static_sag()["tire_rear"] == pytest.approx(rear / p["ktr"], rel=1e-14)
    static = car.system().static_outputs
    assert static["tire_force_front"] == pytest.approx(front, rel=1e-14)
    assert static["tire_deflection_rear"] == pytest.approx(rear / p["ktr"], rel=1e-14)
    assert car.static_sag()["suspension_front"] == pytest.approx(p["m"] * G0 * p["b"] / length / p["kf"], rel=1e-14)

    q = ss.QuarterCar(250.0, 30.0, 16e3, 160e3, 1000.0, 300.0)
    assert q.static_tire_load == pytest.approx(280.0 * G0, rel=1e-14)
    assert q.static_sag()["tire"] == pytest.approx(280.0 * G0 / 160e3, rel=1e-14)
    assert q.system().static_outputs["tire_force"] == pytest.approx(280.0 * G0, rel=1e-14)


# ------------------------------------------------- modal FRF of one DOF (m1)
def test_modal_frf_of_one_dof_is_one_over_k_minus_m_w2_plus_j_w_c():
    """Mutant: ``2 zeta w -> zeta w`` in the compiled modal FRF sum.

    Independent value: ``X/F = 1 / (k - m w^2 + j w c)`` by hand.  Tolerance
    rtol 1e-12: a few roundings per frequency.
    """
    m, k, c = 2.0, 8000.0, 24.0  # w_n = 63.2 rad/s, zeta = 0.095
    model = ss.MechanicalSystem([[m]], [[k]], [[c]], force_inputs={"f": "x1"}).modal()
    w = np.array([0.0, 10.0, 50.0, 63.0, 64.0, 80.0, 300.0])
    h = ss.modal_frf(model, w)[model.output_names.index("x1"), 0]
    np.testing.assert_allclose(h, 1.0 / (k - m * w**2 + 1j * w * c), rtol=1e-12)
    accel = ss.modal_frf(model, w)[model.output_names.index("x1_accel"), 0]
    np.testing.assert_allclose(accel, -w**2 / (k - m * w**2 + 1j * w * c), rtol=1e-12, atol=1e-15)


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


# ------------------------------------------------ spectral response (m2, m13-m15)
def test_half_car_spectral_rms_against_quadrature_of_the_hand_built_frf():
    """Mutants: the spectral grid in Hz for rad/s (m13), the wheelbase delay's phase sign (m14), the
    ``ln f`` Jacobian dropped from the integral (m15), the dense FRF without the tire damper's
    ``c_t y'`` (m2).

    Independent value: ``sigma^2 = int |H_f + H_r e^{-j w L / v}|^2 G_d(f/v)/v df``
    by ``scipy.integrate.quad``, with ``H = (K - w^2 M + j w C)^-1 (k_t + j w c_t)``
    from the matrices assembled by hand and ``G_d(n) = 256e-6 (n / 0.1)^-2``
    written here.  Tolerance rtol 1e-6: Simpson on 4001 log points (its
    reported error is ~1e-12) against quad to 1e-10.
    """
    mass, stiffness, damping = half_car_matrices_by_hand()
    v, length = 15.0, HC["a"] + HC["b"]
    band = (0.05, 5.0)

    def g_d(n):
        return 256e-6 * (np.asarray(n, float) / 0.1) ** -2.0

    def body_front(f):
        w = 2 * np.pi * f
        dyn = stiffness - w**2 * mass + 1j * w * damping
        rhs = np.zeros(4, complex)
        rhs[2] = HC["ktf"] + 1j * w * HC["ctf"]
        rhs[3] = (HC["ktr"] + 1j * w * HC["ctr"]) * np.exp(-1j * w * length / v)
        x = np.linalg.solve(dyn, rhs)
        return x[0] + HC["a"] * x[1], x[0] + HC["a"] * x[1] - HC["rf"] * x[2]

    def density(f, which):
        return abs(body_front(f)[which]) ** 2 * g_d(f / v) / v

    res = ss.spectral_response(half_car(tires=True).system(), g_d, speed=v, band=band,
                               outputs=["body_front", "stroke_front"])
    lo, hi = v * band[0], v * band[1]
    points = list(np.linspace(0.8, 12.0, 30))  # resolve the body and wheel resonances
    for which, name in enumerate(("body_front", "stroke_front")):
        var, _ = scipy.integrate.quad(density, lo, hi, args=(which,), points=points, limit=500,
                                      epsabs=0, epsrel=1e-11)
        assert res.rms(name) == pytest.approx(math.sqrt(var), rel=1e-6), name


# ------------------------------------------------------- ISO 2631 (m16, m17)
def _wk_by_hand(f):
    """|W_k(j 2 pi f)| from the ISO 2631-1 Table A.2 parameters, block by block."""
    s = 2j * np.pi * np.asarray(f, float)
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * x for x in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    q1, q4, q5, q6 = 1 / math.sqrt(2), 0.63, 0.91, 0.91
    hh = s**2 / (s**2 + w1 / q1 * s + w1**2)
    hl = w2**2 / (s**2 + w2 / q1 * s + w2**2)
    ht = (1 + s / w3) / (1 + s / (q4 * w4) + s**2 / w4**2)
    hs = (1 + s / (q5 * w5) + s**2 / w5**2) / (1 + s / (q6 * w6) + s**2 / w6**2) * (w5 / w6) ** 2
    return np.abs(hh * hl * ht * hs)


def test_wk_weighting_factor_is_the_iso_formula_and_table():
    """Mutant: the band-limiting low-pass with ``w2 Q1`` for ``w2 / Q1`` (m17).

    Independent values: the ISO 2631-1 Annex A formula evaluated here from the
    standard's Table A.2 parameters (rtol 1e-12), and Table 3's printed factor
    at 1 Hz (482 / 1000), to its 3-digit rounding.
    """
    f = np.array([0.1, 0.5, 1.0, 4.0, 8.0, 16.0, 50.0, 80.0, 100.0, 200.0, 400.0])
    np.testing.assert_allclose(iso2631.weighting_factor("Wk", f), _wk_by_hand(f), rtol=1e-12)
    assert iso2631.weighting_factor("Wk", 1.0) * 1000 == pytest.approx(482, abs=0.6)


def test_vdv_and_rms_of_a_weighted_sinusoid():
    """Mutant: the fourth root of VDV as a square root (m16).

    Independent value: for a steady sinusoid ``A sin(2 pi f t)`` the weighted
    signal is ``|W(f)| A sin(.)``, so ``a_w = |W| A / sqrt 2`` and
    ``VDV = |W| A (3 T / 8)^(1/4)`` over ``T``.  Tolerance rtol 2e-3: the
    filter's start-up transient left after the default settling (1e-3 of the
    slowest pole) and the part period at the end of the ~20 s evaluated
    record, at most ``1/(4 w) / (T/2) = 1e-3`` of the mean square and
    ``1.3e-3`` of ``VDV^4`` (measured: 9e-5).
    """
    f0, amp, dt = 4.0, 1.5, 1e-3
    t = np.arange(0.0, 24.0 + dt / 2, dt)
    res = iso2631.evaluate((t, amp * np.sin(2 * np.pi * f0 * t)), weighting="Wk")
    gain = _wk_by_hand(f0)
    assert res.a_w == pytest.approx(gain * amp / math.sqrt(2), rel=2e-3)
    assert res.vdv == pytest.approx(gain * amp * (3 * res.duration / 8) ** 0.25, rel=2e-3)


# ------------------------------------------------------- road holding (m18)
def test_lift_off_time_is_the_time_the_dynamic_force_exceeds_the_weight():
    """Mutant: the lift-off threshold ``+F_static`` for ``-F_static`` (m18).

    Independent value: the static load ``(m_s + m_u) g``, and the time the
    dynamic tire force spends below its negative, counted sample by sample
    here.  Tolerance: one step per lift-off at each end (the package
    interpolates the crossings, the count does not).
    """
    ms, mu = 250.0, 30.0
    car = ss.QuarterCar(ms, mu, 16e3, 160e3, 1000.0, 200.0)
    t = np.linspace(0.0, 1.0, 5001)
    dt = t[1] - t[0]
    resp = ss.simulate(car.system(), CosineBump(0.10, 0.4, start=1.0), speed=10.0, t=t, method="lsim")
    hold = ss.road_holding(resp)
    static = (ms + mu) * G0
    force = resp.output("tire_force")
    assert hold.static_load == pytest.approx(static, rel=1e-14)
    assert hold.minimum == pytest.approx(np.min(force), rel=1e-14)
    below = force < -static
    assert below.any() and not below.all()
    n_events = int(np.sum(np.diff(below.astype(int)) == 1) + below[0])
    assert len(hold.lift_offs) == n_events
    assert hold.lift_off_time == pytest.approx(np.sum(below) * dt, abs=2 * n_events * dt)


# ------------------------------------------------- Rayleigh damping (m19, m20)
def test_rayleigh_damping_ratios_are_alpha_over_2w_plus_beta_w_over_2():
    """Mutant: ``zeta = alpha / w + beta w / 2`` (m19).

    Independent value: the modal damping ratio ``phi^T C phi / (2 w)`` of
    ``C = alpha M + beta K`` with ``phi, w^2`` from ``scipy.linalg.eigh(K, M)``,
    and the closed form ``alpha/(2w) + beta w/2``.  Tolerance rtol 1e-10.
    """
    mass = np.diag([2.0, 0.5])
    stiffness = np.array([[3000.0, -1000.0], [-1000.0, 1000.0]])
    alpha, beta = 1.5, 0.003
    lam, phi = scipy.linalg.eigh(stiffness, mass)
    w = np.sqrt(lam)
    by_projection = np.diag(phi.T @ (alpha * mass + beta * stiffness) @ phi) / (2 * w)
    np.testing.assert_allclose(by_projection, alpha / (2 * w) + beta * w / 2, rtol=1e-10)
    np.testing.assert_allclose(ss.Rayleigh(alpha, beta).ratios(w), by_projection, rtol=1e-10)
    model = ss.MechanicalSystem(mass, stiffness).modal(rayleigh=(alpha, beta))
    np.testing.assert_allclose(model.damping_ratios, by_projection, rtol=1e-10)
    fit = ss.Rayleigh.from_ratios(0.05, 10.0, 0.08, 60.0)
    np.testing.assert_allclose(fit.alpha / (2 * np.array([10.0, 60.0])) + fit.beta * np.array([10.0, 60.0]) / 2,
                               [0.05, 0.08], rtol=1e-12)


def test_slightly_non_proportional_damping_is_not_proportional():
    """Mutant: the proportional-damping test with a loose tolerance (m20).

    Independent value: ``C = 0.002 K + 0.01 c_0 diag(1, 0)`` is not of the form
    ``alpha M + beta K`` (a damper on one mass only, 1 % of the damping), so
    ``C M^-1 K`` is not symmetric; ``0.8 M + 0.002 K`` is.
    """
    mass = np.diag([2.0, 0.5])
    stiffness = np.array([[3000.0, -1000.0], [-1000.0, 1000.0]])
    prop = 0.002 * stiffness
    assert ss.MechanicalSystem(mass, stiffness, 0.8 * mass + prop).is_proportionally_damped
    extra = np.diag([0.01 * prop[0, 0], 0.0])
    assert not ss.MechanicalSystem(mass, stiffness, prop + extra).is_proportionally_damped


# ------------------------------------------------------------ exceedance intervals (mutation gaps)
def test_exceedance_open_intervals_and_interpolated_crossings():
    """Intervals that start at t0 and end at the last sample, and a crossing interpolated linearly."""
    car = ss.QuarterCar.mini_baja()
    t = np.linspace(0.0, 0.5, 501)
    resp = ss.simulate(car.modal(), t=t, v0=[-1.0, 0.0], outputs=["body", "stroke"])
    y = resp.output("body")
    # the body falls from 0: above a limit halfway between its first two samples from t0, and the
    # crossing, on the straight line between those samples, is exactly at dt / 2
    lim = 0.5 * (y[0] + y[1])
    ex = ss.exceedance(resp, "body", lim, upper=True)
    assert ex.output == "body" and ex.upper is True
    assert ex.intervals[0] == pytest.approx((0.0, 0.0005), abs=1e-15)  # linear crossing: exactly dt/2
    # a limit the output never reaches from below: beyond it over the whole record, an open interval
    whole = ss.exceedance(resp, "stroke", -1.0, upper=True)
    assert whole.intervals == ((0.0, 0.5),)
    low = ss.exceedance(resp, "body", 1.0, upper=False)
    assert low.upper is False and low.intervals == ((0.0, 0.5),)
