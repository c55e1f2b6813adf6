"""Shared fixtures and tolerance helpers."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")


def mac(a, b):
    """Modal assurance criterion of two shape vectors (1 = same shape, sign-free)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return abs(a @ b) ** 2 / ((a @ a) * (b @ b))


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


@pytest.fixture(scope="session")
def built_docs(tmp_path_factory):
    """The HTML documentation, built once per test session with warnings as errors (``-W``).

    Shared by tests/test_docs.py (the build succeeds) and tests/test_docs_site.py (what
    the pages hold).  Returns ``(returncode, log, html_folder)``.
    """
    import subprocess
    import sys
    from pathlib import Path

    pytest.importorskip("sphinx")
    pytest.importorskip("sphinx_gallery")
    pytest.importorskip("furo")
    docs = Path(__file__).resolve().parents[1] / "docs"
    html = tmp_path_factory.mktemp("docs") / "html"
    cmd = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", str(docs), str(html)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    return proc.returncode, proc.stdout + proc.stderr, html
