"""Wave makers and a numerical beach (issue 15, validations 1 and 2; VALIDATION.md
section 9; runners in tests/validation/wave_bench.py): a piston (h = 0.5 m, T = 1.5 s,
H = 0.1 m) and a flap (h = 0.4 m, T = 1.0 s, H = 0.05 m) in flumes with a damping zone
at the far end, and a forcing zone (the force attractor) making the piston's wave in a
periodic flume, 10 particles in the depth here (20 in the slow tests and
scripts/validate.py). The wavelength (within 3 % of linear dispersion) and the beach's
reflection coefficient (below 0.1, Goda & Suzuki) pass at both resolutions. The flumes
run with the artificial viscosity off (the piston's header: at the default alpha = 0.01
it takes up to a tenth of the height by the gauges). The incident height 2 to 2.5
wavelengths from the paddle is then within the issue's 10 % at 20 particles in the
depth (piston -6.7 %, flap -9.2 %; tests/validation/wave_bench.py in
scripts/validate.py and the slow tests) and for the forcing zone at 10 (-7.0 %), but
not for the paddles at 10 (piston -12.6 % at H = 2 dx, flap -18.3 % at H = 1.25 dx):
the paddle makes the target height (cases/wave_flume_2d.yaml), and the scheme's
remaining numerical dissipation takes more of it the fewer particles carry the wave.
Along the piston's flume the crest-to-trough height is 0.100 m at 1-2 m from the
paddle at both spacings and falls by 2.3 % per metre beyond at 0.05 m, 0.6 % at 0.025 m
(second order in the spacing). No lever of the scheme closes it at 0.05 m (session 14,
H_I against -12.6 %): shifting off -15.1 %, shifting 12 -12.1 %, density diffusion
0.02 -14.9 % and 0.2 -13.2 %, the symplectic integrator -13.2 %, h = 1.5 dx -17.7 %
(its wavelength then 1.9 % long, within the 3 %).
A standing wave in a periodic tank (waves/standing_tank.yaml: one wavelength of the
piston's wave, A = 1 dx at 0.05 m, settled before the wave is imposed) measures the
scheme's dissipation of a free wave, with no paddle or beach: its period is within 0.8 %
of linear dispersion and its amplitude decays at 0.034 1/s (4.9 % a period; at 0.025 m,
0.3 % and 0.021 1/s). Measured with it (session 15, the same within about 15 % unless
said): with shifting off, on mDBC walls, at cfl 0.1, at c = 40 m/s, and at half or twice
the amplitude, so the loss is linear and is not the time step's, the walls' or
shifting's; at h = 2 dx it is 0.6 of it (from an unsettled start), as at dx = 0.025 m.
Against the still tank's, the wave's total energy (kinetic, potential and compression)
falls by 9-10 J/m of its 17 J/m over 8 periods on mDBC walls, with shifting on or off.
Without density diffusion the scheme is unstable here (the energy grows a hundredfold
within three periods, on either wall kind), and with less of it the wave loses more
(delta = 0.02: +10 %): the loss goes with the particle noise that the density diffusion
holds down. The flumes need not follow it lever by lever: with the cubic spline at 1.5
dx the standing wave decays more slowly (0.027 against 0.041 1/s, unsettled start) but
the piston's wave reads -26.5 % by the gauges.
Goring's solitary wave (H/h = 0.2) keeps its celerity within 3 % of sqrt(g (h + H))
and its crest within 10 % of H at both resolutions; a focused group (A = 0.05 m) peaks
on time at both, at x_f and within 15 % of A only at 0.025 m. The xfail reasons give
the numbers, measured at the default scheme (particle shifting on; session 13)."""

import pytest
from validation_bench import assert_checks
from wave_bench import (
    run_flap,
    run_focused,
    run_forcing,
    run_piston,
    run_solitary,
    run_standing,
)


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
    reason="measured at dx = 0.05 m (H = 2 dx): H_I = 0.0874 m, 12.6 % low (0.0933 m, 6.7 % "
    "low at 0.025 m): numerical dissipation between the paddle and the gauges",
)
def test_piston_height(piston):
    assert_checks(piston, startswith="incident")


def test_flap_wavelength(flap):
    assert_checks(flap, startswith="wavelength")


@pytest.mark.xfail(
    strict=True,
    reason="measured at dx = 0.04 m (H = 1.25 dx): H_I = 0.0408 m, 18.3 % low (0.0454 m, "
    "9.2 % low at 0.02 m): numerical dissipation between the paddle and the gauges",
)
def test_flap_height(flap):
    assert_checks(flap, startswith="incident")


@pytest.mark.slow
def test_piston_fine():
    """At dx = 0.025 m (H = 4 dx): the incident height 6.7 % low, the wavelength 1.5 %
    long, reflection 0.012."""
    res = run_piston(0.025)
    print(res.summary())
    assert_checks(res)


@pytest.mark.slow
def test_flap_fine():
    """At dx = 0.02 m (H = 2.5 dx): the incident height 9.2 % low, the wavelength 0.88 %
    long."""
    res = run_flap(0.02)
    print(res.summary())
    assert_checks(res)


def test_forcing_zone_wavelength(forcing):
    assert_checks(forcing, startswith="wavelength")


def test_forcing_zone_leaves_no_reflection(forcing):
    assert_checks(forcing, startswith="reflection")


def test_forcing_zone_height(forcing):
    assert_checks(forcing, startswith="incident")


def test_standing_wave_period():
    """One wavelength of the piston's wave standing in a periodic tank
    (waves/standing_tank.yaml): its period within 3 % of linear dispersion; the summary
    gives the decay rate of its amplitude, the scheme's own dissipation (the module
    docstring)."""
    res = _ran(run_standing)
    assert_checks(res)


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
    "(0.0377 m at x_f; linear 0.0420, 0.0474, 0.05, 0.0474, 0.0420 m at 4-6 m): numerical "
    "dissipation lowers the crests faster than the group focuses",
)
def test_focused_place(focused):
    assert_checks(focused, startswith="place of the largest crest")


@pytest.mark.xfail(
    strict=True,
    reason="measured at dx = 0.05 m (A = 1 dx): crest 0.0377 m at x_f, 24.6 % low, trough "
    "-0.0261 m (linear -0.0398 m): numerical dissipation between the paddle and the focus",
)
def test_focused_crest_height(focused):
    assert_checks(focused, startswith="crest height")


@pytest.mark.slow
def test_focused_fine():
    """At dx = 0.025 m (A = 2 dx, about 5 minutes at 1 thread) the largest crest is at
    x_f, at 9.956 s, and 0.0478 m (4.5 % low)."""
    res = run_focused(0.025)
    print(res.summary())
    assert_checks(res)


@pytest.mark.slow
def test_solitary_fine():
    """At dx = 0.025 m (H = 4 dx, about 4 minutes at 1 thread): c 0.004 % below
    sqrt(g (h + H)), the crest 0.8 % high at the first gauge."""
    res = run_solitary(0.025)
    print(res.summary())
    assert_checks(res)
