"""Every bad input gets a typed error naming the parameter, the value and the fix."""

import numpy as np
import pytest

import suspension_ss as ss

M = np.diag([2.0, 1.0])
K = np.array([[30.0, -10.0], [-10.0, 10.0]])


def test_hierarchy_mixes_in_builtins():
    assert issubclass(ss.InvalidParameterError, ValueError)
    assert issubclass(ss.ParameterTypeError, TypeError)
    assert issubclass(ss.UnitError, ValueError)
    for cls in (ss.InvalidParameterError, ss.ParameterTypeError, ss.UnitError):
        assert issubclass(cls, ss.SuspensionError)


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        (dict(mass=[[1, 0, 0], [0, 1, 0]], stiffness=K), ss.InvalidParameterError, r"mass has shape \(2, 3\).*square"),
        (dict(mass=M, stiffness=np.eye(3)), ss.InvalidParameterError, r"stiffness has shape \(3, 3\).*same size"),
        (dict(mass=M, stiffness=K, damping=np.ones((3, 3))), ss.InvalidParameterError, "damping has shape"),
        (dict(mass=M, stiffness=[[30, -10], [-9, 10]]), ss.InvalidParameterError, r"stiffness is not symmetric.*\[0,1\]=-10"),
        (dict(mass=[[2, 0.5], [0, 1]], stiffness=K), ss.InvalidParameterError, "mass is not symmetric"),
        (dict(mass=M, stiffness=K, damping=[[1, 2], [0, 1]]), ss.InvalidParameterError, "damping is not symmetric"),
        (dict(mass=np.diag([2.0, -1.0]), stiffness=K), ss.InvalidParameterError, "mass is not positive definite"),
        (dict(mass=np.diag([2.0, 0.0]), stiffness=K), ss.InvalidParameterError, "mass is not positive definite"),
        (dict(mass=M, stiffness=-K), ss.InvalidParameterError, "stiffness is not positive semi-definite"),
        (dict(mass=M, stiffness=K, damping=-np.eye(2)), ss.InvalidParameterError, "damping is not positive semi-definite"),
        (dict(mass=[[np.nan, 0], [0, 1]], stiffness=K), ss.InvalidParameterError, r"mass contains nan at index \(0, 0\)"),
        (dict(mass=M, stiffness=[[np.inf, 0], [0, 1]]), ss.InvalidParameterError, "stiffness contains inf"),
        (dict(mass="heavy", stiffness=K), ss.ParameterTypeError, "mass='heavy'"),
        (dict(mass=M, stiffness=K, dof_names=["a"]), ss.InvalidParameterError, "dof_names has 1 names for 2"),
        (dict(mass=M, stiffness=K, dof_names="ab"), ss.ParameterTypeError, "dof_names='ab'"),
        (dict(mass=M, stiffness=K, dof_names=["a", "a"]), ss.InvalidParameterError, r"repeats \['a'\]"),
        (dict(mass=M, stiffness=K, road_inputs={"road": {"stifness": [0, 1]}}), ss.InvalidParameterError,
         r"has keys \['stifness'\]: expected 'stiffness'"),
        (dict(mass=M, stiffness=K, dof_names=["a", "b c"]), ss.InvalidParameterError, "dof_names='b c'"),
        (dict(mass=M, stiffness=K, force_inputs={"F": "x3"}), ss.InvalidParameterError, r"force_inputs\['F'\] names.*'x3'"),
        (dict(mass=M, stiffness=K, force_inputs={"F": [1, 2, 3]}), ss.InvalidParameterError, "has length 3"),
        (dict(mass=M, stiffness=K, road_inputs={"road": {"stiffness": {"x2": np.nan}}}), ss.InvalidParameterError,
         r"road_inputs\['road'\].stiffness\['x2'\]=nan: expected a finite number"),
        (dict(mass=M, stiffness=K, road_inputs={"road": 5}), ss.ParameterTypeError, "expected a RoadInput"),
        (dict(mass=M, stiffness=K, road_inputs={"x1": {"stiffness": [0, 1]}}), ss.InvalidParameterError,
         "both an input and an output"),
        (dict(mass=M, stiffness=K, road_inputs={"u": {"stiffness": [0, 1]}}, force_inputs={"u": "x1"}),
         ss.InvalidParameterError, "share a name"),
        (dict(mass=M, stiffness=K, outputs={"x1": ss.Output(displacement="x1")}), ss.InvalidParameterError,
         "clashes with a built-in"),
        (dict(mass=M, stiffness=K, outputs={"o": 3}), ss.ParameterTypeError, "expected a suspension_ss.Output"),
        (dict(mass=M, stiffness=K, dof_units=["m", "deg"]), ss.InvalidParameterError,
         r"dof_units=\['m', 'deg'\]: expected one of 'm' or 'rad'"),
    ],
)
def test_mechanical_system_rejects(kwargs, error, match):
    with pytest.raises(error, match=match):
        ss.MechanicalSystem(**kwargs)


@pytest.mark.parametrize(
    "zeta, error, match",
    [
        (-0.1, ss.InvalidParameterError, "must be non-negative"),
        ([0.1, -0.2], ss.InvalidParameterError, "must be non-negative"),
        ([0.1, 0.2, 0.3], ss.InvalidParameterError, "zeta has 3 values for 2 modes"),
        (np.nan, ss.InvalidParameterError, "zeta contains nan"),
        ("half", ss.ParameterTypeError, "zeta='half'"),
        (True, ss.ParameterTypeError, "zeta=True"),
    ],
)
def test_bad_zeta(zeta, error, match):
    with pytest.raises(error, match=match):
        ss.MechanicalSystem(M, K).modal(zeta)


def test_bad_rayleigh():
    with pytest.raises(ss.InvalidParameterError, match="Rayleigh alpha=-1"):
        ss.Rayleigh(-1.0, 0.0)
    with pytest.raises(ss.ParameterTypeError, match="Rayleigh beta='x'"):
        ss.Rayleigh(0.0, "x")
    with pytest.raises(ss.InvalidParameterError, match="two different positive"):
        ss.Rayleigh.from_ratios(0.1, 5.0, 0.2, 5.0)


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        (dict(sprung_mass="300 N/m"), ss.UnitError, r"sprung_mass=300.0 newton / meter has dimension .* expected a mass"),
        (dict(suspension_stiffness="2000 kg"), ss.UnitError, "suspension_stiffness=2000 kilogram.*expected a stiffness"),
        (dict(tire_stiffness="200 furlongz/in"), ss.UnitError, "tire_stiffness='200 furlongz/in': unknown unit"),
        (dict(sprung_mass=-300.0), ss.InvalidParameterError, "sprung_mass=-300: expected a positive mass"),
        (dict(unsprung_mass=0.0), ss.InvalidParameterError, "unsprung_mass=0: expected a positive mass"),
        (dict(suspension_stiffness=-1.0), ss.InvalidParameterError, "suspension_stiffness=-1"),
        (dict(tire_damping=-5.0), ss.InvalidParameterError, "tire_damping=-5: expected a non-negative damping"),
        (dict(suspension_damping=float("nan")), ss.InvalidParameterError, "suspension_damping=nan: expected a finite"),
        (dict(sprung_mass=[300.0]), ss.ParameterTypeError, r"sprung_mass=\[300.0\]"),
        (dict(sprung_mass=True), ss.ParameterTypeError, "not a bool"),
        (dict(zeta=-0.2), ss.InvalidParameterError, "must be non-negative"),
    ],
)
def test_quarter_car_rejects(kwargs, error, match):
    base = dict(sprung_mass=300.0, unsprung_mass=40.0, suspension_stiffness=2e4, tire_stiffness=2e5)
    base.update(kwargs)
    with pytest.raises(error, match=match):
        ss.QuarterCar(**base)


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        (dict(shock_angle=56.0), ss.InvalidParameterError, r"shock_angle=56 rad.*'56 deg'"),
        (dict(shock_angle="56 m"), ss.UnitError, "shock_angle=56 meter.*expected a angle"),
        (dict(mount_distance="16 in"), ss.InvalidParameterError, "mount_distance=0.4064 m exceeds arm_length"),
        (dict(convention="sae"), ss.InvalidParameterError, r"convention='sae': expected one of \['virtual_work', 'paper'\]"),
        (dict(arm_length="-14 in"), ss.InvalidParameterError, "arm_length=-0.3556"),
    ],
)
def test_linkage_rejects(kwargs, error, match):
    base = dict(mount_distance="8 in", arm_length="14 in", shock_angle="56 deg")
    base.update(kwargs)
    with pytest.raises(error, match=match):
        ss.QuarterCar.from_linkage("5.4 slug", "0.3 slug", "200 lbf/in", "75 lbf/in", **base)


def test_unknown_output_name():
    with pytest.raises(ss.InvalidParameterError, match="output='chassis' is not an output"):
        ss.QuarterCar.mini_baja().system().output_unit("chassis")


def test_replace_unknown_argument():
    with pytest.raises(ss.InvalidParameterError, match=r"unknown arguments \['masses'\]"):
        ss.MechanicalSystem(M, K).replace(masses=M)


def test_replacing_a_linked_rate_must_drop_or_rebuild_the_linkage():
    car = ss.QuarterCar.mini_baja()
    with pytest.raises(ss.InvalidParameterError, match="disagrees with the linkage.*linkage=None"):
        car.replace(suspension_stiffness=2e4)
    free = car.replace(suspension_stiffness=2e4, linkage=None)
    assert free.motion_ratio == 1.0 and free.zeta == (0.5, 0.15)
