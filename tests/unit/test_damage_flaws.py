"""Damage validation 1 (issue 14; VALIDATION.md sec. 8): the Weibull flaws of a body.

The thresholds eps_j = (j / (k V))^(1/m) make the empirical count of flaws activated
at or below eps equal n(eps) = k V eps^m exactly (Spheral's
testGradyKippDistribution); N_f = floor(N ln N) flaws are drawn, every particle holds at
least one, the same seed gives the same flaws and another seed other flaws; a run's
flaws follow its particles by id through a reordering."""

import math
from pathlib import Path

import numpy as np
import pytest

from sphcli.case import load_case
from sphcli.physics.damage import FLAWS_KEY, draw_flaws
from sphcli.setup import build_simulation

CASE = Path(__file__).resolve().parents[1] / "data" / "damage_restart_2d.yaml"


def _per_particle(start, number, thresholds):
    return [thresholds[s : s + n] for s, n in zip(start, number, strict=True)]


@pytest.mark.parametrize(
    ("n", "volume", "k", "m"), [(100, 0.01, 1e20, 6.0), (2000, 1.13e-4, 4e35, 9.0)]
)
def test_thresholds_follow_the_weibull_count_exactly(n, volume, k, m):
    start, number, thresholds = draw_flaws(n, volume, k, m, seed=1, body=0)
    eps = np.sort(thresholds)
    total = len(eps)
    # the empirical count at each threshold equals k V eps^m (= j) to round-off
    count = np.searchsorted(eps, eps, side="right")
    assert np.array_equal(count, np.arange(1, total + 1))
    weibull = k * volume * eps**m
    rel = np.abs(weibull - count) / count
    assert rel.max() < 1e-12, rel.max()
    # and the first threshold is the body's eps_min = (1 / (k V))^(1/m)
    assert eps[0] == pytest.approx((1.0 / (k * volume)) ** (1.0 / m), rel=1e-14)


@pytest.mark.parametrize("n", [1, 2, 100, 2000])
def test_n_ln_n_flaws_and_at_least_one_per_particle(n):
    start, number, thresholds = draw_flaws(n, 1.0, 1.0, 2.0, seed=7, body=3)
    n_f = math.floor(n * math.log(n))
    rng = np.random.default_rng([7, 3])
    owners = rng.integers(0, n, size=n_f)
    left_without = n - len(np.unique(owners))
    # N_f drawn, then one more flaw for each particle left without
    assert len(thresholds) == n_f + left_without
    assert number.min() >= 1 and number.sum() == len(thresholds)
    assert np.array_equal(start, np.concatenate([[0], np.cumsum(number)[:-1]]))
    for flaws in _per_particle(start, number, thresholds):
        assert np.all(np.diff(flaws) > 0.0)  # ascending: the first is the weakest


def test_same_seed_same_flaws_other_seed_or_body_other_flaws():
    a = draw_flaws(400, 0.01, 1e20, 6.0, seed=1, body=0)
    b = draw_flaws(400, 0.01, 1e20, 6.0, seed=1, body=0)
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(x, y)
    for other in (
        draw_flaws(400, 0.01, 1e20, 6.0, seed=2, body=0),
        draw_flaws(400, 0.01, 1e20, 6.0, seed=1, body=1),
    ):
        assert not np.array_equal(a[1], other[1])


def _flaws_by_id(solid, flaws):
    return {
        int(i): flaws[s : s + n].copy()
        for i, s, n in zip(solid["id"], solid["flaw_start"], solid["flaw_count"], strict=True)
    }


def test_a_run_draws_each_body_its_flaws_and_keeps_them_by_id():
    sim = build_simulation(load_case(CASE))
    solid = sim.state.sets["solid"]
    flaws = sim.state.extra[FLAWS_KEY]
    case = load_case(CASE)
    for b in (0, 1):
        sel = solid["body"] == b
        mat = case.materials[case.bodies[b].material]
        volume = float(np.sum(solid["mass"][sel] / mat.density))
        assert volume == pytest.approx(0.4 * 0.06 * 1.0)  # 2D: area x 1 m
        mine = np.sort(
            np.concatenate(
                [
                    flaws[s : s + n]
                    for s, n in zip(solid["flaw_start"][sel], solid["flaw_count"][sel], strict=True)
                ]
            )
        )
        k, m = mat.damage.weibull_k, mat.damage.weibull_m
        j = np.arange(1, len(mine) + 1)
        assert np.allclose(mine, (j / (k * volume)) ** (1.0 / m), rtol=1e-14, atol=0.0)
        assert solid["flaw_count"][sel].min() >= 1
    before = _flaws_by_id(solid, flaws)
    order = np.random.default_rng(0).permutation(len(solid))
    solid.take(order)
    after = _flaws_by_id(solid, sim.state.extra[FLAWS_KEY])
    assert before.keys() == after.keys()
    assert all(np.array_equal(before[i], after[i]) for i in before)
