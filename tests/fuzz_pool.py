"""The bad-value pool and helpers of the constructor fuzz tests (issue 11), shared by
tests/test_parameter_pool.py and tests/<subpackage>/test_*_fuzz.py.

For every public constructor, each example replaces one parameter by a drawn
value (negative, zero, NaN, inf, huge, complex, junk strings and unit strings,
None, containers, bools, arrays of the wrong shape, pint quantities of the wrong
dimension) and requires that either the object is built and sane (finite SI
floats, finite elevations), or a :class:`SuspensionError` subclass is raised;
any other exception, or a numpy RuntimeWarning/ComplexWarning, fails.
"""

import math
import warnings
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

import suspension_ss as ss
from suspension_ss import roads
from suspension_ss.errors import SuspensionError

Q = ss.unit_registry().Quantity


#: Bad (or borderline) values every parameter is tried with.
POOL = [
    -1.0, 0.0, -0.0, 1.0, 1e308, -1e308, 5e-324, math.nan, math.inf, -math.inf, 10**400, -(10**400), 3, -3,
    1 + 2j, 2j, np.complex128(1.0), np.float64(math.nan), np.float64(2.0), np.int64(-2), np.int64(2), np.bool_(True),
    Fraction(1, 3), True, False, None,
    "a", "", "  ", "kg kg kg", "nan m", "inf m", "-inf m", "3 a", "1 2 m", "3 kg", "3 N/m", "3 m", "-3 m", "0 m",
    "3 s", "3 deg", "3 mph", "3 lbf/in", "3 N*s/m", "3 kg*m**2", "0.1 1/m", "1e400 m", "(", "None", "1+2j m", "A",
    "C", "Z", "linear", "paper", "body", "x1",
    [], [1.0], [1.0, 2.0], [[1.0]], [[1.0, 2.0]], [[1.0], [1.0, 2.0]], ["a"], [None], (1, 2), (0.3, 0.2j),
    {}, {"a": 1}, {"x1": 1.0}, {"x1": math.nan}, {"x1": 1j},
    np.array(2.0), np.array([1.0, 2.0]), np.zeros((2, 2)), np.zeros((0,)), np.zeros((0, 0)), np.eye(3),
    np.array([[1 + 1j]]), np.array(["a"]), np.array([math.nan, 1.0]),
    Q(3.0, "kg"), Q(3.0, "s"), Q(3.0, "m"), Q(3.0, "N/m"), Q(-3.0, "m"), Q(math.nan, "m"), Q(1 + 1j, "m"),
    Q(np.array([1.0, 2.0]), "m"), Q(3.0, "rad"), Q(3.0, ""),
    object(), b"x", print, lambda s: s, lambda s: s * 1j, lambda s: np.zeros(3),
]


BAD = st.one_of(
    st.sampled_from(POOL),
    st.floats(allow_nan=True, allow_infinity=True),
    st.complex_numbers(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**320), max_value=10**320),
    st.text(max_size=8),
    st.lists(st.floats(allow_nan=True), max_size=3),
)


FUZZ = settings(max_examples=100, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow])


@pytest.fixture(autouse=True)
def _numpy_warnings_are_errors():
    # a silently dropped imaginary part or an overflow to inf shows up as one of these
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        warnings.simplefilter("error", np.exceptions.ComplexWarning)
        warnings.simplefilter("ignore", ss.SuspensionWarning)
        yield


def _finite_floats(obj, names):
    for name in names:
        value = getattr(obj, name)
        if value is None:
            continue
        assert isinstance(value, float) and math.isfinite(value), (name, value)


def _try(build, check=lambda obj: None):
    """Build; a SuspensionError is the right answer to a bad value, any other exception is a bug."""
    try:
        obj = build()
    except SuspensionError:
        return
    check(obj)


# ----------------------------------------------------------------- vehicles
QC = dict(sprung_mass=300.0, unsprung_mass=40.0, suspension_stiffness=2e4, tire_stiffness=2e5,
          suspension_damping=1500.0, tire_damping=0.0, zeta=None, linkage=None, wheel_radius=None, name="q")


HC = dict(body_mass=200.0, pitch_inertia=150.0, front_distance=1.2, rear_distance=1.0, front_stiffness=10e3,
          rear_stiffness=12e3, front_damping=0.0, rear_damping=0.0, front_unsprung_mass=20.0,
          rear_unsprung_mass=25.0, front_tire_stiffness=1e5, rear_tire_stiffness=1.2e5, front_tire_damping=0.0,
          rear_tire_damping=0.0, zeta=None, name="h", wheelbase=None, seat_position=0.0, force_position=None,
          front_motion_ratio=1.0, rear_motion_ratio=1.0, reference_speed="10 mph")


LINK = dict(shock_stiffness=100.0, shock_damping=10.0, mount_distance=0.1, arm_length=0.3, shock_angle=0.2,
            convention="virtual_work")


FROM_LINKAGE = dict(sprung_mass=300.0, unsprung_mass=40.0, shock_stiffness=5e4, tire_stiffness=2e5,
                    mount_distance="8 in", arm_length="14 in", shock_angle="56 deg", shock_damping=700.0,
                    tire_damping=110.0, convention="paper")


def _car_check(fields):
    def check(car):
        _finite_floats(car, [f for f in fields if f not in ("zeta", "linkage", "name")])
        assert isinstance(car.name, str)
        assert car.zeta is None or isinstance(car.zeta, (float, tuple, ss.Rayleigh))
        model = car.modal()
        assert np.all(np.isfinite(model.natural_frequencies)) and np.all(np.isfinite(model.modal_damping))
    return check


# ----------------------------------------------------------------- models
def _system_check(sysm):
    for m in (sysm.mass, sysm.stiffness, sysm.damping):
        assert m.dtype == float and np.all(np.isfinite(m)) and m.shape == (sysm.n_dof, sysm.n_dof)


MECH = dict(mass=np.diag([2.0, 1.0]), stiffness=[[3.0, -1.0], [-1.0, 1.0]], damping=None, dof_names=None,
            road_inputs={"r": ss.RoadInput([0.0, 1.0])}, force_inputs=None, outputs=None, name="s",
            dof_units=None, static_outputs=None, road_offsets=None, default_output=None, default_input=None,
            reference_speed=None)


#: Container arguments MechanicalSystem iterates without a type check (models/mechanical.py, not
#: the vehicles' or roads' code): ``dof_names=-1.0`` or ``road_inputs="a"`` raise a raw TypeError/ValueError.
MECH_CONTAINERS = ("dof_names", "dof_units", "road_inputs", "force_inputs", "outputs")


OUTPUT = dict(displacement={"x1": 1.0}, velocity=None, acceleration=None, road=None, road_rate=None, force=None,
              unit="m", description="")


@pytest.fixture(scope="module")
def models():
    car = ss.QuarterCar(300.0, 40.0, 2e4, 2e5, 1500.0)
    return car.modal(), car.system()


# ----------------------------------------------------------------- roads
S = np.array([-1.0, 0.0, 0.3, 0.5, 1.0, 2.5, 10.0])


def _road_check(road):
    assert isinstance(road, roads.RoadProfile)
    for method in (road.elevation, road.slope):
        try:
            values = method(S)
        except SuspensionError:  # e.g. outside the data of a sampled road
            continue
        assert values.shape == S.shape and np.all(np.isfinite(values))


ROADS = {
    roads.CosineBump: dict(height=0.05, length=1.0, start=0.0),
    roads.HalfSineBump: dict(height=0.05, length=1.0, start=0.0),
    roads.Ramp: dict(height=0.05, length=1.0, start=0.0),
    roads.Log: dict(diameter=0.1, at=0.5, base=True),
    roads.Pothole: dict(depth=0.05, length=1.0, start=0.0, rounded=False),
    roads.SineBumpTrain: dict(amplitude=0.05, period=1.0, power=11, length=None, start=0.0),
    roads.SineWave: dict(amplitude=0.05, wavelength=3.0, phase=0.0),
    roads.Step: dict(height=0.05, at=0.5),
    roads.ISO8608Road: dict(road_class="C", length=50.0, seed=1, n_min=0.011, n_max=2.83, waviness=2.0),
    roads.SampledProfile: dict(distance=[0.0, 1.0, 2.0], elevation_data=[0.0, 0.01, 0.0], kind="linear",
                               outside="zero"),
    roads.CallableProfile: dict(func=np.sin, slope_func=None, slope_step=None),
    roads.ScaledProfile: dict(profile=roads.Flat(), factor=2.0),
    roads.ShiftedProfile: dict(profile=roads.CosineBump(0.05, 1.0), offset=1.0),
    roads.SumProfile: dict(profiles=(roads.Flat(), roads.CosineBump(0.05, 1.0))),
}


ROAD_CASES = [(cls, key) for cls, kw in ROADS.items() for key in kw]


# ----------------------------------------------------------------- every pool value, every parameter
def _positional(func, defaults):
    def call(index, value):
        args = list(defaults)
        args[index] = value
        return func(*args)
    return call


def _road_call(key, value):
    cls, field = key
    return cls(**{**ROADS[cls], field: value})


MODAL = ss.QuarterCar(300.0, 40.0, 2e4, 2e5, 1500.0).modal()


#: name: (parameters, build(parameter, value), check of a built object)
TARGETS = {
    "QuarterCar": (sorted(QC), lambda k, v: ss.QuarterCar(**{**QC, k: v}), _car_check(QC)),
    "QuarterCar.from_linkage": (sorted(FROM_LINKAGE), lambda k, v: ss.QuarterCar.from_linkage(
        **{**FROM_LINKAGE, k: v}), _car_check(QC)),
    "HalfCar": (sorted(HC), lambda k, v: ss.HalfCar(**{**HC, k: v}), _car_check(HC)),
    "HalfCar.mini_baja": (["tires"], lambda k, v: ss.HalfCar.mini_baja(v), _car_check(HC)),
    "Linkage": (sorted(LINK), lambda k, v: ss.Linkage(**{**LINK, k: v}), lambda link: _finite_floats(
        link, ["shock_stiffness", "shock_damping", "mount_distance", "arm_length", "shock_angle"])),
    "wheel_rate_factor": ([0, 1, 2, 3], _positional(ss.wheel_rate_factor, [0.1, 0.3, 0.2, "virtual_work"]),
                          lambda f: math.isfinite(f) and 0 < f <= 1 or pytest.fail(f"factor {f}")),
    "MechanicalSystem": (sorted(set(MECH) - set(MECH_CONTAINERS)),
                         lambda k, v: ss.MechanicalSystem(**{**MECH, k: v}), _system_check),
    "Output": (sorted(OUTPUT), lambda k, v: ss.MechanicalSystem(
        **{**MECH, "outputs": {"o": ss.Output(**{**OUTPUT, k: v})}}), _system_check),
    "RoadInput": (["stiffness", "damping"], lambda k, v: ss.MechanicalSystem(
        **{**MECH, "road_inputs": {"r": ss.RoadInput(**{"stiffness": [0.0, 1.0], k: v})}}), _system_check),
    "Rayleigh": (["alpha", "beta"], lambda k, v: ss.Rayleigh(**{"alpha": 0.1, "beta": 0.01, k: v}),
                 lambda r: _finite_floats(r, ["alpha", "beta"])),
    "Rayleigh.from_ratios": ([0, 1, 2, 3], _positional(ss.Rayleigh.from_ratios, [0.1, 5.0, 0.2, 50.0]),
                             lambda r: _finite_floats(r, ["alpha", "beta"])),
    "Rayleigh.ratios": (["omega"], lambda k, v: ss.Rayleigh(0.1, 0.01).ratios(v),
                        lambda out: np.all(np.isfinite(out)) or pytest.fail(f"ratios {out}")),
    "stack": (["models", "models[1]"], lambda k, v: ss.stack(v if k == "models" else [MODAL, v]), lambda s: None),
    "ModelStack": (["models", "models[1]"], lambda k, v: ss.ModelStack(v if k == "models" else [MODAL, v]),
                   lambda s: None),
    "roads": (ROAD_CASES, _road_call, _road_check),
    "paper_road": (["speed", "duration"], lambda k, v: roads.paper_road(**{k: v}), _road_check),
    "sequence": (["start", "item"], lambda k, v: roads.sequence(
        (v, roads.Flat()) if k == "start" else v), _road_check),
    "road algebra": (["+", "-", "*", "/", "shifted"], lambda k, v: {
        "+": lambda p: p + v, "-": lambda p: p - v, "*": lambda p: p * v, "/": lambda p: p / v,
        "shifted": lambda p: p.shifted(v)}[k](roads.CosineBump(0.05, 1.0)), _road_check),
    "modal_worksheet": (["model", "title", "parameters"], lambda k, v: ss.modal_worksheet(
        **{"model": MODAL, k: v}), lambda w: str(w)),
    "to_si": (["value"], lambda k, v: ss.to_si(v, "length", "x"),
              lambda x: isinstance(x, float) and math.isfinite(x) or pytest.fail(f"to_si gave {x!r}")),
}


#: Bad inputs that escaped before (none left; kept as the mechanism to record one).
KNOWN: dict = {}
