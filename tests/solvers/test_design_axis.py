"""The model contract's design axis: per-design data travels with each design.

A stack of half cars of different wheelbases and reference speeds: each row of
``simulate`` (three methods), ``stream``, ``transmissibility`` (no speed: each
design's reference speed) and ``spectral_response`` equals the call on that
design alone, and all equal an independent closed form.

The cars are rigid bodies on two equal spring-damper pairs at equal distances
``a = L / 2`` from the centre of mass (no wheels): heave and pitch decouple, and
the heave obeys

    m z'' + 2 c z' + 2 k z = c (y_f' + y_r') + k (y_f + y_r),

so with the rear road ``y_r(t) = y_f(t - L / v)`` the heave per single road is

    H(j w) = (k + j w c) (1 + exp(-j w L / v)) / (2 k - m w^2 + 2 j w c),

the wheelbase filter ``|1 + exp(-j w L / v)|`` times the heave per axle.

Tolerances
----------
* ``ROW``: a stack row against the design alone.  Each design is its own
  group (its own wheelbase), run through the same arithmetic as the single
  call, on forms that are slices of the batched ones: the difference is
  round-off of the batched linear algebra, well under 1e-12 of the peak.
* ``CLOSED``: the modal sum or batched solve against the closed form, both in
  double precision on numbers of order 1: 1e-12 relative.
* ``FOH``: a simulated steady state against the closed form.  The solvers are
  exact for the input linear between samples; a sampled sinusoid at ``f dt``
  cycles per step is passed with gain ``sinc^2(f dt)``, an error of
  ``(pi f dt)^2 / 3 = 5.1e-6`` at 1.25 Hz and 1 ms; its images near ``1/dt``
  are filtered by ``|H| < 1e-3``; the start-up transient decays as
  ``exp(-zeta w t)`` with ``zeta w >= 4.2 /s``, below 1e-14 after 7.5 s.
  Budget 2e-5 of the amplitude.
"""

import warnings

import numpy as np
import pandas as pd
import pytest
import xarray as xr

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError
from suspension_ss.models.protocol import DesignBatch, is_single_model

#: A stack row against its design alone (see the module notes).
ROW = 1e-12
#: Closed form against the modal sum / batched solve.
CLOSED = 1e-12
#: A simulated steady state against the closed form (FOH input error budget).
FOH = 2e-5

M, I_PITCH, K, C = 200.0, 100.0, 10e3, 1000.0
WHEELBASES = (1.0, 1.5, 2.4)
REFERENCE_SPEEDS = (6.0, 9.0, 14.0)
A, WAVELENGTH, V = 0.01, 8.0, 10.0  # road amplitude (m), wavelength (m), speed (m/s)


def _car(wheelbase, reference_speed):
    a = wheelbase / 2
    return ss.HalfCar(M, I_PITCH, a, a, K, K, C, C, reference_speed=reference_speed,
                      name=f"half car {wheelbase * 1000:.0f} mm")


def _designs(kind):
    cars = [_car(L, v) for L, v in zip(WHEELBASES, REFERENCE_SPEEDS)]
    return [c.modal() if kind == "modal" else c.system() for c in cars]


def _heave_closed(omega, wheelbase, v):
    w = np.asarray(omega, float)
    return (K + 1j * w * C) * (1 + np.exp(-1j * w * wheelbase / v)) / (2 * K - M * w**2 + 2j * w * C)


def _road(s):
    return A * np.sin(2 * np.pi * np.asarray(s, float) / WAVELENGTH)


def _quiet(fn, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.TimeStepWarning)
        return fn(*args, **kwargs)


def _peak(x):
    return max(float(np.max(np.abs(x))), 1e-300)


# ------------------------------------------------------------------ the contract
def test_every_model_provides_its_designs_and_a_batch():
    modal, system = _designs("modal")[0], _designs("system")[0]
    stack = ss.stack(_designs("modal"))
    for model in (modal, system):
        batch = model.batch
        assert isinstance(batch, DesignBatch) and batch.single and batch.n_designs == 1 == model.n_designs
        assert model.designs == (model,) and batch.designs == (model,)
        assert batch.form.stiffness.shape == (1,) + model.form.stiffness.shape
        np.testing.assert_array_equal(batch.form.stiffness[0], model.form.stiffness)
        np.testing.assert_array_equal(batch.output_matrices.position[0], model.output_matrices.position)
        assert is_single_model(model) and is_single_model(model, modal=model is modal)
    batch = stack.batch
    assert not batch.single and batch.n_designs == 3 == stack.n_designs and stack.designs == stack.models
    assert not is_single_model(stack) and not is_single_model(ss.HalfCar.mini_baja())
    np.testing.assert_array_equal(batch.road_offsets, [[0.0, L] for L in WHEELBASES])
    np.testing.assert_array_equal(batch.reference_speeds, REFERENCE_SPEEDS)
    assert [g.tolist() for g in batch.signal_groups()] == [[0], [1], [2]]
    sub = batch.take([2, 0])
    assert sub.designs == (stack[2], stack[0]) and not sub.single
    np.testing.assert_array_equal(sub.form.stiffness, batch.form.stiffness[[2, 0]])
    same = ss.stack([stack[0], stack[0], stack[1]]).batch
    assert [g.tolist() for g in same.signal_groups()] == [[0, 1], [2]]
    # the batched initial state is each design's, row by row
    x0, v0 = [0.01, 0.02], [0.1, -0.2]
    for i, m in enumerate(stack):
        np.testing.assert_allclose(batch.initial_state(x0, v0)[i], m.initial_state(x0, v0), rtol=0, atol=1e-15)


# ------------------------------------------------------------------ simulate
@pytest.mark.parametrize("method", ["recursive", "lsim", "convolution"])
@pytest.mark.parametrize("kind", ["modal", "system"])
def test_each_row_of_a_stack_simulation_is_its_design_alone_and_the_closed_form(method, kind):
    designs = _designs(kind)
    t = np.linspace(0.0, 10.0, 10001)
    stack = ss.simulate(ss.stack(designs), _road, speed=V, t=t, method=method, outputs=["heave", "pitch"])
    assert stack.n_designs == 3 and stack.output("heave").shape == (3, t.size)
    omega = 2 * np.pi * V / WAVELENGTH
    late = t >= 7.5
    for i, (design, L) in enumerate(zip(designs, WHEELBASES)):
        alone = ss.simulate(design, _road, speed=V, t=t, method=method, outputs=["heave", "pitch"])
        for name in ("heave", "pitch", "road_front_elevation", "road_rear_elevation"):
            a, b = stack.output(name)[i], alone.output(name)
            assert np.max(np.abs(a - b)) <= ROW * _peak(b), (name, i)
        np.testing.assert_allclose(stack.final_state[i], alone.final_state, rtol=0,
                                   atol=ROW * _peak(alone.final_state))
        # the rear tire meets the road L / v later: the hand-shifted road
        np.testing.assert_allclose(stack.output("road_rear_elevation")[i], _road(V * t - L), rtol=0, atol=1e-15)
        # independent: the steady heave of the closed form
        exact = A * np.imag(_heave_closed(omega, L, V) * np.exp(1j * omega * t))
        assert np.max(np.abs(stack.output("heave")[i][late] - exact[late])) <= FOH * A, i
    # the wheelbases matter: the rows differ (the design-0 road would give the same input to all)
    assert np.max(np.abs(stack.output("heave")[0] - stack.output("heave")[2])) > 0.1 * A


def test_stack_inputs_per_design_and_the_shared_case():
    designs = _designs("modal")
    t = np.linspace(0.0, 1.0, 1001)
    resp = ss.simulate(ss.stack(designs), _road, speed=V, t=t)
    names, values = resp.input_signals
    assert values.shape == (len(names), 3, t.size)
    for i, L in enumerate(WHEELBASES):
        np.testing.assert_allclose(values[names.index("road_rear"), i], _road(V * t - L), rtol=0, atol=1e-15)
    shared = ss.simulate(ss.stack([designs[0], designs[0]]), _road, speed=V, t=t)
    assert shared.input_signals[1].shape == (len(names), t.size)


def test_sweep_over_wheelbase_does_not_depend_on_the_batch_size():
    t = np.linspace(0.0, 3.0, 3001)

    def heave_rms(resp):
        return np.sqrt(np.mean(np.atleast_2d(resp.output("heave")) ** 2, axis=-1))

    runs = [ss.sweep(lambda wheelbase: _car(wheelbase, 10.0).modal(), {"wheelbase": list(WHEELBASES)},
                     road=_road, speed=V, t=t, metrics={"heave_rms": heave_rms}, batch_size=size, progress=False)
            for size in (1, 3)]
    one, three = (np.asarray(r["heave_rms"]) for r in runs)
    np.testing.assert_allclose(three, one, rtol=ROW, atol=0)
    assert np.ptp(one) > 0.05 * np.max(one)  # the designs do differ


# ------------------------------------------------------------------ stream
def test_each_row_of_a_streamed_stack_is_its_design_alone():
    designs = _designs("modal")
    dt, n = 1e-3, 3000
    s = V * dt * np.arange(n)
    chunks = [np.vstack([_road(s), _road(s - 1.2)])[:, k:k + 700] for k in range(0, n, 700)]
    stacked = np.concatenate([c.values for c in ss.stream(ss.stack(designs), chunks, dt=dt, outputs=["heave"])],
                             axis=-1)
    assert stacked.shape == (3, 1, n)
    for i, design in enumerate(designs):
        alone = np.concatenate([c.values for c in ss.stream(design, chunks, dt=dt, outputs=["heave"])], axis=-1)
        assert np.max(np.abs(stacked[i] - alone)) <= ROW * _peak(alone), i


# ------------------------------------------------------------------ frequency domain
@pytest.mark.parametrize("kind", ["modal", "system"])
def test_transmissibility_of_a_stack_uses_each_designs_reference_speed(kind):
    designs = _designs(kind)
    f = np.array([0.3, 1.0, 2.5, 4.0])
    h = ss.transmissibility(ss.stack(designs), f, "heave", "road")
    assert h.shape == (3, f.size)
    for i, (design, L, v) in enumerate(zip(designs, WHEELBASES, REFERENCE_SPEEDS)):
        alone = ss.transmissibility(design, f, "heave", "road")
        np.testing.assert_allclose(h[i], alone, rtol=ROW, atol=0)
        np.testing.assert_allclose(h[i], _heave_closed(2 * np.pi * f, L, v), rtol=CLOSED, atol=0)
    # a speed given is every design's
    h10 = ss.transmissibility(ss.stack(designs), f, "heave", "road", speed=10.0)
    for i, L in enumerate(WHEELBASES):
        np.testing.assert_allclose(h10[i], _heave_closed(2 * np.pi * f, L, 10.0), rtol=CLOSED, atol=0)


def test_a_stack_design_without_reference_speed_is_named():
    systems = _designs("system")
    stack = ss.stack([systems[0], systems[1].replace(reference_speed=None)])
    with pytest.raises(InvalidParameterError, match="speed="):
        ss.transmissibility(stack, 1.0, "heave", "road")
    # with a speed given, no reference speed is needed
    assert ss.transmissibility(stack, 1.0, "heave", "road", speed=5.0).shape == (2,)


def test_each_row_of_a_stack_spectral_response_is_its_design_alone_and_the_closed_form():
    designs = _designs("modal")
    road = ss.ISO8608Road("C")
    stack = ss.spectral_response(ss.stack(designs), road, speed=V, outputs=["heave", "pitch"])
    for i, (design, L) in enumerate(zip(designs, WHEELBASES)):
        alone = ss.spectral_response(design, road, speed=V, outputs=["heave", "pitch"])
        # the stack's frequencies are graded around every design's resonances (issue 17, class 5):
        # its row's PSD is the design's alone on the same frequencies, its rms the design's alone
        at_f = ss.spectral_response(design, road, speed=V, outputs=["heave", "pitch"], f=stack.f)
        for name in ("heave", "pitch"):
            np.testing.assert_allclose(stack.psd(name)[1][i], at_f.psd(name)[1], rtol=ROW, atol=0)
            np.testing.assert_allclose(stack.rms(name)[i], alone.rms(name), rtol=ROW, atol=0)
        hz = stack.frequency
        exact = np.abs(_heave_closed(2 * np.pi * hz, L, V)) ** 2 * stack.road_psd
        # at the wheelbase filter's zeros 1 + exp(-j w L / v) is a cancellation: bound relative to the peak
        np.testing.assert_allclose(stack.psd("heave")[1][i], exact, rtol=CLOSED, atol=CLOSED * np.max(exact))


# ------------------------------------------------------------------ the response, built whole
def test_simulation_response_is_built_with_its_context():
    design = _designs("modal")[0]
    t = np.linspace(0.0, 0.5, 501)
    resp = ss.simulate(design, _road, speed="10 m/s", t=t, method="lsim")
    assert resp.model is design and resp.method == "lsim" and resp.dt == pytest.approx(1e-3, rel=1e-12)
    assert resp.speed == 10.0 and resp.n_designs is None and resp.distance.shape == t.shape
    assert resp.final_state.shape == (4,) and resp.states.shape == (4, t.size)
    units = dict(zip(resp.output_labels, resp.output_units))
    assert units["heave"] == "m" and units["pitch"] == "rad" and units["road_rear_elevation"] == "m"
    # the squeeze happens in the constructor: batched arrays in, one model's shapes out
    y = np.arange(2 * 3 * 4, dtype=float).reshape(2, 3, 4)
    one = ss.SimulationResponse(np.arange(4.0), y[:1], single=True, output_labels=["a", "b", "c"], issiso=False)
    many = ss.SimulationResponse(np.arange(4.0), y, single=False, output_labels=["a", "b", "c"], issiso=False)
    assert one.output("b").shape == (4,) and one.n_designs is None
    assert many.output("b").shape == (2, 4) and many.n_designs == 2
    np.testing.assert_array_equal(many.output("b")[1], y[1, 1])


def test_to_pandas_and_to_xarray_of_a_stack_and_of_one_model():
    designs = _designs("modal")
    t = np.linspace(0.0, 0.2, 201)
    stack = ss.simulate(ss.stack(designs), _road, speed=V, t=t, outputs=["heave", "pitch"])
    frame = stack.to_pandas()
    assert isinstance(frame, pd.DataFrame) and len(frame) == 3 * t.size
    assert list(frame.columns[:2]) == ["design", "time"]
    np.testing.assert_array_equal(frame[frame.design == 2]["pitch"].to_numpy(), stack.output("pitch")[2])
    arr = stack.to_xarray()
    assert isinstance(arr, xr.DataArray) and arr.dims == ("design", "time", "output")
    assert arr.attrs["units"]["pitch"] == "rad" and list(arr["unit"].values[:2]) == ["m", "rad"]
    np.testing.assert_array_equal(arr.sel(design=1, output="heave").values, stack.output("heave")[1])
    one = ss.simulate(designs[0], _road, speed=V, t=t, outputs=["heave"])
    assert one.to_xarray().dims == ("time", "output")
    np.testing.assert_array_equal(one.to_pandas()["heave"].to_numpy(), one.output("heave"))
