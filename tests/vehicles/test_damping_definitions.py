"""Two damping ratios of a mode with physical dampers, named at the API (issue 18, item 4).

``definition="complex"``: ``-Re(lambda) / |lambda|`` of the full state matrix
``A = [[0, I], [-M^-1 K, -M^-1 C]]``; ``definition="projected"``: ``diag(S^T C S) / (2 w_n)``
with ``S`` the mass-normalised undamped modes.  Both are computed here with numpy/scipy from the
car's matrices, independently of the library's complex-mode and modal code.
"""

import numpy as np
import pytest
import scipy.linalg

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, ParameterTypeError
from suspension_ss.vehicles.base import DAMPING_DEFINITIONS

# the damper is found by brentq to xtol 1e-13 * reference and the ratio is smooth in it (slope ~1e-4 per
# N s/m): the ratio is met to ~1e-12; eigenvalues by two LAPACK routes agree to ~1e-12 (cond ~1e3 * eps);
# 1e-9 bounds both with room
RTOL = 1e-9


def complex_ratios(system):
    """-Re(lambda)/|lambda| of the oscillating pairs of the full state matrix, ascending |lambda| (numpy)."""
    m, c, k = system.mass, system.damping, system.stiffness
    n = m.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    lam = np.linalg.eigvals(a)
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(np.abs(lam))]
    return -lam.real / np.abs(lam)


def projected_ratios(system):
    """diag(S^T C S) / (2 w_n), S mass-normalised (scipy.linalg.eigh of (K, M)), ascending w_n."""
    w2, s = scipy.linalg.eigh(system.stiffness, system.mass)
    return np.diag(s.T @ system.damping @ s) / (2 * np.sqrt(w2))


def test_the_definitions_are_named():
    assert DAMPING_DEFINITIONS == ("complex", "projected")


def test_mini_baja_physical_dampers_give_both_ratios():
    car = ss.QuarterCar.mini_baja()
    system = car.system()
    # the paper's assumed modal ratios are neither: modal() keeps them
    np.testing.assert_allclose(car.modal().damping_ratios, [0.5, 0.15])
    np.testing.assert_allclose(system.complex_modes().damping_ratios, complex_ratios(system), rtol=RTOL)
    np.testing.assert_allclose(system.modal().damping_ratios, projected_ratios(system), rtol=RTOL)
    # the values quoted in the docs: (0.063, 0.520) complex; (0.063, 0.520) projected
    np.testing.assert_allclose(complex_ratios(system), [0.0630, 0.5205], atol=5e-4)
    np.testing.assert_allclose(projected_ratios(system), [0.0631, 0.5198], atol=5e-4)


@pytest.mark.parametrize("zeta", [0.1, 0.2, 0.254])
def test_with_damping_ratio_complex_is_the_eigenvalue_ratio(zeta):
    car = ss.QuarterCar.mini_baja().with_damping_ratio(zeta)  # the default is today's: complex
    same = ss.QuarterCar.mini_baja().with_damping_ratio(zeta, definition="complex")
    assert same.suspension_damping == car.suspension_damping
    assert complex_ratios(car.system())[0] == pytest.approx(zeta, rel=RTOL)


@pytest.mark.parametrize("zeta", [0.1, 0.2, 0.5, 1.0])
def test_with_damping_ratio_projected_is_the_projected_ratio(zeta):
    car = ss.QuarterCar.mini_baja().with_damping_ratio(zeta, definition="projected")
    assert projected_ratios(car.system())[0] == pytest.approx(zeta, rel=RTOL)
    assert car.modal().damping_ratios[0] == pytest.approx(zeta, rel=RTOL)  # zeta cleared: modal() projects


def test_the_same_damper_gives_two_ratios():
    # the docs' numbers: the damper giving the body mode a complex ratio of 0.254 projects to 0.343
    car = ss.QuarterCar.mini_baja().with_damping_ratio(0.254)
    assert complex_ratios(car.system())[0] == pytest.approx(0.254, rel=RTOL)
    assert projected_ratios(car.system())[0] == pytest.approx(0.343, abs=5e-4)


def test_damping_ratio_range_by_definition():
    car = ss.QuarterCar.mini_baja()
    low, high = car.damping_ratio_range(0)
    assert high == pytest.approx(0.2542, abs=1e-4)  # the complex ratio of the body mode tops out
    plow, phigh = car.damping_ratio_range(0, definition="projected")
    assert phigh > 10 * high  # the projected one keeps rising with the damper
    # the ends of the ranges are ratios of real dampers: check the top of the complex range with numpy
    c = ss.QuarterCar.mini_baja().with_damping_ratio(high)
    assert complex_ratios(c.system())[0] == pytest.approx(high, rel=1e-6)


def test_half_car_projected_definition():
    base = ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3)  # the docstring's body on its springs
    car = base.with_damping_ratio(0.3, definition="projected")
    assert projected_ratios(car.system())[0] == pytest.approx(0.3, rel=RTOL)
    car = base.with_damping_ratio(0.3, definition="complex")
    assert complex_ratios(car.system())[0] == pytest.approx(0.3, rel=RTOL)


@pytest.mark.parametrize("value, error, match", [
    ("full", InvalidParameterError, r"definition='full': expected one of \['complex', 'projected'\]"),
    (1, ParameterTypeError, r"definition=1.*expected one of \['complex', 'projected'\]"),
])
def test_bad_definition_is_refused_by_name(value, error, match):
    with pytest.raises(error, match=match):
        ss.QuarterCar.mini_baja().with_damping_ratio(0.2, definition=value)
    with pytest.raises(error, match=match):
        ss.QuarterCar.mini_baja().damping_ratio_range(0, definition=value)
    with pytest.raises(error, match=match):
        ss.HalfCar.mini_baja().with_damping_ratio(0.2, definition=value)


def test_unreachable_projected_ratio_names_the_definition():
    # below the smallest projected ratio the damper gives the body mode (the tire damper's share alone)
    car = ss.QuarterCar.mini_baja()
    low, _ = car.damping_ratio_range(0, definition="projected")
    with pytest.raises(InvalidParameterError, match=r"projected \(modal\) ratio of mode 0"):
        car.with_damping_ratio(low / 2, definition="projected")
