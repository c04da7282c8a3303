"""A restarted run ends bit for bit where the uninterrupted one does (CASE_FORMAT.md).

Three ways to stop a run and go on: it reached an earlier ``--end``; it was stopped by
Ctrl-C (SIGINT: exit 130 after a checkpoint); it was killed (SIGKILL: nothing saved but
the periodic checkpoints). Each time the final checkpoint, the probe CSVs and the frame
times in the pvd must equal those of a run that never stopped. All runs use the same
(default) thread count, which is the contract.
"""

import json
import shutil
import signal
import subprocess
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from sphcli.cli import main
from sphcli.io.checkpoints import CheckpointManager, read_checkpoint

DEFAULT_CASE = Path(__file__).resolve().parents[2] / "cases" / "dam_break_2d.yaml"
NAME = "dam_break_2d"


def sphcli_here(*args) -> None:
    """``sphcli ARGS`` in this process (no start-up cost); it must exit 0."""
    result = CliRunner().invoke(main, [str(a) for a in args], prog_name="sphcli")
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise result.exception
    assert result.exit_code == 0, result.output


def sets(*overrides: str) -> list[str]:
    return [x for o in overrides for x in ("--set", o)]


def newest_checkpoint(run_dir: Path, name: str = NAME) -> Path:
    path = CheckpointManager(run_dir / "checkpoints", name).latest()
    assert path is not None, f"no checkpoint in {run_dir}"
    return path


def straight_and_split(case: Path, name: str, end: float, tmp_path: Path, *options):
    """Run ``case`` straight to ``end``, and to ``end / 2`` then restarted to ``end``
    (``options``: more ``sphcli run`` arguments for both); assert that both end in the
    same state, bit for bit, with the same probe rows. Returns the straight run's
    folder, the split run's folder and the state written at ``end / 2``."""
    straight = tmp_path / "straight"
    sphcli_here("run", case, *options, "--end", end, "-q", "-o", straight)
    split = tmp_path / "split"
    sphcli_here("run", case, *options, "--end", end / 2, "-q", "-o", split)
    half, _ = read_checkpoint(newest_checkpoint(split, name))
    assert half.time == end / 2
    sphcli_here("restart", split, "--end", end, "-q")
    assert_same_state(newest_checkpoint(straight, name), newest_checkpoint(split, name))
    assert probe_files(straight) == probe_files(split)
    return straight, split, half


def pvd_times(run_dir: Path) -> list[float]:
    root = ET.parse(run_dir / f"{NAME}.pvd").getroot()
    return [float(ds.attrib["timestep"]) for ds in root.iter("DataSet")]


def probe_files(run_dir: Path) -> dict[str, str]:
    return {p.name: p.read_text() for p in sorted((run_dir / "probes").glob("*.csv"))}


def assert_same_state(a: Path, b: Path) -> None:
    """The two checkpoint files hold the same state, bit for bit."""
    sa, _ = read_checkpoint(a)
    sb, _ = read_checkpoint(b)
    assert (sa.time, sa.step, sa.dt) == (sb.time, sb.step, sb.dt)
    assert sa.counters == sb.counters
    assert list(sa.sets) == list(sb.sets)
    for name in sa.sets:
        xa, xb = sa.sets[name].arrays, sb.sets[name].arrays
        assert list(xa) == list(xb), name
        for key in xa:
            assert xa[key].dtype == xb[key].dtype, (name, key)
            assert np.array_equal(xa[key], xb[key], equal_nan=True), (name, key)
    assert sa.extra.keys() == sb.extra.keys()
    for key in sa.extra:
        assert np.array_equal(np.asarray(sa.extra[key]), np.asarray(sb.extra[key])), key


def assert_same_run(reference: Path, other: Path) -> None:
    """Same final state, same probe rows, same frame times."""
    assert_same_state(newest_checkpoint(reference), newest_checkpoint(other))
    assert probe_files(reference) == probe_files(other)
    assert pvd_times(reference) == pvd_times(other)
    assert len(list((other / "frames").glob("*.vtu"))) == len(pvd_times(other))
    assert json.loads((other / "run.json").read_text())["status"] == "done"


# ------------------------------------------------------------- (a) --end, then restart

T = 0.06
COARSE = sets("particles.spacing=0.008")


@pytest.fixture(scope="module")
def straight_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("straight") / "run"
    sphcli_here("run", DEFAULT_CASE, *COARSE, "--end", T, "-q", "-o", out)
    return out


def test_run_to_half_then_restart_equals_straight_run(straight_run, tmp_path):
    out = tmp_path / "split"
    sphcli_here("run", DEFAULT_CASE, *COARSE, "--end", T / 2, "-q", "-o", out)
    first, _ = read_checkpoint(newest_checkpoint(out))
    assert first.time == T / 2  # the first leg landed on its end time
    sphcli_here("restart", out, "--end", T, "-q")
    assert_same_run(straight_run, out)


def test_restart_from_a_periodic_checkpoint(straight_run, tmp_path):
    out = tmp_path / "periodic"
    ckpt = sets("checkpoint.interval=0.02", "checkpoint.keep=10")
    sphcli_here("run", DEFAULT_CASE, *COARSE, *ckpt, "--end", T, "-q", "-o", out)
    # writing checkpoints more often does not change the state
    assert_same_state(newest_checkpoint(straight_run), newest_checkpoint(out))
    checkpoints = CheckpointManager(out / "checkpoints", NAME).list()
    times = [read_checkpoint(p)[0].time for p in checkpoints]
    assert len(times) == 3 and times[-1] == T  # about 0.02, about 0.04, and the end
    middle = checkpoints[1]
    assert 0.04 <= times[1] < 0.045

    again = tmp_path / "again"
    shutil.copytree(out, again)
    sphcli_here("restart", again, "--checkpoint", again / "checkpoints" / middle.name, "-q")
    assert_same_run(out, again)
    log = (again / "run.log").read_text()
    assert f"restart {NAME} from {middle.name}" in log


# ---------------------------------------------------------------------- (b, c) signals

END = 0.06
SIGNAL_CASE = sets(
    "particles.spacing=0.01",
    "output.interval=0.005",
    "checkpoint.interval=0.005",
    "checkpoint.keep=3",
)


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("uninterrupted") / "run"
    sphcli_here("run", DEFAULT_CASE, *SIGNAL_CASE, "--end", END, "-q", "-o", out)
    return out


def start_long_run(exe: str, out: Path) -> subprocess.Popen:
    """A run that would go on far past END, in the background."""
    return subprocess.Popen(
        [exe, "run", str(DEFAULT_CASE), *SIGNAL_CASE, "--end", "5", "-q", "-o", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def wait_for(condition, proc: subprocess.Popen, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if proc.poll() is not None:
            out, err = proc.communicate()
            pytest.fail(f"the run ended early ({proc.returncode}):\n{out}\n{err}")
        if time.monotonic() > deadline:
            proc.kill()
            proc.wait()
            pytest.fail("no progress from the run within the time limit")
        time.sleep(0.02)


def frame_count(out: Path) -> int:
    try:
        return len(pvd_times(out))
    except (FileNotFoundError, ET.ParseError):
        return 0


def test_sigint_checkpoints_and_restart_finishes_exactly(uninterrupted, tmp_path, sphcli_exe):
    out = tmp_path / "sigint"
    proc = start_long_run(sphcli_exe, out)
    wait_for(lambda: frame_count(out) >= 3, proc)  # t >= 0.01: the time loop runs
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr

    record = json.loads((out / "run.json").read_text())
    assert record["status"] == "interrupted"
    assert "signal 2" in record["exit_reason"]
    stopped = record["time"]
    assert 0.01 <= stopped < END, "interrupt came too late to test the restart"
    state, _ = read_checkpoint(newest_checkpoint(out))
    assert state.time == stopped and state.step == record["steps"]

    sphcli_here("restart", out, "--end", END, "-q")
    assert_same_run(uninterrupted, out)
    assert json.loads((out / "run.json").read_text())["restarted_from"]


def test_sigkill_then_restart_from_newest_checkpoint(uninterrupted, tmp_path, sphcli_exe):
    out = tmp_path / "sigkill"
    proc = start_long_run(sphcli_exe, out)
    manager = CheckpointManager(out / "checkpoints", NAME)
    wait_for(lambda: frame_count(out) >= 4 and len(manager.list()) >= 2, proc)
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=60)
    assert proc.returncode == -signal.SIGKILL
    assert json.loads((out / "run.json").read_text())["status"] == "running"
    newest = newest_checkpoint(out)
    killed_at, _ = read_checkpoint(newest)
    assert killed_at.time < END, "kill came too late to test the restart"

    sphcli_here("restart", out, "--end", END, "-q")
    assert f"from {newest.name}" in (out / "run.log").read_text()
    assert_same_run(uninterrupted, out)
    for name, text in probe_files(out).items():
        times = [line.split(",", 1)[0] for line in text.splitlines()[1:]]
        assert len(times) == len(set(times)), f"{name}: a time is written twice"
