r"""Exact impulse convolution (Duhamel) of decoupled modal blocks under a first-order hold.

Each mode ``i`` is a block with state ``s = [r, w]`` (coordinate and rate):

.. math::

    s' = A s + B u, \qquad A = \begin{bmatrix} 0 & 1 \\ -k & -c \end{bmatrix},

with ``k = omega^2 >= 0`` (0: a rigid-body mode) and ``c = 2 zeta omega >= 0``
(any damping: none, under-, critically or over-damped), ``B`` a ``(2, J)`` input
matrix and ``J`` inputs sampled on ``t_n = n dt`` and **linear between samples**
(a first-order hold, FOH).

Transition matrix
-----------------
With ``h`` the impulse response of ``1/(s^2 + c s + k)`` (:func:`impulse_response`),

.. math::

    e^{A t} = \begin{bmatrix} h'(t) + c h(t) & h(t) \\ -k h(t) & h'(t) \end{bmatrix},

because both columns solve ``s' = A s`` and equal the identity at ``t = 0``
(``h(0) = 0``, ``h'(0) = 1``).  ``h`` is evaluated in closed form, without any
matrix exponential and without overflow, for every damping.

Duhamel integral under a first-order hold
-----------------------------------------
The FOH input is ``u(t) = sum_j u_j phi_j(t)`` with the hat functions ``phi_j`` of
the grid (half hats at ``t_0`` and ``t_n``), so the variation-of-constants formula
``s(t_n) = e^{A t_n} s_0 + int_0^{t_n} e^{A tau} B u(t_n - tau) dtau`` is exactly

.. math::

    s_n = e^{A t_n} s_0 + Q_0 B u_n
          + \sum_{j=1}^{n-1} e^{A (j-1) dt} Q B u_{n-j}
          + e^{A (n-1) dt} Q_1 B u_0,

with the three ``2 x 2`` weights (:func:`foh_weights`)

.. math::

    Q_0 = \int_0^{dt} e^{A s} (1 - s/dt) ds, \quad
    Q = \int_0^{2 dt} e^{A s} (1 - |s - dt|/dt) ds, \quad
    Q_1 = \int_0^{dt} e^{A s} (s/dt) ds.

Each is a combination of ``int h p`` and ``int h' p`` for a linear weight
``p(s)``, computed by composite Gauss-Legendre quadrature whose sub-intervals
span at most ``0.5/|lambda|_max`` (``lambda`` the block's eigenvalues): on such a
span the ``8``-point rule integrates ``e^{lambda s}`` times a linear weight with
a relative error ~ ``(|lambda| L)^{16} (8!)^4 / (17 (16!)^3) < 1e-19``, far below
round-off, so the weights are exact to round-off (of ``int |e^{As}| p ds``) for
stiff, heavily damped and nearly rigid modes alike.  The cost is
``O(|lambda|_max dt)`` evaluations per mode.

The sum is one discrete convolution: moving the ``j = n`` end term, whose kernel
is that of a middle term, into the sum with the difference ``Q_1 - Q`` outside,

.. math::

    s_n = e^{A t_n} s_0 + Q_0 B u_n + \sum_{m=0}^{n-1} e^{A m dt} Q B u_{n-1-m}
          + e^{A (n-1) dt} (Q_1 - Q) B u_0,

and, since ``e^{A m dt}`` has rows ``[h' + c h, h]`` and ``[-k h, h']``, the sum
is ``h' * g + h * [c g_r + g_w, -k g_r]`` with ``g = Q B u``: convolutions of two
scalar kernels per mode, evaluated for all ``n`` at once by real FFTs
(``O((N + J) T log T)`` for ``N`` modes, ``J`` inputs and ``T`` samples).  The
only approximation left is floating-point round-off (of the FFT, ``~ eps sqrt(log
T)`` of the convolution's norm): there is no time-discretisation error for an
input that is piecewise linear on the grid.  This is independent of any
matrix-exponential recursion (``scipy.linalg.expm``, ``cont2discrete``,
``lsim``), which it serves to check.
"""

from __future__ import annotations

import numpy as np
from numpy.polynomial.legendre import leggauss
from scipy import fft as _fft

from .._checks import time_step
from ..errors import InvalidParameterError, describe

__all__ = ["GAUSS_POINTS", "SPAN", "foh_convolution", "foh_weights", "impulse_response"]

#: Gauss-Legendre points per quadrature sub-interval of :func:`foh_weights`.
GAUSS_POINTS = 8

#: Largest ``|lambda|_max * L`` of a quadrature sub-interval of length ``L``.
SPAN = 0.5

#: Sub-intervals evaluated per vectorised batch (bounds memory for very stiff modes).
_CHUNK = 4096

_NODES, _WEIGHTS = leggauss(GAUSS_POINTS)


def _modal_parameters(stiffness, damping):
    """Validate ``k`` and ``c``: equal shapes (scalar or 1-D), finite and non-negative."""
    k = np.asarray(stiffness, dtype=float)
    c = np.asarray(damping, dtype=float)
    if k.ndim > 1:
        raise InvalidParameterError(f"stiffness: shape {k.shape}, expected a scalar or shape (N,)")
    if c.shape != k.shape:
        raise InvalidParameterError(f"damping: shape {c.shape}, expected {k.shape} (the shape of stiffness)")
    for name, value in (("stiffness", k), ("damping", c)):
        if not np.all(np.isfinite(value)) or np.any(value < 0):
            raise InvalidParameterError(f"{name}={describe(value)}: expected finite values >= 0")
    return k, c


def _largest_rate(k, c):
    """``|lambda|_max`` of ``s^2 + c s + k`` per mode (1/s)."""
    sigma = 0.5 * c
    disc = sigma * sigma - k
    return np.where(disc > 0, sigma + np.sqrt(np.maximum(disc, 0.0)), np.sqrt(k))


def impulse_response(stiffness, damping, t):
    """Exact impulse response of ``r'' + c r' + k r = delta(t)`` and its two derivatives.

    Parameters
    ----------
    stiffness : float or array_like, shape (N,)
        ``k = omega^2`` (1/s^2) per mode, non-negative (0: a rigid-body mode).
    damping : float or array_like, shape (N,)
        ``c = 2 zeta omega`` (1/s) per mode, non-negative; same shape as *stiffness*.
    t : array_like, shape (T,)
        Times ``>= 0`` (s), shared by every mode.

    Returns
    -------
    h, hd, hdd : numpy.ndarray, shape (N, T) (shape (T,) for scalar k, c)
        ``h(t)``, ``h'(t)`` and ``h''(t)`` (the right limits at 0: ``h(0) = 0``,
        ``h'(0) = 1``, ``h''(0) = -c``).

    Raises
    ------
    InvalidParameterError
        For a stiffness that is not a scalar or 1-D, a damping of another shape,
        or a negative or non-finite value.

    Notes
    -----
    With ``sigma = c/2`` and ``d = sigma^2 - k``:

    * ``d <= 0`` (under- or critically damped, ``w_d = sqrt(-d)``):
      ``h = e^{-sigma t} sin(w_d t)/w_d`` (``= t e^{-sigma t}`` at ``w_d = 0``),
      ``h' = e^{-sigma t} cos(w_d t) - sigma h``, ``h'' = -c h' - k h``;
    * ``d > 0`` (over-damped, ``mu = sqrt(d)``, roots ``l_1 = -k/(sigma + mu)``
      -- free of the cancellation in ``mu - sigma`` -- and ``l_2 = -(sigma + mu)``):
      ``h = t e^{l_1 t} (1 - e^{-2 mu t})/(2 mu t)``, which never overflows and
      tends to ``t e^{-sigma t}`` at critical damping; for ``mu > sigma/2``
      ``h^{(p)} = (l_1^p e^{l_1 t} - l_2^p e^{l_2 t})/(2 mu)`` (no cancellation
      against a slowly decaying ``e^{l_1 t}``), otherwise
      ``h' = (e^{l_1 t} + e^{l_2 t})/2 - sigma h`` and ``h'' = -c h' - k h``.

    Examples
    --------
    >>> h, hd, hdd = impulse_response(4.0, 0.0, [0.0, np.pi / 4])
    >>> h.round(12), hd.round(12)
    (array([0. , 0.5]), array([1., 0.]))
    >>> impulse_response([4.0, 0.0], [0.0, 0.0], [0.0, 1.0])[0].round(12)
    array([[0.        , 0.45464871],
           [0.        , 1.        ]])
    """
    k, c = _modal_parameters(stiffness, damping)
    t = np.asarray(t, dtype=float)
    shape = k.shape + t.shape
    k, c = np.atleast_1d(k)[:, None], np.atleast_1d(c)[:, None]
    tt = t.reshape(1, -1)
    sigma = 0.5 * c
    disc = sigma * sigma - k
    over = disc[:, 0] > 0
    h = np.empty((k.shape[0], tt.shape[1]))
    hd = np.empty_like(h)
    hdd = np.empty_like(h)
    under = ~over
    if np.any(under):
        s, kk, cc = sigma[under], k[under], c[under]
        wd = np.sqrt(-disc[under])
        decay = np.exp(-s * tt)
        arg = wd * tt
        sine = np.divide(np.sin(arg), wd, out=np.broadcast_to(tt, arg.shape).copy(), where=wd > 0)
        hu = decay * sine
        hdu = decay * np.cos(arg) - s * hu
        h[under], hd[under], hdd[under] = hu, hdu, -cc * hdu - kk * hu
    if np.any(over):
        s, kk, cc = sigma[over], k[over], c[over]
        mu = np.sqrt(disc[over])
        l1, l2 = -kk / (s + mu), -(s + mu)
        slow, fast = np.exp(l1 * tt), np.exp(l2 * tt)
        x = 2.0 * mu * tt
        ratio = np.divide(-np.expm1(-x), x, out=np.ones_like(x), where=x != 0)
        ho = tt * slow * ratio
        split = mu > 0.5 * s
        hdo = np.where(split, (l1 * slow - l2 * fast) / (2.0 * mu), 0.5 * (slow + fast) - s * ho)
        hddo = np.where(split, (l1 * l1 * slow - l2 * l2 * fast) / (2.0 * mu), -cc * hdo - kk * ho)
        h[over], hd[over], hdd[over] = ho, hdo, hddo
    return h.reshape(shape), hd.reshape(shape), hdd.reshape(shape)


def _transition(k, c, h, hd):
    """``e^{A t}`` entries ``(h' + c h, h, -k h, h')`` from ``h`` and ``h'`` (modes on axis 0)."""
    shape = (-1,) + (1,) * (h.ndim - 1)
    return hd + c.reshape(shape) * h, h, -k.reshape(shape) * h, hd


def _matrix(k, c, a, d):
    """``[[d + c a, a], [-k a, d]]``, shape (N, 2, 2): ``int e^{As} p`` from ``a = int h p``, ``d = int h' p``."""
    p, q12, q21, q22 = _transition(k, c, a, d)
    return np.stack([np.stack([p, q12], -1), np.stack([q21, q22], -1)], -2)


def foh_weights(stiffness, damping, dt):
    """FOH weights ``Q_0``, ``Q`` and ``Q_1`` of each mode, exact to round-off.

    Parameters
    ----------
    stiffness, damping : array_like, shape (N,)
        ``k = omega^2`` (1/s^2) and ``c = 2 zeta omega`` (1/s) per mode, non-negative.
    dt : float
        Sample interval (s), positive.

    Returns
    -------
    Q0, Q, Q1 : numpy.ndarray, shape (N, 2, 2)
        ``Q0 = int_0^dt e^{As} (1 - s/dt) ds``,
        ``Q = int_0^{2 dt} e^{As} (1 - |s - dt|/dt) ds`` and
        ``Q1 = int_0^dt e^{As} (s/dt) ds`` with ``A = [[0, 1], [-k, -c]]``.

    Raises
    ------
    InvalidParameterError
        For bad shapes or values of *stiffness*, *damping* or *dt*.

    Notes
    -----
    Composite ``GAUSS_POINTS``-point Gauss-Legendre quadrature of the closed-form
    ``e^{As}`` (see the module notes), with ``n`` equal sub-intervals on each of
    ``[0, dt]`` and ``[dt, 2 dt]``, ``n = ceil(|lambda|_max dt / SPAN)`` for the
    stiffest mode; the hat weights are linear on each sub-interval.

    Examples
    --------
    A free mass (``k = c = 0``, ``e^{As} = [[1, s], [0, 1]]``):

    >>> Q0, Q, Q1 = foh_weights([0.0], [0.0], 0.1)
    >>> for weight in (Q0, Q, Q1):
    ...     print(weight[0] + 0.0)
    [[0.05       0.00166667]
     [0.         0.05      ]]
    [[0.1  0.01]
     [0.   0.1 ]]
    [[0.05       0.00333333]
     [0.         0.05      ]]
    """
    k, c = _modal_parameters(stiffness, damping)
    if k.ndim != 1:
        raise InvalidParameterError(f"stiffness: shape {k.shape}, expected (N,)")
    dt = time_step(dt)
    n_modes = k.shape[0]
    rate = float(np.max(_largest_rate(k, c), initial=0.0))
    n_sub = max(1, int(np.ceil(rate * dt / SPAN)))
    width = dt / n_sub
    offsets = 0.5 * (_NODES + 1.0) * width  # nodes within one sub-interval
    weights = 0.5 * _WEIGHTS * width
    # int h p and int h' p for p = 1 - s/dt, s/dt on [0, dt] and 2 - s/dt on [dt, 2 dt]
    sums = np.zeros((3, 2, n_modes))
    for start in range(0, n_sub, _CHUNK):
        starts = width * np.arange(start, min(start + _CHUNK, n_sub))
        nodes = (starts[:, None] + offsets).ravel()
        x = nodes / dt
        w = np.tile(weights, starts.size)
        h1, hd1, _ = impulse_response(k, c, nodes)
        h2, hd2, _ = impulse_response(k, c, nodes + dt)
        for row, (fh, fhd, weight) in enumerate(((h1, hd1, w * (1.0 - x)), (h1, hd1, w * x), (h2, hd2, w * (1.0 - x)))):
            sums[row, 0] += fh @ weight
            sums[row, 1] += fhd @ weight
    q0 = _matrix(k, c, *sums[0])
    q1 = _matrix(k, c, *sums[1])
    q = _matrix(k, c, sums[1, 0] + sums[2, 0], sums[1, 1] + sums[2, 1])
    return q0, q, q1


def _check_shape(name, value, expected, label):
    """Raise unless ``value.shape`` matches *expected* (``None`` entries are free); *label* spells it."""
    ok = value.ndim == len(expected) and all(e is None or s == e for s, e in zip(value.shape, expected))
    if not ok:
        raise InvalidParameterError(f"{name}: shape {value.shape}, expected {label}")


def foh_convolution(stiffness, damping, dt, input_matrix, u, state0=None):
    """States of decoupled modal blocks under a piecewise-linear input, by exact convolution.

    Parameters
    ----------
    stiffness, damping : array_like, shape (N,)
        ``k = omega^2`` (1/s^2) and ``c = 2 zeta omega`` (1/s) per mode, non-negative.
    dt : float
        Sample interval (s), positive.
    input_matrix : array_like, shape (N, 2, J)
        ``B`` of each block: ``[r, w]' = A [r, w] + B u``.
    u : array_like, shape (J, T)
        Inputs at ``t_n = n dt``, linear between samples (``T >= 1``).
    state0 : array_like, shape (N, 2), optional
        ``[r, w]`` of each block at ``t_0`` (default: rest).

    Returns
    -------
    numpy.ndarray, shape (N, 2, T)
        ``[r, w]`` of each block at every sample.

    Raises
    ------
    InvalidParameterError
        For a parameter of the wrong shape (naming it, the shape seen and the
        one expected) or a bad value of *stiffness*, *damping* or *dt*.

    Notes
    -----
    ``s_n = e^{A t_n} s_0 + Q_0 B u_n + sum_{m<n} e^{A m dt} Q B u_{n-1-m}
    + e^{A (n-1) dt} (Q_1 - Q) B u_0`` (module notes); the sum is a real-FFT
    convolution of ``h`` and ``h'`` with combinations of ``Q B u`` (one forward
    FFT per input and two per mode, two inverse FFTs per mode), so the cost is
    ``O(N J T + (N + J) T log T)`` and the result is exact up to round-off for
    any FOH input.

    Examples
    --------
    A unit step into the rate of a free mass gives ``r = t^2/2``, ``w = t``:

    >>> foh_convolution([0.0], [0.0], 0.5, [[[0.0], [1.0]]], [[1.0, 1.0, 1.0]]).round(12)
    array([[[0.   , 0.125, 0.5  ],
            [0.   , 0.5  , 1.   ]]])
    """
    k, c = _modal_parameters(stiffness, damping)
    if k.ndim != 1:
        raise InvalidParameterError(f"stiffness: shape {k.shape}, expected (N,)")
    dt = time_step(dt)
    n_modes = k.shape[0]
    b = np.asarray(input_matrix, dtype=float)
    _check_shape("input_matrix", b, (n_modes, 2, None), f"(N, 2, J) = ({n_modes}, 2, J)")
    u = np.asarray(u, dtype=float)
    _check_shape("u", u, (b.shape[2], None), f"(J, T) = ({b.shape[2]}, T)")
    n_samples = u.shape[1]
    if n_samples < 1:
        raise InvalidParameterError(f"u: shape {u.shape}, expected ({b.shape[2]}, T) with T >= 1")
    if state0 is None:
        s0 = np.zeros((n_modes, 2))
    else:
        s0 = np.asarray(state0, dtype=float)
        _check_shape("state0", s0, (n_modes, 2), f"(N, 2) = ({n_modes}, 2)")

    h, hd, _ = impulse_response(k, c, dt * np.arange(n_samples))
    p, q12, q21, q22 = _transition(k, c, h, hd)
    states = np.empty((n_modes, 2, n_samples))
    states[:, 0] = p * s0[:, :1] + q12 * s0[:, 1:]
    states[:, 1] = q21 * s0[:, :1] + q22 * s0[:, 1:]
    if n_samples == 1:
        return states

    q0, q, q1 = foh_weights(k, c, dt)
    length = n_samples - 1
    states[:, :, 1:] += np.einsum("nbj,jt->nbt", q0 @ b, u[:, 1:])
    # sum_{m<n} e^{A m dt} Q B u_{n-1-m}, one FFT per input; rows [h'+ch, h; -kh, h'] of e^{A m dt}
    # give h' * g + h * [c g_r + g_w, -k g_r] for g = Q B u
    n_fft = _fft.next_fast_len(2 * length - 1, real=True)
    spectrum_g = np.einsum("nbj,jf->nbf", q @ b, _fft.rfft(u[:, :length], n_fft, axis=-1))
    mixed = np.stack([c[:, None] * spectrum_g[:, 0] + spectrum_g[:, 1], -k[:, None] * spectrum_g[:, 0]], 1)
    mixed *= _fft.rfft(h[:, :length], n_fft, axis=-1)[:, None]
    mixed += _fft.rfft(hd[:, :length], n_fft, axis=-1)[:, None] * spectrum_g
    del spectrum_g
    states[:, :, 1:] += _fft.irfft(mixed, n_fft, axis=-1)[..., :length]
    # the j = n end term has weight Q1, not Q: add e^{A (n-1) dt} (Q1 - Q) B u_0
    end = (q1 - q) @ b @ u[:, 0]
    states[:, 0, 1:] += p[:, :length] * end[:, :1] + q12[:, :length] * end[:, 1:]
    states[:, 1, 1:] += q21[:, :length] * end[:, :1] + q22[:, :length] * end[:, 1:]
    return states
