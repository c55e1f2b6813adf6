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
