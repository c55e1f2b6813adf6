"""Design sweeps, Pareto fronts, optimisation and Monte Carlo over suspension designs.

* :func:`sweep` -- every design of a parameter grid, evaluated in stacks, into an :class:`xarray.Dataset`;
* :func:`pareto_front` -- the non-dominated designs of a sweep;
* :func:`best_design` -- the best cell of a sweep under upper-bound constraints;
* :func:`optimize` -- the best design within bounds under metric constraints (:mod:`scipy.optimize`);
* :func:`monte_carlo` -- metrics over random-road realisations and parameter scatter.

Metrics are named (:data:`~suspension_ss.sweeps.metrics.METRICS`) or
callables (:class:`Metric`); executors are described in
:mod:`suspension_ss.sweeps.executors`.
"""

from .best import BestDesign, best_design
from .core import sweep
from .errors import MetricError, ModalRatioWarning, SweepError
from .metrics import METRICS, Metric
from .montecarlo import MonteCarloResult, monte_carlo
from .optimization import OptimizationResult, optimize
from .pareto import pareto_front

__all__ = [
    "sweep",
    "best_design",
    "BestDesign",
    "pareto_front",
    "optimize",
    "OptimizationResult",
    "monte_carlo",
    "MonteCarloResult",
    "Metric",
    "METRICS",
    "SweepError",
    "MetricError",
    "ModalRatioWarning",
]
