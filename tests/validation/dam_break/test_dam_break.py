"""2D dam break against Martin & Moyce (1952), n^2 = 2 (VALIDATION.md section 1a): the
surge front Z = (max x of the fluid + dx/2) / a against T = t sqrt(2 g / a) within 5 % of
the digitised data for 0.8 <= T <= 3, with one time-origin shift s in [0, 0.25] (the best
one, printed) at a/dx = 25 (a/dx = 50 in the slow test and scripts/validate.py)."""

import pytest
from validation_bench import assert_checks, run_dam_break


def test_surge_front_a25():
    res = run_dam_break(a_over_dx=25)
    print(res.summary())
    assert_checks(res)


@pytest.mark.slow
def test_surge_front_a50():
    res = run_dam_break(a_over_dx=50)
    print(res.summary())
    assert_checks(res)
