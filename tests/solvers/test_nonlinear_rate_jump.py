"""Both nonlinear engines agree when a guard with a rate term jumps across zero at a sample.

Under first-order hold the road rate inside a step is that step's slope, so it jumps at every sample, and
with it a tire's load ``F = k_t p + c_t p'``.  When ``F`` jumps below zero at a sample the tire lets go AT
the sample (core/events.py); the solve_ivp engine re-checks every guard at each sample with the new step's
slope and switches there too (solvers/nonlinear.py) instead of keeping the tire pulling.

Error budget against Radau (rtol 1e-10, one integration per sample step): its local errors are held
below rtol of each state's scale per step and add up at most over the ~200 steps of one decay time of the
body mode, ~2e-8 of the scale; an event time moves by that state error over the guard's rate
(~1e-8 m / 1 m/s = 1e-8 s), a peak force by the same relative amount.  The exact engine's error is
rounding.  So 1e-6 (of peak for states, in s for times, relative for peaks) leaves ~50x margin; a missed
event moves states by tens of percent (the bug this guards against).
"""

import numpy as np
import pytest

import suspension_ss as ss

G = 9.80665  # standard gravity (exact, CGPM 1901)
MS, MU, KS, KT, CS, CT = 250.0, 35.0, 2.0e4, 1.8e5, 1500.0, 2000.0
V = 10.0  # m/s
DT = 1e-3  # s
TOL = 1e-6  # see the budget above


def _agree(exact, radau):
    assert [(e.kind, e.name) for e in exact.events] == [(e.kind, e.name) for e in radau.events]
    for a, b in zip(exact.events, radau.events):
        assert a.start == pytest.approx(b.start, abs=TOL)
        assert (a.end is None) == (b.end is None)
        if a.end is not None:
            assert a.end == pytest.approx(b.end, abs=TOL)
        assert (a.peak_force is None) == (b.peak_force is None)
        if a.peak_force is not None:
            assert a.peak_force == pytest.approx(b.peak_force, rel=TOL)
    scale = np.max(np.abs(radau.states), axis=-1, keepdims=True)
    assert np.max(np.abs(exact.states - radau.states) / scale) <= TOL


def test_tire_lets_go_at_the_sample_where_the_road_starts_falling():
    # the road falls 0.05 m over 0.1 m from s0 = 0.5 m (sample 50: 10 mm per sample at 10 m/s):
    # the slope of step 50 is -5 m/s, so the tire load jumps by -c_t * 5 m/s = -10 kN at t = 0.05 s, below
    # its static 2.8 kN: lift-off exactly at t0 = s0 / V (independent value: the road's own geometry)
    s0 = 0.5

    def road(s):
        return -0.05 * np.clip((np.asarray(s) - s0) / 0.1, 0.0, 1.0)

    car = ss.QuarterCar(MS, MU, KS, KT, CS, CT)
    model = car.with_limits(lift_off=True)
    t = np.arange(201) * DT
    exact = ss.simulate(model, road, speed=V, t=t, method="exact")
    radau = ss.simulate(model, road, speed=V, t=t, method="radau")
    for resp in (exact, radau):
        first = resp.events[0]
        assert first.kind == "lift_off"
        assert first.start == pytest.approx(s0 / V, abs=1e-12)  # the sample itself (t[50] = 50 * 1e-3)
        assert np.all(resp.output("tire_load") >= 0.0)
        np.testing.assert_array_equal(resp.output("tire_load")[(t > first.start) & (t < (first.end or t[-1]))], 0.0)
    _agree(exact, radau)


def test_half_car_with_tire_damping_drop_on_a_rough_road():
    # the Mini-Baja (tire dampers on, stops and top-outs 30 mm away) dropped 0.25 m onto ISO 8608 class E at
    # 10 m/s: the rear tire's load jumps below zero at t = 0.629 s (a sample), which the solve_ivp engine used
    # to miss (the states then 30 % off)
    model = ss.HalfCar.mini_baja().with_limits(lift_off=True, bump_stop=ss.BumpStop(0.03, 2e5, 500.0),
                                              top_out=ss.TopOut(0.03, 2e5)).dropped_from(0.25)
    assert all(c.damping > 0 for c in model.contacts if c.kind == "lift_off")
    road = ss.ISO8608Road("E", length=200, seed=3)
    t = np.arange(661) * DT
    exact = ss.simulate(model, road, speed=V, t=t, method="exact")
    radau = ss.simulate(model, road, speed=V, t=t, method="radau")
    at_sample = [e for e in exact.events if e.kind == "lift_off" and e.start > 0.5 and e.name == "tire_load_rear"]
    assert at_sample and at_sample[0].start == pytest.approx(0.629, abs=1e-12)
    _agree(exact, radau)
