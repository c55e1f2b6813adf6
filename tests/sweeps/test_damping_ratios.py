"""Damping ratios in sweeps (issue 18, item 4): the ratios a damper sweep builds, and modal ratios no damper builds.

Independent values: the complex-mode ratio ``-Re(lambda) / |lambda|`` from numpy's eigenvalues of
the full state matrix (for an over-damped mode, its two real roots ``l1, l2`` give
``-(l1 + l2) / (2 sqrt(l1 l2))``), and the projected ratio ``diag(S^T C S) / (2 w_n)`` from scipy's undamped
modes, both computed here for each design.  The buildability reference is the Mini-Baja's largest
attainable complex body ratio, 0.254 (``damping_ratio_range``, checked against numpy in
tests/vehicles/test_damping_definitions.py): a modal body ratio of 1.0 is beyond it.
"""

import warnings

import numpy as np
import pytest
import scipy.linalg

import suspension_ss as ss
from suspension_ss.sweeps.errors import ModalRatioWarning

# eigenvalues of a 4x4 state matrix by two LAPACK routes: ~1e-12 (cond ~1e3 * eps); 1e-9 bounds it
RTOL_EIG = 1e-9
# tire_force_rms and tire_load_rms * F0 come from one rms: a rounding or two
RTOL_SAME = 1e-13
ROAD = ss.ISO8608Road("C", seed=3)
DAMPERS = [300.0, 900.0, 1588.7, 3000.0]


def _ratios(system):
    m, c, k = system.mass, system.damping, system.stiffness
    n = m.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    lam = np.linalg.eigvals(a)
    pairs = lam[lam.imag > 1e-9 * np.abs(lam)]  # an oscillating mode: one root of its conjugate pair
    w, zeta = list(np.abs(pairs)), list(-pairs.real / np.abs(pairs))
    real = np.sort(lam[np.abs(lam.imag) <= 1e-9 * np.abs(lam)].real)
    assert real.size in (0, 2)  # at most one over-damped mode here (the wheel hop, at the stiffer dampers)
    if real.size:  # its two real roots: s^2 + 2 zeta w s + w^2 = (s - l1)(s - l2)
        w.append(np.sqrt(real[0] * real[1]))
        zeta.append(-(real[0] + real[1]) / (2 * w[-1]))
    order = np.argsort(w)
    w2, s = scipy.linalg.eigh(k, m)
    return np.array(zeta)[order], np.diag(s.T @ c @ s) / (2 * np.sqrt(w2))


@pytest.fixture(scope="module")
def car():
    return ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None)


@pytest.fixture(scope="module")
def damper_sweep(car):
    with warnings.catch_warnings():
        warnings.simplefilter("error", ModalRatioWarning)  # physical dampers: nothing to warn about
        return ss.sweep(car.replace, {"suspension_damping": DAMPERS}, road=ROAD, speed=10.0,
                        metrics=["a_w", "tire_load_rms", "tire_force_rms", "zeta_complex", "zeta_projected"],
                        domain="spectral", progress=False)


def test_a_damper_sweep_reports_both_ratios_per_mode(car, damper_sweep):
    ds = damper_sweep
    assert ds["zeta_complex"].dims == ("suspension_damping", "mode")
    assert ds["zeta_projected"].dims == ("suspension_damping", "mode")
    assert ds["mode"].values.tolist() == [1, 2]
    assert ds["zeta_complex"].attrs["units"] == "" and ds["zeta_projected"].attrs["units"] == ""
    for i, c in enumerate(DAMPERS):
        complex_, projected = _ratios(car.replace(suspension_damping=c).system())
        np.testing.assert_allclose(ds["zeta_complex"].values[i], complex_, rtol=RTOL_EIG)
        np.testing.assert_allclose(ds["zeta_projected"].values[i], projected, rtol=RTOL_EIG)
    # the two definitions part as the damper grows: at 1588.7 N s/m (complex body ratio ~0.254) by a third
    k = DAMPERS.index(1588.7)
    assert ds["zeta_complex"].values[k, 0] == pytest.approx(0.254, abs=1e-3)
    assert ds["zeta_projected"].values[k, 0] == pytest.approx(0.343, abs=1e-3)


def test_tire_force_rms_is_tire_load_rms_times_the_static_load(car, damper_sweep):
    f0 = (car.sprung_mass + car.unsprung_mass) * 9.80665  # N, standard gravity
    np.testing.assert_allclose(damper_sweep["tire_force_rms"].values, damper_sweep["tire_load_rms"].values * f0,
                               rtol=RTOL_SAME)
    assert damper_sweep["tire_force_rms"].attrs["units"] == "N"


def test_the_ratio_metrics_alone_need_no_output(car):
    ds = ss.sweep(car.replace, {"suspension_damping": DAMPERS[:2]}, road=ROAD, speed=10.0,
                  metrics=["zeta_complex"], domain="spectral", progress=False)
    np.testing.assert_allclose(ds["zeta_complex"].values[1], _ratios(car.replace(suspension_damping=900.0)
                                                                     .system())[0], rtol=RTOL_EIG)


def test_sweep_warns_where_modal_ratios_cannot_be_built():
    car = ss.QuarterCar.mini_baja()  # the paper's modal ratios (0.5, 0.15)
    with pytest.warns(ModalRatioWarning, match=r"2 of 3 designs have modal damping ratios .* cannot build, "
                                               r"e\.g\. zeta=\(1\.0, 0\.15\)"):
        ss.sweep(car.replace, {"zeta": [(1.0, 0.15), (0.5, 0.15), (0.06301818, 0.52047608)]}, road=ROAD,
                 speed=10.0, metrics=["a_w"], domain="spectral", progress=False)


def test_sweep_of_buildable_modal_ratios_is_quiet():
    # the ratios the Mini-Baja's own dampers give (complex modes): one damper builds them
    car = ss.QuarterCar.mini_baja()
    built = tuple(float(z) for z in car.system().complex_modes().damping_ratios)
    with warnings.catch_warnings():
        warnings.simplefilter("error", ModalRatioWarning)
        ss.sweep(car.replace, {"zeta": [built]}, road=ROAD, speed=10.0, metrics=["a_w"], domain="spectral",
                 progress=False)


@pytest.mark.filterwarnings("ignore::suspension_ss.LinearityWarning")  # the paper's road lifts this wheel, on purpose
def test_lift_off_time_is_renamed_tire_airborne_time(car):
    t = np.linspace(0.0, 2.0, 2001)
    road = ss.paper_road(10.0)
    grid = {"suspension_damping": [1588.7]}
    new = ss.sweep(car.replace, grid, road=road, speed=10.0, t=t, metrics=["tire_airborne_time"], progress=False)
    with pytest.warns(FutureWarning, match="'lift_off_time' is renamed 'tire_airborne_time'"):
        old = ss.sweep(car.replace, grid, road=road, speed=10.0, t=t, metrics=["lift_off_time"], progress=False)
    assert new["tire_airborne_time"].item() > 0
    assert old["lift_off_time"].values.tolist() == new["tire_airborne_time"].values.tolist()
    assert old["lift_off_time"].attrs["units"] == "s"
