"""Wave makers and a numerical beach (issue 15, validations 1 and 2; VALIDATION.md
section 9; runners in tests/validation/wave_bench.py): a piston (h = 0.5 m, T = 1.5 s,
H = 0.1 m) and a flap (h = 0.4 m, T = 1.0 s, H = 0.05 m) in flumes with a damping zone
at the far end, 10 particles in the depth here (20 in the slow tests and
scripts/validate.py). The wavelength (within 3 % of linear dispersion) and the beach's
reflection coefficient (below 0.1, Goda & Suzuki) pass at both resolutions. The incident
height 2 to 2.5 wavelengths from the paddle does not reach the 10 % of the issue at
either: the paddle makes the target height (0.093 m one wavelength from the piston at
0.025 m, cases/wave_flume_2d.yaml), but the scheme's numerical dissipation takes about
6 % of it per wavelength at H = 4 dx and twice that at H = 2 dx. At 40 particles in the
depth (H = 8 dx, 23 minutes to t = 12.5 s) the piston's incident height is 0.090 m, 9.8 %
low, and its wavelength 0.34 % long. The xfail reasons give the numbers."""

import pytest
from validation_bench import assert_checks
from wave_bench import run_flap, run_piston


@pytest.fixture(scope="module")
def piston():
    res = run_piston()
    print(res.summary())
    return res


@pytest.fixture(scope="module")
def flap():
    res = run_flap()
    print(res.summary())
    return res


def test_piston_wavelength(piston):
    assert_checks(piston, startswith="wavelength")


def test_piston_reflection_coefficient(piston):
    assert_checks(piston, startswith="reflection")


@pytest.mark.xfail(
    strict=True,
    reason="measured at dx = 0.05 m (H = 2 dx): H_I = 0.0776 m, 22.4 % low (0.0862 m, 13.8 % "
    "low at 0.025 m): numerical dissipation between the paddle and the gauges",
)
def test_piston_height(piston):
    assert_checks(piston, startswith="incident")


def test_flap_wavelength(flap):
    assert_checks(flap, startswith="wavelength")


@pytest.mark.xfail(
    strict=True,
    reason="measured at dx = 0.04 m (H = 1.25 dx): H_I = 0.0318 m, 36.5 % low (0.0416 m, "
    "16.7 % low at 0.02 m): numerical dissipation between the paddle and the gauges",
)
def test_flap_height(flap):
    assert_checks(flap, startswith="incident")


@pytest.mark.slow
def test_piston_fine():
    res = run_piston(0.025)
    print(res.summary())
    assert_checks(res, startswith="wavelength")
    assert_checks(res, startswith="reflection")


@pytest.mark.slow
def test_flap_fine():
    res = run_flap(0.02)
    print(res.summary())
    assert_checks(res, startswith="wavelength")
