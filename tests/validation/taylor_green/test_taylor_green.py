"""Taylor-Green vortex, Re = 100 (VALIDATION.md section 5): the kinetic-energy decay rate
from a log-linear fit of E_k(t) over 0 < t <= 1 within 5 % of 16 pi^2 nu / L^2 at
nx = 50 (nx = 100 to t = 2 in the slow test and scripts/validate.py). The case starts
from the velocity field alone at the default scheme with particle shifting,
artificial viscosity off (its header gives the reason and the measured errors). The
u_max amplitude error is printed (not asserted)."""

import pytest
from validation_bench import assert_checks, run_taylor_green


def test_energy_decay_rate_nx50():
    res = run_taylor_green(nx=50, end=1.0)
    print(res.summary())
    assert_checks(res)


@pytest.mark.slow
def test_energy_decay_rate_nx100():
    res = run_taylor_green(nx=100, end=2.0)
    print(res.summary())
    assert_checks(res)
