"""Hydrostatic tank, 2D and 3D (VALIDATION.md section 3): after gravity is ramped in over
1.0, the point-probe pressure at depths 0.45 and 0.75, averaged over the settled window
t in (2, 3], is within 2 % of rho0 g d; mass is conserved to round-off; no particle leaves
the tank; the fluid rests on the floor with a wall gap of at most 0.6 dx (issue 11,
validation 7). Each with mDBC and with dynamic-particle walls. The fine runs (2D
dx = 0.02, 45 layers; 3D dx = 0.025, 36 layers) are the full resolution."""

import pytest
from validation_bench import assert_checks, run_hydrostatic

METHODS = ("mdbc", "dynamic_particles")


@pytest.fixture(
    scope="module",
    params=[pytest.param((dim, m), id=f"{dim}d-{m}") for dim in (2, 3) for m in METHODS],
)
def result(request):
    dim, method = request.param
    res = run_hydrostatic(dim=dim, boundary=method)
    print(res.summary())
    return res


def test_pressure_at_two_depths(result):
    assert_checks(result, "p_")


def test_mass_conserved(result):
    assert_checks(result, "mass")


def test_no_particle_outside_tank(result):
    assert_checks(result, "particles outside")


def test_fluid_rests_on_the_floor(result):
    assert_checks(result, "wall gap")


@pytest.mark.slow
@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize(("dim", "spacing"), [(2, 0.02), (3, 0.025)], ids=["2d", "3d"])
def test_hydrostatic_fine(dim, spacing, method):
    res = run_hydrostatic(dim=dim, spacing=spacing, boundary=method)
    print(res.summary())
    assert_checks(res)
