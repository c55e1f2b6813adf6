"""The worksheet's Hz line.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import math

import numpy as np
import pytest

import suspension_ss as ss

# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


# ------------------------------------------------------------ worksheet (e)
def test_worksheet_hz_line_is_sqrt_k_over_m_over_2pi():
    """Mutant: the worksheet's Hz line printing rad/s.

    Independent value: ``sqrt(k/m) / (2 pi)`` of a one-degree-of-freedom
    system, in the step's value and in the printed sheet (5 significant
    digits, as printed).  Tolerance rtol 1e-12: one square root and a division.
    """
    m, k = 3.0, 4800.0
    sheet = ss.modal_worksheet(ss.MechanicalSystem([[m]], [[k]], [[30.0]]).modal())
    f_hz = math.sqrt(k / m) / (2 * math.pi)  # 6.3662 Hz (40 rad/s)
    step = sheet.step("f =")
    assert step.unit == "Hz"
    np.testing.assert_allclose(step.value, [f_hz], rtol=1e-12)
    assert f"{f_hz:11.5g}".strip() in step.render()
