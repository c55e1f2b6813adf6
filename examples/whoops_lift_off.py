"""A whoops section: the tire leaves the ground and lands, bump after bump.
==========================================================================

Whoops are rolling bumps a few metres apart, the section of a Baja course that
throws the wheels into the air.  Here the paper's front quarter car crosses
ten 15 cm whoops 3 m apart at 8 m/s (2.7 bumps a second).  The linear model's
tire pulls the wheel down onto the back of each bump -- its dynamic tire force
falls far below minus the static load, a pull no tire can give, and
:func:`suspension_ss.simulate` says so (a ``LinearityWarning``).  The same car
from ``car.with_limits(bump_stop=..., lift_off=True)`` lets the wheel fly: its
total tire load ``tire_load`` stays at zero in the air, and every flight is an
event with its lift-off and landing times; the metric ``airborne_time`` sums
them (:func:`suspension_ss.sweep` reports it per design).

Run ``python examples/whoops_lift_off.py [--output-dir DIR]``.
"""

import argparse
import tempfile
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss

SPEED = 8.0  # m/s
WHOOPS = ss.roads.SineBumpTrain(amplitude=0.15, period=3.0, power=2, length=30.0, start=4.0)
T = np.linspace(0.0, 5.0, 5001)  # 1 ms


def main(output_dir: Path) -> list[Path]:
    car = ss.QuarterCar.mini_baja()
    f0 = car.static_tire_load
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ss.LinearityWarning)
        linear = ss.simulate(car.system(), WHOOPS, speed=SPEED, t=T, outputs=["tire_force", "suspension_travel"])
    for w in caught:
        print("linear model warns:", str(w.message)[:200], "...")
    model = car.with_limits(bump_stop=ss.BumpStop("3 in", "2000 lbf/in", "2000 N s/m"), lift_off=True)
    resp = ss.simulate(model, WHOOPS, speed=SPEED, t=T,
                       outputs=["tire_load", "tire_force", "suspension_travel", "wheel", "bump_stop_force"])
    flights = [e for e in resp.events if e.kind == "lift_off"]
    airborne = sum((T[-1] if e.end is None else e.end) - e.start for e in flights)
    print(f"{model.name} over {WHOOPS.length / WHOOPS.period:.0f} whoops at {SPEED:g} m/s ({resp.method!r} engine):")
    print(f"  linear model: dynamic tire force down to {linear.output('tire_force').min():.0f} N, "
          f"{-linear.output('tire_force').min() / f0:.2f} times the static load {f0:.0f} N (a pull)")
    print(f"  with lift-off: tire load never below {resp.output('tire_load').min():.1f} N; {len(flights)} flights, "
          f"{airborne:.3f} s in the air ({airborne / T[-1]:.0%} of the run), the longest "
          f"{max(((T[-1] if e.end is None else e.end) - e.start for e in flights), default=0.0):.3f} s")
    stops = [e for e in resp.events if e.kind == "bump_stop"]
    print(f"  {len(stops)} bump-stop contacts, peak {max((e.peak_force for e in stops), default=0.0):.0f} N; "
          f"peak landing tire load {resp.output('tire_load').max():.0f} N")

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(T, f0 + linear.output("tire_force"), label="linear: static + dynamic tire force")
    axes[0].plot(T, resp.output("tire_load"), label="with lift-off: tire load")
    axes[0].axhline(0.0, color="k", lw=0.8)
    axes[0].set_ylabel("tire load [N]")
    s = SPEED * T
    axes[1].plot(T, WHOOPS.elevation(s) * 100, color="0.4", label="road")
    axes[1].plot(T, resp.output("wheel") * 100, label="wheel centre (from its static position)")
    axes[1].set_ylabel("height [cm]")
    axes[1].set_xlabel("time [s]")
    for e in flights:
        for ax in axes:
            ax.axvspan(e.start, T[-1] if e.end is None else e.end, color="C1", alpha=0.15, lw=0)
    for ax in axes:
        ax.legend(fontsize=8, loc="upper right")
        ax.grid(True, alpha=0.3)
    axes[0].set_title(f"Whoops at {SPEED:g} m/s (orange: tire in the air, {airborne:.2f} s in all)")
    fig.tight_layout()
    written = [output_dir / "whoops_lift_off.png"]
    fig.savefig(written[0], dpi=110)
    print("wrote", *written)
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None, help="folder for the outputs (default: temporary)")
    folder = parser.parse_args().output_dir or Path(tempfile.mkdtemp(prefix="whoops_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
