"""The shortest wavelength of the road profiles.

Moved verbatim from tests/test_hardening_numerics.py (issue 16: tests laid out like the package)."""

from __future__ import annotations

import pytest

import suspension_ss as ss

def test_road_scales_of_the_profiles():
    assert ss.roads.CosineBump(0.1, 0.5).shortest_wavelength == 0.5
    assert ss.roads.SineWave(0.01, 3.0).shortest_wavelength == 3.0
    assert ss.ISO8608Road("C", length=100.0).shortest_wavelength == pytest.approx(1 / 2.83, rel=1e-2)
    assert ss.roads.Step(0.05, 1.0).shortest_wavelength is None
    assert (2 * ss.roads.Log(0.2, 1.0)).shortest_wavelength == 0.2
