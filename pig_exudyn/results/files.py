"""Atomic file writes: write to a temporary file in the same folder, then rename it into place.

An interrupted write leaves the old file (or none), never a half-written one.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np


def write_text_atomic(path: Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically, with mode 0644.

    Parameters
    ----------
    path : Path
        The file to write; its parent folder is created if missing.
    text : str
        The whole content.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_file_atomic(path: Path, write: Callable[[Path], None]) -> None:
    """Call ``write(tmp)`` on a temporary path beside ``path``, then rename it into place (mode 0644).

    For writers that take a file name (Parquet); text goes through :func:`write_text_atomic`.

    Parameters
    ----------
    path : Path
        The file to write; its parent folder is created if missing.
    write : callable
        Called with the temporary path; writes the whole file there. If it raises, the temporary
        file is removed and ``path`` is untouched.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    os.close(fd)
    try:
        write(Path(tmp))
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_json_atomic(path: Path, data: Any) -> None:
    """Write ``data`` as indented JSON atomically (numpy scalars become plain numbers).

    Parameters
    ----------
    path : Path
        The JSON file to write.
    data : any
        A JSON-serialisable value (numpy scalars and arrays allowed).
    """
    write_text_atomic(path, json.dumps(data, indent=2, default=_json_default) + "\n")


def _json_default(value: Any) -> Any:
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def refuse_existing_folder(out_dir: Path, force: bool) -> None:
    """Raise ConfigError if ``out_dir`` exists and ``force`` is False (checked before any work).

    Parameters
    ----------
    out_dir : Path
        The result folder a command would write.
    force : bool
        Whether an existing folder may be replaced.

    Raises
    ------
    ConfigError
        ``out_dir`` exists and ``force`` is False (the message names ``--out``).
    """
    from pig_exudyn.errors import ConfigError

    if Path(out_dir).exists() and not force:
        raise ConfigError(f"result folder {out_dir} exists; use --force to replace it", key="--out")


def write_result_folder(out_dir: Path, write: Callable[[Path], None]) -> None:
    """Call ``write(staging)`` on a hidden sibling of ``out_dir``, then move it into place.

    An old ``out_dir`` is replaced only at that last moment; if ``write`` fails or is interrupted,
    the staging folder is removed and ``out_dir`` is untouched.

    Parameters
    ----------
    out_dir : Path
        The result folder to create or replace.
    write : callable
        Called with the staging folder; writes the folder's whole content there.
    """
    out_dir = Path(out_dir)
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(dir=out_dir.parent, prefix=f".{out_dir.name}.partial-"))
    staging.chmod(0o755)
    try:
        write(staging)
        if out_dir.exists():
            old = out_dir.with_name(f".{out_dir.name}.old-{os.getpid()}")
            os.replace(out_dir, old)
            os.replace(staging, out_dir)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(staging, out_dir)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
