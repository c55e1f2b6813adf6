"""Half-car spectral RMS against quadrature of a hand-built FRF.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import suspension_ss as ss

# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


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
        return x[0] + HC["a"] * x[1], HC["rf"] * (x[0] + HC["a"] * x[1] - x[2])  # stroke: r (body - wheel)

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
