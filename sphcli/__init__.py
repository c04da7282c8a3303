"""sphcli: Smoothed Particle Hydrodynamics from the command line.

Importing the package first points numba's kernel cache at a folder named by a digest
of the package's kernel sources (``numba_cache_dir``). numba keys a cached kernel on
its own source file only ("cache invalidation fails to recognize changes in symbols
defined in a different file", numba's notes on caching): the kernels of
physics/fluid.py inline ``neighbour_row`` of physics/pairs.py, and after a change to
pairs.py alone they went on running the old helper from their caches, silently wrong
(session 17: a hydrostatic tank missed neighbours and sloshed). Under the digest, a
change to any module that imports numba starts a fresh cache, as a fresh clone does;
the other modules (case files, outputs, the command line) can change without a
recompile, so a kernel must take no constant from them.
"""

import hashlib
import os
import re
import shutil
import time
from pathlib import Path

from numba.core import config as _numba_config

__version__ = "0.1.0"

#: caches of other digests unused for this long are removed [s]
STALE_CACHE_AGE = 86400.0

_IMPORTS_NUMBA = re.compile(rb"^(?:from|import) numba\b", re.MULTILINE)


def numba_cache_dir(root: Path, base: str | None) -> Path:
    """``base``/sphcli-<digest of the .py files under ``root`` that import numba>,
    ``base`` defaulting to ``root``/__pycache__/numba (``NUMBA_CACHE_DIR``, when set,
    is the base)."""
    digest = hashlib.sha1()
    for path in sorted(root.rglob("*.py")):
        source = path.read_bytes()
        if _IMPORTS_NUMBA.search(source):
            digest.update(path.relative_to(root).as_posix().encode())
            digest.update(source)
    parent = Path(base) if base else root / "__pycache__" / "numba"
    return parent / f"sphcli-{digest.hexdigest()[:16]}"


def _use_keyed_numba_cache() -> None:
    """Set numba's cache folder (before any kernel module is imported), mark it used
    now, and remove the caches of other digests that no run has used for
    ``STALE_CACHE_AGE``."""
    folder = numba_cache_dir(Path(__file__).parent, _numba_config.CACHE_DIR or None)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        os.utime(folder)
        cutoff = time.time() - STALE_CACHE_AGE
        for other in folder.parent.glob("sphcli-*"):
            if other != folder and other.stat().st_mtime < cutoff:
                shutil.rmtree(other, ignore_errors=True)
    except OSError:
        return  # a read-only install: numba falls back to its own locations
    _numba_config.CACHE_DIR = str(folder)


_use_keyed_numba_cache()
