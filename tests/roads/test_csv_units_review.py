"""Review of issue 17, class 8 (CSV half): headers whose unit is not in brackets.

``elevation_mm`` used to be read as metres (a 1000x error, silently), and ``elevation [mm] [m]``
took the last bracket.  A unit glued to the label by ``_`` or ``-`` that differs from the default
is now refused unless the caller states the unit (and then must agree); two bracketed units are
refused.  Factors are exact definitions (1 ft = 0.3048 m), one rounding off: ``rel=1e-15``.
"""

from __future__ import annotations

import numpy as np
import pytest

from suspension_ss.errors import UnitError
from suspension_ss.roads import SampledProfile


def _csv(tmp_path, header, name="road.csv"):
    path = tmp_path / name
    path.write_text(header + "\n0,0\n1,10\n2,0\n")
    return path


@pytest.mark.parametrize("header, suffix", [("distance,elevation_mm", "mm"), ("distance,z-in", "in"),
                                            ("dist_ft,z", "ft")])
def test_a_suffix_unit_is_not_read_as_metres(tmp_path, header, suffix):
    with pytest.raises(UnitError, match=rf"suffix '{suffix}' reads as a unit.*_unit='{suffix}'"):
        SampledProfile.from_csv(_csv(tmp_path, header))


def test_a_suffix_unit_with_the_caller_s_unit(tmp_path):
    path = _csv(tmp_path, "distance_ft,elevation_mm")
    road = SampledProfile.from_csv(path, elevation_unit="mm", distance_unit="ft")
    np.testing.assert_allclose(road.elevation_data, [0, 0.01, 0], rtol=1e-15)
    np.testing.assert_allclose(road.distance, [0, 0.3048, 0.6096], rtol=1e-15)
    with pytest.raises(UnitError, match=r"elevation_unit='in' disagrees .*'elevation_mm'.*suffix 'mm'"):
        SampledProfile.from_csv(path, elevation_unit="in", distance_unit="ft")


@pytest.mark.parametrize("header", ["distance,elevation_m", "distance,road_front", "distance,z_left", "s_m,y"])
def test_labels_that_are_not_a_unit_or_name_the_default_still_read(tmp_path, header):
    road = SampledProfile.from_csv(_csv(tmp_path, header))
    np.testing.assert_allclose(road.elevation_data, [0, 10, 0], rtol=0)
    np.testing.assert_allclose(road.distance, [0, 1, 2], rtol=0)


def test_two_bracketed_units_are_refused(tmp_path):
    with pytest.raises(UnitError, match=r"states two units \('mm' and 'm'\)"):
        SampledProfile.from_csv(_csv(tmp_path, "distance,elevation [mm] [m]"))


@pytest.mark.parametrize("header, factor", [("distance,z [mm]", 1e-3), ("distance,elevation (millimetre)", 1e-3),
                                            ("distance,elevation(mm)", 1e-3)])
def test_more_bracketed_spellings(tmp_path, header, factor):
    road = SampledProfile.from_csv(_csv(tmp_path, header))
    np.testing.assert_allclose(road.elevation_data, np.array([0, 10, 0]) * factor, rtol=1e-15)


def test_a_rate_header_is_refused(tmp_path):
    with pytest.raises(UnitError, match=r"'elevation \(m/s\)'.*not a length"):
        SampledProfile.from_csv(_csv(tmp_path, "distance,elevation (m/s)"))
