"""Heat restarts bit for bit: a heated pour with every thermal wall kind (conducting die,
held, heat transfer), phase change with frozen particles and a hot inlet
(tests/data/heated_pour_2d.yaml), run to its end and run to half then restarted, must
end in the same state, the same probe rows and the same frames."""

from pathlib import Path

from test_restart import assert_same_state, probe_files, sphcli_here

from sphcli.io.checkpoints import CheckpointManager, read_checkpoint

CASE = Path(__file__).resolve().parents[1] / "data" / "heated_pour_2d.yaml"
NAME = "heated_pour_2d"
T = 0.1


def _newest(run_dir: Path) -> Path:
    path = CheckpointManager(run_dir / "checkpoints", NAME).latest()
    assert path is not None
    return path


def test_heated_run_restarts_bit_for_bit(tmp_path):
    straight = tmp_path / "straight"
    sphcli_here("run", CASE, "--end", T, "-q", "-o", straight)
    split = tmp_path / "split"
    sphcli_here("run", CASE, "--end", T / 2, "-q", "-o", split)
    first, _ = read_checkpoint(_newest(split))
    assert first.time == T / 2
    assert first.counters["heat_into_walls"] > 0.0  # the walls took heat in the first leg
    sphcli_here("restart", split, "--end", T, "-q")
    assert_same_state(_newest(straight), _newest(split))
    assert probe_files(straight) == probe_files(split)
    final, _ = read_checkpoint(_newest(straight))
    assert (final.sets["fluid"]["solid_fraction"] > 0.9).any()  # some metal froze
