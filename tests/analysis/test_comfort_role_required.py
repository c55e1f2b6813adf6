"""A model that declares no comfort output gets a typed refusal naming the fix, not another car's output name."""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError


def test_evaluate_without_a_comfort_role_asks_for_output_or_the_role():
    system = ss.MechanicalSystem([[250.0, 0], [0, 30.0]], [[2e4, -2e4], [-2e4, 2.2e5]],
                                 [[1e3, -1e3], [-1e3, 1e3]], dof_names=["b", "w"], name="hand-built",
                                 road_inputs={"road": {"stiffness": {"w": 2e5}}})
    t = np.arange(0.0, 5.0, 1e-3)
    resp = ss.simulate(system, 0.01 * np.sin(2 * np.pi * 1.5 * t), t=t)
    with pytest.raises(InvalidParameterError, match=r"hand-built declares no comfort output: name .* output=.*"
                                                    r"Role\.COMFORT"):
        ss.iso2631.evaluate(resp)
    # named explicitly it is weighted: the same number as the weighted r.m.s. of that output by hand
    a = resp.output("b_accel")
    by_name = ss.iso2631.evaluate(resp, output="b_accel").a_w
    # the simulation starts at rest (whole record by default); a bare (t, a) pair must say so with settle=0
    assert by_name == ss.iso2631.evaluate((t, a), settle=0.0).a_w
