"""The vehicles' field tables: each parameter declared once drives conversion, to_dict/from_dict, the
scenario schema and the command line.

Reference values: the undamped natural frequencies of a two-degree-of-freedom system
``M = diag(m1, m2)``, ``K = [[k11, k12], [k12, k22]]`` are the roots of
``m1 m2 w^4 - (m1 k22 + m2 k11) w^2 + (k11 k22 - k12^2) = 0`` (Inman, Engineering Vibration,
section 4.1); for the quarter car ``k11 = k_s``, ``k12 = -k_s``, ``k22 = k_s + k_t``; for the half car
on rigid tires ``k11 = k_f + k_r``, ``k12 = k_f a - k_r b``, ``k22 = k_f a^2 + k_r b^2`` (Gillespie,
Fundamentals of Vehicle Dynamics, ch. 5).
"""

import contextlib
import dataclasses
import io
import json
import pickle

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.cli import CAR_OPTIONS, _parser, main
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, UnitError
from suspension_ss.scenarios import spec
from suspension_ss.vehicles import fields as fields_module
from suspension_ss.vehicles.fields import table

# Tolerance: the closed form and the eigen-solver both round at ~1e-16 relative; the quadratic's
# discriminant loses at most a factor b^2 / (b^2 - 4c) < 1e3 for these cars: 1e-12 relative.
RTOL_FREQ = 1e-12

QUARTER = dict(sprung_mass=300.0, unsprung_mass=40.0, suspension_stiffness=2e4, tire_stiffness=2e5)
LINKED = dict(sprung_mass=300.0, unsprung_mass=40.0, shock_stiffness=6e4, tire_stiffness=2e5,
              mount_distance=0.2, arm_length=0.35, shock_angle=0.5, shock_damping=800.0)
HALF = dict(body_mass=200.0, pitch_inertia=150.0, front_distance=1.2, rear_distance=1.0, front_stiffness=10e3,
            rear_stiffness=12e3, front_damping=500.0, rear_damping=600.0)
TIRES = dict(front_unsprung_mass=20.0, rear_unsprung_mass=25.0, front_tire_stiffness=1.5e5,
             rear_tire_stiffness=1.8e5, front_tire_damping=50.0, rear_tire_damping=60.0)
SCHEMA_EXTRAS = {"model", "preset", "tires"}  # the [vehicle] keys that are not car parameters
CLI_GENERIC = {"help", "file", "output", "force", "figures", "report", "json"}  # the modes options that are not the car's


def _closed_form(m1, m2, k11, k12, k22):
    """The two undamped natural frequencies (rad/s) of the 2-DOF system, ascending."""
    b = (m1 * k22 + m2 * k11) / (m1 * m2)
    c = (k11 * k22 - k12**2) / (m1 * m2)
    disc = np.sqrt(b * b - 4 * c)
    return np.sqrt([(b - disc) / 2, (b + disc) / 2])


def _quarter_frequencies(car):
    ks, kt = car.suspension_stiffness, car.tire_stiffness
    return _closed_form(car.sprung_mass, car.unsprung_mass, ks, -ks, ks + kt)


def _half_frequencies(car):
    kf, kr, a, b = car.front_stiffness, car.rear_stiffness, car.front_distance, car.rear_distance
    return _closed_form(car.body_mass, car.pitch_inertia, kf + kr, kf * a - kr * b, kf * a * a + kr * b * b)


# ------------------------------------------------------------------ the tables
@pytest.mark.parametrize("cls", [ss.QuarterCar, ss.HalfCar])
def test_the_table_is_the_dataclass(cls):
    init = [f.name for f in dataclasses.fields(cls) if f.init]
    assert [f.name for f in table(cls)] == init  # every constructor argument declared in the table
    for f in table(cls):
        assert f.kind in fields_module.KINDS and f.sign in fields_module.SIGNS
        assert f.description
        if f.kind == "quantity":
            assert f.unit == ss.units.DIMENSIONS[f.dimension] and f.unit
        default = next(d for d in dataclasses.fields(cls) if d.name == f.name).default
        assert f.required == (default is dataclasses.MISSING)
        assert f.required or f.default == default


def test_quarter_car_parameters_are_its_fields_and_the_linkage():
    names = [f.name for f in ss.QuarterCar.parameter_fields()]
    assert "linkage" not in names
    assert names == [f.name for f in table(ss.QuarterCar) if f.name != "linkage"] + [
        f.name for f in table(ss.Linkage)]


@pytest.mark.parametrize("model, cls", [("quarter_car", ss.QuarterCar), ("half_car", ss.HalfCar)])
def test_scenario_schema_lists_exactly_the_table(model, cls):
    keys = spec.VEHICLES[model].keys
    assert set(keys) - SCHEMA_EXTRAS == {f.name for f in cls.parameter_fields()}
    for f in cls.parameter_fields():
        key = keys[f.name]
        assert key.dimension == (f.dimension if f.kind == "quantity" else None)
        assert key.kind == {"quantity": "quantity", "number": "number", "ratios": "numbers"}.get(f.kind, "str")
        if f.kind == "choice":
            assert key.choices == f.choices


def _modes_options():
    sub = next(a for a in _parser()._actions if a.dest == "command")
    return {a.dest: a for a in sub.choices["modes"]._actions}


def test_cli_options_list_exactly_the_table():
    options = _modes_options()
    assert set(options) - CLI_GENERIC == {f.name for f in ss.QuarterCar.parameter_fields()}
    for f in ss.QuarterCar.parameter_fields():
        assert f.option in options[f.name].option_strings
        if f.kind == "quantity":
            assert f.unit in options[f.name].help
    assert set(CAR_OPTIONS) == {f.name for f in ss.QuarterCar.parameter_fields()} - {"zeta"}


def _cli_frequencies(argv):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["modes", *argv, "--json"]) == 0
    scalars = json.loads(out.getvalue())["scalars"]
    return np.array([scalars[f"mode_{i}_undamped_natural_frequency_rad_s"]["value"] for i in (1, 2)])


def test_cli_modes_gives_the_python_api_and_the_closed_form():
    argv = ["--sprung-mass", "300 kg", "--unsprung-mass", "40 kg", "--suspension-stiffness", "20 kN/m",
            "--tire-stiffness", "200000", "--wheel-radius", "0.3 m", "--name", "cli car"]
    got = _cli_frequencies(argv)
    car = ss.QuarterCar(300, 40, 2e4, 2e5)
    np.testing.assert_allclose(got, car.modal().natural_frequencies, rtol=RTOL_FREQ)
    np.testing.assert_allclose(got, _quarter_frequencies(car), rtol=RTOL_FREQ)
    # the linkage options: the wheel rate is the shock's times (l1/l2)^2 cos^2(theta) (virtual work)
    argv = ["--sprung-mass", "300 kg", "--unsprung-mass", "40 kg", "--tire-stiffness", "200 kN/m",
            "--shock-stiffness", "60 kN/m", "--mount-distance", "20 cm", "--arm-length", "0.35",
            "--shock-angle", "30 deg"]
    car = ss.QuarterCar(300, 40, 6e4 * (0.2 / 0.35 * np.cos(np.radians(30))) ** 2, 2e5)
    np.testing.assert_allclose(_cli_frequencies(argv), _quarter_frequencies(car), rtol=RTOL_FREQ)


# ------------------------------------------------------------- to_dict / from_dict
@pytest.mark.parametrize("car", [
    ss.QuarterCar("5.4 slug", "0.3 slug", "60 lbf/in", "75 lbf/in", "1200 N*s/m", zeta=(0.3, 0.1),
                  wheel_radius="12 in", name="units"),
    ss.QuarterCar.from_linkage(**LINKED, convention="paper", zeta=0.2),
    ss.QuarterCar.mini_baja(),
    ss.HalfCar(**HALF),
    ss.HalfCar(**HALF, **TIRES, seat_position="-10 cm", force_position=0.5, front_motion_ratio=0.6,
               reference_speed="50 km/h", zeta=(0.3, 0.3, 0.1, 0.1)),
    ss.HalfCar.mini_baja(),
    ss.HalfCar.mini_baja(tires=False),
], ids=["quarter-units", "quarter-linkage", "quarter-baja", "half", "half-tires", "half-baja", "half-rigid"])
def test_to_dict_round_trips_with_si_units(car):
    data = car.to_dict()
    assert data["model"] == type(car).model_key and data["name"] == car.name
    json.dumps(data)  # serialisable
    assert type(car).from_dict(data) == car
    assert type(car).from_dict(json.loads(json.dumps(data))) == car  # zeta as a list
    by_name = {f.name: f for f in type(car).parameter_fields()}
    for key, value in data.items():
        if key == "model":
            continue
        f = by_name[key]
        if f.kind == "quantity":
            number, unit = value.split(" ", 1)
            assert unit == f.unit
            linkage = getattr(car, "linkage", None)
            owner = linkage if linkage is not None and key in {g.name for g in table(ss.Linkage)} else car
            stored = getattr(owner, key)
            assert float(number) == stored  # repr of the SI float: exact
            assert ss.to_si(value, f.dimension, key) == stored


def test_from_dict_refuses_unknown_and_missing_keys():
    with pytest.raises(InvalidParameterError, match="wheel_base=.*not a QuarterCar parameter"):
        ss.QuarterCar.from_dict({**QUARTER, "wheel_base": 1.0})
    with pytest.raises(InvalidParameterError, match="sprung_massx=.*not a HalfCar parameter"):
        ss.HalfCar.from_dict({**HALF, "sprung_massx": 1.0})
    with pytest.raises(InvalidParameterError, match="^pitch_inertia is missing: HalfCar.from_dict needs"):
        ss.HalfCar.from_dict({k: v for k, v in HALF.items() if k != "pitch_inertia"})
    with pytest.raises(InvalidParameterError, match="^tire_stiffness is missing"):
        ss.QuarterCar.from_dict({k: v for k, v in QUARTER.items() if k != "tire_stiffness"})


# ---------------------------------------------------------- replace and pickle
@pytest.mark.parametrize("change", [{"sprung_mass": "350 kg"}, {"tire_stiffness": 2.5e5, "zeta": 0.2},
                                    {"suspension_damping": 900.0, "name": "b"}])
def test_quarter_car_dataclasses_replace_is_a_fresh_construction(change):
    car = ss.QuarterCar(**QUARTER)
    replaced = dataclasses.replace(car, **change)
    fresh = ss.QuarterCar(**(QUARTER | change))
    assert replaced == fresh
    for attr in ("mass", "stiffness", "damping", "road_stiffness", "road_damping"):
        np.testing.assert_array_equal(getattr(replaced.system(), attr), getattr(fresh.system(), attr))
    np.testing.assert_allclose(replaced.system().modal().natural_frequencies, _quarter_frequencies(fresh),
                               rtol=RTOL_FREQ)


@pytest.mark.parametrize("change", [{"pitch_inertia": "80 kg*m**2"}, {"front_stiffness": 11e3, "rear_damping": 0.0},
                                    {"body_mass": 250.0, "zeta": (0.2, 0.3)}])
def test_half_car_dataclasses_replace_is_a_fresh_construction(change):
    car = ss.HalfCar(**HALF)
    replaced = dataclasses.replace(car, **change)
    fresh = ss.HalfCar(**(HALF | change))
    assert replaced == fresh
    for attr in ("mass", "stiffness", "damping", "road_stiffness", "road_damping"):
        np.testing.assert_array_equal(getattr(replaced.system(), attr), getattr(fresh.system(), attr))
    np.testing.assert_allclose(replaced.system().modal().natural_frequencies, _half_frequencies(fresh),
                               rtol=RTOL_FREQ)
    # a new distance changes the wheelbase: car.replace recomputes it (dataclasses.replace keeps the old L)
    moved = car.replace(front_distance=1.3)
    assert moved == ss.HalfCar(**(HALF | {"front_distance": 1.3})) and moved.wheelbase == pytest.approx(2.3)


@pytest.mark.parametrize("car", [ss.QuarterCar(**QUARTER, zeta=(0.3, 0.1)), ss.QuarterCar.from_linkage(**LINKED),
                                 ss.HalfCar(**HALF, **TIRES, force_position=0.2)], ids=["quarter", "linkage", "half"])
def test_cars_pickle(car):
    restored = pickle.loads(pickle.dumps(car))
    assert restored == car
    np.testing.assert_array_equal(restored.system().stiffness, car.system().stiffness)


# ------------------------------------------------------------- bad values
def _bad_values(f):
    """(value, error) pairs each field must refuse with an error naming it."""
    if f.kind == "quantity":
        wrong = "3 s" if f.dimension != "time" else "3 kg"
        out = [(wrong, UnitError), (1j, ParameterTypeError), ("fast", UnitError)]
        if f.sign != "any":
            out.append((-1.0, InvalidParameterError))
        if f.sign == "positive":
            out.append((0.0, InvalidParameterError))
        return out
    if f.kind == "number":
        return [(-1.0, InvalidParameterError), ("3 kg", UnitError)]
    if f.kind == "ratios":
        return [(-0.1, InvalidParameterError), ("x", ParameterTypeError), ((0.1, 0.2, 0.3), InvalidParameterError)]
    if f.kind == "label":
        return [(3, ParameterTypeError)]
    if f.kind == "choice":
        return [("bogus", InvalidParameterError)]
    return []


def _cases():
    for f in ss.QuarterCar.parameter_fields():
        for value, error in _bad_values(f):
            yield pytest.param(ss.QuarterCar, f.name, value, error, id=f"quarter-{f.name}-{value!r}")
    for f in ss.HalfCar.parameter_fields():
        for value, error in _bad_values(f):
            yield pytest.param(ss.HalfCar, f.name, value, error, id=f"half-{f.name}-{value!r}")


@pytest.mark.parametrize("cls, name, value, error", list(_cases()))
def test_bad_value_in_each_field_raises_a_typed_error_naming_it(cls, name, value, error):
    if cls is ss.HalfCar:
        base = HALF | TIRES
    else:
        base = LINKED | {"convention": "virtual_work"} if name in {f.name for f in table(ss.Linkage)} else QUARTER
    if cls is ss.HalfCar and name == "zeta" and isinstance(value, tuple):
        value = (0.1, 0.2, 0.3)  # 3 ratios for 4 modes
    with pytest.raises(error, match=rf"\b{name}\b"):
        cls.from_dict(base | {name: value})


def test_zeta_is_checked_without_an_eigen_solve(monkeypatch):
    import suspension_ss.models.mechanical as mechanical

    def refuse(*args, **kwargs):
        raise AssertionError("an eigen-solve at construction")

    monkeypatch.setattr(mechanical, "modal_analysis", refuse)
    ss.QuarterCar(**QUARTER, zeta=(0.3, 0.1))
    ss.HalfCar(**HALF, **TIRES, zeta=(0.3, 0.3, 0.1, 0.1))
    with pytest.raises(InvalidParameterError, match=r"^zeta has 3 values for 2 modes: give one damping ratio, "
                                                    r"or one per mode"):
        ss.QuarterCar(**QUARTER, zeta=(0.3, 0.1, 0.1))
    with pytest.raises(InvalidParameterError, match=r"^zeta has 2 values for 4 modes"):
        ss.HalfCar(**HALF, **TIRES, zeta=(0.3, 0.1))


def test_a_table_entry_of_unknown_dimension_or_sign_is_refused():
    with pytest.raises(InvalidParameterError, match="dimension='mas'"):
        fields_module.quantity("mas", "a typing mistake in a table")
    with pytest.raises(InvalidParameterError, match="sign='negative'"):
        fields_module.quantity("mass", "a sign that does not exist", sign="negative")
    spec = next(f for f in ss.HalfCar.parameter_fields() if f.name == "pitch_inertia")
    assert (spec.unit, spec.option, spec.required, spec.optional) == ("kg*m**2", "--pitch-inertia", True, False)
