"""Validation 3 of the damage issue (VALIDATION.md 8): a 2D brittle rod, 5 particles
thick, pulled at constant strain rates of 1e2, 1e3 and 1e4 1/s (its ends held and
moving apart, the rest started from the homogeneous stretching) to 3 % strain, and
pushed at 1e3 1/s; damage_bench.run_rod at dx = 0.25 mm (0.125 mm as well in
scripts/validate.py). A fragment is a connected set of particles with D < 1, linked
within the kernel support.

Asserted: the fragment count rises strictly with the rate (measured 5, 20, 64); damage
localises at 1e2 1/s (the rod is broken while under half of its free particles are fully
damaged: 8 %); no damage at all under compression (max D = 0)."""

import pytest
from damage_bench import run_rod
from validation_bench import assert_checks


@pytest.fixture(scope="module")
def rod():
    return run_rod(0.00025)


def test_fragments_rise_with_the_strain_rate(rod):
    assert_checks(rod, "rates without more fragments")


def test_damage_localises_at_the_lowest_rate(rod):
    assert_checks(rod, "broken fraction")


def test_no_damage_under_compression(rod):
    assert_checks(rod, "damage under compression")
