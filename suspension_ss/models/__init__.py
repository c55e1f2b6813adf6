"""Models: the physical :class:`MechanicalSystem`, its :class:`ModalModel`, and design stacks."""

from .gravity import STANDARD_GRAVITY, gravity_static_value
from .mechanical import MechanicalSystem, Output, RoadInput
from .modal import ModalInput, ModalModel, Rayleigh, modal_analysis
from .protocol import Model, resolve_model
from .roles import AXLES, CORNERS, Role, SignalRole, location_dimension

__all__ = ["MechanicalSystem", "Output", "RoadInput", "ModalInput", "ModalModel", "Rayleigh",
           "modal_analysis", "Model", "resolve_model", "Role", "SignalRole", "AXLES", "CORNERS",
           "location_dimension", "STANDARD_GRAVITY", "gravity_static_value"]
