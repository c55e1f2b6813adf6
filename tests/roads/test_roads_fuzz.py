"""Road profiles under the bad-value pool.

Moved verbatim from tests/test_constructor_fuzz.py (issue 16: tests laid out like the package)."""

import math

import numpy as np
from hypothesis import example, given, settings
from hypothesis import strategies as st

from suspension_ss import roads
from tests.fuzz_pool import (  # noqa: F401 (_numpy_warnings_are_errors: autouse fixture)
    BAD,
    FUZZ,
    ROADS,
    ROAD_CASES,
    _numpy_warnings_are_errors,
    _road_check,
    _try,
)


@FUZZ
@given(case=st.sampled_from(ROAD_CASES), value=BAD)
@example(case=(roads.ISO8608Road, "waviness"), value=-50)
@example(case=(roads.ISO8608Road, "seed"), value=-1)
@example(case=(roads.ISO8608Road, "length"), value=1e308)
@example(case=(roads.ISO8608Road, "road_class"), value=1e308)
@example(case=(roads.ISO8608Road, "waviness"), value="")
@example(case=(roads.Log, "base"), value="no")
@example(case=(roads.SampledProfile, "kind"), value=np.array(["linear"]))
@example(case=(roads.ScaledProfile, "factor"), value=math.nan)
@example(case=(roads.SumProfile, "profiles"), value=(1.0, 2.0))
@example(case=(roads.SineBumpTrain, "power"), value=10**400)
@example(case=(roads.SineBumpTrain, "period"), value=5e-324)
def test_road_profiles(case, value):
    cls, key = case
    _try(lambda: cls(**{**ROADS[cls], key: value}), _road_check)


@settings(max_examples=20, deadline=None, derandomize=True, database=None)
@given(value=BAD)
def test_flat_and_helpers(value):
    _road_check(roads.Flat())
    _try(lambda: roads.paper_road(value), _road_check)
    _try(lambda: roads.paper_road(duration=value), _road_check)
    _try(lambda: roads.sequence((value, roads.Flat())), _road_check)
    _try(lambda: roads.sequence(value), _road_check)
    _try(lambda: roads.as_profile(value), lambda p: None)
    _try(lambda: roads.CosineBump(0.05, 1.0).shifted(value), _road_check)
    _try(lambda: roads.CosineBump(0.05, 1.0) * value, _road_check)
    _try(lambda: roads.CosineBump(0.05, 1.0) + value, _road_check)
