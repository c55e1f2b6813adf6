"""One static-load rule (issue 16 review): ``system.static_load`` is what simulate, the ride analyses and the
sweep metrics read, so they agree on lift-off for a system that declares a contact force but no static load."""

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import Output, Role
from suspension_ss.errors import LinearityWarning
from suspension_ss.models.gravity import STANDARD_GRAVITY

MS, MU, K, KT, C = 250.0, 30.0, 2e4, 2e5, 1e3


def _system(role=Role.CONTACT_FORCE, static_outputs=None, stiffness=None):
    return ss.MechanicalSystem(
        [[MS, 0], [0, MU]], stiffness if stiffness is not None else [[K, -K], [-K, K + KT]],
        [[C, -C], [-C, C]], dof_names=["b", "w"], road_inputs={"road": {"stiffness": {"w": KT}}},
        outputs={"tf": Output(displacement={"w": -KT}, road={"road": KT}, unit="N", role=role)},
        static_outputs=static_outputs)


def test_static_load_of_a_contact_force_follows_from_gravity():
    # closed form: the tire carries the whole weight (m_s + m_u) g at the static equilibrium; the solve
    # K^-1 M g rounds at a few eps cond(K) (cond ~ 1e2 here): 1e-12 relative
    assert _system().static_load("tf") == pytest.approx((MS + MU) * STANDARD_GRAVITY, rel=1e-12)
    # a declared value wins, an output without the role has none, a rigid-body system has none
    assert _system(static_outputs={"tf": 1234.5}).static_load("tf") == 1234.5
    assert _system(role=None).static_load("tf") is None
    assert _system(stiffness=[[K, -K], [-K, K]]).static_load("tf") is None


def test_simulate_ride_and_sweep_agree_on_lift_off():
    system = _system()
    t = np.arange(0.0, 2.0, 1e-3)
    road = ss.roads.HalfSineBump(0.15, 0.5)  # 15 cm in half a metre at 10 m/s: the wheel flies
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        resp = ss.simulate(system, road, speed=10.0, t=t)
    assert any(issubclass(w.category, LinearityWarning) and "leaves the ground" in str(w.message) for w in seen)
    holding = ss.road_holding(resp, "tf")
    tf = resp.output("tf")
    static = (MS + MU) * STANDARD_GRAVITY
    # by hand: the total load static + dynamic goes negative exactly where the dynamic force is below -static
    assert holding.static_load == pytest.approx(static, rel=1e-12)
    assert holding.minimum == tf.min()
    assert holding.minimum_ratio == pytest.approx(tf.min() / static, rel=1e-12)
    assert len(holding.lift_offs) >= 1 and holding.minimum_ratio < -1  # off the ground, as simulate warned
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LinearityWarning)  # the same lift-off, seen above
        ds = ss.sweep(lambda c: _system().replace(damping=[[c, -c], [-c, c]]), {"c": [C]}, road=road, speed=10.0,
                      t=t, metrics=["tire_load_min"], domain="time", progress=False)
    # tire_load_min is the smallest dynamic load over the static one: below -1 exactly when simulate warned
    # (the same samples and the same static load: 1e-9 relative covers the sweep's own summation order)
    assert float(ds["tire_load_min"].values[0]) == pytest.approx(tf.min() / static, rel=1e-9)
    assert float(ds["tire_load_min"].values[0]) < -1
