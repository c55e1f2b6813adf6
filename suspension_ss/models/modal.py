"""Modal analysis exactly as the paper's Section III, generalised to any N.

Substituting ``x = M^-1/2 q`` into ``M x'' + K x = F`` and pre-multiplying by
``M^-1/2`` gives ``q'' + Y q = M^-1/2 F`` with the mass-normalised stiffness
``Y = M^-1/2 K M^-1/2``.  Its orthonormal eigenvectors form the modal matrix
``P``; with ``q = P r`` the modal coordinates obey
``r'' + diag(2 zeta w) r' + diag(w^2) r = P^T M^-1/2 F`` and ``x = M^-1/2 P r``.
The mode shapes ``S = M^-1/2 P`` are mass-normalised: ``S^T M S = I``.
"""

from __future__ import annotations

import dataclasses
import functools
import numbers
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from .._checks import MAX_DAMPING_RATIO, _finite_number, real_array
from .._html import card, esc, number, table
from .._quantity import is_quantity
from ..core.form import OutputMatrices, SecondOrderForm
from ..errors import CouplingWarning, InvalidParameterError, ParameterTypeError, describe
from ..units import to_si
from .protocol import SingleDesign
from .realisation import build_state_space, physical_initial_state

__all__ = ["ModalModel", "ModalInput", "Rayleigh", "modal_analysis", "batched_modal_analysis", "decompose",
           "rigid_body_tolerance", "damping_coupling_ratio", "CLUSTER_RTOL", "PROPORTIONAL_RTOL"]

#: A direction of the diagonally scaled ``K_s`` with an eigenvalue below
#: ``RIGID_BODY_FACTOR * N * eps * ||K_s||_2`` is a rigid-body direction (:func:`rigid_body_tolerance`).
#: Computed null directions of an exactly singular ``K`` sit at or below ``0.53 N eps ||K_s||``
#: (3000 random assembled stiffness matrices, N 2..12, rates spread 1e8, lengths 1e6), and the
#: smallest elastic one at 7.6e4 N eps; a factor 10 keeps a margin on both sides.
RIGID_BODY_FACTOR = 10.0

#: Eigenvalues of ``Y`` whose consecutive gaps are at most ``CLUSTER_RTOL * ||Y||_2`` form one cluster:
#: a repeated or numerically repeated frequency, whose basis ``eigh`` leaves arbitrary.  Why this
#: value: an eigenvector separated from the others by a gap ``g`` carries an angle error of about
#: ``N eps ||Y|| / g`` (Davis-Kahan, with the residual ``N eps ||Y||`` of a backward-stable ``eigh``),
#: so across a gap wider than ``1e-4 ||Y||`` the computed shapes are right to ``N eps / 1e-4 = N
#: 2.2e-12`` and the projected damping of a commuting ``C`` shows no more coupling than that (below
#: :data:`COUPLING_FLOOR_FACTOR`'s floor); inside a cluster the basis is rotated to diagonalise the
#: projected damping (:func:`_align_clusters`).  A wider cluster costs nothing wrong: the rotation is
#: kept only where it lowers the coupling the modal model drops.
CLUSTER_RTOL = 1e-4

#: The modal model is decoupled (``is_proportionally_damped``) when the coupling it drops,
#: :attr:`ModalModel.coupling_ratio` (to first order the relative error of a modal response near
#: resonance), is at most this: the modal and full-state models then agree to about 1e-9.
PROPORTIONAL_RTOL = 1e-9

#: Off-diagonal entries of the projected damping below ``COUPLING_FLOOR_FACTOR * N * eps / CLUSTER_RTOL
#: * ||C~||_2`` (the eigenvector error across a cluster gap, times ``||C~||``), and of the rotated
#: stiffness below ``COUPLING_FLOOR_FACTOR * N * eps * ||Y||_2`` (the round-off of ``Q^T diag(lambda) Q``
#: and of ``eigh`` itself), are round-off of an exact zero and count as no coupling; a factor 10 of margin.
COUPLING_FLOOR_FACTOR = 10.0


@dataclass(frozen=True)
class Rayleigh:
    """Proportional (Rayleigh) damping ``C = alpha M + beta K``.

    Mode ``i`` then has ``2 zeta_i w_i = alpha + beta w_i^2``.

    Parameters
    ----------
    alpha : float
        Mass-proportional coefficient (1/s), non-negative, at most ``MAX_COEFFICIENT``.
    beta : float
        Stiffness-proportional coefficient (s), non-negative, at most ``MAX_COEFFICIENT``.

    Raises
    ------
    InvalidParameterError
        For a negative, non-finite or larger than ``MAX_COEFFICIENT`` (1e30, the
        package's largest SI magnitude) coefficient: ``beta = 1e308`` made the
        modal damping ``beta w^2`` infinite.
    ParameterTypeError
        For a coefficient that is not a real number (complex and bool included).
    """

    #: The largest coefficient accepted (SI units), as for every physical parameter.
    MAX_COEFFICIENT = 1e30

    alpha: float = 0.0
    beta: float = 0.0

    def __post_init__(self) -> None:
        for label in ("alpha", "beta"):
            value = getattr(self, label)
            if isinstance(value, bool) or not isinstance(value, numbers.Real):
                raise ParameterTypeError(f"Rayleigh {label}={describe(value)}: expected a real number")
            try:
                value = float(value)
            except OverflowError:  # an int beyond the float range
                value = np.inf
            if not np.isfinite(value) or value < 0 or value > self.MAX_COEFFICIENT:
                raise InvalidParameterError(
                    f"Rayleigh {label}={describe(getattr(self, label))}: expected a finite, non-negative "
                    f"coefficient, at most {self.MAX_COEFFICIENT:g}"
                )
            object.__setattr__(self, label, value)

    @classmethod
    def from_ratios(cls, zeta1, omega1, zeta2, omega2) -> Rayleigh:
        """Coefficients that give two damping ratios at two frequencies.

        Solves ``zeta_i = alpha / (2 w_i) + beta w_i / 2`` for the two points.

        Parameters
        ----------
        zeta1, omega1 : float
            Damping ratio wanted at the first frequency (rad/s; a quantity or a
            string such as ``"2 Hz"`` is converted by the frequency rule of
            :mod:`suspension_ss.units`).
        zeta2, omega2 : float
            Damping ratio wanted at the second, different frequency (rad/s).

        Returns
        -------
        Rayleigh
        """
        w1, w2 = (_finite_number(to_si(w, "angular frequency", label) if isinstance(w, str) or is_quantity(w) else w,
                                 label) for w, label in ((omega1, "omega1"), (omega2, "omega2")))
        if w1 <= 0 or w2 <= 0 or w1 == w2:
            raise InvalidParameterError(
                f"omega1={w1}, omega2={w2}: expected two different positive frequencies (rad/s)"
            )
        mat = np.array([[1 / (2 * w1), w1 / 2], [1 / (2 * w2), w2 / 2]])
        targets = [_finite_number(zeta1, "zeta1"), _finite_number(zeta2, "zeta2")]
        alpha, beta = np.linalg.solve(mat, targets)
        return cls(alpha, beta)

    def ratios(self, omega: np.ndarray) -> np.ndarray:
        """Damping ratios at given natural frequencies.

        Parameters
        ----------
        omega : array_like
            Natural frequencies (rad/s), all positive and finite.

        Returns
        -------
        numpy.ndarray

        Raises
        ------
        InvalidParameterError
            For a zero (``alpha / (2 w)`` would be infinite), negative or
            non-finite frequency, or ratios too large for a float.
        ParameterTypeError
            For complex or non-numeric frequencies.
        """
        omega = np.asarray(real_array(omega, "omega"), float)
        if np.any(omega <= 0):
            bad = omega[omega <= 0].ravel()[0]
            raise InvalidParameterError(
                f"omega contains {bad:g} rad/s: Rayleigh damping ratios need positive natural frequencies "
                "(alpha / (2 omega) is infinite at 0; a rigid-body mode has no damping ratio)"
            )
        with np.errstate(over="ignore"):
            out = self.alpha / (2 * omega) + self.beta * omega / 2
        if not np.all(np.isfinite(out)):
            bad = omega[~np.isfinite(out)].ravel()[0]
            raise InvalidParameterError(
                f"omega contains {bad:g} rad/s: with {self} its damping ratio overflows a float; "
                "give frequencies in rad/s of a physical mode"
            )
        return out


@dataclass(frozen=True, eq=False)
class ModalInput:
    """How one input drives the modal coordinates.

    The modal force of input ``u`` is ``gain * u + rate_gain * u'``, i.e. the
    input's column of ``P^T M^-1/2 (B_k y + B_c y')`` (or ``P^T M^-1/2 B_f f``).

    Attributes
    ----------
    name : str
        Input name.
    kind : {"road", "force"}
        Road displacement or direct force.
    gain : numpy.ndarray
        Per-mode coefficient on the input itself (kg^-1/2 N/m for a road, kg^-1/2 for a force).
    rate_gain : numpy.ndarray
        Per-mode coefficient on the input's rate (zero for forces).
    """

    name: str
    kind: str
    gain: np.ndarray
    rate_gain: np.ndarray


@dataclass(frozen=True, eq=False)
class ModalModel(SingleDesign):
    """The decoupled modal model of a :class:`MechanicalSystem`.

    Built by :meth:`MechanicalSystem.modal`; attributes are read-only.

    Attributes
    ----------
    system : MechanicalSystem
        The physical system analysed.
    eigenvalues : numpy.ndarray
        Eigenvalues ``lambda = w^2`` of ``Y`` (rad^2/s^2), ascending; one per
        null direction of ``K`` (see *rigid_body_tolerance*) is set to exactly 0.
    modal_matrix : numpy.ndarray
        ``P``: orthonormal eigenvectors of ``Y`` as columns.
    mass_inv_sqrt : numpy.ndarray
        ``M^-1/2`` (kg^-1/2).
    modal_damping : numpy.ndarray
        ``2 zeta_i w_i`` per mode (1/s), the diagonal of the modal damping.
    damping_source : str
        ``"ratios"``, ``"rayleigh"``, ``"projection"`` or ``"undamped"``.
    damping_coupling : numpy.ndarray
        Off-diagonal part of ``S^T C S`` for a projected physical damping matrix
        (zeros otherwise): the coupling the modal model neglects.  Within a repeated
        or clustered eigenspace (eigenvalues closer than ``CLUSTER_RTOL ||Y||``) the
        shapes are rotated to diagonalise ``S^T C S`` there, so a damping that
        commutes with the stiffness leaves no coupling.
    mode_shapes : numpy.ndarray
        ``S = M^-1/2 P`` (kg^-1/2), columns mass-normalised (``S^T M S = I``);
        computed by the Cholesky route for a non-diagonal ``M`` (see :func:`decompose`).
        Sign convention: the entry of largest magnitude in each column is positive
        (the first such entry, where magnitudes tie to 1e-9).
    rigid_body_tolerance : float
        The threshold this analysis used: an eigenvalue of the diagonally scaled
        stiffness ``D K D`` (``D = diag(K)^-1/2``) below it is a rigid-body
        direction (:func:`rigid_body_tolerance`).
    stiffness_coupling : numpy.ndarray
        Off-diagonal part of ``S^T K S`` inside the clusters whose shapes were
        rotated to diagonalise the damping (zeros elsewhere, and wherever the
        frequencies repeat exactly): the stiffness coupling the modal model
        neglects, at most the cluster's spread of ``w^2`` (rad^2/s^2).
    """

    system: object
    eigenvalues: np.ndarray
    modal_matrix: np.ndarray
    mass_inv_sqrt: np.ndarray
    modal_damping: np.ndarray
    damping_source: str
    damping_coupling: np.ndarray
    mode_shapes: np.ndarray
    rigid_body_tolerance: float
    stiffness_coupling: np.ndarray = None

    def __post_init__(self) -> None:
        if self.stiffness_coupling is None:
            zero = np.zeros((self.n_modes, self.n_modes))
            zero.setflags(write=False)
            object.__setattr__(self, "stiffness_coupling", zero)

    def __getstate__(self) -> dict:
        # the fields only: cached derived values (read-only mappings) are rebuilt on demand
        names = {f.name for f in dataclasses.fields(self)}
        return {k: v for k, v in self.__dict__.items() if k in names}

    def __repr__(self) -> str:
        hz = np.array2string(self.natural_frequencies_hz, precision=4)
        zeta = np.array2string(self.damping_ratios, precision=4)
        return (f"ModalModel(system={self.system.name!r}, natural_frequencies_hz={hz}, "
                f"damping_ratios={zeta}, damping_source={self.damping_source!r})")

    def _repr_html_(self) -> str:
        """The notebook summary: one row per mode (frequency in Hz and rad/s, damping ratio), the signals."""
        rows = [(i + 1, number(f, "Hz"), number(w, "rad/s"), number(z))
                for i, (f, w, z) in enumerate(zip(self.natural_frequencies_hz, self.natural_frequencies,
                                                  self.damping_ratios))]
        return card(f"ModalModel of {self.system.name}",
                    table(rows, ("mode", "natural frequency", "", "damping ratio"), raw=True),
                    f"damping: {esc(self.damping_source)}; outputs: {esc(', '.join(self.output_names))}")

    # ----------------------------------------------------------- properties
    @property
    def n_modes(self) -> int:
        """Number of modes (equal to the number of degrees of freedom)."""
        return self.eigenvalues.shape[0]

    @property
    def natural_frequencies(self) -> np.ndarray:
        """Undamped natural frequencies ``w_i`` (rad/s), ascending."""
        return np.sqrt(self.eigenvalues)

    @property
    def natural_frequencies_hz(self) -> np.ndarray:
        """Undamped natural frequencies ``f_i = w_i / 2 pi`` (Hz)."""
        return self.natural_frequencies / (2 * np.pi)

    @property
    def n_rigid_body_modes(self) -> int:
        """Number of rigid-body modes: the dimension of the null space of ``K``."""
        return int(np.count_nonzero(self.eigenvalues == 0))

    @property
    def stiffness_normalized(self) -> np.ndarray:
        """``Y = M^-1/2 K M^-1/2`` (1/s^2)."""
        m = self.mass_inv_sqrt
        return m @ self.system.stiffness @ m

    @property
    def damping_ratios(self) -> np.ndarray:
        """Damping ratio of each mode, ``modal_damping / (2 w)``.

        A rigid-body mode (``w = 0``) has ratio 0 when undamped and ``inf``
        when it has viscous damping (``2 zeta w`` is then finite but ``zeta`` is not).
        For a model built from physical dampers (``system.modal()``) this is the
        ``"projected"`` ratio, ``diag(S^T C S) / (2 w_n)``; the full-state model's
        ``complex_modes().damping_ratios`` is the ``"complex"`` one
        (:data:`~suspension_ss.vehicles.base.DAMPING_DEFINITIONS`).
        """
        w = self.natural_frequencies
        with np.errstate(divide="ignore", invalid="ignore"):
            z = self.modal_damping / (2 * w)
        z[w == 0] = np.where(self.modal_damping[w == 0] > 0, np.inf, 0.0)
        return z

    @property
    def damped_frequencies(self) -> np.ndarray:
        """``w_d = w sqrt(1 - zeta^2)`` (rad/s) (errata note 1: not ``sqrt(1 - zeta)``).

        A critically or over-damped mode (``zeta >= 1``) does not oscillate and has
        no damped frequency: its entry is NaN.
        """
        z = self.damping_ratios
        with np.errstate(invalid="ignore"):
            wd = self.natural_frequencies * np.sqrt(1 - z**2)
        wd[z >= 1] = np.nan
        return wd

    @property
    def modal_inputs(self) -> Mapping[str, ModalInput]:
        """Each input's modal force ``P^T M^-1/2 (...)`` by input name."""
        return self._modal_inputs

    @functools.cached_property
    def _modal_inputs(self) -> Mapping[str, ModalInput]:
        s = self.mode_shapes
        sysm = self.system
        out = {}
        for j, name in enumerate(sysm.road_names):
            out[name] = ModalInput(name, "road", s.T @ sysm.road_stiffness[:, j], s.T @ sysm.road_damping[:, j])
        for j, name in enumerate(sysm.force_names):
            out[name] = ModalInput(name, "force", s.T @ sysm.force_matrix[:, j], np.zeros(self.n_modes))
        return MappingProxyType(out)

    @property
    def coupling_ratio(self) -> float:
        """Largest coupling the modal model drops, relative to the modes' own damping (0 when decoupled).

        For each pair of modes ``|c_ij| / sqrt(c_ii c_jj)`` of the projected damping, plus
        ``|k_ij| / sqrt(c_ii w_i c_jj w_j)`` of the :attr:`stiffness_coupling` inside a
        rotated cluster (the coupling over the resonant dynamic stiffness ``c_i w_i``): to
        first order the relative error of the modal response at resonance.  Entries at the
        round-off level (see ``COUPLING_FLOOR_FACTOR``) count as zero; a coupling into an
        undamped mode is ``inf``.
        """
        return coupling_ratio(self.eigenvalues, self.modal_damping, self.damping_coupling,
                              self.stiffness_coupling)

    def equivalent_damping_matrix(self) -> np.ndarray:
        """The physical damping matrix the modal damping stands for, ``M S diag(2 zeta w) S^T M``."""
        ms = self.system.mass @ self.mode_shapes
        c = ms @ np.diag(self.modal_damping) @ ms.T
        return 0.5 * (c + c.T)

    def full_state_system(self):
        """The physical system with :meth:`equivalent_damping_matrix` in place of ``C``.

        Its full-state model has exactly the modal model's response (where a cluster's
        shapes were rotated and left a :attr:`stiffness_coupling`, the stiffness is
        replaced too, by ``M S diag(w^2) S^T M``).
        """
        if not np.any(self.stiffness_coupling):
            return self.system.replace(damping=self.equivalent_damping_matrix())
        ms = self.system.mass @ self.mode_shapes
        k = ms @ np.diag(self.eigenvalues) @ ms.T
        return self.system.replace(damping=self.equivalent_damping_matrix(), stiffness=0.5 * (k + k.T))

    # ------------------------------------------------------------- dynamics
    @functools.cached_property
    def output_matrices(self) -> OutputMatrices:
        """The outputs in the modal coordinates ``r`` (accelerations eliminated with the modal damping)."""
        return self.form.outputs(self.system.output_spec)

    @functools.cached_property
    def form(self) -> SecondOrderForm:
        """The decoupled second-order form ``r'' = -diag(w^2) r - diag(2 zeta w) r' + S^T (...)``."""
        s = self.mode_shapes
        sysm = self.system
        return SecondOrderForm(
            transform=s,
            stiffness=np.diag(self.eigenvalues),
            damping=np.diag(self.modal_damping),
            road_gain=s.T @ sysm.road_stiffness,
            road_rate_gain=s.T @ sysm.road_damping,
            force_gain=s.T @ sysm.force_matrix,
            modal=True,
        )

    @property
    def output_names(self) -> tuple[str, ...]:
        """Physical output names (those of the system)."""
        return self.system.output_names

    @property
    def rate_dependent_outputs(self) -> tuple[str, ...]:
        """Outputs with a direct road-velocity term (left out of ``state_space()`` by default)."""
        om = self.output_matrices
        return tuple(n for n, dep in zip(om.names, om.rate_dependent()) if dep)

    @property
    def state_names(self) -> tuple[str, ...]:
        """States of :meth:`state_space`: ``r1, w1, r2, w2, ...``."""
        return tuple(f"{p}{i + 1}" for i in range(self.n_modes) for p in ("r", "w"))

    def state_space(self, *, road_rate_inputs: bool = False):
        """The decoupled modal model as a named :class:`control.StateSpace`.

        ``A`` is block diagonal with one ``[[0, 1], [-w_i^2, -2 zeta_i w_i]]``
        block per mode.  The states of mode ``i`` are ``r_i`` (modal coordinate)
        and ``w_i = r_i' - g_c,i y``, where ``g_c`` is the road-rate gain of
        :attr:`modal_inputs`; so the tire damper's ``c_t y'`` enters through the
        input and output matrices (a first-order numerator) and the input stays
        road displacement (errata note 3).

        Parameters
        ----------
        road_rate_inputs : bool
            As for :meth:`MechanicalSystem.state_space`.

        Returns
        -------
        control.StateSpace
        """
        base = [f"r{i + 1}" for i in range(self.n_modes)] + [f"w{i + 1}" for i in range(self.n_modes)]
        return build_state_space(self.system, self.form, interleave=True, state_names=base,
                                 road_rate_inputs=road_rate_inputs, name=f"{self.system.name}_modal")

    def initial_state(self, x0=None, v0=None, road0=None) -> np.ndarray:
        """State vector of :meth:`state_space` for physical initial conditions.

        ``r0 = S^T M x0`` and ``r0' = S^T M v0`` (because ``S^T M S = I``).

        Parameters
        ----------
        x0, v0 : array_like, shape (N,), optional
            Initial physical displacements (m) and velocities (m/s); default zero.
        road0 : array_like, optional
            Road displacements at t = 0 (``w = r' - g_c y``).

        Returns
        -------
        numpy.ndarray
            The state ``[r1, w1, r2, w2, ...]``.
        """
        return physical_initial_state(self.system, self.form, x0, v0, road0, interleave=True)


# -------------------------------------------------------------------- analysis
def rigid_body_tolerance(stiffness: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The rigid-body (null) directions of ``K``, decided from the stiffness itself.

    ``K`` is first made scale-free by its own diagonal, ``K_s = D K D`` with
    ``D = diag(K)^-1/2`` (a unit diagonal; a coordinate with no stiffness keeps
    scale 1), so that a soft spring is judged against the springs it shares a
    coordinate with, not against the stiffest spring of the system: the
    congruence leaves the null space, and so the number of rigid-body modes,
    unchanged.  The eigenvalues of ``K_s`` carry an absolute error of a few
    ``N eps ||K_s||_2``; an eigenvalue below ``RIGID_BODY_FACTOR * N * eps *
    ||K_s||_2`` cannot be told from zero, and its direction is rigid.  The
    natural frequencies play no part: a slow mode keeps its frequency however
    much faster the others are.

    Parameters
    ----------
    stiffness : numpy.ndarray, shape (..., N, N)
        Stiffness matrices (N/m).

    Returns
    -------
    tolerance : numpy.ndarray, shape (...)
        The threshold on the eigenvalues of ``K_s`` (dimensionless).
    mu : numpy.ndarray, shape (..., N)
        The eigenvalues of ``K_s``, ascending.
    """
    diag = np.diagonal(stiffness, axis1=-2, axis2=-1)
    d = 1.0 / np.sqrt(np.where(diag > 0, diag, 1.0))
    mu = np.linalg.eigvalsh(d[..., :, None] * stiffness * d[..., None, :])
    n = stiffness.shape[-1]
    tol = RIGID_BODY_FACTOR * n * np.finfo(float).eps * np.max(np.abs(mu), axis=-1, initial=0.0)
    return tol, mu


def _symmetric(a: np.ndarray) -> np.ndarray:
    return 0.5 * (a + np.swapaxes(a, -1, -2))


def _is_diagonal(mass: np.ndarray) -> bool:
    diag = np.diagonal(mass, axis1=-2, axis2=-1)
    return np.count_nonzero(mass - diag[..., :, None] * np.eye(mass.shape[-1])) == 0


def _fix_signs(p: np.ndarray, s: np.ndarray) -> None:
    """Make the largest entry of every column of ``S`` positive (the first, where they tie to 1e-9)."""
    mag = np.abs(s)
    first = np.argmax(mag >= mag.max(axis=-2, keepdims=True) * (1 - 1e-9), axis=-2)
    sign = np.sign(np.take_along_axis(s, first[..., None, :], axis=-2))
    sign[sign == 0] = 1.0
    s *= sign
    p *= sign


def decompose(mass: np.ndarray, stiffness: np.ndarray):
    """Eigen-solution of ``K s = lambda M s`` for a stack of systems (D, n, n), batched.

    A diagonal ``M`` takes the paper's route, ``Y = M^-1/2 K M^-1/2`` with the
    elementwise ``M^-1/2``.  Any other ``M`` takes the Cholesky route of LAPACK's
    ``sygv`` (as :func:`scipy.linalg.eigh` ``(K, M)``), batched: ``M = L L^T``,
    ``L^-1 K L^-T = P_c diag(lambda) P_c^T`` and ``S = L^-T P_c``, which never
    forms ``M^-1`` nor ``M^-1/2`` on the way to ``S``.  ``P`` (the eigenvectors of
    ``M^-1/2 K M^-1/2``) is then ``M^1/2 S``.  The frequencies and shapes carry a
    relative error of about ``cond(M) * eps`` at worst.

    The lowest ``n_r`` eigenvalues are set to exactly 0, ``n_r`` being the
    dimension of the null space of ``K`` (:func:`rigid_body_tolerance`).

    Returns
    -------
    lam, p, m_inv_sqrt, s, tol : numpy.ndarray
        Eigenvalues (D, n) ascending with rigid-body ones set to 0, ``P``, ``M^-1/2``,
        ``S`` (``S^T M S = I``) and the rigid-body threshold on ``K`` (D,).
    """
    n = mass.shape[-1]
    tol, mu = rigid_body_tolerance(stiffness)
    n_rigid = np.sum(mu <= tol[..., None], axis=-1)
    if _is_diagonal(mass):
        d = 1.0 / np.sqrt(np.diagonal(mass, axis1=-2, axis2=-1))  # the paper's elementwise M^-1/2
        m_inv_sqrt = d[..., :, None] * np.eye(n)
        lam, p = np.linalg.eigh(_symmetric(d[..., :, None] * stiffness * d[..., None, :]))
        s = d[..., :, None] * p
    else:
        chol = np.linalg.cholesky(mass)
        y = np.linalg.solve(chol, np.swapaxes(np.linalg.solve(chol, stiffness), -1, -2))
        lam, pc = np.linalg.eigh(_symmetric(y))
        s = np.linalg.solve(np.swapaxes(chol, -1, -2), pc)
        vals, vecs = np.linalg.eigh(mass)
        m_inv_sqrt = _symmetric((vecs / np.sqrt(vals)[..., None, :]) @ np.swapaxes(vecs, -1, -2))
        m_sqrt = _symmetric((vecs * np.sqrt(vals)[..., None, :]) @ np.swapaxes(vecs, -1, -2))
        p = m_sqrt @ s
    rigid = np.arange(n) < n_rigid[..., None]
    lam = np.where(rigid, 0.0, np.maximum(lam, 0.0))  # K is validated PSD: negatives are round-off
    _fix_signs(p, s)
    return lam, p, m_inv_sqrt, s, tol


def _damping(zeta, omega, s, system):
    n = omega.shape[0]
    coupling = np.zeros((n, n))
    if zeta is None:
        if not np.any(system.damping):
            return np.zeros(n), "undamped", coupling
        proj = s.T @ system.damping @ s
        proj = 0.5 * (proj + proj.T)
        diag = np.diag(proj).copy()
        return diag, "projection", proj - np.diag(diag)
    if isinstance(zeta, Rayleigh):
        return zeta.alpha + zeta.beta * omega**2, "rayleigh", coupling
    if isinstance(zeta, (str, bytes, bool)) or (
        not isinstance(zeta, (numbers.Real, np.ndarray, list, tuple))
    ):
        raise ParameterTypeError(
            f"zeta={describe(zeta)}: expected None, a damping ratio, one ratio per mode, or Rayleigh(alpha, beta)"
        )
    z = real_array(zeta, "zeta")
    if z.ndim == 0:
        z = np.full(n, float(z))
    elif z.shape != (n,):
        raise InvalidParameterError(
            f"zeta has {z.size} values for {n} modes: give one damping ratio, or one per mode"
        )
    if np.any(z < 0):
        raise InvalidParameterError(
            f"zeta={z.tolist()}: damping ratios must be non-negative (zeta >= 1 is allowed: over-damped)"
        )
    if np.any(z > MAX_DAMPING_RATIO):
        raise InvalidParameterError(
            f"zeta={z.tolist()}: damping ratios above {MAX_DAMPING_RATIO:g} are not physical (a mode that "
            "damped is a rigid link): give ratios up to that, or model the damper in the damping matrix"
        )
    return 2 * z * omega, "ratios", coupling


def rayleigh_damping(value) -> Rayleigh:
    """A :class:`Rayleigh` from itself or an ``(alpha, beta)`` pair (the ``rayleigh=`` argument)."""
    if isinstance(value, Rayleigh):
        return value
    if isinstance(value, (tuple, list, np.ndarray)) and len(value) == 2:
        return Rayleigh(*(v.item() if isinstance(v, np.generic) else v for v in value))
    raise ParameterTypeError(f"rayleigh={describe(value)}: expected (alpha, beta) or a Rayleigh")


def coupling_ratio(eigenvalues, modal_damping, damping_coupling, stiffness_coupling) -> float:
    """The largest dropped coupling of a modal model (see :attr:`ModalModel.coupling_ratio`).

    Parameters
    ----------
    eigenvalues, modal_damping : numpy.ndarray, shape (N,)
        ``w^2`` and ``2 zeta w`` per mode.
    damping_coupling, stiffness_coupling : numpy.ndarray, shape (N, N)
        The off-diagonal damping and stiffness the modal model leaves out.

    Returns
    -------
    float
    """
    n = eigenvalues.shape[0]
    if n == 0:
        return 0.0
    eps = np.finfo(float).eps
    c_norm = np.linalg.norm(np.diag(modal_damping) + damping_coupling, 2)
    y_norm = float(np.max(np.abs(eigenvalues)))
    d_off = np.where(np.abs(damping_coupling) > COUPLING_FLOOR_FACTOR * n * eps / CLUSTER_RTOL * c_norm,
                     np.abs(damping_coupling), 0.0)
    k_off = np.where(np.abs(stiffness_coupling) > COUPLING_FLOOR_FACTOR * n * eps * y_norm,
                     np.abs(stiffness_coupling), 0.0)
    d = np.maximum(modal_damping, 0.0)
    dyn = d * np.sqrt(eigenvalues)  # the resonant dynamic stiffness c_i w_i
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = (np.where(d_off > 0, d_off / np.sqrt(np.outer(d, d)), 0.0)
                 + np.where(k_off > 0, k_off / np.sqrt(np.outer(dyn, dyn)), 0.0))
    return float(np.max(ratio))


def _clusters(values: np.ndarray, gap: float) -> list[tuple[int, int]]:
    """``[start, stop)`` runs of at least two ascending *values* with consecutive differences <= *gap*."""
    runs, start = [], 0
    for i in range(1, values.shape[0] + 1):
        if i == values.shape[0] or values[i] - values[i - 1] > gap:
            if i - start > 1:
                runs.append((start, i))
            start = i
    return runs


def _joint_rotation(lam: np.ndarray, c_block: np.ndarray, c_gap: float) -> np.ndarray:
    """Orthogonal ``Q`` diagonalising the cluster's damping block, then ``diag(lam)`` where C repeats.

    The classic simultaneous diagonalisation of two commuting symmetric matrices:
    the eigenvectors of ``C_c``, and, inside each (numerically) repeated eigenvalue
    of ``C_c``, the eigenvectors of ``Q^T diag(lam) Q`` there.  Exact (to round-off)
    when ``C~`` commutes with ``Y``; otherwise the best it can do is to leave a
    stiffness coupling at most the cluster's spread of ``lam``.
    """
    vals, q = np.linalg.eigh(_symmetric(c_block))
    y = q.T @ (lam[:, None] * q)
    for a, b in _clusters(vals, c_gap):
        _, r = np.linalg.eigh(_symmetric(y[a:b, a:b]))
        q[:, a:b] = q[:, a:b] @ r
    return q


def _align_clusters(lam, p, s, damping):
    """Rotate the shapes within each repeated or clustered eigenspace to diagonalise ``S^T C S`` there.

    Clusters: runs of eigenvalues closer than ``CLUSTER_RTOL * ||Y||`` (rigid-body
    and elastic modes never mix).  In each, the rotation of :func:`_joint_rotation`
    is kept when it lowers the cluster's :func:`coupling_ratio` (always, for a
    commuting ``C``); the eigenvalues there become the Rayleigh quotients
    ``diag(Q^T diag(lam) Q)`` (0 for rigid-body modes), sorted ascending.

    Returns
    -------
    lam, p, s, stiffness_coupling, cluster_ratio
        The aligned eigen-solution, the off-diagonal of ``S^T K S`` left inside
        rotated clusters, and the largest coupling ratio left inside a cluster.
    """
    n = lam.shape[0]
    stiffness_coupling = np.zeros((n, n))
    if n < 2 or not np.any(damping):
        return lam, p, s, stiffness_coupling, 0.0
    proj = _symmetric(s.T @ damping @ s)
    c_norm = np.linalg.norm(proj, 2)
    rigid = lam == 0
    runs = [(a + start, b + start) for part in (np.flatnonzero(rigid), np.flatnonzero(~rigid)) if part.size
            for start in (part[0],)
            for a, b in _clusters(lam[part], CLUSTER_RTOL * float(np.max(lam)))]
    worst = 0.0
    lam, p, s = lam.copy(), p.copy(), s.copy()
    for a, b in runs:
        lam_c, c_block = lam[a:b], proj[a:b, a:b]
        before = coupling_ratio(lam_c, np.diag(c_block).copy(), c_block - np.diag(np.diag(c_block)),
                                np.zeros((b - a, b - a)))
        q = _joint_rotation(lam_c, c_block, CLUSTER_RTOL * c_norm)
        y_rot = _symmetric(q.T @ (lam_c[:, None] * q))
        c_rot = _symmetric(q.T @ c_block @ q)
        lam_rot = np.zeros(b - a) if lam_c[0] == 0 else np.diag(y_rot).copy()
        after = coupling_ratio(lam_rot, np.diag(c_rot).copy(), c_rot - np.diag(np.diag(c_rot)),
                               y_rot - np.diag(np.diag(y_rot)))
        if after > before:  # C does not commute here and the spread of w^2 matters more than the damping
            worst = max(worst, before)
            continue
        order = np.argsort(lam_rot, kind="stable")
        q, lam_rot, y_rot = q[:, order], lam_rot[order], y_rot[np.ix_(order, order)]
        lam[a:b] = lam_rot
        p[:, a:b] = p[:, a:b] @ q
        s[:, a:b] = s[:, a:b] @ q
        if lam_c[0] != 0:
            stiffness_coupling[a:b, a:b] = y_rot - np.diag(np.diag(y_rot))
        worst = max(worst, after)
    _fix_signs(p, s)
    return lam, p, s, stiffness_coupling, worst


def damping_coupling_ratio(system) -> float:
    """The coupling a modal model of *system* with its projected damping drops.

    The :attr:`ModalModel.coupling_ratio` of ``system.modal()``, without its warning;
    ``MechanicalSystem.is_proportionally_damped`` is this at most ``PROPORTIONAL_RTOL``.

    Parameters
    ----------
    system : MechanicalSystem

    Returns
    -------
    float
    """
    lam, p, _, s, _ = decompose(system.mass[None], system.stiffness[None])
    lam, _, s, kc, _ = _align_clusters(lam[0], p[0], s[0], system.damping)
    if not np.any(system.damping):
        return 0.0
    proj = _symmetric(s.T @ system.damping @ s)
    diag = np.diag(proj).copy()
    return coupling_ratio(lam, diag, proj - np.diag(diag), kc)


def modal_analysis(system, zeta=None) -> ModalModel:
    """Modal analysis of *system*; see :meth:`MechanicalSystem.modal`."""
    return batched_modal_analysis([system], [zeta])[0]


def batched_modal_analysis(systems, zetas) -> tuple[ModalModel, ...]:
    """Modal analysis of systems of one size in one batched eigen-decomposition.

    For a projected damping (``zeta=None``) the shapes are rotated within each
    repeated or clustered eigenspace to diagonalise the physical damping there
    (:data:`CLUSTER_RTOL`); given damping ratios or Rayleigh coefficients apply
    to the shapes of :func:`decompose`.

    Parameters
    ----------
    systems : sequence of MechanicalSystem
        Systems with the same number of degrees of freedom.
    zetas : sequence
        The damping of each (as *zeta* of :meth:`MechanicalSystem.modal`).

    Returns
    -------
    tuple of ModalModel

    Warns
    -----
    CouplingWarning
        For a projected damping (``zeta=None``) that cannot be diagonalised within
        a cluster of (numerically) repeated frequencies: the modal model then drops
        a coupling larger than ``PROPORTIONAL_RTOL`` there.
    """
    mass = np.stack([sysm.mass for sysm in systems])
    stiffness = np.stack([sysm.stiffness for sysm in systems])
    lam, p, m_inv_sqrt, s, tol = decompose(mass, stiffness)
    models = []
    for i, (sysm, zeta) in enumerate(zip(systems, zetas)):
        li, pi, si, kc, inside = lam[i], p[i], s[i], np.zeros((sysm.n_dof, sysm.n_dof)), 0.0
        if zeta is None:  # the physical damping projected: make it diagonal in each cluster
            li, pi, si, kc, inside = _align_clusters(li, pi, si, sysm.damping)
        li, pi, mi, si = li.copy(), pi.copy(), m_inv_sqrt[i].copy(), si.copy()
        damping, source, coupling = _damping(zeta, np.sqrt(li), si, sysm)
        if source == "projection" and inside > PROPORTIONAL_RTOL:
            hz = np.sqrt(li) / (2 * np.pi)
            warnings.warn(
                f"{sysm.name}: its damping matrix does not commute with the stiffness within a cluster of "
                f"(numerically) repeated natural frequencies (f = {np.array2string(hz, precision=6)} Hz): the "
                f"modal model drops a coupling ratio {inside:.3g} there, so near those modes it is not the "
                "physical response; simulate the full-state model (the MechanicalSystem itself) or use "
                "complex_modes()", CouplingWarning, stacklevel=3)
        for arr in (li, pi, mi, si, damping, coupling, kc):
            arr.setflags(write=False)
        models.append(ModalModel(sysm, li, pi, mi, damping, source, coupling, si, float(tol[i]), kc))
    return tuple(models)
