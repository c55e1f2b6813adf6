"""suspension_ss: vehicle suspension ride dynamics by linear modal analysis.

The public names are re-exported here; importing the package has no side
effects (no plotting style, no figure, no unit registry until first use).

The package is laid out in layers, each importing only from those below it:
``errors``/``units`` (0), ``core`` (unit-free numerics on stacks, 1), ``models``
and ``roads`` (2), ``results`` (3), ``vehicles`` and ``solvers`` (4),
``analysis`` (5), ``paper`` (6), ``plots`` (7) and ``cli`` (8).
"""

from .errors import (
    InvalidParameterError,
    LinearityWarning,
    MainGuardError,
    MissingFileError,
    ParameterTypeError,
    SuspensionError,
    SuspensionWarning,
    TimeStepWarning,
    UnitError,
)
from . import plots
from .analysis import iso2631
from .analysis.fourier import FourierSeries, fourier_series
from .analysis.modal_error import ModalError, modal_error
from .analysis.periodic import bump_passing_frequency, periodic_response
from .analysis.ride import RoadHolding, WorkingSpace, road_holding, working_space
from .analysis.spectral import SpectralResponse, spectral_response
from .analysis.worksheet import Worksheet, half_car_worksheet, modal_worksheet
from .models.complex_modes import ComplexModes
from .models import MechanicalSystem, ModalInput, ModalModel, Output, Rayleigh, RoadInput, Role, SignalRole
from .models.protocol import DesignBatch
from .models.stack import ModelStack, stack
from .paper.figure9 import Exceedance, exceedance
from .results import SimulationResponse
from .roads import ISO8608Road, RoadProfile, paper_road
from .scenarios import Scenario, ScenarioError, ScenarioResult
from .solvers import OutputChunk, frequency_response, modal_frf, simulate, stream, transmissibility
from .solvers.frequency import road_delays
from .solvers.pade import PadeRoadModel, pade_road_model
from .sweeps import (
    MetricError,
    MonteCarloResult,
    OptimizationResult,
    SweepError,
    monte_carlo,
    optimize,
    pareto_front,
    sweep,
)
from .units import to_si, unit_registry
from .vehicles import HalfCar, Linkage, QuarterCar, wheel_rate_factor
from .vehicles.half_car import OlleyReport

__all__ = [
    "iso2631",
    "Scenario",
    "ScenarioResult",
    "ScenarioError",
    "plots",
    "sweep",
    "pareto_front",
    "optimize",
    "monte_carlo",
    "SweepError",
    "MetricError",
    "OptimizationResult",
    "MonteCarloResult",
    "modal_error",
    "ModalError",
    "ComplexModes",
    "spectral_response",
    "SpectralResponse",
    "road_holding",
    "RoadHolding",
    "working_space",
    "WorkingSpace",
    "periodic_response",
    "bump_passing_frequency",
    "simulate",
    "stream",
    "OutputChunk",
    "stack",
    "ModelStack",
    "DesignBatch",
    "SimulationResponse",
    "exceedance",
    "Exceedance",
    "TimeStepWarning",
    "MissingFileError",
    "MainGuardError",
    "RoadProfile",
    "ISO8608Road",
    "paper_road",
    "FourierSeries",
    "fourier_series",
    "frequency_response",
    "modal_frf",
    "transmissibility",
    "road_delays",
    "pade_road_model",
    "PadeRoadModel",
    "MechanicalSystem",
    "RoadInput",
    "Output",
    "Role",
    "SignalRole",
    "ModalModel",
    "ModalInput",
    "Rayleigh",
    "QuarterCar",
    "HalfCar",
    "OlleyReport",
    "Linkage",
    "wheel_rate_factor",
    "Worksheet",
    "modal_worksheet",
    "half_car_worksheet",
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
