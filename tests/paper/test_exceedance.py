"""exceedance (paper.figure9): refusals and unit handling of the limit.

Moved verbatim from tests/test_probe_api.py (issue 16: tests laid out like the package)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import suspension_ss as ss  # noqa: E402
from suspension_ss.errors import ParameterTypeError, UnitError  # noqa: E402

T = np.linspace(0.0, 2.0, 2001)


from tests.references import INCH  # noqa: E402 (exact, m)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def model():
    return ss.QuarterCar.mini_baja().modal()


@pytest.fixture(scope="module")
def resp(model):
    return ss.simulate(model, ss.paper_road(), speed="10 mph", t=T)


# ------------------------------------------------------------- 1, 2: exceedance
def test_exceedance_refuses_a_stack_and_one_design_still_works(model, resp):
    stacked = ss.simulate(ss.stack([model, model]), ss.paper_road(), speed="10 mph", t=T)
    with pytest.raises(ParameterTypeError, match=r"response is a stack of 2 designs: exceedance takes one design.*index it"):
        ss.exceedance(stacked, "stroke", 0.01)
    # the design alone: its peak is the largest stroke sample, the same as each trace of the stack
    ex = ss.exceedance(resp, "stroke", 0.01)
    assert ex.peak == pytest.approx(float(np.max(stacked.output("stroke")[0])), rel=1e-9)


@pytest.mark.parametrize("limit", ["abc", "2 furlongz", ""])
def test_exceedance_limit_that_is_not_a_quantity_is_a_unit_error(resp, limit):
    with pytest.raises(UnitError, match=r"limit=.*stroke"):
        ss.exceedance(resp, "stroke", limit)


def test_exceedance_limit_strings_still_convert(resp):
    assert ss.exceedance(resp, "stroke", "2 in").limit == pytest.approx(2 * INCH)
    with pytest.raises(UnitError, match=r"limit=2 kg cannot be compared with 'stroke', which is in m"):
        ss.exceedance(resp, "stroke", "2 kg")
