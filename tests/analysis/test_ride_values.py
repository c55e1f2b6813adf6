"""Lift-off time counted sample by sample.

Moved verbatim from tests/test_value_checks.py (issue 16: tests laid out like the package)."""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.roads import CosineBump

G0 = 9.80665  # standard gravity (m/s^2), the package's g


# the bump and sine roads here lift the tires off (the linear model carries on): not what is checked
pytestmark = pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")


# ------------------------------------------------------- road holding (m18)
def test_lift_off_time_is_the_time_the_dynamic_force_exceeds_the_weight():
    """Mutant: the lift-off threshold ``+F_static`` for ``-F_static`` (m18).

    Independent value: the static load ``(m_s + m_u) g``, and the time the
    dynamic tire force spends below its negative, counted sample by sample
    here.  Tolerance: one step per lift-off at each end (the package
    interpolates the crossings, the count does not).
    """
    ms, mu = 250.0, 30.0
    car = ss.QuarterCar(ms, mu, 16e3, 160e3, 1000.0, 200.0)
    t = np.linspace(0.0, 1.0, 5001)
    dt = t[1] - t[0]
    resp = ss.simulate(car.system(), CosineBump(0.10, 0.4, start=1.0), speed=10.0, t=t, method="lsim")
    hold = ss.road_holding(resp)
    static = (ms + mu) * G0
    force = resp.output("tire_force")
    assert hold.static_load == pytest.approx(static, rel=1e-14)
    assert hold.minimum == pytest.approx(np.min(force), rel=1e-14)
    below = force < -static
    assert below.any() and not below.all()
    n_events = int(np.sum(np.diff(below.astype(int)) == 1) + below[0])
    assert len(hold.lift_offs) == n_events
    assert hold.airborne_time == pytest.approx(np.sum(below) * dt, abs=2 * n_events * dt)
