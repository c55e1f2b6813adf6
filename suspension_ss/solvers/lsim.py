"""The reference solver: :func:`control.forced_response` on each model's named state space.

python-control holds the inputs linear between samples (first-order hold) and
steps the state with one matrix exponential of the whole realisation; it is the
slow, trusted path that the recursive solver is checked against.  A stack is
run one design at a time.
"""

from __future__ import annotations

import control as ct
import numpy as np

__all__ = ["run"]


def run(batch, t: np.ndarray, signals, state0: np.ndarray, rows, *, return_states: bool = False):
    """Outputs *rows* of each design by :func:`control.forced_response` (the solver contract of
    :func:`suspension_ss.solvers.recursive.run`).

    Parameters
    ----------
    batch : DesignBatch
        The designs (``model.batch``), all fed the same *signals*.
    t : numpy.ndarray
        Uniform time grid (s).
    signals : InputSignals
        Roads, road rates and forces on *t*.
    state0 : numpy.ndarray, shape (D, n_states)
        Initial states in each model's state order.
    rows : sequence of int
        Indices of the outputs wanted (in the system's output order).
    return_states : bool
        Also return the states.

    Returns
    -------
    outputs, states, final_state : numpy.ndarray
        Shapes (D, O, T), (D, n_states, T) or None, (D, n_states).
    """
    has_roads = signals.road.shape[0] > 0
    u = np.vstack([signals.road, signals.road_rate, signals.force]) if has_roads else signals.force
    outs, states = [], []
    for model, x0 in zip(batch.designs, state0):
        sys = model.state_space(road_rate_inputs=has_roads)
        uu = u if u.shape[0] else np.zeros((sys.ninputs, t.size))
        res = ct.forced_response(sys, t, uu, x0, return_states=True, squeeze=False)
        names = list(sys.output_labels)
        y = np.asarray(res.outputs)
        full = [model.system.output_names[i] for i in rows]
        outs.append(y[[names.index(n) for n in full]])
        states.append(np.asarray(res.states))
    states = np.stack(states)
    return np.stack(outs), (states if return_states else None), states[..., -1]
