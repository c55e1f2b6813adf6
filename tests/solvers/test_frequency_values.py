"""Modal FRF of one DOF against its closed form.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import numpy as np
import pytest

import suspension_ss as ss

# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


# ------------------------------------------------- modal FRF of one DOF (m1)
def test_modal_frf_of_one_dof_is_one_over_k_minus_m_w2_plus_j_w_c():
    """Mutant: ``2 zeta w -> zeta w`` in the compiled modal FRF sum.

    Independent value: ``X/F = 1 / (k - m w^2 + j w c)`` by hand.  Tolerance
    rtol 1e-12: a few roundings per frequency.
    """
    m, k, c = 2.0, 8000.0, 24.0  # w_n = 63.2 rad/s, zeta = 0.095
    model = ss.MechanicalSystem([[m]], [[k]], [[c]], force_inputs={"f": "x1"}).modal()
    w = np.array([0.0, 10.0, 50.0, 63.0, 64.0, 80.0, 300.0])
    h = ss.modal_frf(model, w)[model.output_names.index("x1"), 0]
    np.testing.assert_allclose(h, 1.0 / (k - m * w**2 + 1j * w * c), rtol=1e-12)
    accel = ss.modal_frf(model, w)[model.output_names.index("x1_accel"), 0]
    np.testing.assert_allclose(accel, -w**2 / (k - m * w**2 + 1j * w * c), rtol=1e-12, atol=1e-15)
