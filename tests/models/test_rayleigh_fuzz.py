"""Rayleigh under the bad-value pool.

Moved verbatim from tests/test_constructor_fuzz.py (issue 16: tests laid out like the package)."""

import numpy as np
from hypothesis import example, given
from hypothesis import strategies as st

import suspension_ss as ss
from tests.fuzz_pool import (  # noqa: F401 (_numpy_warnings_are_errors: autouse fixture)
    BAD,
    FUZZ,
    _finite_floats,
    _numpy_warnings_are_errors,
    _try,
)


@FUZZ
@given(key=st.sampled_from(["alpha", "beta"]), value=BAD)
def test_rayleigh(key, value):
    def check(r):
        _finite_floats(r, ["alpha", "beta"])
        assert r.alpha >= 0 and r.beta >= 0
    _try(lambda: ss.Rayleigh(**{"alpha": 0.1, "beta": 0.01, key: value}), check)


@FUZZ
@given(index=st.integers(0, 3), value=BAD)
@example(index=1, value=5e-324)
def test_rayleigh_from_ratios(index, value):
    args = [0.1, 5.0, 0.2, 50.0]
    args[index] = value
    _try(lambda: ss.Rayleigh.from_ratios(*args), lambda r: _finite_floats(r, ["alpha", "beta"]))


@FUZZ
@given(value=BAD)
@example(value=0.0)
@example(value=[0.0, 1.0])
def test_rayleigh_ratios(value):
    def check(out):
        assert np.all(np.isfinite(out)) and np.all(out >= 0)
    _try(lambda: ss.Rayleigh(0.1, 0.01).ratios(value), check)
