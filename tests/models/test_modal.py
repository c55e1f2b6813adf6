"""Modal analysis against closed forms, the paper and scipy.linalg.eigh(K, M)."""

import numpy as np
import pytest
import scipy.linalg

import suspension_ss as ss
from tests.references import INMAN_MASS, INMAN_STIFFNESS, MINI_BAJA_OMEGA
from tests.conftest import mac


def test_inman_textbook_frequencies():
    # Inman, Engineering Vibration: M = diag(9, 1), K = [[27, -3], [-3, 3]] -> w = sqrt(2), 2 rad/s
    model = ss.MechanicalSystem(INMAN_MASS, INMAN_STIFFNESS).modal()
    np.testing.assert_allclose(model.natural_frequencies, [np.sqrt(2), 2.0], rtol=1e-14)
    # Inman's normalised eigenvectors of Y are (1, 1)/sqrt(2) and (-1, 1)/sqrt(2)
    assert mac(model.modal_matrix[:, 0], [1, 1]) == pytest.approx(1, abs=1e-14)
    assert mac(model.modal_matrix[:, 1], [-1, 1]) == pytest.approx(1, abs=1e-14)


def test_paper_quarter_car_frequencies_and_mode_shapes():
    # Paper, Figure 7: shape = M^-1/2 P = [[0.112, -0.012], [0.052, 0.475]] kg^-0.5 (printed to 3 decimals);
    # worked-out natural frequencies 8.705 and 74.98 rad/s (reference README)
    model = ss.QuarterCar.mini_baja().modal()
    w, f = model.natural_frequencies, model.natural_frequencies_hz
    # each value to the digits printed: half a unit in the last place
    assert abs(w[0] - MINI_BAJA_OMEGA[0]) <= 5e-4 and abs(w[1] - MINI_BAJA_OMEGA[1]) <= 5e-3
    assert abs(f[0] - 1.385) <= 5e-4 and abs(f[1] - 11.93) <= 5e-3
    # second way: the 2-DOF characteristic equation m_s m_u w^4 - (m_s (k_s + k_t) + m_u k_s) w^2 + k_s k_t = 0
    car = ss.QuarterCar.mini_baja()
    ms, mu, ks, kt = car.sprung_mass, car.unsprung_mass, car.suspension_stiffness, car.tire_stiffness
    roots = np.sort(np.roots([ms * mu, -(ms * (ks + kt) + mu * ks), ks * kt]).real)
    np.testing.assert_allclose(w, np.sqrt(roots), rtol=1e-12)
    np.testing.assert_allclose(model.mode_shapes, [[0.112, -0.012], [0.052, 0.475]], atol=5e-4)
    np.testing.assert_allclose(model.damping_ratios, [0.5, 0.15])


def test_paper_wheel_rate_closed_form():
    # k_s = (l1/l2) k_shock cos(theta) with 200 lbf/in = 35025.367 N/m, 8/14 and 56 deg
    car = ss.QuarterCar.mini_baja()
    expected = (8 / 14) * 200 * 4.4482216152605 / 0.0254 * np.cos(np.radians(56))
    assert car.suspension_stiffness == pytest.approx(expected, rel=1e-12)
    standard = ss.QuarterCar.from_linkage(
        "5.4 slug", "0.3 slug", "200 lbf/in", "75 lbf/in",
        mount_distance="8 in", arm_length="14 in", shock_angle="56 deg")
    assert standard.suspension_stiffness == pytest.approx(expected * (8 / 14) * np.cos(np.radians(56)), rel=1e-12)


def random_system(rng, n, full_mass=False):
    a = rng.standard_normal((n, n))
    m = a @ a.T + n * np.eye(n) if full_mass else np.diag(rng.uniform(0.5, 5, n))
    b = rng.standard_normal((n, n))
    k = b @ b.T + 0.1 * np.eye(n)
    return m, k


@pytest.mark.parametrize("full_mass", [False, True])
@pytest.mark.parametrize("n", [1, 3, 6])
def test_against_scipy_generalised_eigh(n, full_mass):
    rng = np.random.default_rng(n + 10 * full_mass)
    m, k = random_system(rng, n, full_mass)
    model = ss.MechanicalSystem(m, k).modal()
    lam, vec = scipy.linalg.eigh(k, m)  # independent: generalised problem, no M^-1/2
    np.testing.assert_allclose(model.eigenvalues, lam, rtol=1e-10)
    s = model.mode_shapes
    for i in range(n):  # scipy's vectors are M-normalised too: same up to sign
        assert mac(s[:, i], vec[:, i]) == pytest.approx(1, abs=1e-10)
        np.testing.assert_allclose(np.abs(s[:, i]), np.abs(vec[:, i]), atol=1e-10 * np.abs(vec).max())
    np.testing.assert_allclose(s.T @ m @ s, np.eye(n), atol=1e-12)
    np.testing.assert_allclose(s.T @ k @ s, np.diag(lam), atol=1e-10 * lam.max())


def test_sign_convention_largest_entry_positive():
    rng = np.random.default_rng(3)
    m, k = random_system(rng, 4, True)
    s = ss.MechanicalSystem(m, k).modal().mode_shapes
    for col in s.T:
        assert col[np.argmax(np.abs(col))] > 0


def test_repeated_frequencies_give_orthonormal_basis():
    # three identical uncoupled oscillators: w = 2 rad/s three times
    model = ss.MechanicalSystem(np.eye(3) * 2.0, np.eye(3) * 8.0).modal()
    np.testing.assert_allclose(model.natural_frequencies, [2, 2, 2], rtol=1e-14)
    np.testing.assert_allclose(model.modal_matrix.T @ model.modal_matrix, np.eye(3), atol=1e-14)


def test_rigid_body_mode_is_exactly_zero():
    # two masses joined by one spring, free in space: w = 0 and sqrt(k (m1 + m2) / (m1 m2))
    m1, m2, k = 2.0, 3.0, 60.0
    model = ss.MechanicalSystem(np.diag([m1, m2]), [[k, -k], [-k, k]]).modal(0.1)
    assert model.natural_frequencies[0] == 0.0
    assert model.natural_frequencies[1] == pytest.approx(np.sqrt(k * (m1 + m2) / (m1 * m2)), rel=1e-14)
    assert mac(model.mode_shapes[:, 0], [1, 1]) == pytest.approx(1, abs=1e-14)
    # a rigid mode carries no viscous damping from a ratio: 2 zeta w = 0
    assert model.modal_damping[0] == 0.0 and model.damping_ratios[0] == 0.0


def test_rayleigh_damping_ratios_and_projection_agree():
    m, k = np.array(INMAN_MASS), np.array(INMAN_STIFFNESS)
    ray = ss.Rayleigh(alpha=0.2, beta=0.05)
    model = ss.MechanicalSystem(m, k).modal(ray)
    w = np.array([np.sqrt(2), 2.0])
    np.testing.assert_allclose(model.damping_ratios, 0.2 / (2 * w) + 0.05 * w / 2, rtol=1e-14)
    # the same C = alpha M + beta K given physically is proportional: projection is exact
    projected = ss.MechanicalSystem(m, k, 0.2 * m + 0.05 * k).modal()
    assert projected.damping_source == "projection"
    np.testing.assert_allclose(projected.modal_damping, model.modal_damping, rtol=1e-13)
    assert projected.coupling_ratio < 1e-13
    assert projected.system.is_proportionally_damped


def test_rayleigh_from_ratios_hits_targets():
    ray = ss.Rayleigh.from_ratios(0.05, 10.0, 0.1, 100.0)
    np.testing.assert_allclose(ray.ratios([10.0, 100.0]), [0.05, 0.1], rtol=1e-13)


def test_projection_reports_coupling_of_physical_dampers():
    # the Mini-Baja's physical dampers are not proportional (errata note 5)
    car = ss.QuarterCar.mini_baja()
    model = car.system().modal()
    s = model.mode_shapes
    full = s.T @ car.system().damping @ s
    np.testing.assert_allclose(model.modal_damping, np.diag(full), rtol=1e-14)
    np.testing.assert_allclose(model.damping_coupling, full - np.diag(np.diag(full)), atol=1e-12)
    assert model.coupling_ratio > 0.01
    assert not car.system().is_proportionally_damped


def test_over_and_critically_damped_modes_are_valid():
    model = ss.MechanicalSystem(INMAN_MASS, INMAN_STIFFNESS).modal([1.0, 2.5])
    np.testing.assert_allclose(model.damping_ratios, [1.0, 2.5])
    assert np.all(np.isnan(model.damped_frequencies))
    under = ss.MechanicalSystem(INMAN_MASS, INMAN_STIFFNESS).modal(0.6)
    # errata note 1: w_d = w sqrt(1 - zeta^2), not w sqrt(1 - zeta)
    np.testing.assert_allclose(under.damped_frequencies, [np.sqrt(2) * 0.8, 1.6], rtol=1e-14)


def test_undamped_system_without_zeta():
    model = ss.MechanicalSystem(INMAN_MASS, INMAN_STIFFNESS).modal()
    assert model.damping_source == "undamped"
    np.testing.assert_array_equal(model.modal_damping, 0.0)


def test_modal_inputs_are_modal_force_columns():
    car = ss.QuarterCar.mini_baja()
    model = car.modal()
    s = model.mode_shapes
    mi = model.modal_inputs["road"]
    # F = [0, c_t y' + k_t y]; F_r = P^T M^-1/2 F = S^T F
    np.testing.assert_allclose(mi.gain, s.T @ [0, car.tire_stiffness], rtol=1e-14)
    np.testing.assert_allclose(mi.rate_gain, s.T @ [0, car.tire_damping], rtol=1e-14)
    np.testing.assert_allclose(model.mode_shapes, model.mass_inv_sqrt @ model.modal_matrix)


def test_equivalent_damping_matrix_reproduces_modal_damping():
    model = ss.QuarterCar.mini_baja().modal()
    c = model.equivalent_damping_matrix()
    s = model.mode_shapes
    np.testing.assert_allclose(s.T @ c @ s, np.diag(model.modal_damping), atol=1e-10 * c.max())


def test_rayleigh_keyword_is_the_same_damping():
    sys_ = ss.MechanicalSystem(INMAN_MASS, INMAN_STIFFNESS)
    a = sys_.modal(rayleigh=(0.1, 0.02))
    b = sys_.modal(ss.Rayleigh(0.1, 0.02))
    np.testing.assert_array_equal(a.modal_damping, b.modal_damping)
    # 2 zeta w = alpha + beta w^2 at w = sqrt(2): zeta = (0.1 + 0.04) / (2 sqrt(2))
    assert a.damping_ratios[0] == pytest.approx(0.14 / (2 * np.sqrt(2)), rel=1e-14)
    assert ss.QuarterCar.mini_baja().modal(rayleigh=(0.0, 0.001)).damping_source == "rayleigh"
    with pytest.raises(ss.InvalidParameterError, match="both given"):
        sys_.modal(0.1, rayleigh=(0.1, 0.02))
    with pytest.raises(ss.ParameterTypeError, match="rayleigh=0.1: expected"):
        sys_.modal(rayleigh=0.1)
