"""The Mini-Baja lands a 1 m drop: tire lift-off, bump-stop contact, peak forces, bottoming.
=========================================================================================

A Baja car leaves a jump and lands flat.  ``car.with_limits(...)`` gives the
paper's front quarter car a urethane bump stop 3 in of bump travel from static
equilibrium (2000 lbf/in, 2000 N s/m, 1.5 in of usable compression), a top-out
stop 2 in in rebound and a tire that can leave the ground;
``model.dropped_from(1 m)`` releases it at rest with every internal force zero,
so body and wheel fall together at ``g`` until the tire touches, at
``sqrt(2 h / g)`` = 0.4516 s (the suspension hangs on its top-out stop in the
air, the spring's push and the stop's pull in balance).  :func:`suspension_ss.simulate` runs it with the
exact event-driven engine and lists every contact (``resp.events``).

The script prints the events, whether the suspension bottoms (reaches the bump
stop) and whether it crushes the stop past its usable compression, the peak
stop force and the peak tire load, and plots the travel, the forces and the
body acceleration.

Run ``python examples/mini_baja_drop.py [--output-dir DIR]``.
"""

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss

HEIGHT = 1.0  # drop height, m (tire bottom above the road)
G = 9.80665
STOP = ss.BumpStop("3 in", "2000 lbf/in", "2000 N s/m")
STOP_LENGTH = 1.5 * 0.0254  # usable compression of the urethane stop (m): past it, metal on metal
TOP_OUT = ss.TopOut("2 in", "2000 lbf/in")


def main(output_dir: Path) -> list[Path]:
    car = ss.QuarterCar.mini_baja()
    model = car.with_limits(bump_stop=STOP, top_out=TOP_OUT, lift_off=True).dropped_from(HEIGHT)
    t = np.linspace(0.0, 1.5, 1501)  # 1 ms: ten steps per period of the 12 Hz wheel hop, and finer
    resp = ss.simulate(model, ss.roads.Flat(), speed="5 m/s", t=t)
    print(f"{model.name} dropped from {HEIGHT:g} m, simulated by the {resp.method!r} engine")
    print(f"  first touchdown expected at sqrt(2h/g) = {np.sqrt(2 * HEIGHT / G):.4f} s")
    for e in resp.events:
        end = "(still on)" if e.end is None else f"to {e.end:.4f} s"
        peak = "" if e.peak_force is None else f", peak force {e.peak_force:.0f} N"
        print(f"  {e.kind:9s} {e.name:16s} from {e.start:.4f} s {end}{peak}")

    travel = resp.output("suspension_travel")
    stops = [e for e in resp.events if e.kind == "bump_stop"]
    bottoms = bool(stops)
    penetration = max(0.0, -travel.min() - STOP.clearance)
    print(f"bottoms (meets the bump stop): {'yes' if bottoms else 'no'}; deepest travel {travel.min() * 1000:.1f} mm "
          f"(the stop sits at -{STOP.clearance * 1000:.1f} mm), stop compressed {penetration * 1000:.1f} mm of its "
          f"{STOP_LENGTH * 1000:.1f} mm: {'crushed, metal on metal' if penetration > STOP_LENGTH else 'within it'}")
    stop_peak = max((e.peak_force for e in stops), default=0.0)
    print(f"peak bump-stop force {stop_peak:.0f} N (at the first instant of contact, the damper's c v: located "
          f"between the samples, whose largest is {resp.output('bump_stop_force').max():.0f} N), peak tire load "
          f"{resp.output('tire_load').max():.0f} N ({resp.output('tire_load').max() / car.static_tire_load:.1f} "
          f"times the static {car.static_tire_load:.0f} N), peak body acceleration "
          f"{resp.output('body_accel').max() / G:.1f} g")

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    axes[0].plot(t, travel * 1000, label="suspension travel")
    axes[0].axhline(-STOP.clearance * 1000, color="k", ls="--", lw=0.8, label="bump stop")
    axes[0].axhline(TOP_OUT.clearance * 1000, color="k", ls=":", lw=0.8, label="top-out")
    axes[0].set_ylabel("travel [mm]")
    axes[1].plot(t, resp.output("tire_load"), label="tire load")
    axes[1].plot(t, resp.output("bump_stop_force"), label="bump-stop force")
    axes[1].plot(t, resp.output("top_out_force"), label="top-out force")
    axes[1].set_ylabel("force [N]")
    axes[2].plot(t, resp.output("body_accel") / G)
    axes[2].set_ylabel("body acceleration [g]")
    axes[2].set_xlabel("time [s]")
    for e in resp.events:
        if e.kind == "lift_off":
            for ax in axes:
                ax.axvspan(e.start, t[-1] if e.end is None else e.end, color="0.9", zorder=0)
    for ax in axes[:2]:
        ax.legend(loc="upper right", fontsize=8)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[0].set_title(f"Mini-Baja quarter car dropped from {HEIGHT:g} m (grey: tire in the air)")
    fig.tight_layout()
    written = [output_dir / "drop_landing.png"]
    fig.savefig(written[0], dpi=110)
    print("wrote", *written)
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None, help="folder for the outputs (default: temporary)")
    folder = parser.parse_args().output_dir or Path(tempfile.mkdtemp(prefix="mini_baja_drop_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
