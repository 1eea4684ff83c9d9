"""Which ``--out`` a command may write into, and what it may replace: one rule for every command.

``run``, ``modes``, ``calibrate``, ``fidelity`` and ``report`` all ask :func:`claim_out_folder`
before any work:

* a missing folder is the command's to create;
* a file, a symbolic link, an ordinary folder or another command's result folder is never
  replaced, not even with ``--force`` (a link is never followed: what it points to lies outside);
* an empty folder or a result folder of the same command is replaced only with ``--force``
  (``run`` also continues one with ``--resume``; ``report`` needs a ``run`` folder and no flag);
* a result folder belongs to what made it (the study's name and cases, a calibration's name): a
  ``--force`` or ``--resume`` by another study is refused, naming both.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pig_exudyn.errors import ConfigError, clip
from pig_exudyn.results.layout import (
    CALIBRATION_JSON,
    CASE_FILE,
    FIDELITY_JSON,
    MODES_JSON,
    STUDY_FILE,
    SUMMARY_FILE,
)

#: command -> the files that mark its result folder; checked in this order (a modes folder holds study.yaml too)
MARKERS = (
    ("modes", (MODES_JSON,)),
    ("calibrate", (CALIBRATION_JSON,)),
    ("fidelity", (FIDELITY_JSON,)),
    ("run", (SUMMARY_FILE, STUDY_FILE)),
)
COMMANDS = tuple(command for command, _ in MARKERS)


@dataclass(frozen=True)
class Owner:
    """What a result folder belongs to: a study (its name and case names) or a calibration (its name)."""

    name: str | None
    cases: tuple[str, ...] = ()

    def describe(self) -> str:
        """Name the owner in an error: its name and its first cases.

        Returns
        -------
        str
            ``'name' (cases a, b, c, ...)``, or the quoted name alone where no case is known.
        """
        shown = ", ".join(self.cases[:3]) + (", ..." if len(self.cases) > 3 else "")
        return f"{self.name!r}" + (f" (cases {shown})" if shown else "")


def folder_kind(path: Path) -> str:
    """What ``path`` is: ``missing``, ``link``, ``file``, ``empty``, a command's name (its result) or ``other``.

    Parameters
    ----------
    path : Path
        The ``--out`` of a command; a symbolic link is reported as such, never followed.

    Returns
    -------
    str
        One of ``missing``, ``link``, ``file``, ``empty``, ``run``, ``modes``, ``calibrate``,
        ``fidelity``, ``other``.
    """
    path = Path(path)
    if path.is_symlink():
        return "link"
    if not path.exists():
        return "missing"
    if not path.is_dir():
        return "file"
    if not any(path.iterdir()):
        return "empty"
    for command, markers in MARKERS:
        if any((path / name).is_file() and not (path / name).is_symlink() for name in markers):
            return command
    return "other"


def claim_out_folder(
    out_dir: Path, command: str, *, force: bool = False, resume: bool = False, owner: Owner | None = None
) -> str:
    """Check that ``command`` may write into ``out_dir`` (see the module docstring); nothing is touched.

    Parameters
    ----------
    out_dir : Path
        The folder the command writes.
    command : str
        ``run``, ``modes``, ``calibrate``, ``fidelity`` or ``report``.
    force : bool
        Replace an existing result folder of the same command.
    resume : bool
        Continue an existing result folder (``run`` only).
    owner : Owner, optional
        What the command writes for; a result folder of another study or calibration is refused.

    Returns
    -------
    str
        The folder's kind (:func:`folder_kind`), ``missing`` if the command is to create it.

    Raises
    ------
    ConfigError
        The folder may not be used (the message names ``--out`` and what to do).
    """
    out_dir = Path(out_dir)
    _refuse_package(out_dir)
    kind = folder_kind(out_dir)
    if force and resume:
        raise ConfigError(
            "give either --resume (keep finished cases) or --force (replace them), not both", key="--force"
        )
    if command == "report":  # writes into a run folder, never creates one
        if kind not in ("run", "link"):
            raise ConfigError(f"no {SUMMARY_FILE}: not a result folder of pig-exudyn run", source=str(out_dir))
        _refuse_foreign(out_dir, kind, "run")
        return kind
    _refuse_foreign(out_dir, kind, command)
    if kind != "missing" and not (force or resume):
        again = "--resume to run only its unfinished cases or --force to replace its results"
        raise ConfigError(
            f"result folder {out_dir} exists; use {again if command == 'run' else '--force to replace it'}",
            key="--out",
        )
    if owner is not None and kind == command:
        _refuse_other_owner(out_dir, kind, owner)
    return kind


def _refuse_package(out_dir: Path) -> None:
    """Refuse an ``--out`` inside the installed package: results there are lost on reinstall, or break it."""
    package = Path(__file__).resolve().parents[1]
    try:
        inside = out_dir.resolve().is_relative_to(package)
    except (OSError, RuntimeError):  # a link loop: the other checks name it
        return
    if inside:
        raise ConfigError(
            f"{out_dir} lies inside the installed package {package}; write results elsewhere", key="--out"
        )


def _refuse_foreign(out_dir: Path, kind: str, command: str) -> None:
    """Refuse what no flag lets a command replace: a file, a link, an ordinary folder, another command's result."""
    if kind == "file":
        raise ConfigError(f"{out_dir} is a file, not a result folder", key="--out")
    if kind == "link":
        raise ConfigError(
            f"{out_dir} is a symbolic link (to {clip(str(out_dir.readlink()), 200)}); it is never followed "
            "nor replaced, give the folder itself as --out",
            key="--out",
        )
    if kind == "other":
        raise ConfigError(
            f"{out_dir} is a folder but not a result folder of pig-exudyn {command} (no "
            f"{' or '.join(dict(MARKERS)[command])}); it is never replaced, choose another --out",
            key="--out",
        )
    if kind in COMMANDS and kind != command:
        raise ConfigError(
            f"{out_dir} is a result folder of pig-exudyn {kind}, not of {command}; it is never replaced, "
            "choose another --out",
            key="--out",
        )


def _refuse_other_owner(out_dir: Path, kind: str, owner: Owner) -> None:
    recorded = recorded_owner(out_dir, kind)
    if recorded is None or recorded.name is None:
        return
    other_name = owner.name is not None and recorded.name != owner.name
    disjoint = bool(owner.cases and recorded.cases and not set(owner.cases) & set(recorded.cases))
    if other_name or disjoint:
        raise ConfigError(
            f"result folder {out_dir} belongs to {recorded.describe()}, not to {owner.describe()}; "
            "it is never taken over, choose another --out",
            key="--out",
        )


def recorded_owner(folder: Path, kind: str) -> Owner | None:
    """What a result folder of ``kind`` records it belongs to; None where it records nothing readable.

    Parameters
    ----------
    folder : Path
        The result folder.
    kind : str
        Its kind (:func:`folder_kind`).

    Returns
    -------
    Owner or None
        ``run``: the name in ``study.yaml`` (else ``summary.json``) and the cases of ``summary.json``
        and of the finished case folders; ``modes``: ``modes.json``; ``calibrate``: ``calibration.json``.
    """
    folder = Path(folder)
    if kind == "run":
        summary = _read_json(folder / SUMMARY_FILE)
        name = _study_file_name(folder / STUDY_FILE) or summary.get("study")
        cases = [c.get("name") for c in summary.get("cases", []) if isinstance(c, dict)]
        cases += [p.name for p in _finished_case_folders(folder)]
        return Owner(str(name) if name else None, tuple(dict.fromkeys(c for c in cases if isinstance(c, str))))
    if kind == "modes":
        data = _read_json(folder / MODES_JSON)
        cases = tuple(c.get("name") for c in data.get("cases", []) if isinstance(c, dict) and c.get("name"))
        return Owner(data.get("study"), cases) if data.get("study") else None
    if kind == "calibrate":
        name = _read_json(folder / CALIBRATION_JSON).get("name")
        return Owner(name) if name else None
    return None


def _finished_case_folders(folder: Path) -> list[Path]:
    return [p for p in sorted(folder.iterdir()) if not p.is_symlink() and p.is_dir() and (p / CASE_FILE).is_file()]


def _read_json(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def _study_file_name(path: Path) -> str | None:
    from pig_exudyn.config._yaml import parse_yaml

    try:
        data = parse_yaml(path.read_text(encoding="utf-8"), str(path))
    except (OSError, UnicodeDecodeError, ConfigError):
        return None
    name = data.get("name") if isinstance(data, dict) else None
    return str(name) if name is not None else None
