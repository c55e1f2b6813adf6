"""Issue 17, class 8 (CSV half): a CSV header's unit is read, never taken for metres.

``elevation (mm)`` or ``elevation [in]`` used to be read as metres: a 1000x (or 39x) error.
The header's unit is now parsed at the units boundary (``units.header_unit`` and
``units.column_unit``); an explicit ``elevation_unit=`` or ``distance_unit=`` must agree with
it, and a header unit of another dimension (a time in the distance column) is refused, each
with a typed error naming the column, the header's unit and the fix.  The expected factors
are the exact definitions (1 in = 25.4 mm, 1 ft = 0.3048 m); the products are one rounding
off, so ``rel=1e-15``.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, UnitError
from suspension_ss.roads import SampledProfile
from suspension_ss.units import column_unit, header_unit


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


def _csv(tmp_path, header, rows=((0, 0), (1, 10), (2, 0)), name="road.csv"):
    path = tmp_path / name
    path.write_text(header + "\n" + "\n".join(f"{a},{b}" for a, b in rows) + "\n")
    return path


@pytest.mark.parametrize("header, factor", [
    ("distance,elevation (mm)", 1e-3),          # the quoted case
    ("distance,elevation [in]", 0.0254),        # the quoted case
    ("distance,elevation / cm", 1e-2),          # ISO 80000-1: quantity / unit
    ("distance,elevation {ft}", 0.3048),
    ("distance,elevation (m)", 1.0),
    ("distance,elevation", 1.0),                # no unit stated: metres, as documented
])
def test_the_elevation_header_unit_is_read(tmp_path, header, factor):
    road = SampledProfile.from_csv(_csv(tmp_path, header))
    np.testing.assert_allclose(road.elevation_data, np.array([0, 10, 0]) * factor, rtol=1e-15)
    np.testing.assert_allclose(road.distance, [0, 1, 2], rtol=0)


@pytest.mark.parametrize("header, factor", [("distance (ft),y", 0.3048), ("s [km],y", 1e3), ("s / mm,y", 1e-3)])
def test_the_distance_header_unit_is_read(tmp_path, header, factor):
    road = SampledProfile.from_csv(_csv(tmp_path, header))
    np.testing.assert_allclose(road.distance, np.array([0, 1, 2]) * factor, rtol=1e-15)
    np.testing.assert_allclose(road.elevation_data, [0, 10, 0], rtol=0)


def test_an_agreeing_explicit_unit_is_accepted(tmp_path):
    # "millimeter" and "mm" are the same unit; "inch" and "in" likewise
    road = SampledProfile.from_csv(_csv(tmp_path, "s (inch),elevation (mm)"), elevation_unit="millimeter",
                                   distance_unit="in")
    np.testing.assert_allclose(road.elevation_data, [0, 0.01, 0], rtol=1e-15)
    np.testing.assert_allclose(road.distance, [0, 0.0254, 0.0508], rtol=1e-15)


def test_a_disagreeing_explicit_unit_is_refused_naming_column_header_and_fix(tmp_path):
    path = _csv(tmp_path, "distance,elevation (mm)")
    with pytest.raises(UnitError, match=r"elevation_unit='m' disagrees with the header of .*the elevation "
                                        r"column 1, 'elevation \(mm\)', which states 'mm'.*pass elevation_unit='mm'"):
        SampledProfile.from_csv(path, elevation_unit="m")
    path = _csv(tmp_path, "distance [ft],elevation", name="d.csv")
    with pytest.raises(UnitError, match=r"distance_unit='m' disagrees .*distance column 0, 'distance \[ft\]'"
                                        r".*pass distance_unit='ft'"):
        SampledProfile.from_csv(path, distance_unit="m")


def test_a_time_in_the_distance_column_is_refused(tmp_path):
    path = _csv(tmp_path, "time (s),elevation (mm)")
    with pytest.raises(UnitError, match=r"distance column 0 has the header 'time \(s\)'.*\[time\].*s = v t"):
        SampledProfile.from_csv(path)
    with pytest.raises(UnitError, match=r"distance column 0 has the header 'time \(s\)'"):
        SampledProfile.from_csv(path, distance_unit="m")  # an explicit unit does not make a time a distance


def test_an_elevation_in_another_dimension_or_no_unit_is_refused(tmp_path):
    with pytest.raises(UnitError, match=r"elevation column 1 has the header 'load \(kg\)'.*\[mass\]"):
        SampledProfile.from_csv(_csv(tmp_path, "s,load (kg)"))
    # a bracket that is no unit: the column's unit is unknown unless the caller states it
    path = _csv(tmp_path, "s,elevation (left wheel)", name="w.csv")
    with pytest.raises(UnitError, match=r"'left wheel' is not a unit .*pass elevation_unit="):
        SampledProfile.from_csv(path)
    road = SampledProfile.from_csv(path, elevation_unit="mm")
    np.testing.assert_allclose(road.elevation_data, [0, 0.01, 0], rtol=1e-15)


def test_columns_by_label_and_headerless_files(tmp_path):
    path = tmp_path / "three.csv"
    path.write_text("elevation (mm),x,distance (ft)\n5,9,0\n6,9,1\n")
    road = SampledProfile.from_csv(path, distance_column="distance", elevation_column="elevation (mm)")
    np.testing.assert_allclose(road.distance, [0, 0.3048], rtol=1e-15)
    np.testing.assert_allclose(road.elevation_data, [5e-3, 6e-3], rtol=1e-15)
    with pytest.raises(InvalidParameterError, match="elevation_column='height' is not a column"):
        SampledProfile.from_csv(path, elevation_column="height")
    bare = tmp_path / "bare.csv"
    bare.write_text("0,1\n1,2\n")
    road = SampledProfile.from_csv(bare, elevation_unit="mm")  # no header: the explicit unit, as before
    np.testing.assert_allclose(road.elevation_data, [1e-3, 2e-3], rtol=1e-15)


def test_header_unit_and_column_unit():
    assert header_unit("elevation (mm)") == ("elevation", "mm")
    assert header_unit("  s [ft] ") == ("s", "ft")
    assert header_unit("elevation / in") == ("elevation", "in")
    assert header_unit("y") == ("y", None)
    assert header_unit("a (b) c") == ("a (b) c", None)  # a bracket inside, not at the end: no unit
    assert column_unit("y (mm)", None, "length", "column 1", "elevation_unit") == pytest.approx(1e-3, rel=1e-15)
    assert column_unit(None, "ft", "length", "column 0", "distance_unit") == pytest.approx(0.3048, rel=1e-15)
    assert column_unit("y", None, "length", "column 1", "elevation_unit") == 1.0
    with pytest.raises(UnitError, match="column 1"):
        column_unit("y (mm)", "in", "length", "column 1", "elevation_unit")


def test_a_scenario_csv_road_reads_the_header_unit(tmp_path):
    # through the scenario file: the header's millimetres reach the road, and a conflicting
    # elevation_unit is refused naming the [road] table
    from suspension_ss.scenarios import Scenario

    (tmp_path / "road.csv").write_text("s (m),y (mm)\n0,0\n10,10\n20,0\n30,0\n")
    text = ('[vehicle]\nmodel = "quarter_car"\npreset = "mini_baja"\n\n[road]\ntype = "csv"\npath = "road.csv"\n{extra}\n'
            '[run]\nanalyses = ["simulate"]\nspeed = "10 m/s"\nduration = "2 s"\n')
    good = tmp_path / "good.toml"
    good.write_text(text.format(extra=""))
    result = Scenario.from_toml(good).run()
    assert np.max(result.tables["time"].column("road_elevation")) == pytest.approx(0.01, rel=1e-12)
    bad = tmp_path / "bad.toml"
    bad.write_text(text.format(extra='elevation_unit = "m"'))
    with pytest.raises(ss.SuspensionError, match=r"\[road\] elevation_unit: 'm' disagrees.*'y \(mm\)'"):
        Scenario.from_toml(bad)
