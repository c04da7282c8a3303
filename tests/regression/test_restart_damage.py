"""Damage restarts bit for bit (issue 14, validation 5): two brittle bars pulled apart
by their held ends (tests/data/damage_restart_2d.yaml: Grady-Kipp growth with a
pre-damaged band, and Benz-Asphaug per-flaw growth; the sets are reordered every 50
steps), run to its end and run to half then restarted, must end in the same state
(the flaws included), the same probe rows and the same frames; and they crack."""

from pathlib import Path

import numpy as np
from test_restart import newest_checkpoint, straight_and_split

from sphcli.io.checkpoints import read_checkpoint
from sphcli.io.frames import list_frames, read_frame
from sphcli.physics.damage import FLAWS_KEY

CASE = Path(__file__).resolve().parents[1] / "data" / "damage_restart_2d.yaml"
NAME = "damage_restart_2d"
T = 0.01


def test_damage_run_restarts_bit_for_bit(tmp_path):
    straight, split, _ = straight_and_split(CASE, NAME, T, tmp_path)
    final, _ = read_checkpoint(newest_checkpoint(straight, NAME))
    restarted, _ = read_checkpoint(newest_checkpoint(split, NAME))
    assert np.array_equal(final.extra[FLAWS_KEY], restarted.extra[FLAWS_KEY])
    solid = final.sets["solid"]
    assert final.step > 100  # past two reorderings
    for body in (0, 1):  # both growth laws crack their bar
        assert solid["damage"][solid["body"] == body].max() > 0.5
    assert solid["damage"].min() >= 0.0 and solid["damage"].max() <= 1.0
    # the outputs: damage fields in the frames, the damaged fraction in the totals
    _, arrays = read_frame(list_frames(straight)[-1][1])
    assert np.isfinite(arrays["damage"]).all() and arrays["active_flaws"].max() > 0
    rows = (straight / "probes" / "energy.csv").read_text().splitlines()
    assert rows[0].split(",")[-1] == "damaged_fraction"
    fractions = [float(r.split(",")[-1]) for r in rows[1:]]
    assert fractions[-1] > fractions[0] > 0.0
