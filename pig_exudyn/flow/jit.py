"""Numba compilation of the package's kernels: cached on disk where numba finds a place to write.

Every compiled kernel of the package (``flow`` and, through it, ``model``) is decorated here, so the
fallback is one place. Numba keeps its cache beside the source, else in the user's cache folder
(or ``NUMBA_CACHE_DIR`` when set); a read-only install run under an unwritable HOME has neither, and
``numba.njit(cache=True)`` then raises at import ("cannot cache function ...: no locator
available"). Such a kernel is compiled without a cache instead: it runs, compiled afresh in each
process; set ``NUMBA_CACHE_DIR`` to a writable folder to keep the compiled code.

Numba checks a cached kernel against its own source file only: a kernel that calls a kernel of
another module (the ring's and the tree's forces call the contact law of
:mod:`pig_exudyn.model.contact_vectorised`, which compiles the wall of :mod:`pig_exudyn.geometry`)
would keep running the old callee after that module changed. So the cache lives in a folder named
by :func:`kernel_source_hash`, a hash of every source a kernel may call: any change to them starts a
fresh cache (``<NUMBA_CACHE_DIR or ~/.cache>/pig_exudyn-numba/<hash>``), set once when this module
is imported.
"""

from __future__ import annotations

import hashlib
import logging
import os
from collections.abc import Callable
from pathlib import Path

import numba

log = logging.getLogger("pig_exudyn")

#: the package's parts a compiled kernel may call, relative to the package folder
KERNEL_SOURCES = ("flow", "model", "geometry")
PACKAGE_ROOT = Path(__file__).resolve().parent.parent


def kernel_source_hash(root: Path = PACKAGE_ROOT) -> str:
    """A hash of every source a kernel may call (:data:`KERNEL_SOURCES` below ``root``): 16 hex digits.

    Parameters
    ----------
    root : pathlib.Path
        The package folder.

    Returns
    -------
    str
        SHA-256 of the files' relative paths and bytes, in path order, cut to 16 hex digits.
    """
    files = []
    for entry in KERNEL_SOURCES:
        path = root / entry
        files += sorted(path.rglob("*.py")) if path.is_dir() else [path] if path.is_file() else []
    digest = hashlib.sha256()
    for path in sorted(files):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _use_source_keyed_cache() -> None:
    """Point numba's cache at a folder named by :func:`kernel_source_hash` (left as it is where none can be made)."""
    base = os.environ.get("NUMBA_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "pig_exudyn-numba"
    )
    folder = Path(base) / kernel_source_hash()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:  # an unwritable home: numba's own locators (and the fallback of njit) decide
        return
    numba.config.CACHE_DIR = str(folder)


_use_source_keyed_cache()

#: numba's words when no cache locator accepts a function's file (numba.core.caching.CacheImpl)
NO_LOCATOR = "no locator available"


def njit(**options) -> Callable[[Callable], Callable]:
    """``numba.njit(cache=True, **options)``, compiled without a cache when numba has nowhere to keep one.

    Parameters
    ----------
    **options
        Further options of :func:`numba.njit` (e.g. ``error_model="numpy"``).

    Returns
    -------
    callable
        The decorator: it returns the compiled dispatcher of the function it is given.
    """

    def decorate(function: Callable) -> Callable:
        try:
            return numba.njit(cache=True, **options)(function)
        except RuntimeError as exc:
            if NO_LOCATOR not in str(exc):
                raise
        log.debug("numba: no writable cache for %s; compiled in each process", function.__qualname__)
        return numba.njit(cache=False, **options)(function)

    return decorate
