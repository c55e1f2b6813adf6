"""Every pool value for every parameter of every public constructor raises a SuspensionError.

Moved verbatim from tests/test_constructor_fuzz.py (issue 16: tests laid out like the package)."""

import pytest

from suspension_ss.errors import SuspensionError
from tests.fuzz_pool import (  # noqa: F401 (_numpy_warnings_are_errors: autouse fixture)
    KNOWN,
    POOL,
    TARGETS,
    _numpy_warnings_are_errors,
)


@pytest.mark.parametrize("target", sorted(TARGETS))
def test_every_pool_value_for_every_parameter(target):
    keys, build, check = TARGETS[target]
    problems = []
    for key in keys:
        for value in POOL:
            if KNOWN.get((target, key), lambda v: False)(value):
                continue
            try:
                check(build(key, value))
            except SuspensionError:
                continue
            except BaseException as err:  # noqa: BLE001 - the point of the test (pytest.fail included)
                problems.append(f"{key}={value!r}: {type(err).__name__}: {str(err)[:200]}")
    assert not problems, f"{target}: {len(problems)} bad inputs without a SuspensionError:\n" + "\n".join(problems)
