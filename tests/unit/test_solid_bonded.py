"""Bodies joined by ``bonded_to`` are one piece (solid_setup.solid_pieces): pulled
apart, two bonded blocks stretch as one, while the same blocks unbonded come apart (only
compressive pressure acts between solid bodies otherwise); the pieces of a chain of
bonds."""

from types import SimpleNamespace as NS

import numpy as np
import pytest

from sphcli.case import load_case
from sphcli.setup import build_simulation
from sphcli.solid_setup import solid_pieces

CASE = """
name: bonded
description: two blocks side by side, the left end clamped, the right end pulled
dimensions: 2
domain: {min: [-0.1, -0.1], max: [0.3, 0.1]}
particles: {spacing: 0.005}
gravity: [0.0, 0.0]
materials:
  rubber: {type: solid, density: 1000.0, youngs_modulus: 1.0e6, poisson_ratio: 0.3}
bodies:
  - name: left
    role: solid
    material: rubber
    shape: {type: box, min: [0.0, 0.0], max: [0.1, 0.03]}
    held:
      - region: {type: box, min: [-0.01, -0.01], max: [0.01, 0.04]}
  - name: right
    role: solid
    material: rubber
    shape: {type: box, min: [0.1, 0.0], max: [0.2, 0.03]}
    held:
      - region: {type: box, min: [0.19, -0.01], max: [0.21, 0.04]}
        motion: {type: linear, velocity: [0.5, 0.0]}
time: {end: 0.02}
output: {interval: 0.01}
"""


def _gap_after_pull(tmp_path, bonded: bool) -> tuple[float, float]:
    """(gap between the blocks' facing columns, stretch of the left block) at the end."""
    path = tmp_path / "bonded.yaml"
    path.write_text(CASE)
    overrides = ["bodies[1].bonded_to=left"] if bonded else []
    case = load_case(path, overrides)
    sim = build_simulation(case)
    sim.run(case.time.end)
    solid = sim.state.sets["solid"]
    x, body = solid["x"][:, 0], solid["body"]
    gap = float(x[body == 1].min() - x[body == 0].max())
    stretch = float(x[body == 0].max() - x[body == 0].min()) - 0.095
    return gap, stretch


def test_bonded_blocks_stretch_as_one_and_unbonded_ones_part(tmp_path):
    gap_bonded, stretch_bonded = _gap_after_pull(tmp_path, bonded=True)
    gap_free, stretch_free = _gap_after_pull(tmp_path, bonded=False)
    spacing = 0.005
    # the pull moves the right end 10 mm: bonded, the left block takes about half of
    # it and the joint stays one spacing wide; unbonded, the left block stays as it was
    # and the joint opens by the whole pull
    assert gap_bonded == pytest.approx(spacing, rel=0.2)
    assert stretch_bonded > 0.3 * 0.01
    assert gap_free > spacing + 0.008
    assert abs(stretch_free) < 0.1 * spacing


def test_pieces_follow_chains_of_bonds():
    bodies = [
        NS(name="tank", role="wall", bonded_to=None),
        NS(name="a", role="solid", bonded_to=None),
        NS(name="b", role="solid", bonded_to="c"),
        NS(name="c", role="solid", bonded_to="a"),
        NS(name="d", role="solid", bonded_to=None),
    ]
    pieces = solid_pieces(NS(bodies=bodies))
    np.testing.assert_array_equal(pieces, [0, 1, 1, 1, 4])
