"""
Compare the modal and the full-state models
===========================================

A modal model with damping ratios per mode is exact only when the damping is
proportional.  A real car's shock and tire dampers are not: the modal model
that projects them onto the undamped modes drops the off-diagonal, coupling
terms.  :func:`suspension_ss.modal_error` measures what that costs, output by
output, against the full-state model with the physical damping matrix; the
full model's own modes are the complex modes,
:meth:`~suspension_ss.MechanicalSystem.complex_modes`.
"""

# %%
# The physical system and its complex modes
# -----------------------------------------
import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss

car = ss.QuarterCar.mini_baja()
system = car.system()  # the physical dampers, M x'' + C x' + K x = B y
modes = system.complex_modes()
print("complex modes:  f_n =", np.round(modes.natural_frequencies_hz, 3), "Hz, zeta =",
      np.round(modes.damping_ratios, 3))
projected = system.modal()  # the dampers projected onto the undamped modes
print("projected:      f_n =", np.round(projected.natural_frequencies_hz, 3), "Hz, zeta =",
      np.round(projected.damping_ratios, 3))

# %%
# The error, output by output
# ---------------------------
# ``print(err)`` shows the table: the largest and the r.m.s. error of the
# frequency response in dB, and the error of the peaks of a road response.
err = ss.modal_error(system)
print(err)
print(f"coupling ratio {err.coupling_ratio:.3f}, damping left out {err.damping_mismatch:.1%}")

# %%
# Where in frequency the models differ
# ------------------------------------
# The two frequency responses are in the result: draw them over each other
# and their ratio in dB below.
out = err.outputs.index("body_accel")
fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6.5), sharex=True, layout="constrained")
top.loglog(err.f, np.abs(err.frf_full[out, 0]), label="full state (physical dampers)")
top.loglog(err.f, np.abs(err.frf_modal[out, 0]), "--", label="modal (projected damping)")
top.set_ylabel("body acceleration /\nroad displacement [1/s^2]")
top.legend()
top.grid(True, which="both", alpha=0.3)
bottom.semilogx(err.f, err.frf_error_db[out, 0])
bottom.set_xlabel("frequency [Hz]")
bottom.set_ylabel("modal / full-state [dB]")
bottom.grid(True, which="both", alpha=0.3)
fig.suptitle(f"Body acceleration, modal against full-state model\n{car.name}", fontsize=11)

# %%
# And in time, on the road
# ------------------------
fig, ax = plt.subplots(figsize=(7, 3.6), layout="constrained")
ax.plot(err.time, err.response_full[out], label="full state")
ax.plot(err.time, err.response_modal[out], "--", label="modal")
ax.set_xlabel("time [s]")
ax.set_ylabel("body acceleration [m/s^2]")
ax.set_title(f"Response to {err.road}", fontsize=10)
ax.legend()
ax.grid(True, alpha=0.3)

# %%
# As a dataset
# ------------
# Every result converts to an :class:`xarray.Dataset` with named dimensions and
# the unit of each variable in its attributes (and to pandas with ``to_pandas()``):
ds = err.to_xarray()
print(ds["frf_max_db"].to_series().round(3))
print(ds["output_units"].sel(output="body_accel").item())
plt.show()
