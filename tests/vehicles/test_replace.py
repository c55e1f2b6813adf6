"""Vehicle replace(): unknown fields refused, known fields changed.

Moved verbatim from tests/test_probe_api.py (issue 16: tests laid out like the package)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

import suspension_ss as ss  # noqa: E402
from suspension_ss.errors import InvalidParameterError  # noqa: E402

@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


# ------------------------------------------------------------- 9: replace
@pytest.mark.parametrize("car", [ss.QuarterCar.mini_baja(), ss.HalfCar.mini_baja()], ids=["quarter", "half"])
def test_replace_of_an_unknown_field(car):
    cls = type(car).__name__
    with pytest.raises(InvalidParameterError, match=rf"replace\(bogus=...\): {cls} has no field 'bogus'; "
                                                    r"fields are \[.*'zeta'"):
        car.replace(bogus=1)
    assert car.replace(zeta=None).zeta is None


def test_replace_still_changes_fields():
    assert ss.QuarterCar.mini_baja().replace(sprung_mass=300.0).sprung_mass == 300.0
    half = ss.HalfCar.mini_baja()
    moved = half.replace(front_distance=half.front_distance + 0.1)
    assert moved.wheelbase == pytest.approx(half.front_distance + 0.1 + half.rear_distance)
