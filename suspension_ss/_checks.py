"""Validation helpers shared by the constructors (private)."""

from __future__ import annotations

import numbers

import numpy as np

from .errors import InvalidParameterError, ParameterTypeError, UnitError, describe
from .units import to_si

#: Relative tolerance for symmetry and definiteness checks of M, K and C.
MATRIX_RTOL = 1e-10


def real_array(value, name: str, ndim: int | None = None) -> np.ndarray:
    """Return *value* as a finite float array, or raise naming *name*."""
    if hasattr(value, "magnitude") and hasattr(value, "dimensionality"):
        raise UnitError(
            f"{name} is a pint quantity ({value.units}): matrix and array parameters take SI floats; "
            f"convert it first, e.g. {name}.m_as('kg') or .m_as('N/m')"
        )
    if np.iscomplexobj(value):
        raise ParameterTypeError(
            f"{name}={describe(value)} is complex: expected a real numeric array (its imaginary part "
            "would be dropped); pass the real part explicitly if that is what you mean"
        )
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterTypeError(
            f"{name}={describe(value)}: expected a real numeric array"
        ) from None
    if ndim is not None and arr.ndim != ndim:
        raise InvalidParameterError(
            f"{name} has shape {arr.shape}: expected a {ndim}-dimensional array"
        )
    if not np.all(np.isfinite(arr)):
        bad = np.argwhere(~np.isfinite(arr))[0]
        raise InvalidParameterError(
            f"{name} contains {arr[tuple(bad)]} at index {tuple(int(i) for i in bad)}: "
            "every entry must be finite"
        )
    arr.setflags(write=False)
    return arr


def square_matrix(value, name: str, size: int | None = None) -> np.ndarray:
    """Return a finite, square, symmetric matrix, or raise naming *name*."""
    arr = real_array(value, name)
    if arr.ndim == 0:
        arr = arr.reshape(1, 1)
    if arr.ndim != 2 or arr.shape[0] != arr.shape[1]:
        raise InvalidParameterError(
            f"{name} has shape {arr.shape}: it must be a square matrix"
        )
    if size is not None and arr.shape[0] != size:
        raise InvalidParameterError(
            f"{name} has shape {arr.shape} but the mass matrix is {size}x{size}: "
            "M, K and C must have the same size"
        )
    scale = max(float(np.max(np.abs(arr))), np.finfo(float).tiny)
    asym = float(np.max(np.abs(arr - arr.T)))
    if asym > MATRIX_RTOL * scale:
        i, j = np.unravel_index(np.argmax(np.abs(arr - arr.T)), arr.shape)
        raise InvalidParameterError(
            f"{name} is not symmetric: {name}[{i},{j}]={arr[i, j]} but "
            f"{name}[{j},{i}]={arr[j, i]}; a linear mechanical system has symmetric matrices"
        )
    sym = 0.5 * (arr + arr.T)
    sym.setflags(write=False)
    return sym


def check_definite(arr: np.ndarray, name: str, *, strict: bool) -> None:
    """Raise unless *arr* is positive definite (*strict*) or semi-definite."""
    eig = np.linalg.eigvalsh(arr)
    scale = max(float(np.max(np.abs(eig))), np.finfo(float).tiny)
    lowest = float(eig[0])
    if strict and lowest <= MATRIX_RTOL * scale:
        raise InvalidParameterError(
            f"{name} is not positive definite (smallest eigenvalue {lowest:.6g}): "
            "every mass and inertia must be positive"
        )
    if not strict and lowest < -MATRIX_RTOL * scale:
        raise InvalidParameterError(
            f"{name} is not positive semi-definite (smallest eigenvalue {lowest:.6g}): "
            "spring and damper rates must be non-negative"
        )


def _finite_number(value, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterTypeError(f"{name}={describe(value)}: expected a real number")
    value = float(value)
    if not np.isfinite(value):
        raise InvalidParameterError(f"{name}={value}: expected a finite number")
    return value


def signal_name(value, name: str) -> str:
    """Check that *value* is a usable signal name."""
    if not isinstance(value, str) or not value.isidentifier():
        raise InvalidParameterError(
            f"{name}={describe(value)}: signal names must be identifiers such as 'body' or 'x1'"
        )
    return value


def positive(value, dimension: str, name: str, *, allow_zero: bool = False) -> float:
    """Convert to SI and require a positive (or non-negative) value."""
    out = to_si(value, dimension, name)
    if out < 0 or (out == 0 and not allow_zero):
        need = "non-negative" if allow_zero else "positive"
        raise InvalidParameterError(f"{name}={out:g}: expected a {need} {dimension}")
    return out


def time_step(dt) -> float:
    """Validate a solver's time step: a finite positive scalar (s), or raise naming ``dt``."""
    try:
        value = np.asarray(dt, dtype=float)
    except (TypeError, ValueError):
        raise InvalidParameterError(f"dt={describe(dt)}: expected a finite scalar > 0") from None
    if value.ndim or not np.isfinite(value) or value <= 0:
        raise InvalidParameterError(f"dt={describe(dt)}: expected a finite scalar > 0")
    return float(value)
