"""MechanicalSystem numerics: soft mounts, free-free, spread and near-singular masses.

Moved verbatim from tests/test_hardening_numerics.py (issue 16: tests laid out like the package)."""

from __future__ import annotations

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError

EPS = np.finfo(float).eps


def rotation(n, seed=0):
    return np.linalg.qr(np.random.default_rng(seed).normal(size=(n, n)))[0]


# ------------------------------------------------------------ 1. rigid-body modes
def test_soft_mounted_mass_keeps_its_frequency():
    """0.0316 rad/s next to 1000 rad/s (eigenvalue ratio 1e-9.5) is a real mode, not a rigid one."""
    k = np.diag([1e-3, 1e6])
    model = ss.MechanicalSystem(np.eye(2), k).modal()
    assert model.natural_frequencies == pytest.approx([np.sqrt(1e-3), 1e3], rel=1e-14)
    assert model.n_rigid_body_modes == 0


def test_grounded_soft_system_deflects_statically():
    """A grounded system's static gain is K^-1 (it drifted as a free mode before)."""
    k = np.array([[1e6 + 1e-4, -1e6], [-1e6, 1e6]])  # a stiff link on a very soft mount
    sysm = ss.MechanicalSystem(np.diag([1.0, 2.0]), k, force_inputs={"f": [0.0, 1.0]})
    h = ss.frequency_response(sysm.modal(0.05), [0.0]).complex
    static = np.linalg.solve(k, [0.0, 1.0])  # 1e4 m per N on the soft mount
    rows = [sysm.output_names.index(d) for d in sysm.dof_names]
    np.testing.assert_allclose(np.asarray(h)[rows, 0, 0].real, static, rtol=1e-6)


def test_free_free_system_has_one_rigid_mode_and_refuses_a_static_gain():
    k = 4e4 * np.array([[1.0, -1.0], [-1.0, 1.0]])
    sysm = ss.MechanicalSystem(np.diag([1.0, 3.0]), k, force_inputs={"f": [1.0, 0.0]})
    model = sysm.modal(0.1)
    assert model.n_rigid_body_modes == 1
    assert model.natural_frequencies[1] == pytest.approx(np.sqrt(4e4 * (1 + 1 / 3)), rel=1e-14)
    with pytest.raises(InvalidParameterError, match="omega=0 rad/s .* rigid-body mode"):
        ss.frequency_response(model, [0.0])


# -------------------------------------------------------- 2. ill-conditioned mass
def test_diagonal_masses_spanning_1e16_are_accepted_and_exact():
    m = [1.0, 1e16]
    model = ss.MechanicalSystem(np.diag(m), np.diag([4.0, 9e16])).modal()
    assert model.natural_frequencies == pytest.approx([2.0, 3.0], rel=1e-15)


@pytest.mark.parametrize("spread", [1e4, 1e8, 1e12])
def test_full_mass_matrix_frequencies_within_the_cond_bound(spread):
    """M = Q diag(m) Q^T, K = Q diag(k) Q^T share eigenvectors: w_i = sqrt(k_i / m_i) exactly."""
    q = rotation(3, seed=2)
    m = np.array([1.0, np.sqrt(spread), spread])
    k = np.array([3.0, 5.0 * np.sqrt(spread), 7.0 * spread]) * 1e3
    sysm = ss.MechanicalSystem((q * m) @ q.T, (q * k) @ q.T)
    exact = np.sort(k / m)
    lam = sysm.modal().eigenvalues
    # the sygv bound: |lambda - lambda_exact| <= c N eps ||K|| ||M^-1|| (c = 100 covers the assembly)
    bound = 100 * 3 * EPS * k.max() / m.min()
    assert np.max(np.abs(lam - exact)) <= bound
    assert bound / exact.max() <= 100 * 3 * EPS * spread  # the stated cond(M) eps accuracy


def test_full_mass_matrix_singular_to_working_precision_is_refused_as_such():
    q = rotation(2, seed=3)
    with pytest.raises(InvalidParameterError, match="mass is singular to working precision.*condition number"):
        ss.MechanicalSystem((q * [1.0, 1e17]) @ q.T, np.eye(2))


def test_negative_mass_is_refused_as_not_positive():
    with pytest.raises(InvalidParameterError, match="mass is not positive definite.*every mass"):
        ss.MechanicalSystem(np.diag([1.0, -1.0]), np.eye(2))


def test_proportional_damping_detected_with_a_full_mass_matrix():
    q = rotation(3, seed=4)
    m = (q * [1.0, 1e3, 1e6]) @ q.T
    k = (q * [1e3, 1e5, 1e9]) @ q.T
    assert ss.MechanicalSystem(m, k, damping=0.2 * m + 1e-3 * k).is_proportionally_damped
    c = np.diag([10.0, 0.0, 0.0])
    assert not ss.MechanicalSystem(m, k, damping=c).is_proportionally_damped
