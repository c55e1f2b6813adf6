"""Scenario files: a study described in TOML, checked against a schema, run by the library.

A scenario file has these tables (every quantity a number in SI units or a
string with units, e.g. ``"5.4 slug"``; nothing is ever evaluated)::

    name = "Mini-Baja over the paper's road"

    [vehicle]                    # model = "quarter_car" or "half_car"
    model = "quarter_car"
    preset = "mini_baja"         # optional: start from the paper's car...
    sprung_mass = "5.4 slug"     # ...and change any parameter (QuarterCar.to_dict() keys)

    [damping]                    # zeta = [0.5, 0.15], or physical = true
    zeta = [0.5, 0.15]

    [road]                       # type = paper | bump | iso8608 | csv | sine | step | pothole | flat
    type = "paper"

    [run]
    speed = "10 mph"
    duration = "4 s"
    dt = "1 ms"
    analyses = ["modes", "simulate", "comfort", "road_holding", "working_space", "transmissibility", "sweep"]

    [outputs]                    # optional: what to tabulate and evaluate
    time = ["body", "body_accel"]
    transmissibility = ["body", "body_accel"]

    [sweep]                      # optional: one vehicle parameter over values
    parameter = "suspension_damping"
    values = ["300 N*s/m", "600 N*s/m"]
    metrics = ["a_w", "tire_load_rms"]

Every key left out takes a stated default -- ``[run]`` ``speed = "10 mph"``,
``duration = "2 s"``, ``dt = "1 ms"``, ... (the full list in
:mod:`suspension_ss.scenarios.spec`) -- and a run records each default it used in
``summary.json`` under ``"defaults"`` (:attr:`Scenario.defaults`).  A paper road's
``[road] speed`` and a ``[run] speed`` that differ are refused
(:class:`ScenarioValueError` naming both); given in ``[road]`` alone, it is the run's too.

:meth:`Scenario.from_toml` reads and checks a file, :meth:`Scenario.run`
returns a :class:`ScenarioResult`; every problem in a file raises a
:class:`ScenarioError` subclass whose one-line message names the file, the
line and the key.  No warning of a run is silenced: each (a tire lifting off, a
coarse step, ...) is recorded as a :class:`RecordedWarning` in
:attr:`ScenarioResult.warnings` and in ``summary.json`` under ``"warnings"``
(``{"category": "LinearityWarning", "message": ...}``), raised again once to the
caller, and printed by the command line on standard error.
"""

from .scenario import RecordedWarning, ResultTable, Scalar, Scenario, ScenarioResult
from .schema import (
    ScenarioError,
    ScenarioKeyError,
    ScenarioSyntaxError,
    ScenarioTypeError,
    ScenarioUnitError,
    ScenarioValueError,
)

__all__ = [
    "Scenario",
    "ScenarioResult",
    "RecordedWarning",
    "ResultTable",
    "Scalar",
    "ScenarioError",
    "ScenarioSyntaxError",
    "ScenarioKeyError",
    "ScenarioTypeError",
    "ScenarioUnitError",
    "ScenarioValueError",
]
