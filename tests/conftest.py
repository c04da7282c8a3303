"""Shared fixtures: the ``sphcli`` console script, run in a subprocess; numba threads
shared between pytest-xdist workers."""

import os
import subprocess
import sys
from pathlib import Path

import pytest


def _share_cores_between_workers() -> None:
    """Under ``pytest -n N`` each worker runs numba on cores / N threads (at least one),
    and so do the ``sphcli`` subprocesses it starts: ``NUMBA_NUM_THREADS``, set here
    before numba is imported (numba reads it once; a later change of it fails the next
    compilation: "Cannot set NUMBA_NUM_THREADS to a different value once the threads
    have been launched"). A value the user set is kept.

    A numba parallel loop waits for its slowest thread, so N workers each running a
    thread per core oversubscribe the machine and every loop waits for a descheduled
    thread: the tethered-box validation (2D, 3,000 particles) run twice at once on 2
    cores stepped to t = 0.4 s in 38-41 s with 2 threads per run, 2.4 s with one.
    """
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    if workers > 1 and "NUMBA_NUM_THREADS" not in os.environ:
        threads = max(1, len(os.sched_getaffinity(0)) // workers)
        if "numba" in sys.modules:  # imported by a plugin: only its active threads
            sys.modules["numba"].set_num_threads(threads)
        else:
            os.environ["NUMBA_NUM_THREADS"] = str(threads)


_share_cores_between_workers()


def _script() -> str:
    """The console script beside this interpreter (the venv's), else the one on PATH."""
    script = Path(sys.executable).with_name("sphcli")
    return str(script) if script.exists() else "sphcli"


def _sphcli(*args, timeout: float = 300, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run(
        [_script(), *map(str, args)], capture_output=True, text=True, timeout=timeout
    )
    if check and proc.returncode != 0:
        pytest.fail(
            f"sphcli {' '.join(map(str, args))} exited {proc.returncode}\n"
            f"stdout:\n{proc.stdout}\nstderr:\n{proc.stderr}"
        )
    return proc


@pytest.fixture(scope="session")
def sphcli_exe() -> str:
    """Path of the ``sphcli`` console script (for ``subprocess.Popen``)."""
    return _script()


@pytest.fixture(scope="session")
def run_sphcli():
    """``run_sphcli(*args, timeout=300, check=True)``: ``sphcli ARGS`` in a subprocess;
    with ``check`` the test fails (showing stdout and stderr) unless it exits 0."""
    return _sphcli
