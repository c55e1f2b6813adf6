"""
Tune the damping in a script
============================

Choosing a damper is a trade-off: more damping holds the tire on the road but
shakes the passengers, less does the opposite.  In a script the whole study is
three calls: :func:`suspension_ss.sweep` evaluates a grid of designs on a
random road, :func:`suspension_ss.pareto_front` keeps those that no other
design beats on both counts, and :func:`suspension_ss.optimize` finds the most
comfortable design that meets a limit on the tire load.
"""

# %%
# A grid of designs on an ISO 8608 road
# -------------------------------------
# The car's rates act at the wheel (no linkage) and its dampers are physical
# (``zeta=None``); :meth:`~suspension_ss.QuarterCar.replace` is the builder the
# sweep calls with each design's parameters.  The spectral method is exact for
# a random road and fast.
import matplotlib.pyplot as plt
import numpy as np

import suspension_ss as ss
from suspension_ss.plots.sweeps import carpet, pareto

car = ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None)
road = ss.ISO8608Road("C", seed=1)
grid = {"suspension_damping": np.linspace(200.0, 3000.0, 8),
        "suspension_stiffness": np.linspace(0.6, 1.6, 6) * car.suspension_stiffness}
ds = ss.sweep(car.replace, grid, road=road, speed=10.0, metrics=["a_w", "tire_load_rms"],
              domain="spectral", progress=False)
print(ds[["a_w", "tire_load_rms"]])

# %%
# The carpet of the trade study
# -----------------------------
# Comfort against road holding, one line for each damping and for each
# stiffness.
ax = carpet(ds, x="a_w", y="tire_load_rms", label="designs")

# %%
# The Pareto front
# ----------------
front = ss.pareto_front(ds, minimize=["a_w", "tire_load_rms"])
print(f"{front.sizes['design']} of {ds['a_w'].size} designs are on the front")

# %%
# The best design under a limit
# -----------------------------
# The most comfortable damping (stiffness kept) whose r.m.s. dynamic tire load
# stays under 9.2 % of the static load: the limit binds, so the optimum sits on
# it, a little stiffer in damping than the unconstrained optimum.
res = ss.optimize(car.replace, {"suspension_damping": (200.0, 3000.0)}, objective="a_w",
                  constraints={"tire_load_rms": 0.092}, road=road, speed=10.0, domain="spectral")
print(res.message, res.parameters, {k: round(float(v), 4) for k, v in res.metrics.items()})
ax = pareto(ds, x="a_w", y="tire_load_rms", front=front, chosen=res)
ax.axhline(0.092, color="k", ls=":", lw=0.8, label="tire load limit")
ax.legend(fontsize=8)
plt.show()
