"""The one frequency rule (issue 16 item 3), at every public place a frequency is accepted.

The rule (suspension_ss.units): a unit without an angle, a bare ``1/s`` or ``Hz``, is cycles per
second; ``rad/s`` and ``rpm`` are angular.  So ``"1 1/s"``, ``"1 Hz"``, ``"6.283185307179586 rad/s"``
(``2 pi``) and ``"60 rpm"`` are the same frequency, the closed value ``f = 1 Hz``, ``omega = 2 pi rad/s``,
wherever a frequency goes in.  Before the rule, ``to_si("1 1/s", "frequency")`` gave 1 Hz but
``frequency_array("1 1/s", ...)`` 0.159 Hz.

Entry points: units.to_si (frequency, angular frequency), units.frequency_values, frequency_array,
transmissibility ``f``, frequency_response and modal_frf ``omega``, spectral_response ``f``,
modal_error ``f`` and ``band``, pade_road_model ``band``, iso2631.weighting_factor, Rayleigh.from_ratios,
plot_transmissibility ``f``, bode_plot ``omega``, a scenario's ``f_min``/``f_max`` and the CLI that
runs it.  ``fourier_series``, ``periodic_response`` and ``sweep`` take periods, times, speeds and
distances, no frequency: there is nothing of theirs to check.

Tolerance: each value is the closed one after one or two unit conversions (a multiplication by
``2 pi``, ``1/60`` or ``1/(2 pi)``, each rounded once), so within ``4 eps`` relative: ``RTOL = 1e-15``.
A response evaluated at the converted frequency equals the response at the closed frequency to the
same ``4 eps`` in the frequency, amplified by the response's slope ``|d ln H / d ln f|`` (below 10 for
these damped cars): ``RESPONSE_RTOL = 1e-13``.
"""

import math
import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss import iso2631
from suspension_ss.analysis.modal_error import modal_error
from suspension_ss.analysis.spectral import spectral_response
from suspension_ss.cli import main
from suspension_ss.errors import ParameterTypeError, UnitError
from suspension_ss.plots.frequency import bode_plot, plot_transmissibility
from suspension_ss.roads import ISO8608Road
from suspension_ss.scenarios import Scenario
from suspension_ss.solvers.frequency import frequency_array, frequency_response, modal_frf, transmissibility
from suspension_ss.solvers.pade import pade_road_model
from suspension_ss.units import frequency_values, to_si

TWO_PI = 2 * math.pi
RTOL = 1e-15  # 4 eps: one or two roundings of a unit factor
RESPONSE_RTOL = 1e-13  # 4 eps in f times a log-slope below 10 (and one more rounding in the sum)

#: One hertz written four ways, each with the factor that scales it to ``k`` Hz.
ONE_HZ = {"1/s": 1.0, "Hz": 1.0, "rad/s": TWO_PI, "rpm": 60.0}
STRINGS = [f"{factor!r} {unit}" for unit, factor in ONE_HZ.items()]


def _q(hz, unit):
    """*hz* (Hz, a number or array) as a pint quantity in *unit*."""
    return ss.unit_registry().Quantity(np.asarray(hz, float) * ONE_HZ[unit], unit)


@pytest.fixture(scope="module")
def car():
    return ss.QuarterCar.mini_baja().modal((0.5, 0.15))


@pytest.fixture(scope="module")
def half():
    return ss.HalfCar.mini_baja().modal((0.3, 0.3, 0.2, 0.2))


@pytest.mark.parametrize("text", STRINGS)
def test_units_boundary(text):
    assert to_si(text, "frequency", "f") == pytest.approx(1.0, rel=RTOL)
    assert to_si(text, "angular frequency", "omega") == pytest.approx(TWO_PI, rel=RTOL)
    assert float(frequency_values(text, "f", "Hz")) == pytest.approx(1.0, rel=RTOL)
    assert float(frequency_values(text, "omega", "rad/s")) == pytest.approx(TWO_PI, rel=RTOL)
    # bare numbers are in the unit expected
    assert to_si(1.0, "frequency", "f") == 1.0 and to_si(TWO_PI, "angular frequency", "omega") == TWO_PI


@pytest.mark.parametrize("unit", list(ONE_HZ))
def test_frequency_array(unit):
    np.testing.assert_allclose(frequency_array(f"{ONE_HZ[unit]!r} {unit}", "f", "Hz"), [1.0], rtol=RTOL)
    np.testing.assert_allclose(frequency_array(f"{ONE_HZ[unit]!r} {unit}", "omega", "rad/s"), [TWO_PI], rtol=RTOL)
    np.testing.assert_allclose(frequency_array(_q([1.0, 2.0], unit), "f", "Hz"), [1.0, 2.0], rtol=RTOL)
    # a list written with units, item by item (a band)
    np.testing.assert_allclose(frequency_array([f"{ONE_HZ[unit]!r} {unit}", 3.0], "band", "Hz"), [1.0, 3.0],
                               rtol=RTOL)


@pytest.mark.parametrize("text", STRINGS)
def test_frequency_responses(car, text):
    np.testing.assert_allclose(transmissibility(car, text), transmissibility(car, 1.0), rtol=RESPONSE_RTOL)
    resp = frequency_response(car, text)
    np.testing.assert_allclose(resp.omega, [TWO_PI], rtol=RTOL)
    np.testing.assert_allclose(modal_frf(car, text), modal_frf(car, TWO_PI), rtol=RESPONSE_RTOL)


@pytest.mark.parametrize("unit", list(ONE_HZ))
def test_spectral_response(car, unit):
    hz = np.geomspace(0.5, 20.0, 41)
    road = ISO8608Road("C")
    got = spectral_response(car, road, speed=10.0, f=_q(hz, unit))
    np.testing.assert_allclose(got.frequency, hz, rtol=RTOL)


@pytest.mark.parametrize("text", STRINGS)
def test_modal_error_and_pade_bands(half, text):
    system = ss.HalfCar.mini_baja().system()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the modal-error verdicts are not what is checked here
        result = modal_error(system, band=(text, "20 Hz"))
    assert result.frequencies_hz.min() == pytest.approx(1.0, rel=RTOL)
    result = modal_error(system, f=[text, "2 Hz", "4 Hz"])
    np.testing.assert_allclose(result.frequencies_hz, [1.0, 2.0, 4.0], rtol=RTOL)
    pade = pade_road_model(half, speed=10.0, band=(0.0, text))
    assert pade.band == pytest.approx((0.0, 1.0), rel=RTOL)


@pytest.mark.parametrize("text", STRINGS)
def test_iso2631_and_rayleigh(text):
    assert iso2631.weighting_factor("Wk", text) == pytest.approx(iso2631.weighting_factor("Wk", 1.0),
                                                                 rel=RESPONSE_RTOL)
    fit = ss.Rayleigh.from_ratios(0.05, text, 0.08, "10 Hz")
    ref = ss.Rayleigh.from_ratios(0.05, TWO_PI, 0.08, 10 * TWO_PI)
    assert (fit.alpha, fit.beta) == pytest.approx((ref.alpha, ref.beta), rel=RESPONSE_RTOL)


@pytest.mark.parametrize("text", STRINGS)
def test_plots(car, text):
    import matplotlib.pyplot as plt

    ax = plot_transmissibility(car, f=[text, "2 Hz", "4 Hz"], mark_modes=False)
    np.testing.assert_allclose(ax.get_lines()[0].get_xdata(), [1.0, 2.0, 4.0], rtol=RTOL)
    plt.close("all")
    bode_plot(car, omega=[text, "2 Hz"], hz=True)
    xdata = plt.gcf().axes[0].get_lines()[0].get_xdata()
    np.testing.assert_allclose(xdata, [1.0, 2.0], rtol=RTOL)
    plt.close("all")


SCENARIO = """
[vehicle]
model = "quarter_car"
preset = "mini_baja"

[damping]
zeta = [0.5, 0.15]

[road]
type = "flat"

[run]
speed = "10 m/s"
analyses = ["transmissibility"]

[outputs]
f_min = "{f_min}"
f_max = "100 Hz"
n_f = 3
"""


@pytest.mark.parametrize("text", STRINGS)
def test_scenario_and_cli(tmp_path, text, capsys):
    path = tmp_path / "s.toml"
    path.write_text(SCENARIO.format(f_min=text))
    table = Scenario.from_toml(path).run().tables["transmissibility"]
    np.testing.assert_allclose(table.data[:, 0], [1.0, 10.0, 100.0], rtol=RESPONSE_RTOL)  # logspace's own rounding
    assert main(["transmissibility", str(path), "-o", str(tmp_path / "out")]) == 0
    first = (tmp_path / "out" / "transmissibility.csv").read_text().splitlines()[1]
    assert float(first.split(",")[0]) == pytest.approx(1.0, rel=RESPONSE_RTOL)
    capsys.readouterr()


def test_rule_refusals(car):
    with pytest.raises(UnitError, match=r"f='2 m'|f=2 meter.*expected a frequency"):
        transmissibility(car, "2 m")
    with pytest.raises(UnitError, match=r"omega=3 radian.*angular frequency \(convertible to rad/s\)"):
        to_si("3 rad", "angular frequency", "omega")
    with pytest.raises(ParameterTypeError, match=r"f='Hz'.*expected real frequencies in Hz"):
        frequency_values("Hz", "f")  # a bare unit is not 1 Hz
    with pytest.raises(ParameterTypeError, match=r"band=.*one frequency per item"):
        frequency_values([_q([1.0, 2.0], "Hz")], "band")
    with pytest.raises(ss.SuspensionError, match=r"unit='kHz'.*\['Hz', 'rad/s'\]"):
        frequency_values("1 Hz", "f", "kHz")
