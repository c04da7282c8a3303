"""Non-Newtonian and temperature-dependent viscosity (issue 12, validations 6-8;
tests/validation/rheology_bench.py): a power-law fluid (n = 0.5 and 1.5) and a
Bingham fluid in a body-force-driven channel, and Couette flow between plates at two
temperatures with Arrhenius viscosity, at 20 particles across (40 in the slow tests),
Wendland C2 at h = 1.5 dx with the default (Morris) viscous term (the cases' headers).

The Bingham plug's half-width is a strict xfail. The SPH shear rate is a kernel sum,
so it is smeared across the yield surface into the plug: at 20 across (y0 = 2 dx) the
rows below 1 % of the wall's shear rate span 0.5 dx (75 % short of y0; tolerance one
spacing, 50 %), at 40 (y0 = 4 dx) 1.5 dx (62.5 % short; tolerance 25 %). The
regularisation alone puts the 1 % point 0.095 y0 inside y0 (the case's header). With
Cleary's term and the quintic spline at h = 2 dx (support 6 dx) no row was below 1 % at
20 across and the half-width read 88 % short at 40."""

import pytest
from rheology_bench import run_arrhenius_couette, run_bingham, run_power_law
from validation_bench import assert_checks


def _assert(result):
    print(result.summary())
    for check in result.checks:
        assert check.passed, check.message


@pytest.mark.parametrize(("index", "across"), [(0.5, 20), (1.5, 20)])
def test_power_law_channel(index, across):
    _assert(run_power_law(index, across))


@pytest.fixture(scope="module")
def bingham():
    return run_bingham(20)


def test_bingham_plug_velocity(bingham):
    assert_checks(bingham, "plug velocity")


@pytest.mark.xfail(
    strict=True,
    reason="the SPH shear rate is smeared across the yield surface: the rows below 1 % of"
    " the wall's span 0.5 dx at 20 across (y0 = 2 dx; 75 % short, tolerance 50 %) and"
    " 1.5 dx at 40 (62.5 % short, tolerance 25 %); see the module docstring",
)
def test_bingham_plug_half_width(bingham):
    assert_checks(bingham, "plug half-width")


def test_arrhenius_couette():
    _assert(run_arrhenius_couette(20))


@pytest.mark.slow
@pytest.mark.parametrize(("index", "across"), [(0.5, 40), (1.5, 40)])
def test_power_law_channel_fine(index, across):
    _assert(run_power_law(index, across))


@pytest.mark.slow
def test_arrhenius_couette_fine():
    _assert(run_arrhenius_couette(40))
