"""Ride comfort and road holding of the Mini-Baja on ISO 8608 random roads.
========================================================================

For road classes C and D at several speeds this script answers the three
questions a suspension engineer asks of a design, each in one call:

* comfort: the ISO 2631-1 weighted body acceleration a_w (Wk), by spectrum
  (``ss.spectral_response``) and, as a check, from a simulated record
  (``ss.iso2631.evaluate``);
* road holding: the dynamic tire load RMS relative to the static load;
* travel: the suspension travel RMS.

It prints the tables and plots the weighted and unweighted body-acceleration
PSDs.  Run ``python examples/ride_comfort.py [--output-dir DIR]``.
"""

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss

SPEEDS = (5.0, 10.0, 15.0)  # m/s
CLASSES = ("C", "D")


def main(output_dir: Path) -> list[Path]:
    car = ss.QuarterCar.mini_baja()
    model = car.modal()
    static = model.system.static_outputs["tire_force"]
    print(f"{car.name}: static tire load {static:.1f} N; modal damping ratios {car.zeta}\n")
    print(" class  speed   a_w [m/s^2]  comfort (ISO 2631-1 Annex C)   tire load RMS/static   travel RMS [mm]")
    spectra = {}
    for road_class in CLASSES:
        road = ss.ISO8608Road(road_class, seed=1)
        for v in SPEEDS:
            spec = ss.spectral_response(model, road, speed=v)
            a_w = spec.weighted_rms("body_accel", "Wk")
            spectra[road_class, v] = spec
            print(f"   {road_class}   {v:5.1f}    {a_w:8.3f}     {ss.iso2631.comfort_label(a_w):28s}"
                  f"   {spec.rms('tire_force') / static:10.3f}          {1e3 * spec.rms('suspension_travel'):8.2f}")

    # a check of the spectral a_w by a time record over one realisation of the class C road
    v, dt = 10.0, 1e-3
    t = np.arange(0.0, 40.0, dt)
    road = ss.ISO8608Road("C", length=400.0, seed=1)
    resp = ss.simulate(model, road, speed=v, t=t, outputs=["body_accel", "tire_force"], return_states=False)
    comfort = ss.iso2631.evaluate(resp, output="body_accel", weighting="Wk")
    holding = ss.road_holding(resp)
    spec = ss.spectral_response(model, road, speed=v)
    print(f"\nClass C at {v:g} m/s, one 40 s record: a_w = {comfort.a_w:.3f} m/s^2 "
          f"(spectral {spec.weighted_rms('body_accel'):.3f}), VDV = {comfort.vdv:.3f} m/s^1.75, "
          f"crest factor {comfort.crest_factor:.2f}; tire load RMS/static = {holding.rms_ratio:.3f} "
          f"(spectral {spec.rms('tire_force') / static:.3f}), airborne time {holding.airborne_time:.2f} s")

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (road_class, v), spec in spectra.items():
        if road_class != "C":
            continue
        f, g = spec.psd("body_accel")
        w = ss.iso2631.weighting_factor("Wk", f)
        (line,) = ax.loglog(f, g, lw=1.0, alpha=0.6, label=f"unweighted, {v:g} m/s")
        ax.loglog(f, w**2 * g, color=line.get_color(), lw=2.0, label=f"Wk weighted, {v:g} m/s")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("body acceleration PSD [(m/s^2)^2/Hz]")
    ax.set_title("Mini-Baja on an ISO 8608 class C road")
    ax.set_xlim(0.1, 100)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    output_dir.mkdir(parents=True, exist_ok=True)
    path = output_dir / "ride_comfort_psd.png"
    fig.savefig(path, dpi=120)
    print(f"\nwrote {path}")
    return [path]


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=Path(tempfile.gettempdir()) / "suspension_ss_examples")
    main(parser.parse_args().output_dir)
