"""Models pickle and deep-copy (multiprocessing, Dask and copy.deepcopy need it)."""

import copy
import pickle

import control as ct
import numpy as np
import pytest

import suspension_ss as ss


def _same_frf(a, b):
    w = np.logspace(-1, 3, 40)
    np.testing.assert_array_equal(ct.frequency_response(a, w).frdata, ct.frequency_response(b, w).frdata)


@pytest.mark.parametrize("clone", [lambda o: pickle.loads(pickle.dumps(o)), copy.deepcopy], ids=["pickle", "deepcopy"])
def test_models_round_trip(clone):
    car = ss.QuarterCar.mini_baja()
    model = car.modal()
    _ = model.modal_inputs  # fill the cache first: it must not break pickling
    for original, restored in ((car.system(), clone(car.system())), (model, clone(model))):
        _same_frf(original.state_space(), restored.state_space())
    restored_car = clone(car)
    assert restored_car == car
    restored_model = clone(model)
    np.testing.assert_array_equal(restored_model.modal_inputs["road"].gain, model.modal_inputs["road"].gain)
    half = ss.HalfCar(200, 150, 1.2, 1.0, 10e3, 12e3, 500, 600)
    assert clone(half).system().road_names == ("road_front", "road_rear")


def test_simulation_response_round_trips():
    model = ss.QuarterCar.mini_baja().modal()
    resp = ss.simulate(model, ss.paper_road(), speed="10 mph", t=np.linspace(0, 1, 1001))
    restored = pickle.loads(pickle.dumps(resp))
    np.testing.assert_array_equal(restored.outputs, resp.outputs)
    assert list(restored.output_labels) == list(resp.output_labels)
