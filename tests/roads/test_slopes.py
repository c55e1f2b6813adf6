"""Road slopes against the derivative of the elevation.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import numpy as np
import pytest

from suspension_ss.roads import CosineBump, HalfSineBump, sequence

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


def central_difference(f, s, h=1e-6):
    return (f(s + h) - f(s - h)) / (2 * h)


# ------------------------------------------------------------------ roads (a)
def test_shifted_profile_slope_is_the_derivative_of_the_shifted_elevation():
    """Mutant: ``ShiftedProfile._slope`` reading the slope at ``s`` instead of ``s - offset``.

    Independent value: the central difference of the shifted profile's own
    elevation.  Tolerance 1e-7 (slopes ~0.4): the difference's truncation error
    is ``h^2 max|y'''| / 6 ~ 4e-11`` and its round-off ``eps |y| / h ~ 1e-11``
    for ``h = 1e-6 m``.
    """
    bump = HalfSineBump(0.05, 0.4, start=0.3)
    moved = bump.shifted(1.7)
    s = np.linspace(2.01, 2.39, 17)  # inside the moved bump (2.0 .. 2.4 m), away from its kinks
    np.testing.assert_allclose(moved.slope(s), central_difference(moved.elevation, s), rtol=0, atol=1e-7)
    # by hand: y = 0.05 sin(pi (s - 2.0) / 0.4)
    np.testing.assert_allclose(moved.slope(s), 0.05 * np.pi / 0.4 * np.cos(np.pi * (s - 2.0) / 0.4), atol=1e-12)
    assert np.max(np.abs(moved.slope(s))) > 0.1  # the check is not vacuous


def test_sequence_slope_of_every_obstacle_is_the_derivative_of_its_elevation():
    """Mutant (a) again: every obstacle after the first in ``sequence`` is a shifted profile.

    Independent value: the central difference of the sequence's elevation, and
    the slope of the (1 - cos) bump written out here.  Tolerance as above.
    """
    road = sequence((0.0, CosineBump(0.04, 0.5)), (3.0, CosineBump(0.06, 0.8)), (7.0, HalfSineBump(0.03, 0.3)))
    s = np.concatenate([np.linspace(0.02, 0.48, 9), np.linspace(3.02, 3.78, 9), np.linspace(7.01, 7.29, 9)])
    np.testing.assert_allclose(road.slope(s), central_difference(road.elevation, s), rtol=0, atol=1e-7)
    _, dy2 = cosine_bump(0.06, 0.8, 3.0)
    np.testing.assert_allclose(road.slope(s[9:18]), dy2(s[9:18]), atol=1e-12)
