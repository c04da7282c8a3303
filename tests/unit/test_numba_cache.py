"""The digest-keyed numba cache folder (sphcli/kernel_cache.py)."""

from pathlib import Path

from numba.core import config

import sphcli
from sphcli.kernel_cache import _DEFINES_KERNELS, numba_cache_dir

KERNEL = "from numba import njit\n\n\n@njit(cache=True)\ndef row(k):\n    return k + {}\n"


def _package(root: Path, reach: int, cli_source: str = "") -> Path:
    (root / "physics").mkdir(parents=True)
    (root / "__init__.py").write_text('"""a package"""\n')
    (root / "cli.py").write_text(f"import numba\n{cli_source}")
    (root / "physics" / "pairs.py").write_text(KERNEL.format(reach))
    (root / "physics" / "fluid.py").write_text(KERNEL.format(0))
    return root


def test_a_change_to_a_kernel_module_names_a_new_cache(tmp_path):
    one = _package(tmp_path / "one", 1)
    same = _package(tmp_path / "same", 1, cli_source="# another option\n")
    other = _package(tmp_path / "other", 2)
    base = str(tmp_path / "cache")
    # a module without kernels (cli.py here) changes no kernel
    assert numba_cache_dir(one, base).name == numba_cache_dir(same, base).name
    assert numba_cache_dir(one, base) != numba_cache_dir(other, base)
    assert numba_cache_dir(one, base).parent == tmp_path / "cache"
    assert numba_cache_dir(one, None).parent == one / "__pycache__" / "numba"


def test_kernels_are_cached_under_the_digest_of_the_sources():
    import sphcli.physics.pairs  # noqa: F401  (a kernel package, imported)

    root = Path(sphcli.__file__).parent
    assert Path(config.CACHE_DIR).name == numba_cache_dir(root, None).name
    assert Path(config.CACHE_DIR).is_dir()


def test_every_kernel_module_sits_in_a_package_that_keys_the_cache_first():
    root = Path(sphcli.__file__).parent
    packages = set()
    for path in root.rglob("*.py"):
        if _DEFINES_KERNELS.search(path.read_bytes()):
            packages.add(path.parent)
    assert packages and root not in packages
    for package in packages:
        first = (package / "__init__.py").read_text()
        assert "from sphcli import kernel_cache" in first, package
