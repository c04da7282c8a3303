"""Ctrl-C at any moment of ``sphcli run`` (issue 11): exit status 130 with one line and
no traceback, and ``run.json`` saying ``interrupted`` once the run directory exists.
Interrupts inside the time loop (a checkpoint, then a bit-exact restart) are tested in
tests/regression/test_restart.py."""

import contextlib
import json
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest

import sphcli.runner as runner
from sphcli.case import load_case

CASE = Path(__file__).parents[2] / "cases" / "dam_break_2d.yaml"


def test_ctrl_c_while_python_loads_exits_130_with_one_line(sphcli_exe, tmp_path):
    proc = subprocess.Popen(
        [sphcli_exe, "run", str(CASE), "-o", str(tmp_path / "run"), "-q"],
        stderr=subprocess.PIPE,
        text=True,
        # a shell's background job ignores SIGINT: give it the default handler
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    time.sleep(0.1)  # numba, pydantic and the solver take longer than this to import
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert stderr.strip() == "interrupted"


def _interrupted_set_up(monkeypatch, tmp_path, fill) -> tuple[int, dict]:
    monkeypatch.setattr(runner, "build_state", fill)
    case = load_case(CASE)
    status = runner.start_run(case, tmp_path / "run", quiet=True)
    return status, json.loads((tmp_path / "run" / "run.json").read_text())


def test_ctrl_c_while_filling_records_an_interrupted_run(monkeypatch, tmp_path, capsys):
    def fill(case, config):
        os.kill(os.getpid(), signal.SIGINT)
        pytest.fail("the interrupt did not stop the set-up")

    status, record = _interrupted_set_up(monkeypatch, tmp_path, fill)
    assert status == runner.EXIT_INTERRUPTED
    assert record["status"] == "interrupted" and record["steps"] == 0
    assert "set-up" in record["exit_reason"]
    assert capsys.readouterr().err.strip().count("\n") == 0  # one line


def test_a_swallowed_interrupt_still_stops_the_run_before_its_loop(monkeypatch, tmp_path):
    """llvmlite calls back into Python while numba compiles; a KeyboardInterrupt raised
    there is printed as "Exception ignored" and lost. The run must stop all the same."""
    real_fill = runner.build_state

    def fill(case, config):
        with contextlib.suppress(KeyboardInterrupt):  # as a ctypes callback does
            os.kill(os.getpid(), signal.SIGINT)
        return real_fill(case, config)

    status, record = _interrupted_set_up(monkeypatch, tmp_path, fill)
    assert status == runner.EXIT_INTERRUPTED
    assert record["status"] == "interrupted"
    assert not list((tmp_path / "run").glob("frames/*.vtu")), "the time loop ran"
