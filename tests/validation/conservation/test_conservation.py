"""Conservation in a wall-free periodic box with random velocities: total momentum after
100 steps equal to its initial value within 1e-12 of sum |m v| (both integrators), and the
total mass exactly constant."""

import pytest
from validation_bench import assert_checks, run_conservation


@pytest.fixture(scope="module", params=["symplectic", "predictor_corrector"])
def result(request):
    res = run_conservation(integrator=request.param, steps=100)
    print(res.summary())
    return res


def test_momentum_conserved(result):
    assert_checks(result, "|P(t)")


def test_mass_exactly_constant(result):
    assert_checks(result, "total mass")
