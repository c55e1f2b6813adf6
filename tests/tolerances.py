"""Named tolerances of the tests, each derived from an error budget that holds on any CPU and BLAS.

A tolerance here is never one machine's measurement: it is a bound on the error
of the method compared, in terms of the unit round-off, the number of operations,
the conditioning of the problem, and (for statistics) the number of samples.
Such bounds hold on any IEEE-754 binary64 machine whatever the BLAS (OpenBLAS or
MKL, AVX2 or AVX-512 kernels, any thread count): those change the order of the
sums and the fused multiply-adds, i.e. *which* roundings happen, but every
rounding still has relative error at most ``eps / 2`` (Higham, *Accuracy and
Stability of Numerical Algorithms*, 2nd ed., 2002, sec. 2.2 and 3.1: a sum or
dot product of ``n`` terms in any order is within ``gamma_n = n u / (1 - n u)``).
Measured values may be quoted beside a budget, to show its margin, never as the
budget.

Where a test compares against python-control's ``forced_response`` (``lsim``),
the reference is itself inexact: its first-order-hold step is the matrix
exponential of the unbalanced ``[[A h, B h, 0], [0, 0, I], [0, 0, 0]]``, so its
error is bounded by :func:`lsim_expm_error`, not by the engine's round-off.
Where a closed form or an extended-precision (mpmath, 80-bit) reference exists,
compare with it.
"""

from __future__ import annotations

import numpy as np

#: Machine epsilon of binary64, ``2**-52`` (the unit round-off ``u`` is ``EPS / 2``).
EPS = float(np.finfo(float).eps)

#: Roundings per operation allowed by :func:`round_off` (a multiply-add rounds twice, a
#: complex operation up to four times; the BLAS order of a dot product is within ``gamma_n``).
ROUNDINGS_PER_OP = 4

#: Roundings per time step of a 2x2 modal FOH block (``s+ = Phi s + G0 u0 + G1 u1``: per entry
#: two products with ``s``, two with the inputs and their sums, ~8 roundings), times 2 for the
#: spread of the block's balanced coordinates ``[omega r, w]``: the state's error grows by at most
#: ``16 eps`` of its peak per stable step.
STATE_ROUNDINGS_PER_STEP = 16

#: Roundings in an output summed from state and input terms (``C s + D u``), times the
#: terms' size over the output's peak (``kappa``): the output's round-off floor is
#: ``16 eps kappa`` whatever the solver.
OUTPUT_ROUNDINGS = 16

#: The agreement the package promises between its three exact time-domain solvers on an
#: FOH input (README "Solvers"): 1e-9 of each output's peak.  Budget on the paper's car,
#: 4000 steps: :func:`solver_round_off` ``(4000, kappa=10)`` = 1.4e-11, and python-control's
#: :func:`lsim_expm_error` 1.2e-12 (memory 230 steps); 1e-9 holds with a margin of 65 on any
#: machine (tests/solvers/test_engine.py computes the budgets where they are tighter or looser).
SOLVER_AGREEMENT = 1e-9

#: Two evaluations of one closed form or one rational function (e.g. the modal FRF against the
#: full-state one at a well-conditioned frequency): a few dozen operations, each rounding a few
#: times, times a condition number up to ~1e2: ``round_off(32, cond=100)`` = 2.8e-12, rounded up.
CLOSED_FORM = 1e-11

#: Two computations that perform the same floating-point operations in the same order (a stack
#: against its designs run alone, a chunked run against one run): bitwise equal in principle; 1e-12
#: allows a BLAS that chooses a different kernel for a different batch size (``gamma_n`` for n up to
#: ~1e3 terms: 2.2e-13, rounded up).
SAME_ARITHMETIC = 1e-12

#: Sigmas allowed to a statistical estimate: a two-sided 5-sigma band is left by chance with
#: probability 5.7e-7 per check (normal approximation), so the suite does not flake.
STAT_SIGMAS = 5.0


def round_off(n_ops: int = 1, cond: float = 1.0, k: float = ROUNDINGS_PER_OP) -> float:
    """Worst-case relative round-off ``k * n_ops * eps * cond``.

    ``n_ops`` dependent operations each rounding ``k`` times (``gamma_{k n}``, Higham
    Lemma 3.1, to first order), amplified by the problem's relative condition number
    ``cond``.  Independent of the CPU and of the BLAS's summation order.
    """
    return float(k * n_ops * EPS * cond)


def state_round_off(n_steps: int) -> float:
    """Relative error of a state propagated over ``n_steps`` stable FOH steps.

    Each step adds at most ``STATE_ROUNDINGS_PER_STEP * eps`` of the state's peak and a
    stable step (``|Phi| <= 1`` in balanced coordinates) does not grow earlier errors, so
    after ``n`` steps the error is below ``16 n eps`` of the peak (4000 steps: 1.4e-11).
    """
    return float(STATE_ROUNDINGS_PER_STEP * n_steps * EPS)


def solver_round_off(n_steps: int, kappa: float = 1.0, fast_memory: float = 1.0) -> float:
    """Error of an exact (FOH) solver's output relative to its peak, from round-off only.

    ``state_round_off(n_steps)``: the states of the slow modes, whose terms in an output are of
    the output's size; plus ``OUTPUT_ROUNDINGS * eps * kappa * fast_memory``: the terms ``kappa``
    times the output's peak (a stiff tire's ``k_t x_u / m_u`` against the wheel acceleration,
    kappa ~ 1e6) come from a fast, damped mode that forgets a rounding after
    ``fast_memory`` steps (:func:`mode_memory_steps`, >= 1), so their error does not grow with
    ``n_steps``.
    """
    return float(state_round_off(n_steps) + OUTPUT_ROUNDINGS * EPS * kappa * max(1.0, fast_memory))


def lsim_expm_error(a, b, dt: float, n_memory: float, kappa: float = 1.0) -> float:
    """Bound on python-control's FOH ``forced_response`` error, relative to an output's peak.

    python-control steps with ``expm(M)``, ``M = [[A h, B h, 0], [0, 0, I], [0, 0, 0]]``.
    scipy's scaling-and-squaring ``expm`` has a backward error of order ``eps ||M||_1``
    (Al-Mohy and Higham, SIAM J. Matrix Anal. Appl. 31, 2009), so ``Phi``, ``Gamma0`` and
    ``Gamma1`` carry absolute errors up to ``4 eps ||M||_1`` of their own size: in the small
    entries of an unbalanced ``M`` (``B h`` ~ 1e4 against ``A h`` ~ 1) that is large.  The same
    error is made at every step, so the state's error is that per-step error summed over the
    filter's memory, ``n_memory = min(n_steps, 1 / (h |p_slow|))`` steps (``p_slow``: the
    slowest pole), and the output's error is ``kappa`` times the state's.

    Parameters
    ----------
    a, b : array_like
        The realisation python-control is given (``A``, ``B``).
    dt : float
        The step ``h``.
    n_memory : float
        Steps over which a systematic per-step error accumulates.
    kappa : float
        The output's terms over its peak.
    """
    a, b = np.atleast_2d(np.asarray(a, float)), np.atleast_2d(np.asarray(b, float))
    n, m = a.shape[0], b.shape[1]
    big = np.zeros((n + 2 * m, n + 2 * m))
    big[:n, :n] = a * dt
    big[:n, n:n + m] = b * dt
    big[n:n + m, n + m:] = np.eye(m)
    return float(ROUNDINGS_PER_OP * EPS * np.linalg.norm(big, 1) * n_memory * max(1.0, kappa))


def lsim_expm_cond_error(a, b, dt: float, n_memory: float, kappa: float = 1.0) -> float:
    """As :func:`lsim_expm_error`, with the matrix exponential's own relative condition number.

    ``expm``'s forward error is at most its backward error times ``cond_exp(M)``
    (``scipy.linalg.expm_cond``, Frobenius norm; Higham, *Functions of Matrices*, 2008, 3.1 and
    10.2): ``4 eps cond_exp(M)`` per step, carried over ``n_memory`` steps, times ``kappa``.
    Tighter than :func:`lsim_expm_error` for a well-scaled ``M`` (``cond_exp`` ~ ``||M||``), as
    loose for a stiff one (``cond_exp`` >> 1).
    """
    import scipy.linalg

    a, b = np.atleast_2d(np.asarray(a, float)), np.atleast_2d(np.asarray(b, float))
    n, m = a.shape[0], b.shape[1]
    big = np.zeros((n + 2 * m, n + 2 * m))
    big[:n, :n] = a * dt
    big[:n, n:n + m] = b * dt
    big[n:n + m, n + m:] = np.eye(m)
    return float(ROUNDINGS_PER_OP * EPS * scipy.linalg.expm_cond(big) * n_memory * max(1.0, kappa))


def memory_steps(poles, dt: float, n_steps: int) -> float:
    """``min(n_steps, 1 / (dt |Re p|_min))``: the steps over which a stable filter remembers an error."""
    slowest = float(np.min(np.abs(np.real(np.asarray(poles)))))
    return float(n_steps) if slowest == 0 else float(min(n_steps, 1.0 / (dt * slowest)))


def mode_poles(omega: float, zeta: float) -> np.ndarray:
    """The two poles of ``s^2 + 2 zeta omega s + omega^2`` (closed form, any ``zeta >= 0``)."""
    root = np.sqrt(complex(zeta**2 - 1.0))
    return np.array([omega * (-zeta + root), omega * (-zeta - root)])


def foh_input_error(f, dt) -> np.ndarray:
    """``1 - sinc(f dt)^2``: the amplitude lost by a sinusoid of ``f`` Hz sampled every ``dt`` and held
    first-order (the FOH's frequency response is ``sinc^2``; ``np.sinc(x) = sin(pi x) / (pi x)``).

    The error of an exact FOH solver driven by the samples of a smooth input, relative to the
    input's amplitude at ``f``: 1.3e-3 at 10 samples per period, 3.3e-5 at 63.
    """
    return 1.0 - np.sinc(np.asarray(f, float) * np.asarray(dt, float)) ** 2


def rms_relative_sigma(n_independent: float) -> float:
    """Relative standard deviation of an RMS estimated from ``n`` independent Gaussian samples.

    ``var(x^2) = 2 sigma^4`` so the mean square has relative deviation ``sqrt(2 / n)`` and its
    square root half that: ``1 / sqrt(2 n)``.  For a record of duration ``T`` of a process of
    bandwidth ``B``, ``n ~ 2 B T`` independent samples: the normalised random errors
    ``1 / sqrt(B T)`` of a mean square and ``1 / (2 sqrt(B T))`` of an RMS (Bendat and Piersol,
    *Random Data*, 4th ed., ch. 8).
    """
    return float(1.0 / np.sqrt(2.0 * n_independent))
