"""Issue 17, class 9 (regression): half cars of different ``front_distance`` / ``rear_distance`` in one stack.

Issue 16 made every per-design datum travel with its design (tests/solvers/test_design_axis.py covers
symmetric rigid cars of different wheelbases).  What this file adds: the Mini-Baja half car -- wheels,
tires, motion ratios, a seat -- with the front and rear distances varied **independently** (the centre
of mass moves, not only the wheelbase), simulated in the time domain; ``sweep(domain="time")`` over that
geometry with the named metrics for ``batch_size=1`` and ``256``; and ``transmissibility`` of a stack
without a speed, each design at its own ``reference_speed``.

Tolerances
----------
* ``ROW``: a stack row against its design alone.  Each design is its own signal group (its own road
  offsets) run through the same arithmetic on slices of the batched forms; only the batched linear
  algebra may order its sums differently: a few ulps per step, carried over the ~2 s memory of the
  slowest mode at 1 ms, ~1e-12 of the peak.  Budget 1e-10 so that no BLAS (AMD or Intel) can fail it.
* The rear road is checked against the hand-shifted profile ``y(v t - (a + b))``: the road evaluated at
  other points, round-off of ``v t`` only (``1e-15`` m).
"""

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.roads import HalfSineBump

ROW = 1e-10
V = 5.0  # m/s
T = np.arange(0.0, 3.0 + 5e-4, 1e-3)
ROAD = HalfSineBump(0.03, 0.5, start=1.0)
GEOMETRY = [(0.9144, 0.6096), (0.6, 0.9), (0.45, 1.3)]  # (front_distance, rear_distance) m: the CG moves
OUTPUTS = ["heave", "pitch", "body_accel_seat", "tire_force_front", "tire_force_rear", "stroke_rear"]


def _car(front_distance, rear_distance, reference_speed=4.4704):
    return ss.HalfCar.mini_baja().replace(front_distance=front_distance, rear_distance=rear_distance,
                                          reference_speed=reference_speed, zeta=None)


def _peak(x):
    return max(float(np.max(np.abs(x))), 1e-300)


@pytest.mark.parametrize("kind", ["system", "modal"])
def test_each_row_of_a_stack_of_geometries_is_its_design_alone(kind):
    designs = [_car(a, b).system() if kind == "system" else _car(a, b).modal((0.3, 0.3, 0.1, 0.1))
               for a, b in GEOMETRY]
    stack = ss.simulate(ss.stack(designs), ROAD, speed=V, t=T, outputs=OUTPUTS)
    for i, (design, (a, b)) in enumerate(zip(designs, GEOMETRY)):
        alone = ss.simulate(design, ROAD, speed=V, t=T, outputs=OUTPUTS)
        for name in OUTPUTS + ["road_front_elevation", "road_rear_elevation"]:
            x, y = stack.output(name)[i], alone.output(name)
            assert np.max(np.abs(x - y)) <= ROW * _peak(y), (name, i)
        # the rear tire meets the bump (a + b) / v after the front: design i's wheelbase, not design 0's
        np.testing.assert_allclose(stack.output("road_rear_elevation")[i], ROAD.elevation(V * T - (a + b)),
                                   rtol=0, atol=1e-15)
    # the geometry matters: the pitch rows differ by more than a tenth of their peak
    pitch = stack.output("pitch")
    assert np.max(np.abs(pitch[2] - pitch[0])) > 0.1 * _peak(pitch[0])


def test_a_time_sweep_over_the_geometry_does_not_depend_on_the_batch_size():
    grid = {"front_distance": [0.6, 0.9144, 1.1], "rear_distance": [0.6096, 0.9]}
    metrics = ["a_w", "vdv", "tire_load_rms", "tire_load_min", "travel_rms", "travel_peak", "rms:pitch"]
    runs = [ss.sweep(_car, grid, road=ROAD, speed=V, t=T, metrics=metrics, domain="time", batch_size=size,
                     progress=False) for size in (1, 256)]
    for name in metrics:
        one, many = np.asarray(runs[0][name]), np.asarray(runs[1][name])
        np.testing.assert_allclose(many, one, rtol=ROW, atol=0, err_msg=name)
    # and each cell is its design simulated alone (the rear axle's tire load, an axle-resolved metric)
    for a in grid["front_distance"]:
        for b in grid["rear_distance"]:
            alone = ss.simulate(_car(a, b).system(), ROAD, speed=V, t=T)
            rear = ss.road_holding(alone, "tire_force_rear").rms_ratio
            cell = float(runs[1]["tire_load_rms"].sel(front_distance=a, rear_distance=b, axle="rear"))
            assert cell == pytest.approx(rear, rel=ROW)
    pitch = np.asarray(runs[1]["rms:pitch"])
    assert np.ptp(pitch) > 0.05 * np.max(pitch)  # the designs do differ


def test_transmissibility_of_a_stack_without_a_speed_uses_each_designs_reference_speed():
    speeds = (3.0, 6.0, 12.0)
    designs = [_car(a, b, v).system() for (a, b), v in zip(GEOMETRY, speeds)]
    f = np.array([0.5, 1.3, 2.2, 4.0, 9.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no warning expected
        h = ss.transmissibility(ss.stack(designs), f, "pitch", "road")
    for i, (design, v) in enumerate(zip(designs, speeds)):
        np.testing.assert_allclose(h[i], ss.transmissibility(design, f, "pitch", "road"), rtol=ROW, atol=0)
        np.testing.assert_allclose(h[i], ss.transmissibility(design, f, "pitch", "road", speed=v), rtol=ROW, atol=0)
    # design 0's speed would give design 2 another answer: the check can tell them apart
    wrong = ss.transmissibility(designs[2], f, "pitch", "road", speed=speeds[0])
    assert np.max(np.abs(wrong - h[2])) > 0.1 * np.max(np.abs(h[2]))
