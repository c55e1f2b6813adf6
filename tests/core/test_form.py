"""Second-order forms and output matrices: stacks, selection and rate dependence.

Moved verbatim from tests/core/test_mutation_gaps.py (issue 16: tests laid out like the package)."""

import numpy as np

from suspension_ss.core.form import OutputMatrices, SecondOrderForm, select_outputs, stack_forms, stack_outputs

# ---------------------------------------------------------------------------------------------
# core.form
# ---------------------------------------------------------------------------------------------

def _outputs(names, units, rate):
    o, n = len(names), 2
    rate = np.asarray(rate, float)
    return OutputMatrices(names=tuple(names), units=tuple(units),
                          position=np.arange(o * n, dtype=float).reshape(o, n),
                          velocity=np.ones((o, n)), road=np.zeros((o, rate.shape[-1])),
                          road_rate=rate, force=np.zeros((o, 1)))


def test_stack_of_one_design_equals_the_design():
    mats = {f: np.arange(4.0).reshape(2, 2) + i for i, f in enumerate(
        ("transform", "stiffness", "damping", "road_gain", "road_rate_gain", "force_gain"))}
    form = SecondOrderForm(**mats, modal=True)
    stacked = stack_forms([form])
    assert stacked.modal is True
    for f, value in mats.items():
        np.testing.assert_array_equal(getattr(stacked, f), value[None])
    out = _outputs(("a", "b"), ("m", "N"), [[0.0, 1.0], [0.0, 0.0]])
    so = stack_outputs([out])
    assert so.names == ("a", "b") and so.units == ("m", "N")
    np.testing.assert_array_equal(so.position, out.position[None])
    np.testing.assert_array_equal(so.road_rate, out.road_rate[None])
    # names and units of the first (documented) for a stack of two
    so2 = stack_outputs([out, _outputs(("x", "y"), ("s", "Pa"), [[0.0, 0.0], [0.0, 0.0]])])
    assert so2.names == ("a", "b") and so2.units == ("m", "N")
    assert stack_forms([form, SecondOrderForm(**mats, modal=False)]).modal is True


def test_select_outputs_names_and_units():
    out = _outputs(("a", "b", "c"), ("m", "N", "s"), np.zeros((3, 2)))
    sel = select_outputs(out, [2, 0])
    assert sel.names == ("c", "a") and sel.units == ("s", "m")
    np.testing.assert_array_equal(sel.position, out.position[[2, 0]])


def test_rate_dependent_of_a_two_design_stack_is_the_or_of_the_designs():
    # 3 outputs, 2 road inputs: design 0 has a road-rate term in output 1, design 1 in output 2
    rate0 = np.zeros((3, 2))
    rate0[1, 0] = 5.0
    rate1 = np.zeros((3, 2))
    rate1[2, 1] = -2.0
    first = _outputs(("a", "b", "c"), ("m",) * 3, rate0)
    second = _outputs(("a", "b", "c"), ("m",) * 3, rate1)
    np.testing.assert_array_equal(first.rate_dependent(), [False, True, False])
    np.testing.assert_array_equal(second.rate_dependent(), [False, False, True])
    np.testing.assert_array_equal(stack_outputs([first, second]).rate_dependent(), [False, True, True])
