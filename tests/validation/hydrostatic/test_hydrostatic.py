"""Hydrostatic tank, 2D and 3D (VALIDATION.md section 3): after gravity is ramped in over
1.0, the point-probe pressure at depths 0.45 and 0.75, averaged over the settled window
t in (2, 3], is within 2 % of rho0 g d; mass is conserved to round-off; no particle leaves
the tank. The fine runs (2D dx = 0.02, 45 layers; 3D dx = 0.025, 36 layers) are the full
resolution."""

import pytest
from validation_bench import assert_checks, run_hydrostatic


@pytest.fixture(scope="module", params=[2, 3], ids=["2d", "3d"])
def result(request):
    res = run_hydrostatic(dim=request.param)
    print(res.summary())
    return res


def test_pressure_at_two_depths(result):
    assert_checks(result, "p_")


def test_mass_conserved(result):
    assert_checks(result, "mass")


def test_no_particle_outside_tank(result):
    assert_checks(result, "particles outside")


@pytest.mark.slow
@pytest.mark.parametrize(("dim", "spacing"), [(2, 0.02), (3, 0.025)], ids=["2d", "3d"])
def test_hydrostatic_fine(dim, spacing):
    res = run_hydrostatic(dim=dim, spacing=spacing)
    print(res.summary())
    assert_checks(res)
