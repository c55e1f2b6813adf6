"""Validation helpers shared by the constructors (private)."""

from __future__ import annotations

import numbers

import numpy as np

from .errors import InvalidParameterError, ParameterTypeError, SuspensionError, UnitError, describe
from .units import DIMENSIONS, to_si

#: Relative tolerance for symmetry and definiteness checks of M, K and C.
MATRIX_RTOL = 1e-10

#: The magnitudes (SI units) a physical parameter may take: a positive mass, rate,
#: length, speed or time (:func:`positive`) lies in ``[PHYSICAL_MIN, PHYSICAL_MAX]``
#: (a non-negative one, e.g. a damping, may be 0 or tiny: it is never divided by),
#: and no entry of M, K or C exceeds ``PHYSICAL_MAX``.  Every vehicle quantity lies
#: far inside (an electron is 9e-31 kg, the sun 2e30 kg), and products of a few
#: such numbers stay far from float overflow: a sprung mass of 1e308 kg or
#: 5e-324 kg gave inf in ``M^-1/2 K M^-1/2``.  Outside it is a unit or typing mistake.
PHYSICAL_MIN = 1e-30
PHYSICAL_MAX = 1e30

#: The largest modal damping ratio accepted.  Above it an over-damped mode's two
#: real poles, ``w (zeta -+ sqrt(zeta^2 - 1))``, are more than ``4 zeta^2 = 4e6``
#: apart: the slow one is lost to rounding and ``2 zeta w`` can overflow (``zeta=1e308``
#: gave inf); such a ratio is a typing or unit mistake, not a damper.
MAX_DAMPING_RATIO = 1e3


def refuse_complex(value, name: str, what: str = "a real numeric array") -> None:
    """Raise :class:`ParameterTypeError` naming *name* if *value* holds complex numbers.

    ``numpy.asarray(value, float)`` and ``float(value)`` would drop the imaginary
    part (with at most a warning); every array parameter passes through here
    first.  A pint quantity is judged by its magnitude.  Values numpy cannot
    make an array of (ragged lists) are left to the caller's conversion.
    """
    if hasattr(value, "magnitude") and hasattr(value, "dimensionality"):
        value = value.magnitude
    try:
        complex_ = np.iscomplexobj(value)
    except (TypeError, ValueError):  # ragged or unconvertible: not complex, rejected by the caller
        complex_ = False
    if complex_:
        raise ParameterTypeError(
            f"{name}={describe(value)} is complex: expected {what} (its imaginary part "
            "would be dropped); pass the real part explicitly if that is what you mean"
        )


def real_array(value, name: str, ndim: int | None = None) -> np.ndarray:
    """Return *value* as a finite float array, or raise naming *name*.

    Raises
    ------
    UnitError
        For a pint quantity (array parameters take SI floats).
    ParameterTypeError
        For complex, boolean, non-numeric or ragged values.
    InvalidParameterError
        For the wrong number of dimensions or a non-finite entry.
    """
    if hasattr(value, "magnitude") and hasattr(value, "dimensionality"):
        raise UnitError(
            f"{name} is a pint quantity ({value.units}): matrix and array parameters take SI floats; "
            f"convert it first, e.g. {name}.m_as('kg') or .m_as('N/m')"
        )
    refuse_complex(value, name)
    try:
        if np.asarray(value).dtype == bool:
            raise TypeError("a bool is not a number")
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise ParameterTypeError(
            f"{name}={describe(value)}: expected a real numeric array (a number, or nested lists of "
            "numbers of equal lengths)"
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
    """Return a finite, square, symmetric matrix, or raise naming *name*.

    Raises
    ------
    InvalidParameterError
        For an empty matrix (a system needs at least one degree of freedom), a
        matrix that is not square, symmetric or of *size*, or non-finite entries.
    ParameterTypeError, UnitError
        As for :func:`real_array`.
    """
    arr = real_array(value, name)
    if arr.ndim == 0:
        arr = arr.reshape(1, 1)
    if arr.size == 0:
        raise InvalidParameterError(
            f"{name} has shape {arr.shape}: a mechanical system needs at least one degree of freedom "
            "(give a 1x1 or larger matrix)"
        )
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
    if scale > PHYSICAL_MAX:
        i, j = np.unravel_index(np.argmax(np.abs(arr)), arr.shape)
        raise InvalidParameterError(
            f"{name}[{i},{j}]={arr[i, j]:g}: matrix entries must be at most {PHYSICAL_MAX:g} in magnitude "
            "(SI units: kg, N/m, N s/m); check the units"
        )
    asym = float(np.max(np.abs(arr - arr.T)))
    if asym > MATRIX_RTOL * scale:
        i, j = np.unravel_index(np.argmax(np.abs(arr - arr.T)), arr.shape)
        raise InvalidParameterError(
            f"{name} is not symmetric: {name}[{i},{j}]={arr[i, j]} but "
            f"{name}[{j},{i}]={arr[j, i]}; a linear mechanical system has symmetric matrices"
        )
    sym = 0.5 * arr + 0.5 * arr.T
    sym.setflags(write=False)
    return sym


def check_definite(arr: np.ndarray, name: str, *, strict: bool) -> None:
    """Raise unless *arr* is positive definite (*strict*) or semi-definite.

    The definite check refuses only what is not positive definite in floating
    point: a non-positive eigenvalue (for a diagonal matrix, a non-positive
    entry), or one below ``N eps`` of the largest, which double precision cannot
    tell from zero (LAPACK's Cholesky then fails or carries no digit).  A
    diagonal matrix with positive entries is always accepted: its eigenvalues
    and ``M^-1/2`` are exact.  A wide but resolvable spread of a full matrix
    (1 kg and 1e12 kg) is accepted; the modal analysis then carries a relative
    error of about ``cond(M) eps``.
    """
    n = arr.shape[0]
    diag = np.diagonal(arr)
    diagonal = strict and np.count_nonzero(arr - np.diag(diag)) == 0  # exact eigenvalues, exact M^-1/2
    eig = np.sort(diag) if diagonal else np.linalg.eigvalsh(arr)
    scale = max(float(np.max(np.abs(eig))), np.finfo(float).tiny)
    lowest = float(eig[0])
    if strict and lowest <= 0:
        raise InvalidParameterError(
            f"{name} is not positive definite (smallest eigenvalue {lowest:.6g}): "
            "every mass and inertia must be positive"
        )
    if strict and not diagonal and lowest <= n * np.finfo(float).eps * scale:
        raise InvalidParameterError(
            f"{name} is singular to working precision: its eigenvalues span {lowest:.6g} to {scale:.6g} "
            f"(condition number {scale / lowest:.3g}, above 1/(N eps) = {1 / (n * np.finfo(float).eps):.3g}); "
            "a mass or inertia this small beside the others cannot be resolved in double precision: "
            "remove that degree of freedom or model it as massless"
        )
    if not strict and lowest < -MATRIX_RTOL * scale:
        raise InvalidParameterError(
            f"{name} is not positive semi-definite (smallest eigenvalue {lowest:.6g}): "
            "spring and damper rates must be non-negative"
        )


def _finite_number(value, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterTypeError(f"{name}={describe(value)}: expected a real number")
    try:
        value = float(value)
    except OverflowError:  # an int beyond the float range
        raise InvalidParameterError(f"{name}={describe(value)}: too large; expected a finite number") from None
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
    """Convert to SI and require a positive (or non-negative) value.

    Raises
    ------
    InvalidParameterError
        For a negative (or zero, unless *allow_zero*) value, one above
        ``PHYSICAL_MAX`` or, unless *allow_zero*, below ``PHYSICAL_MIN`` (SI units).
    UnitError, ParameterTypeError
        As for :func:`~suspension_ss.units.to_si`.
    """
    out = to_si(value, dimension, name)
    if out < 0 or (out == 0 and not allow_zero):
        need = "non-negative" if allow_zero else "positive"
        raise InvalidParameterError(f"{name}={out:g}: expected a {need} {dimension}")
    # a strictly positive value may be divided by, so it has the lower bound too; a tiny damping is as good as 0
    if out > PHYSICAL_MAX or (not allow_zero and out < PHYSICAL_MIN):
        unit = DIMENSIONS[dimension]
        raise InvalidParameterError(
            f"{name}={out:g}: a {dimension} must lie between {PHYSICAL_MIN:g} and {PHYSICAL_MAX:g} "
            f"(SI units{', ' + unit if unit else ''}); check the unit"
        )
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


def boolean(value, name: str) -> bool:
    """Return *value* as a bool if it is one (``numpy.bool_`` included), else raise naming *name*.

    A flag given as ``"no"``, ``0`` or ``None`` is refused rather than read by its truth
    value (``"no"`` is truthy).

    Parameters
    ----------
    value : object
        The flag given.
    name : str
        The parameter's name, for the message.

    Returns
    -------
    bool

    Raises
    ------
    ParameterTypeError
        For anything but ``True`` or ``False``.
    """
    if not isinstance(value, (bool, np.bool_)):
        raise ParameterTypeError(f"{name}={describe(value)}: expected True or False")
    return bool(value)


def call_user(func, arg, what: str):
    """Call a user's function; an exception inside it becomes one :class:`InvalidParameterError`.

    The message names the function (*what*, e.g. ``"road callable"``) and the
    original error, which stays chained as ``__cause__``; the package's own typed
    errors pass through unchanged.
    """
    try:
        return func(arg)
    except SuspensionError:
        raise
    except Exception as err:  # noqa: BLE001 - any failure of user code is reported as bad input
        raise InvalidParameterError(
            f"{what} {describe(func)} raised {type(err).__name__}: {err}; it must accept a float array "
            "and return an array of the same shape"
        ) from err
