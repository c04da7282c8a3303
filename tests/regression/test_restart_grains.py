"""Grains restart bit for bit (issue 16): grains falling in water onto the floor and
onto each other, run straight and run to half then restarted, with both integrators,
end in the same state (the grains' positions, velocities, tangential and rolling
contact springs and the fluid's force on them included) and the same probe rows;
their frames and their count in the totals probe; and a grain striking a free rigid
box, which takes the grain's reaction."""

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from test_restart import newest_checkpoint, straight_and_split

from sphcli.io.checkpoints import read_checkpoint
from sphcli.io.frames import list_frames, read_frame
from sphcli.physics.rigid import VELOCITY

DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.mark.parametrize("integrator", ["predictor_corrector", "symplectic"])
def test_grains_restart_bit_for_bit(tmp_path, integrator):
    straight, _, half = straight_and_split(
        DATA / "grains_restart_3d.yaml",
        "grains_restart",
        0.1,
        tmp_path,
        "--set",
        f"numerics.integrator={integrator}",
        "--set",
        "materials.glass.rolling_friction=0.05",
    )
    final, _ = read_checkpoint(newest_checkpoint(straight, "grains_restart"))
    # the grains moved, touched each other at the restart, and the fluid pushed them
    assert not np.array_equal(final.extra["grain_x"], half.extra["grain_x"])
    assert (half.extra["sphere_partner"] >= 0).any()
    assert np.abs(half.extra["sphere_wall_spring"]).max() > 0.0
    assert np.abs(half.extra["sphere_roll"]).max() > 0.0
    assert np.abs(half.extra["sphere_wall_roll"]).max() > 0.0
    assert np.abs(half.extra["sphere_coupling"]).max() > 0.0


def test_grains_frames_and_totals(tmp_path):
    """Each frame has the grains as their own point set (``<name>_grains_NNNNNN.vtu``,
    part 1 of the pvd) with diameter, velocity and id, and the totals probe counts them;
    the particle frames alone are what list_frames gives."""
    straight, _, _ = straight_and_split(
        DATA / "grains_restart_3d.yaml", "grains_restart", 0.02, tmp_path
    )
    parts = [
        ds.attrib for ds in ET.parse(straight / "grains_restart.pvd").getroot().iter("DataSet")
    ]
    grains = [p for p in parts if p["part"] == "1"]
    assert len(grains) == len(parts) // 2 == len(list_frames(straight))
    time, arrays = read_frame(straight / grains[-1]["file"])
    assert time == pytest.approx(0.02)
    assert arrays["x"].shape == (60, 3)
    np.testing.assert_array_equal(arrays["id"], np.arange(60))
    np.testing.assert_array_equal(arrays["diameter"], np.full(60, 0.003))
    assert np.abs(arrays["velocity"]).max() > 0.0
    header, *rows = (straight / "probes" / "totals.csv").read_text().splitlines()
    column = header.split(",").index("grains")
    assert all(float(r.split(",")[column]) == 60.0 for r in rows)


@pytest.mark.parametrize("integrator", ["predictor_corrector", "symplectic"])
def test_grain_on_a_free_box_restarts_bit_for_bit(tmp_path, integrator):
    """A grain striking a free box (tests/data/grains_rigid_3d.yaml), restarted while
    they touch: the box's row (pushed by the grain's reaction) ends the same."""
    straight, _, half = straight_and_split(
        DATA / "grains_rigid_3d.yaml",
        "grains_rigid",
        0.0088,
        tmp_path,
        "--set",
        f"numerics.integrator={integrator}",
    )
    final, _ = read_checkpoint(newest_checkpoint(straight, "grains_rigid"))
    assert np.abs(half.extra["sphere_wall_spring"]).max() > 0.0
    assert np.abs(half.extra["rigid"][0, VELOCITY]).max() > 0.0
    assert not np.array_equal(final.extra["rigid"], half.extra["rigid"])
