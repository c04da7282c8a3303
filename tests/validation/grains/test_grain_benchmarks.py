"""Grains (issue 16, validations 1, 3, 4 and 6; VALIDATION.md section 11; runners in
tests/validation/grains_bench.py, at the default resolution here and at a finer one in
scripts/validate.py): a 1 mm glass sphere settling in water at Schiller-Naumann's
terminal velocity, grain-wall and grain-grain impacts, the coupled momentum of a
periodic box of water and grains, and a packed bed at rest."""

import pytest
from grains_bench import run_impact, run_packed_bed, run_periodic_momentum, run_settling
from validation_bench import assert_checks


def test_glass_sphere_settles_at_schiller_naumann_velocity():
    res = run_settling()
    print(res.summary())
    assert_checks(res)


@pytest.mark.parametrize(
    ("restitution", "contact"),
    [(0.5, "hertz_mindlin"), (0.9, "hertz_mindlin"), (0.5, "linear"), (0.9, "linear")],
)
def test_impacts_rebound_at_e_and_conserve_momentum(restitution, contact):
    res = run_impact(restitution, contact)
    print(res.summary())
    assert_checks(res)


@pytest.mark.parametrize("integrator", ["predictor_corrector", "symplectic"])
def test_periodic_box_momentum_is_time_times_the_grains_weight(integrator):
    res = run_periodic_momentum(integrator)
    print(res.summary())
    assert_checks(res)


def test_packed_bed_stays_at_rest():
    res = run_packed_bed()
    print(res.summary())
    assert_checks(res)
