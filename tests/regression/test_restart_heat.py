"""Heat restarts bit for bit: a heated pour with every thermal wall kind (conducting die,
held, heat transfer), phase change with frozen particles and a hot inlet
(tests/data/heated_pour_2d.yaml), run to its end and run to half then restarted, must
end in the same state, the same probe rows and the same frames."""

from pathlib import Path

from test_restart import newest_checkpoint, straight_and_split

from sphcli.io.checkpoints import read_checkpoint

CASE = Path(__file__).resolve().parents[1] / "data" / "heated_pour_2d.yaml"
NAME = "heated_pour_2d"
T = 0.1


def test_heated_run_restarts_bit_for_bit(tmp_path):
    straight, _, half = straight_and_split(CASE, NAME, T, tmp_path)
    assert half.counters["heat_into_walls"] > 0.0  # the walls took heat in the first leg
    final, _ = read_checkpoint(newest_checkpoint(straight, NAME))
    assert (final.sets["fluid"]["solid_fraction"] > 0.9).any()  # some metal froze
