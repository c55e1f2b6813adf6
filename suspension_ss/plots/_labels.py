"""Axis labels in words with units: ``body_accel / road`` is "body acceleration / road displacement [1/s^2]"."""

from __future__ import annotations

import re

from ..vehicles.words import SIGNAL_WORDS

#: Words for the signal names of the cars, declared by the vehicles (a position is added).
WORDS = SIGNAL_WORDS
_POSITIONS = ("front", "rear", "seat")


def words(name: str) -> str:
    """A signal name in words: ``"wheel_front_vel"`` -> ``"front wheel velocity"``."""
    tokens = name.split("_")
    where = [t for t in tokens if t in _POSITIONS]
    base = "_".join(t for t in tokens if t not in _POSITIONS)
    text = WORDS.get(base, base.replace("_", " "))
    if not where:
        return text
    return f"{text} at the seat" if where[0] == "seat" else f"{where[0]} {text}"


def simplify_unit(unit: str) -> str:
    """``"(m/s^2)/m"`` -> ``"1/s^2"``; other units unchanged."""
    match = re.fullmatch(r"\(m/(.+)\)/m", unit)
    return f"1/{match.group(1)}" if match else unit


def unit_words(unit: str) -> str:
    """A unit as written in a label: pint's ``"N * s / m"`` -> ``"N s/m"``, ``"m / s ** 2"`` -> ``"m/s^2"``."""
    text = re.sub(r"\s*\*\*\s*", "^", str(unit))
    text = re.sub(r"\s*\*\s*", " ", text)
    return re.sub(r"\s*/\s*", "/", text).strip()


def ratio_label(output: str, input_name: str, unit: str) -> str:
    """``"body acceleration / road displacement [1/s^2]"``."""
    return f"{words(output)} / {words(input_name)} [{simplify_unit(unit)}]"
