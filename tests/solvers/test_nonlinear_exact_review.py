"""Review of issue 20: a step too long for a regime the exact engine meets is refused, not silently wrong.

The linear ``simulate`` time-step rule sees the linear model's modes only.  An engaged stiff stop makes
its regime far faster, and a contact shorter than the step then begins and ends inside one step: the
guard crosses zero twice with its motion reversing twice, which the kernel's tangent test cannot see
(core/events.py states it).  Before the fix a free mass (no linear mode at all, so no rule) meeting a
stop whose contact lasts 0.3 of the step stayed engaged past the release, the stop pulling, its
event ending a step late (0.0488 s for the closed form's 0.0207 s).

Closed form: a mass ``m`` at ``v0`` meets an undamped stop of rate ``k`` at ``c / v0`` and leaves it
``pi / omega`` later, ``omega = sqrt(k / m)``; the Radau engine (one adaptive solve per step) has no
such limit and is right at the same coarse grid (to its rtol 1e-10 over the guard rate: 1e-8 s).
"""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.solvers import nonlinear_exact
from suspension_ss.solvers.simulate import NYQUIST_FRACTION

M, V0, C, K = 2.0, 1.5, 0.01, 1e5
W = np.sqrt(K / M)
CONTACT = np.pi / W


def _mass_on_stop():
    system = ss.MechanicalSystem([[M]], [[0.0]], dof_names=["x"], force_inputs={"F": "x"}, name="mass")
    model = ss.NonlinearSystem.from_system(system, [ss.BumpStop(C, K).between("x")], gravity=0.0)
    return model.replace(initial=([0.0], [-V0]))


def test_a_contact_shorter_than_the_step_is_refused_by_the_exact_engine():
    dt = CONTACT / 0.3
    t = np.arange(5) * dt
    with pytest.raises(ss.InvalidParameterError, match=r"dt=0.04683 s is too coarse for method='exact'.*"
                                                        r"bump_stop_force.*35.59 Hz.*method=.radau."):
        ss.simulate(_mass_on_stop(), None, t=t, method="exact")
    radau = ss.simulate(_mass_on_stop(), None, t=t, method="radau")
    (event,) = radau.events
    assert event.start == pytest.approx(C / V0, abs=1e-8)
    assert event.end == pytest.approx(C / V0 + CONTACT, abs=1e-8)


def test_a_step_inside_the_limit_still_runs_and_is_exact():
    # f_n dt = 0.45 < 1/2: at most one reversal per step, the tangent test's case; closed form to rounding
    dt = 0.45 / (W / (2 * np.pi))
    t = np.arange(8) * dt
    (event,) = ss.simulate(_mass_on_stop(), None, t=t, method="exact").events
    assert event.start == pytest.approx(C / V0, rel=1e-10)
    assert event.end == pytest.approx(C / V0 + CONTACT, rel=1e-10)


def test_the_limit_is_the_linear_engines_nyquist_fraction():
    assert nonlinear_exact.REVERSAL_FRACTION == NYQUIST_FRACTION


def test_auto_runs_the_stiff_integrator_where_the_step_is_too_coarse_for_the_exact_engine():
    # the same coarse grid: "auto" reports and uses Radau, equal to asking for it, and right (closed form)
    dt = CONTACT / 0.3
    t = np.arange(5) * dt
    auto = ss.simulate(_mass_on_stop(), None, t=t)
    radau = ss.simulate(_mass_on_stop(), None, t=t, method="radau")
    assert auto.method == "radau"
    np.testing.assert_array_equal(auto.states, radau.states)
    (event,) = auto.events
    assert event.end == pytest.approx(C / V0 + CONTACT, abs=1e-8)
    with pytest.raises(nonlinear_exact.StepTooCoarseError):  # asked for by name: refused, not replaced
        ss.simulate(_mass_on_stop(), None, t=t, method="exact")
