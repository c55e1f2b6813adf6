"""Notebook summaries (``_repr_html_``) of models and results, checked by value.

Each summary must show the natural frequencies the object itself returns (written to six significant
digits, as ``_html.number`` writes them), and escape the names it shows.
"""

import html
import warnings

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss._html import number
from suspension_ss.scenarios import Scenario

HOSTILE = "<b>car</b> & co"


@pytest.fixture(scope="module")
def car():
    return ss.QuarterCar.mini_baja().replace(name=HOSTILE)


def _shows(page: str, values, unit="Hz"):
    for v in np.atleast_1d(values):
        assert number(v, unit) in page or number(v, unit).removesuffix(f" {unit}") in page, (v, page[:300])


def test_modal_model(car):
    modal = car.modal((0.5, 0.15))
    page = modal._repr_html_()
    # the quarter car's two modes: the independent check is the closed form of the undamped 2-dof system,
    # omega^2 the eigenvalues of M^-1 K (numpy's generic eigensolver, not the package's)
    m, k = car.system().mass, car.system().stiffness
    omega = np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(m, k)).real))
    np.testing.assert_allclose(modal.natural_frequencies, omega, rtol=1e-12)  # two eigensolvers, cond ~ 1e2
    _shows(page, modal.natural_frequencies_hz)
    _shows(page, modal.natural_frequencies, "rad/s")
    assert number(0.15) in page
    assert HOSTILE not in page and html.escape(HOSTILE) in page


def test_mechanical_system_shows_undamped_and_full_state_modes(car):
    system = car.system()
    page = system._repr_html_()
    _shows(page, system.modal().natural_frequencies_hz)
    _shows(page, system.complex_modes().natural_frequencies_hz)
    assert html.escape(HOSTILE) in page and HOSTILE not in page


def test_cars(car):
    for c in (car, ss.HalfCar.mini_baja()):
        page = c._repr_html_()
        _shows(page, c.modal().natural_frequencies_hz)
        assert "kg" in page  # the parameters with their units (to_dict)
    assert html.escape(HOSTILE) in car._repr_html_()


def test_model_stack_one_row_per_design(car):
    stack = ss.ModelStack([car.modal((0.5, 0.15)), car.modal((0.3, 0.1))])
    page = stack._repr_html_()
    assert page.count("<tr>") == 1 + 2  # heading and two designs
    _shows(page, stack[0].natural_frequencies_hz)
    assert number([0.3, 0.1]) in page


def test_simulation_response(car):
    modal = car.modal((0.5, 0.15))
    t = np.arange(501) * 1e-3
    resp = ss.simulate(modal, ss.paper_road(4.4704, 0.5), speed=4.4704, t=t)
    page = resp._repr_html_()
    _shows(page, modal.natural_frequencies_hz)
    body = resp.output("body")
    assert number(np.sqrt(np.mean(body**2)), "m") in page  # RMS, recomputed here
    assert number(np.max(np.abs(body)), "m") in page
    assert "501 samples" in page


def test_scenario_result():
    data = {"vehicle": {"model": "quarter_car", "preset": "mini_baja"}, "road": {"type": "flat"},
            "run": {"analyses": ["modes"]}}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = Scenario.from_dict(data).run()
    page = result._repr_html_()
    _shows(page, ss.QuarterCar.mini_baja().modal().natural_frequencies_hz)
    assert "no warnings" in page and result.versions["numpy"] in page
