"""The Mini-Baja half car in heave and pitch: one road, both axles, the wheelbase delay exactly.
=============================================================================================

1. A single (1 - cos) bump at 10 mph: the rear tire meets it L / v = 0.341 s after
   the front, the body heaves and pitches; the road under each tire is drawn
   against time and against distance (where the two fall on one another).
2. The paper's Figure 4 forcing F(t) = 100 (sin^3(w t) cos(w t))^4 applied to the
   half car as a heave force at the centre of mass: its periodic steady state by
   Fourier superposition.
3. A periodic road (the paper's bumps, 0.3 ft every 10 ft, ``|sin(pi x / 10 ft)|^11``)
   at 10 mph: the steady state by Fourier superposition, each axle's series
   delayed by its offset, against a long simulation from rest once the transient
   has died away.  The bumps pass at v / lambda = 1.47 Hz.
4. Heave and pitch transmissibility from the one road: the wheelbase filtering
   puts (near) zeros at v (2k + 1) / (2L) for heave and v k / L for pitch, exact
   for a symmetric car (heave and pitch decoupled, equal axles); a Padé model of
   the delay gives a rational state space within its reported error.

Run ``python examples/half_car_heave_pitch.py [--output-dir DIR]``.
"""

import argparse
import tempfile
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

from suspension_ss import (
    HalfCar,
    LinearityWarning,
    bump_passing_frequency,
    half_car_worksheet,
    pade_road_model,
    periodic_response,
    simulate,
    to_si,
    transmissibility,
)
from suspension_ss.analysis.fourier import FIGURE4_PERIOD, figure4_forcing
from suspension_ss.plots.time import plot_excitation, plot_response
from suspension_ss.roads import CosineBump

SPEED = to_si("10 mph", "speed", "speed")


def single_bump(car: HalfCar, output_dir: Path) -> list[Path]:
    model = car.modal()
    t = np.linspace(0.0, 3.0, 3001)
    bump = CosineBump("2 in", "1 ft", start="3 ft")
    resp = simulate(model, bump, speed=SPEED, t=t)  # one road: the rear meets it a wheelbase later
    delay = car.wheelbase / SPEED
    rear = resp.output("road_rear_elevation")
    behind = bump.elevation(SPEED * t - car.wheelbase)  # the road where the front tire was L earlier
    print(f"Single bump at {SPEED:.4g} m/s: the rear tire meets it {delay:.4f} s after the front "
          f"(rear road - road at s - L: {np.max(np.abs(rear - behind)):.1e} m)")
    for name in ("heave", "pitch", "body_accel_seat", "tire_force_front", "tire_force_rear"):
        y = resp.output(name)
        k = int(np.argmax(np.abs(y)))
        print(f"  {name:18s} peak {y[k]: .4g} {car.system().output_unit(name):6s} at t = {t[k]:.3f} s")
    fig, axes = plt.subplots(2, 1, figsize=(7, 6.5), sharex=True)
    plot_response(resp, ["heave", "wheel_front", "wheel_rear", "pitch"], ax=axes[0], unit="mm")
    axes[0].set_xlabel("")
    for name in ("tire_force_front", "tire_force_rear"):
        axes[1].plot(t, resp.output(name), label=name.replace("_", " "))
    axes[1].set_ylabel("dynamic tire force [N]")
    axes[1].set_xlabel("time [s]")
    axes[1].grid(True, alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.suptitle("Mini-Baja half car over a 2 in bump at 10 mph")
    fig.tight_layout()
    paths = [output_dir / "half_car_bump.png", output_dir / "half_car_bump_excitation.png"]
    fig.savefig(paths[0], dpi=120)
    plot_excitation(resp).savefig(paths[1], dpi=120)
    return paths


def figure4_heave_force(car: HalfCar) -> None:
    model = car.modal()
    t = np.linspace(0.0, FIGURE4_PERIOD, 9)
    steady = periodic_response(model, figure4_forcing, FIGURE4_PERIOD, t, n_max=20, input="heave_force")
    heave = steady.outputs[list(steady.output_labels).index("heave")]
    pitch = steady.outputs[list(steady.output_labels).index("pitch")]
    print(f"\nFigure 4 forcing as a heave force (N) at the centre of mass, T = pi s: steady heave from "
          f"{heave.min() * 1e3:.4g} to {heave.max() * 1e3:.4g} mm, pitch from {pitch.min():.3g} to "
          f"{pitch.max():.3g} rad (a heave force pitches the car: its heave and pitch are coupled)")


def periodic_road(car: HalfCar, output_dir: Path) -> Path:
    model = car.modal()
    spacing, height = to_si("10 ft", "length", "spacing"), to_si("0.3 ft", "length", "height")

    def profile(x):
        return height * np.abs(np.sin(np.pi * x / spacing)) ** 11 * (x >= 0)

    f_bump = bump_passing_frequency(spacing, SPEED)
    print(f"\nPeriodic road: a bump every {spacing:.4g} m, passed at v / lambda = {f_bump:.4g} Hz; the wheelbase "
          f"is {car.wheelbase / spacing:.3g} of the spacing, so the rear meets a bump as the front is between two")
    settle = np.log(1e9) / np.min(model.modal_damping / 2)
    dt = 1e-3
    t = np.arange(0.0, settle + 2 / f_bump, dt)
    late = t >= settle
    steady = periodic_response(model, profile, spacing, t[late], n_max=40, speed=SPEED, check_periodic=False)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LinearityWarning)  # the paper's 0.3 ft bumps lift the tires
        sim = simulate(model, profile, speed=SPEED, t=t, outputs=["heave", "pitch", "tire_force_rear"])
    for name in ("heave", "pitch", "tire_force_rear"):
        a = sim.output(name)[late]
        b = steady.outputs[list(steady.output_labels).index(name)]
        print(f"  {name:16s} peak-to-peak {np.ptp(b):.4g} {car.system().output_unit(name)}; the simulation "
              f"after {settle:.2f} s differs by {np.max(np.abs(a - b)) / np.ptp(b):.1e} of it")
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    tl = t[late] - settle
    for name, ax, scale, unit in (("heave", axes[0], 1e3, "mm"), ("pitch", axes[1], 1.0, "rad")):
        ax.plot(tl, scale * steady.outputs[list(steady.output_labels).index(name)], lw=2.2, alpha=0.5,
                label="Fourier superposition")
        ax.plot(tl, scale * sim.output(name)[late], "k:", label="simulated from rest")
        ax.set_ylabel(f"{name} [{unit}]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[1].set_xlabel(f"time after {settle:.1f} s [s]")
    axes[0].set_title("Periodic bumps (10 ft, 0.3 ft, 10 mph), one road on both axles", fontsize=10)
    fig.tight_layout()
    path = output_dir / "half_car_periodic_road.png"
    fig.savefig(path, dpi=120)
    return path


def filtering(car: HalfCar, output_dir: Path) -> Path:
    model = car.modal()
    length = car.wheelbase
    f = np.linspace(0.05, 12.0, 4000)
    heave_zeros = SPEED * (2 * np.arange(4) + 1) / (2 * length)
    pitch_zeros = SPEED * np.arange(1, 5) / length
    # a symmetric body (a = b, equal axles, no tires): heave and pitch decouple, the front and rear
    # heave responses are equal and the pitch responses opposite, so the zeros are exact
    k, c = (car.front_stiffness + car.rear_stiffness) / 2, (car.front_damping + car.rear_damping) / 2
    decoupled = HalfCar(car.body_mass, car.pitch_inertia, length / 2, length / 2, k, k, c, c,
                        name="symmetric body").modal()
    print(f"\nWheelbase filtering at {SPEED:.4g} m/s, L = {length:.4g} m:")
    for name, zeros in (("heave", heave_zeros), ("pitch", pitch_zeros)):
        exact = np.abs(transmissibility(decoupled, zeros, name, speed=SPEED))
        scale = np.max(np.abs(transmissibility(decoupled, f, name, speed=SPEED)))
        print(f"  {name}: zeros at {np.round(zeros, 4)} Hz; symmetric body |H| there / max = "
              f"{np.max(exact) / scale:.1e}")
    pade = pade_road_model(model, SPEED)
    print(f"  Padé model: {pade.sections} sections of order {pade.order}, {pade.state_space.nstates} states, "
          f"phase error {pade.phase_error:.2e} rad over {pade.band[0]:g}..{pade.band[1]:.3g} Hz")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, name, zeros in ((axes[0], "heave", heave_zeros), (axes[1], "pitch", pitch_zeros)):
        ax.semilogy(f, np.abs(transmissibility(model, f, name, speed=SPEED)), label="Mini-Baja half car")
        ax.semilogy(f, np.abs(transmissibility(decoupled, f, name, speed=SPEED)), "--", label="symmetric body")
        h_p = np.asarray(pade.state_space(2j * np.pi * f[::40]))[pade.state_space.output_labels.index(name), 0]
        ax.semilogy(f[::40], np.abs(h_p), "k.", ms=3, label="Padé model")
        for z in zeros:
            ax.axvline(z, color="0.5", ls=":", lw=1)
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel(f"|{name} / road| [{'-' if name == 'heave' else 'rad/m'}]")
        ax.set_title(f"{name}: zeros at " + ("v (2k+1) / 2L" if name == "heave" else "v k / L"), fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    path = output_dir / "half_car_wheelbase_filtering.png"
    fig.savefig(path, dpi=120)
    return path


def main(output_dir: Path) -> list[Path]:
    car = HalfCar.mini_baja()
    print(half_car_worksheet(car).step("Olley").value)
    print()
    written = single_bump(car, output_dir)
    figure4_heave_force(car)
    written += [periodic_road(car, output_dir), filtering(car, output_dir)]
    for path in written:
        print(f"wrote {path}")
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.partition("\n")[0])
    parser.add_argument("--output-dir", type=Path, default=None,
                        help="folder for the figures (default: a new temporary folder)")
    args = parser.parse_args()
    folder = args.output_dir or Path(tempfile.mkdtemp(prefix="half_car_"))
    folder.mkdir(parents=True, exist_ok=True)
    main(folder)
