"""Importing the package has no side effects."""

import subprocess
import sys


def test_import_loads_neither_matplotlib_nor_pint():
    code = ("import sys, suspension_ss; "
            "print('matplotlib' in sys.modules, 'pint' in sys.modules, suspension_ss.unit_registry.cache_info().currsize)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "False", "0"]


def test_public_names_exist_once():
    import suspension_ss

    assert len(suspension_ss.__all__) == len(set(suspension_ss.__all__))
    for name in suspension_ss.__all__:
        assert hasattr(suspension_ss, name), name
