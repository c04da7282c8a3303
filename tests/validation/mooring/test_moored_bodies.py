"""Rigid bodies on mooring lines, the whole pipeline (issue 15 validation 5; runners in
tests/validation/floating_bench.py; the lines alone in test_tendon.py): a box in air on
a tendon bounces with 2 pi sqrt(m L / EA) (0.003 % off at dx 0.02), and a buoyant box
held under water by a taut tendon should load it with its buoyancy minus its weight.
That one misses: the tension starts right (196 N against 196.2 N for t < 0.25 s, from
the hydrostatic start) and then settles off it as the water near the box's dynamic wall
particles finds its rest, -3.2 % at dx 0.02 (mean over 1-2 s, still ringing by 5 %)
and +7.7 % at dx 0.01 (the fluid's force on the box 3.8 % above the buoyancy,
steady): the wall particles' own pressure is part of the force they feel, and it is not
the fluid's (the fault mDBC, issue 11, removes). The draft of a floating box
(tests/validation/floating) stays within 1.4 % because there the deficit is a small part
of the whole buoyancy's balance with the weight."""

import pytest
from floating_bench import run_hanging, run_tethered
from validation_bench import assert_checks


def test_box_hanging_in_air_bounces_at_the_spring_period():
    res = run_hanging()
    print(res.summary())
    assert_checks(res)


@pytest.mark.xfail(
    strict=True,
    reason="measured at dx = 0.02 m: tension 189.97 N, 3.2 % below buoyancy - weight (196.2 N), "
    "+7.7 % at dx 0.01: the dynamic wall particles' pressure (module docstring)",
)
def test_buoyant_box_on_a_tendon_pulls_with_its_net_buoyancy():
    res = run_tethered()
    print(res.summary())
    assert_checks(res)
