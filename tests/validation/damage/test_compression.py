"""Validation 4 of the damage issue (the seed's "Fracture in uniaxial compression"): a
basalt block between platens closing at 1 m/s each, with platen friction 0.5, at
dx = 2 mm (1 mm as well in scripts/validate.py), once per flaw seed 1-5
(damage_bench.run_compression).

Asserted: damage starts at the platens (every first particle at D > 0.5, near 70 us,
lies within 15 % of the height of a platen); the pattern is symmetric about the
mid-plane within the flaw noise (the mean over the seeds of the signed top-bottom
asymmetry of the particles at D > 0.5, when a tenth of the block is there, lies within
three standard errors of zero: measured -0.086 +- 0.090); the free edges stay less
damaged than the interior between the platen zones (edge bands over interior: 0, no
damage there, at dx = 2 mm for every seed; at most 0.15 at 1 mm)."""

import pytest
from damage_bench import run_compression
from validation_bench import assert_checks


@pytest.fixture(scope="module")
def compression():
    return run_compression(0.002)


def test_damage_starts_at_the_platens(compression):
    assert_checks(compression, "first damage outside the platen zones")


def test_damage_is_symmetric_about_the_mid_plane(compression):
    assert_checks(compression, "mean top-bottom asymmetry")


def test_free_edges_stay_less_damaged(compression):
    assert_checks(compression, "edge damage")
