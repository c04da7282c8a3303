"""The dry plate of the elastic gate (plate.yaml): the static tip deflection of the SPH
elastic operator under a uniform load against the Euler-Bernoulli cantilever
(solid_bench.run_plate_static: the operator's linear equilibrium, no time stepping).

Measured with the first-order corrected gradient and its symmetric momentum
(physics/solid.py): +65 % at 4 particles across (dx = 1.25 mm, the gate's
resolution), +40 % at 5, +16 % at 8, +11 % at 10 (continuity's pressure; with the
pressure of the corrected trace +62, +38, +15 and +10 %). The free-surface rows read
the bending strain low (a one-sided stencil is exact for linear fields only), so the
gate at 4 across (5 %, issue 13) cannot pass.

A quadratic-consistent MLS gradient with its adjoint momentum (tried in session 7, not
kept; issue 13's notes give the numbers) gave +13.5 %, +9.8 % and +5.2 % at 4, 5 and 8
across, and the cantilever's period +1.6 % at 5 across and +1.2 % at 10, but the
colliding rings gained energy at the impact and blew up at t = 4.5e-5."""

import pytest
from solid_bench import run_plate_static


def test_operator_matrix_reproduces_the_first_order_measurement():
    # the linear solve itself, against the number measured when it was written
    result = run_plate_static(8)
    assert 0.10 < result.info["ratio"] - 1.0 < 0.25, result.checks[0].detail


@pytest.mark.xfail(
    strict=True,
    reason="a plate 4 particles thick deflects +65 % under a static load (first-order"
    " operator); see the module docstring",
)
def test_plate_four_particles_across_within_five_percent():
    result = run_plate_static(4)
    assert result.checks[0].passed, result.checks[0].detail
