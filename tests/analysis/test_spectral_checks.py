"""spectral_response: undamped modes, wheelbase, delays, grids and outputs checked.

Moved verbatim from tests/test_probe_analysis.py (issue 16: tests laid out like the package)."""

from __future__ import annotations

import re

import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.errors import InvalidParameterError
from suspension_ss.models.mechanical import Output

MS, MU, KS, KT, CS = 300.0, 40.0, 20000.0, 200000.0, 1500.0


V = 10.0


ROAD = ss.ISO8608Road("C")


def _car():
    return ss.QuarterCar(MS, MU, KS, KT, CS)


def _quarter_car_frequencies_hz():
    """Undamped natural frequencies (Hz): roots of ``ms mu w^4 - (ks mu + (ks + kt) ms) w^2 + ks kt = 0``."""
    a, b, c = MS * MU, -(KS * MU + (KS + KT) * MS), KS * KT
    w2 = np.sort(np.roots([a, b, c]).real)
    return np.sqrt(w2) / (2 * np.pi)


def _half_car():
    return ss.HalfCar(600, 800, 1.2, 1.4, 20000, 22000, 1500, 1500, 40, 40, 200000, 200000)


# ------------------------------------------------------------ 1. undamped resonance in the band

def test_undamped_mode_in_the_band_is_refused_not_sampled():
    # before: a finite RMS that depended on n_points (0.036 at 51 points, 0.136 at 1001)
    f_body, _ = _quarter_car_frequencies_hz()
    with pytest.raises(InvalidParameterError, match=r"mode 1 \(zero modal damping\).*inside the band.*add damping") \
            as info:
        ss.spectral_response(_car().modal(zeta=0.0), ROAD, speed=V, n_points=51).rms("body")
    f_n = float(re.search(r"f_n=([0-9.e+-]+) Hz", str(info.value)).group(1))
    assert f_n == pytest.approx(f_body, rel=1e-5)  # the message prints 6 digits
    # the band quoted is v n_min .. v n_max
    assert f"{V * 0.011:g}..{V * 2.83:g} Hz" in str(info.value)


def test_undamped_physical_system_and_stack_design_are_refused():
    undamped = ss.QuarterCar(MS, MU, KS, KT, 0.0).system()
    with pytest.raises(InvalidParameterError, match=r"undamped mode .*f_n=.*add damping"):
        ss.spectral_response(undamped, ROAD, speed=V)
    stack = ss.stack([_car().modal(zeta=0.1), _car().modal(zeta=0.0)])
    with pytest.raises(InvalidParameterError, match=r"mode 1 \(zero modal damping\) of design 1 "):
        ss.spectral_response(stack, ROAD, speed=V)


def test_undamped_mode_outside_the_f_grid_is_accepted():
    # both modes undamped, f = 0.2..1.2 Hz stops below the body mode (1.238 Hz): bounded
    f_body, _ = _quarter_car_frequencies_hz()
    assert f_body > 1.2
    res = ss.spectral_response(_car().modal(zeta=0.0), ROAD, speed=V, f=np.geomspace(0.2, 1.2, 9))
    assert np.isfinite(res.rms("body"))


def test_undamped_mode_the_road_does_not_excite_is_accepted():
    # dof "b" is an undamped 2 Hz oscillator on its own, not connected to the road or to "a":
    # the road cannot excite it, so the response is that of "a" alone and "b" stays at rest.
    ma, mb, kt, ct = 50.0, 10.0, 2e4, 500.0
    kb = mb * (2 * np.pi * 2.0) ** 2
    road_input = {"road": {"stiffness": {"a": kt}, "damping": {"a": ct}}}
    both = ss.MechanicalSystem(np.diag([ma, mb]), np.diag([kt, kb]), np.diag([ct, 0.0]), dof_names=["a", "b"],
                               road_inputs=road_input,
                               outputs={"xa": Output(displacement={"a": 1.0}), "xb": Output(displacement={"b": 1.0})})
    alone = ss.MechanicalSystem(np.diag([ma]), np.diag([kt]), np.diag([ct]), dof_names=["a"], road_inputs=road_input,
                                outputs={"xa": Output(displacement={"a": 1.0})})
    for model in (both, both.modal()):
        res = ss.spectral_response(model, ROAD, speed=V)
        assert res.rms("xb") == 0.0
        assert res.rms("xa") == pytest.approx(ss.spectral_response(alone, ROAD, speed=V).rms("xa"), rel=1e-12)


# ------------------------------------------------------------ 2. wheelbase and delays

def test_negative_wheelbase_or_delay_is_refused():
    model = _half_car().modal()
    with pytest.raises(InvalidParameterError, match=r"wheelbase=-2\.6: expected a distance >= 0"):
        ss.spectral_response(model, ROAD, speed=V, wheelbase=-2.6)
    with pytest.raises(InvalidParameterError, match=r"delays\['road_rear'\]=-2\.6: .* must be >= 0"):
        ss.spectral_response(model, ROAD, speed=V, delays={"road_front": 0, "road_rear": -2.6})
    with pytest.raises(InvalidParameterError, match=r"delays\['road_rear'\]=.*must be >= 0"):
        ss.spectral_response(ss.stack([model, model]), ROAD, speed=V,
                             delays={"road_front": 0.0, "road_rear": np.array([2.6, -1.0])})


def test_nan_wheelbase_names_wheelbase():
    # before: "delays['road_rear']=nan"
    with pytest.raises(InvalidParameterError, match=r"^wheelbase=nan"):
        ss.spectral_response(_half_car().modal(), ROAD, speed=V, wheelbase=float("nan"))


# ------------------------------------------------------------ 3, 4. f with n_points, repeated outputs

def test_f_and_n_points_together_are_refused():
    with pytest.raises(InvalidParameterError, match=r"f and n_points=7 were both given"):
        ss.spectral_response(_car().modal(), ROAD, speed=V, f=np.linspace(1, 10, 10), n_points=7)


def test_repeated_outputs_are_refused():
    with pytest.raises(InvalidParameterError, match=r"\['body'\] given more than once"):
        ss.spectral_response(_car().modal(), ROAD, speed=V, outputs=["body", "body"])
