"""HalfCar builder: closed forms for decoupled heave/pitch, Olley's dynamic index and centres."""

import numpy as np
import pytest

import suspension_ss as ss

from tests.vehicles.test_half_car_system import J, a, b, cf, cr, half_car, ktf, ktr, kf, kr, m, muf, mur


def test_decoupled_heave_and_pitch_closed_form():
    # k_f a = k_r b: no static coupling, w_h^2 = (k_f + k_r)/m and w_p^2 = (k_f a^2 + k_r b^2)/J
    car = ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3)
    lam = car.modal().eigenvalues
    np.testing.assert_allclose(np.sort(lam), np.sort([22e3 / 200, (10e3 * 1.44 + 12e3 * 1.0) / 150]), rtol=1e-13)
    # the heave mode has no pitch: its node is at infinity
    assert np.isinf(car.oscillation_centres()[0])


def test_matches_hand_built_system_with_tires():
    car = ss.HalfCar(m, J, a, b, kf, kr, cf, cr, muf, mur, ktf, ktr)
    ref = half_car()
    np.testing.assert_allclose(car.system().stiffness, ref.stiffness, rtol=1e-14)
    np.testing.assert_allclose(car.system().damping, ref.damping, rtol=1e-14)
    np.testing.assert_allclose(car.system().road_stiffness, ref.road_stiffness)
    assert car.system().dof_names == ref.dof_names
    assert "tire_force_front" in car.system().output_names


def test_dynamic_index_one_puts_centres_over_the_axles():
    # Olley: with J = m a b (DI = 1) the two body modes have their nodes at the axles
    a_, b_, m_ = 1.1, 1.4, 240.0
    car = ss.HalfCar(m_, m_ * a_ * b_, a_, b_, 15e3, 19e3)
    assert car.dynamic_index == pytest.approx(1.0)
    centres = np.sort(car.oscillation_centres())
    np.testing.assert_allclose(centres, [-b_, a_], rtol=1e-12)
    # and each end then rides at its own frequency sqrt(k / m_axle), m_front = m b/(a+b)
    w = np.sort(car.modal().natural_frequencies)
    expected = np.sort([np.sqrt(15e3 / (m_ * b_ / (a_ + b_))), np.sqrt(19e3 / (m_ * a_ / (a_ + b_)))])
    np.testing.assert_allclose(w, expected, rtol=1e-12)


def test_without_tires_road_drives_body_through_springs():
    car = ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3, 500, 600)
    sysm = car.system()
    assert sysm.road_names == ("road_front", "road_rear")
    np.testing.assert_allclose(sysm.road_stiffness, [[10e3, 12e3], [1.2 * 10e3, -1.0 * 12e3]])
    np.testing.assert_allclose(sysm.road_damping, [[500, 600], [1.2 * 500, -1.0 * 600]])
    assert {"suspension_travel_front", "body_rear", "heave_accel", "pitch_accel"} <= set(sysm.output_names)


def test_bad_half_car_inputs():
    with pytest.raises(ss.InvalidParameterError, match="missing"):
        ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3, front_unsprung_mass=20)
    with pytest.raises(ss.UnitError, match="pitch_inertia=150 kilogram.*expected a inertia"):
        ss.HalfCar(200, "150 kg", 1.2, 1.0, 10e3, 12e3)
    with pytest.raises(ss.InvalidParameterError, match="front_distance=-1.2"):
        ss.HalfCar(200, 150, -1.2, 1.0, 10e3, 12e3)
    with pytest.raises(ss.InvalidParameterError, match="without tires"):
        ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3, front_tire_damping=100)
