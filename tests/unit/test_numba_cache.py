"""The digest-keyed numba cache folder (sphcli/__init__.py)."""

from pathlib import Path

from numba.core import config

import sphcli
from sphcli import numba_cache_dir


def _package(root: Path, pairs_source: str, cli_source: str = "") -> Path:
    (root / "physics").mkdir(parents=True)
    (root / "__init__.py").write_text('"""a package"""\n')
    (root / "cli.py").write_text(f"import click\n{cli_source}")
    (root / "physics" / "pairs.py").write_text(f"from numba import njit\n{pairs_source}")
    (root / "physics" / "fluid.py").write_text("import numba\nfrom .pairs import row\n")
    return root


def test_a_change_to_a_kernel_module_names_a_new_cache(tmp_path):
    one = _package(tmp_path / "one", "REACH = 1\n")
    same = _package(tmp_path / "same", "REACH = 1\n", cli_source="# another option\n")
    other = _package(tmp_path / "other", "REACH = 2\n")
    base = str(tmp_path / "cache")
    # a module without numba (cli.py here) changes no kernel
    assert numba_cache_dir(one, base).name == numba_cache_dir(same, base).name
    assert numba_cache_dir(one, base) != numba_cache_dir(other, base)
    assert numba_cache_dir(one, base).parent == tmp_path / "cache"
    assert numba_cache_dir(one, None).parent == one / "__pycache__" / "numba"


def test_importing_sphcli_points_numba_at_the_digest_of_its_sources():
    root = Path(sphcli.__file__).parent
    assert Path(config.CACHE_DIR).name == numba_cache_dir(root, None).name
    assert Path(config.CACHE_DIR).is_dir()
