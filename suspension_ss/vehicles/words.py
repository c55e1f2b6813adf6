"""The vehicles' signal names in words, for axis labels and legends (:mod:`suspension_ss.plots`).

A position (``front``, ``rear`` or ``seat``) in a name is put in front of the
words: ``"wheel_front_vel"`` reads "front wheel velocity".
"""

__all__ = ["SIGNAL_WORDS"]

#: Words for the signal names the vehicles build (without their position).
SIGNAL_WORDS = {
    "body": "body displacement",
    "body_vel": "body velocity",
    "body_accel": "body acceleration",
    "wheel": "wheel displacement",
    "wheel_vel": "wheel velocity",
    "wheel_accel": "wheel acceleration",
    "heave": "heave displacement",
    "heave_vel": "heave velocity",
    "heave_accel": "heave acceleration",
    "pitch": "pitch angle",
    "pitch_vel": "pitch rate",
    "pitch_accel": "pitch acceleration",
    "stroke": "shock stroke",
    "suspension_travel": "suspension travel",
    "tire_deflection": "tire deflection",
    "tire_force": "dynamic tire force",
    "road": "road displacement",
    "road_elevation": "road elevation",
    "heave_force": "heave force",
    "pitch_moment": "pitch moment",
}
