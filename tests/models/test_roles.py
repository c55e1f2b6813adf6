"""Signal roles: the vocabulary, the vehicles' declarations, the lookups, and any system that declares them.

A system built by hand with ``Output(..., role=...)`` must work wherever the
vehicles do: the named sweep metrics, the ISO 2631 default output, the lift-off
check and the declared travel limits.  Reference values are recomputed from one
simulation with numpy (tolerance budget in tests/sweeps/test_half_car_metrics.py:
the same recursion, rounding only, ``RTOL = 1e-10``).
"""

import math
import pickle

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import InvalidParameterError, LinearityWarning, ParameterTypeError, Role, SignalRole, iso2631
from suspension_ss.models import AXLES, CORNERS, location_dimension

RTOL = 1e-10
G = 9.80665  # standard gravity, CGPM 1901 (exact)
MS, MU, KS, KT = 300.0, 40.0, 2e4, 2e5
ROAD = ss.ISO8608Road("C", length=200.0, seed=4)
T = np.arange(3501) * 2e-3  # 7 s: Wk settling (3.89 s) + the 1 s MTVV window


def _system(cs=1500.0, *, limits=None, comfort=Role.COMFORT, **kwargs):
    """A quarter car written out by hand, its signals named freely and their roles declared."""
    outputs = {
        "acc": ss.Output(acceleration={"xs": 1.0}, unit="m/s^2", role=comfort),
        "fz": ss.Output(displacement={"xu": -KT}, road={"y": KT}, unit="N", role=Role.CONTACT_FORCE),
        "gap": ss.Output(displacement={"xs": 1.0, "xu": -1.0}, role=Role.TRAVEL, limits=limits),
    }
    return ss.MechanicalSystem(np.diag([MS, MU]), [[KS, -KS], [-KS, KS + KT]], [[cs, -cs], [-cs, cs]],
                               dof_names=["xs", "xu"], road_inputs={"y": ss.RoadInput({"xu": KT})},
                               outputs=outputs, static_outputs={"fz": (MS + MU) * G},
                               signal_roles={"xs": Role.BODY_DISPLACEMENT}, name="hand-built", **kwargs)


# ------------------------------------------------------------------ vocabulary
def test_roles_are_a_string_vocabulary():
    assert Role("comfort") is Role.COMFORT and Role.CONTACT_FORCE == "contact_force"
    assert str(Role.TRAVEL) == "travel"
    assert SignalRole("contact_force", "front") == SignalRole(Role.CONTACT_FORCE, "front")
    assert location_dimension(AXLES) == "axle" and location_dimension(CORNERS) == "corner"
    assert location_dimension(["front", "seat"]) == "location"


def test_the_quarter_car_declares_its_roles():
    system = ss.QuarterCar.mini_baja().system()
    assert system.output_with_role(Role.COMFORT) == "body_accel"
    assert system.outputs_with_role(Role.CONTACT_FORCE) == ("tire_force",)
    assert system.outputs_with_role(Role.TRAVEL) == ("suspension_travel",)
    assert system.outputs_with_role(Role.STROKE) == ("stroke",)
    assert system.outputs_with_role(Role.CONTACT_DEFLECTION) == ("tire_deflection",)
    assert system.inputs_with_role(Role.ROAD) == ("road",)
    assert system.location_of("tire_force") is None
    assert system.role_of("wheel_vel") is None  # a signal without a role
    car = ss.QuarterCar.mini_baja()
    # the static load by hand: (m_s + m_u) g
    assert system.static_load("tire_force") == pytest.approx((car.sprung_mass + car.unsprung_mass) * G, rel=1e-14)
    assert system.travel_limits("stroke") == (None, None)


@pytest.mark.parametrize("tires", [True, False])
def test_the_half_car_declares_its_roles_per_axle(tires):
    car = ss.HalfCar.mini_baja(tires=tires)
    system = car.system()
    assert system.output_with_role(Role.COMFORT) == "body_accel_seat"
    assert system.output_with_role(Role.BODY_DISPLACEMENT) == "heave"  # the one without a location
    assert system.output_with_role(Role.PITCH) == "pitch"
    travel = system.outputs_with_role(Role.TRAVEL)
    assert travel == ("suspension_travel_front", "suspension_travel_rear")
    assert [system.location_of(n) for n in travel] == ["front", "rear"]
    assert [system.location_of(n) for n in system.inputs_with_role(Role.ROAD)] == ["front", "rear"]
    assert system.inputs_with_role(Role.FORCE) == ("heave_force", "pitch_moment")
    forces = system.outputs_with_role(Role.CONTACT_FORCE)
    if not tires:
        assert forces == ()
        return
    assert forces == ("tire_force_front", "tire_force_rear")
    # static loads by hand: m g b / L + m_u g at the front, m g a / L + m_u g at the rear
    length = car.front_distance + car.rear_distance
    front = car.body_mass * G * car.rear_distance / length + car.front_unsprung_mass * G
    rear = car.body_mass * G * car.front_distance / length + car.rear_unsprung_mass * G
    assert system.static_load("tire_force_front") == pytest.approx(front, rel=1e-14)
    assert system.static_load("tire_force_rear") == pytest.approx(rear, rel=1e-14)


def test_roles_survive_pickle_and_replace():
    system = _system(limits=(0.05, "2 in"))
    for copy in (pickle.loads(pickle.dumps(system)), system.replace(name="copy")):
        assert copy.role_of("gap") == SignalRole(Role.TRAVEL)
        assert copy.role_of("xs") == SignalRole(Role.BODY_DISPLACEMENT)
        assert copy.travel_limits("gap") == (0.05, 0.0508)  # 2 in = 0.0508 m exactly


# ------------------------------------------------------------------ a hand-built system works everywhere
def test_a_hand_built_system_with_roles_works_in_sweep_and_iso2631_defaults():
    dampers = [800.0, 2000.0]
    ds = ss.sweep(_system, {"cs": dampers}, road=ROAD, speed=10.0, t=T,
                  metrics=["a_w", "tire_load_rms", "travel_rms", "travel_peak"], progress=False)
    assert ds["tire_load_rms"].dims == ("cs",)  # one output per role: no location dimension
    dt = T[1] - T[0]
    start = math.ceil(iso2631.settling_time("Wk") / dt - 1e-9)
    for i, c in enumerate(dampers):
        resp = ss.simulate(_system(c), ROAD, speed=10.0, t=T)
        weighted = iso2631.weighted_signal(T, resp.output("acc"), "Wk")
        assert ds["a_w"].values[i] == pytest.approx(np.sqrt(np.mean(weighted[start:] ** 2)), rel=RTOL)
        assert ds["tire_load_rms"].values[i] == pytest.approx(
            np.sqrt(np.mean(resp.output("fz") ** 2)) / ((MS + MU) * G), rel=RTOL)
        assert ds["travel_rms"].values[i] == pytest.approx(np.sqrt(np.mean(resp.output("gap") ** 2)), rel=RTOL)
        assert ds["travel_peak"].values[i] == pytest.approx(np.max(np.abs(resp.output("gap"))), rel=RTOL)
        # the ISO 2631 default output is the declared comfort output
        assert iso2631.evaluate(resp).a_w == iso2631.evaluate(resp, "acc").a_w == ds["a_w"].values[i]
        assert ss.road_holding(resp).output == "fz"
    spec = ss.spectral_response(_system(), ROAD, speed=10.0)
    assert spec.weighted_rms() == spec.weighted_rms("acc")


def test_several_comfort_outputs_at_locations_give_a_location_dimension():
    def build(cs):
        system = _system(cs)
        outputs = dict(system.outputs)
        outputs["acc"] = ss.Output(acceleration={"xs": 1.0}, unit="m/s^2", role=Role.COMFORT, location="front")
        outputs["acc2"] = ss.Output(acceleration={"xs": 2.0}, unit="m/s^2", role=Role.COMFORT, location="rear")
        return system.replace(outputs=outputs)

    ds = ss.sweep(build, {"cs": [1500.0]}, road=ROAD, speed=10.0, metrics=["a_w"], method="spectral",
                  progress=False)
    assert ds["a_w"].dims == ("cs", "axle")
    # acc2 = 2 acc: its weighted r.m.s. is twice as large (linearity)
    assert ds["a_w"].values[0, 1] == pytest.approx(2 * ds["a_w"].values[0, 0], rel=1e-12)
    with pytest.raises(InvalidParameterError, match="declares 2 comfort outputs"):
        iso2631.comfort_output(build(1500.0))


def test_declared_travel_limits_are_checked_by_simulate():
    bump = ss.roads.CosineBump(0.005, 1.0, start=1.0)
    t = np.linspace(0.0, 2.0, 2001)
    free = ss.simulate(_system(), bump, speed=10.0, t=t)
    peak = float(np.max(np.abs(free.output("gap"))))
    with pytest.warns(LinearityWarning, match="gap"):
        ss.simulate(_system(limits=(peak / 2, peak / 2)), bump, speed=10.0, t=t)
    ws = ss.working_space(ss.simulate(_system(limits=(2 * peak, 2 * peak)), bump, speed=10.0, t=t), "gap")
    assert ws.bump.limit == 2 * peak and ws.margin > 0


def test_a_metric_needing_a_role_the_system_lacks_is_refused():
    def build(cs):
        return _system(cs, comfort=None)

    with pytest.raises(InvalidParameterError, match=r"metric 'a_w' reads the output with role 'comfort'"):
        ss.sweep(build, {"cs": [1000.0]}, road=ROAD, speed=10.0, metrics=["a_w"], method="spectral",
                 progress=False)


# ------------------------------------------------------------------ bad declarations
@pytest.mark.parametrize("kwargs, error, message", [
    ({"outputs": {"o": ss.Output(displacement={"x1": 1.0}, role="comfy")}}, InvalidParameterError,
     r"outputs\['o'\]\.role='comfy' is not a signal role; the roles are \["),
    ({"outputs": {"o": ss.Output(displacement={"x1": 1.0}, role=3)}}, ParameterTypeError,
     r"outputs\[.o.\]\.role=3: expected a suspension_ss\.Role"),
    ({"outputs": {"o": ss.Output(displacement={"x1": 1.0}, location="front")}}, InvalidParameterError,
     r"outputs\['o'\] has location='front' but no role: give role= as well"),
    ({"outputs": {"o": ss.Output(displacement={"x1": 1.0}, role=Role.COMFORT, location="front left")}},
     ParameterTypeError, r"location='front left'.*expected None or a name such as 'front'"),
    ({"outputs": {"o": ss.Output(displacement={"x1": 1.0}, role=Role.COMFORT, limits=(1.0, 1.0))}},
     InvalidParameterError, r"outputs\['o'\] has limits=\(1\.0, 1\.0\) but role=.*limits apply to a travel"),
    ({"outputs": {"o": ss.Output(displacement={"x1": 1.0}, role=Role.TRAVEL, limits=0.05)}}, ParameterTypeError,
     r"outputs\['o'\]\.limits=0\.05.*expected \(bump, rebound\)"),
    ({"outputs": {"o": ss.Output(displacement={"x1": 1.0}, role=Role.TRAVEL, limits=(-0.05, None))}},
     InvalidParameterError, r"outputs\['o'\]\.limits \(bump\)"),
    ({"signal_roles": {"nothing": Role.COMFORT}}, InvalidParameterError,
     r"signal_roles names 'nothing', which is not a signal of system"),
    ({"signal_roles": ["x1"]}, ParameterTypeError, r"signal_roles=.*expected a mapping \{signal name: Role\}"),
    ({"signal_roles": {"x1": "heave"}}, InvalidParameterError,
     r"signal_roles\['x1'\]='heave' is not a signal role"),
    ({"outputs": {"o": ss.Output(displacement={"x1": 1.0}, role=Role.TRAVEL)}, "signal_roles": {"o": Role.STROKE}},
     InvalidParameterError, r"signal_roles names 'o', whose role its outputs entry declares: give role="),
    ({"road_inputs": {"r": ss.RoadInput({"x1": 1.0}, role="bumpy")}}, InvalidParameterError,
     r"road_inputs\['r'\]\.role='bumpy' is not a signal role"),
])
def test_bad_role_declarations_are_refused(kwargs, error, message):
    with pytest.raises(error, match=message):
        ss.MechanicalSystem([[1.0]], [[1.0]], **kwargs)


def test_lookups_refuse_unknown_names_and_ambiguous_roles():
    system = ss.HalfCar.mini_baja().system()
    with pytest.raises(InvalidParameterError, match=r"'tyre' is not a signal of .*its outputs are"):
        system.role_of("tyre")
    with pytest.raises(InvalidParameterError, match=r"has 2 outputs with role 'contact_force' .*name one of them"):
        system.output_with_role(Role.CONTACT_FORCE)
    with pytest.raises(InvalidParameterError, match=r"declares no output with role 'actuator'"):
        system.output_with_role(Role.ACTUATOR)
    with pytest.raises(InvalidParameterError, match=r"'nope' is not a signal role"):
        system.outputs_with_role("nope")
    with pytest.raises(InvalidParameterError, match=r"output='tyre' is not an output"):
        system.static_load("tyre")
    # road holding on a half car needs the axle named
    resp = ss.simulate(ss.HalfCar.mini_baja().modal(), ROAD, speed=10.0, t=np.linspace(0, 1, 501))
    with pytest.raises(InvalidParameterError, match=r"name the tire-force output, one of \['tire_force_front'"):
        ss.road_holding(resp)


def test_force_inputs_default_to_the_force_role_and_may_be_actuators():
    system = ss.MechanicalSystem(np.eye(2), [[2.0, -1.0], [-1.0, 1.0]], force_inputs={"u": "x1", "f": "x2"},
                                 signal_roles={"u": Role.ACTUATOR})
    assert system.inputs_with_role(Role.ACTUATOR) == ("u",)
    assert system.inputs_with_role(Role.FORCE) == ("f",)


def test_a_stack_needs_the_same_roles_and_a_mapping_road_input_takes_them():
    with pytest.raises(InvalidParameterError, match=r"models\[1\] has signal roles .*every design of a stack"):
        ss.stack([_system(), _system(comfort=Role.BODY_ACCELERATION)])
    system = ss.MechanicalSystem([[1.0]], [[1.0]], road_inputs={"r": {"stiffness": [1.0], "location": "front"}})
    assert system.role_of("r") == SignalRole(Role.ROAD, "front")
