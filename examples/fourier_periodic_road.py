"""The paper's Figure 4 (a truncated Fourier series), then a periodic steady state by superposition.
=================================================================================================

1. Decompose the paper's forcing F(t) = 100 (sin^3(w t) cos(w t))^4, T = pi,
   for n_max = 8, 12, 15 and 20, print the coefficients and draw F, G and the
   error: F is a degree-16 trigonometric polynomial, so G is exact from n_max = 16.
2. Drive the Mini-Baja quarter car over a periodic version of the paper's road,
   bumps 0.3 ft high every 10 ft, ``|sin(pi x / 10 ft)|^11``, at 10 mph: the steady
   state is the sum of the harmonic responses H(n w0) of the Fourier terms
   (the solution the paper leaves "to the reader").  It is checked against a
   long simulation started from rest, once the transient has died away.

Run ``python examples/fourier_periodic_road.py [--output-dir DIR]``.
"""

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import control as ct
import matplotlib.pyplot as plt
import numpy as np

from suspension_ss import QuarterCar, fourier_series, periodic_response, to_si
from suspension_ss.analysis.fourier import FIGURE4_PERIOD, figure4_forcing
from suspension_ss.plots.frequency import plot_fourier_reconstruction


def figure4(output_dir: Path) -> Path:
    series = [fourier_series(figure4_forcing, FIGURE4_PERIOD, n) for n in (8, 12, 15, 20)]
    g = series[-1]
    print("Figure 4: T = pi, w = 2, n_max = 20")
    print("  n        a_n            b_n")
    for n in range(g.n_max + 1):
        print(f" {n:2d}  {g.a[n]: .8f}  {g.b[n]: .2e}")
    for s in series:
        print(f" n_max = {s.n_max:2d}: max |G - F| = {np.max(np.abs(s.residual(figure4_forcing))):.3g}")
    fig = plot_fourier_reconstruction(series, figure4_forcing)
    path = output_dir / "figure4_fourier.png"
    fig.savefig(path, dpi=120)
    return path


def periodic_road(output_dir: Path) -> Path:
    model = QuarterCar.mini_baja().modal()
    spacing, height, speed = (to_si("10 ft", "length", "spacing"), to_si("0.3 ft", "length", "height"),
                              to_si("10 mph", "speed", "speed"))

    def profile(x):
        return height * np.abs(np.sin(np.pi * x / spacing)) ** 11

    period = spacing / speed
    print(f"\nPeriodic road: a bump every {spacing:.4g} m at {speed:.4g} m/s, period {period:.4g} s "
          f"({1 / period:.3g} Hz, near the body mode {model.natural_frequencies_hz[0]:.3g} Hz)")

    # the transient decays as exp(-zeta w t), slowest for the body mode: 1e-10 after ln(1e10)/(zeta w)
    settle = np.log(1e10) / np.min(model.modal_damping / 2)
    dt = 1e-3
    t = np.arange(0.0, settle + 2 * period, dt)
    steady = periodic_response(model, profile, spacing, t, n_max=20, speed=speed)
    sim = ct.forced_response(model.state_space(), T=t, U=profile(speed * t), squeeze=False)
    late = t >= settle
    for name in ("body", "wheel", "stroke", "tire_deflection"):
        a = np.asarray(sim.outputs)[list(sim.output_labels).index(name), late]
        b = steady.outputs[list(steady.output_labels).index(name), late]
        print(f" {name:16s} peak-to-peak {np.ptp(b) * 1000:7.2f} mm; simulation after {settle:.2f} s "
              f"differs by {np.max(np.abs(a - b)) / np.ptp(b):.1e} of it (FOH, dt = {dt:g} s)")
    force = steady.outputs[list(steady.output_labels).index("tire_force")]
    print(f" dynamic tire force between {force.min():.0f} and {force.max():.0f} N")

    show = t <= 2 * period
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    top.plot(t[show], 1000 * steady.inputs[0, show], "k", lw=2, alpha=0.35, label="road (Fourier series)")
    for name in ("body", "wheel", "stroke"):
        top.plot(t[show], 1000 * steady.outputs[list(steady.output_labels).index(name), show], label=name)
    top.plot(t[show], 1000 * np.asarray(sim.outputs)[list(sim.output_labels).index("body"), show], ":",
             color="C0", label="body, simulated from rest")
    top.set_ylabel("displacement [mm]")
    top.legend(fontsize=8)
    top.grid(True, alpha=0.3)
    top.set_title("Mini-Baja steady state over periodic bumps (10 ft, 0.3 ft, 10 mph)")
    bottom.plot(t[show], force[show], color="C3")
    bottom.set_ylabel("dynamic tire force [N]")
    bottom.set_xlabel("time t [s]")
    bottom.grid(True, alpha=0.3)
    fig.tight_layout()
    path = output_dir / "periodic_road_steady_state.png"
    fig.savefig(path, dpi=120)
    return path


def main(output_dir: Path) -> list[Path]:
    written = [figure4(output_dir), periodic_road(output_dir)]
    for path in written:
        print(f"wrote {path}")
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None,
                        help="folder for the figures (default: a new temporary folder)")
    args = parser.parse_args()
    folder = args.output_dir or Path(tempfile.mkdtemp(prefix="fourier_road_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
