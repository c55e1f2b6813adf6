"""What every model provides to the solvers: the :class:`Model` protocol.

A solver never asks *which* model it was given.  It reads what every model
exposes -- its :class:`~suspension_ss.core.form.SecondOrderForm` (``form``),
the physical outputs in the form's coordinates (``output_matrices``), the
system that names the signals (``system``) and ``initial_state()`` -- so a
:class:`~suspension_ss.MechanicalSystem` (full state), a
:class:`~suspension_ss.ModalModel` (decoupled modes) and a
:class:`~suspension_ss.ModelStack` (many designs) all run through the same code.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from ..errors import ParameterTypeError

__all__ = ["Model", "resolve_model"]


@runtime_checkable
class Model(Protocol):
    """The interface the solvers use.

    Attributes
    ----------
    system : MechanicalSystem
        Names the signals (degrees of freedom, inputs, outputs) and their units.
    form : SecondOrderForm
        ``z'' = -K_z z - C_z z' + G_k y + G_c y' + G_f f`` with ``x = T z``.
    output_matrices : OutputMatrices
        The physical outputs in the form's coordinates.
    """

    @property
    def system(self): ...  # pragma: no cover - protocol

    @property
    def form(self): ...  # pragma: no cover - protocol

    @property
    def output_matrices(self): ...  # pragma: no cover - protocol

    def initial_state(self, x0=None, v0=None, road0=None):  # pragma: no cover - protocol
        """The state for physical initial conditions.

        Parameters
        ----------
        x0, v0 : array_like, optional
            Initial displacements and velocities of the degrees of freedom.
        road0 : array_like, optional
            Road displacements at the first time.
        """


def resolve_model(model, name: str = "model"):
    """Return *model* if it provides the :class:`Model` protocol, else raise a helpful error.

    Parameters
    ----------
    model : object
        A ModalModel, MechanicalSystem or ModelStack.
    name : str
        Parameter name for the message.

    Returns
    -------
    Model

    Raises
    ------
    ParameterTypeError
        For a car (pass ``car.modal()`` or ``car.system()``) or anything else.
    """
    if isinstance(model, Model):
        return model
    if hasattr(model, "modal") and hasattr(model, "system"):
        raise ParameterTypeError(
            f"{name}={type(model).__name__}: pass {name}.modal() for the modal model or "
            f"{name}.system() for the full-state model with the physical dampers"
        )
    raise ParameterTypeError(
        f"{name}={type(model).__name__}: expected a ModalModel, a MechanicalSystem or a ModelStack"
    )
