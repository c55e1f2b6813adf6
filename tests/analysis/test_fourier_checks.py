"""fourier_series and periodic_response: flags, n_max and n_samples checked.

Moved verbatim from tests/test_probe_analysis.py (issue 16: tests laid out like the package)."""

from __future__ import annotations

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis.periodic import periodic_response
from suspension_ss.errors import InvalidParameterError, ParameterTypeError

MS, MU, KS, KT, CS = 300.0, 40.0, 20000.0, 200000.0, 1500.0


V = 10.0


def _car():
    return ss.QuarterCar(MS, MU, KS, KT, CS)


def test_check_periodic_must_be_a_bool():
    with pytest.raises(ParameterTypeError, match=r"check_periodic='no': expected True or False"):
        ss.fourier_series(np.cos, 2 * np.pi, 3, check_periodic="no")
    with pytest.raises(ParameterTypeError, match=r"check_periodic=1: expected True or False"):
        periodic_response(_car().modal(), np.sin, 2 * np.pi, [0.0], check_periodic=1)


# ------------------------------------------------------------ 8. huge Fourier series

def test_huge_n_max_is_refused_with_the_memory_it_would_take():
    # before: MemoryError allocating 16 (n_max + 1) float64 samples
    n_max = 10**9
    gib = 16 * (n_max + 1) * 8 / 2**30
    assert gib == pytest.approx(119.2, abs=0.05)
    with pytest.raises(InvalidParameterError, match=rf"n_max={n_max}: .*{gib:.3g} GiB") as info:
        ss.fourier_series(np.sin, 1.0, n_max)
    assert "n_max <= 499999" in str(info.value)
    with pytest.raises(InvalidParameterError, match=r"n_samples=10000000: would need 76\.3 MiB"):
        ss.fourier_series(np.sin, 1.0, 10, n_samples=10**7)  # 8e7 bytes = 76.3 MiB
    with pytest.raises(InvalidParameterError, match=r"n_samples=10000000"):
        periodic_response(_car().modal(), lambda s: np.sin(2 * np.pi * s), 1.0, [0.0], speed=V, n_samples=10**7)


def test_too_few_samples_names_n_samples():
    with pytest.raises(InvalidParameterError, match=r"n_samples=4: .*cannot resolve n_max=10.*> 2 \* n_max = 20"):
        ss.fourier_series(np.sin, 1.0, 10, n_samples=4)


def test_largest_n_max_still_runs_at_the_cap():
    g = ss.fourier_series(lambda t: np.cos(2 * np.pi * 3 * t), 1.0, 100000)
    assert g.a[3] == pytest.approx(1.0, abs=1e-12) and abs(g.a[4]) < 1e-12
