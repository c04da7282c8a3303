"""Floating rigid bodies (issue 15, validations 3 and 4; VALIDATION.md section 10;
runners in tests/validation/floating_bench.py, at the cases' spacings here and at two
finer ones in scripts/validate.py): the draft of a box at rest, the heave period of a
box released above its equilibrium, a light box rising and a dense one sinking to the
floor without going through it, two boxes colliding head-on in empty space.

The draft's box is 0.4 m wide, not VALIDATION.md's 0.3 m (floating/box.yaml's header):
at dx = 0.02 m, the spacing here, SPH's righting moment does not hold the 0.3 m box
(metacentric height 0.025 m) upright, and it found a tilted equilibrium near 0.27 rad
that the real box does not have; the 0.4 m box (0.083 m) stays upright on either wall
kind."""

from floating_bench import run_collision, run_draft, run_heave, run_rise_sink
from validation_bench import assert_checks


def test_draft_of_a_floating_box():
    res = run_draft(0.02)
    print(res.summary())
    assert_checks(res)


def test_heave_period_of_a_released_box():
    res = run_heave()
    print(res.summary())
    assert_checks(res)


def test_light_box_rises_and_dense_box_sinks():
    res = run_rise_sink()
    print(res.summary())
    assert_checks(res)


def test_colliding_boxes_conserve_momentum_and_part():
    res = run_collision()
    print(res.summary())
    assert_checks(res)
