"""HalfCar under the bad-value pool.

Moved verbatim from tests/test_constructor_fuzz.py (issue 16: tests laid out like the package)."""

from hypothesis import example, given
from hypothesis import strategies as st

import suspension_ss as ss
from tests.fuzz_pool import (  # noqa: F401 (_numpy_warnings_are_errors: autouse fixture)
    BAD,
    FUZZ,
    HC,
    _car_check,
    _numpy_warnings_are_errors,
    _try,
)


@FUZZ
@given(key=st.sampled_from(sorted(HC)), value=BAD)
@example(key="zeta", value=[0.1, 0.2, 0.3, 1e308])
@example(key="front_motion_ratio", value="")
@example(key="wheelbase", value=10**400)
def test_half_car(key, value):
    _try(lambda: ss.HalfCar(**{**HC, key: value}), _car_check(HC))


@FUZZ
@given(value=BAD)
def test_half_car_mini_baja(value):
    _try(lambda: ss.HalfCar.mini_baja(value), _car_check(HC))
