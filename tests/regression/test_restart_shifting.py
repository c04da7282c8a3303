"""Particle shifting restarts bit for bit (physics/shifting.py): its surface flag of the
last step (``free_surface``) travels in the checkpoint, so the default dam break with
shifting on, stopped at half time and restarted, ends where the straight run does."""

import numpy as np
from test_restart import DEFAULT_CASE, NAME, sets, straight_and_split

from sphcli.physics.shifting import NEAR_WALL


def test_dam_break_with_shifting_restarts_bit_for_bit(tmp_path):
    options = sets("particles.spacing=0.008", "numerics.shifting=6")
    _, _, half = straight_and_split(DEFAULT_CASE, NAME, 0.06, tmp_path, *options)
    fluid = half.sets["fluid"]
    # the restart had a free surface and walls to carry: both flags were set at half time
    assert np.any(fluid["free_surface"] == 1)
    assert np.any(fluid["near_surface"] & NEAR_WALL)
