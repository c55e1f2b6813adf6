"""The paper's car over the paper's road at the speed where it tops out.
=====================================================================

The paper's Figure 9 check asks whether the shock extends past its 2 in limit;
with the sheet's assumed modal damping ratios (0.5, 0.15) it stays below at
10 mph.  The car's own dampers give its body mode a ratio of 0.063, and the
suspension then works much harder.  This script scans the speed over the
paper's sin^11 road with the linear model of the physical dampers (the model
``car.with_limits`` extends), finds the speed at which the shock extends the
most past equilibrium, and there simulates the car with the paper's top-out
stop (``ss.TopOut.paper()``: 2 in of shock extension, 2000 lbf/in) and tires
that can leave the ground.  The linear response passes the limit (and pulls on
the road); the nonlinear one stops at the top-out, with each contact and flight
listed and their peak forces.

Run ``python examples/paper_car_top_out.py [--output-dir DIR]``; with
``SUSPENSION_SS_EXAMPLE_SMALL=1`` the speed scan is coarser.
"""

import argparse
import os
import tempfile
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss

SMALL = os.environ.get("SUSPENSION_SS_EXAMPLE_SMALL") == "1"
MPH = 0.44704
INCH = 0.0254
SPEEDS_MPH = np.arange(4.0, 25.01, 3.0 if SMALL else 1.0)
T = np.linspace(0.0, 4.0, 4001)  # the paper's 4 s of road, 1 ms steps


def peak_extension(system, mph: float) -> float:
    """The largest shock extension past equilibrium (m) of the linear model over the paper road at *mph*."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.LinearityWarning)  # the point of the scan: where it leaves the range
        resp = ss.simulate(system, ss.paper_road(mph * MPH), speed=mph * MPH, t=T, outputs=["stroke"])
    return float(resp.output("stroke").max())


def main(output_dir: Path) -> list[Path]:
    car = ss.QuarterCar.mini_baja()
    system = car.system()  # the physical dampers: the linear part of car.with_limits(...)
    top_out = ss.TopOut.paper()
    peaks = np.array([peak_extension(system, v) for v in SPEEDS_MPH])
    worst = float(SPEEDS_MPH[np.argmax(peaks)])
    over = SPEEDS_MPH[peaks > top_out.clearance]
    print(f"linear model, physical dampers: the shock extends past {top_out.clearance / INCH:.0f} in at "
          f"{len(over)} of {len(SPEEDS_MPH)} speeds from {SPEEDS_MPH[0]:g} to {SPEEDS_MPH[-1]:g} mph; the most, "
          f"{peaks.max() / INCH:.2f} in, at {worst:g} mph")

    speed = worst * MPH
    road = ss.paper_road(speed)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ss.LinearityWarning)
        linear = ss.simulate(system, road, speed=speed, t=T, outputs=["stroke", "tire_force"])
    for w in caught:
        print("linear model warns:", str(w.message)[:160], "...")
    model = car.with_limits(top_out=top_out, lift_off=True)
    resp = ss.simulate(model, road, speed=speed, t=T,
                       outputs=["stroke", "tire_load", "top_out_force", "body_accel"])
    tops = [e for e in resp.events if e.kind == "top_out"]
    flights = [e for e in resp.events if e.kind == "lift_off"]
    print(f"with the top-out stop and lift-off ({resp.method!r} engine) at {worst:g} mph: {len(tops)} top-out "
          f"contacts, peak force {max((e.peak_force for e in tops), default=0.0):.0f} N; {len(flights)} flights, "
          f"{sum((e.end if e.end is not None else T[-1]) - e.start for e in flights):.3f} s in the air")
    print(f"  peak extension: linear {linear.output('stroke').max() / INCH:.2f} in, with the stop "
          f"{resp.output('stroke').max() / INCH:.2f} in (limit {top_out.clearance / INCH:.0f} in)")

    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5))
    axes[0].plot(SPEEDS_MPH, peaks / INCH, "o-", ms=3, label="linear, physical dampers")
    axes[0].axhline(top_out.clearance / INCH, color="k", ls="--", lw=0.8, label="2 in extension limit")
    axes[0].axvline(worst, color="C3", lw=0.8, label=f"{worst:g} mph")
    axes[0].set_xlabel("speed [mph]")
    axes[0].set_ylabel("peak shock extension [in]")
    axes[0].set_title("Where the paper car tops out")
    axes[1].plot(T, linear.output("stroke") / INCH, label="linear")
    axes[1].plot(T, resp.output("stroke") / INCH, label="top-out stop + lift-off")
    axes[1].axhline(top_out.clearance / INCH, color="k", ls="--", lw=0.8)
    for e in tops:
        axes[1].axvspan(e.start, T[-1] if e.end is None else e.end, color="C3", alpha=0.2, lw=0)
    axes[1].set_xlabel("time [s]")
    axes[1].set_ylabel("shock extension past equilibrium [in]")
    axes[1].set_title(f"Paper road at {worst:g} mph (red: on the top-out stop)")
    for ax in axes:
        ax.legend(fontsize=8)
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    written = [output_dir / "paper_car_top_out.png"]
    fig.savefig(written[0], dpi=110)
    print("wrote", *written)
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None, help="folder for the outputs (default: temporary)")
    folder = parser.parse_args().output_dir or Path(tempfile.mkdtemp(prefix="paper_top_out_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
