"""Rigid bodies on mooring lines, the whole pipeline (issue 15 validation 5; runners in
tests/validation/floating_bench.py; the lines alone in test_tendon.py): a box in air on
a tendon bounces with 2 pi sqrt(m L / EA) (0.003 % off at dx 0.02), and a buoyant box
held under water by a taut tendon loads it with its buoyancy minus its weight, within
0.01 % at dx 0.02 and 0.4 % at dx 0.01 at h = 1.5 dx (the case's header: at the
default 1.3 dx the lattice bias of the pressure gradient reads +2.3 % and +1.2 %)."""

from floating_bench import run_hanging, run_tethered
from validation_bench import assert_checks


def test_box_hanging_in_air_bounces_at_the_spring_period():
    res = run_hanging()
    print(res.summary())
    assert_checks(res)


def test_buoyant_box_on_a_tendon_pulls_with_its_net_buoyancy():
    res = run_tethered()
    print(res.summary())
    assert_checks(res)
