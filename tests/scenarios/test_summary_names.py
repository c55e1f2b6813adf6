"""One name, one quantity, one unit (issue 18, item 3): a scenario's summary.json against its sweep.

The case: a 300 kg / 40 kg quarter car with its physical dampers over a 10 cm half-sine bump at
10 m/s (the tire leaves the ground: a LinearityWarning, expected), every analysis run, and a time-domain sweep of the suspension damper with every named
metric that reads the tire force or the travel.  The independent values: the static tire load
``(m_s + m_u) g`` written out, the eigenvalues of the full state matrix and the undamped modes from
numpy/scipy in the test, and the units that :data:`suspension_ss.sweeps.metrics.METRICS` declares.
"""

import json

import numpy as np
import pytest
import scipy.linalg

import suspension_ss as ss
from suspension_ss.scenarios import Scenario
from suspension_ss.sweeps.metrics import METRICS
from suspension_ss.units import unit_registry

G = 9.80665  # m/s^2, standard gravity (ISO 80000-3)
M_S, M_U, K_S, K_T, C_S = 300.0, 40.0, 2.0e4, 2.0e5, 1500.0

TOML = f"""
name = "names and units"

[vehicle]
model = "quarter_car"
sprung_mass = "{M_S} kg"
unsprung_mass = "{M_U} kg"
suspension_stiffness = "{K_S} N/m"
tire_stiffness = "{K_T} N/m"
suspension_damping = "{C_S} N*s/m"

[damping]
physical = true

[road]
type = "bump"
height = "10 cm"
length = "0.5 m"

[run]
speed = "10 m/s"
duration = "6 s"
dt = "1 ms"
analyses = ["modes", "simulate", "comfort", "road_holding", "working_space", "transmissibility", "sweep"]

[sweep]
parameter = "suspension_damping"
values = ["1000 N*s/m", "1500 N*s/m", "2000 N*s/m"]
metrics = ["a_w", "tire_load_rms", "tire_force_rms", "tire_load_min", "tire_airborne_time", "travel_rms",
           "travel_peak"]
method = "time"
"""

# a rounding or two on each side of tire_force_rms = tire_load_rms * F0 (both from one rms, F0 computed
# twice from the same floats): a few ulps, 1e-13 is far above them and far below any unit slip
RTOL_SAME = 1e-13
# eigenvalues of a 4x4 state matrix by two LAPACK routes (the library's QZ pencil, numpy's eig here):
# backward-stable, condition ~ ||A|| / |lambda| ~ 1e3 for this car, times eps 2.2e-16: ~1e-12; 1e-9 bounds it
RTOL_EIG = 1e-9


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    path = tmp_path_factory.mktemp("names") / "names.toml"
    path.write_text(TOML)
    with pytest.warns(ss.LinearityWarning, match="leaves the ground"):  # the bump lifts the wheel, on purpose
        return Scenario.from_toml(path).run()


@pytest.fixture(scope="module")
def summary(result):
    return json.loads(result.to_json())["scalars"]


def _matrices():
    m = np.diag([M_S, M_U])
    k = np.array([[K_S, -K_S], [-K_S, K_S + K_T]])
    c = np.array([[C_S, -C_S], [-C_S, C_S]])
    return m, c, k


def test_every_scalar_in_summary_json_has_a_unit_pint_reads(summary):
    assert summary  # the run produced scalars
    for key, entry in summary.items():
        assert set(entry) >= {"value", "unit", "description"}, key
        assert isinstance(entry["unit"], str), key
        # "" is a ratio, "-" a ratio of like quantities (ratio_unit: a displacement transmissibility); any other
        # unit must be one the package's registry reads
        if entry["unit"] not in ("", "-"):
            unit_registry()(entry["unit"].replace("^", "**"))  # raises for a unit pint does not know
        assert entry["description"], key


def test_no_name_has_two_units_across_run_and_sweep(result, summary):
    table = result.tables["sweep"]
    sweep_units = dict(zip(table.columns, table.units))
    for name, metric in METRICS.items():
        if name in summary:  # the run's scalar of that name is the sweep metric's quantity, in its unit
            assert summary[name]["unit"] == metric.units, name
        if name in sweep_units:
            assert sweep_units[name] == metric.units, name
    # the tire figures: tire_load_* is over the static load (1), tire_force_* in N, in both places
    for key in ("tire_load_rms", "tire_load_min"):
        assert summary[key]["unit"] == "" and sweep_units[key] == ""
    for key in ("tire_force_rms", "tire_force_min"):
        assert summary[key]["unit"] == "N"
    assert sweep_units["tire_force_rms"] == "N"
    assert summary["tire_airborne_time"]["unit"] == "s" == sweep_units["tire_airborne_time"]
    for old in ("tire_load_lift_off_time", "tire_load_rms_ratio", "tire_load_minimum", "mode_1_natural_frequency",
                "mode_1_frequency_hz", "mode_1_damping_ratio"):
        assert old not in summary, old
    # every scalar name appears once in the summary: names that differ only by a unit suffix would be two units
    stems = [k.removesuffix("_hz").removesuffix("_rad_s") for k in summary]
    modes = [k for k in summary if k.startswith("mode_")]
    assert len(set(stems)) == len(stems), sorted(modes)


def test_tire_force_rms_is_tire_load_rms_times_the_static_load(result, summary):
    f0 = (M_S + M_U) * G  # the quarter car's static tire load, N
    assert summary["tire_force_rms"]["value"] == pytest.approx(summary["tire_load_rms"]["value"] * f0,
                                                               rel=RTOL_SAME)
    assert summary["tire_force_min"]["value"] == pytest.approx(summary["tire_load_min"]["value"] * f0,
                                                               rel=RTOL_SAME)
    # and the same rule in the sweep's table, cell by cell, against the run at the car's own damper (1500)
    table = result.tables["sweep"]
    col = {name: table.data[:, i] for i, name in enumerate(table.columns)}
    np.testing.assert_allclose(col["tire_force_rms"], col["tire_load_rms"] * f0, rtol=RTOL_SAME)
    i = int(np.flatnonzero(col["suspension_damping"] == C_S)[0])
    assert col["tire_force_rms"][i] == pytest.approx(summary["tire_force_rms"]["value"], rel=RTOL_SAME)
    assert col["tire_load_rms"][i] == pytest.approx(summary["tire_load_rms"]["value"], rel=RTOL_SAME)


def test_mode_names_say_which_frequency_and_which_damping_ratio(summary):
    m, c, k = _matrices()
    # undamped: sqrt of the generalised eigenvalues of (K, M), rad/s
    w2, s = scipy.linalg.eigh(k, m)  # s is mass-normalised: s^T M s = I
    w_n = np.sqrt(w2)
    # complex modes: eigenvalues of the full state matrix, one of each conjugate pair, ascending |lambda|
    a = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    lam = np.linalg.eigvals(a)
    assert np.all(np.abs(lam.imag) > 0)  # both modes oscillate at this damper: conjugate pairs only
    lam = np.sort_complex(lam[lam.imag > 0])
    lam = lam[np.argsort(np.abs(lam))]
    projected = np.diag(s.T @ c @ s) / (2 * w_n)  # the physical damping projected on the undamped modes
    for i in range(2):
        n = i + 1
        entry = summary[f"mode_{n}_undamped_natural_frequency_rad_s"]
        assert entry["unit"] == "rad/s" and entry["value"] == pytest.approx(w_n[i], rel=RTOL_EIG)
        entry = summary[f"mode_{n}_complex_natural_frequency_hz"]
        assert entry["unit"] == "Hz" and entry["value"] == pytest.approx(abs(lam[i]) / (2 * np.pi), rel=RTOL_EIG)
        entry = summary[f"mode_{n}_complex_damping_ratio"]
        assert entry["unit"] == "" and entry["value"] == pytest.approx(-lam[i].real / abs(lam[i]), rel=RTOL_EIG)
        entry = summary[f"mode_{n}_projected_damping_ratio"]
        assert entry["unit"] == "" and entry["value"] == pytest.approx(projected[i], rel=RTOL_EIG)
    # the two ratios differ for this non-proportional damper: the names must not be interchangeable
    assert abs(summary["mode_2_complex_damping_ratio"]["value"] - projected[1]) > 1e-3


def test_tire_airborne_time_is_the_total_time_off_the_ground(result, summary):
    holding = ss.road_holding(result.response)
    assert summary["tire_airborne_time"]["value"] == holding.airborne_time
    assert holding.lift_offs  # the case lifts off: the total is not trivially 0
    durations = sum(e.end_time - e.start_time for e in holding.lift_offs)
    assert holding.airborne_time == pytest.approx(durations, abs=1e-12)
