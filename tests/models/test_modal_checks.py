"""ModalModel: an overflowing zeta refused.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import pytest
import suspension_ss as ss

@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


def test_modal_zeta_that_overflows_is_refused():
    sysm = ss.MechanicalSystem([[1.0]], [[4.0]])
    with pytest.raises(ss.errors.InvalidParameterError, match=r"zeta=\[1e\+308\]: damping ratios above 1000"):
        sysm.modal(1e308)
    assert sysm.modal(1e3).modal_damping[0] == pytest.approx(2 * 1e3 * 2.0, rel=1e-15)
