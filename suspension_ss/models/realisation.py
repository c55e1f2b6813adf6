"""Named python-control realisations shared by the physical and modal models (private)."""

from __future__ import annotations

import control as ct
import numpy as np

from .._checks import real_array
from ..errors import InvalidParameterError


def build_state_space(system, form, *, interleave, state_names, road_rate_inputs, name):
    """Build the named :class:`control.StateSpace` of a second-order form.

    *system* supplies the output definitions and signal names, *form* the
    dynamics.  Returns outputs in the system's order; rate-dependent outputs are
    included only when *road_rate_inputs* adds the ``<road>_rate`` inputs.
    """
    out = form.outputs(system.output_spec)
    a, b_road, b_force, c, d_road, d_rate, d_force, order = form.state_matrices(out, interleave=interleave)
    keep = np.ones(len(out.names), bool) if road_rate_inputs else ~out.rate_dependent()
    b = [b_road, b_force]
    d = [d_road, d_force]
    inputs = list(system.road_names) + list(system.force_names)
    if road_rate_inputs:
        b.insert(1, np.zeros_like(b_road))
        d.insert(1, d_rate)
        inputs = list(system.road_names) + [f"{r}_rate" for r in system.road_names] + list(system.force_names)
    b = np.hstack(b) if inputs else np.zeros((a.shape[0], 0))
    d = np.hstack(d)[keep] if inputs else np.zeros((int(keep.sum()), 0))
    names = [n for n, k in zip(out.names, keep) if k]
    states = [state_names[i] for i in order]
    return ct.ss(a, b, c[keep], d, inputs=inputs, outputs=names, states=states, name=name)


def physical_initial_state(system, form, x0, v0, road0, *, interleave):
    """State vector for physical initial displacement, velocity and road position."""
    n = system.n_dof

    def vec(value, label, names, kind):
        if value is None:
            return np.zeros(len(names))
        arr = real_array(value, label)
        if arr.ndim == 0 and len(names) == 1:
            arr = arr.reshape(1)
        if arr.shape != (len(names),):
            raise InvalidParameterError(
                f"{label} has shape {arr.shape}: expected {len(names)} values, one per {kind} {list(names)}"
            )
        return arr

    x = vec(x0, "x0", system.dof_names, "degree of freedom")
    v = vec(v0, "v0", system.dof_names, "degree of freedom")
    y = vec(road0, "road0", system.road_names, "road input")
    state = form.state_from_physical(x, v, y, system.mass)
    if interleave:
        state = np.ravel(np.column_stack([state[:n], state[n:]]))
    return state
