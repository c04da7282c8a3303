"""Validation 3 of the solids issue (VALIDATION.md 7b): colliding rubber rings (Gray,
Monaghan & Swift 2001; the PySPH solid_mech/rings.py set-up) as two solid bodies of one
material, default scheme, at the coarse spacing dx = 0.001 (10 particles across a ring),
run until the rings are apart (solid_bench.run_rings; dx = 0.0005 as well in
scripts/validate.py).

Asserted: momentum to round-off (1e-12 of one ring's momentum; measured 7e-16); the
rebound (the centres of mass recede, restitution 0.54, and no pair of the two rings is
within the kernel support at the end); no fragments (each ring one piece of the 1.5 dx
neighbour graph, every particle with at least 2 such neighbours, at every sample;
fewest measured 2). At dx = 0.0005 that last check fails: up to 6 particles per ring,
at the ends of the contact line, cross into the other ring and lose their own
neighbours for a while (t = 8e-6 and 1.6e-4 to 1.8e-4); both rings are whole again at
the end.

The energy check (drift below 2 %, issue 13) is a strict xfail. Measured, kinetic +
elastic: 6.4 % lost by PySPH's tf = 5e-5 and 49 % by the separation at t = 3.4e-4 at
dx = 0.001; 6.0 % and 48 % (t = 3.6e-4) at dx = 0.0005. The loss is in the rings, not
at the contact (one welded body of both rings loses 55 % by 3.6e-4), and it does not
follow the solid artificial viscosity: alpha = 0.5 loses 54 %, 0.2 40 %, and alpha = 0
is unstable (x400 by t = 1e-4); without artificial stress 82 % is lost. It is not the
time step either: at cfl 0.1 the loss is 52 %. It falls with the artificial stress's
strength: epsilon = 0.6 loses 17.6 % (restitution 0.79), 0.8 15.8 %, 1.0 11.3 % (the
cantilever's period at 10 across is then +2.1 % and -1.2 %, against +4.5 % at the
default 0.3); taking the artificial viscosity out of the pairs of the two rings at
epsilon = 1.0 leaves 9.0 %, but particles of the rings then touch (gap 6e-5) and tear
off a ring. The 6 % lost by t = 5e-5, in the first impact, stays at every setting."""

import pytest
from solid_bench import run_rings
from validation_bench import assert_checks


@pytest.fixture(scope="module")
def rings():
    return run_rings(0.001)


def test_momentum_is_conserved_to_round_off(rings):
    assert_checks(rings, "momentum")


def test_rings_bounce_and_separate(rings):
    assert_checks(rings, "closing speed")
    assert_checks(rings, "pairs of the two rings")


def test_rings_do_not_fragment(rings):
    assert_checks(rings, "extra pieces")
    assert_checks(rings, "particles of a ring")


@pytest.mark.xfail(
    strict=True,
    reason="total energy drifts 49 % by the separation at dx = 0.001 (48 % at 0.0005;"
    " 6 % by t = 5e-5), in the bulk of the rings and not in proportion to the solid"
    " artificial viscosity; see the module docstring",
)
def test_total_energy_drifts_less_than_two_percent(rings):
    assert_checks(rings, "total energy")
