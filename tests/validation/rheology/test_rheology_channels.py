"""Non-Newtonian and temperature-dependent viscosity (issue 12, validations 6-8;
tests/validation/rheology_bench.py): a power-law fluid (n = 0.5 and 1.5) and a
Bingham fluid in a body-force-driven channel, and Couette flow between plates at two
temperatures with Arrhenius viscosity. The n = 1.5 check runs at 40 particles across:
at 20 the smoothed shear rate near the centre line, where the viscosity of a
shear-thickening fluid vanishes, leaves the profile 4.6 % of u_max fast (2.3 % at 40)."""

import pytest
from rheology_bench import run_arrhenius_couette, run_bingham, run_power_law


def _assert(result):
    print(result.summary())
    for check in result.checks:
        assert check.passed, check.message


@pytest.mark.parametrize(("index", "across"), [(0.5, 20), (1.5, 40)])
def test_power_law_channel(index, across):
    _assert(run_power_law(index, across))


@pytest.mark.xfail(
    strict=True,
    reason="measured at 20 across (t = 0.5 s): plug velocity 3.1 % fast (tolerance 3 %), and "
    "no row shears below 1 % of the wall's rate: the quintic kernel's support (3 h = 6 dx) "
    "is wider than the plug (y0 = 2 dx), so the SPH velocity gradient in the plug sees the "
    "sheared layers (0.001-0.005 1/s against 0.073 at the wall). A plug several supports "
    "wide needs a larger yield stress, a larger regularisation and a viscous step 50-170 "
    "times below the Newtonian one (the plug's mu_p + tau_y m); see the issue 12 note",
)
def test_bingham_channel():
    _assert(run_bingham(20))


def test_arrhenius_couette():
    _assert(run_arrhenius_couette(20))


@pytest.mark.slow
@pytest.mark.parametrize(("index", "across"), [(0.5, 40), (1.5, 80)])
def test_power_law_channel_fine(index, across):
    _assert(run_power_law(index, across))


@pytest.mark.slow
def test_arrhenius_couette_fine():
    _assert(run_arrhenius_couette(40))
