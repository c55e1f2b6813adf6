"""QuarterCar, Linkage and wheel_rate_factor under the bad-value pool.

Moved verbatim from tests/test_constructor_fuzz.py (issue 16: tests laid out like the package)."""

import numpy as np
from hypothesis import example, given
from hypothesis import strategies as st

import suspension_ss as ss
from tests.fuzz_pool import (  # noqa: F401 (_numpy_warnings_are_errors: autouse fixture)
    BAD,
    FROM_LINKAGE,
    FUZZ,
    LINK,
    QC,
    _car_check,
    _finite_floats,
    _numpy_warnings_are_errors,
    _try,
)


@FUZZ
@given(key=st.sampled_from(sorted(QC)), value=BAD)
@example(key="zeta", value=1e308)
@example(key="zeta", value=["a", 0.2])
@example(key="zeta", value=np.array([0.3 + 1j, 0.2]))
@example(key="zeta", value=np.ones((2, 2)))
@example(key="sprung_mass", value=10**400)
@example(key="name", value=None)
@example(key="sprung_mass", value="")
def test_quarter_car(key, value):
    _try(lambda: ss.QuarterCar(**{**QC, key: value}), _car_check(QC))


@FUZZ
@given(key=st.sampled_from(sorted(FROM_LINKAGE)), value=BAD)
@example(key="mount_distance", value=-0.1)
@example(key="arm_length", value=0.0)
def test_quarter_car_from_linkage(key, value):
    _try(lambda: ss.QuarterCar.from_linkage(**{**FROM_LINKAGE, key: value}), _car_check(QC))


@FUZZ
@given(key=st.sampled_from(sorted(QC) + ["model", "unknown"]), value=BAD)
def test_quarter_car_from_dict(key, value):
    data = {**ss.QuarterCar(**{k: v for k, v in QC.items() if v is not None}).to_dict(), key: value}
    _try(lambda: ss.QuarterCar.from_dict(data), _car_check(QC))


@FUZZ
@given(key=st.sampled_from(sorted(LINK)), value=BAD)
@example(key="mount_distance", value=-0.1)
@example(key="arm_length", value=0.0)
@example(key="convention", value=["paper"])
def test_linkage(key, value):
    def check(link):
        _finite_floats(link, [k for k in LINK if k != "convention"])
        assert 0 < link.rate_factor <= 1 and 0 < link.motion_ratio <= 1
    _try(lambda: ss.Linkage(**{**LINK, key: value}), check)


@FUZZ
@given(index=st.integers(0, 3), value=BAD)
@example(index=1, value=0.0)
def test_wheel_rate_factor(index, value):
    args = [0.1, 0.3, 0.2, "virtual_work"]
    args[index] = value

    def check(factor):
        assert isinstance(factor, float) and 0 < factor <= 1
    _try(lambda: ss.wheel_rate_factor(*args), check)
