"""Issue 11, defect classes 1, 2 and 6: rigid-body modes, ill-conditioned masses, the time-step rule.

Each case failed before the fix (a frequency set to 0, a positive mass refused,
an aliased road answered with a warning only) and checks a value against a
closed form built in the test.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, TimeStepWarning
from suspension_ss.solvers.simulate import foh_input_error
from suspension_ss.sweeps.metrics import STANDARD_GRAVITY, _gravity_static

EPS = np.finfo(float).eps


def rotation(n, seed=0):
    return np.linalg.qr(np.random.default_rng(seed).normal(size=(n, n)))[0]


# ------------------------------------------------------------ 1. rigid-body modes
def test_soft_mounted_mass_keeps_its_frequency():
    """0.0316 rad/s next to 1000 rad/s (eigenvalue ratio 1e-9.5) is a real mode, not a rigid one."""
    k = np.diag([1e-3, 1e6])
    model = ss.MechanicalSystem(np.eye(2), k).modal()
    assert model.natural_frequencies == pytest.approx([np.sqrt(1e-3), 1e3], rel=1e-14)
    assert model.n_rigid_body_modes == 0


def test_grounded_soft_system_deflects_statically():
    """A grounded system's static gain is K^-1 (it drifted as a free mode before)."""
    k = np.array([[1e6 + 1e-4, -1e6], [-1e6, 1e6]])  # a stiff link on a very soft mount
    sysm = ss.MechanicalSystem(np.diag([1.0, 2.0]), k, force_inputs={"f": [0.0, 1.0]})
    h = ss.frequency_response(sysm.modal(0.05), [0.0]).complex
    static = np.linalg.solve(k, [0.0, 1.0])  # 1e4 m per N on the soft mount
    rows = [sysm.output_names.index(d) for d in sysm.dof_names]
    np.testing.assert_allclose(np.asarray(h)[rows, 0, 0].real, static, rtol=1e-6)


def test_free_free_system_has_one_rigid_mode_and_refuses_a_static_gain():
    k = 4e4 * np.array([[1.0, -1.0], [-1.0, 1.0]])
    sysm = ss.MechanicalSystem(np.diag([1.0, 3.0]), k, force_inputs={"f": [1.0, 0.0]})
    model = sysm.modal(0.1)
    assert model.n_rigid_body_modes == 1
    assert model.natural_frequencies[1] == pytest.approx(np.sqrt(4e4 * (1 + 1 / 3)), rel=1e-14)
    with pytest.raises(InvalidParameterError, match="omega=0 rad/s .* rigid-body mode"):
        ss.frequency_response(model, [0.0])


# -------------------------------------------------------- 2. ill-conditioned mass
def test_diagonal_masses_spanning_1e16_are_accepted_and_exact():
    m = [1.0, 1e16]
    model = ss.MechanicalSystem(np.diag(m), np.diag([4.0, 9e16])).modal()
    assert model.natural_frequencies == pytest.approx([2.0, 3.0], rel=1e-15)


@pytest.mark.parametrize("spread", [1e4, 1e8, 1e12])
def test_full_mass_matrix_frequencies_within_the_cond_bound(spread):
    """M = Q diag(m) Q^T, K = Q diag(k) Q^T share eigenvectors: w_i = sqrt(k_i / m_i) exactly."""
    q = rotation(3, seed=2)
    m = np.array([1.0, np.sqrt(spread), spread])
    k = np.array([3.0, 5.0 * np.sqrt(spread), 7.0 * spread]) * 1e3
    sysm = ss.MechanicalSystem((q * m) @ q.T, (q * k) @ q.T)
    exact = np.sort(k / m)
    lam = sysm.modal().eigenvalues
    # the sygv bound: |lambda - lambda_exact| <= c N eps ||K|| ||M^-1|| (c = 100 covers the assembly)
    bound = 100 * 3 * EPS * k.max() / m.min()
    assert np.max(np.abs(lam - exact)) <= bound
    assert bound / exact.max() <= 100 * 3 * EPS * spread  # the stated cond(M) eps accuracy


def test_full_mass_matrix_singular_to_working_precision_is_refused_as_such():
    q = rotation(2, seed=3)
    with pytest.raises(InvalidParameterError, match="mass is singular to working precision.*condition number"):
        ss.MechanicalSystem((q * [1.0, 1e17]) @ q.T, np.eye(2))


def test_negative_mass_is_refused_as_not_positive():
    with pytest.raises(InvalidParameterError, match="mass is not positive definite.*every mass"):
        ss.MechanicalSystem(np.diag([1.0, -1.0]), np.eye(2))


def test_proportional_damping_detected_with_a_full_mass_matrix():
    q = rotation(3, seed=4)
    m = (q * [1.0, 1e3, 1e6]) @ q.T
    k = (q * [1e3, 1e5, 1e9]) @ q.T
    assert ss.MechanicalSystem(m, k, damping=0.2 * m + 1e-3 * k).is_proportionally_damped
    c = np.diag([10.0, 0.0, 0.0])
    assert not ss.MechanicalSystem(m, k, damping=c).is_proportionally_damped


# ------------------------------------------------------------------ 6. the dt rule
def test_foh_input_error_is_one_minus_sinc_squared():
    # sinc(0.1) = sin(0.1 pi) / (0.1 pi)
    assert foh_input_error(0.1) == pytest.approx(1 - (np.sin(0.1 * np.pi) / (0.1 * np.pi)) ** 2, rel=1e-14)
    assert foh_input_error(0.5) == pytest.approx(1 - 4 / np.pi**2, rel=1e-14)


def test_profile_past_nyquist_of_the_wheel_hop_is_refused():
    """dt = 50 ms against the paper car's 11.93 Hz wheel hop: 1.68 steps per period."""
    model = ss.QuarterCar.mini_baja().modal()
    t = np.arange(41) * 0.05
    with pytest.raises(InvalidParameterError, match=r"dt=0.05 s is too coarse: 1.68 steps per period.*"
                                                    r"11.93 Hz.*Nyquist.*dt <= 0.008379 s"):
        ss.simulate(model, ss.paper_road(), speed="10 mph", t=t)


def test_force_function_past_nyquist_is_refused_but_its_samples_only_warn():
    sysm = ss.MechanicalSystem([[1.0]], [[(2 * np.pi * 10) ** 2]], force_inputs={"f": [1.0]})
    model = sysm.modal(0.05)
    t = np.arange(20) * 0.08  # 10 Hz mode, 1.25 steps per period
    with pytest.raises(InvalidParameterError, match="too coarse"):
        ss.simulate(model, t=t, forces={"f": np.sin})
    # the samples are the input (FOH exact at any step): the response is still the exact one
    with pytest.warns(TimeStepWarning, match="cannot show that mode's motion"):
        resp = ss.simulate(model, t=t, forces={"f": np.ones_like(t)}, outputs=["x1"])
    # a unit step force on m x'' + c x' + k x: x = (1 - e^{-zeta w t}(cos wd t + zeta w / wd sin wd t)) / k
    w, zeta = 2 * np.pi * 10, 0.05
    wd = w * np.sqrt(1 - zeta**2)
    exact = (1 - np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta * w / wd * np.sin(wd * t))) / w**2
    np.testing.assert_allclose(resp.output("x1"), exact, rtol=0, atol=1e-12 / w**2)


def test_between_rule_and_nyquist_a_profile_warns_with_its_error():
    model = ss.QuarterCar.mini_baja().modal()
    t = np.arange(201) * 0.02  # f dt = 0.2386 (11.93 Hz): 1 - sinc^2 = 17 %
    with pytest.warns(TimeStepWarning, match=r"is 17 % off at that mode"):
        ss.simulate(model, ss.paper_road(), speed="10 mph", t=t)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        ss.simulate(model, ss.paper_road(), speed="10 mph", t=np.arange(201) * 0.008)


def test_gravity_static_load_of_a_free_system_is_none_not_garbage():
    """A free-free pair has no static equilibrium; a grounded one hangs by m1 g / k_link."""
    link = 1e5 * np.array([[1.0, -1.0], [-1.0, 1.0]])
    gap = {"gap": ss.Output(displacement={"x1": 1.0, "x2": -1.0})}
    assert _gravity_static(ss.MechanicalSystem(np.diag([1.0, 2.0]), link, outputs=gap), "gap") is None
    grounded = ss.MechanicalSystem(np.diag([1.0, 2.0]), link + np.diag([0.0, 1e4]), outputs=gap)
    assert _gravity_static(grounded, "gap") == pytest.approx(-STANDARD_GRAVITY * 1.0 / 1e5, rel=1e-12)


# ------------------------------------------------- the road's own scale, and simulate's arguments
def test_bump_shorter_than_two_samples_is_refused_not_skipped():
    """0.1 m bump at 30 m/s and 5 ms: 0.15 m per step; the old answer was exactly zero."""
    model = ss.QuarterCar.mini_baja().modal()
    bump = ss.roads.HalfSineBump(0.05, 0.1, 0.91)
    assert bump.shortest_wavelength == 0.2  # the half sine's wavelength, 2 x 0.1 m
    with pytest.raises(InvalidParameterError, match=r"moves the tire 0.15 m per step.*\(0.2 m\).*dt <= 0.0006667 s"):
        ss.simulate(model, bump, speed=30.0, t=np.arange(0, 0.4, 0.005))
    with pytest.raises(InvalidParameterError, match="moves the tire"):
        ss.simulate(model, ss.paper_road().shifted(2.0) + bump, speed=30.0, t=np.arange(0, 0.4, 0.005))
    # within a tenth of the wavelength: no warning, and the response is not zero
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        warnings.simplefilter("ignore", ss.LinearityWarning)
        resp = ss.simulate(model, bump, speed=30.0, t=np.arange(0, 0.4, 0.0005))
        fine = ss.simulate(model, bump, speed=30.0, t=np.arange(0, 0.4, 0.000125))
    peak = np.max(np.abs(resp.output("body")))
    assert peak > 1e-4  # the body feels the bump (it read exactly 0 before)
    # and the allowed step is converged: the road error is O(ds^2), 1 - sinc^2(0.015/0.2) = 1.8 % at most
    assert np.max(np.abs(fine.output("body")[::4] - resp.output("body"))) <= 0.02 * peak


def test_road_scales_of_the_profiles():
    assert ss.roads.CosineBump(0.1, 0.5).shortest_wavelength == 0.5
    assert ss.roads.SineWave(0.01, 3.0).shortest_wavelength == 3.0
    assert ss.ISO8608Road("C", length=100.0).shortest_wavelength == pytest.approx(1 / 2.83, rel=1e-2)
    assert ss.roads.Step(0.05, 1.0).shortest_wavelength is None
    assert (2 * ss.roads.Log(0.2, 1.0)).shortest_wavelength == 0.2


def test_duplicated_outputs_are_refused():
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(InvalidParameterError, match="outputs names 'body' twice"):
        ss.simulate(model, t=np.linspace(0, 1, 11), outputs=["body", "body"])


@pytest.mark.parametrize("speed", [-5.0, 0.0, float("nan"), "fast"])
def test_a_bad_speed_is_refused_even_where_unused(speed):
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(ss.errors.SuspensionError, match="speed"):
        ss.simulate(model, np.zeros(11), speed=speed, t=np.linspace(0, 1, 11))
    with pytest.raises(ss.errors.SuspensionError, match="speed"):
        ss.transmissibility(model, [1.0], speed=speed)


def test_return_states_must_be_a_bool():
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(ss.errors.ParameterTypeError, match="return_states='no': expected True or False"):
        ss.simulate(model, t=np.linspace(0, 1, 11), return_states="no")


def test_samples_beyond_the_physical_range_are_refused():
    model = ss.QuarterCar.mini_baja().modal()
    with pytest.raises(InvalidParameterError, match=r"road\[3\]=1e\+300 m: samples must be at most 1e\+30"):
        ss.simulate(model, np.r_[np.zeros(3), 1e300, np.zeros(7)], t=np.linspace(0, 1, 11))


@pytest.mark.parametrize("where", ["road", "speed", "force"])
def test_an_error_inside_a_user_callable_is_one_typed_error(where):
    def broken(x):
        return 1 / 0

    model = ss.QuarterCar.mini_baja().modal()
    sysm = ss.MechanicalSystem([[1.0]], [[100.0]], force_inputs={"f": [1.0]})
    t = np.linspace(0, 1, 101)
    call = {"road": lambda: ss.simulate(model, broken, speed=5.0, t=t),
            "speed": lambda: ss.simulate(model, ss.paper_road(), speed=broken, t=t),
            "force": lambda: ss.simulate(sysm.modal(0.1), t=t, forces={"f": broken})}[where]
    with pytest.raises(InvalidParameterError, match="raised ZeroDivisionError: division by zero") as info:
        call()
    assert isinstance(info.value.__cause__, ZeroDivisionError)
