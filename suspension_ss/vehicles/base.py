"""Methods shared by the vehicle builders (private)."""

from __future__ import annotations

import dataclasses


class CarModel:
    """Base of the frozen car dataclasses: each builds a ``_system`` in ``__post_init__``
    and has a ``zeta`` field of default modal damping ratios."""

    def system(self):
        """The :class:`MechanicalSystem` with the physical dampers.

        Returns
        -------
        MechanicalSystem
        """
        return self._system

    def modal(self, zeta=None, *, rayleigh=None):
        """The modal model of the car.

        Parameters
        ----------
        zeta : None, float, sequence of float or Rayleigh
            ``None`` uses the car's ``zeta`` or, if that is unset, projects the
            physical dampers; otherwise as for :meth:`MechanicalSystem.modal`.
        rayleigh : (float, float) or Rayleigh, optional
            Proportional damping ``(alpha, beta)`` instead of *zeta*.

        Returns
        -------
        ModalModel
        """
        if rayleigh is not None:
            return self._system.modal(zeta, rayleigh=rayleigh)
        return self._system.modal(self.zeta if zeta is None else zeta)

    def state_space(self, **kwargs):
        """The full-state model with the physical dampers.

        Parameters
        ----------
        **kwargs
            Passed to :meth:`MechanicalSystem.state_space` (``road_rate_inputs``).

        Returns
        -------
        control.StateSpace
        """
        return self._system.state_space(**kwargs)

    def replace(self, **changes):
        """Return a copy with fields changed, e.g. ``car.replace(zeta=0.3)``.

        Parameters
        ----------
        **changes
            Fields to change; values take units as in the constructor.

        Returns
        -------
        same type as the car
        """
        return dataclasses.replace(self, **changes)
