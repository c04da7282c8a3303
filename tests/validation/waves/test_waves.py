"""Wave makers and a numerical beach (issue 15, validations 1 and 2; VALIDATION.md
section 9; runners in tests/validation/wave_bench.py): a piston (h = 0.5 m, T = 1.5 s,
H = 0.1 m) and a flap (h = 0.4 m, T = 1.0 s, H = 0.05 m) in flumes with a damping zone
at the far end, and a forcing zone (the force attractor) making the piston's wave in a
periodic flume, 10 particles in the depth here (20 in the slow tests and
scripts/validate.py). The wavelength (within 3 % of linear dispersion) and the beach's
reflection coefficient (below 0.1, Goda & Suzuki) pass at both resolutions. The incident
height 2 to 2.5 wavelengths from the paddle does not reach the 10 % of the issue at
either: the paddle makes the target height (0.093 m one wavelength from the piston at
0.025 m, cases/wave_flume_2d.yaml), but the scheme's numerical dissipation takes about
6 % of it per wavelength at H = 4 dx and twice that at H = 2 dx. At 40 particles in the
depth (H = 8 dx, 23 minutes to t = 12.5 s) the piston's incident height is 0.090 m, 9.8 %
low, and its wavelength 0.34 % long. Goring's solitary wave (H/h = 0.2) keeps its
celerity within 3 % of sqrt(g (h + H)) and its crest within 10 % of H at both
resolutions; a focused group (A = 0.05 m) peaks on time at both, at x_f and within
15 % of A only at 0.025 m. The xfail reasons give the numbers."""

import pytest
from validation_bench import assert_checks
from wave_bench import run_flap, run_focused, run_forcing, run_piston, run_solitary


def _ran(runner):
    """The runner's result, its summary printed (shown with pytest -s or on failure)."""
    res = runner()
    print(res.summary())
    return res


@pytest.fixture(scope="module")
def piston():
    return _ran(run_piston)


@pytest.fixture(scope="module")
def forcing():
    return _ran(run_forcing)


@pytest.fixture(scope="module")
def flap():
    return _ran(run_flap)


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


def test_forcing_zone_wavelength(forcing):
    assert_checks(forcing, startswith="wavelength")


def test_forcing_zone_leaves_no_reflection(forcing):
    assert_checks(forcing, startswith="reflection")


@pytest.mark.xfail(
    strict=True,
    reason="measured at dx = 0.05 m (H = 2 dx): H_I = 0.0849 m, 15.1 % low (the piston's "
    "22.4 % at the same spacing): numerical dissipation between the zone and the gauges",
)
def test_forcing_zone_height(forcing):
    assert_checks(forcing, startswith="incident")


# Goring's solitary wave (h = 0.5 m, H = 0.1 m, waves/solitary_flume.yaml) and a focused
# JONSWAP group (h = 0.5 m, T_p = 1.3 s, A = 0.05 m at x_f = 5 m, t_f = 10 s,
# waves/focused_flume.yaml): runners run_solitary and run_focused in wave_bench.py.


@pytest.fixture(scope="module")
def solitary():
    return _ran(run_solitary)


@pytest.fixture(scope="module")
def focused():
    return _ran(run_focused)


def test_solitary_celerity(solitary):
    assert_checks(solitary, startswith="celerity")


def test_solitary_height(solitary):
    assert_checks(solitary, startswith="crest height")


def test_focused_crest_time(focused):
    assert_checks(focused, startswith="time of the largest crest")


@pytest.mark.xfail(
    strict=True,
    reason="measured at dx = 0.05 m (A = 1 dx): the largest crest is at g0, 1 m before x_f "
    "(crests 0.0368, 0.0359, 0.0343, 0.0324, 0.0304 m at 4-6 m; linear 0.0420, 0.0474, "
    "0.05, 0.0474, 0.0420 m): numerical dissipation lowers them faster than the group "
    "focuses",
)
def test_focused_place(focused):
    assert_checks(focused, startswith="place of the largest crest")


@pytest.mark.xfail(
    strict=True,
    reason="measured at dx = 0.05 m (A = 1 dx): crest 0.0343 m at x_f, 31.4 % low, trough "
    "-0.0247 m (linear -0.0398 m): numerical dissipation between the paddle and the focus",
)
def test_focused_crest_height(focused):
    assert_checks(focused, startswith="crest height")


@pytest.mark.slow
def test_focused_fine():
    """At dx = 0.025 m (A = 2 dx, 153 s at 1 thread) the largest crest is at x_f, at
    9.959 s, and 0.0426 m (14.7 % low)."""
    res = run_focused(0.025)
    print(res.summary())
    assert_checks(res)


@pytest.mark.slow
def test_solitary_fine():
    """At dx = 0.025 m (H = 4 dx, 98 s at 1 thread): c 0.58 % below sqrt(g (h + H)),
    the crest 1.1 % high at the first gauge."""
    res = run_solitary(0.025)
    print(res.summary())
    assert_checks(res)
