"""Free rigid bodies and their moorings restart bit for bit: the tethered box of
tests/validation/mooring (a body on a MoorDyn tendon in water) and the rising and
sinking boxes of tests/validation/floating (two bodies, contact with the floor),
coarsened, run to their end and run to half then restarted, must end in the same state
(the rigid bodies' rows and the lines' MoorDyn state included) and the same probe
rows, with both integrators."""

from pathlib import Path

import numpy as np
import pytest
from test_restart import newest_checkpoint, straight_and_split

from sphcli.io.checkpoints import read_checkpoint

VALIDATION = Path(__file__).resolve().parents[1] / "validation"


@pytest.mark.parametrize("integrator", ["predictor_corrector", "symplectic"])
def test_moored_body_restarts_bit_for_bit(tmp_path, integrator):
    options = (
        "--set",
        "particles.spacing=0.04",
        "--set",
        f"numerics.integrator={integrator}",
    )
    straight, _, half = straight_and_split(
        VALIDATION / "mooring" / "tethered.yaml", "tethered_box", 0.2, tmp_path, *options
    )
    final, _ = read_checkpoint(newest_checkpoint(straight, "tethered_box"))
    # the body moved and the line's state is in the checkpoint
    assert not np.array_equal(final.extra["rigid"], half.extra["rigid"])
    assert "mooring_state_tendon" in final.extra


def test_bodies_in_contact_restart_bit_for_bit(tmp_path):
    options = ("--set", "particles.spacing=0.05", "--set", "output.interval=0.1")
    straight, _, _ = straight_and_split(
        VALIDATION / "floating" / "sink.yaml", "floating_sink", 1.0, tmp_path, *options
    )
    final, _ = read_checkpoint(newest_checkpoint(straight, "floating_sink"))
    rows = final.extra["rigid"]
    assert rows.shape[0] == 2 and np.isfinite(rows).all()
    # the dense box has landed after the restart (at t = 0.8 s): its lowest particles
    # are within the contact range r0 = dx / 2 of the floor's face at y = 0
    wall = final.sets["wall"]
    assert wall["x"][wall["body"] == 3][:, 1].min() < 0.5 * 0.05
