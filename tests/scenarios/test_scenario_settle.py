"""A scenario's ``[outputs] settle`` reaches every analysis, its sweep included (issue 17, class 4).

The probe's case: a bump early in the run, ``settle = "0 s"``: the comfort analysis gave a_w 1.077
and the sweep of the same run, which ignored the settle (3.89 s), 0.000126.  The independent value is
the same car evaluated by the comfort analysis of the same run (itself checked against
:func:`iso2631.evaluate`, and that against scipy's lsim in tests/analysis/test_settle.py).
"""

import numpy as np
import pytest

from suspension_ss.scenarios import Scenario

OWN = 700.0  # the Mini-Baja's shock damping (N s/m): the sweep's second value is the scenario's car


def _scenario(settle=None):
    outputs = {} if settle is None else {"settle": settle}
    return Scenario.from_dict({
        "vehicle": {"model": "quarter_car", "preset": "mini_baja"},
        "damping": {"physical": True},
        "road": {"type": "bump", "height": "5 cm", "length": "0.5 m", "start": "2.2352 m"},  # at 0.5 s
        "run": {"speed": "10 mph", "duration": "4 s", "dt": "1 ms",
                "analyses": ["comfort", "road_holding", "sweep"]},
        "outputs": outputs,
        "sweep": {"parameter": "shock_damping", "values": ["350 N*s/m", f"{OWN} N*s/m"],
                  "metrics": ["a_w", "vdv", "tire_load_rms"], "domain": "time"},
    })


# The sweep runs the scenario's car in a stack of two, the comfort analysis alone: the same recursion
# on the same inputs, round-off apart (a few ulps per step over 4000 steps): 1e-9.
RTOL = 1e-9


@pytest.mark.parametrize("settle", [None, "0 s", "0.5 s"])
def test_the_sweep_uses_the_settle_of_the_comfort_analysis(settle):
    result = _scenario(settle).run()
    s = {k: v.value for k, v in result.scalars.items()}
    sweep = result.tables["sweep"]
    row = int(np.flatnonzero(sweep.column("shock_damping") == OWN)[0])
    assert sweep.column("a_w")[row] == pytest.approx(s["a_w"], rel=RTOL)
    assert sweep.column("vdv")[row] == pytest.approx(s["vdv"], rel=RTOL)
    assert sweep.column("tire_load_rms")[row] == pytest.approx(s["tire_load_rms"], rel=RTOL)
    assert s["a_w"] > 0.1  # the bump counted (the old sweep: 0.000126)


def test_the_settle_changes_a_w_and_the_road_holding_but_not_the_dose():
    whole, late = _scenario().run(), _scenario("0.5 s").run()
    w = {k: v.value for k, v in whole.scalars.items()}
    l_ = {k: v.value for k, v in late.scalars.items()}
    assert l_["vdv"] == w["vdv"]
    assert l_["a_w"] != w["a_w"] and l_["tire_load_rms"] != w["tire_load_rms"]
    assert late.summary()["inputs"]["outputs"]["settle"] == "0.5 s"
