"""Road holding, working space and the linearity check, against closed forms and direct searches."""

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis.ride import LimitExceedance, RoadHolding, WorkingSpace, road_holding, working_space
from suspension_ss.errors import InvalidParameterError, LinearityWarning, ParameterTypeError, UnitError
from suspension_ss.roads.obstacles import HalfSineBump
from suspension_ss.solvers.limits import check_linearity, find_excursions, travel_limits

G = 9.80665
SPEED = 20.0  # m/s
BUMP = HalfSineBump(0.1, 1.0, start=2.0)  # 0.1 m high, 1 m long, at 2 m: throws the Mini-Baja's tire off
T = np.linspace(0.0, 1.0, 2001)  # dt = 0.5 ms, well inside the 8.4 ms rule


def fake(t, distance=None, **signals):
    """A response of no model carrying the given signals (n_t,) or (n_designs, n_t)."""
    names = list(signals)
    y = np.stack([np.asarray(v, float) for v in signals.values()])
    multi = y.ndim == 3
    resp = ss.SimulationResponse(t, y, None, None, issiso=False, output_labels=names, multi_trace=multi)
    resp.distance = distance
    resp.n_designs = y.shape[1] if multi else None
    return resp


@pytest.fixture(scope="module")
def car():
    return ss.QuarterCar.mini_baja()


@pytest.fixture(scope="module")
def static(car):
    # the tire carries the whole corner: (m_s + m_u) g
    return (car.sprung_mass + car.unsprung_mass) * G


@pytest.fixture(scope="module")
def soft(car):
    return car.replace(zeta=(0.3, 0.1))


def _sim(model, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LinearityWarning)  # lift-off is warned once static_outputs exists
        return ss.simulate(model, BUMP, speed=SPEED, t=T, **kw)


@pytest.fixture(scope="module")
def bump_resp(car):
    return _sim(car.modal())


@pytest.fixture(scope="module")
def stack_resp(car, soft):
    return _sim(ss.stack([car.modal(), soft.modal()]))


# ------------------------------------------------------------------ closed forms
def test_rms_of_a_sine_record():
    # over whole periods, the samples' mean of A^2 sin^2 is A^2/2: rms = A/sqrt(2)
    a, f, n = 0.03, 2.0, 1000
    t = np.arange(n) * (3.0 / f / n)  # three periods, endpoint excluded
    resp = fake(t, stroke=a * np.sin(2 * np.pi * f * t), tire_force=400 * np.sin(2 * np.pi * f * t))
    ws = working_space(resp)
    assert isinstance(ws, WorkingSpace)
    assert ws.rms == pytest.approx(a / np.sqrt(2), rel=1e-12)
    rh = road_holding(resp, static_load=800.0)
    assert rh.rms == pytest.approx(400 / np.sqrt(2), rel=1e-12)
    assert rh.rms_ratio == pytest.approx(400 / np.sqrt(2) / 800, rel=1e-12)
    assert not rh.lifts_off and rh.lift_offs == () and rh.airborne_time == 0.0


def test_lift_off_of_a_cosine_dipping_below_the_static_load():
    # F = A cos(w t) < -L  <=>  w t in (arccos(-L/A), 2 pi - arccos(-L/A)) (+ 2 pi k)
    amp, load, w, v = 1000.0, 600.0, 2 * np.pi, 5.0
    t = np.linspace(0.0, 2.0, 20001)
    resp = fake(t, distance=v * t, tire_force=amp * np.cos(w * t))
    rh = road_holding(resp, static_load=load)
    phi = np.arccos(-load / amp)
    starts = (phi + 2 * np.pi * np.arange(2)) / w
    ends = (2 * np.pi - phi + 2 * np.pi * np.arange(2)) / w
    assert isinstance(rh, RoadHolding) and rh.lifts_off
    assert len(rh.lift_offs) == 2
    # linear interpolation of the crossing errs by O(w dt^2)
    np.testing.assert_allclose([e.start_time for e in rh.lift_offs], starts, atol=1e-7)
    np.testing.assert_allclose([e.end_time for e in rh.lift_offs], ends, atol=1e-7)
    assert rh.airborne_time == pytest.approx(2 * (2 * np.pi - 2 * phi) / w, abs=1e-6)
    # distance = v t for a constant speed
    np.testing.assert_allclose([e.start_distance for e in rh.lift_offs], v * starts, atol=1e-6)
    np.testing.assert_allclose([e.end_distance for e in rh.lift_offs], v * ends, atol=1e-6)
    # the deepest load, -A at w t = pi (a sample: t = 0.5 s)
    assert rh.minimum == pytest.approx(-amp) and rh.minimum_time == pytest.approx(0.5)
    assert rh.minimum_ratio == pytest.approx(-amp / load)
    assert rh.lift_offs[0].excess == pytest.approx(amp - load)


def test_excursions_clipped_to_the_record_and_without_distance():
    t = np.linspace(0.0, 1.0, 11)
    (e,) = find_excursions(t, 1.0 - t, 0.45, below=False)  # past from t = 0 to 0.55
    assert e.start_time == 0.0 and e.end_time == pytest.approx(0.55)
    assert e.start_distance is None and e.end_distance is None
    assert e.duration == pytest.approx(0.55)
    assert find_excursions(t, np.zeros(11), 0.0) == ()  # touching is not passing


def test_working_space_limits_on_a_sine():
    # y = A sin(w t): past the rebound limit r where sin > r/A: w t in (arcsin(r/A), pi - arcsin(r/A))
    amp, w = 0.05, 2 * np.pi
    t = np.linspace(0.0, 1.0, 10001)
    resp = fake(t, distance=3.0 * t, stroke=amp * np.sin(w * t))
    ws = working_space(resp, limits=(0.06, "1.5 in"))
    r = 1.5 * 0.0254
    (e,) = ws.rebound.events
    assert e.start_time == pytest.approx(np.arcsin(r / amp) / w, abs=1e-7)
    assert e.end_time == pytest.approx((np.pi - np.arcsin(r / amp)) / w, abs=1e-7)
    assert ws.rebound.time == pytest.approx((np.pi - 2 * np.arcsin(r / amp)) / w, abs=1e-6)
    assert ws.rebound.margin == pytest.approx(r - amp) and ws.rebound.exceeded
    assert ws.bump.events == () and ws.bump.time == 0.0 and ws.bump.margin == pytest.approx(0.06 - amp)
    assert ws.margin == pytest.approx(r - amp)
    assert ws.exceedance_time == pytest.approx(ws.rebound.time)
    assert ws.range == pytest.approx((-amp, amp))
    assert ws.peak == pytest.approx(amp) and ws.peak_time == pytest.approx(0.25)
    assert set(ws.exceedances) == {"bump", "rebound"} and isinstance(ws.bump, LimitExceedance)
    none = working_space(resp)
    assert none.margin is None and none.exceedances == {} and none.exceedance_time is None


# ------------------------------------------------------------------ the paper's car over a bump
def test_mini_baja_lifts_off_over_a_large_bump(bump_resp, static):
    rh = road_holding(bump_resp, static_load=static)
    f = bump_resp.output("tire_force")
    below = f < -static  # direct search on the output array
    assert below.any() and rh.lifts_off
    first = int(np.argmax(below))
    last = first + int(np.argmin(below[first:])) - 1  # last sample of the first run
    e = rh.lift_offs[0]
    assert T[first - 1] < e.start_time <= T[first]
    assert T[last] <= e.end_time < T[last + 1]
    dt = T[1] - T[0]
    assert abs(rh.airborne_time - below.sum() * dt) <= len(rh.lift_offs) * dt
    assert rh.minimum == pytest.approx(f.min()) and rh.minimum < -static
    assert rh.rms == pytest.approx(np.sqrt(np.mean(f**2)))
    # constant speed: distance = speed * time at each crossing
    for ev in rh.lift_offs:
        assert ev.start_distance == pytest.approx(SPEED * ev.start_time, rel=1e-12)
        assert ev.end_distance == pytest.approx(SPEED * ev.end_time, rel=1e-12)


def test_static_load_from_the_system(bump_resp, car, static):
    statics = getattr(car.system(), "static_outputs", {})
    if "tire_force" not in statics:
        with pytest.raises(InvalidParameterError, match="no static load is known"):
            road_holding(bump_resp)
        pytest.skip("QuarterCar does not set system.static_outputs yet")
    assert statics["tire_force"] == pytest.approx(static, rel=1e-12)
    assert road_holding(bump_resp).lift_offs == road_holding(bump_resp, static_load=static).lift_offs
    with pytest.warns(LinearityWarning, match="tire leaves the ground"):
        ss.simulate(car.modal(), BUMP, speed=SPEED, t=T)


def test_a_two_design_stack_equals_each_design_alone(stack_resp, car, soft, static):
    rh = road_holding(stack_resp, static_load=static)
    # the stroke spans -0.0256 to +0.0195 m (the shock along its axis): limits both sides reach
    ws = working_space(stack_resp, limits=(0.02, 0.015))
    assert rh.rms.shape == (2,) and len(rh.lift_offs) == 2
    for i, design in enumerate((car, soft)):
        one = _sim(design.modal())
        r1 = road_holding(one, static_load=static)
        w1 = working_space(one, limits=(0.02, 0.015))
        for name in ("static_load", "rms", "rms_ratio", "minimum", "minimum_time", "minimum_ratio", "airborne_time"):
            assert getattr(rh, name)[i] == pytest.approx(getattr(r1, name), rel=1e-9, abs=1e-12), name
        assert len(rh.lift_offs[i]) == len(r1.lift_offs)
        for a, b in zip(rh.lift_offs[i], r1.lift_offs):
            assert a.start_time == pytest.approx(b.start_time, abs=1e-9)
            assert a.end_distance == pytest.approx(b.end_distance, abs=1e-8)
        for name in ("rms", "peak", "peak_time", "minimum", "maximum", "margin", "exceedance_time"):
            assert getattr(ws, name)[i] == pytest.approx(getattr(w1, name), rel=1e-9, abs=1e-12), name
        assert len(ws.bump.events[i]) == len(w1.bump.events)
    with pytest.raises(ValueError):  # arrays over designs are read-only
        rh.rms[0] = 0.0


# ------------------------------------------------------------------ linearity warnings
def test_travel_limit_warns_when_and_by_how_much(car, bump_resp):
    ws = working_space(bump_resp, limits=(0.02, None))  # the stroke reaches -0.0256 m
    first = ws.bump.events[0].start_time
    with pytest.warns(LinearityWarning, match=rf"'stroke' passes its bump limit .* first at t = {first:.4g} s "
                                              rf"\(distance {SPEED * first:.4g} m\), by up to "
                                              rf"{-ws.bump.margin:.4g} m"):
        warnings.filterwarnings("ignore", "the tire leaves the ground", LinearityWarning)
        ss.simulate(car.modal(), BUMP, speed=SPEED, t=T, limits={"stroke": (0.02, None)})


def test_lift_off_warns_when_and_by_how_much(bump_resp, stack_resp, static):
    rh = road_holding(bump_resp, static_load=static)
    first = rh.lift_offs[0].start_time
    with pytest.warns(LinearityWarning, match=rf"tire leaves the ground.* first at t = {first:.4g} s.*"
                                              rf"deepest dynamic load is {rh.minimum:.4g} N"):
        messages = check_linearity(bump_resp, static_loads={"tire_force": static})
    assert len(messages) == 1
    with pytest.warns(LinearityWarning, match=r"in 2 of 2 designs \(\[0, 1\]\)"):
        check_linearity(stack_resp, static_loads={"tire_force": [static, static]})


def test_no_warning_within_the_linear_range(car, static):
    resp = ss.simulate(car.modal(), ss.paper_road(), speed="10 mph", t=np.linspace(0, 2, 2001))
    with warnings.catch_warnings():
        warnings.simplefilter("error", LinearityWarning)
        assert check_linearity(resp, {"stroke": ("2 in", "2 in")}, static_loads={"tire_force": static}) == ()
        ss.simulate(car.modal(), ss.paper_road(), speed="10 mph", t=np.linspace(0, 2, 2001),
                    limits={"stroke": ("2 in", "2 in")})


# ------------------------------------------------------------------ bad inputs
def test_bad_limits(bump_resp, car):
    with pytest.raises(InvalidParameterError, match=r"travel limits are positive distances"):
        working_space(bump_resp, limits=(-0.03, 0.04))
    with pytest.raises(InvalidParameterError, match=r"travel limits are positive distances"):
        travel_limits((0.03, 0.0))
    with pytest.raises(InvalidParameterError, match=r"has 1 entries: expected a pair"):
        working_space(bump_resp, limits=(0.03,))
    with pytest.raises(InvalidParameterError, match=r"sets no limit"):
        working_space(bump_resp, limits=(None, None))
    with pytest.raises(ParameterTypeError, match=r"expected a pair \(bump, rebound\)"):
        working_space(bump_resp, limits="2 in")
    with pytest.raises(UnitError, match=r"expected a length"):
        working_space(bump_resp, limits=("2 kg", 0.04))
    with pytest.raises(ParameterTypeError, match=r"expected a mapping \{travel_output"):
        ss.simulate(car.modal(), BUMP, speed=SPEED, t=T, limits=(0.03, 0.04))
    with pytest.raises(InvalidParameterError, match=r"limits names 'stroke', which this response does not have"):
        ss.simulate(car.modal(), BUMP, speed=SPEED, t=T, outputs=["body"], limits={"stroke": (0.03, 0.04)})
    with pytest.raises(InvalidParameterError, match=r"'body_accel', which is in m/s"):
        check_linearity(bump_resp, {"body_accel": (1.0, 1.0)})


def test_bad_outputs_and_static_loads(bump_resp, stack_resp, static):
    with pytest.raises(InvalidParameterError, match=r"output='nope' is not an output"):
        road_holding(bump_resp, "nope", static_load=static)
    with pytest.raises(InvalidParameterError, match=r"output='nope' is not an output"):
        working_space(bump_resp, "nope")
    with pytest.raises(InvalidParameterError, match=r"'tire_force', which is in N"):
        working_space(bump_resp, "tire_force")
    with pytest.raises(InvalidParameterError, match=r"road holding needs a tire-force output"):
        road_holding(bump_resp, "stroke", static_load=static)
    with pytest.raises(InvalidParameterError, match=r"positive weight the tire carries"):
        road_holding(bump_resp, static_load=-static)
    with pytest.raises(InvalidParameterError, match=r"expected a finite"):
        road_holding(bump_resp, static_load=np.nan)
    with pytest.raises(UnitError, match=r"expected a force"):
        road_holding(bump_resp, static_load="800 m")
    with pytest.raises(ParameterTypeError, match=r"expected a number"):
        road_holding(bump_resp, static_load=True)
    with pytest.raises(InvalidParameterError, match=r"one per design \(2\)"):
        road_holding(stack_resp, static_load=[static] * 3)
    with pytest.raises(ParameterTypeError, match=r"expected a SimulationResponse"):
        road_holding(np.zeros(3), static_load=static)
    with pytest.raises(InvalidParameterError, match=r"static_loads names 'stroke'"):
        check_linearity(bump_resp, static_loads={"stroke": 1.0})
    assert road_holding(bump_resp, static_load="183.4 lbf").static_load == pytest.approx(183.4 * 4.4482216152605)


# ------------------------------------------------------------------ static loads carried by the system
def test_static_outputs_of_the_system_drive_the_metrics_and_the_warning(car, static):
    system = car.system().replace(static_outputs={"tire_force": static})
    model = system.modal(car.zeta)
    with pytest.warns(LinearityWarning, match=r"tire leaves the ground: 'tire_force'.*static load of 815.8 N"):
        resp = ss.simulate(model, BUMP, speed=SPEED, t=T)
    auto, given = road_holding(resp), road_holding(resp, static_load=static)
    assert auto.static_load == static and auto.lift_offs == given.lift_offs
    with pytest.warns(LinearityWarning, match=r"in 2 of 2 designs"):
        both = ss.simulate(ss.stack([model, model]), BUMP, speed=SPEED, t=T)
    np.testing.assert_allclose(road_holding(both).airborne_time, [given.airborne_time] * 2, rtol=1e-9)


def test_half_car_axle_outputs():
    car = ss.HalfCar(600, 900, 1.2, 1.4, 20e3, 22e3, 1500, 1500, 40, 40, 200e3, 200e3)
    front = (600 * 1.4 / 2.6 + 40) * G  # body share over the front axle (b/(a+b)) plus its wheel
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LinearityWarning)
        resp = ss.simulate(car.system(), {"road_front": BUMP}, speed=SPEED, t=T,
                           outputs=["tire_force_front", "suspension_travel_rear"])
    f = resp.output("tire_force_front")
    rh = road_holding(resp, "tire_force_front", static_load=front)
    assert rh.rms == pytest.approx(np.sqrt(np.mean(f**2))) and rh.minimum_ratio == pytest.approx(f.min() / front)
    assert rh.lifts_off == bool((f < -front).any())
    ws = working_space(resp, "suspension_travel_rear")
    assert ws.range == pytest.approx((resp.output("suspension_travel_rear").min(), resp.output("suspension_travel_rear").max()))


def test_static_load_messages_speak_of_a_force(bump_resp, static):
    # fixed: a NaN load said "expected a finite dimensionless"; a 0-d array is still one load
    with pytest.raises(InvalidParameterError, match=r"static_load=nan: expected a finite force \(N\)"):
        road_holding(bump_resp, static_load=np.nan)
    with pytest.raises(ParameterTypeError,
                       match=r"static_loads\['tire_force'\]=None: expected a number in N \(a force\)"):
        check_linearity(bump_resp, static_loads={"tire_force": None})
    assert road_holding(bump_resp, static_load=np.array(static)).static_load == static
