"""
Tune the damping in a script
============================

Choosing a damper is a trade-off: more damping holds the tire on the road but
shakes the passengers, less does the opposite.  In a script the whole study is
a few calls: :func:`suspension_ss.sweep` evaluates a grid of designs on a
random road, :func:`suspension_ss.pareto_front` keeps those that no other
design beats on both counts, a stated rule picks the design from the front, and
:func:`suspension_ss.optimize` refines it between the grid's points.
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
# The chosen design: a stated rule on the front
# ---------------------------------------------
# The rule: the most comfortable design of the front (lowest ``a_w``) whose
# r.m.s. dynamic tire load stays under 9.2 % of the static load.  Taken from
# the front, it is a design that no other design of the grid beats on both
# counts.
LIMIT = 0.092
feasible = front.where(front["tire_load_rms"] <= LIMIT, drop=True)
chosen = feasible.isel(design=int(feasible["a_w"].argmin("design")))
print({name: round(float(chosen[name]), 4) for name in ["suspension_damping", "suspension_stiffness", "a_w",
                                                         "tire_load_rms"]})
ax = pareto(ds, x="a_w", y="tire_load_rms", front=front, chosen=chosen)
ax.axhline(LIMIT, color="k", ls=":", lw=0.8, label="tire load limit")
ax.legend(fontsize=8)

# %%
# Between the grid's points
# -------------------------
# :func:`suspension_ss.optimize` refines the damping of the chosen design
# (its stiffness kept) between the grid's points, under the same limit: the
# limit binds, so the optimum sits on it, a little more comfortable than the
# grid's best.
stiff = float(chosen["suspension_stiffness"])
res = ss.optimize(lambda **p: car.replace(suspension_stiffness=stiff, **p),
                  {"suspension_damping": (200.0, 3000.0)}, objective="a_w",
                  constraints={"tire_load_rms": LIMIT}, road=road, speed=10.0, domain="spectral")
print(res.message, res.parameters, {k: round(float(v), 4) for k, v in res.metrics.items()})
plt.show()
