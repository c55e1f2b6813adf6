"""The recursive solver's stepper.

Moved verbatim from tests/solvers/test_mutation_gaps.py (issue 16: tests laid out like the package)."""

import numpy as np
import pytest

from suspension_ss import MechanicalSystem, RoadInput
from suspension_ss.solvers.recursive import stepper
from suspension_ss.solvers.simulate import batched

pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


TOL = 1e-10


M, K, C = 2.0, 800.0, 16.0  # 1-DOF: f_n = sqrt(400)/(2 pi) = 3.18 Hz, zeta = 0.2


# ----------------------------------------------------------------- helpers
def rel(a, ref):
    """``max |a - ref| / max |ref|`` (error relative to the truth's peak)."""
    a, ref = np.asarray(a, float), np.asarray(ref, float)
    assert a.shape == ref.shape, (a.shape, ref.shape)
    scale = np.max(np.abs(ref))
    return float(np.max(np.abs(a - ref)) / (scale if scale > 0 else 1.0))


def free_response(m, k, c, x0, v0, t):
    """Closed-form free response ``x(t), x'(t)`` of ``m x'' + c x' + k x = 0`` (under-damped, Inman 1.3)."""
    w = np.sqrt(k / m)
    zeta = c / (2 * np.sqrt(k * m))
    assert zeta < 1
    s = zeta * w
    wd = w * np.sqrt(1 - zeta**2)
    a, b = x0, (v0 + s * x0) / wd
    e = np.exp(-s * t)
    x = e * (a * np.cos(wd * t) + b * np.sin(wd * t))
    v = e * ((b * wd - s * a) * np.cos(wd * t) - (a * wd + s * b) * np.sin(wd * t))
    return x, v


def sdof(m=M, k=K, c=C, *, road_damping=0.0, force=False, road=False):
    """``m x'' + c x' + k x = k y + c_r y' + F``: spring k to the road (if *road*), c_r part of c."""
    return MechanicalSystem(
        [[m]], [[k]], None if c == 0 else [[c]], dof_names=["x"],
        road_inputs={"road": RoadInput({"x": k}, {"x": road_damping} if road_damping else None)} if road else None,
        force_inputs={"F": "x"} if force else None,
    )


# ---------------------------------------------------- 6. the Stepper itself
@pytest.mark.parametrize("kind", ["system", "modal"])
def test_stepper_attributes(kind):
    two = MechanicalSystem([[2.0, 0.0], [0.0, 1.0]], [[900.0, -300.0], [-300.0, 700.0]], [[10.0, 0.0], [0.0, 2.0]],
                           dof_names=["a", "b"], force_inputs={"F": "a"})
    model = two if kind == "system" else two.modal()
    form, out, _ = batched(model)
    st = stepper(form, out, 0.01)
    assert st.dt == 0.01
    assert st.n_states == 4  # [x, w] of two degrees of freedom
    assert st.modal == (kind == "modal")


def test_dense_stepper_in_chunks_states():
    # The full-state (dense) recursion run in two chunks, the second with u_before:
    # the states of the second chunk are the closed-form step response [x, x'] there
    f0, dt = 2.0, 5e-4
    system = sdof(force=True)
    form, out, _ = batched(system)
    st = stepper(form, out, dt)
    assert not st.modal
    t = np.arange(4001) * dt
    u = np.full((1, t.size), f0)
    rr = np.zeros((0, t.size))
    n1 = 2000
    _, s1, fin1 = st.run(u[:, :n1], rr[:, :n1], np.zeros((1, 2)), return_states=True)
    y2, s2, fin2 = st.run(u[:, n1:], rr[:, n1:], fin1, return_states=True, u_before=u[:, n1 - 1])
    xh, vh = free_response(M, K, C, -f0 / K, 0.0, t)
    x, v = f0 / K + xh, vh
    assert s2 is not None and s2.shape == (1, 2, t.size - n1)
    assert rel(s1[0, 0], x[:n1]) <= TOL
    assert rel(s2[0, 0], x[n1:]) <= TOL
    assert rel(s2[0, 1], v[n1:]) <= TOL
    assert rel(fin2[0], np.array([x[-1], v[-1]])) <= TOL
    assert rel(y2[0, 0], x[n1:]) <= TOL  # output row 0 is x
