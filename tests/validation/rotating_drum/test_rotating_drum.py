"""Rotating drum (issue 4, validation 4; validation_bench.run_drum): a fully filled 2D
drum with a no-slip wall spun at omega from rest turns as a solid body after spin-up;
the fluid's angular velocity L / I within 3 % of omega. Also: no fluid particle's
centre gets behind the drum's wall surface (samples every 0.1 s). On dynamic particles
the outermost centre comes within 0.005 dx of it (t = 0.2 s; the lattice fill puts it
0.04 dx inside at the start), so this check has little margin on any wall.

Both viscous terms: Morris' (the default) +0.14 %, Cleary's +0.07 % (h = 1.5 dx, shifting
on; +0.32 % and +0.19 % before shifting was the default). With Morris' term against the
wall particle's own velocity, a point behind the surface of the turning wall, the fluid
turned 3.54 % faster than the drum (physics/boundary.py).

On mDBC walls, which the fluid touches, delta-SPH's hydrostatic correction diffuses the
curvature of the liquid's pressure rho omega^2 r^2 / 2 and the outer ring creeps behind
the drum's surface (0.11 dx in 1 s with Morris' term); with the renormalised correction
it stays at least 0.012 dx inside, and the liquid turns 0.07 % slow (physics/fluid.py). At
R / dx = 40 (scripts/validate.py rotating_drum) a particle gets 0.03 dx behind the
surface with the renormalised correction, 0.12 dx with the hydrostatic one (the runner:
validation_bench.run_drum). No fluid centre comes nearer than 0.52 dx to a wall
particle in any of these runs: the drum's wall band is a staircase of lattice points,
some only 0.02 dx behind the surface, so a centre behind the surface is not a leak
through the wall particles."""

import pytest
from validation_bench import run_drum


@pytest.mark.parametrize(
    "overrides",
    [
        ["numerics.viscous_term=morris"],
        ["numerics.viscous_term=cleary"],
        ["numerics.boundary=mdbc", "numerics.density_diffusion_correction=renormalised"],
    ],
    ids=["morris", "cleary", "mdbc-renormalised"],
)
def test_drum_spins_the_fluid_up_to_solid_body_rotation(overrides):
    result = run_drum(0.005, overrides)
    print(result.summary())
    assert result.info["particles that left the domain"] == 0
    for check in result.checks:
        assert check.passed, check.message
