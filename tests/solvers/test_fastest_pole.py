"""The fastest pole and the step check built on it.

Moved verbatim from tests/solvers/test_mutation_gaps.py (issue 16: tests laid out like the package)."""

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import InvalidParameterError, MechanicalSystem, RoadInput, TimeStepWarning
from suspension_ss.solvers.simulate import fastest_pole_hz

pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


METHODS = ("recursive", "lsim", "convolution")


M, K, C = 2.0, 800.0, 16.0  # 1-DOF: f_n = sqrt(400)/(2 pi) = 3.18 Hz, zeta = 0.2


# ----------------------------------------------------------------- helpers
def rel(a, ref):
    """``max |a - ref| / max |ref|`` (error relative to the truth's peak)."""
    a, ref = np.asarray(a, float), np.asarray(ref, float)
    assert a.shape == ref.shape, (a.shape, ref.shape)
    scale = np.max(np.abs(ref))
    return float(np.max(np.abs(a - ref)) / (scale if scale > 0 else 1.0))


def sdof(m=M, k=K, c=C, *, road_damping=0.0, force=False, road=False):
    """``m x'' + c x' + k x = k y + c_r y' + F``: spring k to the road (if *road*), c_r part of c."""
    return MechanicalSystem(
        [[m]], [[k]], None if c == 0 else [[c]], dof_names=["x"],
        road_inputs={"road": RoadInput({"x": k}, {"x": road_damping} if road_damping else None)} if road else None,
        force_inputs={"F": "x"} if force else None,
    )


# ------------------------------------------------------ 5. the time-step check
@pytest.mark.parametrize("zeta", [0.0, 0.2])
def test_fastest_pole_of_one_dof(zeta):
    # |lambda| of s^2 + 2 zeta w s + w^2 is w for zeta < 1: f_max = sqrt(k/m) / (2 pi)
    c = 2 * zeta * np.sqrt(K * M)
    system = sdof(c=c)
    expect = np.sqrt(K / M) / (2 * np.pi)
    assert fastest_pole_hz(system.form) == pytest.approx(expect, rel=1e-12)
    assert fastest_pole_hz(system.modal().form) == pytest.approx(expect, rel=1e-12)


def test_fastest_pole_of_an_empty_form():
    # a form of no degrees of freedom has an empty (0x0) state matrix: no poles, 0 Hz
    from suspension_ss.core.form import SecondOrderForm

    z = np.zeros((1, 0, 0))
    form = SecondOrderForm(z, z, z, np.zeros((1, 0, 1)), np.zeros((1, 0, 1)), np.zeros((1, 0, 0)), modal=True)
    assert form.size == 0
    assert fastest_pole_hz(form) == 0.0


@pytest.mark.parametrize("method", METHODS)
def test_free_mass_has_no_step_limit(method):
    # k = 0: both poles at 0, no step rule.  A constant force on a free mass,
    # x = f0 t^2 / (2 m), exact at any step (dt = 1 s here)
    f0 = 3.0
    system = MechanicalSystem([[M]], [[0.0]], None, dof_names=["x"], force_inputs={"F": "x"})
    assert fastest_pole_hz(system.form) == 0.0
    t = np.arange(11) * 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        resp = ss.simulate(system, None, t=t, forces={"F": np.full(t.shape, f0)}, method=method)
    assert rel(resp.output("x"), f0 * t**2 / (2 * M)) <= 1e-12
    assert rel(resp.output("x_vel"), f0 * t / M) <= 1e-12


def test_step_check_on_a_system_slower_than_1_hz():
    # m = 1, k = pi^2: f_n = 0.5 Hz, undamped; the rule is dt <= 1/(10 * 0.5) = 0.2 s
    k = np.pi**2
    system = sdof(m=1.0, k=k, c=0.0, force=True)
    assert fastest_pole_hz(system.form) == pytest.approx(0.5, rel=1e-12)
    f0 = 1.0
    for dt, warns in ((0.19, False), (0.25, True)):
        t = np.arange(81) * dt
        with warnings.catch_warnings(record=True) as rec:
            warnings.simplefilter("always")
            resp = ss.simulate(system, None, t=t, forces={"F": np.full(t.shape, f0)})
        assert any(issubclass(w.category, TimeStepWarning) for w in rec) == warns, dt
        # samples are the input: exact at any step, x = (f0/k) (1 - cos(w t))
        assert rel(resp.output("x"), f0 / k * (1 - np.cos(np.pi * t))) <= 1e-12, dt
    # a force function at f_n dt >= 1/2 is aliased at the mode: refused
    with pytest.raises(InvalidParameterError, match="too coarse"):
        ss.simulate(system, None, t=np.arange(11) * 1.0, forces={"F": lambda tt: np.full_like(tt, f0)})
