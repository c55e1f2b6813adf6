"""Importing the package has no side effects."""

import subprocess
import sys


def test_import_builds_no_registry_and_opens_no_figure():
    # importing may load libraries (python-control loads matplotlib), but builds no unit registry,
    # opens no figure and leaves matplotlib's style alone
    code = ("import matplotlib as mpl; before = dict(mpl.rcParams); import sys, suspension_ss; "
            "import matplotlib.pyplot as plt; "
            "print(suspension_ss.unit_registry.cache_info().currsize, len(plt.get_fignums()), "
            "sum(before[k] != v for k, v in mpl.rcParams.items() if k != 'backend'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["0", "0", "0"]


def test_public_names_exist_once():
    import suspension_ss

    assert len(suspension_ss.__all__) == len(set(suspension_ss.__all__))
    for name in suspension_ss.__all__:
        assert hasattr(suspension_ss, name), name
