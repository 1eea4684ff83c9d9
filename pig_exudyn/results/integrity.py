"""A finished case proves itself: the size and SHA-256 of every file it wrote, kept in its ``case.json``.

When a case finishes, its record (:class:`~pig_exudyn.results.study_folder.CaseRecord`, written last)
holds ``files``: file name -> ``{"size": bytes, "sha256": hex digest}`` of each file ``run`` wrote into
the case folder (``config.json``, the time series, ``solution.sol``). Before a file is trusted it is
checked against that entry:

* ``--resume`` runs a case again whose file is missing, of another size or of another digest, and
  says so (:func:`files_problem`);
* ``report`` and ``animate`` refuse such a file, one line naming it (:func:`check_recorded_file`).

The record holds a digest of itself too (``record_sha256``, :func:`sealed`), so a changed byte of
``case.json`` that leaves valid JSON is found as well.

Folders written before records held digests (among them the committed ``results/``) have neither:
their files are trusted as far as they parse. The readers of the time series, ``case.json``,
``summary.json`` and ``config.json`` refuse a file they cannot read, naming it, and a resume reads
an older case's series before it keeps the case. ``summary.json`` holds no digest: ``run`` writes it
again from the case records at the end of every run.

SHA-256 reads a file once at several hundred MB/s, small beside the seconds to minutes a case takes
to compute; the size is compared first, so a truncated file is found without reading it.
"""

from __future__ import annotations

import hashlib
import json
import re
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from pig_exudyn.errors import ConfigError, clip, echo
from pig_exudyn.results.layout import CASE_FILE

FILES_KEY = "files"  #: key of ``case.json`` holding the file digests
SEAL_KEY = "record_sha256"  #: key of ``case.json`` holding the digest of the record itself (:func:`sealed`)
_CHUNK = 1 << 20  #: [bytes] read at a time while hashing
_HEX64 = re.compile(r"[0-9a-f]{64}")


def file_digest(path: Path) -> dict[str, Any]:
    """The size and SHA-256 of a file, as ``case.json`` records them.

    Parameters
    ----------
    path : Path
        A regular file.

    Returns
    -------
    dict
        ``{"size": bytes, "sha256": 64 lowercase hexadecimal digits}``.
    """
    digest = hashlib.sha256()
    size = 0
    with Path(path).open("rb") as handle:
        while chunk := handle.read(_CHUNK):
            digest.update(chunk)
            size += len(chunk)
    return {"size": size, "sha256": digest.hexdigest()}


def digest_files(folder: Path, names: Iterable[str]) -> dict[str, dict[str, Any]]:
    """The digest (:func:`file_digest`) of each of ``names`` that is a file in ``folder``.

    Parameters
    ----------
    folder : Path
        A case folder (or the staging folder a case is computed in).
    names : iterable of str
        File names inside ``folder``; those missing are left out.

    Returns
    -------
    dict of str to dict
        File name -> digest, in the order of ``names``.
    """
    folder = Path(folder)
    return {name: file_digest(folder / name) for name in names if (folder / name).is_file()}


def files_problem(folder: Path, files: Mapping[str, Mapping[str, Any]]) -> str | None:
    """What is wrong with the files of ``folder`` against their recorded digests; None if every one matches.

    Parameters
    ----------
    folder : Path
        The case folder.
    files : mapping
        File name -> recorded digest (:func:`parse_files`).

    Returns
    -------
    str or None
        The first problem found (naming the file), or None.
    """
    for name, recorded in files.items():
        problem = _file_problem(Path(folder) / name, recorded)
        if problem:
            return f"{name} {problem}"
    return None


def _file_problem(path: Path, recorded: Mapping[str, Any]) -> str | None:
    """How ``path`` differs from its recorded digest (worded to follow the file's name); None if it does not."""
    if not path.is_file():
        return f"is missing ({recorded['size']} bytes when the case finished)"
    size = path.stat().st_size
    if size != recorded["size"]:
        return f"has {size} bytes, {recorded['size']} when the case finished (truncated or replaced)"
    if file_digest(path)["sha256"] != recorded["sha256"]:
        return f"is not the file the case wrote (its SHA-256 differs from the one in {CASE_FILE})"
    return None


def parse_files(value: Any, where: str) -> dict[str, dict[str, Any]]:
    """Check the ``files`` entry of a parsed ``case.json``; an absent one (an older record) is empty.

    Parameters
    ----------
    value : any
        The parsed value of ``files`` (None when the record has none).
    where : str
        The file it came from, named in an error.

    Returns
    -------
    dict of str to dict
        File name -> ``{"size": int, "sha256": str}``.

    Raises
    ------
    ConfigError
        Not a mapping of plain file names to a size (a whole number of bytes) and a SHA-256.
    """
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise ConfigError(f"{echo(value)} must map file names to their size and sha256", source=where, key=FILES_KEY)
    files = {}
    for name, entry in value.items():
        key = f"{FILES_KEY}.{name}"
        if not name or "/" in name or "\\" in name or name in (".", ".."):
            raise ConfigError("must be a file name inside the case folder", source=where, key=key)
        size = entry.get("size") if isinstance(entry, dict) else None
        sha = entry.get("sha256") if isinstance(entry, dict) else None
        if isinstance(size, bool) or not isinstance(size, int) or size < 0:
            raise ConfigError(f"{echo(entry)} needs size, a whole number of bytes", source=where, key=key)
        if not isinstance(sha, str) or not _HEX64.fullmatch(sha):
            raise ConfigError(f"{echo(entry)} needs sha256, 64 hexadecimal digits", source=where, key=key)
        files[name] = {"size": size, "sha256": sha}
    return files


def recorded_files(case_folder: Path) -> dict[str, dict[str, Any]]:
    """The digests ``case.json`` of ``case_folder`` records; empty if it records none or cannot be read.

    A ``case.json`` that cannot be read records nothing here: it is its own reader's to refuse.

    Parameters
    ----------
    case_folder : Path
        A case folder.

    Returns
    -------
    dict of str to dict
        File name -> digest.
    """
    path = Path(case_folder) / CASE_FILE
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        return parse_files(data.get(FILES_KEY) if isinstance(data, dict) else None, str(path))
    except (OSError, ValueError, ConfigError):  # UnicodeDecodeError and JSONDecodeError are ValueErrors
        return {}


def check_recorded_file(path: Path) -> None:
    """Refuse ``path`` if the ``case.json`` beside it records another size or digest for it.

    Parameters
    ----------
    path : Path
        A file of a case folder (its time series, ``config.json``, ``solution.sol``).

    Raises
    ------
    ConfigError
        The file differs from the one the case wrote (the message names it); nothing is raised for a
        file the record does not list (a folder written before digests were recorded).
    """
    path = Path(path)
    recorded = recorded_files(path.parent).get(path.name)
    problem = _file_problem(path, recorded) if recorded else None
    if problem:
        raise ConfigError(f"damaged: it {problem}; run the case again (pig-exudyn run ... --resume)", source=str(path))


def read_checked_json(path: Path) -> Any:
    """Parse a JSON file of a case folder (``config.json``), refused if damaged; one line naming the file.

    Parameters
    ----------
    path : Path
        The JSON file.

    Returns
    -------
    any
        The parsed value.

    Raises
    ------
    ConfigError
        The file differs from the one its case recorded (:func:`check_recorded_file`), is missing,
        or is not UTF-8 JSON.
    """
    path = Path(path)
    check_recorded_file(path)
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ConfigError("no such file", source=str(path)) from None
    except (OSError, ValueError) as exc:  # UnicodeDecodeError and JSONDecodeError are ValueErrors
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ConfigError(
            f"damaged {path.name}, not readable as JSON ({clip(reason, 160)})", source=str(path)
        ) from None


def sealed(data: dict[str, Any]) -> dict[str, Any]:
    """``data`` (a record for ``case.json``) with :data:`SEAL_KEY`: the SHA-256 of the rest of it.

    So the record proves itself as it proves the files: a changed byte that leaves valid JSON (a
    digit of a peak, of a size) no longer passes for the record the case wrote.

    Parameters
    ----------
    data : dict
        The record, JSON-serialisable (numpy scalars allowed).

    Returns
    -------
    dict
        A copy with ``record_sha256`` added (replaced if present).
    """
    rest = {k: v for k, v in data.items() if k != SEAL_KEY}
    return {**rest, SEAL_KEY: _seal_of(rest)}


def check_seal(data: Any, where: str) -> None:
    """Refuse a parsed record whose :data:`SEAL_KEY` does not match it; a record without one (older) passes.

    Parameters
    ----------
    data : any
        The parsed ``case.json``.
    where : str
        The file, named in an error.

    Raises
    ------
    ConfigError
        The record was changed after it was written.
    """
    if not isinstance(data, dict) or SEAL_KEY not in data:
        return
    if data[SEAL_KEY] != _seal_of({k: v for k, v in data.items() if k != SEAL_KEY}):
        raise ConfigError(f"changed since the case wrote it (its {SEAL_KEY} does not match)", source=where)


def _seal_of(data: dict[str, Any]) -> str:
    """SHA-256 of ``data`` as canonical JSON (sorted keys, no spaces), after one JSON round trip."""
    plain = json.loads(json.dumps(data, default=_plain))  # as a reader will parse it back: tuples lists, keys str
    return hashlib.sha256(json.dumps(plain, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def _plain(value: Any) -> Any:
    if hasattr(value, "item"):  # a numpy scalar
        return value.item()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")
