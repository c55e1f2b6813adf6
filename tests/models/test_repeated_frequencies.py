"""Repeated and clustered natural frequencies (issue 17, class 2).

Where eigenvalues of ``Y = M^-1/2 K M^-1/2`` repeat, ``eigh`` returns an arbitrary
basis of the eigenspace, which need not diagonalise the mass-normalised damping
``C~`` even when ``C`` commutes with ``K``.  The modal analysis now rotates the
basis within each repeated or numerically clustered eigenspace (gaps up to
``CLUSTER_RTOL ||Y||``) to diagonalise ``P_c^T C~ P_c``; where that cannot be done
(``C`` does not commute), ``is_proportionally_damped`` is False, the convolution
solver refuses, and a cluster that cannot be decoupled warns.

Independent references: the steady-state harmonic response
``(K - W^2 M + i W C)^-1 F`` (a direct complex solve, no modes), and the full-state
model (``MechanicalSystem`` simulated on its ``[x, w]`` states, no modes).

Tolerances.  Time domain: ``SOLVER_AGREEMENT`` (1e-9 of each output's peak, its budget in
tests/tolerances.py: round-off of the FOH solvers over a few thousand steps ~1e-11, and
python-control's ``expm`` error), plus the dropped coupling of a decoupled modal model, at
most ``PROPORTIONAL_RTOL`` = 1e-9 to first order and in these cases at the round-off floor
(asserted below 1e-10 separately).  Frequency domain: ``CLOSED_FORM`` (1e-11) times the
condition number of the dynamic stiffness, as in tests/properties/test_modal_properties.py.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import scipy.linalg
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import suspension_ss as ss
from suspension_ss.errors import CouplingWarning, InvalidParameterError, TimeStepWarning
from suspension_ss.models.modal import CLUSTER_RTOL, PROPORTIONAL_RTOL
from tests.tolerances import CLOSED_FORM, EPS, SOLVER_AGREEMENT

SETTINGS = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
METHODS = ("recursive", "lsim", "convolution")


def _responses(system, t, forces, x0=None):
    """Displacements of every dof by the three solvers on *system* and by its modal model (recursive)."""
    outs = list(system.dof_names)
    got = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", TimeStepWarning)
        for method in METHODS:
            got[method] = np.asarray(ss.simulate(system, t=t, forces=forces, x0=x0, outputs=outs, method=method,
                                                 return_states=False).outputs).reshape(len(outs), -1)
        got["modal"] = np.asarray(ss.simulate(system.modal(), t=t, forces=forces, x0=x0, outputs=outs,
                                              return_states=False).outputs).reshape(len(outs), -1)
    return got


def _harmonic(system, omega, force):
    """Steady-state complex amplitude ``(K - W^2 M + i W C)^-1 F`` (no modes)."""
    dyn = system.stiffness - omega**2 * system.mass + 1j * omega * system.damping
    return np.linalg.solve(dyn, force), np.linalg.cond(dyn)


# ------------------------------------------------------------------ the quoted failures
def test_equal_uncoupled_oscillators_with_a_coupling_damper():
    """The issue's case: two equal masses on equal springs, a damper between them.

    ``Y = (k/m) I`` is one repeated eigenvalue, so every symmetric ``C`` commutes with ``K``
    and the system is proportionally damped; ``eigh`` returns the identity basis, in which
    ``C`` is not diagonal.  Before the fix the convolution solver and the modal model gave
    exactly 0 for the second mass, which the force does not reach except through the damper
    (true peak 5.6e-2 m here), and the flag was True regardless.  The modes that decouple
    ``C`` are ``(1, 1)`` and ``(1, -1)``: damping ``c1 + c12`` and ``c1 - c12`` over ``m``.
    """
    m, k, c1, c12 = 10.0, 4000.0, 30.0, 10.0
    system = ss.MechanicalSystem(m * np.eye(2), k * np.eye(2), [[c1, c12], [c12, c1]], force_inputs={"f": [1.0, 0.0]})
    assert system.is_proportionally_damped
    model = system.modal()
    assert model.coupling_ratio <= 1e-10
    np.testing.assert_allclose(np.sort(model.modal_damping), [(c1 - c12) / m, (c1 + c12) / m], rtol=1e-13)
    t = np.linspace(0.0, 3.0, 3001)
    got = _responses(system, t, {"f": lambda s: 100 * np.sin(20 * s)})
    ref = got["recursive"]
    assert np.max(np.abs(ref[1])) > 0.05  # the second mass moves
    for name in ("lsim", "convolution", "modal"):
        assert np.max(np.abs(got[name] - ref)) <= SOLVER_AGREEMENT * np.max(np.abs(ref)), name


def test_modal_frequency_response_of_a_repeated_pair_equals_a_direct_solve():
    """The 25 % error of modal(): the modal FRF against ``(K - W^2 M + i W C)^-1 F`` at resonance."""
    m, k = 2.0, 800.0
    c = np.array([[6.0, -2.5], [-2.5, 3.0]])
    system = ss.MechanicalSystem(m * np.eye(2), k * np.eye(2), c, force_inputs={"f": [1.0, 0.0]})
    w = np.sqrt(k / m) * np.array([0.9, 1.0, 1.05])
    h = ss.frequency_response(system.modal(), w)
    for j, name in enumerate(system.dof_names):
        got = h.complex[system.modal().output_names.index(name), 0]
        for i, wi in enumerate(w):
            ref, cond = _harmonic(system, wi, np.array([1.0, 0.0]))
            assert abs(got[i] - ref[j]) <= CLOSED_FORM * cond * np.max(np.abs(ref)), (name, wi)


# --------------------------------------------------------------- cases of our own
def _pair_of_quarter_cars(full_mass: bool):
    """Two identical quarter cars (a symmetric structure) with a commuting coupling damper.

    ``M = I (x) M1``, ``K = I (x) K1``: every frequency of the quarter car is doubled.
    ``C = A (x) (beta K1) + alpha M`` with a symmetric ``A`` coupling the two cars commutes with
    ``M^-1 K`` (``(A (x) K1)(I (x) M1^-1 K1) = A (x) K1 M1^-1 K1``, symmetric), but is diagonal
    in no basis ``eigh`` is obliged to return.
    """
    m1 = np.array([[250.0, 8.0], [8.0, 35.0]]) if full_mass else np.diag([250.0, 35.0])
    k1 = np.array([[16000.0, -16000.0], [-16000.0, 176000.0]])
    a = np.array([[1.0, 0.35], [0.35, 0.8]])
    mass, stiffness = np.kron(np.eye(2), m1), np.kron(np.eye(2), k1)
    damping = np.kron(a, 0.004 * k1) + 0.3 * mass
    return ss.MechanicalSystem(mass, stiffness, damping, force_inputs={"f": [1.0, 0.0, 0.0, 0.0]})


@pytest.mark.parametrize("full_mass", [False, True])
def test_two_identical_quarter_cars(full_mass):
    """Exactly doubled frequencies, commuting C: proportional, all solvers and modal() agree."""
    system = _pair_of_quarter_cars(full_mass)
    lam = scipy.linalg.eigh(system.stiffness, system.mass, eigvals_only=True)
    assert lam[1] - lam[0] <= 1e-12 * lam[-1] and lam[3] - lam[2] <= 1e-12 * lam[-1]  # pairs repeat
    assert system.is_proportionally_damped
    model = system.modal()
    assert model.coupling_ratio <= 1e-10
    # S^T C S is diagonal, and S^T M S = I, S^T K S = diag(lambda), on the rotated shapes
    s = model.mode_shapes
    proj = s.T @ system.damping @ s
    assert np.max(np.abs(proj - np.diag(np.diag(proj)))) <= 1e3 * EPS * np.linalg.norm(proj, 2)
    np.testing.assert_allclose(s.T @ system.mass @ s, np.eye(4), atol=1e3 * EPS)
    kmod = s.T @ system.stiffness @ s
    assert np.max(np.abs(kmod - np.diag(model.eigenvalues))) <= 1e3 * EPS * lam[-1]
    t = np.arange(1500) * 2e-3
    got = _responses(system, t, {"f": lambda s: 500 * np.sin(9 * s)}, x0=[0.01, 0.0, 0.0, -0.005])
    ref = got["recursive"]
    assert np.max(np.abs(ref[2])) > 1e-4  # the second car moves, through the coupling damper only
    for name in ("lsim", "convolution", "modal"):
        assert np.max(np.abs(got[name] - ref)) <= SOLVER_AGREEMENT * np.max(np.abs(ref)), name


def test_damped_rigid_body_pair():
    """Two free masses (K = 0, a double rigid-body eigenvalue) joined by dampers.

    ``C = [[2, -1], [-1, 2]]`` commutes with ``K = 0``; its modes ``(1, 1)`` and ``(1, -1)`` have
    ``2 zeta w`` = 1 and 3 (over m = 1).  Independent value: the velocity of mass 1 after an impulse
    ``v0 = (1, 0)`` is ``(e^-t + e^-3t) / 2`` (``v = exp(-C t) v0``).
    """
    system = ss.MechanicalSystem(np.eye(2), np.zeros((2, 2)), [[2.0, -1.0], [-1.0, 2.0]])
    assert system.is_proportionally_damped
    model = system.modal()
    np.testing.assert_allclose(model.modal_damping, [1.0, 3.0], rtol=1e-13)
    t = np.linspace(0.0, 4.0, 401)
    for target in (system, model):
        resp = ss.simulate(target, t=t, v0=[1.0, 0.0], method="convolution")
        v1 = resp.output(system.dof_names[0] + "_vel")
        # closed form against an exact solver: a few dozen roundings per step over 400 steps
        np.testing.assert_allclose(v1, 0.5 * (np.exp(-t) + np.exp(-3 * t)), atol=1e-12)


def test_coupling_out_of_a_repeated_pair_is_not_proportional():
    """A repeated pair decouples within itself, but a damper to a third, distinct mode does not.

    ``K = diag(k, k, 4k)`` (M = I): the pair can always be rotated, the coupling to mode 3
    cannot; the flag is False, the convolution solver refuses (typed), and modal() warns of
    nothing (no cluster is left coupled: the projection across distinct modes is the documented
    approximation, measured by ``coupling_ratio``).
    """
    c = np.array([[3.0, 1.0, 0.5], [1.0, 2.0, 0.0], [0.5, 0.0, 4.0]])
    system = ss.MechanicalSystem(np.eye(3), np.diag([100.0, 100.0, 400.0]), c, force_inputs={"f": [1.0, 0, 0]})
    assert not system.is_proportionally_damped
    with warnings.catch_warnings():
        warnings.simplefilter("error", CouplingWarning)
        model = system.modal()
    # inside the pair the projected damping is diagonal
    assert abs(model.damping_coupling[0, 1]) <= 1e3 * EPS * np.linalg.norm(c, 2)
    assert model.coupling_ratio > 0.01
    t = np.linspace(0.0, 1.0, 101)
    with pytest.raises(InvalidParameterError, match="convolution"):
        ss.simulate(system, t=t, forces={"f": np.ones(t.size)}, method="convolution")


def test_clustered_frequencies_with_non_commuting_damping_warn():
    """``w^2`` = 100 and 100 (1 + 1e-6), inside one cluster: an arbitrary ``C`` does not commute.

    The rotation that diagonalises ``C`` leaves a stiffness coupling of half the spread (5e-5
    rad^2/s^2, a coupling ratio ~1e-6 against ``c w`` ~ 20): the modal model drops it, so it is
    flagged, warned (CouplingWarning) and refused by the convolution solver.
    """
    k = np.diag([100.0, 100.0 * (1 + 1e-6)])
    c = np.array([[2.0, 0.8], [0.8, 1.5]])
    system = ss.MechanicalSystem(np.eye(2), k, c)
    assert 1e-6 < CLUSTER_RTOL
    assert not system.is_proportionally_damped
    with pytest.warns(CouplingWarning, match="does not commute"):
        model = system.modal()
    assert PROPORTIONAL_RTOL < model.coupling_ratio < 1e-4
    with pytest.raises(InvalidParameterError, match="not proportionally"):
        ss.simulate(system, t=np.linspace(0, 1, 101), x0=[1.0, 0.0], method="convolution")


def test_numerically_repeated_frequencies_decouple():
    """``w^2`` = 100 and 100 (1 + 1e-13): distinct in the data, but eigh cannot resolve their shapes.

    An arbitrary ``C`` then commutes with ``K`` to within ``1e-13 * 100 * |c12|``; the rotated
    modal model drops a stiffness coupling ~5e-12 over ``c w`` ~ 20: decoupled, no warning, and the
    modal model agrees with the full-state model.
    """
    k = np.diag([100.0, 100.0 * (1 + 1e-13)])
    c = np.array([[2.0, 0.8], [0.8, 1.5]])
    system = ss.MechanicalSystem(np.eye(2), k, c, force_inputs={"f": [1.0, 0.0]})
    assert system.is_proportionally_damped
    with warnings.catch_warnings():
        warnings.simplefilter("error", CouplingWarning)
        model = system.modal()
    assert model.coupling_ratio <= 1e-10
    t = np.arange(2000) * 5e-3
    got = _responses(system, t, {"f": lambda s: np.sin(10 * s)})
    ref = got["recursive"]
    for name in ("lsim", "convolution", "modal"):
        assert np.max(np.abs(got[name] - ref)) <= SOLVER_AGREEMENT * np.max(np.abs(ref)), name


def test_well_separated_modes_are_unchanged():
    """No cluster: the shapes are eigh's (the Mini-Baja's projected coupling 0.4089 as before)."""
    car = ss.QuarterCar.mini_baja()
    system = car.system()
    lam, phi = scipy.linalg.eigh(system.stiffness, system.mass)
    model = system.modal()
    np.testing.assert_allclose(model.eigenvalues, lam, rtol=1e-12)
    proj = phi.T @ system.damping @ phi
    assert model.coupling_ratio == pytest.approx(abs(proj[0, 1]) / np.sqrt(proj[0, 0] * proj[1, 1]), rel=1e-10)
    assert not np.any(model.stiffness_coupling)


# ------------------------------------------------------------------ property test
class Case:
    """A random system with exactly repeated or clustered eigenvalues and a commuting damping.

    ``K = M S diag(lambda) S^T M`` and ``C = M S diag(c) S^T M`` with one M-orthonormal ``S``
    (``S^T M S = I``): ``C`` commutes with ``M^-1 K`` by construction, with per-mode damping
    ``c`` that differs inside a repeated group (a matrix commuting within the eigenspace, not a
    polynomial in K), plus a Rayleigh part ``alpha M + beta K``.
    """

    def __init__(self, n, seed, diagonal, group, gap, rayleigh):
        rng = np.random.default_rng(seed)
        masses = 10.0 ** rng.uniform(0.0, 1.5, n)
        if diagonal:
            m = np.diag(masses)
        else:
            q = np.linalg.qr(rng.normal(size=(n, n)))[0]
            m = 0.5 * ((q * masses) @ q.T + ((q * masses) @ q.T).T)
        w = np.sort(10.0 ** rng.uniform(0.5, 1.5, n))  # 3 to 30 rad/s
        start = int(rng.integers(0, n - group + 1))
        w[start:start + group] = w[start] * (1.0 + gap * np.arange(group))
        lam = np.sort(w**2)
        zeta = rng.uniform(0.02, 0.4, n)
        c_modal = 2 * zeta * np.sqrt(lam)
        if rayleigh:
            c_modal = c_modal + 0.2 + 0.002 * lam
        chol = np.linalg.cholesky(m)
        s = scipy.linalg.solve_triangular(chol.T, np.linalg.qr(rng.normal(size=(n, n)))[0], lower=False)
        ms = m @ s
        k, c = (ms * lam) @ ms.T, (ms * c_modal) @ ms.T
        self.m, self.k, self.c = m, 0.5 * (k + k.T), 0.5 * (c + c.T)
        self.lam, self.n, self.gap, self.group = lam, n, gap, group
        self.force = rng.normal(size=n)
        self.x0 = 0.01 * rng.normal(size=n)

    def system(self):
        return ss.MechanicalSystem(self.m, self.k, self.c, force_inputs={"f": self.force})

    def __repr__(self):
        return f"Case(n={self.n}, group={self.group}, gap={self.gap:g})"


@st.composite
def cases(draw):
    n = draw(st.integers(2, 5))
    return Case(n=n, seed=draw(st.integers(0, 2**32 - 1)), diagonal=draw(st.booleans()),
                group=draw(st.integers(2, n)), gap=draw(st.sampled_from([0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3])),
                rayleigh=draw(st.booleans()))


@settings(max_examples=40, **SETTINGS)
@given(cases())
def test_repeated_and_clustered_frequencies_with_commuting_damping(case):
    """The three solvers and modal() agree with the full-state model to 1e-9, or refuse typed.

    A gap of 0 is an exact repeat, 1e-15 .. 1e-9 a numerical cluster (shapes unresolved by eigh),
    1e-6 a cluster inside ``CLUSTER_RTOL`` with resolved shapes, 1e-3 no cluster.  The damping
    commutes by construction up to the rounding of ``K`` and ``C`` themselves, so every case
    decouples: a refusal would be a failure of the rotation (``is_proportionally_damped`` False),
    allowed only together with the typed refusal of the convolution solver.
    """
    system = case.system()
    w_max = float(np.sqrt(case.lam[-1]))
    dt = 2 * np.pi / w_max / 25
    t = np.arange(600) * dt
    forces = {"f": np.sin(0.8 * np.sqrt(case.lam[0]) * t)}
    if not system.is_proportionally_damped:
        with pytest.raises(InvalidParameterError, match="not proportionally"):
            ss.simulate(system, t=t, forces=forces, method="convolution")
        pytest.fail(f"{case}: a commuting damping was not decoupled")  # the typed refusal holds, but
    assert system.modal().coupling_ratio <= 1e-10
    got = _responses(system, t, forces, x0=case.x0)
    ref = got["recursive"]
    scale = np.max(np.abs(ref), axis=1, keepdims=True)
    for name in ("lsim", "convolution", "modal"):
        err = np.max(np.abs(got[name] - ref) / scale)
        assert err <= SOLVER_AGREEMENT, (name, err)
