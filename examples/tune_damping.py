"""Tune the Mini-Baja's front shock: spring rate x damping on an ISO 8608 class C road at 10 m/s.
==============================================================================================

What a Baja team can change on the front corner is the shock: the coil spring
(a catalogue of rates) and the damper's adjuster.  This script sweeps a 20 x 20
grid of shock spring rate and damping (along the shock axis, on the paper's
A-arm linkage) over the same 20 s of a class C road at 10 m/s with the physical
dampers, and maps ride comfort ``a_w`` (ISO 2631-1, ``Wk``), road holding
``tire_load_rms`` (dynamic over static tire load), the shock stroke r.m.s.
``"rms:stroke"`` and the static sag (a user metric: a softer spring rides better
but sits lower).  ``ss.best_design`` then picks the most comfortable shock within
a tire-load, a stroke and a sag limit, and the carpet and the Pareto front of
the feasible cells mark it.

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

SMALL = os.environ.get("SUSPENSION_SS_EXAMPLE_SMALL") == "1"
N, DURATION = (5, 6.0) if SMALL else (20, 20.0)
ureg = ss.unit_registry()
# upper bounds; the stroke is the shock's length change along its axis, (8/14) cos 56 deg = 0.32 of the
# suspension travel
LIMITS = {"tire_load_rms": 0.12, "rms:stroke": "0.1 in", "static_sag": "3 in"}


def static_sag(response):
    """Static sag at the wheel (m) of every design of the stack: sprung weight over wheel rate."""
    return np.array([d.system.mass[0, 0] * 9.80665 / d.system.stiffness[0, 0] for d in response.model])


def front_corner(shock_stiffness, shock_damping):
    """The Mini-Baja front quarter car with a given shock spring and damper (physical dampers)."""
    return ss.QuarterCar.from_linkage(
        "5.4 slug", "0.30 slug", shock_stiffness, "75 lbf/in", mount_distance="8 in", arm_length="14 in",
        shock_angle="56 deg", shock_damping=shock_damping, tire_damping="110 kg/s", convention="paper",
        wheel_radius="0.5 ft", name="Mini-Baja front")


def main(output_dir: Path) -> list[Path]:
    grid = {"shock_stiffness": np.linspace(150.0, 350.0, N) * ureg("lbf/in"),
            "shock_damping": np.linspace(300.0, 3000.0, N) * ureg("N s/m")}
    sag = ss.sweeps.Metric("static_sag", static_sag, units="m", outputs=(), description="static sag at the wheel")
    ds = ss.sweep(front_corner, grid, road=ss.ISO8608Road("C", seed=2026), speed="10 m/s",
                  t=np.linspace(0.0, DURATION, int(round(DURATION / 1e-3)) + 1),
                  metrics=["a_w", "tire_load_rms", "rms:stroke", sag])
    best = ss.best_design(ds, objective="a_w", constraints=LIMITS)
    print(f"{best.n_feasible} of {ds['a_w'].size} shocks meet {LIMITS}; the most comfortable: "
          f"{best.parameters['shock_stiffness']:.0f} lbf/in, {best.parameters['shock_damping']:.0f} N s/m, "
          f"a_w = {best.value:.3f} m/s^2 ({ss.iso2631.comfort_label(best.value)})")
    print({k: round(v, 4) for k, v in best.metrics.items()})
    front = ss.pareto_front(ds.where(ds["feasible"]), minimize=["a_w", "tire_load_rms"])
    print(front[["a_w", "tire_load_rms", "rms:stroke", "static_sag"]].to_dataframe().round(4).to_string())

    fig, axes = plt.subplots(1, 3, figsize=(18, 5))
    carpet(ds, x="a_w", y="tire_load_rms", ax=axes[0], chosen=best, label="shock designs")
    carpet(ds, x="shock_stiffness", y="shock_damping", metric="a_w", ax=axes[1], chosen=best)
    pareto(ds.where(ds["feasible"]), x="a_w", y="tire_load_rms", front=front, chosen=best, ax=axes[2])
    fig.tight_layout()
    written = [output_dir / "tuning.png", output_dir / "pareto_front.csv"]
    fig.savefig(written[0], dpi=110)
    front.to_dataframe().to_csv(written[1])
    print("wrote", *written)
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None, help="folder for the outputs (default: temporary)")
    folder = parser.parse_args().output_dir or Path(tempfile.mkdtemp(prefix="tune_damping_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
