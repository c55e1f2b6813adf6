"""Standard gravity and the static equilibrium of a system under it, defined once for the package."""

from __future__ import annotations

import numpy as np

from .modal import rigid_body_tolerance

__all__ = ["STANDARD_GRAVITY", "gravity_static_value"]

#: Standard gravity (m/s^2), CGPM 1901 (exact by definition).
STANDARD_GRAVITY = 9.80665


def gravity_static_value(system, output: str) -> float | None:
    """Static value of *output* under gravity, ``row . (-K^-1 M g e)``, or None.

    ``e`` is 1 on translational degrees of freedom and 0 on rotations; the row is
    the output's displacement row (road inputs are zero at the static state).

    Parameters
    ----------
    system : MechanicalSystem
        The system.
    output : str
        One of its outputs.

    Returns
    -------
    float or None
        ``None`` for an unknown output or a system with a rigid-body mode (no
        static equilibrium under gravity).
    """
    spec = system.output_spec
    if output not in spec.names:
        return None
    e = np.array([1.0 if u == "m" else 0.0 for u in system.dof_units])
    tol, mu = rigid_body_tolerance(system.stiffness)
    if np.any(mu <= tol):  # a rigid-body mode has no static equilibrium under gravity
        return None
    x_static = np.linalg.solve(system.stiffness, -system.mass @ (STANDARD_GRAVITY * e))
    return float(spec.displacement[spec.names.index(output)] @ x_static)
