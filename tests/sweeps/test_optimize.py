"""ss.optimize: converges to the grid's best cell within the grid spacing; constraints hold; errors."""

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError, ParameterTypeError, UnitError
from suspension_ss.sweeps import ModalRatioWarning, SweepError, optimize, sweep

BOUNDS = {"suspension_damping": (200.0, 3000.0), "suspension_stiffness": (6e3, 20e3)}
LIMIT = 5e-3  # r.m.s. travel (m): active, it rules out the softest dampers


def _best_feasible_cell(ds, objective, constraint, limit):
    ok = ds[constraint] <= limit
    masked = ds[objective].where(ok)
    cell = masked.argmin(...)
    return {k: float(ds[k][v]) for k, v in cell.items()}, float(masked.min())


@pytest.fixture(scope="module")
def spectral_grid(base, road):
    return sweep(base.replace, {"suspension_damping": np.linspace(200.0, 3000.0, 15),
                                "suspension_stiffness": np.linspace(6e3, 20e3, 15)},
                 road=road, speed=10.0, metrics=["a_w", "travel_rms"], domain="spectral", progress=False)


@pytest.mark.parametrize("optimizer", ["SLSQP", "COBYLA", pytest.param("differential_evolution",
                                                                        marks=pytest.mark.slow)])
def test_converges_to_the_best_grid_cell_and_meets_the_constraint(spectral_grid, base, road, optimizer):
    best, best_value = _best_feasible_cell(spectral_grid, "a_w", "travel_rms", LIMIT)
    options = {"maxiter": 15, "popsize": 6} if optimizer == "differential_evolution" else None
    res = optimize(base.replace, BOUNDS, objective="a_w", constraints={"travel_rms": LIMIT}, road=road,
                   speed=10.0, domain="spectral", optimizer=optimizer, options=options)
    assert res.success and res.feasible, res.message
    for name, (lo, hi) in BOUNDS.items():
        spacing = (hi - lo) / 14
        assert abs(res.parameters[name] - best[name]) <= spacing, (name, res.parameters, best)
    assert res.metrics["travel_rms"] <= LIMIT * (1 + 1e-6)
    assert res.value <= best_value  # the continuous optimum is at least as good as the best feasible cell
    assert res.constraints == {"travel_rms": (None, LIMIT)}
    assert res.history.sizes["evaluation"] == res.n_evaluations
    assert res.history["feasible"].dtype == bool


def test_time_method_matches_its_grid(base, road, t):
    cs = np.linspace(200.0, 2000.0, 13)
    grid = sweep(base.replace, {"suspension_damping": cs}, road=road, speed=10.0, t=t,
                 metrics=["a_w", "travel_peak"], progress=False)
    limit = "2 cm"  # a quantity, converted to the metric's unit (m)
    best, best_value = _best_feasible_cell(grid, "a_w", "travel_peak", 0.02)
    res = optimize(base.replace, {"suspension_damping": (200.0, 2000.0)}, objective="a_w",
                   constraints={"travel_peak": limit}, road=road, speed=10.0, t=t)
    assert res.success
    assert abs(res.parameters["suspension_damping"] - best["suspension_damping"]) <= cs[1] - cs[0]
    assert res.metrics["travel_peak"] <= 0.02 * (1 + 1e-6) and res.value <= best_value
    # the optimum equals its design simulated alone
    car = base.replace(suspension_damping=res.parameters["suspension_damping"])
    alone = ss.iso2631.evaluate(ss.simulate(car.system(), road, speed=10.0, t=t)).a_w
    assert res.value == pytest.approx(alone, rel=1e-12)
    kinds = set(res.history["kind"].values)
    assert kinds == {"point", "gradient"}


def test_bounds_with_units_give_quantities_to_the_builder(base, road, ureg):
    seen = []

    def build(suspension_damping):
        seen.append(suspension_damping)
        return base.replace(suspension_damping=suspension_damping)

    res = optimize(build, {"suspension_damping": ("1 lbf s/in", "15 lbf s/in")}, objective="a_w", road=road,
                   speed=10.0, domain="spectral")
    assert all(hasattr(v, "units") for v in seen)
    assert res.units == {"suspension_damping": f"{ureg('lbf s/in').units:~}"}
    assert res.parameters["suspension_damping"].m_as("lbf s/in") == pytest.approx(res.x[0])


def test_warns_when_the_optimum_modal_ratios_cannot_be_built(modal_car, road):
    def build(zeta_body):
        return modal_car.replace(zeta=(zeta_body, 0.15))

    with pytest.warns(ModalRatioWarning, match="cannot be built with the car's damper"):
        res = optimize(build, {"zeta_body": (0.2, 0.9)}, objective="travel_rms", road=road, speed=10.0,
                       domain="spectral")
    assert 0.3 < res.parameters["zeta_body"] < 0.9  # above the 0.25 or so the damper can give the body mode


def test_maximize(base, road):
    res = optimize(base.replace, {"suspension_damping": (200.0, 3000.0)}, objective="travel_rms", maximize=True,
                   road=road, speed=10.0, domain="spectral")
    assert res.parameters["suspension_damping"] == pytest.approx(200.0)


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(bounds={}), InvalidParameterError, "non-empty mapping"),
    (dict(bounds={"suspension_damping": (3000.0, 200.0)}), InvalidParameterError, "expected low < high"),
    (dict(bounds={"damping": (1.0, 2.0)}), InvalidParameterError, "'damping', which is not a parameter"),
    (dict(optimizer="annealing"), InvalidParameterError, "optimizer='annealing'"),
    (dict(optimizer="L-BFGS-B", constraints={"travel_rms": 0.01}), InvalidParameterError, "takes no constraints"),
    (dict(objective="comfort"), InvalidParameterError, "not a known metric"),
    (dict(constraints={"travel_rms": "3 kg"}), UnitError, "does not convert"),
    (dict(constraints=[("travel_rms", 0.01)]), ParameterTypeError, "expected a mapping"),
    (dict(x0={"suspension_damping": 5000.0}), InvalidParameterError, "within the bounds"),
])
def test_bad_inputs(base, road, kwargs, error, match):
    args = dict(bounds={"suspension_damping": (200.0, 3000.0)}, objective="a_w", road=road, speed=10.0,
                domain="spectral")
    args.update(kwargs)
    with pytest.raises(error, match=match):
        optimize(base.replace, args.pop("bounds"), **args)


def test_builder_failing_at_an_evaluated_point(flaky, road):
    with pytest.raises(SweepError, match="no damper that stiff") as info:
        optimize(flaky, {"suspension_damping": (200.0, 3000.0)}, objective="travel_rms", road=road, speed=10.0,
                 domain="spectral", x0={"suspension_damping": 1000.0})
    assert info.value.partial.sizes["evaluation"] >= 1


def test_failed_optimisation_partial_has_the_completed_mask(flaky, road):
    # fixed: SweepError.completed reads partial["completed"], which the optimisation history lacked (a raw KeyError)
    with pytest.raises(SweepError) as info:
        optimize(flaky, {"suspension_damping": (200.0, 3000.0)}, objective="travel_rms", road=road, speed=10.0,
                 domain="spectral", x0={"suspension_damping": 1000.0})
    err = info.value
    done = err.completed.values
    assert done.dtype == bool and done.shape == (err.partial.sizes["evaluation"],)
    damping = err.partial["suspension_damping"].values
    np.testing.assert_array_equal(done, damping <= 1500.0)  # the flaky builder fails above 1500 N s/m
    assert np.all(np.isfinite(err.partial["travel_rms"].values[done]))
