"""ModalModel and Rayleigh.from_ratios: edges, read-only arrays, repr and names.

Moved verbatim from tests/core/test_mutation_gaps.py (issue 16: tests laid out like the package)."""

import math
import re

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError
from suspension_ss.models.modal import Rayleigh
from tests.references import INMAN_MASS, INMAN_STIFFNESS

# ---------------------------------------------------------------------------------------------
# models.modal
# ---------------------------------------------------------------------------------------------

def _inman(**kw):
    # Inman: M = diag(9, 1), K = [[27, -3], [-3, 3]] -> w = sqrt(2), 2 rad/s
    return ss.MechanicalSystem(INMAN_MASS, INMAN_STIFFNESS, name="inman", **kw)


@pytest.mark.parametrize("w1, w2", [(0.0, 5.0), (5.0, 0.0), (-1.0, 5.0), (5.0, -1.0), (2.0, 2.0)])
def test_rayleigh_from_ratios_rejects_bad_frequencies(w1, w2):
    with pytest.raises(InvalidParameterError, match="two different positive frequencies"):
        Rayleigh.from_ratios(0.1, w1, 0.1, w2)


@pytest.mark.parametrize("z1, w1, z2, w2", [(0.05, 0.5, 0.1, 20.0), (0.1, 20.0, 0.05, 0.5)])
def test_rayleigh_from_ratios_below_one_rad_per_s(z1, w1, z2, w2):
    # closed form of zeta_i = alpha/(2 w_i) + beta w_i/2 at two points:
    # alpha = 2 w1 w2 (z1 w2 - z2 w1)/(w2^2 - w1^2), beta = 2 (z2 w2 - z1 w1)/(w2^2 - w1^2)
    ray = Rayleigh.from_ratios(z1, w1, z2, w2)
    alpha = 2 * w1 * w2 * (z1 * w2 - z2 * w1) / (w2**2 - w1**2)
    beta = 2 * (z2 * w2 - z1 * w1) / (w2**2 - w1**2)
    assert ray.alpha == pytest.approx(alpha, rel=1e-13)  # a 2x2 solve: round-off only
    assert ray.beta == pytest.approx(beta, rel=1e-13)
    np.testing.assert_allclose(ray.ratios([w1, w2]), [z1, z2], rtol=1e-13)


def test_damping_source_ratios_and_values():
    model = _inman().modal(zeta=0.1)
    assert model.damping_source == "ratios"
    np.testing.assert_allclose(model.modal_damping, 2 * 0.1 * np.array([math.sqrt(2.0), 2.0]), rtol=1e-14)


def test_modal_model_arrays_are_read_only():
    model = _inman().modal(zeta=0.1)
    for name in ("eigenvalues", "modal_matrix", "mass_inv_sqrt", "modal_damping", "damping_coupling",
                 "mode_shapes"):
        arr = getattr(model, name)
        assert not arr.flags.writeable, name
        with pytest.raises(ValueError):
            arr[(0,) * arr.ndim] = 1.0


def test_modal_model_repr_shows_frequencies_in_hz_and_ratios():
    model = _inman().modal(zeta=0.1)
    text = repr(model)
    hz = re.search(r"natural_frequencies_hz=\[([^\]]*)\]", text)
    zeta = re.search(r"damping_ratios=\[([^\]]*)\]", text)
    assert hz and zeta, text
    # sqrt(2)/(2 pi) = 0.22508, 2/(2 pi) = 0.31831, printed to 4 decimals: half a unit in the last place
    np.testing.assert_allclose([float(v) for v in hz.group(1).split()],
                               [math.sqrt(2) / (2 * math.pi), 1 / math.pi], rtol=0, atol=5e-5)
    np.testing.assert_allclose([float(v) for v in zeta.group(1).split()], [0.1, 0.1], rtol=0, atol=5e-5)
    assert "system='inman'" in text and "damping_source='ratios'" in text


def test_modal_state_space_name():
    assert _inman().modal(zeta=0.1).state_space().name == "inman_modal"
