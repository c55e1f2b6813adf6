"""Design stacks of nonlinear models: designs with the same signals, run one by one.

``ss.stack([nl_1, nl_2, ...])`` of :class:`~suspension_ss.NonlinearSystem` designs (``car.with_limits(...)``)
gives a :class:`NonlinearStack`.  :func:`~suspension_ss.simulate` runs it design by design -- each design's
contacts switch on their own, at their own times, so the designs share no regime sequence that one
vectorised pass could follow -- every design on its own road signals (its own road offsets), and returns one
:class:`~suspension_ss.SimulationResponse` with the design axis of a linear stack: outputs
``(n_outputs, n_designs, n_t)``, ``output(name)`` ``(n_designs, n_t)``, ``events`` one tuple per design.
Each row is, to the last bit, the response of its design simulated alone.

A stack mixing linear and nonlinear designs is refused (:func:`~suspension_ss.stack`): the linear engine
cannot run the contacts, and running the linear designs through the nonlinear engines would change their
method silently.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import InvalidParameterError, ParameterTypeError, describe
from .mechanical import MechanicalSystem
from .nonlinear import NonlinearSystem
from .protocol import check_same_signals

__all__ = ["NonlinearStack"]


def _signature(model: NonlinearSystem) -> dict:
    return {"degrees of freedom": model.dof_names, "road inputs": model.road_names,
            "force inputs": model.force_names, "outputs": model.output_names,
            "output units": tuple(model.output_unit(n) for n in model.output_names)}


@dataclass(frozen=True, eq=False)
class NonlinearStack:
    """Nonlinear designs with the same signals, simulated one by one into one response.

    Parameters
    ----------
    models : sequence of NonlinearSystem
        At least one; with the same degrees of freedom, road and force inputs and outputs (the
        same elements, of any clearance, rate or table: ``car.with_limits(...)`` of each design).

    Raises
    ------
    ParameterTypeError
        For *models* that is not a sequence, or an item that is not a NonlinearSystem.
    InvalidParameterError
        For an empty stack, or designs whose signals differ (the message names the first mismatch).

    Examples
    --------
    >>> import suspension_ss as ss
    >>> car = ss.QuarterCar.mini_baja()
    >>> designs = ss.stack([car.with_limits(bump_stop=ss.BumpStop(c, 2e5)) for c in (0.02, 0.04)])
    >>> designs.n_designs
    2
    """

    models: tuple

    def __post_init__(self) -> None:
        if (isinstance(self.models, (str, bytes)) or not isinstance(self.models, (Sequence, np.ndarray))
                or (isinstance(self.models, np.ndarray) and self.models.ndim == 0)):
            raise ParameterTypeError(f"models={describe(self.models)}: expected a sequence of NonlinearSystems")
        models = tuple(self.models)
        if not models:
            raise InvalidParameterError("models is empty: a stack needs at least one design")
        for i, m in enumerate(models):
            if not isinstance(m, NonlinearSystem):
                hint = (" (a linear model: give it limits, car.with_limits(...), or stack the linear designs "
                        "apart)" if isinstance(m, MechanicalSystem) or hasattr(m, "batch") else "")
                raise ParameterTypeError(f"models[{i}]={type(m).__name__}: expected a NonlinearSystem{hint}")
        check_same_signals(models, _signature, " (the same elements, with the values that differ)")
        object.__setattr__(self, "models", models)

    def __len__(self) -> int:
        return len(self.models)

    def __getitem__(self, index):
        return self.models[index]

    def __iter__(self):
        return iter(self.models)

    def __repr__(self) -> str:
        return f"NonlinearStack(n_designs={self.n_designs}, name={self.name!r})"

    @property
    def n_designs(self) -> int:
        """Number of designs."""
        return len(self.models)

    @property
    def designs(self) -> tuple:
        """The designs (the same as :attr:`models`)."""
        return self.models

    @property
    def name(self) -> str:
        """The first design's name."""
        return self.models[0].name

    @property
    def system(self) -> MechanicalSystem:
        """The first design's linear system: it names the signals shared by every design."""
        return self.models[0].linear

    @property
    def output_names(self) -> tuple[str, ...]:
        """Output names shared by every design (the linear ones and the elements' forces)."""
        return self.models[0].output_names

    @property
    def state_names(self) -> tuple[str, ...]:
        """State names shared by every design (``x_<dof>``, ``v_<dof>``)."""
        return self.models[0].state_names

    def output_unit(self, name: str) -> str:
        """The SI unit of output *name* (the same for every design).

        Parameters
        ----------
        name : str

        Returns
        -------
        str
        """
        return self.models[0].output_unit(name)
