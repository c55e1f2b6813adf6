"""Nonlinear elements and the NonlinearSystem model: construction checks, table laws, regimes, drop state.

Reference values are closed forms written out here: the PCHIP of a linear table is the line (its
slopes are the secants, Fritsch and Carlson 1980), a regime's matrices against the model's own
right-hand side, the quarter car's static sag ``m_s g / k_s`` and tire deflection ``(m_s + m_u) g / k_t``.
"""

import pickle

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import InvalidParameterError, ParameterTypeError, UnitError
from suspension_ss.models.elements import PAPER_TOP_OUT_CLEARANCE
from tests.tolerances import EPS

G = 9.80665  # standard gravity (exact, CGPM 1901)
IN = 0.0254  # m per inch (exact)
LBF_IN = 4.4482216152605 / IN  # N/m per lbf/in (exact: lbf = 0.45359237 kg x g)
# a handful of operations on values of order one, each rounding once (plus PCHIP's divided differences)
ROUND = 64 * EPS


# ------------------------------------------------------------------ elements
def test_units_at_the_boundary():
    stop = ss.BumpStop("1 in", "2000 lbf/in", "500 N*s/m")
    assert stop.clearance == pytest.approx(IN, rel=ROUND)
    assert stop.stiffness == pytest.approx(2000 * LBF_IN, rel=1e-12)
    assert stop.damping == 500.0
    assert stop.is_piecewise_linear
    assert ss.TopOut(0.05, 1e5).sigma == 1.0 and ss.BumpStop(0.05, 1e5).sigma == -1.0


def test_paper_top_out_preset_is_the_figure_9_line():
    # Figure 9: the maximum-extension line at 0.75 ft + 2 in over the chassis at 0.75 ft: 2 in of stroke
    stop = ss.TopOut.paper()
    assert stop.clearance == pytest.approx(2 * IN, rel=ROUND) == PAPER_TOP_OUT_CLEARANCE
    assert stop.coordinate is ss.Role.STROKE
    assert stop.stiffness == pytest.approx(2000 * LBF_IN, rel=1e-12)  # the stated default (assumed)
    model = ss.QuarterCar.mini_baja().with_limits(top_out=ss.TopOut.paper())
    contact = model.contacts[-1]
    spec = model.linear.output_spec
    (stroke,) = model.linear.outputs_with_role(ss.Role.STROKE)
    row = spec.displacement[spec.names.index(stroke)]
    np.testing.assert_array_equal(contact.g, row)
    assert contact.offset == pytest.approx(2 * IN, rel=ROUND) and contact.sigma == 1.0


@pytest.mark.parametrize("kind", [ss.BumpStop, ss.TopOut])
@pytest.mark.parametrize("args, match", [
    ((-0.01, 1e5), "clearance=-0.01 m"),
    ((0.01, -1e5), "stiffness=-100000"),
    ((0.01, 0.0), "stiffness=0"),
    ((0.01, 1e5, -1.0), "damping=-1"),
    ((float("nan"), 1e5), "clearance=nan"),
    ((0.01, float("nan")), "stiffness=nan"),
    ((0.01,), "give either a stiffness"),
])
def test_stop_bad_values(kind, args, match):
    with pytest.raises(InvalidParameterError, match=match):
        kind(*args)


def test_stop_bad_types_and_units():
    with pytest.raises(UnitError, match="clearance"):
        ss.BumpStop("1 s", 1e5)
    with pytest.raises(UnitError, match="stiffness"):
        ss.BumpStop(0.01, "3 kg")
    with pytest.raises(ParameterTypeError, match="clearance"):
        ss.BumpStop([0.01], 1e5)
    with pytest.raises(InvalidParameterError, match="give either"):
        ss.BumpStop(0.01, 1e5, table=([0, 0.01], [0, 100]))
    with pytest.raises(ParameterTypeError, match="table="):
        ss.BumpStop(0.01, table="stiff")
    with pytest.raises(InvalidParameterError, match="coordinate="):
        ss.TopOut(0.01, 1e5, coordinate="shock")
    with pytest.raises(InvalidParameterError, match="coordinate="):
        ss.TopOut(0.01, 1e5, coordinate=ss.Role.COMFORT)
    assert ss.BumpStop(0.01, 1e5, coordinate="shock_stroke").coordinate is ss.Role.STROKE
    with pytest.raises(InvalidParameterError, match="extrapolate="):
        ss.BumpStop(0.01, 1e5, extrapolate="cubic")


@pytest.mark.parametrize("table, match", [
    (([0.0, 0.02, 0.01], [0, 100, 300]), "penetration is not strictly increasing"),
    (([0.0, 0.01, 0.01], [0, 100, 300]), "penetration is not strictly increasing"),
    (([0.0, 0.01, 0.02], [0, 300, 100]), "force is not monotonic"),
    (([0.0, 0.01], [0, 100, 300]), "penetration has 2 points and force 3"),
    (([0.0, float("nan")], [0, 100]), "penetration contains nan"),
    (([0.0], [0.0]), "at least two"),
    (([0.001, 0.01], [0, 100]), "starts at \\(0, 0\\)"),
])
def test_progressive_stop_table_refused(table, match):
    with pytest.raises(InvalidParameterError, match=match):
        ss.BumpStop(0.01, table=table)


def test_progressive_stop_force_law():
    # a table through (0, 0) and (p, k p) is the linear stop: PCHIP reproduces the line
    k, c = 2e5, 300.0
    table_stop = ss.BumpStop(0.01, table=([0.0, 0.005, 0.02], [0.0, k * 0.005, k * 0.02]), damping=c)
    lin = ss.BumpStop(0.01, k, c)
    p = np.array([-0.01, 0.0, 1e-4, 0.004, 0.02, 0.05])   # 0.05 past the table: linear extrapolation
    rate = np.array([1.0, 1.0, 0.5, -0.1, -3.0, 0.2])
    np.testing.assert_allclose(table_stop.force(p, rate), lin.force(p, rate), rtol=ROUND, atol=ROUND * k * 0.05)
    # never pulls: a penetration with a rate that makes k p + c p' negative gives zero
    assert lin.force(0.001, -10.0) == 0.0 and lin.force(-0.001, 10.0) == 0.0
    refuse = ss.BumpStop(0.01, table=([0.0, 0.02], [0.0, 4000.0]), extrapolate="refuse")
    with pytest.raises(InvalidParameterError, match="penetration \\(m\\)=0.03"):
        refuse.force(0.03, 0.0)


def test_damper_curve_law_and_extrapolation():
    v = [-2.0, -0.5, -0.1, 0.0, 0.1, 0.5, 2.0]
    f = [-1200.0, -700.0, -300.0, 0.0, 500.0, 1100.0, 2000.0]   # digressive and asymmetric
    curve = ss.DamperCurve(v, f)
    np.testing.assert_allclose(curve(np.array(v)), f, rtol=ROUND)
    # monotone between the points (PCHIP)
    grid = np.linspace(-2, 2, 4001)
    assert np.all(np.diff(curve(grid)) >= 0)
    # past the table: the end value continued with the PCHIP end slope (stated law)
    slope = float(curve.table.slope(2.0))
    assert curve(3.0) == pytest.approx(2000.0 + slope * 1.0, rel=ROUND)
    assert slope > 0
    refuse = ss.DamperCurve(v, f, extrapolate="refuse")
    with pytest.raises(InvalidParameterError, match="velocity \\(m/s\\)=3"):
        refuse(3.0)
    # a linear table is the linear damper
    lin = ss.DamperCurve.linear(1500.0, "4 m/s")
    np.testing.assert_allclose(lin(grid * 3), 1500.0 * grid * 3, rtol=ROUND, atol=ROUND * 1500.0)
    assert lin(5.0) == pytest.approx(7500.0, rel=ROUND)  # linear extrapolation of a line is the line


@pytest.mark.parametrize("v, f, match", [
    ([0.0, 1.0, 0.5], [0, 10, 20], "velocity is not strictly increasing"),
    ([-1.0, 0.0, 1.0], [-10, 20, 10], "force is not monotonic"),
    ([-1.0, 0.0, 1.0], [-10, 0], "velocity has 3 points and force 2"),
    ([-1.0, float("nan"), 1.0], [-10, 0, 10], "velocity contains nan"),
    ([-1.0, 0.0, 1.0], [-10, float("nan"), 10], "force contains nan"),
    ([-1.0, 0.5, 1.0], [-10, -5, 10], "not passive"),
    ([1.0], [10.0], "at least two"),
])
def test_damper_curve_refused(v, f, match):
    with pytest.raises(InvalidParameterError, match=match):
        ss.DamperCurve(v, f)


def test_damper_curve_types():
    with pytest.raises(ParameterTypeError, match="velocity"):
        ss.DamperCurve("fast", [1.0, 2.0])
    with pytest.raises(InvalidParameterError, match="extrapolate="):
        ss.DamperCurve([0, 1], [0, 1], extrapolate="constant")
    ureg = ss.unit_registry()
    curve = ss.DamperCurve(ureg.Quantity([-1.0, 1.0], "ft/s"), ureg.Quantity([-10.0, 10.0], "lbf"))
    np.testing.assert_allclose(curve.velocity, [-0.3048, 0.3048], rtol=ROUND)
    np.testing.assert_allclose(curve.force, [-44.482216152605, 44.482216152605], rtol=ROUND)
    with pytest.raises(UnitError, match="velocity"):
        ss.DamperCurve(ureg.Quantity([-1.0, 1.0], "kg"), [-10.0, 10.0])


def test_spring_curve_and_static_deflection():
    spring = ss.SpringCurve([0.0, 0.05, 0.1], [0.0, 1000.0, 2500.0])
    assert spring(0.05) == pytest.approx(1000.0, rel=ROUND)
    s0 = spring.static_deflection(1800.0)
    assert spring(s0) == pytest.approx(1800.0, rel=1e-13)
    with pytest.raises(InvalidParameterError, match="force is not monotonic"):
        ss.SpringCurve([0.0, 0.05, 0.1], [0.0, 1000.0, 900.0])
    with pytest.raises(InvalidParameterError, match="deflection is not strictly increasing"):
        ss.SpringCurve([0.0, 0.1, 0.05], [0.0, 1000.0, 2000.0])
    with pytest.raises(InvalidParameterError, match="no compression carries"):
        ss.SpringCurve([0.0, 0.1], [0.0, 10.0], extrapolate="refuse").static_deflection(50.0)


def test_elements_pickle_and_are_frozen():
    for element in (ss.BumpStop(0.01, 1e5), ss.TopOut.paper(), ss.DamperCurve([-1, 1], [-1, 1]),
                    ss.SpringCurve([0, 1], [0, 1])):
        again = pickle.loads(pickle.dumps(element))
        assert type(again) is type(element)
        with pytest.raises(AttributeError):
            element.extrapolate = "refuse"


def test_mount_checks():
    stop = ss.BumpStop(0.01, 1e5)
    with pytest.raises(InvalidParameterError, match="two different"):
        stop.between("x1", "x1")
    with pytest.raises(InvalidParameterError, match="only a DamperCurve or SpringCurve replaces"):
        stop.between("x1", replaces=100.0)
    with pytest.raises(ParameterTypeError, match="element="):
        ss.Mount("stop", dofs=("x1", None))
    with pytest.raises(InvalidParameterError, match="either dofs"):
        ss.Mount(stop)
    with pytest.raises(InvalidParameterError, match="replaces=-1"):
        ss.DamperCurve([-1, 1], [-1, 1]).between("x1", replaces=-1.0)


# ------------------------------------------------------------------ the model
CAR = ss.QuarterCar(250.0, 35.0, 2.0e4, 1.8e5, 1500.0, 100.0)


def _regime_rhs(model, z, u, engaged):
    a, b, q = model.regime_matrices(engaged)
    return a @ z + b @ u + q


def test_with_limits_contacts_from_roles():
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.03, 1e5, 200.0), top_out=ss.TopOut(0.05, 2e5))
    assert model.is_nonlinear and model.is_piecewise_linear
    tire, bump, top = model.contacts
    assert (tire.kind, tire.name, tire.in_base) == ("lift_off", "tire_load", True)
    # the tire's offset is its static deflection (m_s + m_u) g / k_t, its rates k_t and c_t
    assert tire.offset == pytest.approx(285.0 * G / 1.8e5, rel=ROUND)
    assert (tire.stiffness, tire.damping) == (1.8e5, 100.0)
    np.testing.assert_array_equal(tire.g, [0.0, 1.0])
    np.testing.assert_array_equal(tire.h, [-1.0])
    assert (bump.sigma, bump.offset, bump.kind) == (-1.0, -0.03, "bump_stop")
    assert (top.sigma, top.offset, top.kind) == (1.0, 0.05, "top_out")
    np.testing.assert_array_equal(bump.g, [1.0, -1.0])
    assert model.output_names[-3:] == ("tire_load", "bump_stop_force", "top_out_force")
    assert model.output_unit("bump_stop_force") == "N"
    assert model.static_load("tire_load") == pytest.approx(285.0 * G, rel=ROUND)


def test_at_rest_in_static_equilibrium():
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.0, 1e5), top_out=ss.TopOut(0.0, 1e5))
    z, u = np.zeros(4), np.zeros(2)
    p, f = model.contact_state(z, u)
    # tire: penetration = its static deflection, force = the static load; stops at zero clearance just touch
    np.testing.assert_allclose(p, [285.0 * G / 1.8e5, 0.0, 0.0], rtol=ROUND)
    np.testing.assert_allclose(f, [285.0 * G, 0.0, 0.0], rtol=ROUND)
    np.testing.assert_array_equal(model.engaged(z, u), [True, False, False])
    np.testing.assert_array_equal(model.rhs(0.0, z, u), np.zeros(4))
    out = dict(zip(model.output_names, model.outputs(z[:, None], u[:, None])[:, 0]))
    assert out["tire_load"] == pytest.approx(285.0 * G, rel=ROUND)
    assert out["tire_force"] == pytest.approx(0.0, abs=ROUND * 285.0 * G)


def test_regime_matrices_agree_with_rhs():
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.01, 1e5, 300.0), top_out=ss.TopOut(0.02, 2e5, 100.0))
    rng = np.random.default_rng(2)
    for _ in range(20):
        z = rng.normal(scale=[0.03, 0.03, 0.5, 0.5])
        u = rng.normal(scale=[0.02, 0.3])
        engaged = tuple(model.engaged(z, u))
        np.testing.assert_allclose(model.rhs(0.0, z, u), _regime_rhs(model, z, u, engaged), rtol=1e-12,
                                   atol=1e-12 * np.max(np.abs(model.rhs(0.0, z, u))))
    a, b, q = model.regime_matrices((True, False, False))
    assert model.regime_matrices((True, False, False))[0] is a  # cached
    np.testing.assert_allclose(a[2:, :2], -model.linear.form.stiffness)  # the tire alone: the linear model
    assert not a.flags.writeable
    with pytest.raises(InvalidParameterError, match="one per contact"):
        model.regime_matrices((True,))


def test_airborne_regime_is_free_of_the_tire():
    # tire off (in the air): the wheel feels the suspension and gravity, the tire's stiffness and static load
    # vanish; with the suspension at its unloaded length both masses accelerate at -g
    model = CAR.with_limits()
    a, b, q = model.regime_matrices((False,))
    ks, ms, mu = 2.0e4, 250.0, 35.0
    np.testing.assert_allclose(a[2:, :2], [[-ks / ms, ks / ms], [ks / mu, -ks / mu]], rtol=ROUND)
    np.testing.assert_allclose(b, 0.0, atol=0.0)
    # q: the static tire load removed from the wheel, -(m_s + m_u) g / m_u
    np.testing.assert_allclose(q, [0, 0, 0, -(ms + mu) * G / mu], rtol=ROUND)


def test_dropped_from_is_free_fall():
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.03, 1e5)).dropped_from("10 cm")
    x0, v0 = model.initial
    sag, tire = 250.0 * G / 2.0e4, 285.0 * G / 1.8e5
    # the tire's bottom 0.1 m above the road datum, the suspension at its unloaded length (extended by its sag)
    assert x0[1] == pytest.approx(tire + 0.1, rel=1e-13)
    assert x0[0] - x0[1] == pytest.approx(sag, rel=1e-12)
    np.testing.assert_array_equal(v0, 0.0)
    acc = model.rhs(0.0, np.concatenate([x0, v0]), np.zeros(2))[2:]
    np.testing.assert_allclose(acc, -G, rtol=1e-12)


def test_dropped_from_with_a_top_out_in_reach():
    # a top-out closer than the sag: the state where the spring's push and the stop's pull cancel
    ks, kto, c = 2.0e4, 1.0e5, 0.01
    sag = 250.0 * G / ks
    model = CAR.with_limits(top_out=ss.TopOut(c, kto)).dropped_from(0.2)
    travel = model.initial[0][0] - model.initial[0][1]
    assert travel == pytest.approx((ks * sag + kto * c) / (ks + kto), rel=1e-12)
    acc = model.rhs(0.0, np.concatenate(model.initial), np.zeros(2))[2:]
    np.testing.assert_allclose(acc, -G, rtol=1e-12)


def test_drop_refusals():
    with pytest.raises(InvalidParameterError, match="gravity=0"):
        CAR.with_limits(gravity=0.0).dropped_from(0.5)
    with pytest.raises(InvalidParameterError, match="lift_off=True"):
        CAR.with_limits(lift_off=False).dropped_from(0.5)
    with pytest.raises(InvalidParameterError, match="height=-0.1"):
        CAR.with_limits().dropped_from(-0.1)
    with pytest.raises(InvalidParameterError, match="gravity=-1"):
        CAR.with_limits(gravity=-1.0)


def test_gravity_scales_the_static_loads():
    model = CAR.with_limits(gravity=1.62)   # the Moon
    assert model.contacts[0].offset == pytest.approx(285.0 * 1.62 / 1.8e5, rel=ROUND)
    assert model.static_load("tire_force") == pytest.approx(285.0 * 1.62, rel=ROUND)


def test_with_limits_argument_checks():
    with pytest.raises(ParameterTypeError, match="bump_stop="):
        CAR.with_limits(bump_stop=ss.TopOut(0.01, 1e5))
    with pytest.raises(ParameterTypeError, match="damper="):
        CAR.with_limits(damper=1500.0)
    with pytest.raises(ParameterTypeError, match="lift_off="):
        CAR.with_limits(lift_off="yes")
    with pytest.raises(ParameterTypeError, match="one suspension"):
        CAR.with_limits(bump_stop={"front": ss.BumpStop(0.01, 1e5)})
    half = ss.HalfCar.mini_baja()
    with pytest.raises(InvalidParameterError, match="names \\['middle'\\]"):
        half.with_limits(bump_stop={"middle": ss.BumpStop(0.01, 1e5)})
    with pytest.raises(InvalidParameterError, match="bump_stop_front= given with bump_stop="):
        half.with_limits(bump_stop=ss.BumpStop(0.01, 1e5), bump_stop_front=ss.BumpStop(0.02, 1e5))
    with pytest.raises(InvalidParameterError, match="has no tire"):
        ss.HalfCar.mini_baja(tires=False).with_limits(lift_off=True)


def test_half_car_per_axle():
    half = ss.HalfCar.mini_baja()
    model = half.with_limits(bump_stop={"front": ss.BumpStop(0.02, 1e5)}, top_out_rear=ss.TopOut(0.03, 1e5))
    names = [c.name for c in model.contacts]
    assert names == ["tire_load_front", "tire_load_rear", "bump_stop_force_front", "top_out_force_rear"]
    assert [c.location for c in model.contacts] == ["front", "rear", "front", "rear"]
    spec = model.linear.output_spec
    np.testing.assert_array_equal(model.contacts[2].g, spec.displacement[spec.names.index("suspension_travel_front")])
    loads = half.static_tire_loads
    assert model.static_load("tire_load_rear") == pytest.approx(loads["rear"], rel=ROUND)
    # dropped: every mass falls at g, the pitch does not turn
    dropped = model.dropped_from(0.3)
    acc = dropped.rhs(0.0, np.concatenate(dropped.initial), np.zeros(4 + len(model.force_names)))[4:]
    np.testing.assert_allclose(acc, [-G, 0.0, -G, -G], atol=1e-12 * G)
    rigid = ss.HalfCar.mini_baja(tires=False).with_limits(bump_stop=ss.BumpStop(0.05, 1e5))
    assert [c.name for c in rigid.contacts] == ["bump_stop_force_front", "bump_stop_force_rear"]
    assert np.any(rigid.contacts[0].h)  # body minus road on the rigid-tire car


def test_mechanical_system_between_dofs_and_on_outputs():
    system = CAR.system()
    model = ss.NonlinearSystem.from_system(system, [ss.BumpStop(0.02, 1e5).between("body", "wheel"),
                                                    ss.TopOut(0.1, 1e5).between("wheel"),
                                                    ss.DamperCurve([-1, 0, 1], [-900, 0, 1500]).on("suspension_travel")])
    np.testing.assert_array_equal(model.contacts[0].g, [1.0, -1.0])
    np.testing.assert_array_equal(model.contacts[1].g, [0.0, 1.0])
    assert model.laws[0].kind == "damper" and model.output_names[-1] == "damper_force"
    assert not model.is_piecewise_linear
    with pytest.raises(InvalidParameterError, match="'chassis', which is not a degree of freedom"):
        ss.NonlinearSystem.from_system(system, [ss.BumpStop(0.02, 1e5).between("chassis")])
    with pytest.raises(InvalidParameterError, match="is not a displacement"):
        ss.NonlinearSystem.from_system(system, [ss.BumpStop(0.02, 1e5).on("tire_force")])
    with pytest.raises(InvalidParameterError, match="not an output"):
        ss.NonlinearSystem.from_system(system, [ss.BumpStop(0.02, 1e5).on("travel")])
    with pytest.raises(ParameterTypeError, match="not a Mount"):
        ss.NonlinearSystem.from_system(system, [ss.BumpStop(0.02, 1e5)])
    with pytest.raises(InvalidParameterError, match="repeat"):
        ss.NonlinearSystem.from_system(system, [ss.BumpStop(0.02, 1e5).between("body", "wheel"),
                                                ss.BumpStop(0.03, 1e5).between("body", "wheel")])
    with pytest.raises(ParameterTypeError, match="MechanicalSystem"):
        ss.NonlinearSystem.from_system(CAR, [])


def test_curves_replace_the_linear_rates():
    # a linear damper table and a linear spring table reproduce the linear car's right-hand side
    spring = ss.SpringCurve([0.0, 0.5], [0.0, 0.5 * 2.0e4])
    model = CAR.with_limits(damper=ss.DamperCurve.linear(1500.0), spring=spring)
    plain = CAR.with_limits()
    rng = np.random.default_rng(5)
    for _ in range(10):
        z = rng.normal(scale=[0.03, 0.03, 0.5, 0.5])
        u = rng.normal(scale=[0.02, 0.3])
        ref = plain.rhs(0.0, z, u)
        np.testing.assert_allclose(model.rhs(0.0, z, u), ref, rtol=0, atol=1e-12 * np.max(np.abs(ref)))
    # the spring's static compression is where it carries the body: m_s g / k_s
    travel = np.array([0.0, 0.01])
    np.testing.assert_allclose(model.laws[1].force(travel, 0.0), 2.0e4 * (250.0 * G / 2.0e4 - travel), rtol=1e-12)


def test_model_checks_and_names():
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.01, 1e5))
    assert model.state_names == ("x_body", "x_wheel", "v_body", "v_wheel")
    assert model.input_names == ("road", "road_rate")
    assert model.system is model.linear
    with pytest.raises(InvalidParameterError, match="not an output"):
        model.output_unit("nothing")
    with pytest.raises(InvalidParameterError, match="unknown arguments"):
        model.replace(stops=())
    with pytest.raises(ParameterTypeError, match="MechanicalSystem"):
        ss.NonlinearSystem(CAR)
    with pytest.raises(InvalidParameterError, match="initial x0 has length 3"):
        model.replace(initial=([0, 0, 0], [0, 0]))
    with pytest.raises(InvalidParameterError, match="u has 3 rows"):
        model.rhs(0.0, np.zeros(4), np.zeros(3))
    again = pickle.loads(pickle.dumps(CAR.with_limits(bump_stop=ss.BumpStop(0.01, 1e5))))
    assert again.output_names == model.output_names
    # not a linear model: the linear solvers' contract refuses it
    with pytest.raises(ParameterTypeError):
        ss.models.resolve_model(model)


def test_models_with_laws_pickle():
    model = CAR.with_limits(bump_stop=ss.BumpStop(0.01, table=([0, 0.02], [0, 3000.0])),
                            damper=ss.DamperCurve([-1, 0, 1], [-800, 0, 1500]),
                            spring=ss.SpringCurve([0.0, 0.5], [0.0, 1.2e4]))
    again = pickle.loads(pickle.dumps(model))
    z, u = np.array([0.01, -0.005, 0.3, -0.2]), np.array([0.002, 0.1])
    np.testing.assert_array_equal(again.rhs(0.0, z, u), model.rhs(0.0, z, u))


def test_dropped_from_with_curves_unloads_the_spring():
    # a progressive spring: the free-fall state is its free length (force zero), found by the nonlinear solve
    spring = ss.SpringCurve([0.0, 0.05, 0.2], [0.0, 800.0, 6000.0])
    model = CAR.with_limits(spring=spring, damper=ss.DamperCurve([-1, 0, 1], [-800, 0, 1500])).dropped_from(0.1)
    z = np.concatenate(model.initial)
    np.testing.assert_allclose(model.rhs(0.0, z, np.zeros(2))[2:], -G, rtol=1e-10)
    force = model.outputs(z[:, None], np.zeros((2, 1)), ["spring_force"])[0, 0]
    # least squares to 1e-15 in x: the force to k x 1e-15 with k ~ 3e4 N/m, plus the residual's rounding
    assert abs(force) < 1e-8
    # at static equilibrium the spring carries the body: its static compression s0 with curve(s0) = m_s g
    assert model.laws[1].force(0.0, 0.0) == pytest.approx(MS_G, rel=1e-12)


MS_G = 250.0 * G


@pytest.mark.parametrize("tires", [True, False])
def test_half_car_curves_replace_each_axles_rates(tires):
    half = ss.HalfCar.mini_baja(tires=tires)
    curves = {axle: ss.DamperCurve.linear(getattr(half, f"{axle}_damping")) for axle in ("front", "rear")}
    springs = {axle: ss.SpringCurve([0.0, 0.5], [0.0, 0.5 * getattr(half, f"{axle}_stiffness")])
               for axle in ("front", "rear")}
    model = half.with_limits(damper=curves, spring_front=springs["front"], spring_rear=springs["rear"], lift_off=False)
    plain = half.with_limits(lift_off=False)
    assert [law.name for law in model.laws] == ["damper_force_front", "damper_force_rear", "spring_force_front",
                                                "spring_force_rear"]
    n, n_u = model.n_dof, 2 * len(model.road_names) + len(model.force_names)
    rng = np.random.default_rng(7)
    for _ in range(5):
        z = rng.normal(scale=0.02, size=2 * n)
        u = rng.normal(scale=0.01, size=n_u)
        ref = plain.rhs(0.0, z, u)
        # PCHIP of a line: the line to rounding; a few operations on forces of ~1e4 N over masses of ~10 kg
        np.testing.assert_allclose(model.rhs(0.0, z, u), ref, rtol=0, atol=1e-11 * np.max(np.abs(ref)))


def _hand_built(tire_force_scale=1.0, deflection=True):
    ms, mu, ks, kt = 300.0, 40.0, 2e4, 2e5
    outputs = {
        "fz": ss.Output(displacement={"xu": -kt * tire_force_scale}, road={"y": kt}, unit="N",
                        role=ss.Role.CONTACT_FORCE),
        "gap": ss.Output(displacement={"xs": 1.0, "xu": -1.0}, role=ss.Role.TRAVEL),
    }
    if deflection:
        outputs["squash"] = ss.Output(displacement={"xu": -1.0}, road={"y": 1.0}, role=ss.Role.CONTACT_DEFLECTION)
    return ss.MechanicalSystem(np.diag([ms, mu]), [[ks, -ks], [-ks, ks + kt]], dof_names=["xs", "xu"],
                               road_inputs={"y": ss.RoadInput({"xu": kt})}, outputs=outputs,
                               static_outputs={"fz": (ms + mu) * G}, name="hand-built")


def test_tire_contact_from_the_roles_of_any_system():
    model = ss.NonlinearSystem.from_system(_hand_built(), [ss.BumpStop(0.02, 1e5).on("gap")], lift_off=True)
    tire = model.contacts[0]
    assert (tire.name, tire.stiffness, tire.damping) == ("fz_load", 2e5, 0.0)
    assert tire.offset == pytest.approx(340.0 * G / 2e5, rel=ROUND)
    out = dict(zip(model.output_names, model.outputs(np.zeros((4, 1)), np.zeros((2, 1)))[:, 0]))
    assert out["fz_load"] == pytest.approx(340.0 * G, rel=ROUND) and out["bump_stop_force"] == 0.0
    with pytest.raises(InvalidParameterError, match="no Role.CONTACT_DEFLECTION"):
        ss.NonlinearSystem.from_system(_hand_built(deflection=False), lift_off=True)
    with pytest.raises(InvalidParameterError, match="is not k_t times the deflection"):
        ss.NonlinearSystem.from_system(_hand_built(tire_force_scale=2.0), lift_off=True)
