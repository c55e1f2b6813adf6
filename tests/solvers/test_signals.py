"""sample_rate of short records.

Moved verbatim from tests/solvers/test_mutation_gaps.py (issue 16: tests laid out like the package)."""

import numpy as np
import pytest

from suspension_ss.solvers.signals import sample_rate

pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


def test_sample_rate_short_records():
    # the exact slope of a linear road held linear between its two samples: 1 m / 0.5 s
    np.testing.assert_array_equal(sample_rate(np.array([0.0, 1.0]), 0.5), [2.0, 2.0])
    # one sample has no slope
    np.testing.assert_array_equal(sample_rate(np.array([0.1]), 0.01), [0.0])
