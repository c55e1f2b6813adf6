"""Modal model or full state? The Mini-Baja's front corner both ways.
=====================================================================

The paper's modal model (assumed modal damping ratios 0.5, 0.15), the modal model
with the dampers' projected damping (``car.system().modal()``) and the full-state
model with the physical dampers (``car.system()``): their body-transmissibility
peaks (``ss.transmissibility_peaks``) and, over the paper's bump road at 10 mph,
the r.m.s. and peak of body, stroke and tire force (``resp.rms``, ``resp.peak``).

Run ``python examples/modal_vs_full_state.py [--output-dir DIR]``.
"""

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss


def main(output_dir: Path) -> list[Path]:
    car, t = ss.QuarterCar.mini_baja(), np.linspace(0.0, 2.0, 4001)  # 0.5 ms: the dampers' fast pole
    models = {"modal, paper ratios": car.modal(), "modal, projected": car.system().modal(),
              "full state": car.system()}
    fig, ax = plt.subplots(figsize=(8, 4))
    for label, model in models.items():
        peaks = ss.transmissibility_peaks(model, "body")
        resp = ss.simulate(model, ss.paper_road(), speed="10 mph", t=t)
        print(f"{label:20s} body |T| peaks {np.round(peaks.magnitude, 3)} at {np.round(peaks.frequency, 2)} Hz")
        for name in ("body", "stroke", "tire_force"):
            print(f"{'':20s} {name:10s} rms {resp.rms(name):9.4g}   peak {resp.peak(name).magnitude:9.4g} "
                  f"{model.system.output_unit(name)}")
        ax.plot(t, resp.output("body"), label=label)
    ax.set(xlabel="time [s]", ylabel="body [m]", title="Body over the paper's road at 10 mph")
    ax.legend()
    fig.tight_layout()
    path = output_dir / "modal_vs_full_state.png"
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")
    return [path]


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None, help="folder for the figure (default: temporary)")
    folder = parser.parse_args().output_dir or Path(tempfile.mkdtemp(prefix="modal_vs_full_state_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
