"""The validators of suspension_ss._checks.

Moved verbatim from tests/test_probe_api.py (issue 16: tests laid out like the package)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from suspension_ss._checks import boolean  # noqa: E402
from suspension_ss.errors import ParameterTypeError  # noqa: E402

@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


# ------------------------------------------------------------- 7: bool flags
def test_boolean_helper():
    assert boolean(True, "x") is True and boolean(np.False_, "x") is False
    for bad in ("no", 1, 0, None, np.array([True])):
        with pytest.raises(ParameterTypeError, match=r"x=.*: expected True or False"):
            boolean(bad, "x")
