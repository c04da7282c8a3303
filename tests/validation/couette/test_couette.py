"""Start-up Couette flow (upper plate at v0 = 2.5e-5 m/s from t = 0; Morris et al. 1997;
VALIDATION.md section 4): the x-averaged point-probe velocity at y = L/2 and L/4 within
2 % of v0 of the series solution at t = 0.0225, 0.045, 0.1125 and 0.5 s (20 particles
across the gap; 40 in the slow test and scripts/validate.py)."""

import pytest
from validation_bench import MORRIS_TIMES, assert_checks, run_couette


@pytest.fixture(scope="module")
def result():
    res = run_couette(n=20)
    print(res.summary())
    return res


@pytest.mark.parametrize("t", MORRIS_TIMES)
def test_velocity_against_series(result, t):
    assert_checks(result, "u(", contains=f"at t = {t:g}")


@pytest.mark.slow
def test_couette_40_particles():
    res = run_couette(n=40)
    print(res.summary())
    assert_checks(res)
