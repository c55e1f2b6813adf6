"""Frequency responses of second-order forms, compiled and batched over designs.

A coupled (full-state) form is solved at each frequency by Gaussian elimination
with partial pivoting on its small dynamic stiffness, without temporaries
(:func:`dense_frf_sum`); a decoupled one is the modal sum below.

For a decoupled form (designs ``d``, modes ``k``) every output ``o`` and input ``j``:

.. math::

    H_{oj}(j\\omega) = \\sum_k \\frac{(O_{z,ok} + j\\omega O_{v,ok})\\,(G_{kj} + j\\omega G_{c,kj})}
    {\\omega_k^2 - \\omega^2 + j\\omega c_k} + D_{oj} + j\\omega D_{c,oj},

evaluated in one compiled loop without temporaries (the numpy route builds
arrays of shape designs x modes x frequencies).  A frequency whose modal
denominator is zero to working precision -- an undamped resonance or a
rigid-body mode at ``omega = 0`` -- gives ``inf``, for the caller to report.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["SINGULAR_RTOL", "modal_frf_sum", "dense_frf_sum"]

#: A modal denominator smaller than this fraction of the size of its terms is zero.
SINGULAR_RTOL = 1e-15


@numba.njit(cache=True)
def _modal_sum(wk2, ck, op, ov, gk, gc, dk, dc, omega, out):  # pragma: no cover - compiled
    n_d, n_o, n_m = op.shape
    n_j = gk.shape[2]
    n_w = omega.shape[0]
    for d in range(n_d):
        for w in range(n_w):
            om = omega[w]
            for m in range(n_m):
                re = wk2[d, m] - om * om
                im = om * ck[d, m]
                scale = wk2[d, m] + om * om + abs(im)
                mag2 = re * re + im * im
                singular = mag2 <= (SINGULAR_RTOL * scale) ** 2
                inv = 1.0 / complex(re, im) if not singular else 0.0
                for o in range(n_o):
                    obs = complex(op[d, o, m], om * ov[d, o, m])
                    if obs == 0:
                        continue
                    for j in range(n_j):
                        g = complex(gk[d, m, j], om * gc[d, m, j])
                        if g == 0:
                            continue
                        if singular:
                            out[d, o, j, w] = np.inf
                        else:
                            out[d, o, j, w] += obs * g * inv
            for o in range(n_o):
                for j in range(n_j):
                    out[d, o, j, w] += complex(dk[d, o, j], om * dc[d, o, j])


def modal_frf_sum(wk2, ck, obs_position, obs_velocity, gain, rate_gain, direct, rate_direct, omega):
    """``H(j omega)`` of decoupled forms, shape (D, O, J, W).

    Parameters
    ----------
    wk2, ck : numpy.ndarray, shape (D, N)
        ``w_k^2`` and ``2 zeta_k w_k`` of each mode.
    obs_position, obs_velocity : numpy.ndarray, shape (D, O, N)
        ``O_z`` and ``O_v``.
    gain, rate_gain : numpy.ndarray, shape (D, N, J)
        Modal input gains on the input and on its rate.
    direct, rate_direct : numpy.ndarray, shape (D, O, J)
        Direct terms on the input and on its rate.
    omega : numpy.ndarray, shape (W,)
        Angular frequencies (rad/s).

    Returns
    -------
    numpy.ndarray
        Complex, shape (D, O, J, W); ``inf`` where a modal denominator vanishes.
    """
    args = [np.ascontiguousarray(a, dtype=float) for a in
            (wk2, ck, obs_position, obs_velocity, gain, rate_gain, direct, rate_direct, omega)]
    d, o, _ = args[2].shape
    out = np.zeros((d, o, args[4].shape[2], args[8].shape[0]), dtype=complex)
    _modal_sum(*args, out)
    return out


@numba.njit(cache=True)
def _dense_sum(k, c, op, ov, gk, gc, dk, dc, omega, out):  # pragma: no cover - compiled
    n_d, n_o, n = op.shape
    n_j = gk.shape[2]
    dyn = np.empty((n, n), dtype=np.complex128)
    rhs = np.empty((n, n_j), dtype=np.complex128)
    for d in range(n_d):
        for w in range(omega.shape[0]):
            om = omega[w]
            scale = 0.0
            for i in range(n):
                for j in range(n):
                    dyn[i, j] = complex(k[d, i, j] - (om * om if i == j else 0.0), om * c[d, i, j])
                    scale = max(scale, abs(dyn[i, j]))
                for j in range(n_j):
                    rhs[i, j] = complex(gk[d, i, j], om * gc[d, i, j])
            singular = False
            for col in range(n):  # Gaussian elimination with partial pivoting
                piv = col
                for i in range(col + 1, n):
                    if abs(dyn[i, col]) > abs(dyn[piv, col]):
                        piv = i
                if abs(dyn[piv, col]) <= SINGULAR_RTOL * scale:
                    singular = True
                    break
                if piv != col:
                    for j in range(n):
                        dyn[col, j], dyn[piv, j] = dyn[piv, j], dyn[col, j]
                    for j in range(n_j):
                        rhs[col, j], rhs[piv, j] = rhs[piv, j], rhs[col, j]
                for i in range(col + 1, n):
                    f = dyn[i, col] / dyn[col, col]
                    for j in range(col, n):
                        dyn[i, j] -= f * dyn[col, j]
                    for j in range(n_j):
                        rhs[i, j] -= f * rhs[col, j]
            for j in range(n_j):
                if singular:
                    for o in range(n_o):
                        out[d, o, j, w] = np.inf
                    continue
                for i in range(n - 1, -1, -1):  # back substitution: rhs[:, j] becomes z
                    acc = rhs[i, j]
                    for m in range(i + 1, n):
                        acc -= dyn[i, m] * rhs[m, j]
                    rhs[i, j] = acc / dyn[i, i]
                for o in range(n_o):
                    acc = complex(dk[d, o, j], om * dc[d, o, j])
                    for i in range(n):
                        acc += complex(op[d, o, i], om * ov[d, o, i]) * rhs[i, j]
                    out[d, o, j, w] = acc


def dense_frf_sum(stiffness, damping, obs_position, obs_velocity, gain, rate_gain, direct, rate_direct, omega):
    """``H(j omega)`` of coupled forms ``(K_z - w^2 I + j w C_z) Z = G + j w G_c``, shape (D, O, J, W).

    Parameters
    ----------
    stiffness, damping : numpy.ndarray, shape (D, n, n)
        ``K_z`` and ``C_z``.
    obs_position, obs_velocity : numpy.ndarray, shape (D, O, n)
        ``O_z`` and ``O_v``.
    gain, rate_gain : numpy.ndarray, shape (D, n, J)
        Input gains on the input and on its rate.
    direct, rate_direct : numpy.ndarray, shape (D, O, J)
        Direct terms.
    omega : numpy.ndarray, shape (W,)
        Angular frequencies (rad/s).

    Returns
    -------
    numpy.ndarray
        Complex, shape (D, O, J, W); ``inf`` where the dynamic stiffness is singular
        (a pivot below ``SINGULAR_RTOL`` of its largest entry).
    """
    args = [np.ascontiguousarray(a, dtype=float) for a in
            (stiffness, damping, obs_position, obs_velocity, gain, rate_gain, direct, rate_direct, omega)]
    d, o, _ = args[2].shape
    out = np.zeros((d, o, args[4].shape[2], args[8].shape[0]), dtype=complex)
    _dense_sum(*args, out)
    return out
