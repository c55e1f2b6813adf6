"""Damping: Rayleigh ratios, coupling ratio and proportionality against closed forms.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import suspension_ss as ss

# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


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
