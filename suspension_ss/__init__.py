"""suspension_ss: vehicle suspension ride dynamics by linear modal analysis.

The public names are re-exported here; importing the package has no side
effects (no plotting style, no unit registry until first use).
"""

from .errors import (
    InvalidParameterError,
    LinearityWarning,
    ParameterTypeError,
    SuspensionError,
    SuspensionWarning,
    TimeStepWarning,
    UnitError,
)
from .figure9 import Exceedance, exceedance
from .fourier import FourierSeries, fourier_series
from .frequency import frequency_response, modal_frf, transmissibility
from .half_car import HalfCar
from .mechanical import MechanicalSystem, Output, RoadInput
from .modal import ModalInput, ModalModel, Rayleigh
from .periodic import periodic_response
from .quarter_car import Linkage, QuarterCar, wheel_rate_factor
from .report import Worksheet, modal_worksheet
from .roads import ISO8608Road, RoadProfile, paper_road
from .simulation import simulate
from .units import to_si, unit_registry

__all__ = [
    "periodic_response",
    "simulate",
    "exceedance",
    "Exceedance",
    "TimeStepWarning",
    "RoadProfile",
    "ISO8608Road",
    "paper_road",
    "FourierSeries",
    "fourier_series",
    "frequency_response",
    "modal_frf",
    "transmissibility",
    "MechanicalSystem",
    "RoadInput",
    "Output",
    "ModalModel",
    "ModalInput",
    "Rayleigh",
    "QuarterCar",
    "HalfCar",
    "Linkage",
    "wheel_rate_factor",
    "Worksheet",
    "modal_worksheet",
    "SuspensionError",
    "InvalidParameterError",
    "ParameterTypeError",
    "UnitError",
    "SuspensionWarning",
    "LinearityWarning",
    "to_si",
    "unit_registry",
]

__version__ = "0.1.0"
