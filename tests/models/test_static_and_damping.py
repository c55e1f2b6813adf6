"""Static loads under gravity, and dampers found from full-state damping ratios."""

import dataclasses
import pickle
import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, SuspensionWarning
from suspension_ss.vehicles.base import GRAVITY, DampingCheck

# exact unit definitions
from tests.references import INCH, LBF, SLUG  # exact unit factors (kg, N, m)
G_FT = GRAVITY / 0.3048  # 32.174 ft/s^2


def _half_car(**kw):
    base = dict(body_mass=200.0, pitch_inertia=150.0, front_distance=1.2, rear_distance=1.0,
                front_stiffness=10e3, rear_stiffness=12e3, front_damping=800.0, rear_damping=900.0,
                front_unsprung_mass=20.0, rear_unsprung_mass=25.0,
                front_tire_stiffness=1e5, rear_tire_stiffness=1.1e5)
    base.update(kw)
    return ss.HalfCar(**base)


def _ratios_of(car):
    return car.system().complex_modes().damping_ratios


def _quartic_ratios(car):
    # second method for the quarter car: the roots of its characteristic quartic, paired by hand
    ms, mu, ks, kt = car.sprung_mass, car.unsprung_mass, car.suspension_stiffness, car.tire_stiffness
    cs, ct = car.suspension_damping, car.tire_damping
    roots = np.roots([ms * mu, ms * (cs + ct) + mu * cs, ms * (ks + kt) + mu * ks + cs * ct,
                      cs * kt + ct * ks, ks * kt])
    upper = roots[roots.imag > 0]
    real = np.sort(roots[roots.imag == 0].real)
    modes = [(abs(r), -r.real / abs(r)) for r in upper]
    # two real roots here belong to one over-damped mode (the other mode oscillates)
    if real.size == 2:
        w = np.sqrt(real[0] * real[1])
        modes.append((w, -(real[0] + real[1]) / (2 * w)))
    return np.array([z for _, z in sorted(modes)])


# ======================================================================= static loads
def test_mini_baja_static_loads_by_hand_in_imperial_units():
    # m_s = 5.4 slug, m_u = 0.30 slug, g = 32.174 ft/s^2: weights 173.74 lbf and 9.652 lbf.
    # Tire: 183.39 lbf / 75 lbf/in = 2.445 in.  Suspension (the paper's single-ratio wheel rate):
    # k_s = 200 (8/14) cos 56 deg = 63.91 lbf/in, sag 173.74 / 63.91 = 2.719 in.
    car = ss.QuarterCar.mini_baja()
    w_total_lbf = 5.7 * G_FT
    assert w_total_lbf == pytest.approx(183.39, abs=5e-3)
    ks_lbf_in = 200 * (8 / 14) * np.cos(np.radians(56))
    assert ks_lbf_in == pytest.approx(63.91, abs=5e-3)
    static = car.system().static_outputs
    assert static["tire_force"] == pytest.approx(w_total_lbf * LBF, rel=1e-12)  # 815.77 N
    assert static["tire_force"] == pytest.approx(815.77, abs=5e-3)
    assert static["tire_deflection"] == pytest.approx(w_total_lbf / 75 * INCH, rel=1e-12)
    sag = car.static_sag()
    assert sag["tire"] / INCH == pytest.approx(2.4452, abs=5e-5)
    assert sag["suspension"] / INCH == pytest.approx(5.4 * G_FT / ks_lbf_in, rel=1e-12)
    assert sag["suspension"] / INCH == pytest.approx(2.7186, abs=5e-5)
    assert car.static_tire_load == static["tire_force"]


def test_quarter_car_static_tire_force_sign_from_the_static_solution():
    # second method: solve K x = -g M 1 (gravity down, displacements up) and evaluate the
    # tire_force output, k_t (y - x_w) with y = 0: compression positive, so +W
    car = ss.QuarterCar(300.0, 40.0, 2.0e4, 2.0e5, 1500.0, 100.0)
    sysm = car.system()
    x = np.linalg.solve(sysm.stiffness, -GRAVITY * np.diag(sysm.mass))
    spec = sysm.output_spec
    row = sysm.output_names.index("tire_force")
    assert spec.displacement[row] @ x == pytest.approx(sysm.static_outputs["tire_force"], rel=1e-12)
    assert sysm.static_outputs["tire_force"] == pytest.approx(340.0 * GRAVITY, rel=1e-14)
    assert sysm.static_outputs["tire_force"] > 0
    assert car.static_sag()["suspension"] == pytest.approx(x[1] - x[0], rel=1e-12)  # body sinks on the wheel
    assert car.static_sag()["tire"] == pytest.approx(-x[1], rel=1e-12)
    row = sysm.output_names.index("tire_deflection")
    assert spec.displacement[row] @ x == pytest.approx(sysm.static_outputs["tire_deflection"], rel=1e-12)


def test_half_car_static_loads_balance_forces_and_moments():
    car = _half_car()
    m, a, b, length = car.body_mass, car.front_distance, car.rear_distance, car.wheelbase
    axle = car.static_axle_loads
    assert axle["front"] + axle["rear"] == pytest.approx(m * GRAVITY, rel=1e-14)
    assert axle["front"] * a == pytest.approx(axle["rear"] * b, rel=1e-14)  # moments about the CG
    assert axle["front"] == pytest.approx(m * GRAVITY * b / length, rel=1e-14)
    static = car.system().static_outputs
    assert static["tire_force_front"] == pytest.approx(axle["front"] + 20.0 * GRAVITY, rel=1e-14)
    assert static["tire_force_rear"] == pytest.approx(axle["rear"] + 25.0 * GRAVITY, rel=1e-14)
    # second method: the static solution of the 4-DOF model, K x = gravity
    sysm = car.system()
    load = -GRAVITY * np.array([m, 0.0, 20.0, 25.0])
    x = np.linalg.solve(sysm.stiffness, load)
    spec = sysm.output_spec
    for name in ("tire_force_front", "tire_force_rear", "tire_deflection_front", "tire_deflection_rear"):
        row = sysm.output_names.index(name)
        assert spec.displacement[row] @ x == pytest.approx(static[name], rel=1e-10), name
    sag = car.static_sag()
    body_front, body_rear = x[0] + a * x[1], x[0] - b * x[1]
    assert sag["suspension_front"] == pytest.approx(x[2] - body_front, rel=1e-10)
    assert sag["suspension_rear"] == pytest.approx(x[3] - body_rear, rel=1e-10)
    assert sag["tire_front"] == pytest.approx(-x[2], rel=1e-10)


def test_half_car_without_tires_has_suspension_sag_only():
    car = ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3)
    assert dict(car.system().static_outputs) == {}
    assert dict(car.static_tire_loads) == {}
    x = np.linalg.solve(car.system().stiffness, [-200 * GRAVITY, 0.0])
    sag = car.static_sag()
    assert set(sag) == {"suspension_front", "suspension_rear"}
    assert sag["suspension_front"] == pytest.approx(-(x[0] + 1.2 * x[1]), rel=1e-12)
    assert sag["suspension_rear"] == pytest.approx(-(x[0] - 1.0 * x[1]), rel=1e-12)


def test_static_values_follow_the_car_and_are_read_only():
    car = ss.QuarterCar.mini_baja()
    heavier = car.replace(sprung_mass="6 slug")
    assert heavier.system().static_outputs["tire_force"] == pytest.approx(6.3 * SLUG * GRAVITY, rel=1e-12)
    with pytest.raises(TypeError):
        car.system().static_outputs["tire_force"] = 0.0
    with pytest.raises(TypeError):
        car.static_sag()["tire"] = 0.0


def test_mechanical_system_static_outputs_kept_by_replace_and_pickle():
    sysm = ss.QuarterCar.mini_baja().system()
    assert dict(sysm.replace(damping=np.zeros((2, 2))).static_outputs) == dict(sysm.static_outputs)
    assert dict(pickle.loads(pickle.dumps(sysm)).static_outputs) == dict(sysm.static_outputs)
    assert dict(sysm.modal().full_state_system().static_outputs) == dict(sysm.static_outputs)
    bare = ss.MechanicalSystem([[1.0]], [[4.0]])
    assert dict(bare.static_outputs) == {}
    given = bare.replace(static_outputs={"x1": np.float64(-0.5)})
    assert given.static_outputs["x1"] == -0.5 and isinstance(given.static_outputs["x1"], float)


@pytest.mark.parametrize("value, error, match", [
    ({"nope": 1.0}, InvalidParameterError, r"static_outputs names 'nope', which is not an output"),
    ({"x1": float("nan")}, InvalidParameterError, r"static_outputs\['x1'\]=nan: expected a finite number"),
    ({"x1": np.inf}, InvalidParameterError, r"static_outputs\['x1'\]=inf"),
    ({"x1": "1 N"}, ParameterTypeError, r"static_outputs\['x1'\]='1 N': expected a real number"),
    ([("x1", 1.0)], ParameterTypeError, r"static_outputs=.*expected a mapping"),
])
def test_static_outputs_bad_values_raise_typed_errors(value, error, match):
    with pytest.raises(error, match=match):
        ss.MechanicalSystem([[1.0]], [[4.0]], static_outputs=value)


# ================================================================ dampers from ratios
@pytest.mark.parametrize("zeta, mode", [(0.05, 0), (0.2, 0), (0.25, 0), (0.3, 1), (0.7, 1), (1.5, 1)])
def test_quarter_car_with_damping_ratio_round_trips(zeta, mode):
    car = ss.QuarterCar.mini_baja()
    new = car.with_damping_ratio(zeta, mode)
    assert _ratios_of(new)[mode] == pytest.approx(zeta, abs=1e-8)
    # independently of complex_modes: the hand-written characteristic quartic
    assert _quartic_ratios(new)[mode] == pytest.approx(zeta, abs=1e-7)
    # the shock's own rate through the linkage's factor, reported by the returned car
    link = new.linkage
    assert link.shock_damping * link.rate_factor == pytest.approx(new.suspension_damping, rel=1e-14)
    assert new.shock_damping == link.shock_damping
    # nothing else changed but the modal ratios, cleared so that modal() projects the new damper
    assert (new.tire_damping, new.suspension_stiffness, new.zeta) == (car.tire_damping, car.suspension_stiffness,
                                                                      None)
    assert new.modal().damping_source == "projection"  # the new damper, not the paper's ratios
    assert link.shock_stiffness == car.linkage.shock_stiffness


def test_quarter_car_without_linkage_and_the_smallest_damper():
    car = ss.QuarterCar(300.0, 40.0, 2.0e4, 2.0e5, 0.0, 50.0)
    new = car.with_damping_ratio(0.3)
    assert new.linkage is None and new.shock_damping == new.suspension_damping
    assert _ratios_of(new)[0] == pytest.approx(0.3, abs=1e-8)
    # the smallest damper: every smaller one gives less
    smaller = np.linspace(0, new.suspension_damping, 30)[:-1]
    assert all(_ratios_of(car.replace(suspension_damping=c))[0] < 0.3 for c in smaller)


def test_mini_baja_attainable_range_against_a_dense_scan():
    # the body mode of the Mini-Baja can get at most zeta ~ 0.254 from its suspension damper
    # (the tire is barely stiffer than the suspension); check with a dense scan of the quartic
    car = ss.QuarterCar.mini_baja()
    low, high = car.damping_ratio_range(0)
    base = dataclasses.replace(car, linkage=None, zeta=None)
    scan = max(_quartic_ratios(base.replace(suspension_damping=c))[0] for c in np.geomspace(500, 5000, 400))
    assert scan <= high + 1e-12
    assert high == pytest.approx(scan, abs=1e-5)
    assert high == pytest.approx(0.2542, abs=1e-4)
    assert low == pytest.approx(_quartic_ratios(base.replace(suspension_damping=0.0))[0], rel=1e-8)
    assert low == pytest.approx(0.01722, abs=1e-5)  # tire damping alone
    low1, high1 = car.damping_ratio_range(1)
    assert low1 == pytest.approx(0.16564, abs=1e-5) and high1 > 1e3


@pytest.mark.parametrize("zeta, mode, match", [
    (0.5, 0, r"zeta=0.5 for mode 0 .* cannot be reached .*maximum attainable 0.254"),
    (1.16, 0, r"zeta=1.16 for mode 0 .*above the largest.*maximum attainable 0.254"),
    (0.15, 1, r"zeta=0.15 for mode 1 .*below the smallest ratio .* from 0.1656"),
])
def test_unreachable_ratio_raises_with_the_attainable_range(zeta, mode, match):
    with pytest.raises(InvalidParameterError, match=match):
        ss.QuarterCar.mini_baja().with_damping_ratio(zeta, mode)


@pytest.mark.parametrize("kwargs, error, match", [
    ({"zeta": -0.1}, InvalidParameterError, r"zeta=-0.1: a damping ratio must be non-negative"),
    ({"zeta": float("nan")}, InvalidParameterError, r"zeta=nan: expected a finite number"),
    ({"zeta": "0.2"}, ParameterTypeError, r"zeta='0.2': expected a real number"),
    ({"zeta": 0.2, "mode": 2}, InvalidParameterError, r"mode=2: the car has 2 modes"),
    ({"zeta": 0.2, "mode": -1}, InvalidParameterError, r"mode=-1"),
    ({"zeta": 0.2, "mode": True}, ParameterTypeError, r"mode=True: expected an integer"),
    ({"zeta": 0.2, "mode": 0.0}, ParameterTypeError, r"mode=0.0: expected an integer"),
])
def test_with_damping_ratio_bad_inputs(kwargs, error, match):
    with pytest.raises(error, match=match):
        ss.QuarterCar.mini_baja().with_damping_ratio(**kwargs)


def test_paper_modal_zeta_cannot_be_built_and_warns():
    car = ss.QuarterCar.mini_baja()  # zeta = (0.5, 0.15), the paper's assumed ratios
    with pytest.warns(SuspensionWarning, match=r"\(0.5, 0.15\) cannot be built with suspension_damping"):
        check = car.check_modal_zeta()
    assert isinstance(check, DampingCheck)
    assert not check.buildable and np.all(np.isnan(check.dampers))
    assert check.maximum[0] == pytest.approx(0.2542, abs=1e-4)
    assert check.minimum[1] == pytest.approx(0.16564, abs=1e-5)
    assert "outside the attainable range" in check.message


def test_attainable_but_incompatible_ratios_warn_and_a_real_car_passes():
    car = ss.QuarterCar.mini_baja()
    with pytest.warns(SuspensionWarning, match=r"that gives mode 0 zeta=0.2 gives the modes"):
        check = car.check_modal_zeta((0.2, 0.3))
    assert np.isfinite(check.dampers).all() and not check.buildable
    assert check.achieved[0][0] == pytest.approx(0.2, abs=1e-8)
    # the ratios of an actual damper are buildable, and raise no warning
    real = tuple(float(z) for z in _ratios_of(car))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ok = car.check_modal_zeta(real)
    assert ok.buildable and ok.message == ""
    assert ok.dampers[0] == pytest.approx(car.suspension_damping, rel=1e-6)


@pytest.mark.parametrize("kwargs, error, match", [
    ({"zeta": (0.1,)}, InvalidParameterError, r"zeta has 1 values for 2 modes"),
    ({"zeta": "ab"}, ParameterTypeError, r"zeta='ab': expected one modal damping ratio per mode"),
    ({"zeta": (0.1, -0.2)}, InvalidParameterError, r"zeta\[1\]=-0.2"),
    ({"zeta": (0.1, 0.2), "rtol": 0.0}, InvalidParameterError, r"rtol=0: expected a positive"),
])
def test_check_modal_zeta_bad_inputs(kwargs, error, match):
    with pytest.raises(error, match=match):
        ss.QuarterCar.mini_baja().check_modal_zeta(**kwargs)


def test_check_modal_zeta_needs_ratios():
    car = ss.QuarterCar(300.0, 40.0, 2.0e4, 2.0e5)
    with pytest.raises(InvalidParameterError, match=r"zeta=None and the car has no modal damping ratios"):
        car.check_modal_zeta()


# ------------------------------------------------------------------------ half car
def test_half_car_both_axles_is_proportional_with_a_closed_form():
    # without tires, c = beta k at both axles gives C = beta K: zeta_i = beta w_i / 2 exactly
    car = ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3)
    w = car.modal().natural_frequencies
    new = car.with_damping_ratio(0.3, mode=0, axle="both")
    beta = 2 * 0.3 / w[0]
    assert new.front_damping == pytest.approx(beta * 10e3, rel=1e-9)
    assert new.rear_damping == pytest.approx(beta * 12e3, rel=1e-9)
    assert new.system().is_proportionally_damped
    np.testing.assert_allclose(_ratios_of(new), beta * w / 2, rtol=1e-9)
    again = car.with_damping_ratio(0.4, mode=1)  # axle="both" is the default
    assert _ratios_of(again)[1] == pytest.approx(0.4, abs=1e-8)
    assert again.front_damping == pytest.approx(2 * 0.4 / w[1] * 10e3, rel=1e-9)


@pytest.mark.parametrize("axle, mode, zeta", [("front", 0, 0.3), ("rear", 0, 0.35), ("both", 2, 0.4),
                                              ("front", 2, 0.5)])
def test_half_car_per_axle_round_trips(axle, mode, zeta):
    car = _half_car()
    new = car.with_damping_ratio(zeta, mode=mode, axle=axle)
    assert _ratios_of(new)[mode] == pytest.approx(zeta, abs=1e-8)
    if axle == "front":
        assert new.rear_damping == car.rear_damping
    if axle == "rear":
        assert new.front_damping == car.front_damping


def test_half_car_ranges_and_errors():
    car = _half_car()
    low, high = car.damping_ratio_range(0, axle="front")
    assert 0 < low < high
    with pytest.raises(InvalidParameterError, match=r"cannot be reached with front_damping.*maximum attainable"):
        car.with_damping_ratio(high + 0.05, mode=0, axle="front")
    with pytest.raises(InvalidParameterError, match=r"axle='middle': expected one of \['front', 'rear', 'both'\]"):
        car.with_damping_ratio(0.3, axle="middle")
    with pytest.raises(ParameterTypeError, match=r"axle=1: expected one of"):
        car.with_damping_ratio(0.3, axle=1)
    with pytest.raises(InvalidParameterError, match=r"mode=4: the car has 4 modes"):
        car.with_damping_ratio(0.3, mode=4)
    with pytest.warns(SuspensionWarning, match="cannot be built"):
        check = car.check_modal_zeta((0.9, 0.9, 0.9, 0.9), axle="rear")
    assert not check.buildable and check.damper == "rear_damping"
