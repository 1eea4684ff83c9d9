"""Two guards of a study run around its cases: case folders checked before solving, an unused folder removed.

* :func:`check_case_folders` - before any case is solved, every case folder the run will move a
  result into can take it (a folder of that name that is a file, or read-only, would otherwise fail
  the case after its simulation, blamed on the staging folder);
* :func:`remove_unused` - a run that could not start (a bad executor setting: an unreachable Dask
  scheduler, an unwritable case folder) removes the result folder it created, so the same command
  may simply be repeated - with the local executor or with Dask alike.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Sequence

from pig_exudyn.config.study import StudyCase
from pig_exudyn.errors import ConfigError
from pig_exudyn.results.layout import STUDY_FILE
from pig_exudyn.results.study_folder import StudyFolder


def remove_unused(folder: StudyFolder) -> None:
    """Remove a result folder this run created but ran nothing in, so the same command may simply be repeated.

    Only what the run itself wrote goes (the study file, the empty staging folder); a folder holding
    anything else is left as it is. As the local executor does, so does Dask: a run that could not
    start leaves no folder that a plain rerun would be refused for.

    Parameters
    ----------
    folder : StudyFolder
        The result folder, its lock released.
    """
    root, staging = folder.root, folder.staging_root
    with contextlib.suppress(OSError):
        if {p.name for p in root.iterdir()} - {STUDY_FILE, staging.name}:
            return  # a case folder, a summary, a file of the user's: kept, and the study file with them
        if staging.is_symlink() or (staging.is_dir() and any(staging.iterdir())):
            return
        (root / STUDY_FILE).unlink(missing_ok=True)
        if staging.is_dir():
            staging.rmdir()
        root.rmdir()


def check_case_folders(folder: StudyFolder, cases: Sequence[StudyCase]) -> None:
    """Refuse, before any case is solved, a case folder the run could not write its result into.

    A case is computed in the staging folder and then moved into ``<out>/<case>``; a folder of that
    name that is no folder, or cannot be written, would otherwise fail the case after its simulation.

    Parameters
    ----------
    folder : StudyFolder
        The result folder.
    cases : sequence of StudyCase
        The cases about to be solved.

    Raises
    ------
    ConfigError
        The case folder, named, with what to do.
    """
    for case in cases:
        target = folder.root / case.name
        if target.is_symlink() or not target.exists():
            continue  # created by the commit (a link is replaced, never written through)
        probe = target / f".write-test-{os.getpid()}"
        try:
            probe.write_text("")
            probe.unlink()
        except OSError as exc:
            raise ConfigError(
                f"cannot write the case folder {target} ({exc.strerror or exc}); make it writable or remove it, "
                "then run again",
                key="--out",
            ) from None
