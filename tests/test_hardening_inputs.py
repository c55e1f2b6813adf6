"""Issue 11 (hardening): bad inputs raise a typed error naming the parameter, never a silent wrong answer.

Each test drives one defect class through the public API and asserts the
exception type (a :class:`SuspensionError` subclass) and that the message names
the parameter.
"""

import warnings

import numpy as np
import pytest
import suspension_ss as ss

from suspension_ss import (
    HalfCar,
    InvalidParameterError,
    ISO8608Road,
    Linkage,
    MechanicalSystem,
    ParameterTypeError,
    QuarterCar,
    Rayleigh,
    SuspensionError,
    UnitError,
    frequency_response,
    half_car_worksheet,
    modal_frf,
    modal_worksheet,
    to_si,
    transmissibility,
    unit_registry,
    wheel_rate_factor,
)
from suspension_ss.errors import MissingFileError
from suspension_ss.roads import (
    CallableProfile,
    CosineBump,
    Flat,
    Log,
    Pothole,
    SampledProfile,
    ScaledProfile,
    ShiftedProfile,
    SineBumpTrain,
    SineWave,
    SumProfile,
    distance_travelled,
    iso8608_psd,
    iso8608_time_psd,
)

Q = unit_registry().Quantity
QC = dict(sprung_mass=300.0, unsprung_mass=40.0, suspension_stiffness=2e4, tire_stiffness=2e5)
HC = dict(body_mass=200.0, pitch_inertia=150.0, front_distance=1.2, rear_distance=1.0,
          front_stiffness=10e3, rear_stiffness=12e3)


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a ComplexWarning or an overflow RuntimeWarning is the silent-truncation symptom
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


@pytest.fixture(scope="module")
def model():
    return QuarterCar(**QC, suspension_damping=1500.0).modal()


# ---------------------------------------------------------------- 1. complex numbers
@pytest.mark.parametrize("key", sorted(QC) + ["suspension_damping", "tire_damping", "wheel_radius"])
@pytest.mark.parametrize("value", [1 + 2j, np.complex128(300.0), complex(300.0, 0.0)])
def test_quarter_car_refuses_complex_scalars(key, value):
    with pytest.raises(ParameterTypeError, match=key):
        QuarterCar(**{**QC, key: value})


@pytest.mark.parametrize("key", sorted(HC) + ["reference_speed", "front_motion_ratio", "seat_position"])
def test_half_car_refuses_complex_scalars(key):
    with pytest.raises(ParameterTypeError, match=key):
        HalfCar(**{**HC, key: np.complex128(1.0 + 1j)})


def test_quantity_with_complex_magnitude_is_refused():
    with pytest.raises(ParameterTypeError, match="sprung_mass"):
        QuarterCar(**{**QC, "sprung_mass": Q(300 + 1j, "kg")})


@pytest.mark.parametrize("zeta", [0.3 + 1j, np.complex128(0.3), [0.3 + 1j, 0.2], (0.3, 0.2j),
                                  np.array([0.3 + 1j, 0.2]), np.array([0.3, 0.2], complex)])
@pytest.mark.parametrize("car", ["quarter", "half"])
def test_cars_refuse_complex_zeta(car, zeta):
    if car == "half" and np.ndim(zeta):
        zeta = list(zeta) * 2 if len(zeta) == 2 else zeta
        zeta = zeta[:2]
    with pytest.raises(ParameterTypeError, match="zeta"):
        (QuarterCar(**QC, zeta=zeta) if car == "quarter" else HalfCar(**HC, zeta=zeta))


@pytest.mark.parametrize("omega", [np.array([1 + 1j, 2.0]), np.array([1.0, 2.0], complex), [1 + 1j, 2.0],
                                   np.complex128(3.0), Q(np.array([1 + 1j, 2.0]), "rad/s"),
                                   Q(np.array([1.0, 2.0], complex), "Hz")])
def test_frequency_functions_refuse_complex_frequencies(model, omega):
    with pytest.raises(ParameterTypeError, match="omega"):
        frequency_response(model, omega)
    with pytest.raises(ParameterTypeError, match="omega"):
        modal_frf(model, omega)
    with pytest.raises(ParameterTypeError, match="f="):
        transmissibility(model, omega)


def test_mechanical_system_refuses_complex_and_ragged_matrices():
    with pytest.raises(ParameterTypeError, match="mass"):
        MechanicalSystem(np.array([[1.0]], complex), [[1.0]])
    with pytest.raises(ParameterTypeError, match="mass"):
        MechanicalSystem([[1.0], [1.0, 2.0]], [[1.0]])


# ---------------------------------------------------------------- 2. Linkage
@pytest.mark.parametrize("key, value", [
    ("mount_distance", -0.1), ("mount_distance", 0.0), ("arm_length", -0.3), ("arm_length", 0.0),
    ("shock_stiffness", -100.0), ("shock_stiffness", 0.0), ("shock_damping", -10.0),
    ("shock_angle", np.nan), ("mount_distance", np.inf), ("shock_stiffness", 1 + 1j),
    ("convention", None),
])
def test_linkage_refuses_non_physical_values(key, value):
    good = dict(shock_stiffness=100.0, shock_damping=10.0, mount_distance=0.1, arm_length=0.3, shock_angle=0.2)
    with pytest.raises(SuspensionError, match=key):
        Linkage(**{**good, key: value})


def test_negative_mounts_cannot_flip_the_stroke():
    with pytest.raises(InvalidParameterError, match="mount_distance"):
        Linkage(100.0, 10.0, -0.4, -0.3, 0.2)


def test_linkage_converts_units_like_the_cars():
    link = Linkage("100 N/m", "10 N*s/m", "4 in", "1 ft", "10 deg")
    assert link.mount_distance == pytest.approx(0.1016)
    assert link.motion_ratio == pytest.approx(1 / 3)


# ---------------------------------------------------------------- 3. wheel_rate_factor
@pytest.mark.parametrize("args, name", [
    ((0.1, 0.0, 0.2), "arm_length"), ((0.1, -0.3, 0.2), "arm_length"), ((0.0, 0.3, 0.2), "mount_distance"),
    ((0.1 + 1j, 0.3, 0.2), "mount_distance"), (("a", 0.3, 0.2), "mount_distance"),
    ((0.1, 0.3, np.pi / 2), "angle"), ((0.1, 0.3, np.nan), "angle"), ((0.5, 0.3, 0.2), "mount_distance"),
])
def test_wheel_rate_factor_refuses_bad_geometry(args, name):
    with pytest.raises(SuspensionError, match=name):
        wheel_rate_factor(*args)


def test_wheel_rate_factor_still_computes():
    assert wheel_rate_factor(0.1, 0.2, 0.0) == pytest.approx(0.25)
    assert wheel_rate_factor(0.1, 0.2, 0.0, "paper") == pytest.approx(0.5)


# ---------------------------------------------------------------- 4. zeta checked before conversion
@pytest.mark.parametrize("zeta, error", [
    (["a", 0.2], ParameterTypeError), (np.ones((2, 2)), InvalidParameterError), ([[0.1], [0.2]], ParameterTypeError),
    ("0.3", ParameterTypeError), (True, ParameterTypeError), ({}, ParameterTypeError), ([None, 0.1], ParameterTypeError),
    (1e308, InvalidParameterError), ([0.1, 1e308], InvalidParameterError), (np.inf, InvalidParameterError),
    (-0.1, InvalidParameterError), ([0.1, np.nan], InvalidParameterError),
])
def test_car_zeta_is_checked_first(zeta, error):
    with pytest.raises(error, match="zeta"):
        QuarterCar(**QC, zeta=zeta)


def test_large_but_bounded_zeta_still_works():
    car = QuarterCar(**QC, zeta=(50.0, 2.0))
    assert np.all(np.isfinite(car.modal().modal_damping))
    assert car.zeta == (50.0, 2.0)


# ---------------------------------------------------------------- 5. Rayleigh.ratios
@pytest.mark.parametrize("omega", [0.0, [0.0, 1.0], -1.0, [np.nan], np.inf, "a", 1j, [[1.0], [1.0, 2.0]], None])
def test_rayleigh_ratios_refuse_bad_omega(omega):
    with pytest.raises(SuspensionError, match="omega"):
        Rayleigh(0.1, 0.01).ratios(omega)


def test_rayleigh_ratios_overflow_is_refused():
    with pytest.raises(InvalidParameterError, match="omega"):
        Rayleigh(0.0, 1e30).ratios(1e300)


def test_rayleigh_ratios_still_compute():
    assert Rayleigh(2.0, 0.0).ratios([1.0, 2.0]) == pytest.approx([1.0, 0.5])


# ---------------------------------------------------------------- 6. ISO8608Road
@pytest.mark.parametrize("kwargs, name", [
    (dict(waviness=-50), "waviness"), (dict(waviness=0), "waviness"), (dict(waviness=6), "waviness"),
    (dict(waviness="2 m"), "waviness"), (dict(waviness=np.nan), "waviness"), (dict(seed=-1), "seed"),
    (dict(seed="1"), "seed"), (dict(length=1e308), "length"), (dict(n_max=1e308), "n_max"),
    (dict(road_class=1e308), "road_class"), (dict(road_class="Z"), "road_class"), (dict(road_class=1j), "road_class"),
    (dict(length=-1), "length"), (dict(n_min=0), "n_min"), (dict(n_min=3.0), "n_min"),
    (dict(n_min="0.1 m"), "n_min"), (dict(length="200 s"), "length"),
])
def test_iso8608_road_validates_every_parameter(kwargs, name):
    with pytest.raises(SuspensionError, match=name):
        ISO8608Road(**{"seed": 1, **kwargs})


def test_iso8608_waviness_in_range_still_works():
    road = ISO8608Road("C", seed=1, waviness=3.0)
    assert np.all(np.abs(road.elevation(np.linspace(0, 100, 11))) < 1.0)


# ---------------------------------------------------------------- 7. a 0x0 system
@pytest.mark.parametrize("empty", [[[]], np.zeros((0, 0)), [], np.zeros((2, 0))])
def test_empty_system_needs_a_degree_of_freedom(empty):
    with pytest.raises(InvalidParameterError, match="mass.*at least one degree of freedom"):
        MechanicalSystem(empty, empty)


# ---------------------------------------------------------------- 8. to_si
def test_to_si_with_a_misspelt_dimension_lists_the_known_ones():
    with pytest.raises(InvalidParameterError, match=r"dimension='lenght'.*'stiffness'.*'length'"):
        to_si(1.0, "lenght", "x")


@pytest.mark.parametrize("text", ["a", "", "  ", "kg kg kg", "m", "3 a", "year", "1 2 m", "2 m m", "None"])
def test_to_si_refuses_junk_and_wrong_dimension_strings(text):
    with pytest.raises(UnitError, match="x="):
        to_si(text, "length", "x")


@pytest.mark.parametrize("text", ["", "a", "  "])
def test_dimensionless_junk_is_not_one(text):
    with pytest.raises(UnitError, match="waviness"):
        to_si(text, "dimensionless", "waviness")


@pytest.mark.parametrize("text", ["nan m", "inf m", "-inf m", "1e400 m"])
def test_to_si_refuses_non_finite_strings(text):
    with pytest.raises(InvalidParameterError, match="x="):
        to_si(text, "length", "x")


def test_to_si_refuses_an_integer_too_large_for_a_float():
    with pytest.raises(InvalidParameterError, match="x="):
        to_si(10**400, "length", "x")


@pytest.mark.parametrize("text, value", [("3 m", 3.0), ("-2.5 ft", -0.762), (".5 m", 0.5), ("1e-3 km", 1.0),
                                         ("+4 in", 0.1016)])
def test_to_si_still_reads_quantities(text, value):
    assert to_si(text, "length", "x") == pytest.approx(value)


# ---------------------------------------------------------------- 9. modal_worksheet
@pytest.mark.parametrize("value", [QuarterCar(**QC), None, "car", 3.0])
def test_modal_worksheet_wants_a_modal_model(value):
    with pytest.raises(ParameterTypeError, match=r"model=.*\.modal\(\)"):
        modal_worksheet(value)


def test_modal_worksheet_checks_title_and_parameters(model):
    with pytest.raises(ParameterTypeError, match="title"):
        modal_worksheet(model, title=3)
    with pytest.raises(ParameterTypeError, match="parameters"):
        modal_worksheet(model, parameters=[("a",)])


@pytest.mark.parametrize("value", [QuarterCar(**QC), None, "car"])
def test_half_car_worksheet_wants_a_half_car(value):
    with pytest.raises(ParameterTypeError, match="car="):
        half_car_worksheet(value)


# ---------------------------------------------------------------- 10. from_csv
def _write(tmp_path, name, data):
    path = tmp_path / name
    (path.write_bytes if isinstance(data, bytes) else path.write_text)(data)
    return path


def test_from_csv_missing_file_names_the_path(tmp_path):
    path = tmp_path / "nope.csv"
    with pytest.raises(MissingFileError, match="nope.csv"):
        SampledProfile.from_csv(path)
    with pytest.raises(FileNotFoundError):
        SampledProfile.from_csv(path)


@pytest.mark.parametrize("name, data, match", [
    ("empty.csv", "", "no data"),
    ("header.csv", "s,y\n", "path="),
    ("latin1.csv", b"s,y\n0,\xff\xfe\n1,2\n", "UTF-8"),
    ("text.csv", "s,y\n0,1\n1,abc\n", "path="),
    ("order.csv", "s,y\n0,1\n2,1\n1,2\n", "strictly increasing"),
    ("nan.csv", "s,y\n0,1\n1,nan\n2,3\n", "finite"),
    ("inf.csv", "0,1\ninf,1\n", "finite"),
    ("ragged.csv", "0,1\n1\n", "path="),
    ("binary.csv", b"\x00\x01\x02", "path="),
])
def test_from_csv_bad_files(tmp_path, name, data, match):
    with pytest.raises(InvalidParameterError, match=match):
        SampledProfile.from_csv(_write(tmp_path, name, data))


def test_from_csv_directory(tmp_path):
    with pytest.raises(InvalidParameterError, match="path="):
        SampledProfile.from_csv(tmp_path)


@pytest.mark.parametrize("kwargs, name", [
    (dict(elevation_column=1.5), "elevation_column"), (dict(elevation_column=5), "elevation_column"),
    (dict(distance_column=True), "distance_column"), (dict(skip_header=5), "skip_header"),
    (dict(skip_header=-1), "skip_header"), (dict(delimiter=""), "delimiter"), (dict(distance_unit="2 m"), "distance_unit"),
    (dict(distance_unit="kg"), "distance_unit"), (dict(elevation_unit=""), "elevation_unit"),
    (dict(distance_unit=3), "distance_unit"),
])
def test_from_csv_bad_options(tmp_path, kwargs, name):
    path = _write(tmp_path, "ok.csv", "0,1\n1,2\n2,3\n")
    with pytest.raises(SuspensionError, match=name):
        SampledProfile.from_csv(path, **kwargs)


def test_from_csv_path_type():
    with pytest.raises(ParameterTypeError, match="path"):
        SampledProfile.from_csv(None)


def test_from_csv_still_reads(tmp_path):
    road = SampledProfile.from_csv(_write(tmp_path, "ok.csv", "s,y\n0,1\n1,2\n"), distance_unit="ft",
                                   elevation_unit="mm")
    assert road.distance[1] == pytest.approx(0.3048)
    assert road.elevation_data[1] == pytest.approx(0.002)


# ---------------------------------------------------------------- 11. road arithmetic
def test_road_scaling_is_exact():
    p = SineWave(0.01, 3.0)
    s = np.linspace(0, 5, 7)
    for q, k in ((2 * p, 2.0), (p * 2, 2.0), (np.float64(0.5) * p, 0.5), (-p, -1.0), (p / 4, 0.25)):
        np.testing.assert_allclose(q(s), k * p(s), rtol=0, atol=1e-15)
        np.testing.assert_allclose(q.slope(s), k * p.slope(s), rtol=0, atol=1e-15)
    d = p - CosineBump(0.05, 1.0)
    np.testing.assert_allclose(d(s), p(s) - CosineBump(0.05, 1.0)(s))
    np.testing.assert_allclose(d.slope(s), p.slope(s) - CosineBump(0.05, 1.0).slope(s))
    assert sum([p, p]).elevation(1.0) == pytest.approx(2 * p(1.0))


@pytest.mark.parametrize("op", [
    lambda p: p + 1.0, lambda p: 1.0 + p, lambda p: p - 1.0, lambda p: 1.0 - p, lambda p: p - "x",
    lambda p: p + None, lambda p: "x" + p, lambda p: p * "x", lambda p: p * None, lambda p: p * 1j,
    lambda p: p * True, lambda p: p * [2.0], lambda p: p * np.array([1.0, 2.0]), lambda p: np.array([1.0]) + p,
    lambda p: p / "x", lambda p: p * Q(2.0, "m"),
])
def test_road_arithmetic_with_junk_is_refused(op):
    with pytest.raises(ParameterTypeError, match="operand"):
        op(CosineBump(0.05, 1.0))


@pytest.mark.parametrize("factor", [np.nan, np.inf, -np.inf, 1e308 * 10])
def test_road_scaling_needs_a_finite_factor(factor):
    with pytest.raises(InvalidParameterError, match="factor"):
        CosineBump(0.05, 1.0) * factor


def test_road_division_by_zero():
    with pytest.raises(InvalidParameterError, match="divisor"):
        CosineBump(0.05, 1.0) / 0


# ---------------------------------------------------------------- found by the constructor fuzz
@pytest.mark.parametrize("key, value", [("sprung_mass", 1e308), ("sprung_mass", 5e-324), ("tire_stiffness", 1e308),
                                        ("suspension_damping", 1e308), ("wheel_radius", 1e-320)])
def test_quarter_car_refuses_magnitudes_that_overflow(key, value):
    with pytest.raises(InvalidParameterError, match=f"{key}=.*between 1e-30 and 1e\\+30"):
        QuarterCar(**{**QC, key: value})


def test_tiny_damping_is_still_allowed():
    assert QuarterCar(**QC, tire_damping=1e-200).tire_damping == 1e-200


@pytest.mark.parametrize("key", ["body_mass", "pitch_inertia", "front_distance", "rear_stiffness"])
def test_half_car_refuses_magnitudes_that_overflow(key):
    with pytest.raises(InvalidParameterError, match=key):
        HalfCar(**{**HC, key: 1e308})


def test_matrices_with_entries_that_overflow_are_refused():
    with pytest.raises(InvalidParameterError, match=r"mass\[0,0\]"):
        MechanicalSystem([[1e308]], [[1.0]])
    with pytest.raises(InvalidParameterError, match=r"stiffness\[0,1\]"):
        MechanicalSystem(np.eye(2), [[1.0, -1e308], [-1e308, 1.0]])


@pytest.mark.parametrize("value", [10**400, -(10**400)])
def test_integers_beyond_the_float_range(value):
    with pytest.raises(InvalidParameterError, match="alpha"):
        Rayleigh(value, 0.0)
    with pytest.raises(InvalidParameterError, match="road_class"):
        ISO8608Road(road_class=value, seed=1)
    with pytest.raises(InvalidParameterError, match="zeta"):
        QuarterCar(**QC, zeta=value)


def test_iso8608_psd_functions_check_their_frequencies():
    with pytest.raises(ParameterTypeError, match="n="):
        iso8608_psd(np.array([0.1 + 1j]))
    with pytest.raises(InvalidParameterError, match="n contains -1"):
        iso8608_psd(-1.0)  # was 2.56e-6, a PSD at a negative frequency
    with pytest.raises(InvalidParameterError, match="waviness"):
        iso8608_psd(0.1, waviness=-50)
    with pytest.raises(ParameterTypeError, match="f="):
        iso8608_time_psd(np.array([1 + 1j]), 10.0)
    with pytest.raises(ParameterTypeError, match="t="):
        distance_travelled(np.array([0.0, 1 + 1j]), 10.0)
    with pytest.raises(ParameterTypeError, match="t="):
        distance_travelled("a", 10.0)


def test_road_flags_combinators_and_exponents_are_checked():
    with pytest.raises(ParameterTypeError, match="base"):
        Log(0.1, base="no")  # a non-empty string was silently True
    with pytest.raises(ParameterTypeError, match="rounded"):
        Pothole(0.05, 1.0, rounded=None)
    with pytest.raises(ParameterTypeError, match=r"profiles\[0\]"):
        SumProfile((1.0, Flat()))
    with pytest.raises(InvalidParameterError, match="profiles"):
        SumProfile(())
    with pytest.raises(InvalidParameterError, match="factor"):
        ScaledProfile(Flat(), np.nan)
    with pytest.raises(ParameterTypeError, match="profile="):
        ShiftedProfile("road", 1.0)
    with pytest.raises(InvalidParameterError, match="power"):
        SineBumpTrain(0.05, 1.0, power=10**400)


def test_a_road_that_overflows_when_evaluated_is_a_typed_error():
    road = CallableProfile(lambda s: np.exp(1e3 * s))  # overflows to inf (a RuntimeWarning before)
    with pytest.raises(InvalidParameterError, match="elevation inf at distance 1 m"):
        road.elevation([0.0, 1.0])
    with pytest.raises(InvalidParameterError, match="wavelength"):
        SineWave(1e300, 1e-300)


@pytest.mark.parametrize("value", [np.array(2.0), Q(3.0, "kg"), 3.0, "ab"])
def test_worksheet_parameters_junk(model, value):
    with pytest.raises(ParameterTypeError, match="parameters"):
        modal_worksheet(model, parameters=value)


def test_rayleigh_coefficients_are_bounded_and_ratios_refuse_bools():
    with pytest.raises(InvalidParameterError, match="beta=1e\\+308"):
        Rayleigh(0.0, 1e308)  # beta w^2 was inf
    with pytest.raises(ParameterTypeError, match="omega"):
        Rayleigh(0.1, 0.01).ratios(True)  # was read as 1 rad/s
    with pytest.raises(ParameterTypeError, match="mass"):
        MechanicalSystem([[True]], [[1.0]])


def test_angles_are_not_pure_numbers_and_angular_frequencies_are_not_hertz():
    with pytest.raises(UnitError, match="front_motion_ratio"):
        HalfCar(**HC, front_motion_ratio="3 deg")  # was 0.052
    with pytest.raises(UnitError, match="waviness"):
        ISO8608Road(seed=1, waviness=Q(2.0, "rad"))
    assert to_si("1 rad/s", "frequency", "f") == pytest.approx(1 / (2 * np.pi))  # was 1.0
    assert to_si("60 rpm", "frequency", "f") == pytest.approx(1.0)  # was 2 pi
    assert to_si("2 Hz", "frequency", "f") == 2.0


# ------------------------------------------------- MechanicalSystem containers and modal zeta
@pytest.mark.parametrize("key, value, match", [
    ("road_inputs", "a", r"road_inputs='a': expected a mapping"),
    ("force_inputs", [1.0], r"force_inputs=.*expected a mapping"),
    ("outputs", 3, r"outputs=3: expected a mapping"),
    ("dof_names", -1.0, r"dof_names=-1.0: expected a sequence of names"),
    ("dof_units", "m", r"dof_units='m': expected a sequence of 'm' or 'rad'"),
    ("name", None, r"name=None: expected a string"),
])
def test_mechanical_system_container_types(key, value, match):
    with pytest.raises(ss.errors.ParameterTypeError, match=match):
        ss.MechanicalSystem([[1.0]], [[1.0]], **{key: value})


def test_modal_zeta_that_overflows_is_refused():
    sysm = ss.MechanicalSystem([[1.0]], [[4.0]])
    with pytest.raises(ss.errors.InvalidParameterError, match=r"zeta=\[1e\+308\]: damping ratios above 1000"):
        sysm.modal(1e308)
    assert sysm.modal(1e3).modal_damping[0] == pytest.approx(2 * 1e3 * 2.0, rel=1e-15)
