"""Benchmark simulate(): convolution vs lsim, and the O(n log n) scaling of convolution.

Run:  python benchmarks/bench_simulate.py
Prints times as ratios only (machine independent); nothing here is asserted in the tests.
"""

from __future__ import annotations

import time

import numpy as np

import suspension_ss as ss


def _best(func, repeat=3):
    best = np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    car = ss.QuarterCar.mini_baja()
    modal = car.modal()
    road = ss.paper_road()
    rows = []
    for n in (2**12, 2**14, 2**16):
        t = np.linspace(0.0, 2.0, n + 1)
        lsim = _best(lambda t=t: ss.simulate(modal, road, speed="10 mph", t=t))
        conv = _best(lambda t=t: ss.simulate(modal, road, speed="10 mph", t=t, method="convolution"))
        rows.append((n, lsim, conv))
    base_n, base_l, base_c = rows[0]
    print(f"{'n':>8} {'lsim/lsim(n0)':>14} {'conv/conv(n0)':>14} {'conv/lsim':>10}")
    for n, lsim, conv in rows:
        print(f"{n:8d} {lsim / base_l:14.2f} {conv / base_c:14.2f} {conv / lsim:10.2f}")
    n_ratio = rows[-1][0] / base_n
    exponent = np.log(rows[-1][2] / base_c) / np.log(n_ratio)
    print(f"convolution time grows as n^{exponent:.2f} over a {n_ratio:.0f}x range (n log n: just above 1)")


if __name__ == "__main__":
    main()
