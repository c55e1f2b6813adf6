"""Models: the physical :class:`MechanicalSystem`, its :class:`ModalModel`, and design stacks."""

from .mechanical import MechanicalSystem, Output, RoadInput
from .modal import ModalInput, ModalModel, Rayleigh, modal_analysis
from .protocol import Model, resolve_model

__all__ = ["MechanicalSystem", "Output", "RoadInput", "ModalInput", "ModalModel", "Rayleigh",
           "modal_analysis", "Model", "resolve_model"]
