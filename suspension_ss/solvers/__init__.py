"""Solvers: functions of a model's second-order form, for one model or a stack of designs.

``simulate`` dispatches time responses to the recursive, lsim or convolution
solver; ``stream`` runs long road logs chunk by chunk; ``frequency`` evaluates
frequency responses and transmissibility.
"""

from .frequency import frequency_array, frequency_response, modal_frf, transmissibility
from .signals import time_grid
from .simulate import METHODS, simulate
from .stream import OutputChunk, stream

__all__ = ["METHODS", "simulate", "stream", "OutputChunk", "time_grid", "frequency_array", "frequency_response",
           "modal_frf", "transmissibility"]
