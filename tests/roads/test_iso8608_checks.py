"""ISO8608Road and the ISO 8608 PSD functions check every parameter.

Moved verbatim from tests/test_hardening_inputs.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

from suspension_ss import InvalidParameterError, ISO8608Road, ParameterTypeError, SuspensionError
from suspension_ss.roads import distance_travelled, iso8608_psd, iso8608_time_psd

@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


# ---------------------------------------------------------------- 6. ISO8608Road
@pytest.mark.parametrize("kwargs, name", [
    (dict(waviness=-50), "waviness"), (dict(waviness=0), "waviness"), (dict(waviness=6), "waviness"),
    (dict(waviness="2 m"), "waviness"), (dict(waviness=np.nan), "waviness"), (dict(seed=-1), "seed"),
    (dict(seed="1"), "seed"), (dict(length=1e308), "length"), (dict(n_max=1e308), "n_max"),
    (dict(road_class=1e308), "road_class"), (dict(road_class="Z"), "road_class"), (dict(road_class=1j), "road_class"),
    (dict(length=-1), "length"), (dict(n_min=0), "n_min"), (dict(n_min=3.0), "n_min"),
    (dict(n_min="0.1 m"), "n_min"), (dict(length="200 s"), "length"),
])
def test_iso8608_road_validates_every_parameter(kwargs, name):
    with pytest.raises(SuspensionError, match=name):
        ISO8608Road(**{"seed": 1, **kwargs})


def test_iso8608_waviness_in_range_still_works():
    road = ISO8608Road("C", seed=1, waviness=3.0)
    assert np.all(np.abs(road.elevation(np.linspace(0, 100, 11))) < 1.0)


def test_iso8608_psd_functions_check_their_frequencies():
    with pytest.raises(ParameterTypeError, match="n="):
        iso8608_psd(np.array([0.1 + 1j]))
    with pytest.raises(InvalidParameterError, match="n contains -1"):
        iso8608_psd(-1.0)  # was 2.56e-6, a PSD at a negative frequency
    with pytest.raises(InvalidParameterError, match="waviness"):
        iso8608_psd(0.1, waviness=-50)
    with pytest.raises(ParameterTypeError, match="f="):
        iso8608_time_psd(np.array([1 + 1j]), 10.0)
    with pytest.raises(ParameterTypeError, match="t="):
        distance_travelled(np.array([0.0, 1 + 1j]), 10.0)
    with pytest.raises(ParameterTypeError, match="t="):
        distance_travelled("a", 10.0)
