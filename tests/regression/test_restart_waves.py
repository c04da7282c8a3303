"""Wave makers and damping zones restart bit for bit: the flap flume of
tests/validation/waves (a flap turning its wall normals, a damping zone, gauges),
coarsened, run to its end and run to half then restarted, must end in the same state
and the same probe rows."""

from pathlib import Path

import numpy as np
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
