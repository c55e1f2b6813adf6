"""A hand-built half car (heave/pitch with tires): several road inputs, rotational DOFs.

This exercises the general MechanicalSystem on the paper's second model; the
wheelbase delay and a HalfCar builder come later.
"""

import control as ct
import numpy as np
import pytest

import suspension_ss as ss

# a body of mass m and pitch inertia J, front axle a ahead of the centre of mass, rear b behind
m, J, a, b = 250.0, 180.0, 1.1, 1.3
kf, kr, cf, cr = 18e3, 20e3, 900.0, 1000.0
muf, mur, ktf, ktr = 20.0, 22.0, 150e3, 160e3


def half_car(with_tires=True):
    # coordinates: heave z (m, up), pitch p (rad, nose up), front and rear wheel
    # suspension deflections: z + a p - xf (front), z - b p - xr (rear)
    lf, lr = np.array([1, a, -1, 0]), np.array([1, -b, 0, -1])
    k = kf * np.outer(lf, lf) + kr * np.outer(lr, lr) + np.diag([0, 0, ktf, ktr])
    c = cf * np.outer(lf, lf) + cr * np.outer(lr, lr)
    return ss.MechanicalSystem(
        np.diag([m, J, muf, mur]), k, c, dof_names=["heave", "pitch", "wheel_front", "wheel_rear"],
        dof_units=["m", "rad", "m", "m"],
        road_inputs={"road_front": {"stiffness": {"wheel_front": ktf}},
                     "road_rear": {"stiffness": {"wheel_rear": ktr}}},
        name="half car")


def test_half_car_named_inputs_and_units():
    sys_ = half_car()
    g = sys_.modal(0.2).state_space()
    assert g.input_labels == ["road_front", "road_rear"]
    assert sys_.output_unit("pitch") == "rad" and sys_.output_unit("pitch_accel") == "rad/s^2"
    assert g.A.shape == (8, 8)


def test_half_car_static_gain_is_rigid_lift():
    # a steady lift of both roads by 1 lifts everything by 1 with no pitch (static equilibrium)
    g = half_car().state_space()
    h = ct.frequency_response(g, np.array([1e-8])).frdata[..., 0].real
    lift = h[:, 0] + h[:, 1]
    out = g.output_labels
    assert lift[out.index("heave")] == pytest.approx(1.0, abs=1e-9)
    assert lift[out.index("pitch")] == pytest.approx(0.0, abs=1e-9)


def test_half_car_rigid_body_limit_without_tires():
    # rigid wheels: bounce/pitch frequencies from the 2x2 body problem (closed form of the eigenvalues)
    k2 = np.array([[kf + kr, kf * a - kr * b], [kf * a - kr * b, kf * a**2 + kr * b**2]])
    body = ss.MechanicalSystem(np.diag([m, J]), k2, dof_names=["heave", "pitch"], dof_units=["m", "rad"])
    tr, det = (k2[0, 0] / m + k2[1, 1] / J), (np.linalg.det(k2) / (m * J))
    lam = np.sort([(tr - np.sqrt(tr**2 - 4 * det)) / 2, (tr + np.sqrt(tr**2 - 4 * det)) / 2])
    np.testing.assert_allclose(body.modal().eigenvalues, lam, rtol=1e-12)
