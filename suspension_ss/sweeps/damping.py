"""Modal damping ratios in sweeps: the designs whose ratios the car's own dampers cannot build.

A car with modal damping ratios (``zeta`` set, e.g. the Mini-Baja's assumed
``(0.5, 0.15)``) is a modal idealisation: its dampers may give other ratios.
:func:`unbuildable_ratios` checks every design of a sweep as
:meth:`~suspension_ss.QuarterCar.check_modal_zeta` does (one damper value must
give every mode its ratio within 5 % in the full-state model), scanning each
distinct car's damper once; :func:`~suspension_ss.sweep` warns with what it
finds (a :class:`~suspension_ss.sweeps.errors.ModalRatioWarning`).
"""

from __future__ import annotations

from .grid import decode_params

__all__ = ["MAX_CHECKED", "checked_designs", "unbuildable_ratios"]

#: At most this many designs are checked, evenly spread over a larger grid (each check costs a few
#: root solves on the full-state model, ~0.1 s; each distinct car a damper scan, ~0.3 s).
MAX_CHECKED = 64


def _modal_car(obj) -> bool:
    """A car with modal damping ratios that can check them against its dampers."""
    return getattr(obj, "zeta", None) is not None and callable(getattr(obj, "_modal_zeta_checks", None))


def checked_designs(designs) -> list:
    """The designs :func:`unbuildable_ratios` checks: all, or :data:`MAX_CHECKED` evenly spread."""
    designs = list(designs)
    if len(designs) <= MAX_CHECKED:
        return designs
    step = len(designs) / MAX_CHECKED
    return [designs[int(i * step)] for i in range(MAX_CHECKED)]


def unbuildable_ratios(builder, designs) -> list[tuple[dict, str]]:
    """The designs whose modal damping ratios cannot be built with their car's dampers.

    Parameters
    ----------
    builder : callable
        The sweep's builder.
    designs : sequence of dict
        The encoded parameters of the designs to check (:func:`checked_designs`).

    Returns
    -------
    list of (dict, str)
        Each failing design's encoded parameters and the reason
        (:attr:`~suspension_ss.vehicles.base.DampingCheck.message`); empty when
        every design is buildable, when the designs are not cars with modal
        ratios (the first design decides), or when a builder fails (the sweep
        reports that itself).
    """
    groups: dict = {}
    for params in designs:
        try:
            obj = builder(**decode_params(params))
        except Exception:  # noqa: BLE001 - the sweep reports a failing builder with the partial results
            return []
        if not _modal_car(obj):
            if not groups:
                return []  # the first design has physical dampers: a sweep of dampers, nothing to check
            continue
        base = obj.replace(zeta=None)
        key = (type(obj).__name__, repr(sorted(base.to_dict().items())))  # one damper scan per distinct car
        groups.setdefault(key, (base, []))[1].append((obj.zeta, params))
    failing = []
    for base, items in groups.values():
        checks = base._modal_zeta_checks([z for z, _ in items])
        failing += [(params, check.message) for (_, params), check in zip(items, checks) if not check.buildable]
    return failing
