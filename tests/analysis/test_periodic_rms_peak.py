"""Every time response has rms(name) and peak(name) (issue 18 item 7): the periodic steady state too."""

import numpy as np
import pytest

import suspension_ss as ss


def test_periodic_steady_state_rms_and_peak_against_the_transmissibility():
    model = ss.QuarterCar.mini_baja().modal()
    amplitude, wavelength, speed = 0.01, 4.0, 10.0  # 2.5 Hz at the tire
    f = speed / wavelength
    period = 1.0 / f
    t = np.linspace(0.0, 4 * period, 4001)  # four whole periods
    resp = ss.periodic_response(model, ss.roads.SineWave(amplitude, wavelength), wavelength, t, n_max=3,
                                speed=speed)
    gain = abs(complex(np.asarray(ss.transmissibility(model, f, output="body")).ravel()[0]))
    # closed form of the steady state: body = gain A sin(w t + phi); its time-average r.m.s. over whole periods
    # is gain A / sqrt(2) (the trapezoidal rule is exact for a sampled sine over whole periods up to round-off),
    # and the largest sample lies within (1 - cos(pi dt / T_period)) of gain A (4000 samples over 4 periods)
    assert resp.rms("body") == pytest.approx(gain * amplitude / np.sqrt(2), rel=1e-9)
    value, when = resp.peak("body")
    assert abs(value) == pytest.approx(gain * amplitude, rel=1 - np.cos(np.pi / 1000) + 1e-9)
    assert resp.peak("body").magnitude == abs(value) and t[0] <= when <= t[-1]
