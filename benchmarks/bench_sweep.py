"""Benchmark ss.sweep against a loop of ss.simulate + metrics over the same designs.

The 20 x 20 grid of suspension damping x tire damping of the Mini-Baja quarter
car (physical dampers), an ISO 8608 class C road at 10 m/s, 20 s at dt = 1 ms,
metrics ``a_w`` and ``tire_load_rms``.  The loop -- one design at a time,
``simulate`` (only the two outputs needed, no states) then
``iso2631.evaluate`` and ``road_holding`` -- is timed on a subset of the
designs and scaled to the 400; the sweeps run the whole grid, with
``domain="time"`` (target >= 100x) and ``domain="spectral"`` (target >= 1000x).
BLAS runs single-threaded (small matrices; threads only contend on a busy machine).

Run:  python benchmarks/bench_sweep.py [--subset 8]
Prints ratios only (machine independent); nothing here is asserted in the tests.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

import suspension_ss as ss  # noqa: E402
from suspension_ss.analysis.ride import road_holding  # noqa: E402
from suspension_ss.sweeps import sweep  # noqa: E402

BASE = ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None)
ROAD = ss.ISO8608Road("C", seed=1)
T = np.linspace(0.0, 20.0, 20001)
METRICS = ["a_w", "tire_load_rms"]


def _grid():
    # SI floats (N s/m), as a loop over designs would pass them
    return {"suspension_damping": np.linspace(200.0, 2000.0, 20), "tire_damping": np.linspace(0.0, 200.0, 20)}


def _loop(designs):
    out = []
    for cs, ct in designs:
        car = BASE.replace(suspension_damping=cs, tire_damping=ct)
        resp = ss.simulate(car.system(), ROAD, speed=10.0, t=T, outputs=["body_accel", "tire_force"],
                           return_states=False)
        out.append((ss.iso2631.evaluate(resp).a_w, road_holding(resp, "tire_force").rms_ratio))
    return out


def _timed(func):
    start = time.perf_counter()
    result = func()
    return time.perf_counter() - start, result


def main(subset: int) -> None:
    grid = _grid()
    designs = [(cs, ct) for cs in grid["suspension_damping"] for ct in grid["tire_damping"]]
    n = len(designs)
    pick = np.linspace(0, n - 1, subset).round().astype(int)
    _loop([designs[0]])  # compile and warm up the solvers once
    sweep(BASE.replace, {k: v[:2] for k, v in grid.items()}, road=ROAD, speed=10.0, t=T, metrics=METRICS,
          progress=False)
    loop_s, loop_values = _timed(lambda: _loop([designs[i] for i in pick]))
    loop_total = loop_s / subset * n
    time_s, ds = _timed(lambda: sweep(BASE.replace, grid, road=ROAD, speed=10.0, t=T, metrics=METRICS,
                                      progress=False))
    spec_s, _ = _timed(lambda: sweep(BASE.replace, grid, road=ROAD, speed=10.0, metrics=METRICS,
                                     domain="spectral", progress=False))
    flat = np.stack([ds[m].values.ravel()[pick] for m in METRICS], axis=1)
    worst = float(np.max(np.abs(flat - np.array(loop_values)) / np.abs(np.array(loop_values))))
    print(f"designs: {n} ({subset} timed in the loop and scaled); sweep cells vs loop, max relative "
          f"difference {worst:.1e}")
    print(f"time-domain sweep: {loop_total / time_s:8.0f}x the loop (target >= 100x)")
    print(f"spectral sweep:    {loop_total / spec_s:8.0f}x the loop (target >= 1000x)")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--subset", type=int, default=8, help="designs timed in the loop (default 8)")
    main(parser.parse_args().subset)
