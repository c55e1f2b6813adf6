"""One error hierarchy for the whole package.

Every error raised on purpose by :mod:`suspension_ss` derives from
:class:`SuspensionError` *and* from the built-in exception a user would expect
(``ValueError`` for a bad value, ``TypeError`` for a bad type), so either can be
caught.  Messages name the parameter, the value seen and what is expected.
"""

from __future__ import annotations

__all__ = [
    "SuspensionError",
    "InvalidParameterError",
    "ParameterTypeError",
    "UnitError",
    "MissingFileError",
    "MainGuardError",
    "SuspensionWarning",
    "LinearityWarning",
    "TimeStepWarning",
]


class SuspensionError(Exception):
    """Base class of every error raised by suspension_ss."""


class InvalidParameterError(SuspensionError, ValueError):
    """A parameter has the right type but a value that cannot be used."""


class ParameterTypeError(SuspensionError, TypeError):
    """A parameter has a type that cannot be used."""


class UnitError(SuspensionError, ValueError):
    """A quantity has the wrong physical dimension, or a unit is unknown."""


class MissingFileError(InvalidParameterError, FileNotFoundError):
    """A file named by a parameter does not exist (also a :class:`FileNotFoundError`)."""


class MainGuardError(SuspensionError, RuntimeError):
    """Worker processes could not start because the script has no ``if __name__ == "__main__":`` guard.

    Worker processes started by *spawn* (a Dask local cluster; any pool on
    macOS and Windows) import the user's script again; without the guard they
    re-run the sweep at import and die.  Also a :class:`RuntimeError`, as
    :mod:`multiprocessing` raises in that case.
    """


class SuspensionWarning(UserWarning):
    """Base class of every warning issued by suspension_ss."""


class LinearityWarning(SuspensionWarning):
    """The linear model is being asked for motions too large to trust.

    The message names the way past the limit: ``car.with_limits(...)`` (bump
    stops, top-out, tire lift-off) returns a nonlinear model that
    :func:`~suspension_ss.simulate` runs through it.
    """


class TimeStepWarning(SuspensionWarning):
    """The time step is too coarse for the model's fastest mode."""


def describe(value: object, limit: int = 60) -> str:
    """Return a short ``repr`` of *value* for an error message."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
