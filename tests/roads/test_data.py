"""RoadData.from_csv: missing, bad and mistyped files and options refused.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import pytest

from suspension_ss import InvalidParameterError, ParameterTypeError, SuspensionError
from suspension_ss.errors import MissingFileError
from suspension_ss.roads import SampledProfile

@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


# ---------------------------------------------------------------- 10. from_csv
def _write(tmp_path, name, data):
    path = tmp_path / name
    (path.write_bytes if isinstance(data, bytes) else path.write_text)(data)
    return path


def test_from_csv_missing_file_names_the_path(tmp_path):
    path = tmp_path / "nope.csv"
    with pytest.raises(MissingFileError, match="nope.csv"):
        SampledProfile.from_csv(path)
    with pytest.raises(FileNotFoundError):
        SampledProfile.from_csv(path)


@pytest.mark.parametrize("name, data, match", [
    ("empty.csv", "", "no data"),
    ("header.csv", "s,y\n", "path="),
    ("latin1.csv", b"s,y\n0,\xff\xfe\n1,2\n", "UTF-8"),
    ("text.csv", "s,y\n0,1\n1,abc\n", "path="),
    ("order.csv", "s,y\n0,1\n2,1\n1,2\n", "strictly increasing"),
    ("nan.csv", "s,y\n0,1\n1,nan\n2,3\n", "finite"),
    ("inf.csv", "0,1\ninf,1\n", "finite"),
    ("ragged.csv", "0,1\n1\n", "path="),
    ("binary.csv", b"\x00\x01\x02", "path="),
])
def test_from_csv_bad_files(tmp_path, name, data, match):
    with pytest.raises(InvalidParameterError, match=match):
        SampledProfile.from_csv(_write(tmp_path, name, data))


def test_from_csv_directory(tmp_path):
    with pytest.raises(InvalidParameterError, match="path="):
        SampledProfile.from_csv(tmp_path)


@pytest.mark.parametrize("kwargs, name", [
    (dict(elevation_column=1.5), "elevation_column"), (dict(elevation_column=5), "elevation_column"),
    (dict(distance_column=True), "distance_column"), (dict(skip_header=5), "skip_header"),
    (dict(skip_header=-1), "skip_header"), (dict(delimiter=""), "delimiter"), (dict(distance_unit="2 m"), "distance_unit"),
    (dict(distance_unit="kg"), "distance_unit"), (dict(elevation_unit=""), "elevation_unit"),
    (dict(distance_unit=3), "distance_unit"),
])
def test_from_csv_bad_options(tmp_path, kwargs, name):
    path = _write(tmp_path, "ok.csv", "0,1\n1,2\n2,3\n")
    with pytest.raises(SuspensionError, match=name):
        SampledProfile.from_csv(path, **kwargs)


def test_from_csv_path_type():
    with pytest.raises(ParameterTypeError, match="path"):
        SampledProfile.from_csv(None)


def test_from_csv_still_reads(tmp_path):
    road = SampledProfile.from_csv(_write(tmp_path, "ok.csv", "s,y\n0,1\n1,2\n"), distance_unit="ft",
                                   elevation_unit="mm")
    assert road.distance[1] == pytest.approx(0.3048)
    assert road.elevation_data[1] == pytest.approx(0.002)
