"""Second-order forms and their state-space realisation (private).

Both the full-state physical model and the decoupled modal model are written as

.. math::

    z'' = -K_z z - C_z z' + G_k y + G_c y' + G_f f, \\qquad x = T z,

with physical coordinates ``x``, road displacements ``y`` and direct forces ``f``.
For the physical model ``z = x``, ``T = I``, ``K_z = M^{-1} K``, ``C_z = M^{-1} C``
and ``G = M^{-1} B``; for the modal model ``z = r``, ``T = M^{-1/2} P``,
``K_z = diag(w^2)``, ``C_z = diag(2 zeta w)`` and ``G = T^T B``.

The road rate ``y'`` is never an input of the realisation: with the second state
``w = z' - G_c y`` (errata note 3) the state equations read

.. math::

    z' = w + G_c y, \\qquad w' = -K_z z - C_z w + (G_k - C_z G_c) y + G_f f,

so the input stays road displacement and the tire damper's share appears as a
direct term.  ``w`` equals ``z'`` for every coordinate the road does not reach
through a damper.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["SecondOrderForm", "OutputMatrices"]


@dataclass(frozen=True, eq=False)
class OutputMatrices:
    """Physical outputs ``o = O_z z + O_v z' + D_y y + D_yd y' + D_f f``.

    Rows follow ``names``.  A row of ``road_rate`` that is not zero marks an
    output that depends on the road's velocity directly (an improper transfer
    function from road displacement), e.g. a tire force with a tire damper.
    """

    names: tuple[str, ...]
    units: tuple[str, ...]
    position: np.ndarray
    velocity: np.ndarray
    road: np.ndarray
    road_rate: np.ndarray
    force: np.ndarray

    def rate_dependent(self) -> np.ndarray:
        """Boolean mask of the outputs with a direct road-rate term."""
        return np.any(self.road_rate != 0.0, axis=1)


@dataclass(frozen=True, eq=False)
class SecondOrderForm:
    """``z'' = -K_z z - C_z z' + G_k y + G_c y' + G_f f`` with ``x = T z``."""

    transform: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    road_gain: np.ndarray
    road_rate_gain: np.ndarray
    force_gain: np.ndarray
    modal: bool = False

    @property
    def size(self) -> int:
        return self.stiffness.shape[0]

    def outputs(self, spec) -> OutputMatrices:
        """Expand physical output definitions (with accelerations) in these coordinates.

        ``spec`` holds rows ``displacement``, ``velocity``, ``acceleration`` (on x),
        ``road``, ``road_rate`` and ``force``; the acceleration is eliminated with
        the equation of motion of this form, so the modal model's outputs use its
        own (modal) damping.
        """
        t = self.transform
        ca_t = spec.acceleration @ t
        return OutputMatrices(
            names=spec.names,
            units=spec.units,
            position=_combine(spec.displacement @ t, -ca_t, self.stiffness),
            velocity=_combine(spec.velocity @ t, -ca_t, self.damping),
            road=_combine(spec.road, ca_t, self.road_gain),
            road_rate=_combine(spec.road_rate, ca_t, self.road_rate_gain),
            force=_combine(spec.force, ca_t, self.force_gain),
        )

    def state_matrices(self, out: OutputMatrices, *, interleave: bool):
        """Return ``A, B_road, B_force, C, D_road, D_rate, D_force`` and the state order.

        States are ``[z, w]`` or, with *interleave*, ``[z_1, w_1, z_2, w_2, ...]``
        (which makes A block diagonal when ``K_z`` and ``C_z`` are diagonal).
        """
        n = self.size
        eye, zero = np.eye(n), np.zeros((n, n))
        a = np.block([[zero, eye], [-self.stiffness, -self.damping]])
        b_road = np.vstack([self.road_rate_gain, self.road_gain - self.damping @ self.road_rate_gain])
        b_force = np.vstack([np.zeros_like(self.force_gain), self.force_gain])
        c = np.hstack([out.position, out.velocity])
        d_road = _combine(out.road, out.velocity, self.road_rate_gain)
        order = np.arange(2 * n)
        if interleave:
            order = np.ravel(np.column_stack([np.arange(n), n + np.arange(n)]))
        a = a[np.ix_(order, order)]
        return a, b_road[order], b_force[order], c[:, order], d_road, out.road_rate, out.force, order

    def state_from_physical(self, x0, v0, y0, mass):
        """Initial state ``[z, w]`` (not interleaved) from physical ``x0, v0`` and road ``y0``."""
        if self.modal:  # r = T^T M x because T^T M T = I
            t = self.transform
            z0, zd0 = t.T @ mass @ x0, t.T @ mass @ v0
        else:
            z0, zd0 = x0, v0
        return np.concatenate([z0, zd0 - self.road_rate_gain @ y0])


#: Entries of an expanded output matrix this small relative to the sum of the
#: magnitudes that formed them are round-off of an exact cancellation.
CANCELLATION_RTOL = 1e-12


def _combine(base: np.ndarray, left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """``base + left @ right`` with exact cancellations restored to zero.

    In the modal form, e.g., the body acceleration's road-rate term is
    ``e_body S S^T B_c = e_body M^-1 B_c``, exactly zero for a tire damper on the
    wheel but ~1e-17 in floating point; the zero decides whether the output is
    proper, so it must be exact.
    """
    value = base + left @ right
    bound = np.abs(base) + np.abs(left) @ np.abs(right)
    value[np.abs(value) <= CANCELLATION_RTOL * bound] = 0.0
    return value
