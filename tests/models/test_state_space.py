"""Named state-space realisations: modal blocks vs the full-state model."""

import control as ct
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import suspension_ss as ss

OMEGA = np.logspace(-1, 3.5, 300)


def frf(sys, omega=OMEGA):
    return ct.frequency_response(sys, np.asarray(omega)).frdata


def assert_same_frf(g1, g2, rtol=1e-9):
    assert g1.output_labels == g2.output_labels and g1.input_labels == g2.input_labels
    h1, h2 = frf(g1), frf(g2)
    scale = np.max(np.abs(h2), axis=2, keepdims=True)  # relative to each channel's peak
    scale[scale == 0] = 1.0
    assert np.max(np.abs(h1 - h2) / scale) <= rtol


def test_modal_A_is_block_diagonal_companion():
    model = ss.QuarterCar.mini_baja().modal()
    a = model.state_space().A
    lam, c = model.eigenvalues, model.modal_damping  # lambda = w^2
    expected = np.zeros((4, 4))
    for i in range(2):
        expected[2 * i:2 * i + 2, 2 * i:2 * i + 2] = [[0, 1], [-lam[i], -c[i]]]
    np.testing.assert_array_equal(a, expected)
    assert model.state_space().state_labels == ["r1", "w1", "r2", "w2"]


def test_quarter_car_signals_are_named():
    car = ss.QuarterCar.mini_baja()
    g = car.modal().state_space()
    assert g.input_labels == ["road"]
    for name in ("body", "wheel", "stroke", "body_accel", "tire_deflection"):
        assert name in g.output_labels
    full = car.state_space()
    assert full.state_labels == ["x_body", "x_wheel", "w_body", "w_wheel"]
    for name in ("body", "wheel", "stroke", "body_accel"):
        assert name in full.output_labels
    # the tire force needs the road rate directly: only with road_rate_inputs
    assert "tire_force" in car.system().rate_dependent_outputs
    withrate = car.state_space(road_rate_inputs=True)
    assert withrate.input_labels == ["road", "road_rate"] and "tire_force" in withrate.output_labels


def test_modal_and_full_state_frequency_responses_agree():
    # with modal damping, the full-state model built with the equivalent damping matrix is the same system
    model = ss.QuarterCar.mini_baja().modal()
    assert_same_frf(model.state_space(), model.full_state_system().state_space(), rtol=1e-9)
    assert_same_frf(model.state_space(road_rate_inputs=True),
                    model.full_state_system().state_space(road_rate_inputs=True), rtol=1e-9)


def test_body_transmissibility_closed_form_for_quarter_car():
    # X_b/Y from the two equations of motion solved by hand at each s (independent of the realisation)
    car = ss.QuarterCar.mini_baja()
    ms, mu, ks, kt = car.sprung_mass, car.unsprung_mass, car.suspension_stiffness, car.tire_stiffness
    cs, ctire = car.suspension_damping, car.tire_damping
    s = 1j * OMEGA
    zs, zt = cs * s + ks, ctire * s + kt
    det = (ms * s**2 + zs) * (mu * s**2 + zs + zt) - zs**2
    hb = zs * zt / det
    h = frf(car.state_space()["body", "road"])[0, 0]
    np.testing.assert_allclose(h, hb, rtol=1e-10)


def test_force_input_and_dof_names():
    sys_ = ss.MechanicalSystem(np.diag([2.0, 1.0]), [[30, -10], [-10, 10]], force_inputs={"F2": "x2"})
    g = sys_.modal(0.05).state_space()
    assert g.input_labels == ["F2"] and g.output_labels[:3] == ["x1", "x1_vel", "x1_accel"]
    # static compliance: X = K^-1 F
    dc = ct.frequency_response(g["x1", "F2"], np.array([1e-6])).frdata[0, 0, 0].real
    assert dc == pytest.approx(np.linalg.solve([[30, -10], [-10, 10]], [0, 1])[0], rel=1e-9)


def test_initial_state_maps_physical_conditions():
    model = ss.QuarterCar.mini_baja().modal()
    x0, v0 = np.array([0.01, -0.002]), np.array([0.1, 0.3])
    z = model.initial_state(x0, v0)
    s = model.mode_shapes
    np.testing.assert_allclose(s @ z[0::2], x0, atol=1e-15)
    np.testing.assert_allclose(s @ z[1::2], v0, atol=1e-14)  # road0 = 0: w = r'
    with pytest.raises(ss.InvalidParameterError, match=r"x0 has shape \(3,\): expected 2 values, one per degree"):
        model.initial_state([0.0, 0.0, 0.0])
    with pytest.raises(ss.InvalidParameterError, match=r"road0 has shape \(2,\).*one per road input \['road'\]"):
        model.initial_state(road0=[0.0, 0.0])
    # the road-rate shift: w = r' - g_c y, so a road at y0 lowers w by g_c y0
    shifted = model.initial_state(road0=[0.1])
    np.testing.assert_allclose(shifted[1::2], -model.modal_inputs["road"].rate_gain * 0.1, rtol=1e-15)


@st.composite
def spd_systems(draw):
    n = draw(st.integers(1, 4))
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    m = a @ a.T + n * np.eye(n)
    b = rng.standard_normal((n, n))
    k = b @ b.T + 0.5 * np.eye(n)
    zeta = rng.uniform(0.02, 1.5, n)
    kr = rng.uniform(0, 5, n)
    cr = rng.uniform(0, 0.5, n)
    kk = k + np.diag(kr)
    return ss.MechanicalSystem(m, kk, dof_names=[f"d{i}" for i in range(n)],
                               road_inputs={"road": ss.RoadInput(kr, cr)},
                               force_inputs={"F": rng.standard_normal(n)}), zeta


@settings(max_examples=25, deadline=None)
@given(spd_systems())
def test_property_orthogonality_reconstruction_and_frf(data):
    system, zeta = data
    model = system.modal(zeta)
    n = system.n_dof
    s, p = model.mode_shapes, model.modal_matrix
    np.testing.assert_allclose(p.T @ p, np.eye(n), atol=1e-10)
    np.testing.assert_allclose(s.T @ system.mass @ s, np.eye(n), atol=1e-10)
    # reconstruction: K = M S diag(w^2) S^T M
    ms = system.mass @ s
    np.testing.assert_allclose(ms @ np.diag(model.eigenvalues) @ ms.T, system.stiffness,
                               atol=1e-9 * np.abs(system.stiffness).max())
    assert_same_frf(model.state_space(), model.full_state_system().state_space(), rtol=1e-8)


def test_feedthrough_is_exactly_zero_where_the_physics_says_so():
    # the body has no damper to the road, so body_vel has no road feedthrough: exactly, not 1e-16
    g = ss.QuarterCar.mini_baja().modal().state_space()
    d = g.D[g.output_labels.index("body_vel"), 0]
    assert d == 0.0
    assert g.D[g.output_labels.index("wheel_vel"), 0] != 0.0  # c_t / m_u through w = r' - g_c y
