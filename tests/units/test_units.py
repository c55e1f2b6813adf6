"""Units at the boundary: pint quantities and strings, converted once to SI."""

import pint
import pytest

import suspension_ss as ss
from suspension_ss.units import to_si


def test_strings_and_quantities_convert_to_si():
    # 1 lbf = 4.4482216152605 N exactly, 1 in = 0.0254 m exactly, 1 slug = 14.593902937206 kg
    assert to_si("200 lbf/in", "stiffness", "k") == pytest.approx(200 * 4.4482216152605 / 0.0254, rel=1e-12)
    assert to_si("5.4 slug", "mass", "m") == pytest.approx(5.4 * 14.593902937206, rel=1e-9)
    q = ss.unit_registry().Quantity(10, "mph")
    assert to_si(q, "speed", "v") == pytest.approx(4.4704, rel=1e-12)
    assert to_si("56 deg", "angle", "theta") == pytest.approx(56 * 3.141592653589793 / 180, rel=1e-14)


def test_foreign_registry_quantity_is_accepted():
    other = pint.UnitRegistry()
    assert to_si(other.Quantity(2, "kN/m"), "stiffness", "k") == 2000.0


def test_bare_numbers_are_si():
    car = ss.QuarterCar(300, 40, 2e4, 2e5)
    assert car.sprung_mass == 300.0 and car.tire_stiffness == 2e5


def test_quarter_car_units_give_same_model_as_si():
    a = ss.QuarterCar("5.4 slug", "0.3 slug", "63.91 lbf/in", "75 lbf/in")
    b = ss.QuarterCar(5.4 * 14.593902937206, 0.3 * 14.593902937206, 63.91 * 4.4482216152605 / 0.0254,
                      75 * 4.4482216152605 / 0.0254)
    assert a.modal().natural_frequencies == pytest.approx(b.modal().natural_frequencies, rel=1e-9)


def test_malformed_string():
    with pytest.raises(ss.UnitError, match=r"k='200 lbf/\)in'"):
        to_si("200 lbf/)in", "stiffness", "k")


def test_spatial_frequency_is_cycles_per_metre():
    # ISO 8608 writes n in cycles/m; pint counts the radian as 1, so angles per metre need care
    assert to_si("0.1 1/m", "spatial frequency", "n") == pytest.approx(0.1)
    assert to_si("0.1 cycle/m", "spatial frequency", "n") == pytest.approx(0.1)
    assert to_si("1 rad/m", "spatial frequency", "n") == pytest.approx(1 / (2 * 3.141592653589793))
    road = ss.ISO8608Road("C", length=50, seed=1, n_min="0.05 1/m", n_max="2 cycle/m")
    assert road.frequencies.min() >= 0.05 and road.frequencies.max() <= 2.0
    with pytest.raises(ss.UnitError, match="n_min=0.05 meter.*expected a spatial frequency"):
        ss.ISO8608Road("C", length=50, seed=1, n_min="0.05 m")


def test_array_quantities_are_refused_with_the_fix():
    q = ss.unit_registry().Quantity([[2.0, 0.0], [0.0, 1.0]], "kg")
    with pytest.raises(ss.UnitError, match=r"mass is a pint quantity \(kilogram\).*m_as"):
        ss.MechanicalSystem(q, [[30.0, -10.0], [-10.0, 10.0]])
