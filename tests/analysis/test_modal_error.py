"""The projected-damping modal model's error against the full-state model."""

import dataclasses
import pickle
import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis.modal_error import ModalError, modal_error
from suspension_ss.errors import InvalidParameterError, LinearityWarning, ParameterTypeError
from tests.references import INMAN_MASS, INMAN_STIFFNESS

MINI = ss.QuarterCar.mini_baja()


@pytest.fixture(scope="module")
def mini():
    return modal_error(MINI.system())


def _dynamic_stiffness_solve(sysm, omega):
    """Body response to the road by direct solution of (K - w^2 M + j w C) X = B_k + j w B_c."""
    out = []
    for w in omega:
        dyn = sysm.stiffness - w**2 * sysm.mass + 1j * w * sysm.damping
        out.append(np.linalg.solve(dyn, sysm.road_stiffness[:, 0] + 1j * w * sysm.road_damping[:, 0]))
    return np.array(out).T  # (n_dof, n_w)


def test_frequency_error_matches_a_direct_solution(mini):
    # second method: H_full by solving the physical dynamic stiffness; H_modal by solving the
    # full-state system with the modal model's equivalent damping (the same response exactly)
    sysm = MINI.system()
    equiv = sysm.modal().full_state_system()
    pick = np.arange(0, mini.f.size, 37)
    omega = 2 * np.pi * mini.f[pick]
    x_full, x_modal = _dynamic_stiffness_solve(sysm, omega), _dynamic_stiffness_solve(equiv, omega)
    for dof, name in enumerate(sysm.dof_names):
        i = mini.outputs.index(name)
        np.testing.assert_allclose(mini.frf_full[i, 0, pick], x_full[dof], rtol=1e-9)
        np.testing.assert_allclose(mini.frf_modal[i, 0, pick], x_modal[dof], rtol=1e-9)
        truth_db = 20 * np.log10(np.abs(x_modal[dof]) / np.abs(x_full[dof]))
        np.testing.assert_allclose(mini.frf_error_db[i, 0, pick], truth_db, atol=1e-8)
    # the per-output summaries are the max |dB| and the RMS dB of the array
    i = mini.outputs.index("body")
    e = mini.frf_error_db[i, 0]
    assert mini.frf_max_db["body"] == pytest.approx(np.max(np.abs(e)), rel=1e-14)
    assert mini.frf_rms_db["body"] == pytest.approx(np.sqrt(np.mean(e**2)), rel=1e-12)


def test_default_band_and_time_grid(mini):
    f = mini.f
    assert f.size == 400 and f[0] == pytest.approx(0.1, rel=1e-14) and f[-1] == pytest.approx(100.0, rel=1e-14)
    np.testing.assert_allclose(np.diff(np.log(f)), np.log(1000) / 399, rtol=1e-9)
    assert mini.time[0] == 0.0 and mini.time[-1] == pytest.approx(2.0) and mini.time.size == 2001
    assert mini.road == "the paper's road at 10 mph"


def test_time_errors_match_a_second_simulation(mini):
    # the full-state system with the equivalent damping matrix has exactly the modal model's response
    sysm = MINI.system()
    t = np.linspace(0, 2, 2001)
    full = ss.simulate(sysm, ss.paper_road(), speed="10 mph", t=t, method="lsim")
    equiv = ss.simulate(sysm.modal().full_state_system(), ss.paper_road(), speed="10 mph", t=t, method="lsim")
    for name in ("body", "body_accel", "stroke", "tire_force"):
        yf, ym = full.output(name), equiv.output(name)
        i = mini.outputs.index(name)
        np.testing.assert_allclose(mini.response_full[i], yf, atol=1e-9 * np.max(np.abs(yf)))
        np.testing.assert_allclose(mini.response_modal[i], ym, atol=1e-9 * np.max(np.abs(ym)))
        assert mini.peak_error[name] == pytest.approx(np.max(np.abs(ym)) / np.max(np.abs(yf)) - 1, abs=1e-8)
        rel_rms = np.sqrt(np.mean((ym - yf) ** 2)) / np.sqrt(np.mean(yf**2))
        assert mini.rms_difference[name] == pytest.approx(rel_rms, rel=1e-6)
        assert mini.peak_full[name] == pytest.approx(np.max(np.abs(yf)), rel=1e-9)


def test_non_proportionality_measures_by_hand(mini):
    sysm = MINI.system()
    s = sysm.modal().mode_shapes
    proj = s.T @ sysm.damping @ s
    assert mini.coupling_ratio == pytest.approx(abs(proj[0, 1]) / np.sqrt(proj[0, 0] * proj[1, 1]), rel=1e-12)
    ms = sysm.mass @ s
    c_equiv = ms @ np.diag(np.diag(proj)) @ ms.T
    truth = np.linalg.norm(sysm.damping - c_equiv) / np.linalg.norm(sysm.damping)
    assert mini.damping_mismatch == pytest.approx(truth, rel=1e-10)
    assert not mini.proportionally_damped
    np.testing.assert_allclose(mini.damping_ratios_full, sysm.complex_modes().damping_ratios, rtol=1e-14)
    np.testing.assert_allclose(mini.damping_ratios_modal, sysm.modal().damping_ratios, rtol=1e-14)


def test_mini_baja_numbers(mini):
    # measured: the modal model with projected damping misses the physical car by a few dB at
    # the top of the band, and by a few per cent in peak on the paper's road
    assert mini.coupling_ratio == pytest.approx(0.4089, abs=1e-4)
    assert mini.damping_mismatch == pytest.approx(0.2283, abs=1e-4)
    np.testing.assert_allclose(mini.damping_ratios_full, [0.06302, 0.52048], atol=1e-5)
    np.testing.assert_allclose(mini.damping_ratios_modal, [0.06309, 0.51980], atol=1e-5)
    assert mini.frf_max_db["body"] == pytest.approx(3.152, abs=2e-3)
    assert mini.frf_max_db["tire_force"] == pytest.approx(4.921, abs=2e-3)
    assert mini.frf_max_db["suspension_travel"] < 0.2
    assert abs(mini.peak_error["body"]) < 0.02
    assert 0.02 < mini.rms_difference["body"] < 0.07


def test_proportional_damping_has_no_error():
    sysm = dataclasses.replace(MINI, linkage=None, tire_damping=0.0).system()
    sysm = sysm.replace(damping=2e-3 * sysm.stiffness)  # C = beta K (road rate terms absent)
    err = modal_error(sysm, band=(0.5, 50.0))
    assert err.proportionally_damped
    assert err.coupling_ratio < 1e-12 and err.damping_mismatch < 1e-12
    assert max(err.frf_max_db.values()) < 1e-9
    assert max(abs(v) for v in err.peak_error.values()) < 1e-8
    assert max(err.rms_difference.values()) < 1e-8


def test_frequencies_given_and_a_sampled_road():
    t = np.linspace(0, 1, 1001)
    y = 0.02 * np.sin(2 * np.pi * 1.5 * t) ** 2
    err = modal_error(MINI, f=[10.0, 1.0, 3.0], road=y, t=t)  # a car is taken as its system
    np.testing.assert_array_equal(err.f, [1.0, 3.0, 10.0])
    assert err.time.size == 1001 and err.road.startswith("road array(")
    assert err.system.name == MINI.name


def test_half_car_default_road_has_the_wheelbase_delay():
    car = ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3, front_damping=800, rear_damping=900,
                     front_unsprung_mass=20, rear_unsprung_mass=25,
                     front_tire_stiffness=1e5, rear_tire_stiffness=1.1e5)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LinearityWarning)  # the paper's bumps lift this light car's tires
        err = modal_error(car, band=(0.5, 30.0))
        bare = modal_error(car.system(), band=(0.5, 30.0))
    # the system carries the offsets (road_rear 2.2 m behind), so the car and its bare system agree
    assert "rear a wheelbase behind" in err.road and "road_rear 2.2 m" in err.road
    assert bare.road == err.road
    assert err.inputs == ("road_front", "road_rear", "heave_force", "pitch_moment")
    assert err.frf_error_db.shape == (len(err.outputs), 4, 400)
    i = err.outputs.index("heave")
    assert err.frf_max_db["heave"] == pytest.approx(np.max(np.abs(err.frf_error_db[i])), rel=1e-14)


def test_table_and_result_object(mini):
    text = mini.table()
    assert str(mini) == text
    for name in mini.outputs:
        assert f"\n{name} " in text
    assert "projected damping" in text and "coupling ratio 0.4089" in text
    assert "FRF max dB" in text and "rms(diff)/rms(full) %" in text
    assert repr(mini).startswith("ModalError(system='Mini-Baja front quarter car'")
    assert isinstance(mini, ModalError)
    with pytest.raises(dataclasses.FrozenInstanceError):
        mini.coupling_ratio = 0.0
    with pytest.raises(TypeError):
        mini.frf_max_db["body"] = 0.0
    with pytest.raises(ValueError, match="read-only"):
        mini.frf_error_db[0, 0, 0] = 0.0
    again = pickle.loads(pickle.dumps(mini))
    assert dict(again.frf_max_db) == dict(mini.frf_max_db)
    with pytest.raises(TypeError):
        again.rms_difference["body"] = 0.0


@pytest.mark.parametrize("kwargs, error, match", [
    ({"f": [1.0], "band": (1, 2)}, InvalidParameterError, r"f=\[1.0\] and band=\(1, 2\) both given"),
    ({"band": (10.0, 1.0)}, InvalidParameterError, r"band=\(10, 1\) Hz: expected f_low < f_high"),
    ({"band": 5.0}, ParameterTypeError, r"band=5.0: expected \(f_low, f_high\) in Hz"),
    ({"band": (0.0, 10.0)}, InvalidParameterError, r"band contains 0 Hz: frequencies must be positive"),
    ({"f": [-1.0, 2.0]}, InvalidParameterError, r"f contains -1 Hz"),
    ({"t": [0.0, 0.1, 0.3]}, InvalidParameterError, r"t is not uniformly spaced"),
    ({"speed": -3.0}, InvalidParameterError, r"speed"),
])
def test_bad_inputs_raise_typed_errors(kwargs, error, match):
    with pytest.raises(error, match=match):
        modal_error(MINI.system(), **kwargs)


def test_bad_system_type():
    with pytest.raises(ParameterTypeError, match=r"system=.*expected a MechanicalSystem \(car.system\(\)\) or a car"):
        modal_error(MINI.modal())


def test_system_without_road_inputs_compares_frequency_responses_only():
    sysm = ss.MechanicalSystem(INMAN_MASS, INMAN_STIFFNESS, [[1, 0], [0, 0.1]], force_inputs={"F": "x2"})
    err = modal_error(sysm)
    assert err.inputs == ("F",) and err.road.startswith("no road input")
    assert all(v == 0.0 for v in err.rms_difference.values())
    assert err.frf_max_db["x2"] > 0.1  # the diagonal dampers are not proportional: C K != K C
