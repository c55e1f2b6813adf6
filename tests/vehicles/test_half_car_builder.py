"""The HalfCar builder: the Mini-Baja, one vocabulary with the quarter car, forces, Olley, bad input."""

import pickle

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis.fourier import FIGURE4_PERIOD, figure4_forcing
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, UnitError
from suspension_ss.solvers.frequency import ratio_unit

QUARTER = ss.QuarterCar.mini_baja()
BAJA = ss.HalfCar.mini_baja()
RIGID = ss.HalfCar.mini_baja(tires=False)


# ------------------------------------------------------------------ Mini-Baja
def test_mini_baja_front_corner_is_the_quarter_car():
    # one side of the car: its front corner carries exactly the quarter car's sprung mass, rates and tire
    share = BAJA.body_mass * BAJA.rear_distance / BAJA.wheelbase
    assert share == pytest.approx(QUARTER.sprung_mass, rel=1e-14)
    assert BAJA.front_stiffness == pytest.approx(QUARTER.suspension_stiffness, rel=1e-14)
    assert BAJA.front_damping == pytest.approx(QUARTER.suspension_damping, rel=1e-14)
    assert BAJA.front_tire_stiffness == pytest.approx(QUARTER.tire_stiffness, rel=1e-14)
    assert BAJA.front_tire_damping == QUARTER.tire_damping
    assert BAJA.front_unsprung_mass == pytest.approx(QUARTER.unsprung_mass, rel=1e-14)
    assert BAJA.front_motion_ratio == pytest.approx(QUARTER.shock_ratio, rel=1e-15)  # the same shock
    # the front static state is the quarter car's: the same tire load and suspension sag
    assert BAJA.static_tire_loads["front"] == pytest.approx(QUARTER.static_tire_load, rel=1e-14)
    assert BAJA.static_sag()["suspension_front"] == pytest.approx(QUARTER.static_sag()["suspension"], rel=1e-14)
    assert BAJA.static_sag()["tire_front"] == pytest.approx(QUARTER.static_sag()["tire"], rel=1e-14)


def test_mini_baja_assumptions():
    inch, slug = 0.0254, 14.593902937206364
    assert BAJA.wheelbase == pytest.approx(60 * inch, rel=1e-15)
    assert BAJA.rear_distance / BAJA.wheelbase == pytest.approx(0.4, rel=1e-14)  # 40/60 weight split
    assert BAJA.body_mass == pytest.approx(13.5 * slug, rel=1e-14)
    r = np.sqrt(BAJA.pitch_inertia / BAJA.body_mass)
    assert r == pytest.approx(0.4 * BAJA.wheelbase, rel=1e-14)
    assert BAJA.dynamic_index == pytest.approx(0.16 / 0.24, rel=1e-14)  # r^2/(ab) = 0.16 L^2 / (0.6 L 0.4 L)
    assert BAJA.seat_position == pytest.approx(8 * inch)
    assert BAJA.zeta == (0.5, 0.5, 0.15, 0.15) and RIGID.zeta == (0.5, 0.5)
    assert RIGID.system().dof_names == ("heave", "pitch") and not RIGID.with_tires
    assert RIGID.front_stiffness == BAJA.front_stiffness and RIGID.wheelbase == BAJA.wheelbase
    # the rear ride frequency about 10 % above the front's (the rear rate was chosen for it)
    ride = BAJA.ride_frequencies
    assert 1.05 < ride["rear"] / ride["front"] < 1.15
    with pytest.raises(ParameterTypeError, match="tires='no'"):
        ss.HalfCar.mini_baja(tires="no")


def test_mini_baja_body_modes_from_the_ride_rate_model():
    # with tires the two lowest modes are the body's; the body on its ride rates (springs in series)
    # predicts them to the wheel-hop coupling, a few percent here
    hz = BAJA.modal().natural_frequencies_hz
    report = BAJA.olley()
    np.testing.assert_allclose(np.sort([report.bounce_frequency, report.pitch_frequency]), hz[:2], rtol=0.02)
    assert hz[2] > 5 * hz[1]  # wheel hops near 12 and 14 Hz


# --------------------------------------------------------------- vocabulary
def test_one_vocabulary_across_vehicles():
    quarter = set(QUARTER.system().output_names)
    assert {"body", "wheel", "stroke", "suspension_travel", "tire_deflection", "tire_force", "body_accel"} <= quarter
    half = set(BAJA.system().output_names)
    for name in ("stroke", "suspension_travel", "tire_deflection", "tire_force", "body_accel", "body"):
        assert {f"{name}_front", f"{name}_rear"} <= half, name
    assert {"heave", "pitch", "body_accel_seat", "body_seat"} <= half
    assert not {n for n in half if n.startswith("travel_")}  # the old names are gone
    rigid = set(RIGID.system().output_names)
    assert {"stroke_front", "suspension_travel_rear", "body_accel_seat"} <= rigid
    assert not {n for n in rigid if n.startswith("tire_")}
    assert (QUARTER.system().default_output, QUARTER.system().default_input) == ("body", "road")
    assert (BAJA.system().default_output, BAJA.system().default_input) == ("heave", "road")
    assert BAJA.system().output_unit("pitch") == "rad"
    assert BAJA.system().output_unit("body_accel_seat") == "m/s^2"


def test_corner_outputs_are_the_body_points():
    # outputs checked against their definitions on a simulated motion: body over each axle, seat, stroke
    t = np.linspace(0.0, 1.5, 1501)
    resp = ss.simulate(BAJA.system(), ss.roads.CosineBump(0.02, 0.5), speed=5.0, t=t)
    z, th = resp.output("heave"), resp.output("pitch")
    a, b, x = BAJA.front_distance, BAJA.rear_distance, BAJA.seat_position
    tol = 1e-12 * np.max(np.abs(z))
    np.testing.assert_allclose(resp.output("body_front"), z + a * th, rtol=0, atol=tol)
    np.testing.assert_allclose(resp.output("body_rear"), z - b * th, rtol=0, atol=tol)
    np.testing.assert_allclose(resp.output("body_seat"), z + x * th, rtol=0, atol=tol)
    acc = resp.output("heave_accel") + x * resp.output("pitch_accel")
    np.testing.assert_allclose(resp.output("body_accel_seat"), acc, rtol=0, atol=1e-12 * np.max(np.abs(acc)))
    wf = resp.output("wheel_front")
    # the shock's length change: (8/14) cos 56 deg (body - wheel), the quarter car's shock ratio
    np.testing.assert_allclose(resp.output("stroke_front"), 8 / 14 * np.cos(np.radians(56.0)) * (z + a * th - wf),
                               rtol=0, atol=tol)
    np.testing.assert_allclose(resp.output("suspension_travel_front"), z + a * th - wf, rtol=0, atol=tol)
    np.testing.assert_allclose(resp.output("stroke_rear"), resp.output("suspension_travel_rear"), rtol=0, atol=tol)


# ------------------------------------------------------------------ forces
def test_force_inputs_static_gains():
    # the body on its springs: K [z, theta] = [F, M] with K = [[kf + kr, kf a - kr b], [., kf a^2 + kr b^2]]
    a, b, kf, kr = 1.2, 1.0, 10e3, 15e3
    car = ss.HalfCar(200, 150, a, b, kf, kr, 500, 600, force_position=0.4).system()
    k = np.array([[kf + kr, kf * a - kr * b], [kf * a - kr * b, kf * a * a + kr * b * b]])
    assert car.force_names == ("heave_force", "pitch_moment", "point_force")
    for name, load in (("heave_force", [1.0, 0.0]), ("pitch_moment", [0.0, 1.0]), ("point_force", [1.0, 0.4])):
        static = np.linalg.solve(k, load)
        got = [ss.transmissibility(car, 0.0, out, name).real for out in ("heave", "pitch")]
        np.testing.assert_allclose(got, static, rtol=1e-12)
    # a force at x is a heave force and a moment x times it, at every frequency
    f = np.linspace(0.0, 10.0, 51)
    point = ss.transmissibility(car, f, "pitch", "point_force")
    parts = ss.transmissibility(car, f, "pitch", "heave_force") + 0.4 * ss.transmissibility(car, f, "pitch",
                                                                                           "pitch_moment")
    np.testing.assert_allclose(point, parts, rtol=1e-12)
    assert ratio_unit(car, "pitch", "pitch_moment") == "rad/N m" and ratio_unit(car, "heave", "heave_force") == "m/N"


def test_figure4_forcing_as_a_heave_force():
    # the paper's periodic F(t) (degree-16 trigonometric polynomial) as a heave force: the steady state
    # by superposition equals a long simulation once the transient has decayed
    model = BAJA.modal()
    t = np.arange(0.0, 12 * FIGURE4_PERIOD, 1e-3)
    late = t > 10 * FIGURE4_PERIOD
    steady = ss.periodic_response(model, figure4_forcing, FIGURE4_PERIOD, t[late], input="heave_force")
    sim = ss.simulate(model, t=t, forces={"heave_force": figure4_forcing}, outputs=["heave", "pitch"])
    for name in ("heave", "pitch"):
        a, b = sim.output(name)[late], steady.outputs[list(steady.output_labels).index(name)]
        # harmonics up to 16 x 2 rad/s, dt = 1 ms: FOH error (32 dt)^2 / 12 ~ 1e-4 of the motion
        assert np.max(np.abs(a - b)) < 1e-3 * np.ptp(b), name


# ------------------------------------------------------------------ Olley
def test_oscillation_centres_are_inf_for_round_off_pitch():
    # the symmetric car with tires: heave and in-phase wheel hop have no pitch (1.4e15 before the fix)
    car = ss.HalfCar(200, 150, 1.0, 1.0, 10e3, 10e3, 0, 0, 20, 20, 150e3, 150e3)
    centres = car.oscillation_centres()
    assert np.isinf(centres[[0, 2]]).all()
    np.testing.assert_allclose(centres[[1, 3]], 0.0, atol=1e-12)  # the pitch modes turn about the centre of mass


def test_olley_report_against_closed_forms():
    # DI = 1: the ends ride apart, each at sqrt(k / m_end), centres over the axles
    a, b, m = 1.1, 1.4, 240.0
    car = ss.HalfCar(m, m * a * b, a, b, 9e3, 14e3)
    rep = car.olley()
    assert rep.dynamic_index == pytest.approx(1.0)
    front = np.sqrt(9e3 / (m * b / (a + b))) / (2 * np.pi)
    rear = np.sqrt(14e3 / (m * a / (a + b))) / (2 * np.pi)
    assert rep.ride_frequencies == {"front": pytest.approx(front, rel=1e-14), "rear": pytest.approx(rear, rel=1e-14)}
    np.testing.assert_allclose(sorted([rep.bounce_frequency, rep.pitch_frequency]), sorted([front, rear]),
                               rtol=1e-12)
    np.testing.assert_allclose(sorted([rep.bounce_centre, rep.pitch_centre]), [-b, a], rtol=1e-10)
    # ride rates: springs in series with the tires
    tires = ss.HalfCar(m, 300, a, b, 9e3, 14e3, 0, 0, 30, 30, 1e5, 1.2e5)
    assert tires.ride_rates["rear"] == pytest.approx(14e3 * 1.2e5 / (14e3 + 1.2e5), rel=1e-15)
    # a soft car, front lower than the rear and DI ~ 1: every check passes; the Mini-Baja is too stiff
    soft = ss.HalfCar(1200, 1200 * 1.2 * 1.4 * 1.05, 1.2, 1.4, 18e3, 20e3)
    assert soft.olley().flat_ride and "[FAIL]" not in str(soft.olley())
    report = BAJA.olley()
    assert not report.flat_ride
    assert [ok for _, ok, _ in report.checks] == [True, True, False]
    assert "bounce mode" in str(report) and "[FAIL] body frequencies below about 1.3 Hz" in str(report)
    # the bounce centre lies outside the wheelbase, the pitch centre inside
    assert report.bounce_centre < -BAJA.rear_distance and -BAJA.rear_distance < report.pitch_centre < BAJA.front_distance
    # a front stiffer than the rear fails the first check
    assert not ss.HalfCar(1200, 2000, 1.2, 1.4, 30e3, 20e3).olley().checks[0][1]


def test_bump_passing_frequency():
    # 10 ft bumps at 10 mph = 14.667 ft/s: 1.4667 Hz
    assert ss.bump_passing_frequency("10 ft", "10 mph") == pytest.approx(44 / 30, rel=1e-12)
    assert ss.bump_passing_frequency(2.0, 8.0) == 4.0
    with pytest.raises(InvalidParameterError, match="wavelength=0"):
        ss.bump_passing_frequency(0.0, 8.0)
    with pytest.raises(UnitError):
        ss.bump_passing_frequency("2 s", 8.0)


# ---------------------------------------------------------------- copies
def test_replace_and_pickle_keep_the_offsets_and_defaults():
    moved = BAJA.replace(front_distance=1.0)
    assert moved.wheelbase == pytest.approx(1.0 + BAJA.rear_distance)
    assert moved.system().road_offsets["road_rear"] == moved.wheelbase
    clone = pickle.loads(pickle.dumps(BAJA))
    assert dict(clone.system().road_offsets) == dict(BAJA.system().road_offsets)
    sysm = pickle.loads(pickle.dumps(BAJA.system()))
    assert (sysm.default_output, sysm.default_input, sysm.reference_speed) == ("heave", "road", BAJA.reference_speed)
    assert dict(sysm.road_offsets) == dict(BAJA.system().road_offsets)
    full = BAJA.modal().full_state_system()  # built by system.replace()
    assert dict(full.road_offsets) == dict(BAJA.system().road_offsets)


# ------------------------------------------------------------- bad input
@pytest.mark.parametrize("kwargs, error, match", [
    ({"seat_position": 2.0}, InvalidParameterError, r"seat_position=2 m is outside the body: .*rear axle \(-1 m\)"),
    ({"seat_position": -1.5}, InvalidParameterError, "seat_position=-1.5 m is outside the body"),
    ({"force_position": 1.3}, InvalidParameterError, "force_position=1.3 m is outside the body"),
    ({"seat_position": "3 s"}, UnitError, "seat_position"),
    ({"wheelbase": 2.5}, InvalidParameterError,
     r"wheelbase=2.5 m disagrees with front_distance \+ rear_distance = 1.2 \+ 1 = 2.2 m"),
    ({"wheelbase": "2.2 m"}, None, None),
    ({"front_unsprung_mass": 20, "front_tire_stiffness": 1e5}, InvalidParameterError,
     r"tires given on the front axle only.*missing \['rear_tire_stiffness', 'rear_unsprung_mass'\]"),
    ({"rear_unsprung_mass": 20, "rear_tire_stiffness": 1e5}, InvalidParameterError, "on the rear axle only"),
    ({"front_unsprung_mass": 20, "rear_unsprung_mass": 20}, InvalidParameterError, "tires given in part"),
    ({"front_motion_ratio": 0.0}, InvalidParameterError, "front_motion_ratio=0"),
    ({"reference_speed": 0.0}, InvalidParameterError, "reference_speed=0"),
])
def test_bad_half_car_input(kwargs, error, match):
    args = dict(body_mass=200, pitch_inertia=150, front_distance=1.2, rear_distance=1.0,
                front_stiffness=10e3, rear_stiffness=12e3, **kwargs)
    if error is None:
        assert ss.HalfCar(**args).wheelbase == pytest.approx(2.2)
        return
    with pytest.raises(error, match=match):
        ss.HalfCar(**args)


def test_bad_road_offsets_and_defaults_of_a_system():
    base = BAJA.system()
    with pytest.raises(InvalidParameterError, match=r"missing: \['road_rear'\]"):
        base.replace(road_offsets={"road_front": 0.0})
    with pytest.raises(InvalidParameterError, match=r"unknown: \['road_middle'\]"):
        base.replace(road_offsets={"road_front": 0.0, "road_rear": 1.0, "road_middle": 2.0})
    with pytest.raises(InvalidParameterError, match=r"road_offsets\['road_rear'\]=inf"):
        base.replace(road_offsets={"road_front": 0.0, "road_rear": np.inf})
    with pytest.raises(ParameterTypeError, match="road_offsets=.*expected a mapping"):
        base.replace(road_offsets=[0.0, 1.0])
    with pytest.raises(UnitError, match="road_offsets"):
        base.replace(road_offsets={"road_front": 0.0, "road_rear": "1 s"})
    assert base.replace(road_offsets={"road_front": "0 in", "road_rear": "60 in"}).road_offsets["road_rear"] == \
        pytest.approx(1.524)
    with pytest.raises(InvalidParameterError, match="default_output='chassis' is not one of the outputs"):
        base.replace(default_output="chassis")
    with pytest.raises(InvalidParameterError, match="default_input='road' is not one of the inputs"):
        base.replace(road_offsets={})  # the single road needs the offsets
    with pytest.raises(ParameterTypeError, match="default_input=3"):
        base.replace(default_input=3)
    with pytest.raises(InvalidParameterError, match="reference_speed=-1"):
        base.replace(reference_speed=-1.0)
