"""The fused integrator kernels against the scheme's equations written in numpy
(solver/integrator.py): the same bits, not only the same values to round-off."""

import numpy as np

from sphcli.solver import integrator as integ


def _arrays(seed: int = 11):
    rng = np.random.default_rng(seed)
    return [rng.normal(size=(500, 3)) for _ in range(3)]


def test_leapfrog_first_half():
    x, v, acc = _arrays()
    dt = 1.3e-3
    v_ref = v + 0.5 * dt * acc
    x_ref = x + dt * v_ref
    integ.kick_drift(x, v, acc, 0.5 * dt, dt)
    np.testing.assert_array_equal(v, v_ref)
    np.testing.assert_array_equal(x, x_ref)


def test_midpoint_predictor_and_corrector():
    x0, v0, acc = _arrays()
    dt = 7.0e-4
    x, v = x0.copy(), v0.copy()
    integ.predict_midpoint(x, v, acc, v0, 0.5 * dt)
    np.testing.assert_array_equal(v, v0 + 0.5 * dt * acc)
    np.testing.assert_array_equal(x, x0 + 0.5 * dt * v0)
    vh = v0 + 0.5 * dt * acc
    xh = x0 + 0.5 * dt * vh
    integ.correct_midpoint(x, v, acc, x0, v0, 0.5 * dt)
    np.testing.assert_array_equal(x, 2.0 * xh - x0)
    np.testing.assert_array_equal(v, 2.0 * vh - v0)


def test_integrated_field_kicks():
    y0, rate, half = (a[:, 0].copy() for a in _arrays(13))
    dt = 2.0e-3
    y = y0.copy()
    integ.correct_midpoint_field(y, y0, rate, 0.5 * dt)
    np.testing.assert_array_equal(y, 2.0 * (y0 + 0.5 * dt * rate) - y0)
    integ.kick_from(y, half, rate, 0.5 * dt)
    np.testing.assert_array_equal(y, half + 0.5 * dt * rate)
