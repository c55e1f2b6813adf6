"""The paper's Mini-Baja quarter-car worksheet (Figures 5-9), end to end.
======================================================================

Modes of the front quarter car, the sin^11 bump road at 10 mph, the response by
the paper's impulse convolution per mode and by python-control's lsim, and the
Figure 9 plot with the shock's maximum-extension check (the corrected shock
extension, and the sheet's by ``convention="paper"``).

Run:  python examples/mini_baja_quarter_car.py [--output-dir FOLDER]
(figures go to a new temporary folder unless one is given).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

import suspension_ss as ss
from suspension_ss.paper.figure9 import paper_figure9

FT, INCH = 0.3048, 0.0254


def main(output_dir: str | None = None) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from suspension_ss.plots.time import plot_figure9, plot_response

    folder = Path(output_dir) if output_dir else Path(tempfile.mkdtemp(prefix="mini_baja_"))
    folder.mkdir(parents=True, exist_ok=True)

    # Figures 5-7: parameters, mass and stiffness, modes
    car = ss.QuarterCar.mini_baja()
    modal = car.modal()
    print(f"{car.name}: k_s = {car.suspension_stiffness:.6g} N/m (the sheet's (l1/l2) k_shock cos theta), "
          f"k_t = {car.tire_stiffness:.6g} N/m")
    print("natural frequencies:", np.round(modal.natural_frequencies, 3), "rad/s =",
          np.round(modal.natural_frequencies_hz, 3), "Hz   (paper: 8.705, 74.98 rad/s)")
    print("mode shapes M^-1/2 P [kg^-0.5]:\n", np.round(modal.mode_shapes, 3),
          "\n   (paper: [[0.112, -0.012], [0.052, 0.475]])")
    print("damping ratios:", modal.damping_ratios, " damped frequencies w sqrt(1 - zeta^2) (errata 1):",
          np.round(modal.damped_frequencies, 3), "rad/s")

    # Figure 6: the road, as a function of distance and in time at 10 mph
    road = ss.paper_road()
    t = np.linspace(0.0, 2.0, 2001)  # the sheet's 0.04 s step is too coarse for 11.9 Hz
    print(f"road: sin^11 bumps every 10 ft, +-0.3 ft, over the first {road.length:.2f} m (4 s at 10 mph)")

    # Figures 7-8: impulse convolution per mode (the paper's method) and lsim, compared
    conv = ss.simulate(modal, road, speed="10 mph", t=t, method="convolution")
    lsim = ss.simulate(modal, road, speed="10 mph", t=t, method="lsim")
    for name in ("body", "wheel", "stroke"):
        diff = np.max(np.abs(conv.output(name) - lsim.output(name))) / np.max(np.abs(lsim.output(name)))
        print(f"  {name:7s} convolution vs lsim: {diff:.2e} of peak (both O(dt^2))")

    # Figure 9, with the extension limit: the shock's length change along its axis (the A-arm pivots on the
    # chassis), and the sheet's own b - a by name (erratum 8: it "extends" the shock when the car rises rigidly)
    data = paper_figure9(car)
    print(data.summary())
    sheet = paper_figure9(car, convention="paper")
    print(f"the sheet's b - a (convention='paper'): peak {(sheet.exceedance.peak - sheet.equilibrium) / INCH:.3f} in, "
          f"the shock's own: {(data.exceedance.peak - data.equilibrium) / INCH:.3f} in")

    written = []
    fig, ax = plt.subplots(figsize=(7, 3))
    s = np.linspace(0, 25, 2001)
    ax.plot(s / FT, road.elevation(s) / FT)
    ax.set_xlabel("distance [ft]")
    ax.set_ylabel("elevation [ft]")
    ax.set_title("Road profile: 0.3 ft sin^11 bumps every 10 ft")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    written.append(folder / "road_profile.png")
    fig.savefig(written[-1], dpi=110)

    ax = plot_response(conv, ("body", "wheel", "road_elevation"), unit="ft")
    ax.set_title("Body and wheel by impulse convolution (10 mph)")
    written.append(folder / "response_convolution.png")
    ax.figure.savefig(written[-1], dpi=110)

    ax = plot_figure9(data)
    written.append(folder / "figure9.png")
    ax.figure.savefig(written[-1], dpi=110)
    for path in written:
        print("wrote", path)
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", help="folder for the figures (default: a new temporary folder)")
    main(parser.parse_args().output_dir)
