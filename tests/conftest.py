"""Shared fixtures: the ``sphcli`` console script, run in a subprocess."""

import subprocess
import sys
from pathlib import Path

import pytest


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
