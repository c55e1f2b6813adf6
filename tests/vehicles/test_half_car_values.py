"""HalfCar numbers against hand-built matrices, loads and an independent integration.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import suspension_ss as ss
from suspension_ss.roads import CosineBump

G0 = 9.80665  # standard gravity (m/s^2), the package's g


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
    (``body - road`` for rigid tires), ``stroke = r (body - wheel)``.  Tolerance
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
        "stroke_front": HC["rf"] * (body_f - wheel_f),  # the shock's length change, zero for a rigid lift
        "stroke_rear": HC["rr"] * (body_r - wheel_r),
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
