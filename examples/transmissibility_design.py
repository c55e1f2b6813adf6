"""Design transmissibility curves for the paper's Mini-Baja front quarter car.
===========================================================================

The modal damping ratios are the design variable: this script draws the body
displacement transmissibility for a family of ratios (every mode at the same
zeta, plus the paper's own (0.5, 0.15)), the three ride transmissibilities
(comfort, rattle space, road holding) of the modal model against the model
with the physical dampers, and a Bode diagram; it prints the resonance peaks.

Run ``python examples/transmissibility_design.py [--output-dir DIR]``.
"""

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

from suspension_ss import QuarterCar, transmissibility
from suspension_ss.plots.frequency import (
    bode_plot,
    plot_damping_family,
    plot_ride_transmissibility,
)

ZETAS = [0.1, 0.2, 0.3, 0.5, 0.7, 1.0, (0.5, 0.15)]


def main(output_dir: Path) -> list[Path]:
    car = QuarterCar.mini_baja()
    model = car.modal()
    print(f"{car.name}: natural frequencies {np.round(model.natural_frequencies_hz, 3)} Hz, "
          f"modal damping ratios {model.damping_ratios.round(3).tolist()}")

    f = np.logspace(-1, 2, 1200)
    print("\n zeta            body peak |T|  at f [Hz]   |T| at 5 Hz   tire deflection peak")
    for zeta in ZETAS:
        m = car.modal(zeta)
        body = np.abs(transmissibility(m, f, "body"))
        tire = np.abs(transmissibility(m, f, "tire_deflection"))
        k = int(np.argmax(body))
        print(f" {zeta!s:14s}  {body[k]:12.3f}  {f[k]:9.3f}   {abs(transmissibility(m, 5.0)):11.4f}"
              f"   {tire.max():10.3f}")

    written = []
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    plot_damping_family(car, ZETAS, f, "body", ax=axes[0])
    plot_damping_family(car, ZETAS, f, "body_accel", ax=axes[1])
    fig.tight_layout()
    written.append(output_dir / "design_transmissibility.png")
    fig.savefig(written[-1], dpi=120)

    fig = plot_ride_transmissibility(model, f, label="modal damping (0.5, 0.15)")
    plot_ride_transmissibility(car.system(), f, axes=fig.axes, label="physical dampers 700, 110 kg/s")
    written.append(output_dir / "ride_transmissibility.png")
    fig.savefig(written[-1], dpi=120)

    fig = bode_plot(model, 2 * np.pi * f, output=["body", "tire_force"])
    written.append(output_dir / "bode_body_tire_force.png")
    fig.savefig(written[-1], dpi=120)
    for path in written:
        print(f"wrote {path}")
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None,
                        help="folder for the figures (default: a new temporary folder)")
    args = parser.parse_args()
    folder = args.output_dir or Path(tempfile.mkdtemp(prefix="transmissibility_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
