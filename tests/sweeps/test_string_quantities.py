"""Strings with units in optimize bounds and Monte Carlo tolerances pass the package's one parser.

units.parse_quantity refuses what pint alone would misread: a bare unit ("N s/m", which pint takes
as 1 N s/m) and junk, each with a UnitError naming the parameter.
"""

import pytest

from suspension_ss.errors import UnitError
from suspension_ss.sweeps.montecarlo import _nominal, _std
from suspension_ss.sweeps.optimization import _variables


def test_bounds_strings():
    (v,) = _variables({"suspension_damping": ("200 N*s/m", "3 kN*s/m")})
    assert (v.low, v.high) == (200.0, 3000.0)  # 3 kN s/m in the low bound's N s/m: exact
    with pytest.raises(UnitError, match=r"bounds\['suspension_damping'\]\[1\]='N\*s/m': expected a number"):
        _variables({"suspension_damping": ("200 N*s/m", "N*s/m")})
    with pytest.raises(UnitError, match=r"bounds\['suspension_damping'\]\[0\]='2 parsecs_per_fortnight'"):
        _variables({"suspension_damping": ("2 parsecs_per_fortnight", 3000.0)})


def test_tolerance_strings():
    nominal = _nominal({"suspension_damping": "700 N*s/m"})["suspension_damping"]
    assert _std("suspension_damping", "20 N*s/m", nominal) == pytest.approx(20.0, rel=1e-15)
    assert _std("suspension_damping", "5%", nominal) == pytest.approx(35.0, rel=1e-15)  # 0.05 * 700
    with pytest.raises(UnitError, match=r"tolerances\['suspension_damping'\]='N\*s/m'.*or a percentage"):
        _std("suspension_damping", "N*s/m", nominal)
