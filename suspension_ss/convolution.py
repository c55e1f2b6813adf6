"""Impulse convolution per mode: the paper's Duhamel integral, done exactly and fast.

Each decoupled mode obeys ``r'' + c r' + k r = f(t)`` with ``k = w^2`` and
``c = 2 zeta w``.  Its response is

.. math::

    r(t) = r_0 (h'(t) + c h(t)) + \\dot r_0 h(t) + \\int_0^t h(\\tau) f(t - \\tau) d\\tau,

where ``h`` is the exact impulse response (:func:`impulse_response`) of the
block, valid for every damping: under-damped ``e^{-sigma t} sin(w_d t)/w_d``
(with ``w_d = w sqrt(1 - zeta^2)``, errata note 1), critically damped
``t e^{-w t}`` and over-damped ``(e^{l_1 t} - e^{l_2 t})/(l_1 - l_2)``, all
evaluated by one overflow-free formula.

A road reaches the mode through ``f = g_k y + g_c y'`` (tire spring and damper,
errata notes 2 and 3).  The road's rate is never differentiated: integrating by
parts, ``h * y' = h' * y - h(t) y(0)`` (as ``h(0) = 0``), so the mode is driven
by road displacement through the kernel ``g_k h + g_c h'``.

Quadrature
----------
The integrals are evaluated on a uniform grid as one FFT convolution per kernel
(:func:`scipy.signal.fftconvolve`, O(n log n)) plus end corrections:

* ``order=2`` (default, :data:`QUADRATURE_ORDER`): the **trapezoidal rule**,
  error O(dt^2) for a twice-differentiable integrand -- second order even though
  the kernel ``h'`` does not vanish at ``tau = 0`` (where the rectangle rule
  would be first order);
* ``order=4``: **Gregory's** end corrections with second differences
  (Simpson's rule for two intervals, the 3/8 rule for three), error O(dt^4) for a
  smooth integrand; the first interval uses the three-point rule
  ``dt (5 F_0 + 8 F_1 - F_2) / 12`` with the signal extrapolated quadratically
  one step before ``t_0``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["ORDERS", "QUADRATURE_ORDER", "impulse_response", "modal_convolution", "trapezoid_convolution"]

#: Default order of accuracy in dt of :func:`trapezoid_convolution` for smooth inputs.
QUADRATURE_ORDER = 2

#: Orders :func:`trapezoid_convolution` offers.
ORDERS = (2, 4)


def impulse_response(stiffness, damping, t):
    """Exact impulse response of ``r'' + c r' + k r = delta(t)`` and its two derivatives.

    Parameters
    ----------
    stiffness : float
        ``k = w^2`` (1/s^2), non-negative (0: a rigid-body mode).
    damping : float
        ``c = 2 zeta w`` (1/s), non-negative.
    t : array_like
        Times ``>= 0`` (s).

    Returns
    -------
    h, hd, hdd : numpy.ndarray
        ``h(t)``, ``h'(t)`` and ``h''(t)`` (for ``t > 0``; the right limits at 0:
        ``h(0) = 0``, ``h'(0) = 1``, ``h''(0) = -c``).

    Notes
    -----
    With ``sigma = c/2`` and ``d = sigma^2 - k``: ``h = e^{-sigma t} S(t)``,
    ``h' = e^{-sigma t} C(t) - sigma h`` where ``S = sin(w_d t)/w_d`` and
    ``C = cos(w_d t)`` for ``d < 0`` (``w_d = sqrt(-d)``; ``t sinc`` keeps the
    critical limit ``S = t``), and ``e^{-sigma t} S = t e^{(mu - sigma) t}
    (1 - e^{-2 mu t})/(2 mu t)``, ``e^{-sigma t} C = (e^{(mu-sigma)t} +
    e^{-(mu+sigma)t})/2`` for ``d > 0`` (``mu = sqrt(d) <= sigma``), which never
    overflow.  ``h'' = -c h' - k h``.

    Examples
    --------
    >>> h, hd, hdd = impulse_response(4.0, 0.0, [0.0, np.pi / 4])
    >>> h.round(12), hd.round(12)
    (array([0. , 0.5]), array([1., 0.]))
    """
    k, c = float(stiffness), float(damping)
    t = np.asarray(t, dtype=float)
    sigma = 0.5 * c
    disc = sigma * sigma - k
    if disc <= 0.0:
        wd = np.sqrt(-disc)
        decay = np.exp(-sigma * t)
        h = decay * t * np.sinc(wd * t / np.pi)
        e_c = decay * np.cos(wd * t)
    else:
        mu = np.sqrt(disc)
        slow = np.exp((mu - sigma) * t)
        fast = np.exp(-(mu + sigma) * t)
        x = 2.0 * mu * t
        with np.errstate(invalid="ignore", divide="ignore"):
            ratio = np.where(x > 0, -np.expm1(-x) / np.where(x > 0, x, 1.0), 1.0)
        h = t * slow * ratio
        e_c = 0.5 * (slow + fast)
    hd = e_c - sigma * h
    hdd = -c * hd - k * h
    return h, hd, hdd


def trapezoid_convolution(kernel, signal, dt, order: int = QUADRATURE_ORDER):
    """``int_0^{t_n} kernel(tau) signal(t_n - tau) dtau`` for every ``n``: trapezoid or Gregory.

    Parameters
    ----------
    kernel : array_like, shape (..., n)
        Kernel samples at ``tau = 0, dt, 2 dt, ...``; leading axes are batched.
    signal : array_like, shape (..., n)
        Signal samples at ``t_0, t_0 + dt, ...`` (broadcast against *kernel*).
    dt : float
        Uniform step (s).
    order : {2, 4}
        2: the trapezoidal rule ``dt (sum_j k_j u_{n-j} - (k_0 u_n + k_n u_0)/2)``,
        error O(dt^2); 4: with Gregory's end corrections, error O(dt^4).

    Returns
    -------
    numpy.ndarray, shape (..., n)
        The integrals; FFT-based.

    Raises
    ------
    InvalidParameterError
        For an order other than 2 or 4, or ``order=4`` with fewer than 3 samples.
    """
    from scipy.signal import fftconvolve

    from .errors import InvalidParameterError

    kernel = np.asarray(kernel, float)
    signal = np.asarray(signal, float)
    kernel, signal = np.broadcast_arrays(kernel, signal)
    n = kernel.shape[-1]
    if order not in ORDERS:
        raise InvalidParameterError(f"order={order!r}: expected one of {list(ORDERS)}")
    full = fftconvolve(kernel, signal, mode="full", axes=-1)[..., :n]
    ends = 0.5 * (kernel[..., :1] * signal + kernel * signal[..., :1])
    out = dt * (full - ends)
    if order == 2:
        return out
    if n < 3:
        raise InvalidParameterError(f"order=4 needs at least 3 samples, got {n}")
    k, u = kernel, signal
    # F_j = k_j u_{m-j} near both ends of the integral for output index m >= 2
    f0, f1, f2 = k[..., :1] * u[..., 2:], k[..., 1:2] * u[..., 1:-1], k[..., 2:3] * u[..., :-2]
    fm, fm1, fm2 = k[..., 2:] * u[..., :1], k[..., 1:-1] * u[..., 1:2], k[..., :-2] * u[..., 2:3]
    out[..., 2:] -= dt / 12 * ((fm - fm1) - (f1 - f0)) + dt / 24 * ((fm - 2 * fm1 + fm2) + (f2 - 2 * f1 + f0))
    # first interval: three-point rule with u_{-1} = 3 u_0 - 3 u_1 + u_2 (quadratic extrapolation)
    u_before = 3 * u[..., 0] - 3 * u[..., 1] + u[..., 2]
    out[..., 1] = dt / 12 * (5 * k[..., 0] * u[..., 1] + 8 * k[..., 1] * u[..., 0] - k[..., 2] * u_before)
    return out


def modal_convolution(stiffness, damping, t, *, road=None, road_gain=None, road_rate_gain=None,
                      force=None, force_gain=None, r0=None, rdot0=None, order: int = QUADRATURE_ORDER):
    """Modal coordinates and velocities by impulse convolution, one mode at a time.

    Parameters
    ----------
    stiffness, damping : array_like, shape (n_modes,)
        ``w_i^2`` and ``2 zeta_i w_i`` of each decoupled mode.
    t : numpy.ndarray, shape (n,)
        Uniform time grid (s).
    road : numpy.ndarray, shape (n_roads, n), optional
        Road displacements on *t* (m).
    road_gain, road_rate_gain : numpy.ndarray, shape (n_modes, n_roads)
        ``G_k`` and ``G_c``: modal force ``G_k y + G_c y'``.
    force : numpy.ndarray, shape (n_forces, n), optional
        Direct forces on *t* (N).
    force_gain : numpy.ndarray, shape (n_modes, n_forces)
        ``G_f``.
    r0, rdot0 : array_like, shape (n_modes,), optional
        Modal displacement and velocity at ``t[0]``.
    order : {2, 4}
        Quadrature order, see :func:`trapezoid_convolution`.

    Returns
    -------
    r, rdot : numpy.ndarray, shape (n_modes, n)
        Modal coordinates and their time derivatives.
    """
    k = np.asarray(stiffness, float)
    c = np.asarray(damping, float)
    m = k.shape[0]
    t = np.asarray(t, float)
    n = t.shape[0]
    dt = (t[-1] - t[0]) / (n - 1)
    tau = t - t[0]
    h = np.empty((m, n))
    hd = np.empty((m, n))
    hdd = np.empty((m, n))
    for i in range(m):
        h[i], hd[i], hdd[i] = impulse_response(k[i], c[i], tau)
    r0 = np.zeros(m) if r0 is None else np.asarray(r0, float)
    rdot0 = np.zeros(m) if rdot0 is None else np.asarray(rdot0, float)
    r = r0[:, None] * (hd + c[:, None] * h) + rdot0[:, None] * h
    rdot = -r0[:, None] * k[:, None] * h + rdot0[:, None] * hd
    if road is not None and road.shape[0]:
        gk = np.asarray(road_gain, float)
        gc = np.asarray(road_rate_gain, float)
        for j in range(road.shape[0]):
            y = road[j]
            conv_h = trapezoid_convolution(h, y, dt, order)
            conv_hd = trapezoid_convolution(hd, y, dt, order)
            r += gk[:, j, None] * conv_h
            rdot += gk[:, j, None] * conv_hd
            if np.any(gc[:, j]):
                conv_hdd = trapezoid_convolution(hdd, y, dt, order)
                r += gc[:, j, None] * (conv_hd - h * y[0])
                rdot += gc[:, j, None] * (y + conv_hdd - hd * y[0])
    if force is not None and force.shape[0]:
        gf = np.asarray(force_gain, float)
        for j in range(force.shape[0]):
            r += gf[:, j, None] * trapezoid_convolution(h, force[j], dt, order)
            rdot += gf[:, j, None] * trapezoid_convolution(hd, force[j], dt, order)
    return r, rdot
