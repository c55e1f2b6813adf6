"""Complex modes of the damped full-state model against closed forms and second methods."""

import dataclasses
import pickle

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.models.complex_modes import ComplexModes, complex_modes, mac, quadratic_eigen, zero_root_count
from tests.references import INMAN_STIFFNESS

INMAN_M = np.diag([9.0, 1.0])
INMAN_K = np.array(INMAN_STIFFNESS)


def _sdof(m, k, c):
    return ss.MechanicalSystem([[m]], [[k]], [[c]]).complex_modes()


# ------------------------------------------------------------------ one degree of freedom
@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.3, 0.99])
def test_single_dof_under_damped_closed_form(zeta):
    m, k = 2.5, 1.6e4
    w = np.sqrt(k / m)
    modes = _sdof(m, k, 2 * zeta * w * m)
    assert modes.natural_frequencies[0] == pytest.approx(w, rel=1e-12)
    assert modes.damping_ratios[0] == pytest.approx(zeta, rel=1e-12, abs=1e-15)
    assert modes.damped_frequencies[0] == pytest.approx(w * np.sqrt(1 - zeta**2), rel=1e-12)
    assert modes.eigenvalues[0] == pytest.approx(complex(-zeta * w, w * np.sqrt(1 - zeta**2)), rel=1e-12)
    assert modes.roots[0, 1] == np.conj(modes.roots[0, 0])
    assert modes.oscillating[0]
    assert modes.natural_frequencies_hz[0] == pytest.approx(w / (2 * np.pi), rel=1e-12)
    assert modes.damped_frequencies_hz[0] == pytest.approx(modes.damped_frequencies[0] / (2 * np.pi), rel=1e-14)
    assert modes.decay_rates[0] == pytest.approx(zeta * w, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("zeta", [1.0, 1.5, 4.0])
def test_single_dof_critically_and_over_damped_is_one_mode_with_its_two_real_roots(zeta):
    # s^2 + 2 zeta w s + w^2 = 0: roots -w (zeta -/+ sqrt(zeta^2 - 1)); w = sqrt(l1 l2), zeta = -(l1 + l2) / 2w
    m, k = 1.3, 900.0
    w = np.sqrt(k / m)
    modes = _sdof(m, k, 2 * zeta * w * m)
    assert modes.n_modes == 1
    assert modes.natural_frequencies[0] == pytest.approx(w, rel=1e-12)
    assert modes.damping_ratios[0] == pytest.approx(zeta, rel=1e-12)
    if zeta > 1:
        slow, fast = -w * (zeta - np.sqrt(zeta**2 - 1)), -w * (zeta + np.sqrt(zeta**2 - 1))
        np.testing.assert_allclose(modes.roots[0].real, [slow, fast], rtol=1e-12)
        assert np.all(modes.roots[0].imag == 0)
        assert not modes.oscillating[0]
        assert modes.damped_frequencies[0] == 0.0
    else:  # the double root: whether LAPACK splits it real or complex, w_d is at round-off level
        assert modes.damped_frequencies[0] < 1e-6 * w


# ------------------------------------------------------------ proportional damping = modal()
def _random_system(n, seed):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(n, n))
    mass = a @ a.T + n * np.eye(n)  # full (non-diagonal) mass matrix
    b = rng.normal(size=(n, n))
    stiffness = 1e3 * (b @ b.T + 0.1 * np.eye(n))
    return mass, stiffness


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("rayleigh", [(0.5, 2e-3), (0.0, 1e-2), (3.0, 0.0)])
def test_rayleigh_damping_equals_modal_to_1e_10(seed, rayleigh):
    mass, stiffness = _random_system(4, seed)
    alpha, beta = rayleigh
    sysm = ss.MechanicalSystem(mass, stiffness, alpha * mass + beta * stiffness)
    assert sysm.is_proportionally_damped
    modal, modes = sysm.modal(), sysm.complex_modes()
    np.testing.assert_allclose(modes.natural_frequencies, modal.natural_frequencies, rtol=1e-10)
    np.testing.assert_allclose(modes.damping_ratios, modal.damping_ratios, rtol=1e-10)
    for i in range(4):
        assert mac(modes.shapes[:, i], modal.mode_shapes[:, i]) == pytest.approx(1.0, abs=1e-10)
    # same scaling (S^T M S = I) and sign convention as ModalModel.mode_shapes
    np.testing.assert_allclose(modes.shapes, modal.mode_shapes, atol=1e-10 * np.abs(modal.mode_shapes).max())


@pytest.mark.parametrize("zeta", [(0.02, 0.3, 0.7), (0.1, 1.5, 3.0), (2.0, 2.5, 0.4), (1.2, 1.7, 2.2)])
def test_modal_equivalent_damping_including_over_damped_modes(zeta):
    # C = M S diag(2 zeta w) S^T M is proportional with exactly these ratios; several over-damped
    # modes exercise the pairing of real roots by shape
    mass, stiffness = _random_system(3, 7)
    modal = ss.MechanicalSystem(mass, stiffness).modal(zeta)
    sysm = modal.full_state_system()
    modes = sysm.complex_modes()
    np.testing.assert_allclose(modes.natural_frequencies, modal.natural_frequencies, rtol=1e-10)
    np.testing.assert_allclose(modes.damping_ratios, zeta, rtol=1e-10)
    np.testing.assert_array_equal(modes.oscillating, np.array(zeta) < 1)
    for i in range(3):
        assert mac(modes.shapes[:, i], modal.mode_shapes[:, i]) == pytest.approx(1.0, abs=1e-10)
        if zeta[i] > 1:  # both real roots of an over-damped proportional mode share its shape
            assert mac(modes.root_shapes[:, i, 1], modal.mode_shapes[:, i]) == pytest.approx(1.0, abs=1e-10)


def test_inman_textbook_undamped():
    # Inman, Engineering Vibration: w = sqrt(2) and 2 rad/s; undamped: zeta exactly 0, w_d = w
    modes = ss.MechanicalSystem(INMAN_M, INMAN_K).complex_modes()
    np.testing.assert_allclose(modes.natural_frequencies, [np.sqrt(2), 2.0], rtol=1e-13)
    np.testing.assert_array_equal(modes.damping_ratios, [0.0, 0.0])
    np.testing.assert_allclose(modes.damped_frequencies, [np.sqrt(2), 2.0], rtol=1e-13)


# ------------------------------------------------------------------- the quarter car
def _quartic_roots(car):
    # det(l^2 M + l C + K) of the quarter car, written out by hand
    ms, mu, ks, kt = car.sprung_mass, car.unsprung_mass, car.suspension_stiffness, car.tire_stiffness
    cs, ct = car.suspension_damping, car.tire_damping
    coeffs = [ms * mu, ms * (cs + ct) + mu * cs, ms * (ks + kt) + mu * ks + cs * ct, cs * kt + ct * ks, ks * kt]
    return np.roots(coeffs)


def test_mini_baja_roots_match_the_characteristic_quartic():
    car = ss.QuarterCar.mini_baja()
    modes = car.system().complex_modes()
    truth = _quartic_roots(car)
    got = modes.roots.ravel()
    for r in truth:
        assert np.min(np.abs(got - r)) <= 1e-10 * abs(r)
    # a third method: the state matrix of python-control's full-state model
    eig = np.linalg.eigvals(car.state_space().A)
    for r in eig:
        assert np.min(np.abs(got - r)) <= 1e-9 * abs(r)


def test_mini_baja_physical_damper_ratios():
    # The physical dampers (700 kg/s at the shock through the paper's rate factor, 110 kg/s tire)
    # give (0.0630, 0.5205): not the paper's assumed modal ratios (0.5, 0.15), a different car.
    modes = ss.QuarterCar.mini_baja().system().complex_modes()
    np.testing.assert_allclose(modes.damping_ratios, [0.063018, 0.520476], atol=5e-6)
    np.testing.assert_allclose(modes.natural_frequencies_hz, [1.38722, 11.9186], rtol=1e-5)
    # close to, but not, the projected modal ratios of the non-proportional system
    projected = ss.QuarterCar.mini_baja().system().modal().damping_ratios
    assert not np.allclose(modes.damping_ratios, projected, rtol=1e-4)
    assert np.allclose(modes.damping_ratios, projected, rtol=2e-3)


def test_shapes_solve_the_quadratic_problem_and_are_normalised():
    sysm = ss.QuarterCar.mini_baja().system()
    m, k, c = sysm.mass, sysm.stiffness, sysm.damping
    modes = sysm.complex_modes()
    for i in range(modes.n_modes):
        for j in range(2):
            lam, phi = modes.roots[i, j], modes.root_shapes[:, i, j]
            residual = (lam**2 * m + lam * c + k) @ phi
            assert np.linalg.norm(residual) <= 1e-10 * np.linalg.norm(k) * np.linalg.norm(phi)
            assert np.vdot(phi, m @ phi).real == pytest.approx(1.0, rel=1e-12)
        phi = modes.shapes[:, i]
        big = np.argmax(np.abs(phi))
        assert phi[big].imag == 0 and phi[big].real > 0
        np.testing.assert_array_equal(modes.root_shapes[:, i, 1], np.conj(phi))
    # the shapes are genuinely complex for the non-proportional car
    assert np.max(np.abs(modes.shapes.imag)) > 1e-3 * np.max(np.abs(modes.shapes))
    # ascending natural frequency
    assert np.all(np.diff(modes.natural_frequencies) > 0)


def test_generalised_pencil_matches_the_state_matrix():
    sysm = ss.QuarterCar.mini_baja().system()
    lam, _ = quadratic_eigen(sysm.mass, sysm.stiffness, sysm.damping)
    n = sysm.n_dof
    minv = np.linalg.inv(sysm.mass)
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ sysm.stiffness, -minv @ sysm.damping]])
    np.testing.assert_allclose(np.sort_complex(lam), np.sort_complex(np.linalg.eigvals(a)), rtol=1e-12)


def test_heavy_suspension_damping_keeps_slow_real_roots():
    # a very stiff damper: the over-damped relative mode has a slow root ~ k/c far below its fast
    # root ~ c/m; it is a genuine root, not a rigid-body zero
    car = dataclasses.replace(ss.QuarterCar.mini_baja(), linkage=None, suspension_damping=1e6)
    modes = car.system().complex_modes()
    assert np.all(modes.roots != 0)
    for r in _quartic_roots(car):
        assert np.min(np.abs(modes.roots.ravel() - r)) <= 1e-8 * abs(r)
    assert np.all(np.isfinite(modes.damping_ratios))
    assert not modes.oscillating[1] and modes.damping_ratios[1] > 1
    # locked together the masses ride the tire: w -> sqrt(k_t / (m_s + m_u))
    w_locked = np.sqrt(car.tire_stiffness / (car.sprung_mass + car.unsprung_mass))
    assert modes.natural_frequencies[0] == pytest.approx(w_locked, rel=1e-3)


# ------------------------------------------------------------------- rigid-body modes
def test_undamped_rigid_body_mode_has_zero_frequency_and_ratio():
    # two masses joined by a spring, free in space: w = 0 and sqrt(k (1/m1 + 1/m2))
    m1, m2, k = 2.0, 3.0, 600.0
    sysm = ss.MechanicalSystem(np.diag([m1, m2]), [[k, -k], [-k, k]])
    assert zero_root_count(sysm.mass, sysm.stiffness, sysm.damping) == 2
    modes = sysm.complex_modes()
    assert modes.natural_frequencies[0] == 0.0
    assert modes.damping_ratios[0] == 0.0
    np.testing.assert_array_equal(modes.roots[0], [0, 0])
    assert modes.natural_frequencies[1] == pytest.approx(np.sqrt(k * (1 / m1 + 1 / m2)), rel=1e-12)
    assert mac(modes.shapes[:, 0], [1.0, 1.0]) == pytest.approx(1.0, abs=1e-12)


def test_damped_rigid_body_mode_has_infinite_ratio_like_modal():
    # a mass on a damper to ground, no spring: roots 0 and -c/m
    modes = _sdof(4.0, 0.0, 10.0)
    np.testing.assert_allclose(modes.roots[0], [0.0, -2.5], rtol=1e-13)
    assert modes.natural_frequencies[0] == 0.0
    assert modes.damping_ratios[0] == np.inf
    assert ss.MechanicalSystem([[4.0]], [[0.0]], [[10.0]]).modal().damping_ratios[0] == np.inf
    # two free masses joined only by a damper: roots 0, 0, 0 and -c (1/m1 + 1/m2)
    sysm = ss.MechanicalSystem(np.diag([1.0, 2.0]), np.zeros((2, 2)), [[3.0, -3.0], [-3.0, 3.0]])
    modes = sysm.complex_modes()
    assert np.count_nonzero(modes.roots == 0) == 3
    assert np.min(modes.roots.real) == pytest.approx(-3.0 * 1.5, rel=1e-12)
    assert sorted(modes.damping_ratios.tolist()) == [0.0, np.inf]


# ------------------------------------------------------------------- result object
def test_result_is_frozen_read_only_and_pickles():
    modes = ss.QuarterCar.mini_baja().system().complex_modes()
    assert isinstance(modes, ComplexModes)
    with pytest.raises(dataclasses.FrozenInstanceError):
        modes.roots = None
    for arr in (modes.roots, modes.shapes, modes.root_shapes):
        with pytest.raises(ValueError, match="read-only"):
            arr[0] = 0
    again = pickle.loads(pickle.dumps(modes))
    np.testing.assert_array_equal(again.roots, modes.roots)
    assert "ComplexModes" in repr(modes) and "Mini-Baja" in repr(modes)
    # the method is a thin call of the function
    np.testing.assert_array_equal(complex_modes(ss.QuarterCar.mini_baja().system()).roots, modes.roots)


def test_mac_is_invariant_to_complex_scaling():
    a = np.array([1 + 2j, -0.5j, 3.0])
    assert mac(a, (2 - 1j) * a) == pytest.approx(1.0, abs=1e-15)
    assert mac([1.0, 0.0], [0.0, 1.0]) == 0.0
    assert mac([1.0, 1.0], [1.0, 0.0]) == pytest.approx(0.5, abs=1e-15)
