"""The default settle of a record not at rest must not silently discard the event (issue 17 class 4, review)."""

import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.analysis import iso2631


def _bump_record(x0, t_bump):
    car = ss.QuarterCar.mini_baja()
    t = np.linspace(0.0, 6.0, 6001)
    road = ss.roads.CosineBump(height=0.05, length=1.0, start=t_bump * 4.4704)
    return ss.simulate(car.modal(), road, speed=4.4704, t=t, x0=x0, outputs=["body_accel"])


def test_event_inside_the_default_settle_warns_and_settle_zero_keeps_it():
    # not at rest (x0 given) with the bump at 2 s, inside Wk's 3.89 s settling time
    resp = _bump_record([0.001, 0.0], 2.0)
    assert resp.starts_at_rest is False
    with pytest.warns(ss.SuspensionWarning, match=r"discards \d+ % of the weighted energy.*settle=0"):
        settled = iso2631.evaluate(resp)
    whole = iso2631.evaluate(resp, settle=0)
    assert settled.a_w < 0.5 * whole.a_w  # what the warning is about: the event is mostly thrown away
    assert settled.vdv == pytest.approx(whole.vdv, rel=1e-12)  # the dose keeps it either way


def test_no_warning_when_the_settle_only_drops_a_transient_or_is_asked_for():
    resp = _bump_record([0.001, 0.0], 4.5)  # the bump after the settle: the head is a small transient
    with warnings.catch_warnings():
        warnings.simplefilter("error", ss.SuspensionWarning)
        iso2631.evaluate(resp)
        iso2631.evaluate(_bump_record([0.001, 0.0], 2.0), settle=3.89)  # asked for: the user's choice
