"""Road profile arithmetic, flags, combinators and evaluation checked.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

from suspension_ss import InvalidParameterError, ParameterTypeError, unit_registry
from suspension_ss.roads import (
    CallableProfile,
    CosineBump,
    Flat,
    Log,
    Pothole,
    ScaledProfile,
    ShiftedProfile,
    SineBumpTrain,
    SineWave,
    SumProfile,
)

Q = unit_registry().Quantity


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


# ---------------------------------------------------------------- 11. road arithmetic
def test_road_scaling_is_exact():
    p = SineWave(0.01, 3.0)
    s = np.linspace(0, 5, 7)
    for q, k in ((2 * p, 2.0), (p * 2, 2.0), (np.float64(0.5) * p, 0.5), (-p, -1.0), (p / 4, 0.25)):
        np.testing.assert_allclose(q(s), k * p(s), rtol=0, atol=1e-15)
        np.testing.assert_allclose(q.slope(s), k * p.slope(s), rtol=0, atol=1e-15)
    d = p - CosineBump(0.05, 1.0)
    np.testing.assert_allclose(d(s), p(s) - CosineBump(0.05, 1.0)(s))
    np.testing.assert_allclose(d.slope(s), p.slope(s) - CosineBump(0.05, 1.0).slope(s))
    assert sum([p, p]).elevation(1.0) == pytest.approx(2 * p(1.0))


@pytest.mark.parametrize("op", [
    lambda p: p + 1.0, lambda p: 1.0 + p, lambda p: p - 1.0, lambda p: 1.0 - p, lambda p: p - "x",
    lambda p: p + None, lambda p: "x" + p, lambda p: p * "x", lambda p: p * None, lambda p: p * 1j,
    lambda p: p * True, lambda p: p * [2.0], lambda p: p * np.array([1.0, 2.0]), lambda p: np.array([1.0]) + p,
    lambda p: p / "x", lambda p: p * Q(2.0, "m"),
])
def test_road_arithmetic_with_junk_is_refused(op):
    with pytest.raises(ParameterTypeError, match="operand"):
        op(CosineBump(0.05, 1.0))


@pytest.mark.parametrize("factor", [np.nan, np.inf, -np.inf, 1e308 * 10])
def test_road_scaling_needs_a_finite_factor(factor):
    with pytest.raises(InvalidParameterError, match="factor"):
        CosineBump(0.05, 1.0) * factor


def test_road_division_by_zero():
    with pytest.raises(InvalidParameterError, match="divisor"):
        CosineBump(0.05, 1.0) / 0


def test_road_flags_combinators_and_exponents_are_checked():
    with pytest.raises(ParameterTypeError, match="base"):
        Log(0.1, base="no")  # a non-empty string was silently True
    with pytest.raises(ParameterTypeError, match="rounded"):
        Pothole(0.05, 1.0, rounded=None)
    with pytest.raises(ParameterTypeError, match=r"profiles\[0\]"):
        SumProfile((1.0, Flat()))
    with pytest.raises(InvalidParameterError, match="profiles"):
        SumProfile(())
    with pytest.raises(InvalidParameterError, match="factor"):
        ScaledProfile(Flat(), np.nan)
    with pytest.raises(ParameterTypeError, match="profile="):
        ShiftedProfile("road", 1.0)
    with pytest.raises(InvalidParameterError, match="power"):
        SineBumpTrain(0.05, 1.0, power=10**400)


def test_a_road_that_overflows_when_evaluated_is_a_typed_error():
    road = CallableProfile(lambda s: np.exp(1e3 * s))  # overflows to inf (a RuntimeWarning before)
    with pytest.raises(InvalidParameterError, match="elevation inf at distance 1 m"):
        road.elevation([0.0, 1.0])
    with pytest.raises(InvalidParameterError, match="wavelength"):
        SineWave(1e300, 1e-300)
