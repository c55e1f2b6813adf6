"""Sweep metrics: the gravity static load of a free system.

Moved verbatim from tests/test_hardening_numerics.py (issue 16: tests laid out like the package)."""

from __future__ import annotations

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.sweeps.metrics import STANDARD_GRAVITY, _gravity_static

def test_gravity_static_load_of_a_free_system_is_none_not_garbage():
    """A free-free pair has no static equilibrium; a grounded one hangs by m1 g / k_link."""
    link = 1e5 * np.array([[1.0, -1.0], [-1.0, 1.0]])
    gap = {"gap": ss.Output(displacement={"x1": 1.0, "x2": -1.0})}
    assert _gravity_static(ss.MechanicalSystem(np.diag([1.0, 2.0]), link, outputs=gap), "gap") is None
    grounded = ss.MechanicalSystem(np.diag([1.0, 2.0]), link + np.diag([0.0, 1e4]), outputs=gap)
    assert _gravity_static(grounded, "gap") == pytest.approx(-STANDARD_GRAVITY * 1.0 / 1e5, rel=1e-12)
