"""The compiled kernels' cache is keyed by every source a kernel may call (flow.jit)."""

from __future__ import annotations

import shutil
from pathlib import Path

import numba

from pig_exudyn.flow import jit


def copy_package(tmp_path: Path) -> Path:
    """The package's kernel sources copied to a folder of their own."""
    root = tmp_path / "pkg"
    root.mkdir()
    for entry in jit.KERNEL_SOURCES:
        source = jit.PACKAGE_ROOT / entry
        if source.is_dir():
            shutil.copytree(source, root / entry, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(source, root / entry)
    return root


def test_a_change_to_any_callee_source_names_a_new_cache(tmp_path):
    root = copy_package(tmp_path)
    before = jit.kernel_source_hash(root)
    assert before == jit.kernel_source_hash(jit.PACKAGE_ROOT)  # the copy hashes as the package does
    # the bead's and the bore step's geometry are compiled into the ring's and the tree's forces, whose own
    # files do not change
    hashes = {before}
    for geometry in (root / "geometry" / "__init__.py", root / "geometry" / "bore_step.py"):
        geometry.write_text(geometry.read_text() + "\n# changed\n")
        hashes.add(jit.kernel_source_hash(root))
    assert len(hashes) == 3
    # a file outside the kernels' reach leaves the cache as it is
    changed = jit.kernel_source_hash(root)
    (root / "notes.txt").write_text("not a source")
    assert jit.kernel_source_hash(root) == changed


def test_numba_caches_in_the_source_keyed_folder():
    assert Path(numba.config.CACHE_DIR).name == jit.kernel_source_hash()
