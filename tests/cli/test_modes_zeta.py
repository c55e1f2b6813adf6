"""``suspension-ss modes ... --zeta`` (the README's example): the text output shows the zeta given (issue 18, item 5)."""

import json
import math
import re

import numpy as np

from suspension_ss.cli import main

CAR = ["--sprung-mass", "300 kg", "--unsprung-mass", "40 kg", "--suspension-stiffness", "20 kN/m",
       "--tire-stiffness", "200 kN/m"]
M_S, M_U, K_S, K_T = 300.0, 40.0, 20e3, 200e3


def _closed_form_w():
    # det(K - lambda M) = 0 for the quarter car: m_s m_u l^2 - (k_s m_u + (k_s + k_t) m_s) l + k_s k_t = 0
    a, b, c = M_S * M_U, -(K_S * M_U + (K_S + K_T) * M_S), K_S * K_T
    disc = math.sqrt(b * b - 4 * a * c)
    return np.sqrt([(-b - disc) / (2 * a), (-b + disc) / (2 * a)])


def _modes(capsys, *zeta, json_=False):
    assert main(["modes", *CAR, "--zeta", *zeta, *(["--json"] if json_ else [])]) == 0
    return capsys.readouterr().out


def _summary(text: str) -> dict:
    """The ``key  value [unit]`` lines of the text summary printed after the worksheet."""
    block = text[text.rindex("\nmodes\n"):]
    return {m[1]: float(m[2]) for m in re.finditer(r"^  (mode_\w+)\s+(\S+)", block, re.M)}


def _worksheet_zeta(text: str) -> list[float]:
    line = re.search(r"^Damping ratios.*\n\s*\[([^\]]*)\]", text, re.M)
    return [float(v) for v in line[1].split()]


def test_text_shows_the_zeta_given(capsys):
    text = _modes(capsys, "0.3")
    assert _worksheet_zeta(text) == [0.3, 0.3]
    assert re.search(r"modal damping ratios\s+\(0\.3, 0\.3\)", text)
    scalars = _summary(text)
    assert scalars["mode_1_complex_damping_ratio"] == scalars["mode_2_complex_damping_ratio"] == 0.3


def test_text_agrees_with_json(capsys):
    for zeta in (("0.3",), ("0.5", "0.15")):
        text = _summary(_modes(capsys, *zeta))
        data = json.loads(_modes(capsys, *zeta, json_=True))["scalars"]
        assert set(text) == set(data)
        for key, value in text.items():
            # the text prints 6 significant digits (%.6g): a relative rounding error of at most 5e-6
            assert math.isclose(value, data[key]["value"], rel_tol=5e-6), key
        ratios = [data[f"mode_{i}_complex_damping_ratio"]["value"] for i in (1, 2)]
        assert ratios == [float(z) for z in (zeta * 2)[:2]]


def test_frequencies_against_the_closed_form(capsys):
    # the undamped frequencies do not depend on zeta: the 2x2 eigenproblem's roots, within 6 printed digits
    w = _closed_form_w()
    text = _summary(_modes(capsys, "0.3"))
    for i in (1, 2):
        assert math.isclose(text[f"mode_{i}_undamped_natural_frequency_rad_s"], w[i - 1], rel_tol=5e-6)
        assert math.isclose(text[f"mode_{i}_complex_natural_frequency_hz"], w[i - 1] / (2 * math.pi), rel_tol=5e-6)
