"""Benchmark simulate()'s three solvers against each other on a road profile driven at a speed.

Run:  python benchmarks/bench_simulate.py [--quick]

All three solvers make the same single assumption (inputs linear between
samples) and are exact under it, so besides their times this prints how far
``lsim`` and ``convolution`` are from ``recursive`` (a fraction of the peak; it
should be round-off at every size).  Times are best of several repeats, shown
relative to the recursive solver at the same size, with the growth exponent of
each solver over the range (1 for O(n), just above 1 for the FFT convolution's
O(n log n)).  Nothing is asserted.  For the targets against python-control and
pyyeti see ``bench_engine.py``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import suspension_ss as ss

METHODS = ("recursive", "lsim", "convolution")


def _best(func, repeat):
    best = np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes only")
    args = parser.parse_args()
    sizes = (2**10, 2**12) if args.quick else (2**12, 2**14, 2**16)
    repeat = 2 if args.quick else 3
    modal = ss.QuarterCar.mini_baja().modal()
    road = ss.paper_road()
    run = lambda t, method: ss.simulate(modal, road, speed="10 mph", t=t, method=method)  # noqa: E731
    run(np.linspace(0.0, 0.1, 101), "recursive")  # numba JIT / cache load, not timed
    rows = []
    for n in sizes:
        t = np.linspace(0.0, n * 1e-3, n + 1)
        resp = {m: run(t, m) for m in METHODS}  # warm-up, and the agreement check
        ref = np.asarray(resp["recursive"].outputs)
        peak = np.max(np.abs(ref), axis=-1, keepdims=True)
        err = {m: float(np.max(np.abs(np.asarray(resp[m].outputs) - ref) / peak)) for m in METHODS[1:]}
        times = {m: _best(lambda t=t, m=m: run(t, m), repeat) for m in METHODS}
        rows.append((n, times, err))
    print(f"{'n':>8} {'recursive':>10} {'lsim/rec':>9} {'conv/rec':>9} {'|lsim-rec|':>11} {'|conv-rec|':>11}")
    for n, times, err in rows:
        rec = times["recursive"]
        print(f"{n:8d} {rec * 1e3:8.2f}ms {times['lsim'] / rec:9.1f} {times['convolution'] / rec:9.1f} "
              f"{err['lsim']:11.1e} {err['convolution']:11.1e}")
    n_ratio = rows[-1][0] / rows[0][0]
    growth = ", ".join(
        f"{m} n^{np.log(rows[-1][1][m] / rows[0][1][m]) / np.log(n_ratio):.2f}" for m in METHODS
    )
    print(f"time growth over a {n_ratio:.0f}x range of n: {growth}")
    print("(errors: worst output, as a fraction of its peak; the solvers agree to round-off)")


if __name__ == "__main__":
    main()
