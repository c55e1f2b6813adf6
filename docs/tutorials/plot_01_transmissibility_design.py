"""
Design transmissibility curves
==============================

The first job of a suspension designer: choose the damping from the
transmissibility, how much of the road's motion reaches the body, the wheel
and the tire at each frequency.  This tutorial draws the design chart of the
paper's Mini-Baja front quarter car for a family of damping ratios, reads the
resonance peaks off it, and compares the three ride transmissibilities (comfort,
rattle space, road holding) of two designs on shared axes.
"""

# %%
# The car and its modes
# ---------------------
# :meth:`~suspension_ss.QuarterCar.mini_baja` builds the paper's front corner;
# its modal model has the body mode near 1.4 Hz and the wheel hop near 12 Hz.
import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss
from suspension_ss.plots.frequency import bode_plot, plot_damping_family, plot_ride_transmissibility

car = ss.QuarterCar.mini_baja()
model = car.modal()
print("natural frequencies [Hz]:", np.round(model.natural_frequencies_hz, 3))
print("modal damping ratios:", model.damping_ratios)

# %%
# A family of damping ratios
# --------------------------
# :func:`~suspension_ss.plots.frequency.plot_damping_family` rebuilds the modal
# model with each ratio (one for every mode, or one per mode) and draws the
# body displacement over road displacement on log axes, with the natural
# frequencies marked on the top axis.
f = np.logspace(-1, 2, 800)
zetas = [0.1, 0.2, 0.3, 0.5, 0.7, (0.5, 0.15)]
ax = plot_damping_family(car, zetas, f=f)

# %%
# The numbers behind the curves: :func:`suspension_ss.transmissibility` gives
# the complex ratio at any frequency, so the peak and the isolation at 5 Hz are
# one line each.
for zeta in zetas:
    h = np.abs(ss.transmissibility(car.modal(zeta), f, "body", "road"))
    print(f"zeta = {str(zeta):12s} peak |T| = {h.max():6.3f} at {f[h.argmax()]:5.2f} Hz,"
          f"  |T(5 Hz)| = {abs(ss.transmissibility(car.modal(zeta), 5.0, 'body', 'road')):.3f}")

# %%
# Two designs on the three ride outputs
# -------------------------------------
# :func:`~suspension_ss.plots.frequency.plot_ride_transmissibility` draws body
# acceleration, suspension travel and tire deflection side by side; pass its
# axes back with another model and a ``label=`` to overlay a second design.
fig = plot_ride_transmissibility(car.modal((0.5, 0.15)), f, label="paper: zeta = (0.5, 0.15)")
plot_ride_transmissibility(car.modal(0.3), f, axes=fig.axes[:3], label="zeta = 0.3")
plt.show()

# %%
# A Bode diagram
# --------------
# Magnitude and phase come from :func:`control.bode_plot`: the plot is a
# python-control plot, with the natural frequencies marked.
fig = bode_plot(model, 2 * np.pi * f, output=["body", "tire_force"])
