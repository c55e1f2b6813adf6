"""Frequency responses: python-control vs the modal FRF sum vs the full-state model, and closed forms."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import suspension_ss as ss
from suspension_ss import (
    InvalidParameterError,
    MechanicalSystem,
    ParameterTypeError,
    UnitError,
)

from suspension_ss.solvers.frequency import (
    frequency_array,
    frequency_response,
    modal_frf,
    transmissibility,
)
from suspension_ss.vehicles.quarter_car import QuarterCar
from tests.references import INMAN_MASS, INMAN_STIFFNESS

# 0.1 Hz to 100 Hz covers the ride band (ISO 2631 weights 0.5-80 Hz) and both modes (1.39, 11.9 Hz).
OMEGA = 2 * np.pi * np.logspace(-1, 2, 301)

# Relative agreement of two double-precision evaluations of the same rational function (the
# issue's bound).  Measured on the Mini-Baja over 0.1-100 Hz: 1.2e-12 (modal sum vs python-control),
# 7e-12 (full-state model, whose dense solve amplifies rounding by cond(A) ~ 6e3).  The worst entry
# is the wheel acceleration at 0.1 Hz, ~ omega^2 ~ 0.4 (m/s^2)/m formed by cancelling terms of
# k_t/m_u ~ 2.4e3; below 0.1 Hz that cancellation grows as 1/omega^2 (see conditioned_err).
RTOL = 1e-10


def rel_err(a, b):
    return np.max(np.abs(a - b) / np.abs(b))


def conditioned_err(model, a, b, w):
    """|a - b| relative to the sum of the magnitudes of the modal sum's terms.

    A sum of terms can only be evaluated to eps times the sum of their magnitudes; where an
    acceleration FRF ~ omega^2 -> 0 is formed by cancelling a direct term 1/m against the modal
    terms (x1_accel of a force at 0.1 rad/s is 6e-8 from terms of 0.3), that, not |H|, is the scale.
    """
    form, out = model.form, model.output_matrices
    jw = 1j * w
    den = np.abs(np.diag(form.stiffness)[:, None] - w**2 + jw * np.diag(form.damping)[:, None])
    obs = np.abs(out.position[:, :, None] + jw * out.velocity[:, :, None])
    gains = np.concatenate([np.abs(form.road_gain[:, :, None] + jw * form.road_rate_gain[:, :, None]),
                            np.abs(np.broadcast_to(form.force_gain[:, :, None], form.force_gain.shape + w.shape))],
                           axis=1)
    direct = np.concatenate([np.abs(out.road[:, :, None] + jw * out.road_rate[:, :, None]),
                             np.abs(np.broadcast_to(out.force[:, :, None], out.force.shape + w.shape))], axis=1)
    scale = np.einsum("okw,kiw->oiw", obs, gains / den[:, None, :]) + direct
    return np.max(np.abs(a - b) / scale)


@pytest.fixture(scope="module")
def car_modal():
    return QuarterCar.mini_baja().modal()


def test_modal_sum_agrees_with_control_and_full_state(car_modal):
    h_sum = modal_frf(car_modal, OMEGA)
    resp = frequency_response(car_modal, OMEGA)
    full = frequency_response(car_modal.full_state_system(), OMEGA)
    assert list(resp.output_labels) == list(car_modal.output_names)
    assert list(resp.input_labels) == ["road"]
    assert "tire_force" in resp.output_labels  # absent from state_space() but exact here
    assert "tire_force" not in car_modal.state_space().output_labels
    assert rel_err(h_sum, resp.frdata) <= RTOL
    assert rel_err(full.frdata, resp.frdata) <= RTOL
    assert rel_err(full.frdata, h_sum) <= RTOL


def test_force_inputs_and_rayleigh_damping_three_ways():
    # Inman's 2-DOF textbook system (w = sqrt(2), 2 rad/s) with a force on each mass and a
    # non-diagonal-mass 3-DOF variant: covers the force path and a full (non-diagonal) S.
    inman = MechanicalSystem(INMAN_MASS, INMAN_STIFFNESS, force_inputs={"F1": "x1", "F2": "x2"})
    mass3 = [[4.0, 0.5, 0.0], [0.5, 3.0, 0.2], [0.0, 0.2, 2.0]]
    k3 = [[300.0, -100.0, 0.0], [-100.0, 250.0, -150.0], [0.0, -150.0, 150.0]]
    three = MechanicalSystem(mass3, k3, force_inputs={"push": [1.0, 0.0, -1.0]},
                             road_inputs={"ground": {"stiffness": [100.0, 0, 0], "damping": [3.0, 0, 0]}})
    w = np.logspace(-1, 2, 200)
    np.testing.assert_allclose(inman.modal().natural_frequencies, [np.sqrt(2), 2.0], rtol=1e-14)
    for system, damping in ((inman, ss.Rayleigh(0.05, 0.02)), (three, (0.02, 0.1, 0.3))):
        modal = system.modal(damping)
        h_sum = modal_frf(modal, w)
        h_ct = frequency_response(modal, w).frdata
        h_full = frequency_response(modal.full_state_system(), w).frdata
        assert h_sum.shape == (len(system.output_names), len(system.input_names), w.size)
        assert conditioned_err(modal, h_sum, h_ct, w) <= RTOL
        assert conditioned_err(modal, h_full, h_ct, w) <= RTOL
        # and elementwise wherever |H| is not a cancellation (all but accelerations at low frequency)
        keep = [i for i, n in enumerate(system.output_names) if not n.endswith("_accel")]
        assert rel_err(h_sum[keep], h_ct[keep]) <= RTOL


def sdof(m=250.0, k=16000.0, zeta=0.3):
    c = 2 * zeta * np.sqrt(k * m)
    return MechanicalSystem(m, k, c, dof_names=["body"],
                            road_inputs={"road": {"stiffness": [k], "damping": [c]}}), np.sqrt(k / m)


@pytest.mark.parametrize("zeta", [0.05, 0.2, 0.5, 1.0, 2.0])
def test_sdof_displacement_transmissibility_closed_form(zeta):
    system, wn = sdof(zeta=zeta)
    r = np.logspace(-2, 2, 401)
    # Base excitation through spring and damper (Inman, Engineering Vibration, sec. 2.4):
    # |T| = sqrt((1 + (2 zeta r)^2) / ((1 - r^2)^2 + (2 zeta r)^2)),
    # phase lag = atan2(2 zeta r^3, 1 + (4 zeta^2 - 1) r^2).
    magnitude = np.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r**2) ** 2 + (2 * zeta * r) ** 2))
    lag = np.arctan2(2 * zeta * r**3, 1 + (4 * zeta**2 - 1) * r**2)
    for model in (system, system.modal(zeta)):
        h = transmissibility(model, r * wn / (2 * np.pi), output="body")
        np.testing.assert_allclose(np.abs(h), magnitude, rtol=1e-12)
        np.testing.assert_allclose(np.angle(h), -lag, rtol=0, atol=1e-12)
    # the classical crossover: every damping ratio transmits exactly 1 at r = sqrt(2)
    assert abs(transmissibility(system, np.sqrt(2) * wn / (2 * np.pi))) == pytest.approx(1.0, rel=1e-13)
    # SDOF acceleration transmissibility is -omega^2 times the displacement one, and body_accel
    # (which depends on the road rate, hence is absent from state_space()) is returned exactly
    f = np.array([0.3, 2.0, 9.0])
    np.testing.assert_allclose(transmissibility(system, f, "body_accel"),
                               -(2 * np.pi * f) ** 2 * transmissibility(system, f), rtol=1e-12)


def test_quarter_car_output_identities(car_modal):
    f = np.logspace(-1, 2, 50)
    jw = 2j * np.pi * f
    car = QuarterCar.mini_baja()
    body, wheel = (transmissibility(car_modal, f, o) for o in ("body", "wheel"))
    identities = {
        "body_accel": jw**2 * body,
        "body_vel": jw * body,
        "suspension_travel": body - wheel,
        "stroke": 8 / 14 * np.cos(np.radians(56.0)) * (body - wheel),  # (l1/l2) cos(theta) (body - wheel)
        "tire_deflection": 1 - wheel,
        "tire_force": (car.tire_stiffness + jw * car.tire_damping) * (1 - wheel),
    }
    for name, expected in identities.items():
        np.testing.assert_allclose(transmissibility(car_modal, f, name), expected, rtol=1e-11, err_msg=name)
    # static gains: the car rises with the road, the tire stays at its static load
    h0 = frequency_response(car_modal, np.array([0.0])).frdata[:, 0, 0]
    gain = dict(zip(car_modal.output_names, h0))
    assert gain["body"] == pytest.approx(1.0, abs=1e-14) and gain["wheel"] == pytest.approx(1.0, abs=1e-14)
    assert abs(gain["tire_force"]) < 1e-9 and abs(gain["suspension_travel"]) < 1e-14
    assert abs(gain["stroke"]) < 1e-14  # a rigid lift does not stroke the shock


def test_modal_damping_differs_from_physical_dampers():
    # errata note 5: ratios (0.5, 0.15) replace the dampers, so the two models are not the same
    car = QuarterCar.mini_baja()
    f = np.array([car.modal().natural_frequencies_hz[1]])
    modal, physical = transmissibility(car.modal(), f, "wheel"), transmissibility(car.system(), f, "wheel")
    assert abs(modal - physical) > 0.05 * abs(physical)


def test_order_shape_and_lists(car_modal):
    # python-control reads a 2-element list as limits; here it is two points
    resp = frequency_response(car_modal, [10.0, 1.0])
    np.testing.assert_array_equal(resp.omega, [1.0, 10.0])
    assert resp.frdata.shape == (len(car_modal.output_names), 1, 2)
    f = np.array([5.0, 0.5, 2.0])
    h = transmissibility(car_modal, f)
    assert h.shape == (3,)
    np.testing.assert_allclose(h[1], transmissibility(car_modal, 0.5), rtol=1e-15)
    assert isinstance(transmissibility(car_modal, 0.5), complex)


def test_frequency_quantities(car_modal):
    q = ss.unit_registry().Quantity
    np.testing.assert_allclose(frequency_array(q(1.0, "Hz"), "f", "rad/s"), [2 * np.pi], rtol=1e-15)
    np.testing.assert_allclose(frequency_array(q(60.0, "rpm"), "f", "Hz"), [1.0], rtol=1e-15)
    np.testing.assert_allclose(frequency_array(q(2 * np.pi, "rad/s"), "f", "Hz"), [1.0], rtol=1e-15)
    assert transmissibility(car_modal, q(1.3, "Hz")) == transmissibility(car_modal, 1.3)
    with pytest.raises(UnitError, match="expected a frequency"):
        transmissibility(car_modal, q(2.0, "m"))
    # strings with units, as at every other public boundary
    assert transmissibility(car_modal, "1.3 Hz") == transmissibility(car_modal, 1.3)
    np.testing.assert_allclose(frequency_array("600 rpm", "f", "Hz"), [10.0], rtol=1e-15)
    with pytest.raises(UnitError, match="expected a frequency"):
        transmissibility(car_modal, "2 m")


def test_bad_inputs(car_modal):
    with pytest.raises(InvalidParameterError, match=r"f contains -1 Hz.*non-negative"):
        transmissibility(car_modal, [1.0, -1.0])
    with pytest.raises(InvalidParameterError, match="must be finite"):
        frequency_response(car_modal, np.array([1.0, np.nan]))
    with pytest.raises(InvalidParameterError, match="empty"):
        frequency_response(car_modal, np.array([]))
    with pytest.raises(InvalidParameterError, match="positive"):
        frequency_array([0.0, 1.0], "f", "Hz", positive=True)
    with pytest.raises(ParameterTypeError, match="expected real frequencies"):
        transmissibility(car_modal, "fast")
    with pytest.raises(InvalidParameterError, match=r"output='chassis'.*'body'"):
        transmissibility(car_modal, 1.0, output="chassis")
    with pytest.raises(InvalidParameterError, match=r"input='front'.*\['road'\]"):
        transmissibility(car_modal, 1.0, input="front")
    with pytest.raises(ParameterTypeError, match=r"pass model.modal\(\)"):
        frequency_response(QuarterCar.mini_baja(), np.array([1.0]))
    with pytest.raises(ParameterTypeError, match="needs a ModalModel"):
        modal_frf(QuarterCar.mini_baja().system(), np.array([1.0]))


def test_rigid_body_mode_at_zero_frequency_is_an_error():
    # a free-free pair of masses has a rigid-body mode: the static response to a force is unbounded
    free = MechanicalSystem(np.eye(2), [[1.0, -1.0], [-1.0, 1.0]], [[0.1, -0.1], [-0.1, 0.1]],
                            force_inputs={"F": "x1"})
    with pytest.raises(InvalidParameterError, match="rigid-body mode"):
        frequency_response(free, np.array([0.0, 1.0]))
    with pytest.raises(InvalidParameterError, match="rigid-body mode"):
        modal_frf(free.modal(0.1), np.array([0.0, 1.0]))
    assert np.all(np.isfinite(frequency_response(free, np.array([0.5, 1.0])).frdata))


def test_undamped_resonance_is_an_error():
    undamped = QuarterCar.mini_baja().modal(0.0)
    w1 = undamped.natural_frequencies[:1]
    for fn in (frequency_response, modal_frf):
        with pytest.raises(InvalidParameterError, match="undamped resonance"):
            fn(undamped, w1)
    # one part in 1e6 away the response is finite (and large: 1 / (2 * 1e-6) ~ 5e5 times static)
    assert abs(transmissibility(undamped, w1[0] * (1 + 1e-6) / (2 * np.pi))) > 1e4




@settings(max_examples=25, deadline=None)
@given(ms=st.floats(50, 800), mu=st.floats(5, 80), ks=st.floats(5e3, 1e5), kt=st.floats(5e4, 5e5),
       ct_=st.floats(0, 500), z1=st.floats(0.02, 1.5), z2=st.floats(0.02, 1.5))
def test_random_quarter_cars_three_ways(ms, mu, ks, kt, ct_, z1, z2):
    # any quarter car, any modal damping (over-damped modes included): the modal sum, python-control
    # on the modal realisation and on the full-state model with the equivalent damping all agree.
    # The decoupled forms agree to ~1e-15.  The full-state A mixes rates k_t/m_u ~ 1e5 with
    # k_s/m_s ~ 10, and python-control's dense solve of (jwI - A) x = B is backward stable, so its
    # error scales with eps cond(A) (cond up to 5e4 here: 1e-11); over 300 random cars it stayed below
    # 10 eps cond(A), hence the bound max(1e-10, 100 eps cond(A)).
    model = QuarterCar(ms, mu, ks, kt, tire_damping=ct_).modal((z1, z2))
    w = 2 * np.pi * np.logspace(-1, 2, 40)
    h_ct = frequency_response(model, w).frdata
    assert conditioned_err(model, modal_frf(model, w), h_ct, w) <= RTOL
    full = model.full_state_system()
    tol_full = max(RTOL, 100 * np.finfo(float).eps * np.linalg.cond(full.state_space().A))
    assert conditioned_err(model, frequency_response(full, w).frdata, h_ct, w) <= tol_full
