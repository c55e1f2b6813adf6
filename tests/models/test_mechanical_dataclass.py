"""MechanicalSystem is an ordinary frozen dataclass: replace and pickle need no code of their own.

Reference values: the undamped natural frequencies of a two-degree-of-freedom system
``M = diag(m1, m2)``, ``K = [[k11, k12], [k12, k22]]`` are the roots of
``det(K - w^2 M) = 0``, i.e. ``m1 m2 w^4 - (m1 k22 + m2 k11) w^2 + (k11 k22 - k12^2) = 0``
(Inman, Engineering Vibration, section 4.1), written out in :func:`_closed_form`.
"""

import copy
import dataclasses
import inspect
import pickle

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError
from suspension_ss.models.mechanical import FrozenMapping

# Tolerance: the closed form and the eigen-solver both round at ~1e-16 relative; the quadratic's
# discriminant loses at most a factor (b^2 / (b^2 - 4c)) <= 1e3 for these systems: 1e-12 relative.
RTOL_FREQ = 1e-12

CONSTRUCTOR = ("mass", "stiffness", "damping", "dof_names", "road_inputs", "force_inputs", "outputs", "name",
               "dof_units", "static_outputs", "road_offsets", "default_output", "default_input", "reference_speed",
               "signal_roles")  # signal_roles: the roles of signals without an Output (issue 16 item 2)


def _closed_form(m1, m2, k11, k12, k22):
    """The two undamped natural frequencies (rad/s) of the 2-DOF system, ascending."""
    b = (m1 * k22 + m2 * k11) / (m1 * m2)
    c = (k11 * k22 - k12**2) / (m1 * m2)
    disc = np.sqrt(b * b - 4 * c)
    return np.sqrt([(b - disc) / 2, (b + disc) / 2])


def _system(**changes):
    # a quarter car written out by hand: body 300 kg on 20 kN/m, wheel 40 kg on a 200 kN/m tire
    kw = dict(mass=np.diag([300.0, 40.0]), stiffness=[[2e4, -2e4], [-2e4, 2.2e5]],
              damping=[[1500.0, -1500.0], [-1500.0, 1500.0]], dof_names=("body", "wheel"),
              road_inputs={"road": ss.RoadInput({"wheel": 2e5})}, force_inputs={"push": "body"},
              outputs={"travel": ss.Output(displacement={"body": 1.0, "wheel": -1.0})}, name="hand",
              static_outputs={"travel": 0.1}, road_offsets={"road": 0.0}, default_output="travel",
              default_input="road", reference_speed="36 km/h")
    kw.update(changes)
    return ss.MechanicalSystem(**kw)


def _same(a, b):
    for attr in ("mass", "stiffness", "damping", "road_stiffness", "road_damping", "force_matrix"):
        np.testing.assert_array_equal(getattr(a, attr), getattr(b, attr))
    assert a.dof_names == b.dof_names and a.dof_units == b.dof_units and a.name == b.name
    assert a.output_names == b.output_names and a.input_names == b.input_names
    assert dict(a.static_outputs) == dict(b.static_outputs) and dict(a.road_offsets) == dict(b.road_offsets)
    assert (a.default_output, a.default_input, a.reference_speed) == (b.default_output, b.default_input,
                                                                      b.reference_speed)
    sa, sb = a.state_space(), b.state_space()
    for attr in ("A", "B", "C", "D"):
        np.testing.assert_array_equal(getattr(sa, attr), getattr(sb, attr))


def test_is_a_frozen_dataclass_whose_fields_are_the_constructor_arguments():
    system = _system()
    assert dataclasses.is_dataclass(system)
    assert tuple(f.name for f in dataclasses.fields(system) if f.init) == CONSTRUCTOR
    assert tuple(inspect.signature(ss.MechanicalSystem).parameters) == CONSTRUCTOR
    with pytest.raises(dataclasses.FrozenInstanceError):
        system.name = "other"
    with pytest.raises(TypeError):
        system.static_outputs["travel"] = 1.0  # read-only mappings
    assert isinstance(system.outputs, FrozenMapping)
    assert system.reference_speed == 10.0  # converted once: 36 km/h


def test_positional_order_is_kept():
    m, k, c = np.diag([9.0, 1.0]), [[27.0, -3.0], [-3.0, 3.0]], np.zeros((2, 2))
    system = ss.MechanicalSystem(m, k, c, ("a", "b"), None, None, None, "p", ("m", "rad"))
    assert system.dof_names == ("a", "b") and system.name == "p" and system.dof_units == ("m", "rad")
    # Inman's example: w = sqrt(2) and 2 rad/s
    np.testing.assert_allclose(system.modal().natural_frequencies, [np.sqrt(2.0), 2.0], rtol=RTOL_FREQ)


@pytest.mark.parametrize("change", [
    {"damping": np.diag([100.0, 50.0])},
    {"stiffness": [[3e4, -3e4], [-3e4, 2.3e5]]},
    {"mass": np.diag([250.0, 35.0])},
    {"name": "renamed", "reference_speed": 5.0},
])
def test_dataclasses_replace_is_a_fresh_construction(change):
    system = _system()
    _ = system.form, system.output_matrices  # fill the caches: the copy must not inherit them
    replaced = dataclasses.replace(system, **change)
    fresh = _system(**change)
    _same(replaced, fresh)
    assert replaced.replace(**change) is not replaced
    _same(system.replace(**change), fresh)  # the method is dataclasses.replace with a name check
    m = np.diag(fresh.mass)
    k = fresh.stiffness
    np.testing.assert_allclose(replaced.modal().natural_frequencies,
                               _closed_form(m[0], m[1], k[0, 0], k[0, 1], k[1, 1]), rtol=RTOL_FREQ)
    np.testing.assert_array_equal(replaced.form.stiffness, fresh.form.stiffness)


def test_replace_checks_the_new_values_with_the_constructors_errors():
    system = _system()
    with pytest.raises(InvalidParameterError, match="damping"):
        dataclasses.replace(system, damping=[[1.0, 2.0], [0.0, 1.0]])  # not symmetric
    with pytest.raises(InvalidParameterError, match="dof_names has 3 names for 2 degrees of freedom"):
        dataclasses.replace(system, dof_names=("a", "b", "c"), outputs=None, road_inputs=None,
                            force_inputs=None, static_outputs=None, road_offsets=None, default_output=None,
                            default_input=None)
    with pytest.raises(InvalidParameterError, match=r"replace\(\) got unknown arguments \['dampign'\]"):
        system.replace(dampign=None)


@pytest.mark.parametrize("clone", [lambda o: pickle.loads(pickle.dumps(o)), copy.deepcopy],
                         ids=["pickle", "deepcopy"])
def test_pickle_and_deepcopy_round_trip(clone):
    system = _system()
    _ = system.form  # a filled cache travels too
    restored = clone(system)
    _same(restored, system)
    assert isinstance(restored.road_offsets, FrozenMapping)
    m = np.diag(system.mass)
    k = system.stiffness
    np.testing.assert_allclose(restored.modal().natural_frequencies,
                               _closed_form(m[0], m[1], k[0, 0], k[0, 1], k[1, 1]), rtol=RTOL_FREQ)
    assert not dataclasses.replace(restored, damping=None).damping.any()


def test_frozen_mapping():
    fm = FrozenMapping({"a": 1.0})
    assert fm == {"a": 1.0} and len(fm) == 1 and list(fm) == ["a"] and "FrozenMapping" in repr(fm)
    with pytest.raises(AttributeError):
        fm.x = 1
    assert pickle.loads(pickle.dumps(fm)) == fm
