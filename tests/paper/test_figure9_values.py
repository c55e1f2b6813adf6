"""The Figure 9 summary in pound-force.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.paper.figure9 import paper_figure9

from tests.references import LBF  # N per pound-force (exact by definition)
from tests.references import STANDARD_GRAVITY as G0  # standard gravity (m/s^2), the package's g


# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


# -------------------------------------------------------------- Figure 9 (b)
def test_figure9_summary_lbf_is_newtons_over_4_448():
    """Mutant: N converted to lbf by multiplying in the Figure 9 summary.

    Independent value: the peak dynamic tire force found here from the
    response (largest magnitude, signed) divided by 4.4482216152605 N/lbf, to
    the summary's printed precision (0.1 lbf, exact string match); and the
    static load ``(m_s + m_u) g``.
    """
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fig = paper_figure9()
    force = fig.response.output("tire_force")
    peak = force[np.argmax(np.abs(force))]
    line = next(ln for ln in fig.summary().splitlines() if "dynamic tire force" in ln)
    assert f"({peak / LBF:+.1f} lbf)" in line
    assert abs(peak / LBF) > 10  # multiplying would give a number ~20x, not ~0.05x, the N value
    car = ss.QuarterCar.mini_baja()
    assert fig.static_tire_load == pytest.approx((car.sprung_mass + car.unsprung_mass) * G0, rel=1e-14)
