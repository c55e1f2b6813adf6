"""simulate(): closed forms, modal vs full-state, outputs, exceedance, bad input."""

import re
import warnings

import numpy as np
import pytest

from suspension_ss import (
    InvalidParameterError,
    LinearityWarning,
    MechanicalSystem,
    ParameterTypeError,
    RoadInput,
    TimeStepWarning,
    exceedance,
    simulate,
)
from suspension_ss.models.mechanical import Output
from suspension_ss.vehicles.quarter_car import QuarterCar
from suspension_ss.roads import CallableProfile, CosineBump, SineWave, Step, paper_road

from tests.references import MPH  # 1 mph in m/s (exact)
from tests.tolerances import SOLVER_AGREEMENT  # the exact solvers' agreement, budget in tests/tolerances.py

BOTH = ("lsim", "convolution")


def sdof(m=2.0, k=800.0, c=16.0):
    """m x'' + c x' + k x = F + k y + c y' (base excitation through spring and damper)."""
    return MechanicalSystem(
        [[m]], [[k]], [[c]], dof_names=["x"],
        road_inputs={"road": RoadInput({"x": k}, {"x": c})},
        force_inputs={"F": "x"},
        outputs={"base_force": Output(displacement={"x": -k}, velocity={"x": -c}, road={"road": k},
                                      road_rate={"road": c}, unit="N")},
    )


@pytest.mark.parametrize("method", BOTH)
def test_sdof_step_response(method):
    m, k, c, f0 = 2.0, 800.0, 16.0, 5.0
    w = np.sqrt(k / m)
    z = c / (2 * np.sqrt(k * m))
    wd = w * np.sqrt(1 - z**2)
    t = np.linspace(0, 3, 6001)
    # Inman eq. (3.x): unit-step response of an under-damped SDOF
    x = f0 / k * (1 - np.exp(-z * w * t) * (np.cos(wd * t) + z / np.sqrt(1 - z**2) * np.sin(wd * t)))
    resp = simulate(sdof(m, k, c), None, t=t, forces={"F": lambda tt: np.full_like(tt, f0)}, method=method)
    # lsim is exact for a constant input (FOH); the trapezoid rule is O(dt^2):
    # (w dt)^2 / 12 ~ 3e-5 relative for w = 20 rad/s, dt = 5e-4 s
    tol = 1e-10 if method == "lsim" else 3e-5
    np.testing.assert_allclose(resp.output("x"), x, rtol=0, atol=tol * f0 / k)


@pytest.mark.parametrize("method", BOTH)
@pytest.mark.parametrize("c", [16.0, 80.0, 200.0])  # zeta = 0.2, 1 (critical), 2.5 (over-damped)
def test_free_vibration(method, c):
    m, k, x0, v0 = 2.0, 800.0, 0.01, -0.3
    w = np.sqrt(k / m)
    s = c / (2 * m)
    t = np.linspace(0, 2, 2001)
    if s < w:  # x = e^{-st} (x0 cos wd t + (v0 + s x0)/wd sin wd t)
        wd = np.sqrt(w**2 - s**2)
        x = np.exp(-s * t) * (x0 * np.cos(wd * t) + (v0 + s * x0) / wd * np.sin(wd * t))
    elif s == w:  # x = (x0 + (v0 + w x0) t) e^{-wt}
        x = (x0 + (v0 + w * x0) * t) * np.exp(-w * t)
    else:  # x = A e^{l1 t} + B e^{l2 t}
        l1, l2 = -s + np.sqrt(s**2 - w**2), -s - np.sqrt(s**2 - w**2)
        a = (v0 - l2 * x0) / (l1 - l2)
        x = a * np.exp(l1 * t) + (x0 - a) * np.exp(l2 * t)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", TimeStepWarning)  # the over-damped fast pole
        resp = simulate(sdof(m, k, c), None, t=t, x0=[x0], v0=[v0], method=method)
    # both are exact here: matrix exponential / closed-form free response
    np.testing.assert_allclose(resp.output("x"), x, rtol=0, atol=1e-12)
    assert resp.output("x")[0] == pytest.approx(x0)


@pytest.mark.parametrize("method", BOTH)
def test_undamped_harmonic_force_from_rest(method):
    m, k, f0, om = 1.0, 100.0, 2.0, 4.0
    w = np.sqrt(k / m)
    t = np.linspace(0, 4, 8001)
    # x = F0/(k - m W^2) (sin Wt - (W/w) sin wt): steady state plus the free vibration that starts from rest
    x = f0 / (k - m * om**2) * (np.sin(om * t) - om / w * np.sin(w * t))
    sysm = MechanicalSystem([[m]], [[k]], force_inputs={"F": "x"}, dof_names=["x"])
    resp = simulate(sysm, None, t=t, forces={"F": f0 * np.sin(om * t)}, method=method)
    # FOH / trapezoid errors O((w dt)^2) with w dt = 5e-3: < 1e-5 of the amplitude
    np.testing.assert_allclose(resp.output("x"), x, rtol=0, atol=1e-5 * abs(x).max())


@pytest.mark.parametrize("method", BOTH)
def test_damped_base_excitation_steady_state(method):
    m, k, c = 2.0, 800.0, 16.0
    amp, wavelength, speed = 0.01, 2.0, 2.0
    om = 2 * np.pi * speed / wavelength  # road frequency seen by the tire
    t = np.linspace(0, 12, 12001)
    resp = simulate(sdof(m, k, c), SineWave(amp, wavelength), speed=speed, t=t, method=method)
    # steady state: X = H(jW) Y with H = (k + jcW)/(k - mW^2 + jcW); y = Y sin(Wt)
    h = (k + 1j * c * om) / (k - m * om**2 + 1j * c * om)
    x_ss = amp * np.imag(h * np.exp(1j * om * t))
    # base force = m x'' = -m W^2 x in steady state: needs the exact road rate (c y')
    f_ss = -m * om**2 * x_ss
    late = t > 8  # transient e^{-zeta w t} = e^{-4 * 8} negligible
    # second-order errors: lsim interpolates the road linearly, relative error ~ (W dt)^2 / 12;
    # the trapezoid rule errs by ~ (w dt)^2 / 12 with w = 20 rad/s, the kernel's frequency
    rate = om if method == "lsim" else np.sqrt(k / m)
    rel = (rate * 1e-3) ** 2 / 6  # twice the leading term
    np.testing.assert_allclose(resp.output("x")[late], x_ss[late], rtol=0, atol=rel * abs(x_ss).max())
    # the force is k (y - x) + c (y' - x'), a difference of terms ~ k |X|: its error is k times x's
    np.testing.assert_allclose(resp.output("base_force")[late], f_ss[late], rtol=0,
                               atol=rel * k * abs(x_ss).max())
    np.testing.assert_allclose(resp.output("road_elevation"), amp * np.sin(om * t), atol=1e-15)


def test_modal_blocks_match_full_state_with_equivalent_damping():
    car = QuarterCar.mini_baja()
    modal = car.modal()
    t = np.linspace(0, 2, 2001)
    a = simulate(modal, paper_road(), speed="10 mph", t=t)
    b = simulate(modal.full_state_system(), paper_road(), speed="10 mph", t=t)
    assert a.output_labels == b.output_labels
    for name in a.output_labels:
        ya, yb = a.output(name), b.output(name)
        # the same linear system in two realisations: only round-off differs
        assert np.max(np.abs(ya - yb)) <= SOLVER_AGREEMENT * np.max(np.abs(ya)), name


def test_outputs_named_and_pandas():
    car = QuarterCar.mini_baja()
    t = np.linspace(0, 2, 2001)
    resp = simulate(car.modal(), paper_road(), speed=10 * MPH, t=t)
    for name in ("body", "wheel", "stroke", "tire_deflection", "body_accel", "tire_force", "road_elevation"):
        assert name in resp.output_labels
    df = resp.to_pandas()
    assert {"time", "road", "road_rate", "body", "tire_force", "road_elevation", "r1", "w2"} <= set(df.columns)
    # the shock's length change along its axis: (l1/l2) cos(theta) (body - wheel), the paper's 8/14 and 56 deg
    shock_ratio = 8 / 14 * np.cos(np.radians(56.0))
    np.testing.assert_allclose(df["stroke"], shock_ratio * (resp.outputs["body"] - resp.outputs["wheel"]),
                               rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(df["tire_deflection"], df["road_elevation"] - df["wheel"], atol=1e-15)
    # tire force = k_t (y - x_w) + c_t (y' - x_w'), with the exact road rate
    kt, ct_ = car.tire_stiffness, car.tire_damping
    ydot = paper_road().slope(10 * MPH * t) * 10 * MPH
    expected = kt * (df["road_elevation"] - df["wheel"]) + ct_ * (ydot - df["wheel_vel"])
    np.testing.assert_allclose(df["tire_force"], expected, rtol=0, atol=1e-9 * abs(expected).max())
    np.testing.assert_allclose(df["road_rate"], ydot)
    assert resp.speed == pytest.approx(10 * MPH)
    np.testing.assert_allclose(resp.distance, 10 * MPH * t)
    value, _ = resp.peak("body")
    assert abs(value) == pytest.approx(np.max(np.abs(df["body"])))


def test_pint_quantities_accepted():
    from suspension_ss.units import unit_registry

    ureg = unit_registry()
    car = QuarterCar.mini_baja()
    t = np.linspace(0, 1, 1001)
    a = simulate(car.modal(), paper_road(), speed=10 * ureg.mph, t=t * ureg.s)
    b = simulate(car.modal(), paper_road(), speed="16.09344 km/h", t=t)
    # the speed differs in its last digits only (mph vs km/h conversion)
    np.testing.assert_allclose(a.output("body"), b.output("body"), rtol=0, atol=1e-12 * 0.1)


def test_step_kerb_starts_consistently():
    # a kerb at s = 0: y(0) = h already; no impulse from the road-rate Dirac
    car = QuarterCar.mini_baja()
    t = np.linspace(0, 3, 3001)
    a = simulate(car.modal(), Step(0.05), speed=5.0, t=t)
    b = simulate(car.modal(), Step(0.05), speed=5.0, t=t, method="convolution")
    # both settle at the road height (static gain 1); the road is constant under FOH from t = 0, so the
    # recursion and the exact convolution agree to round-off
    assert a.output("body")[-1] == pytest.approx(0.05, rel=1e-3)
    np.testing.assert_allclose(a.output("wheel"), b.output("wheel"), atol=SOLVER_AGREEMENT * 0.05)


def test_exceedance_intervals():
    car = QuarterCar.mini_baja()
    t = np.linspace(0, 2, 2001)
    resp = simulate(car.modal(), paper_road(), speed="10 mph", t=t)
    stroke = resp.output("stroke")
    lim = 0.5 * stroke.max()
    ex = exceedance(resp, "stroke", lim)
    assert ex.exceeded and ex.excess == pytest.approx(stroke.max() - lim)
    above = t[stroke > lim]
    assert ex.first_time == pytest.approx(above[0], abs=1e-3)
    assert ex.duration == pytest.approx(np.count_nonzero(stroke > lim) * 1e-3, abs=len(ex.intervals) * 2e-3)
    ex2 = exceedance(resp, "stroke", "10 ft")
    assert not ex2.exceeded and ex2.intervals == ()
    low = exceedance(resp, "stroke", 0.5 * stroke.min(), upper=False)
    assert low.peak == pytest.approx(stroke.min())


def test_time_step_warning():
    car = QuarterCar.mini_baja()
    # the paper's 0.04 s step is coarser than 1/(10 * 11.934 Hz) = 8.38 ms
    with pytest.warns(TimeStepWarning) as record:
        simulate(car.modal(), paper_road(), speed="10 mph", t=np.arange(0, 2.0001, 0.04))
    messages = [str(w.message) for w in record]
    assert any(re.search(r"dt=0.04 s.*11.93 Hz.*dt <= 1/\(10 f_max\) = 0.008379", m) for m in messages)
    # and in distance: 0.04 s x 4.470 m/s = 0.1788 m against the sin^11 bumps' 1.363 m (twice their
    # width at half height, 2 * 3.048 * (1 - (2/pi) asin(2^(-1/11)))): 1 - sinc^2(0.1312) = 6 %
    width = 2 * 3.048 * (1 - 2 / np.pi * np.arcsin(0.5 ** (1 / 11)))
    assert width == pytest.approx(1.3633, abs=1e-4)
    assert any(re.search(r"moves the tire 0.1788 m per step.*\(1.363 m\).*6 % off", m) for m in messages)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        simulate(car.modal(), paper_road(), speed="10 mph", t=np.linspace(0, 1, 201))


def test_bad_input():
    car = QuarterCar.mini_baja()
    modal = car.modal()
    t = np.linspace(0, 1, 1001)
    road = paper_road()
    with pytest.raises(InvalidParameterError, match="returned elevation nan"):
        simulate(modal, lambda s: np.where(s > 1, np.nan, 0.0), speed=5.0, t=t)
    with pytest.raises(InvalidParameterError, match="shape \\(2,\\) for distances of shape \\(1001,\\)"):
        simulate(modal, lambda s: np.zeros(2), speed=5.0, t=t)
    for speed in (0.0, -1.0, "-10 mph"):
        with pytest.raises(InvalidParameterError, match="speed=.*positive"):
            simulate(modal, road, speed=speed, t=t)
    with pytest.raises(InvalidParameterError, match="speed=None"):
        simulate(modal, road, t=t)
    with pytest.raises(InvalidParameterError, match="t has shape \\(0,\\)"):
        simulate(modal, road, speed=5.0, t=[])
    with pytest.raises(InvalidParameterError, match="t must be strictly increasing"):
        simulate(modal, road, speed=5.0, t=t[::-1])
    with pytest.raises(InvalidParameterError, match="not uniformly spaced.*linspace"):
        simulate(modal, road, speed=5.0, t=np.r_[0.0, 0.001, 0.003])
    with pytest.raises(InvalidParameterError, match="x0 has shape \\(3,\\).*expected 2"):
        simulate(modal, road, speed=5.0, t=t, x0=[0, 0, 0])
    with pytest.raises(InvalidParameterError, match="v0 has shape \\(1,\\)"):
        simulate(modal, road, speed=5.0, t=t, v0=[0.1], method="convolution")
    with pytest.raises(TypeError, match="order"):  # the exact convolution has no quadrature order
        simulate(modal, road, speed=5.0, t=t, method="convolution", order=3)
    with pytest.raises(InvalidParameterError, match="method='euler'"):
        simulate(modal, road, speed=5.0, t=t, method="euler")
    with pytest.raises(ParameterTypeError, match="car.modal\\(\\)|model.modal\\(\\)"):
        simulate(car, road, speed=5.0, t=t)
    with pytest.raises(ParameterTypeError, match="road=3"):
        simulate(modal, 3, speed=5.0, t=t)
    with pytest.raises(InvalidParameterError, match="not a force input"):
        simulate(modal, road, speed=5.0, t=t, forces={"F": np.zeros(1001)})
    with pytest.raises(InvalidParameterError, match="forces\\['F'\\] has shape \\(3,\\)"):
        simulate(sdof(), None, t=t, forces={"F": np.zeros(3)})
    with pytest.raises(InvalidParameterError, match="not proportionally damped.*'lsim'"):
        simulate(car.system(), road, speed=5.0, t=t, method="convolution")
    with pytest.raises(InvalidParameterError, match="road names the inputs \\['front'\\]"):
        simulate(modal, {"front": road}, speed=5.0, t=t)


def test_mapping_road_and_callable_profile():
    car = QuarterCar.mini_baja()
    t = np.linspace(0, 1, 1001)
    bump = CosineBump(0.05, 1.0, start=1.0)
    a = simulate(car.modal(), {"road": bump}, speed=4.0, t=t)
    b = simulate(car.modal(), CallableProfile(bump.elevation, bump.slope), speed=4.0, t=t)
    np.testing.assert_array_equal(a.output("tire_force"), b.output("tire_force"))


@pytest.mark.parametrize("method", BOTH)
def test_random_road_mean_square_matches_frequency_domain(method):
    # an ISO 8608 road is a sum of harmonics A_k cos(2 pi n_k s + phi_k): in steady state the
    # mean square of an output over one period is exactly sum |H(j 2 pi n_k v)|^2 A_k^2 / 2
    from suspension_ss.roads import ISO8608Road

    car = QuarterCar.mini_baja()
    modal = car.modal()
    road = ISO8608Road("C", length=50, seed=7, n_max=1.0)
    v = 10.0
    period = 50 / v
    t = np.linspace(0, 3 * period, 7501)  # dt = 2 ms; transients (tau = 1/(zeta w) = 0.23 s) gone after 1 period
    resp = simulate(modal, road, speed=v, t=t, method=method)
    sys = modal.state_space()
    a, b, c, d = (np.asarray(m) for m in (sys.A, sys.B, sys.C, sys.D))
    late = t >= period
    for name in ("body", "stroke", "body_accel"):
        i = sys.output_labels.index(name)
        w = 2 * np.pi * road.frequencies * v
        h = np.array([c[i] @ np.linalg.solve(1j * wk * np.eye(4) - a, b[:, 0]) + d[i, 0] for wk in w])
        expected = np.sum(np.abs(h) ** 2 * road.amplitudes**2 / 2)
        got = np.mean(resp.output(name)[late][:-1] ** 2)  # two whole periods
        # the mean over whole periods of a periodic signal is spectrally accurate; what remains is
        # the solvers' O(dt^2) error, below (w2 dt)^2 / 12 = 1.9e-3 at the wheel-hop mode w2 = 75 rad/s
        assert got == pytest.approx(expected, rel=2e-3), name


def test_speed_profile():
    # accelerating from 2 m/s at 3 m/s^2: s = 2 t + 1.5 t^2 (trapezoid exact for linear v)
    car = QuarterCar.mini_baja()
    t = np.linspace(0, 2, 2001)
    road = CosineBump(0.05, 2.0, start=3.0)
    speed = lambda tt: 2.0 + 3.0 * tt
    a = simulate(car.modal(), road, speed=speed, t=t)
    b = simulate(car.modal(), road, speed=speed, t=t, method="convolution")
    s = 2 * t + 1.5 * t**2
    np.testing.assert_allclose(a.distance, s, atol=1e-12)
    np.testing.assert_allclose(a.output("road_elevation"), road.elevation(s), atol=1e-12)
    np.testing.assert_allclose(a.inputs[1], road.slope(s) * (2 + 3 * t), atol=1e-12)  # road_rate = slope * v
    # the same sampled road through two exact FOH solvers: round-off apart
    np.testing.assert_allclose(a.output("body"), b.output("body"),
                               atol=SOLVER_AGREEMENT * np.max(np.abs(a.output("body"))))


def test_exceedance_limits_take_the_outputs_unit():
    from suspension_ss.errors import UnitError

    car = QuarterCar.mini_baja()
    resp = simulate(car.modal(), paper_road(), speed="10 mph", t=np.linspace(0, 2, 2001))
    acc = exceedance(resp, "body_accel", "0.3 g0")
    assert acc.limit == pytest.approx(0.3 * 9.80665)
    assert acc.excess == pytest.approx(np.max(resp.output("body_accel")) - 0.3 * 9.80665)
    force = exceedance(resp, "tire_force", "80 lbf")
    assert force.limit == pytest.approx(80 * 4.4482216152605)
    road = exceedance(resp, "road_elevation", "0.25 ft")
    # sin^11 bumps cross 0.25 ft where sin(pi s / P)^11 = 0.25/0.3: twice per positive bump
    assert len(road.intervals) == 2
    with pytest.raises(UnitError, match="limit=3 kg cannot be compared with 'stroke', which is in m"):
        exceedance(resp, "stroke", "3 kg")


@pytest.mark.parametrize("method", BOTH)
def test_accelerations_are_derivatives_of_velocities(method):
    # second way to the accelerations (wheel_accel needs the exact road rate c_t y'/m_u):
    # a central difference of the velocity outputs, error ~ dt^2/6 |x''''| ~ 1e-5 relative here
    car = QuarterCar.mini_baja()
    t = np.linspace(0, 1, 10001)
    resp = simulate(car.modal(), paper_road(), speed="10 mph", t=t, method=method)
    for pos, vel, acc in (("body", "body_vel", "body_accel"), ("wheel", "wheel_vel", "wheel_accel")):
        a = resp.output(acc)
        fd = np.gradient(resp.output(vel), t)[1:-1]
        assert np.max(np.abs(a[1:-1] - fd)) < 1e-4 * np.max(np.abs(a)), acc
        fdx = np.gradient(resp.output(pos), t)[1:-1]
        assert np.max(np.abs(resp.output(vel)[1:-1] - fdx)) < 1e-4 * np.max(np.abs(resp.output(vel))), vel


def test_response_type():
    import control as ct

    from suspension_ss import SimulationResponse

    resp = simulate(QuarterCar.mini_baja().modal(), paper_road(), speed="10 mph", t=np.linspace(0, 1, 201))
    assert isinstance(resp, SimulationResponse) and isinstance(resp, ct.TimeResponseData)
    assert resp.method == "recursive" and resp.dt == pytest.approx(0.005)
    with pytest.raises(InvalidParameterError, match="output='chassis' is not an output"):
        resp.output("chassis")


def test_half_car_two_roads_with_wheelbase_delay():
    from suspension_ss import HalfCar

    car = HalfCar(1200, 1800, 1.2, 1.5, 30000, 32000, 2000, 2200, 40, 45, 2e5, 2e5, 50, 50, zeta=0.3)
    modal = car.modal()
    front, rear = modal.system.road_names
    bump = CosineBump(0.05, 0.5, start=2.0)
    t = np.linspace(0, 2, 2001)
    roads = {front: bump, rear: bump.shifted(2.7)}
    # a 5 cm bump at 10 m/s lifts both tires of this car off the road: said, with when
    with pytest.warns(LinearityWarning) as record:
        a = simulate(modal, roads, speed=10.0, t=t)
    messages = sorted(str(w.message) for w in record)
    assert "'tire_force_front'" in messages[0] and "first at t = 0.2428 s" in messages[0]
    assert "'tire_force_rear'" in messages[1]
    with pytest.warns(LinearityWarning):
        b = simulate(modal, roads, speed=10.0, t=t, method="convolution")
    # the rear tire meets the bump 2.7 m / 10 m/s = 0.27 s after the front (270 samples)
    np.testing.assert_allclose(a.output(f"{rear}_elevation")[270:], a.output(f"{front}_elevation")[:-270], atol=1e-12)
    for name in ("heave", "pitch", "tire_force_front", "tire_force_rear"):
        ya, yb = a.output(name), b.output(name)
        # recursion and exact FOH convolution make the same single assumption: equal to round-off
        assert np.max(np.abs(ya - yb)) < SOLVER_AGREEMENT * np.max(np.abs(ya)), name
    # a road left out of the mapping is flat
    with pytest.warns(LinearityWarning):
        only_front = simulate(modal, {front: bump}, speed=10.0, t=t)
    assert np.all(only_front.output(f"{rear}_elevation") == 0)


def test_bad_input_found_in_review():
    # each of these used to give a deep numpy/pint traceback or, for a complex road, a silently
    # discarded imaginary part
    from suspension_ss import HalfCar, UnitError
    from suspension_ss.units import unit_registry

    modal = QuarterCar.mini_baja().modal()
    t = np.linspace(0, 1, 1001)
    with pytest.raises(UnitError, match="t=.*meter.*expected a time"):
        simulate(modal, paper_road(), speed=5.0, t=unit_registry().Quantity(t, "m"))
    with pytest.raises(ParameterTypeError, match="returned elevation.*complex128.*real"):
        simulate(modal, lambda s: 0.01 * np.exp(1j * s), speed=5.0, t=t)
    with pytest.raises(ParameterTypeError, match="returned elevation.*real"):
        simulate(modal, lambda s: np.full(s.shape, "a"), speed=5.0, t=t)
    with pytest.raises(InvalidParameterError, match=r"speed\(t\) returned shape \(3,\).*vectorised"):
        simulate(modal, paper_road(), speed=lambda tt: [5.0, 5.0, 5.0], t=t)
    # the half car's message shows its own input names, not keys that would be refused (one profile
    # drives both axles through road_offsets; samples of one road cannot be shifted)
    half = HalfCar(250, 180, 1.1, 1.3, 18e3, 20e3, 900, 1000, 20, 22, 150e3, 160e3).modal()
    with pytest.raises(InvalidParameterError, match=r"e.g. \{'road_front': p, 'road_rear': p.shifted"):
        simulate(half, np.zeros(t.size), t=t)


def test_exceedance_of_a_full_state_response():
    # simulate() accepts a MechanicalSystem; exceedance() used to fail on its response
    # (AttributeError: no .system).  Second way to the numbers: the stroke samples themselves.
    car = QuarterCar.mini_baja()
    resp = simulate(car.system(), paper_road(), speed="10 mph", t=np.linspace(0, 2, 2001))
    # the physical dampers' stroke peaks at 0.674 in (the sheet's b - a at 2.1 in): a 0.5 in limit is passed
    stroke = resp.output("stroke")
    ex = exceedance(resp, "stroke", "0.5 in")
    assert ex.limit == pytest.approx(0.5 * 0.0254)
    assert ex.peak == stroke.max() and ex.excess == pytest.approx(stroke.max() - 0.5 * 0.0254)
    # linear interpolation puts each crossing inside the sample interval where the sign changes
    above = np.flatnonzero(stroke > 0.5 * 0.0254)
    assert ex.first_time == pytest.approx(resp.time[above[0]], abs=1e-3)
    assert all(type(a) is float and type(b) is float for a, b in ex.intervals)
    with pytest.raises(ParameterTypeError, match="response=None"):
        exceedance(None, "stroke", 0.05)
    with pytest.raises(ParameterTypeError, match="upper='no'"):
        exceedance(resp, "stroke", 0.05, upper="no")
    with pytest.raises(InvalidParameterError, match="output='chassis' is not an output"):
        exceedance(resp, "chassis", "2 in")
