"""numba's kernel cache, in a folder named by a digest of the kernel sources.

numba keys a cached kernel on its own source file only ("cache invalidation fails to
recognize changes in symbols defined in a different file", numba's notes on caching):
the kernels of physics/fluid.py inline ``neighbour_row`` of physics/pairs.py, and after
a change to pairs.py alone they went on running the old helper from their caches,
silently wrong (session 17: a hydrostatic tank missed neighbours and sloshed). Under
``numba_cache_dir``'s digest of every module that defines a kernel (``@njit`` at the
start of a line), a change to any of them starts a fresh cache, as a fresh clone does;
the other modules (case files, outputs, the command line) change without a recompile,
so a kernel must take no constant from them.

The packages that hold kernels (geometry, physics, solver) import this module first,
so the folder is set before any kernel is decorated; importing ``sphcli`` itself stays
light (console.py answers Ctrl-C from the first moment). The folder goes to numba
through its config where numba is imported already, else through ``NUMBA_CACHE_DIR``,
which numba reads when it is first imported. Child processes inherit the variable; a
child sphcli of the same sources finds its own folder there and keeps it.
"""

import hashlib
import os
import re
import shutil
import sys
import time
from pathlib import Path

#: caches of other digests unused for this long are removed [s]
STALE_CACHE_AGE = 86400.0

_DEFINES_KERNELS = re.compile(rb"^@(?:numba\.)?njit\b", re.MULTILINE)


def numba_cache_dir(root: Path, base: str | None) -> Path:
    """``base``/sphcli-<digest of the .py files under ``root`` that define kernels>,
    ``base`` defaulting to ``root``/__pycache__/numba (``NUMBA_CACHE_DIR``, when set,
    is the base)."""
    digest = hashlib.sha1()
    for path in sorted(root.rglob("*.py")):
        source = path.read_bytes()
        if _DEFINES_KERNELS.search(source):
            digest.update(path.relative_to(root).as_posix().encode())
            digest.update(source)
    parent = Path(base) if base else root / "__pycache__" / "numba"
    return parent / f"sphcli-{digest.hexdigest()[:16]}"


def _use_keyed_numba_cache() -> None:
    """Give numba the keyed folder (module docstring), mark it used now, and remove the
    caches of other digests that no run has used for ``STALE_CACHE_AGE``."""
    numba_config = sys.modules.get("numba.core.config")
    if numba_config is not None:
        base = numba_config.CACHE_DIR
    else:
        base = os.environ.get("NUMBA_CACHE_DIR", "")
    folder = numba_cache_dir(Path(__file__).parent, base or None)
    if base and Path(base).name == folder.name:
        folder = Path(base)  # a parent sphcli process of the same sources keyed it
    try:
        folder.mkdir(parents=True, exist_ok=True)
        os.utime(folder)
        cutoff = time.time() - STALE_CACHE_AGE
        for other in folder.parent.glob("sphcli-*"):
            if other != folder and other.stat().st_mtime < cutoff:
                shutil.rmtree(other, ignore_errors=True)
    except OSError:
        return  # a read-only install: numba keeps its own locations
    if numba_config is not None:
        numba_config.CACHE_DIR = str(folder)
    else:
        os.environ["NUMBA_CACHE_DIR"] = str(folder)


_use_keyed_numba_cache()
