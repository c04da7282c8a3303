"""Wave makers and damping zones restart bit for bit: the flap flume of
tests/validation/waves (a flap turning its wall normals, a damping zone, gauges),
coarsened, run to its end and run to half then restarted, must end in the same state
and the same probe rows."""

from pathlib import Path

import numpy as np
import pytest
from test_restart import newest_checkpoint, straight_and_split

from sphcli.io.checkpoints import read_checkpoint

CASE = Path(__file__).resolve().parents[1] / "validation" / "waves" / "flap_flume.yaml"
NAME = "flap_flume"
T = 0.3
COARSE = ("--set", "particles.spacing=0.08", "--set", "output.interval=0.1")


def test_wave_flume_restarts_bit_for_bit(tmp_path):
    straight, _, _ = straight_and_split(CASE, NAME, T, tmp_path, *COARSE)
    final, _ = read_checkpoint(newest_checkpoint(straight, NAME))
    wall = final.sets["wall"]
    flap = wall["body"] == 2
    # the flap has turned (its normals with it) and the beach has damped the water
    assert not np.array_equal(wall["normal"][flap], wall["normal0"][flap])
    fluid = final.sets["fluid"]
    assert np.isfinite(fluid["v"]).all()


def test_forcing_zone_restarts_bit_for_bit(tmp_path):
    """A periodic flume driven by a forcing zone (its still-water level kept in the
    state) with a damping zone."""
    case = CASE.with_name("forcing_flume.yaml")
    straight, _, half = straight_and_split(case, "forcing_flume", T, tmp_path, *COARSE)
    final, _ = read_checkpoint(newest_checkpoint(straight, "forcing_flume"))
    assert final.extra["wave_zone_surfaces"] == pytest.approx([0.5], abs=0.05)
    assert np.abs(final.sets["fluid"]["v"]).max() > 0.0
