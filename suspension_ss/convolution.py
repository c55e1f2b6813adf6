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
The integrals are evaluated on a uniform grid by the **trapezoidal rule**, as one
FFT convolution per kernel (:func:`scipy.signal.fftconvolve`, O(n log n)) with
the two end corrections.  Its error is O(dt^2) for a twice-differentiable
integrand: second order even though the kernel ``h'`` does not vanish at
``tau = 0`` (where the rectangle rule would be first order).
"""

from __future__ import annotations

import numpy as np

__all__ = ["QUADRATURE_ORDER", "impulse_response", "modal_convolution", "trapezoid_convolution"]

#: Order of accuracy in dt of :func:`trapezoid_convolution` for smooth inputs.
QUADRATURE_ORDER = 2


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


def trapezoid_convolution(kernel, signal, dt):
    """``int_0^{t_n} kernel(tau) signal(t_n - tau) dtau`` for every ``n`` by the trapezoidal rule.

    Parameters
    ----------
    kernel : array_like, shape (..., n)
        Kernel samples at ``tau = 0, dt, 2 dt, ...``; leading axes are batched.
    signal : array_like, shape (..., n)
        Signal samples at ``t_0, t_0 + dt, ...`` (broadcast against *kernel*).
    dt : float
        Uniform step (s).

    Returns
    -------
    numpy.ndarray, shape (..., n)
        ``dt (sum_j k_j u_{n-j} - (k_0 u_n + k_n u_0)/2)``, error O(dt^2); FFT-based.
    """
    from scipy.signal import fftconvolve

    kernel = np.asarray(kernel, float)
    signal = np.asarray(signal, float)
    kernel, signal = np.broadcast_arrays(kernel, signal)
    n = kernel.shape[-1]
    full = fftconvolve(kernel, signal, mode="full", axes=-1)[..., :n]
    ends = 0.5 * (kernel[..., :1] * signal + kernel * signal[..., :1])
    return dt * (full - ends)


def modal_convolution(stiffness, damping, t, *, road=None, road_gain=None, road_rate_gain=None,
                      force=None, force_gain=None, r0=None, rdot0=None):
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
            conv_h = trapezoid_convolution(h, y, dt)
            conv_hd = trapezoid_convolution(hd, y, dt)
            r += gk[:, j, None] * conv_h
            rdot += gk[:, j, None] * conv_hd
            if np.any(gc[:, j]):
                conv_hdd = trapezoid_convolution(hdd, y, dt)
                r += gc[:, j, None] * (conv_hd - h * y[0])
                rdot += gc[:, j, None] * (y + conv_hdd - hd * y[0])
    if force is not None and force.shape[0]:
        gf = np.asarray(force_gain, float)
        for j in range(force.shape[0]):
            r += gf[:, j, None] * trapezoid_convolution(h, force[j], dt)
            rdot += gf[:, j, None] * trapezoid_convolution(hd, force[j], dt)
    return r, rdot
