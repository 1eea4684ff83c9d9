"""A study's result folder as the state of its run: finished cases, the cases being computed, the lock.

The folder is the state (file names: :mod:`pig_exudyn.results.layout`):

* a **finished case** is a case folder holding ``case.json`` (:class:`CaseRecord`: the summary
  entry, the hash of the resolved configuration it was run with, versions, time, and the size and
  SHA-256 of every file the case wrote, :mod:`~pig_exudyn.results.integrity`) and those files as
  they were written. ``case.json`` is written last, so a case folder without it is unfinished and is
  run again; so is a case whose file is missing or differs from its record (damaged), and the run
  says so. A record written before digests existed promises the time series of an ok case
  (``timeseries.parquet`` or an older folder's ``timeseries.csv``, unless it was run with
  ``output.timeseries: none``), which must be readable;
* a case is computed in ``.partial/<case>-<token>/`` and moved into place when it ends: one rename
  for a new case; for a case folder that exists, its record is removed first, the files ``run``
  writes (:data:`~pig_exudyn.results.layout.CASE_RUN_FILES`) are replaced one by one and the record
  comes back last. Files that ``run`` does not write (an animation made by ``pig-exudyn animate``)
  are never touched;
* ``.pig-exudyn.lock`` holds the PID of the run writing into the folder (:class:`StudyLock`): a
  second run into the same folder is refused; the lock of a run that died is taken over with a
  warning.

So a run killed at any moment leaves whole cases only, and the next run (``--resume``) finds them.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import os
import shutil
import socket
import uuid
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pig_exudyn.errors import ConfigError
from pig_exudyn.results.files import remove_entry, write_json_atomic, write_text_atomic
from pig_exudyn.results.integrity import FILES_KEY, check_seal, digest_files, files_problem, parse_files, sealed
from pig_exudyn.results.layout import (
    CASE_FILE,
    CASE_RUN_FILES,
    LOCK_FILE,
    STAGING_DIR,
    STUDY_FILE,
    STUDY_RUN_FILES,
)
from pig_exudyn.results.out_folder import Owner, claim_out_folder
from pig_exudyn.results.summary import CaseSummary
from pig_exudyn.results.timeseries import SERIES_FORMATS, TimeSeries, case_series_file

log = logging.getLogger("pig_exudyn")


# ---------------------------------------------------------------- a finished case


@dataclass(frozen=True)
class CaseRecord:
    """``case.json``: a finished case's summary entry and the configuration it was run with."""

    entry: CaseSummary
    config_hash: str  #: hash of the resolved configuration (PigConfig.config_hash)
    created: str | None = None  #: ISO 8601, UTC, when the case finished
    versions: dict[str, str] = field(default_factory=dict)  #: package -> version of the run
    #: the series format written (``output.timeseries``: parquet, csv, none); None in older records
    timeseries: str | None = None
    #: file name -> {"size": bytes, "sha256": hex} of each file the case wrote; empty in older records
    files: dict[str, dict[str, Any]] = field(default_factory=dict)

    @property
    def name(self) -> str:
        """The case name (of its summary entry)."""
        return self.entry.name

    def to_dict(self) -> dict[str, Any]:
        """Return the record as ``case.json`` holds it.

        Returns
        -------
        dict of str to any
            ``case``, ``config_hash``, ``created``, ``versions``, ``summary`` and, when known,
            ``timeseries`` and ``files`` (then sealed, :func:`~pig_exudyn.results.integrity.sealed`).
        """
        data = {
            "case": self.entry.name,
            "config_hash": self.config_hash,
            "created": self.created,
            "versions": dict(self.versions),
            "summary": self.entry.to_dict(),
        }
        if self.timeseries is not None:  # older readers never see the key they do not know
            data["timeseries"] = self.timeseries
        if self.files:  # a record of the files is sealed too (older records have neither)
            data[FILES_KEY] = {name: dict(digest) for name, digest in self.files.items()}
            data = sealed(data)
        return data

    @classmethod
    def from_dict(cls, data: Any, where: str) -> CaseRecord:
        """Read a parsed ``case.json``; raise ConfigError where it is not one.

        Parameters
        ----------
        data : any
            The parsed JSON.
        where : str
            The file the data came from, named in an error.

        Returns
        -------
        CaseRecord
            The record (a missing or unknown ``timeseries`` format becomes None, missing ``files`` empty).

        Raises
        ------
        ConfigError
            ``data`` is not a mapping with a ``config_hash`` string, or its summary entry or its
            ``files`` is invalid.
        """
        if not isinstance(data, dict) or not isinstance(data.get("config_hash"), str):
            raise ConfigError("not a case record (needs config_hash and summary)", source=where)
        check_seal(data, where)
        try:
            entry = CaseSummary.from_dict(data.get("summary"), "summary")
        except ConfigError as exc:
            raise ConfigError(str(exc), source=where) from None
        versions = data.get("versions") if isinstance(data.get("versions"), dict) else {}
        series = data.get("timeseries") if data.get("timeseries") in SERIES_FORMATS else None
        created = data.get("created") if isinstance(data.get("created"), str) else None
        files = parse_files(data.get(FILES_KEY), where)
        return cls(entry, data["config_hash"], created, versions, series, files)

    def with_files(self, case_folder: Path) -> CaseRecord:
        """The record with the digests of the files ``run`` wrote into ``case_folder`` (those present).

        Parameters
        ----------
        case_folder : Path
            The folder holding the case's files (its staging folder before it is committed).

        Returns
        -------
        CaseRecord
            A copy whose ``files`` are :func:`~pig_exudyn.results.integrity.digest_files` of
            :data:`~pig_exudyn.results.layout.CASE_RUN_FILES` (``case.json`` itself left out).
        """
        names = [name for name in CASE_RUN_FILES if name != CASE_FILE]
        return dataclasses.replace(self, files=digest_files(case_folder, names))

    def damage(self, case_folder: Path) -> str | None:
        """What is wrong with the files of ``case_folder`` against this record; None if it is intact.

        Every file of :attr:`files` must be there as written, and an ok case (unless it ran with
        ``timeseries: none``) must hold its time series; one the record has no digest of (an older
        record) must be readable as a series.

        Parameters
        ----------
        case_folder : Path
            The folder of the case.

        Returns
        -------
        str or None
            The problem (naming the file), or None.
        """
        problem = files_problem(case_folder, self.files)
        if problem or not self.entry.ok or self.timeseries == "none":
            return problem
        path = case_series_file(case_folder)
        if path is None:
            return "no time series (timeseries.parquet or timeseries.csv)"
        if path.name in self.files:
            return None  # as the case wrote it
        try:
            TimeSeries.read(path)
        except ConfigError as exc:
            return f"{path.name}: {str(exc).split(': ', 1)[-1]}"
        return None

    def has_its_files(self, case_folder: Path) -> bool:
        """Tell whether ``case_folder`` holds the files the record promises, intact (see :meth:`damage`).

        Parameters
        ----------
        case_folder : Path
            The folder of the case.

        Returns
        -------
        bool
            True if :meth:`damage` finds nothing wrong.
        """
        return self.damage(case_folder) is None


def read_case_record(case_folder: Path, *, finished: bool = True, quiet: bool = False) -> CaseRecord | None:
    """Return the record of a finished case; None where the folder holds no readable one (an unfinished case).

    With ``finished`` (the default) a case whose files do not match its record (:meth:`CaseRecord.damage`)
    is no finished case: a warning names the file, and a resume runs the case again. With
    ``finished=False`` the record is returned whatever its files.

    Parameters
    ----------
    case_folder : Path
        The folder of the case.
    finished : bool
        Require the files the record promises, intact.
    quiet : bool
        Log nothing (a caller that asks again after the run has said what is damaged).

    Returns
    -------
    CaseRecord or None
        The record; None if missing, damaged (logged), of another case, or (with ``finished``)
        with missing or damaged files (logged).
    """
    path = Path(case_folder) / CASE_FILE
    try:
        record = CaseRecord.from_dict(json.loads(path.read_text(encoding="utf-8")), str(path))
    except FileNotFoundError:
        return None
    except (OSError, ValueError, ConfigError) as exc:  # UnicodeDecodeError and JSONDecodeError are ValueErrors
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        if not quiet:  # a ConfigError's message starts with the file already
            where = "" if isinstance(exc, ConfigError) else f"{path}: "
            log.warning("case %s is damaged: %s%s; it is run again", path.parent.name, where, reason)
        return None
    if record.name != Path(case_folder).name:
        if not quiet:
            log.warning("%s names case %r; the case is run again", path, record.name)
        return None
    problem = record.damage(case_folder) if finished else None
    if problem is None:
        return record
    if not quiet and (record.files or case_series_file(case_folder) is not None):
        log.warning("case %s is damaged: %s; it is run again", record.name, problem)
    # else a committed result without its (uncommitted) time series: simply not finished here
    return None


# ---------------------------------------------------------------- what an --out path is


def prepare_study_folder(
    out_dir: Path, *, force: bool = False, resume: bool = False, owner: Owner | None = None
) -> Path:
    """Check that ``run`` may write into ``out_dir`` and create it; nothing is removed here.

    The rule is :func:`~pig_exudyn.results.out_folder.claim_out_folder`'s (one for every command):
    a missing folder is created; an existing study folder needs ``resume`` (continue it) or
    ``force`` (replace its results), and must be ``owner``'s; an empty folder needs one of them
    too; anything else - a file, a link, a folder that is not a study folder - is refused even
    with ``force``.

    Parameters
    ----------
    out_dir : Path
        The result folder.
    force : bool
        Replace the results of an existing study folder.
    resume : bool
        Continue an existing study folder (keep its finished cases).
    owner : Owner, optional
        The study that runs (its name and cases); another study's folder is refused.

    Returns
    -------
    Path
        ``out_dir``, created and writable.

    Raises
    ------
    ConfigError
        The folder may not be used, or cannot be created (the message names ``--out``).
    """
    out_dir = Path(out_dir)
    claim_out_folder(out_dir, "run", force=force, resume=resume, owner=owner)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        probe = out_dir / f".write-test-{os.getpid()}"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise ConfigError(f"cannot write the result folder {out_dir} ({exc.strerror or exc})", key="--out") from None
    return out_dir


# ---------------------------------------------------------------- the lock


class StudyLock:
    """``.pig-exudyn.lock`` in a study folder: held by one run at a time.

    The file holds the PID and host of its run. Where the operating system offers advisory locks
    (``fcntl``), the lock is also held as one on the open file, which the system releases when the
    process dies however it dies; elsewhere a lock whose PID is no longer running is stale.

    Raises
    ------
    ConfigError
        (on :meth:`acquire`) another run, still alive, holds the lock.
    """

    def __init__(self, folder: Path):
        self.path = Path(folder) / LOCK_FILE
        self._fd: int | None = None

    def acquire(self) -> StudyLock:
        for _ in range(5):  # retried only when another run replaced the file between open and lock
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            holder = _read_holder(fd)
            locked = _try_lock(fd)
            if locked is False or (locked is None and holder.get("pid") and _alive(holder)):
                os.close(fd)
                raise ConfigError(
                    f"another run ({_describe(holder)}) is writing into {self.path.parent}; wait for it "
                    f"or stop it (a lock of a run that died is taken over)",
                    key="--out",
                )
            if _same_file(fd, self.path):
                break
            os.close(fd)
        else:
            raise ConfigError(f"cannot take the lock {self.path}", key="--out")
        if holder and holder.get("pid") != os.getpid():
            log.warning("taking over the lock of a run that is gone (%s) in %s", _describe(holder), self.path.parent)
        os.ftruncate(fd, 0)
        os.write(fd, json.dumps({"pid": os.getpid(), "host": socket.gethostname()}).encode())
        os.fsync(fd)
        self._fd = fd
        return self

    def release(self) -> None:
        if self._fd is None:
            return
        try:
            self.path.unlink(missing_ok=True)
        finally:
            os.close(self._fd)  # closing drops the advisory lock
            self._fd = None

    def __enter__(self) -> StudyLock:
        return self.acquire()

    def __exit__(self, *_) -> None:
        self.release()


def _fcntl():
    try:
        import fcntl
    except ImportError:  # Windows: the PID check alone
        return None
    return fcntl


def _try_lock(fd: int) -> bool | None:
    """True: locked; False: another process holds it; None: no advisory locks here (check the PID)."""
    fcntl = _fcntl()
    if fcntl is None:
        return None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        return True
    except BlockingIOError:
        return False
    except OSError:  # e.g. a network file system without locks
        return None


def _same_file(fd: int, path: Path) -> bool:
    try:
        return os.fstat(fd).st_ino == os.stat(path).st_ino
    except OSError:
        return False


def _read_holder(fd: int) -> dict[str, Any]:
    try:
        data = json.loads(os.read(fd, 4096).decode() or "{}")
    except (OSError, ValueError, UnicodeDecodeError):
        return {"pid": None}
    os.lseek(fd, 0, os.SEEK_SET)
    return data if isinstance(data, dict) else {"pid": None}


def _alive(holder: dict[str, Any]) -> bool:
    """Whether the run named in a lock file still runs (used where there are no advisory locks)."""
    if holder.get("host") not in (None, socket.gethostname()):
        return True  # a run on another machine: it cannot be checked from here
    pid = holder.get("pid")
    if not isinstance(pid, int):
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True
    return True


def _describe(holder: dict[str, Any]) -> str:
    return f"PID {holder.get('pid')}" + (f" on {holder['host']}" if holder.get("host") else "")


# ---------------------------------------------------------------- the folder


class StudyFolder:
    """The result folder of a study run (see the module docstring).

    Parameters
    ----------
    root : Path
        The result folder.
    """

    def __init__(self, root: Path):
        self.root = Path(root)

    @property
    def staging_root(self) -> Path:
        """The hidden folder in which unfinished cases are computed."""
        return self.root / STAGING_DIR

    def lock(self) -> StudyLock:
        """Return the lock of this folder (one run at a time).

        Returns
        -------
        StudyLock
            The lock on ``root``, not yet acquired.
        """
        return StudyLock(self.root)

    def clean_staging(self) -> int:
        """Remove the cases a dead run left unfinished (call with the lock held).

        Returns
        -------
        int
            How many unfinished cases were removed.
        """
        if self.staging_root.is_symlink():  # not ours: the link goes, what it points to stays
            remove_entry(self.staging_root)
            return 0
        if not self.staging_root.is_dir():
            return 0
        count = sum(1 for _ in self.staging_root.iterdir())
        remove_entry(self.staging_root)
        return count

    def staging_path(self, name: str) -> Path:
        """Return a new folder path (not yet created) in which case ``name`` is computed.

        Parameters
        ----------
        name : str
            The case name.

        Returns
        -------
        Path
            A unique path under :attr:`staging_root`.
        """
        return self.staging_root / f"{name}-{uuid.uuid4().hex[:8]}"

    def write_study_file(self, text: str) -> None:
        """Write the study file (the study YAML as run) atomically into the folder.

        Parameters
        ----------
        text : str
            The file's content.
        """
        write_text_atomic(self.root / STUDY_FILE, text)

    def case_folders(self) -> Iterator[Path]:
        """Every visible sub-folder (a case folder, finished or not); a symbolic link is none, never followed."""
        for path in sorted(self.root.iterdir()):
            if path.is_symlink():
                continue
            if path.is_dir() and not path.name.startswith(".") and path.name not in STUDY_RUN_FILES:
                yield path

    def finished(self, *, quiet: bool = False) -> dict[str, CaseRecord]:
        """Return case name -> record of every finished case in the folder.

        Parameters
        ----------
        quiet : bool
            Leave the damaged cases unnamed (they are named where the run decides what to run).

        Returns
        -------
        dict of str to CaseRecord
            The finished cases (see :func:`read_case_record`), by name.
        """
        records = {}
        for path in self.case_folders():
            record = read_case_record(path, quiet=quiet)
            if record is not None:
                records[record.name] = record
        return records

    def commit(self, staging: Path, record: CaseRecord) -> Path:
        """Move a computed case into place with its record (see the module docstring).

        Parameters
        ----------
        staging : Path
            The staging folder the case was computed in.
        record : CaseRecord
            The case's record, written last as ``case.json``.

        Returns
        -------
        Path
            The case's folder in the result folder.
        """
        staging.mkdir(parents=True, exist_ok=True)
        write_json_atomic(staging / CASE_FILE, record.with_files(staging).to_dict())  # what it wrote, as written
        target = self.root / record.name
        if target.is_symlink():  # never written through: the link is replaced, what it points to is not touched
            log.warning("replaced the link %s (to %s) by the case's folder", target, os.readlink(target))
            target.unlink()
        if not target.exists():
            os.replace(staging, target)
            return target
        (target / CASE_FILE).unlink(missing_ok=True)  # unfinished from here until the record is back
        for name in CASE_RUN_FILES:
            if name != CASE_FILE:
                _move_or_remove(staging / name, target / name)
        os.replace(staging / CASE_FILE, target / CASE_FILE)
        shutil.rmtree(staging, ignore_errors=True)
        return target

    def discard(self, staging: Path) -> None:
        """Remove a staging folder (a case that is not committed).

        Parameters
        ----------
        staging : Path
            The staging folder to remove.
        """
        shutil.rmtree(staging, ignore_errors=True)

    def forget_results(self, keep_cases: set[str]) -> None:
        """For ``--force``: drop every case record and the study outputs; files ``run`` does not write stay.

        Case folders of ``keep_cases`` lose only their record (their files are replaced as the cases
        finish); other case folders lose the files ``run`` writes, and go when nothing else is left.
        A symbolic link is no case folder: it is never followed, what it points to is never touched.

        Parameters
        ----------
        keep_cases : set of str
            The cases of the new run.
        """
        for path in self.case_folders():
            (path / CASE_FILE).unlink(missing_ok=True)
            if path.name in keep_cases:
                continue
            for name in CASE_RUN_FILES:
                (path / name).unlink(missing_ok=True)
            try:
                path.rmdir()
            except OSError:
                log.warning(
                    "kept %s: it holds files pig-exudyn run did not write (%s)",
                    path,
                    ", ".join(sorted(p.name for p in path.iterdir())[:5]),
                )
        for name in STUDY_RUN_FILES:
            if name != STUDY_FILE:
                remove_entry(self.root / name)  # a link: the link only


def _move_or_remove(source: Path, target: Path) -> None:
    if source.exists():
        os.replace(source, target)
    else:
        target.unlink(missing_ok=True)
