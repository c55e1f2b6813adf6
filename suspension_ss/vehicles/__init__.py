"""Vehicle builders: the quarter car and the heave/pitch half car, each returning models."""

from .base import CarModel
from .half_car import HalfCar
from .quarter_car import CONVENTIONS, Linkage, QuarterCar, wheel_rate_factor

__all__ = ["CarModel", "HalfCar", "QuarterCar", "Linkage", "wheel_rate_factor", "CONVENTIONS"]
