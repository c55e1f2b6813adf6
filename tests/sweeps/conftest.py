"""Shared designs, roads and time grids for the sweep tests (kept small: the whole folder runs in CI)."""

import numpy as np
import pytest

import suspension_ss as ss

#: The Mini-Baja quarter car without its linkage (so its wheel rates can be replaced) and with its
#: physical dampers (zeta=None): a sweep over dampers then uses car.system().
BASE = ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None)


@pytest.fixture(scope="session")
def base():
    return BASE


@pytest.fixture(scope="session")
def modal_car():
    """The same car with modal damping ratios: a sweep over zeta uses car.modal()."""
    return ss.QuarterCar.mini_baja().replace(linkage=None)


@pytest.fixture(scope="session")
def t():
    """5.5 s at 1 ms: long enough for the ISO 2631 metrics (3.9 s settling + 1 s MTVV window), fine
    enough for the physical dampers' fastest pole (about 80 Hz at 2000 N s/m)."""
    return np.linspace(0.0, 5.5, 5501)


@pytest.fixture(scope="session")
def t_modal():
    """A coarser grid for the modal models (fastest mode 12 Hz)."""
    return np.linspace(0.0, 5.5, 1101)


@pytest.fixture(scope="session")
def road():
    return ss.ISO8608Road("C", seed=3)


@pytest.fixture(scope="session")
def ureg():
    return ss.unit_registry()


def flaky_builder(suspension_damping, tire_damping=110.0):
    """A builder that fails for high damping: the failing design of the partial-result tests."""
    if float(getattr(suspension_damping, "magnitude", suspension_damping)) > 1500.0:
        raise RuntimeError("no damper that stiff in the catalogue")
    return BASE.replace(suspension_damping=suspension_damping, tire_damping=tire_damping)


@pytest.fixture(scope="session")
def flaky():
    return flaky_builder
