"""Complex modes of the damped system: the eigen-solution of the full-state model.

The full-state model with the physical damping matrix ``C`` has the quadratic
eigenvalue problem ``(lambda^2 M + lambda C + K) phi = 0``.  It is solved here
through its first companion linearisation, the pencil

``[[0, I], [-K, -C]] z = lambda [[I, 0], [0, M]] z``,  ``z = [phi, lambda phi]``,

with :func:`scipy.linalg.eig` (the same roots as the state matrix
``[[0, I], [-M^-1 K, -M^-1 C]]``, without inverting ``M``).  Its ``2 N`` roots
are grouped into ``N`` modes, each described by the quadratic
``s^2 + 2 zeta w s + w^2 = (s - lambda_1)(s - lambda_2)`` of its two roots:

* an oscillating (under-damped) mode is a conjugate pair ``lambda, conj(lambda)``:
  ``w = |lambda|``, ``zeta = -Re(lambda) / |lambda|``, ``w_d = |Im lambda|``;
* a non-oscillating (critically or over-damped) mode is two real roots
  ``lambda_1, lambda_2 <= 0``, reported as **one** mode with
  ``w = sqrt(lambda_1 lambda_2)``, ``zeta = -(lambda_1 + lambda_2) / (2 w) >= 1``
  and ``w_d = 0``.  For a proportionally damped system these are exactly the
  undamped frequency and the modal damping ratio of that mode, whatever the
  ratio.  The real roots are paired by the similarity of their shapes (largest
  modal assurance criterion first), which is exact for proportional damping
  (both roots of a mode share its real shape) and a heuristic otherwise;
* a rigid-body mode (a zero root) has ``w = 0``, ``w_d = 0`` and ``zeta = 0``
  when undamped (a double zero root) or ``inf`` when a damper acts on it (roots
  ``0`` and ``-c/m``), as for :attr:`ModalModel.damping_ratios`.

Zero roots come from the rigid-body modes of ``K`` (its null space, decided by
:func:`~suspension_ss.models.modal.rigid_body_tolerance` as for :class:`ModalModel`): with ``n_r`` rigid-body modes ``R`` and ``r``
the rank of ``R^T C R`` (the rigid-body motions a damper resists), the problem
has exactly ``2 n_r - r`` zero roots, and that many roots of smallest magnitude
are set to exactly 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .modal import RIGID_BODY_FACTOR, decompose

__all__ = ["ComplexModes", "complex_modes", "quadratic_eigen", "mac", "zero_root_count"]


def mac(a, b) -> float:
    """Modal assurance criterion of two (complex) shape vectors.

    ``|a^H b|^2 / ((a^H a) (b^H b))``: 1 for the same shape up to a complex
    factor, 0 for orthogonal shapes.

    Parameters
    ----------
    a, b : array_like
        Shape vectors of equal length (real or complex), not zero.

    Returns
    -------
    float
    """
    a, b = np.asarray(a, complex).ravel(), np.asarray(b, complex).ravel()
    return float(abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real))


@dataclass(frozen=True, eq=False)
class ComplexModes:
    """The complex modes of a damped :class:`MechanicalSystem`, ascending in natural frequency.

    Built by :meth:`MechanicalSystem.complex_modes`; arrays are read-only.

    Attributes
    ----------
    system : MechanicalSystem
        The system analysed, with its physical damping matrix.
    roots : numpy.ndarray, complex, shape (n_modes, 2)
        The two roots of each mode: ``(lambda, conj(lambda))`` with
        ``Im lambda > 0`` for an oscillating mode; ``(slow, fast)`` real roots
        (``|lambda_1| <= |lambda_2|``) for a non-oscillating or rigid-body mode.
    shapes : numpy.ndarray, complex, shape (n_dof, n_modes)
        Displacement part ``phi`` of the eigenvector of each mode's first root
        (:attr:`eigenvalues`), scaled so that ``phi^H M phi = 1`` and the entry of
        largest magnitude is real and positive (the first such where magnitudes tie
        to 1e-9).  For a proportionally damped system they are real and equal to
        :attr:`ModalModel.mode_shapes`.  The shape of the conjugate root is the
        conjugate; that of the fast real root of an over-damped mode is in
        :attr:`root_shapes`.
    root_shapes : numpy.ndarray, complex, shape (n_dof, n_modes, 2)
        The normalised shape of each of the two roots in :attr:`roots`.
    """

    system: object
    roots: np.ndarray
    shapes: np.ndarray
    root_shapes: np.ndarray

    def __repr__(self) -> str:
        hz = np.array2string(self.natural_frequencies_hz, precision=4)
        zeta = np.array2string(self.damping_ratios, precision=4)
        return f"ComplexModes(system={self.system.name!r}, natural_frequencies_hz={hz}, damping_ratios={zeta})"

    @property
    def n_modes(self) -> int:
        """Number of modes, equal to the number of degrees of freedom."""
        return self.roots.shape[0]

    @property
    def eigenvalues(self) -> np.ndarray:
        """The first root of each mode (rad/s, complex): ``Im >= 0``; the slow root of a real pair."""
        return self.roots[:, 0]

    @property
    def oscillating(self) -> np.ndarray:
        """True for each mode with a conjugate pair of roots (under-damped), False for real roots."""
        return self.roots[:, 0].imag > 0

    @property
    def natural_frequencies(self) -> np.ndarray:
        """``w = sqrt(lambda_1 lambda_2)`` (rad/s), ``|lambda|`` for an oscillating mode; ascending."""
        return np.sqrt(np.abs(self.roots[:, 0] * self.roots[:, 1]))

    @property
    def natural_frequencies_hz(self) -> np.ndarray:
        """Natural frequencies ``w / 2 pi`` (Hz)."""
        return self.natural_frequencies / (2 * np.pi)

    @property
    def damped_frequencies(self) -> np.ndarray:
        """``w_d = |Im lambda|`` (rad/s): 0 for a non-oscillating (over-damped or rigid-body) mode.

        (:attr:`ModalModel.damped_frequencies` gives NaN for those instead.)
        """
        return np.abs(self.roots[:, 0].imag)

    @property
    def damped_frequencies_hz(self) -> np.ndarray:
        """Damped frequencies ``w_d / 2 pi`` (Hz)."""
        return self.damped_frequencies / (2 * np.pi)

    @property
    def damping_ratios(self) -> np.ndarray:
        """``zeta = -(lambda_1 + lambda_2) / (2 w)``, i.e. ``-Re(lambda) / |lambda|`` for a conjugate pair.

        At least 1 for a non-oscillating mode; for a rigid-body mode (``w = 0``)
        0 when it is undamped and ``inf`` when a damper acts on it.  This is the
        ``"complex"`` damping ratio of the physical dampers; ``system.modal()``
        gives the ``"projected"`` one, ``diag(S^T C S) / (2 w_n)``, which differs
        for non-proportional damping (``definition=`` of
        :meth:`QuarterCar.with_damping_ratio <suspension_ss.QuarterCar.with_damping_ratio>`).
        """
        w = self.natural_frequencies
        two_zw = 0.0 - (self.roots[:, 0] + self.roots[:, 1]).real  # 0.0 - x: no -0.0 for undamped modes
        with np.errstate(divide="ignore", invalid="ignore"):
            z = two_zw / (2 * w)
        rigid = w == 0
        z[rigid] = np.where(two_zw[rigid] > 0, np.inf, 0.0)
        return z

    @property
    def decay_rates(self) -> np.ndarray:
        """``zeta w = -(lambda_1 + lambda_2) / 2`` (1/s), the mean decay rate of each mode."""
        return 0.0 - 0.5 * (self.roots[:, 0] + self.roots[:, 1]).real


def quadratic_eigen(mass, stiffness, damping):
    """All ``2 N`` roots and shapes of ``(lambda^2 M + lambda C + K) phi = 0``.

    Parameters
    ----------
    mass, stiffness, damping : numpy.ndarray, shape (N, N)
        ``M`` (positive definite), ``K`` and ``C``.

    Returns
    -------
    lam : numpy.ndarray, complex, shape (2N,)
        The roots (rad/s) in LAPACK's order; the :func:`zero_root_count` roots of
        smallest magnitude are set to exactly 0.
    phi : numpy.ndarray, complex, shape (N, 2N)
        Displacement part of each eigenvector, not normalised.
    """
    m, k, c = (np.asarray(a, float) for a in (mass, stiffness, damping))
    n = m.shape[0]
    # scale time by w0 so the two block rows are of one size: mu = lambda / w0
    w0 = np.sqrt(max(np.max(np.abs(np.linalg.eigvals(np.linalg.solve(m, k)))), np.finfo(float).tiny))
    if not np.any(k):
        w0 = max(float(np.max(np.abs(np.linalg.eigvals(np.linalg.solve(m, c))))), 1.0)
    eye, zero = np.eye(n), np.zeros((n, n))
    a = np.block([[zero, eye], [-k / w0**2, -c / w0]])
    b = np.block([[eye, zero], [zero, m]])
    mu, z = scipy.linalg.eig(a, b)
    lam = mu * w0
    if not np.any(c):  # undamped: the roots are imaginary, clear the round-off of their real parts
        lam = 1j * lam.imag
    n_zero = zero_root_count(m, k, c)
    if n_zero:
        lam[np.argsort(np.abs(lam), kind="stable")[:n_zero]] = 0.0
    return lam, z[:n]


def zero_root_count(mass, stiffness, damping) -> int:
    """Number of zero roots of ``(lambda^2 M + lambda C + K) phi = 0``: ``2 n_r - rank(R^T C R)``.

    Parameters
    ----------
    mass, stiffness, damping : numpy.ndarray, shape (N, N)
        ``M``, ``K`` and ``C``.

    Returns
    -------
    int
        Two per undamped rigid-body mode of ``K``, one per rigid-body motion
        resisted by a damper.
    """
    lam, _, _, s, _ = decompose(np.asarray(mass, float)[None], np.asarray(stiffness, float)[None])
    rigid = s[0][:, lam[0] == 0]
    n_r = rigid.shape[1]
    if not n_r:
        return 0
    c = np.asarray(damping, float)
    scale = max(float(np.max(np.abs(s[0].T @ c @ s[0]))), np.finfo(float).tiny)
    tol = RIGID_BODY_FACTOR * len(c) * np.finfo(float).eps * scale  # the null-space rule of K, on C
    rank = int(np.linalg.matrix_rank(rigid.T @ c @ rigid, tol=tol))
    return 2 * n_r - rank


def _normalise(phi: np.ndarray, mass: np.ndarray) -> np.ndarray:
    """``phi^H M phi = 1`` and the (first) entry of largest magnitude real and positive."""
    norm = np.sqrt(np.einsum("ik,ij,jk->k", phi.conj(), mass, phi).real)
    phi = phi / norm
    mag = np.abs(phi)
    first = np.argmax(mag >= mag.max(axis=0, keepdims=True) * (1 - 1e-9), axis=0)
    pivot = phi[first, np.arange(phi.shape[1])]
    phi = phi * (np.abs(pivot) / pivot)
    # the pivot is now real: clear the round-off of its imaginary part
    phi[first, np.arange(phi.shape[1])] = phi[first, np.arange(phi.shape[1])].real
    return phi


def _pair_real(lam: np.ndarray, phi: np.ndarray) -> list[tuple[int, int]]:
    """Pair real roots by shape similarity: the pair of largest MAC first (greedy)."""
    idx = list(range(lam.size))
    pairs = []
    while idx:
        best, pair = -1.0, None
        for i_pos, i in enumerate(idx):
            for j in idx[i_pos + 1:]:
                value = mac(phi[:, i], phi[:, j])
                if value > best + 1e-12:
                    best, pair = value, (i, j)
        i, j = pair
        idx.remove(i)
        idx.remove(j)
        pairs.append((i, j) if abs(lam[i]) <= abs(lam[j]) else (j, i))
    return pairs


def complex_modes(system) -> ComplexModes:
    """The complex modes of *system* with its physical damping matrix.

    See the module notes for how conjugate pairs, over-damped (real) roots and
    rigid-body modes become one entry per mode.

    Parameters
    ----------
    system : MechanicalSystem
        The physical system (its ``mass``, ``stiffness`` and ``damping``).

    Returns
    -------
    ComplexModes
        One entry per degree of freedom, ascending in natural frequency (ties in
        LAPACK's order).

    Examples
    --------
    A single degree of freedom ``m = 1``, ``k = 4``, ``c = 0.8``: ``w = 2``, ``zeta = 0.2``.

    >>> from suspension_ss import MechanicalSystem
    >>> modes = MechanicalSystem([[1.0]], [[4.0]], [[0.8]]).complex_modes()
    >>> modes.natural_frequencies, modes.damping_ratios
    (array([2.]), array([0.2]))
    """
    mass = np.asarray(system.mass, float)
    lam, phi = quadratic_eigen(mass, system.stiffness, system.damping)
    phi = _normalise(phi, mass)
    # an oscillating mode: a root with Im > 0 and exactly its conjugate (shape likewise)
    upper = np.flatnonzero(lam.imag > 0)
    roots = [(lam[i], lam[i].conj()) for i in upper]
    shapes = [(phi[:, i], phi[:, i].conj()) for i in upper]
    real = np.flatnonzero(lam.imag == 0)
    for i, j in _pair_real(lam[real], phi[:, real]):
        roots.append((lam[real[i]], lam[real[j]]))
        shapes.append((phi[:, real[i]], phi[:, real[j]]))
    roots = np.array(roots, dtype=complex).reshape(-1, 2)
    root_shapes = np.array(shapes, dtype=complex).reshape(-1, 2, mass.shape[0]).transpose(2, 0, 1)
    order = np.argsort(np.sqrt(np.abs(roots[:, 0] * roots[:, 1])), kind="stable")
    roots, root_shapes = roots[order], root_shapes[:, order]
    shapes = root_shapes[..., 0].copy()
    for arr in (roots, shapes, root_shapes):
        arr.setflags(write=False)
    return ComplexModes(system, roots, shapes, root_shapes)
