"""Issue 11, validation 6: a channel fed by an inlet beside mDBC walls fills to the
lattice's count and moves at the inlet's speed, the fluid touching the walls
(validation_bench.run_inlet_channel). Dynamic-particle walls miss all three (the jet
detaches about 2 dx from them: 314 particles of 450 at 1.46 m/s, issue 11's text), which
is why the test is on mDBC."""

import pytest
from validation_bench import assert_checks, run_inlet_channel


@pytest.fixture(scope="module")
def result():
    res = run_inlet_channel()
    print(res.summary())
    return res


def test_channel_fills_to_the_lattice_count(result):
    assert_checks(result, "particle count")


def test_channel_moves_at_the_inlet_speed(result):
    assert_checks(result, "mean speed")


def test_fluid_touches_the_walls(result):
    assert_checks(result, "wall gap")


@pytest.mark.slow
def test_inlet_channel_fine():
    res = run_inlet_channel(spacing=0.005)
    print(res.summary())
    assert_checks(res)
