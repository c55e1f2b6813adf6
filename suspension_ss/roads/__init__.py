"""Road profiles: elevation and exact slope as functions of distance.

Deterministic profiles live in :mod:`suspension_ss.roads.profiles`, ISO 8608
random roads in :mod:`suspension_ss.roads.iso8608`; every public name is
re-exported here, e.g. ``from suspension_ss.roads import paper_road, ISO8608Road``.
"""

from .iso8608 import CLASSES, N0, ISO8608Road, iso8608_psd, iso8608_time_psd
from .profiles import (
    CallableProfile,
    CosineBump,
    Flat,
    HalfSineBump,
    Log,
    Pothole,
    Ramp,
    RoadProfile,
    SampledProfile,
    ScaledProfile,
    ShiftedProfile,
    SineBumpTrain,
    SineWave,
    Step,
    SumProfile,
    as_profile,
    distance_travelled,
    paper_road,
    sequence,
)

__all__ = [
    "CLASSES",
    "N0",
    "CallableProfile",
    "CosineBump",
    "Flat",
    "HalfSineBump",
    "ISO8608Road",
    "Log",
    "Pothole",
    "Ramp",
    "RoadProfile",
    "SampledProfile",
    "ScaledProfile",
    "ShiftedProfile",
    "SineBumpTrain",
    "SineWave",
    "Step",
    "SumProfile",
    "as_profile",
    "distance_travelled",
    "iso8608_psd",
    "iso8608_time_psd",
    "paper_road",
    "sequence",
]
