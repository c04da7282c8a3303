"""Floating rigid bodies (issue 15, validations 3 and 4; VALIDATION.md section 10;
runners in tests/validation/floating_bench.py, at the cases' spacings here and at two
finer ones in scripts/validate.py): the draft of a box at rest, the heave period of a
box released above its equilibrium, a light box rising and a dense one sinking to the
floor without going through it, two boxes colliding head-on in empty space.

The draft's box (floating/box.yaml, 0.3 m x 0.2 m at half its height in the water) has a
metacentric height GM = B^2 / (12 d) - (D - d) / 2 = 0.025 m, and at dx = 0.02 m (15
particles across it, the spacing here) the SPH water's righting moment does not hold it
upright: on dynamic-particle walls it rolls to 0.38 rad and oscillates about a tilted
equilibrium near 0.27 rad (to t = 4 s), where the real box has none below 34 degrees.
Upright it stays at dx = 0.0133 m (2e-4 rad) and 0.01 m (1e-7 rad), and so does a box
0.4 m wide (GM = 0.083 m) at 0.02 m on either wall kind (5e-5 rad dynamic, 2.3e-4 mDBC).
The draft itself is the mean of a box still heaving by a few millimetres in its window:
+0.25 % here (tilted), +2.5 % at 0.0133 m on dynamic walls and +2.4 % on mDBC (scatter
2.3-2.6 mm), -0.08 % at 0.01 m (session 15)."""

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
