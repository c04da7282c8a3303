"""Every case in ``cases/`` with ``bubbles:`` bears bubbles that rise (beyond
test_cases.py's few steps, in which a sparger has hardly emitted): run coarse for
``RISE`` seconds, the bubbles are there, in the domain, rising on the whole, and the
state's counters (the totals probe's columns) add up."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from sphcli.case import load_case
from sphcli.physics.bubbles import EMITTED, ESCAPED, MERGED, SPLIT
from sphcli.setup import build_simulation

CASES = [
    p
    for p in sorted((Path(__file__).resolve().parents[2] / "cases").glob("*.yaml"))
    if "bubbles" in (yaml.safe_load(p.read_text()) or {})
]
COARSEN = 2.5
#: simulated seconds: long enough for a sparger to emit tens of bubbles
RISE = 0.1


def test_there_are_bubble_cases():
    assert CASES


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_bubbles_are_born_and_rise(path):
    case = load_case(path)
    coarse = load_case(path, [f"particles.spacing={case.particles.spacing * COARSEN!r}"])
    sim = build_simulation(coarse)
    sim.run(RISE)
    state = sim.state
    c = state.counters
    counts = state.extra["bubbles_counts"]
    x, v, volume = (state.extra[k] for k in ("bubbles_x", "bubbles_v", "bubbles_volume"))
    assert counts[EMITTED] >= 10, f"{path.name}: {counts[EMITTED]} bubbles emitted"
    assert c["bubbles"] == len(volume) > 0
    # per metre of depth in 2D (rows of spheres row_spacing apart along z)
    assert c["gas_volume"] == sim.module("bubbles").system.per_depth * volume.sum()
    assert c["escaped_bubbles"] == counts[ESCAPED]
    # every bubble is one emitted, or a half of a split, less the merged and escaped
    assert len(volume) == counts[EMITTED] + counts[SPLIT] - counts[MERGED] - counts[ESCAPED]
    lo, hi = np.array(coarse.domain.min), np.array(coarse.domain.max)
    dim = coarse.dimensions
    assert np.all((x[:, :dim] >= lo) & (x[:, :dim] <= hi))
    up = -np.asarray(coarse.gravity) / np.linalg.norm(coarse.gravity)
    assert float((v[:, :dim] @ up).mean()) > 0.05
    assert np.isfinite(v).all()
