"""Tune the Mini-Baja's front shock: spring rate x damping on an ISO 8608 class C road at 10 m/s.
==============================================================================================

What a Baja team can change on the front corner is the shock: the coil spring
(a catalogue of rates) and the damper's adjuster.  This script sweeps a
20 x 20 grid of shock spring rate and shock damping (both along the shock axis,
on the paper's A-arm linkage), simulates every design over the same 20 s of a
class C road at 10 m/s with the physical dampers, and maps

* ride comfort -- the ISO 2631-1 ``Wk``-weighted r.m.s. body acceleration ``a_w``;
* road holding -- the r.m.s. dynamic tire load over the static load;
* working space -- the peak suspension travel;

plus the static sag ``m_s g / k_s`` (a user metric: a softer spring always rides
better, but sits lower and leaves less travel), draws the carpet of comfort
against road holding and the Pareto front, then finds the most comfortable shock
whose sag, tire load r.m.s. and peak travel stay within limits.

Run ``python examples/tune_damping.py [--output-dir DIR]``; with the
environment variable ``SUSPENSION_SS_EXAMPLE_SMALL=1`` it runs a 5 x 5 grid
over 6 s in a few seconds.
"""

import argparse
import os
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss
from suspension_ss.plots.sweeps import carpet, pareto
from suspension_ss.sweeps import Metric, optimize, pareto_front, sweep

SMALL = os.environ.get("SUSPENSION_SS_EXAMPLE_SMALL") == "1"
ureg = ss.unit_registry()

N = 5 if SMALL else 20
DURATION = 6.0 if SMALL else 20.0
T = np.linspace(0.0, DURATION, int(round(DURATION / 1e-3)) + 1)  # dt = 1 ms
ROAD = ss.ISO8608Road("C", seed=2026)
SPEED = "10 m/s"
TIRE_LOAD_LIMIT = 0.12  # r.m.s. dynamic tire load / static load
TRAVEL_LIMIT = "1 in"  # peak suspension travel about static equilibrium
SAG_LIMIT = "3 in"  # static sag at the wheel
GRAVITY = 9.80665


def static_sag(response):
    """Static sag at the wheel (m) of every design of the stack: sprung weight over wheel rate."""
    return np.array([d.system.mass[0, 0] * GRAVITY / d.system.stiffness[0, 0] for d in response.model])


SAG = Metric("static_sag", static_sag, units="m", outputs=(), description="static sag at the wheel")


def front_corner(shock_stiffness, shock_damping):
    """The Mini-Baja front quarter car with a given shock spring and damper (physical dampers: zeta=None)."""
    return ss.QuarterCar.from_linkage(
        "5.4 slug", "0.30 slug", shock_stiffness, "75 lbf/in",
        mount_distance="8 in", arm_length="14 in", shock_angle="56 deg",
        shock_damping=shock_damping, tire_damping="110 kg/s", convention="paper",
        wheel_radius="0.5 ft", name="Mini-Baja front",
    )


def main(output_dir: Path) -> list[Path]:
    grid = {
        "shock_stiffness": np.linspace(150.0, 350.0, N) * ureg("lbf/in"),
        "shock_damping": np.linspace(300.0, 3000.0, N) * ureg("N s/m"),
    }
    metrics = ["a_w", "tire_load_rms", "travel_peak", SAG]
    ds = sweep(front_corner, grid, road=ROAD, speed=SPEED, t=T, metrics=metrics)
    print(f"swept {ds.sizes['shock_stiffness']} x {ds.sizes['shock_damping']} shocks over {DURATION:g} s "
          f"of a class C road at {SPEED}")

    sag_ok = ds["static_sag"] <= ureg(SAG_LIMIT).m_as("m")
    best = ds["a_w"].where(sag_ok).argmin(...)
    k, c = (float(ds[name][i]) for name, i in best.items())
    print(f"most comfortable cell with a sag within {SAG_LIMIT}: {k:.0f} lbf/in, {c:.0f} N s/m -> "
          f"a_w = {float(ds['a_w'][best]):.3f} m/s^2 ({ss.iso2631.comfort_label(float(ds['a_w'][best]))})")

    front = pareto_front(ds.where(sag_ok), minimize=["a_w", "tire_load_rms"])
    print(f"\nPareto front of comfort and road holding (sag within {SAG_LIMIT}): {front.sizes['design']} of "
          f"{ds['a_w'].size} designs")
    print(front[["a_w", "tire_load_rms", "travel_peak", "static_sag"]].to_dataframe().round(4).to_string())

    res = optimize(
        front_corner,
        {"shock_stiffness": ("150 lbf/in", "350 lbf/in"), "shock_damping": ("300 N s/m", "3000 N s/m")},
        objective="a_w",
        constraints={"tire_load_rms": TIRE_LOAD_LIMIT, "travel_peak": TRAVEL_LIMIT, SAG: SAG_LIMIT},
        road=ROAD, speed=SPEED, t=T, x0={"shock_stiffness": "250 lbf/in", "shock_damping": "1500 N s/m"},
    )
    k_opt, c_opt = res.parameters["shock_stiffness"], res.parameters["shock_damping"]
    print(f"\noptimum ({res.message}, {res.n_evaluations} designs evaluated):")
    print(f"  shock spring {k_opt:.1f~}, damper {c_opt:.0f~}")
    print(f"  a_w = {res.metrics['a_w']:.3f} m/s^2, tire load r.m.s. = {res.metrics['tire_load_rms']:.3f} "
          f"(limit {TIRE_LOAD_LIMIT}), travel peak = {res.metrics['travel_peak'] / 0.0254:.3f} in "
          f"(limit {TRAVEL_LIMIT}), sag = {res.metrics['static_sag'] / 0.0254:.3f} in (limit {SAG_LIMIT})")

    written = []
    fig, axes = plt.subplots(1, 2, figsize=(13, 5))
    carpet(ds, x="a_w", y="tire_load_rms", ax=axes[0], chosen=res, label="shock designs")
    carpet(ds, x="shock_stiffness", y="shock_damping", metric="a_w", ax=axes[1], chosen=res)
    fig.tight_layout()
    written.append(output_dir / "carpet.png")
    fig.savefig(written[-1], dpi=110)

    fig, ax = plt.subplots(figsize=(7, 5))
    pareto(ds.where(sag_ok), x="a_w", y="tire_load_rms", front=front, chosen=res, ax=ax)
    # the optimum lies between the grid's points, so it may beat the grid's own front: say so
    ax.lines[-1].set_label("optimum (between the grid's points)")
    ax.axhline(TIRE_LOAD_LIMIT, color="k", linestyle=":", linewidth=0.8, label="tire load limit")
    ax.legend(fontsize=8)
    written.append(output_dir / "pareto.png")
    fig.savefig(written[-1], dpi=110)

    written.append(output_dir / "pareto_front.csv")
    front.to_dataframe().to_csv(written[-1])
    for path in written:
        print(f"wrote {path}")
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None,
                        help="folder for the figures and the table (default: a new temporary folder)")
    args = parser.parse_args()
    folder = args.output_dir or Path(tempfile.mkdtemp(prefix="tune_damping_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
