"""Spectral RMS accuracy on lightly damped models, and error estimates that bound the error (issue 17, class 5).

Before: the RMS was Simpson's rule on a grid even in ``ln f`` and its error Richardson's
``|I_h - I_2h| / 15``.  A resonance of half-width ``b ~ zeta`` in ``ln f`` narrower than the
step is missed by both grids alike: the quarter car at ``zeta = 0.003`` with 1001 points
reported 0.36 % where the truth was 4.2 % off, at ``zeta = 0.005`` with 201 points 2 % for a
true 7 % (the issue's 1.8 % / 5.8 % and 0.85 % / 28 % on its own case).  Now the grid is
graded around the model's poles, and where a resonance is still unresolved the error is
measured against a resolved grid (and warns when it matters).

Independent references:

* **closed form**: an oscillator ``x'' + 2 zeta w x' + w^2 x = w^2 y`` driven by a road of
  ISO 8608 waviness 2, whose velocity ``u = y'`` is white with ``E[u(t) u(t + tau)] = W delta(tau)``,
  ``W = 2 pi^2 G_d0 n0^2 v`` (tests/analysis/test_spectral.py derives it).  The acceleration
  ``a = x''`` has ``a / u = w^2 s / (s^2 + 2 zeta w s + w^2)``, and the table integral
  ``int_-inf^inf |(B0 + B1 j W) / (A0 + A1 j W - A2 W^2)|^2 dW = pi (A0 B1^2 + A2 B0^2) / (A0 A1 A2)``
  (James, Nichols and Phillips, *Theory of Servomechanisms*, 1947, table of ``I_2``) with
  ``B1 = w^2``, ``B0 = 0``, ``A = (w^2, 2 zeta w, 1)`` gives ``pi w^3 / (2 zeta)``, so
  ``var(a) = (W / 2 pi) pi w^3 / (2 zeta) = W w^3 / (4 zeta)`` over ``0 < f < inf``.  Over the
  band ``1e-11 .. 1e11`` Hz the tails left out are ``~w^2 (2 pi f_lo)^3`` and ``~w^4 / (2 pi f_hi)``
  against ``pi w^3 / 2 zeta``: below 1e-12 relative.
* **Lyapunov**: the stationary covariance of the quarter car's state space for the same white
  road velocity, over the same wide band, for outputs with ``H(0) = 0``.
* **adaptive quadrature**: the band-limited integral on the ISO band itself, by
  :func:`scipy.integrate.quad` in ``ln f`` with breakpoints at the damped frequencies, on the
  frequency response of python-control's state space (not the package's FRF kernel); quad's own
  error estimate is asserted below 1e-10 relative.

What is asserted: the true error of the RMS is at most the reported ``rms_error`` plus a
round-off floor ``ROUND_OFF`` (1e-11 relative: Simpson's sum of a few thousand positive terms,
``gamma_n``, and the FRF's ``CLOSED_FORM`` 1e-11 per point, which averages down), and where the
grid resolves the resonances the reported error is small (the integral meets it).
"""

from __future__ import annotations

import warnings

import control
import numpy as np
import pytest
import scipy.integrate
import xarray as xr

import suspension_ss as ss
from suspension_ss.analysis import iso2631, spectral
from suspension_ss.analysis.spectral import spectral_response
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, ResolutionWarning
from suspension_ss.roads import N0

V = 10.0  # m/s
GD0 = ss.roads.CLASSES["C"]
W_ROAD = 2 * np.pi**2 * GD0 * N0**2 * V  # intensity of the white road velocity, (m/s)^2 s
WIDE = (1e-12, 1e10)  # cycles/m: 1e-11 .. 1e11 Hz at 10 m/s
ISO_BAND = (0.011, 2.83)
ROUND_OFF = 1e-11
OUTPUTS = ["body_accel", "suspension_travel", "tire_deflection"]


def _iso_w2(n):
    return GD0 * (n / N0) ** -2.0


def _oscillator(omega, zeta):
    """``x'' + 2 zeta w x' + w^2 x = w^2 y``: a mass on a spring to the road and a damper to the sky."""
    return ss.MechanicalSystem([[1.0]], [[omega**2]], [[2 * zeta * omega]], dof_names=["body"],
                               road_inputs={"road": {"stiffness": {"body": omega**2}}})


def _quad_reference(model, outputs, band=ISO_BAND):
    """``int G_o df`` over the ISO band by adaptive quadrature in ln f on python-control's FRF."""
    sys = model.state_space()
    labels = list(sys.output_labels)
    rows = [labels.index(o) for o in outputs]
    a, b, c, d = (np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D))
    poles = np.linalg.eigvals(a)
    f_d = np.sort(poles.imag[poles.imag > 0] / (2 * np.pi))
    lo, hi = V * band[0], V * band[1]
    brk = [np.log(f) for f in f_d if lo < f < hi]
    out = {}
    for o, i in zip(outputs, rows):
        def g(x, i=i):
            f = np.exp(x)
            s = 2j * np.pi * f
            h = c[i] @ np.linalg.solve(s * np.eye(a.shape[0]) - a, b[:, 0]) + d[i, 0]
            return abs(h) ** 2 * _iso_w2(f / V) / V * f
        val, err = scipy.integrate.quad(g, np.log(lo), np.log(hi), points=brk, limit=2000, epsabs=0.0,
                                        epsrel=1e-13)
        assert err <= 1e-10 * val
        out[o] = np.sqrt(val)
    return out


def _lyapunov(model, outputs):
    """Stationary rms for a white road velocity of intensity W_ROAD (outputs with H(0) = 0)."""
    sys = model.state_space()
    a, b, c, d = (np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D))
    labels = list(sys.output_labels)
    b_u = np.linalg.solve(a, b)  # x~ = x + A^-1 B y obeys x~' = A x~ + A^-1 B y'
    p = control.lyap(a, W_ROAD * b_u @ b_u.T)
    out = {}
    for o in outputs:
        i = labels.index(o)
        assert np.allclose(d[i] - c[i] @ b_u, 0.0, atol=1e-9)
        out[o] = float(np.sqrt(c[i] @ p @ c[i]))
    return out


def _assert_bounded(res, truth, outputs):
    for o in outputs:
        err = abs(res.rms(o) - truth[o])
        assert err <= res.rms_error(o) + ROUND_OFF * truth[o], (o, err / truth[o], res.rms_error(o) / truth[o])


# ------------------------------------------------------------------ the quoted cases
@pytest.mark.parametrize("zeta, n_points", [(0.003, 1001), (0.005, 201)])
def test_quoted_cases_on_the_iso_band(zeta, n_points):
    """The issue's two cases: the error is now far below the old ones and bounded by the report."""
    model = ss.QuarterCar.mini_baja().modal(zeta=zeta)
    truth = _quad_reference(model, OUTPUTS)
    with warnings.catch_warnings():
        warnings.simplefilter("error", ResolutionWarning)  # accurate to better than 1e-4: no warning
        res = spectral_response(model, ss.ISO8608Road("C"), speed=V, n_points=n_points, outputs=OUTPUTS)
    _assert_bounded(res, truth, OUTPUTS)
    for o in OUTPUTS:
        # before: 4.2 % and 7 % off.  1001 points resolve both resonances (>= the 223 two modes
        # need): the estimate is |I_h - I_2h|; 201 steps 0.131 half-widths at the wheel hop's
        # half-power edges (> 1/8), so its error is measured against a resolved grid
        assert res.rms_error(o) <= 1e-5 * truth[o]
        assert abs(res.rms(o) - truth[o]) <= 1e-5 * truth[o]


def test_the_old_even_grid_is_flagged_and_its_error_bounded():
    """The issue's grids given as f= (even in ln f): a warning, and an error that bounds the truth.

    ``zeta = 0.005``, 201 log-spaced points: the wheel hop's half-power band (0.01 in ln f)
    against a step of 0.028; the estimate is measured against a resolved grid.
    """
    model = ss.QuarterCar.mini_baja().modal(zeta=0.005)
    f = np.geomspace(V * ISO_BAND[0], V * ISO_BAND[1], 201)
    truth = _quad_reference(model, OUTPUTS)
    with pytest.warns(ResolutionWarning, match="do not resolve the resonance"):
        res = spectral_response(model, ss.ISO8608Road("C"), speed=V, f=f, outputs=OUTPUTS)
    assert res.jacobian is None
    _assert_bounded(res, truth, OUTPUTS)
    assert max(abs(res.rms(o) - truth[o]) / truth[o] for o in OUTPUTS) > 1e-3  # the grid is bad, and says so


@pytest.mark.parametrize("zeta", [0.003, 0.005])
@pytest.mark.parametrize("n_points", [21, 51, 101])
def test_too_few_points_report_a_bounding_error(zeta, n_points):
    """Fewer points than the resonances need: the reported error still bounds the true one."""
    model = ss.QuarterCar.mini_baja().modal(zeta=zeta)
    truth = _quad_reference(model, OUTPUTS)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ResolutionWarning)
        res = spectral_response(model, ss.ISO8608Road("C"), speed=V, n_points=n_points, outputs=OUTPUTS)
    _assert_bounded(res, truth, OUTPUTS)


# ------------------------------------------------------------------ closed forms
@pytest.mark.parametrize("zeta", [0.003, 0.005, 0.05])
def test_oscillator_acceleration_variance_closed_form(zeta):
    """``var(a) = W w^3 / (4 zeta)`` (module notes), over 22 decades with 301 points."""
    omega = 2 * np.pi * 1.5
    model = _oscillator(omega, zeta)
    truth = {"body_accel": np.sqrt(W_ROAD * omega**3 / (4 * zeta))}
    with warnings.catch_warnings():
        warnings.simplefilter("error", ResolutionWarning)
        res = spectral_response(model, _iso_w2, spatial_band=WIDE, speed=V, n_points=301, outputs=["body_accel"])
    _assert_bounded(res, truth, ["body_accel"])
    # and it is small: the resonance is resolved by the graded half of the points; the broad
    # shoulders of |H|^2 (an e-fold in f) get the even half, 150 points over 51 e-folds
    assert res.rms_error("body_accel") <= 1e-3 * truth["body_accel"]


@pytest.mark.parametrize("zeta", [0.003, 0.005])
def test_quarter_car_lyapunov_at_light_damping(zeta):
    """The Mini-Baja at ``zeta`` on both modes, 401 points over 22 decades, against Lyapunov."""
    model = ss.QuarterCar.mini_baja().modal(zeta=zeta)
    truth = _lyapunov(model, OUTPUTS)
    for n_points, accuracy in ((401, 1e-4), (4001, 1e-9)):
        res = spectral_response(model, _iso_w2, spatial_band=WIDE, speed=V, n_points=n_points, outputs=OUTPUTS)
        _assert_bounded(res, truth, OUTPUTS)
        for o in OUTPUTS:
            assert res.rms_error(o) <= accuracy * truth[o]


# --------------------------------------------------------------- more cases of our own
def test_half_car_four_light_resonances():
    """A half car at ``zeta = 0.004`` on its four modes (bounce, pitch, two wheel hops), ISO band.

    ``n_points`` = 445 resolve four resonances (``1.1 * 32 pi * 4 + 1``); the wheelbase delay puts
    zeros into the PSD, which the adaptive reference integrates as they are.
    """
    car = ss.HalfCar.mini_baja()
    model = car.modal(zeta=0.004)
    outputs = ["heave_accel" if "heave_accel" in model.output_names else "heave"]
    sys = model.state_space()
    roads = [list(sys.input_labels).index(r) for r in model.system.road_names]
    assert len(roads) == 2
    res = spectral_response(model, ss.ISO8608Road("C"), speed=V, n_points=445, wheelbase=0.0, outputs=outputs)
    # wheelbase 0: both road inputs see the same road, so the reference sums their two columns
    a, b, c, d = (np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D))
    b, d = b[:, roads], d[:, roads]
    i = list(sys.output_labels).index(outputs[0])
    poles = np.linalg.eigvals(a)
    lo, hi = V * ISO_BAND[0], V * ISO_BAND[1]
    brk = sorted(np.log(p.imag / (2 * np.pi)) for p in poles if p.imag > 0 and lo < p.imag / (2 * np.pi) < hi)

    def g(x):
        f = np.exp(x)
        h = c[i] @ np.linalg.solve(2j * np.pi * f * np.eye(a.shape[0]) - a, b.sum(axis=1)) + d[i].sum()
        return abs(h) ** 2 * _iso_w2(f / V) / V * f

    val, err = scipy.integrate.quad(g, np.log(lo), np.log(hi), points=brk, limit=2000, epsabs=0.0, epsrel=1e-13)
    assert err <= 1e-10 * val and len(brk) == 4
    _assert_bounded(res, {outputs[0]: np.sqrt(val)}, outputs)
    assert res.rms_error(outputs[0]) <= 1e-4 * np.sqrt(val)


def test_stack_of_light_designs_rows_agree_with_each_design():
    """Three dampings in one stack (one graded grid for all): each row within the errors of its design alone."""
    car = ss.QuarterCar.mini_baja()
    models = [car.modal(zeta=z) for z in (0.003, 0.01, 0.05)]
    stack = spectral_response(ss.stack(models), ss.ISO8608Road("C"), speed=V, n_points=1001, outputs=OUTPUTS)
    for k, model in enumerate(models):
        truth = _quad_reference(model, OUTPUTS)
        for o in OUTPUTS:
            assert abs(stack.rms(o)[k] - truth[o]) <= stack.rms_error(o)[k] + ROUND_OFF * truth[o]
            assert stack.rms_error(o)[k] <= 1e-4 * truth[o]


def test_weighted_rms_uses_the_graded_rule():
    """``a_w`` on the graded grid equals the same integrand by adaptive quadrature (Wk from the package)."""
    model = ss.QuarterCar.mini_baja().modal(zeta=0.004)
    res = spectral_response(model, ss.ISO8608Road("C"), speed=V, n_points=301, outputs=["body_accel"])
    sys = model.state_space()
    a, b, c, d = (np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D))
    i = list(sys.output_labels).index("body_accel")
    lo, hi = V * ISO_BAND[0], V * ISO_BAND[1]
    poles = np.linalg.eigvals(a)
    brk = sorted(np.log(p.imag / (2 * np.pi)) for p in poles if p.imag > 0 and lo < p.imag / (2 * np.pi) < hi)

    def g(x):
        f = np.exp(x)
        h = c[i] @ np.linalg.solve(2j * np.pi * f * np.eye(a.shape[0]) - a, b[:, 0]) + d[i, 0]
        return abs(h) ** 2 * _iso_w2(f / V) / V * f * iso2631.weighting_factor("Wk", f) ** 2

    val, err = scipy.integrate.quad(g, np.log(lo), np.log(hi), points=brk, limit=2000, epsabs=0.0, epsrel=1e-13)
    assert err <= 1e-10 * val
    # the weighting is smooth on the grid (its poles are well damped): the same accuracy as the rms
    assert res.weighted_rms("body_accel") == pytest.approx(np.sqrt(val), rel=1e-5)


# ------------------------------------------------------------------ sweep(n_points=)
def test_sweep_spectral_n_points_reaches_the_accuracy():
    """``sweep(domain="spectral", n_points=...)`` gives the spectral response's numbers on its grid."""
    base = ss.QuarterCar.mini_baja()

    def build(zeta):
        return base.replace(zeta=(zeta, zeta))

    zetas = [0.003, 0.005]
    ds = ss.sweep(build, {"zeta": zetas}, road=ss.ISO8608Road("C"), speed=V, metrics=["rms:body_accel"],
                  domain="spectral", n_points=301, progress=False)
    assert ds.attrs["n_points"] == 301
    values = ds["rms:body_accel"].values
    for k, z in enumerate(zetas):
        model = base.modal(zeta=z)
        truth = _quad_reference(model, ["body_accel"])["body_accel"]
        assert abs(values[k] - truth) <= 1e-5 * truth  # the quoted accuracy, reached at 301 points
    # the default keeps the default grid, and records it
    ds0 = ss.sweep(build, {"zeta": zetas[:1]}, road=ss.ISO8608Road("C"), speed=V, metrics=["rms:body_accel"],
                   domain="spectral", progress=False)
    assert ds0.attrs["n_points"] == spectral.DEFAULT_POINTS
    assert isinstance(ds0, xr.Dataset)


def test_sweep_n_points_is_checked():
    base = ss.QuarterCar.mini_baja()
    kw = dict(road=ss.ISO8608Road("C"), speed=V, metrics=["rms:body_accel"], progress=False)
    with pytest.raises(InvalidParameterError, match=r"n_points=101 is the number of frequencies of domain='spectral'"):
        ss.sweep(base.replace, {"suspension_damping": [500.0]}, domain="time", t=np.linspace(0, 1, 101),
                 n_points=101, **kw)
    with pytest.raises(InvalidParameterError, match=r"n_points"):
        ss.sweep(base.replace, {"suspension_damping": [500.0]}, domain="spectral", n_points=3, **kw)
    with pytest.raises(ParameterTypeError, match=r"n_points"):
        ss.sweep(base.replace, {"suspension_damping": [500.0]}, domain="spectral", n_points=101.0, **kw)


def test_stack_with_too_few_points_reports_a_bounding_error_per_design():
    """51 points for three designs' six resonances: each row's error is measured against its own
    resolved grid (one design at a time) and bounds its true error."""
    car = ss.QuarterCar.mini_baja()
    models = [car.modal(zeta=z) for z in (0.003, 0.01, 0.05)]
    with pytest.warns(ResolutionWarning, match="use n_points >= "):
        stack = spectral_response(ss.stack(models), ss.ISO8608Road("C"), speed=V, n_points=51, outputs=OUTPUTS)
    for k, model in enumerate(models):
        truth = _quad_reference(model, OUTPUTS)
        for o in OUTPUTS:
            assert abs(stack.rms(o)[k] - truth[o]) <= stack.rms_error(o)[k] + ROUND_OFF * truth[o], (k, o)
