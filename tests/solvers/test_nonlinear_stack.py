"""Stacks of nonlinear designs: ``ss.stack([nl_1, nl_2])`` simulated design by design into one response.

Each row of the stack's response is produced by the very computation that simulates its design alone (the
same engine on the same signals), then copied into the design axis: rows and events are compared bitwise.
"""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import InvalidParameterError, ParameterTypeError

CAR = ss.QuarterCar.mini_baja()
ROAD = ss.ISO8608Road("D", length=100, seed=1)
T = np.arange(401) * 1e-3
V = 10.0


def _designs(clearances=(0.02, 0.04, 0.06)):
    return [CAR.with_limits(bump_stop=ss.BumpStop(c, 2e5, 300.0), top_out=ss.TopOut(c, 2e5)).dropped_from(0.3)
            for c in clearances]


def _rows_equal_alone(resp, designs, **kwargs):
    y = np.asarray(resp.y)
    assert y.shape == (len(resp.output_labels), len(designs), T.size)
    for i, design in enumerate(designs):
        alone = ss.simulate(design, ROAD, speed=V, t=T, **kwargs)
        assert alone.output_labels == resp.output_labels
        np.testing.assert_array_equal(y[:, i], np.asarray(alone.y))
        for name in ("tire_load", "bump_stop_force", "stroke"):
            if name in resp.output_labels:
                np.testing.assert_array_equal(resp.output(name)[i], alone.output(name))
        if alone.states is not None:
            np.testing.assert_array_equal(resp.states[:, i], alone.states)
            np.testing.assert_array_equal(resp.final_state[i], alone.final_state)
        assert resp.events[i] == alone.events


def test_rows_equal_each_design_alone():
    designs = _designs()
    stack = ss.stack(designs)
    assert isinstance(stack, ss.NonlinearStack) and stack.n_designs == 3
    resp = ss.simulate(stack, ROAD, speed=V, t=T)
    assert resp.n_designs == 3 and resp.method == "exact"
    assert resp.output("tire_load").shape == (3, T.size)
    assert resp.final_state.shape == (3, 2 * CAR.system().n_dof)
    assert len(resp.events) == 3 and all(isinstance(e, tuple) for e in resp.events)
    # the clearances differ, so do the contacts: the designs do not share one regime sequence
    first_stop = [next(e.start for e in ev if e.kind == "bump_stop") for ev in resp.events]
    assert len(set(first_stop)) == 3
    _rows_equal_alone(resp, designs)
    assert resp.to_xarray().dims == ("design", "time", "output")


def test_outputs_initial_state_and_no_states():
    designs = _designs((0.02, 0.05))
    x0 = np.array([0.01, 0.0])
    resp = ss.simulate(ss.stack(designs), ROAD, speed=V, t=T, outputs=["tire_load", "stroke"], x0=x0,
                       return_states=False)
    assert resp.states is None
    assert resp.output_labels[:2] == ["tire_load", "stroke"]
    _rows_equal_alone(resp, designs, outputs=["tire_load", "stroke"], x0=x0, return_states=False)


def test_half_cars_of_different_wheelbases_meet_the_road_at_their_own_offsets():
    car = ss.HalfCar.mini_baja()
    designs = [car.replace(rear_distance=car.rear_distance * s).with_limits(bump_stop=ss.BumpStop(0.03, 2e5))
               for s in (1.0, 1.2)]
    resp = ss.simulate(ss.stack(designs), ROAD, speed=V, t=T[:301])
    names, inputs = resp.input_signals
    assert inputs.shape == (len(names), 2, 301)  # the rear road differs between the designs
    assert not np.array_equal(inputs[:, 0], inputs[:, 1])
    for i, design in enumerate(designs):
        alone = ss.simulate(design, ROAD, speed=V, t=T[:301])
        np.testing.assert_array_equal(np.asarray(resp.y)[:, i], np.asarray(alone.y))
        np.testing.assert_array_equal(inputs[:, i], alone.input_signals[1])
        assert resp.events[i] == alone.events


def test_designs_on_different_engines_report_each():
    # a linear stop (a contact: the exact engine) and a progressive one (a table: Radau) have the same outputs
    designs = [CAR.with_limits(bump_stop=ss.BumpStop(0.02, 2e5)).dropped_from(0.2),
               CAR.with_limits(bump_stop=ss.BumpStop(0.02, table=([0.0, 0.01, 0.03], [0.0, 1e3, 1e4])))
               .dropped_from(0.2)]
    t = T[:201]
    resp = ss.simulate(ss.stack(designs), None, t=t)
    assert resp.method == ("exact", "radau")
    for i, design in enumerate(designs):
        alone = ss.simulate(design, None, t=t)
        assert alone.method == resp.method[i]
        np.testing.assert_array_equal(np.asarray(resp.y)[:, i], np.asarray(alone.y))
        assert resp.events[i] == alone.events
    curve = ss.DamperCurve([-2.0, 0.0, 2.0], [-3000.0, 0.0, 3000.0])
    with pytest.raises(InvalidParameterError, match="signals"):  # a damper curve adds damper_force
        ss.stack([designs[0], CAR.with_limits(bump_stop=ss.BumpStop(0.02, 2e5), damper=curve)])


def test_a_mix_of_linear_and_nonlinear_designs_is_refused():
    nl = _designs((0.02,))[0]
    for linear in (CAR.system(), CAR.modal()):
        with pytest.raises(ParameterTypeError, match=r"mixes linear designs \(models\[1\]=.*nonlinear"):
            ss.stack([nl, linear])
        with pytest.raises(ParameterTypeError, match="expected a NonlinearSystem"):
            ss.NonlinearStack((nl, linear))
    with pytest.raises(ParameterTypeError, match="NonlinearStack"):
        ss.ModelStack((nl,))  # the linear stack points to the nonlinear one


def test_bad_stacks_are_refused():
    with pytest.raises(InvalidParameterError, match="empty"):
        ss.NonlinearStack(())
    with pytest.raises(ParameterTypeError, match="sequence"):
        ss.NonlinearStack(_designs((0.02,))[0])
    plain = CAR.with_limits(bump_stop=ss.BumpStop(0.02, 2e5))
    with_top = CAR.with_limits(bump_stop=ss.BumpStop(0.02, 2e5), top_out=ss.TopOut(0.02, 2e5))
    with pytest.raises(InvalidParameterError, match=r"models\[1\] has outputs"):
        ss.stack([plain, with_top])
    stack = ss.stack([plain])
    assert ss.stack(stack) is stack
    with pytest.raises(ParameterTypeError, match="NonlinearStack"):
        ss.frequency_response(stack, [1.0])  # the linear analyses refuse it, typed
    with pytest.raises(InvalidParameterError, match="limits="):
        ss.simulate(stack, ROAD, speed=V, t=T[:11], limits={"stroke": (0.01, 0.01)})
