"""paper_figure9: lengths checked for sign and dimension.

Moved verbatim from tests/test_probe_api.py (issue 16: tests laid out like the package)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from suspension_ss.errors import InvalidParameterError, UnitError  # noqa: E402
from suspension_ss.paper.figure9 import paper_figure9  # noqa: E402

@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


# ------------------------------------------------------------- 3: paper_figure9 lengths
@pytest.mark.parametrize("kwargs, match", [
    ({"equilibrium": "-0.75 ft"}, r"equilibrium=-0.2286: expected a positive length"),
    ({"max_extension": 0.0}, r"max_extension=0: expected a positive length"),
    ({"max_extension": "-2 in"}, r"max_extension=-0.0508"),
])
def test_paper_figure9_needs_positive_lengths(kwargs, match):
    with pytest.raises(InvalidParameterError, match=match):
        paper_figure9(**kwargs)


def test_paper_figure9_length_of_the_wrong_dimension():
    with pytest.raises(UnitError, match="equilibrium="):
        paper_figure9(equilibrium="3 kg")
