"""Design transmissibility curves for the paper's Mini-Baja front quarter car.
===========================================================================

The modal damping ratios are the design variable: the resonance peaks of the
body and tire-deflection transmissibilities for a family of ratios (every mode at
the same zeta, plus the paper's (0.5, 0.15)) by ``ss.transmissibility_peaks``
(NaN: the mode has no peak on that output), then the damping family, the ride
transmissibilities of the modal model against the physical dampers, and a Bode diagram.

Run ``python examples/transmissibility_design.py [--output-dir DIR]``.
"""

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss
from suspension_ss.plots.frequency import bode_plot, plot_damping_family, plot_ride_transmissibility

ZETAS = [0.1, 0.2, 0.3, 0.5, 0.7, 1.0, (0.5, 0.15)]


def main(output_dir: Path) -> list[Path]:
    car, f = ss.QuarterCar.mini_baja(), np.logspace(-1, 2, 1200)
    print(" zeta            body peaks |T| at f [Hz]            tire deflection peaks |T|")
    for zeta in ZETAS:
        body, tire = (ss.transmissibility_peaks(car.modal(zeta), out) for out in ("body", "tire_deflection"))
        print(f" {zeta!s:14s} {np.round(body.magnitude, 3)} at {np.round(body.frequency, 2)}   "
              f"{np.round(tire.magnitude, 3)}")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, out in zip(axes, ("body", "body_accel")):
        plot_damping_family(car, ZETAS, f, out, ax=ax)
    fig.tight_layout()
    figures = {"design_transmissibility": fig}
    figures["ride_transmissibility"] = plot_ride_transmissibility(car.modal(), f, label="modal damping (0.5, 0.15)")
    plot_ride_transmissibility(car.system(), f, axes=figures["ride_transmissibility"].axes,
                               label="physical dampers 700, 110 kg/s")
    figures["bode_body_tire_force"] = bode_plot(car.modal(), 2 * np.pi * f, output=["body", "tire_force"])
    written = [output_dir / f"{name}.png" for name in figures]
    for path, fig in zip(written, figures.values()):
        fig.savefig(path, dpi=120)
        print(f"wrote {path}")
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None, help="folder for the figures (default: temporary)")
    folder = parser.parse_args().output_dir or Path(tempfile.mkdtemp(prefix="transmissibility_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
