"""Which finished cases a run keeps, and why it runs the others again (said before anything runs).

A case folder is kept when its record is intact (:meth:`~pig_exudyn.results.study_folder.CaseRecord.damage`:
a damaged case is named, with its file, by :func:`~pig_exudyn.results.study_folder.read_case_record`),
was run with the case's configuration (:meth:`~pig_exudyn.config.records.PigConfig.matches_hash`;
the output options that choose only the files beside a result are no part of it) and holds what
this run asks for: a solution file with ``--solution``, a time series unless ``output.timeseries:
none``. With ``retry_failed`` a failed case runs again too. ``output.energy`` stays part of a case's
identity: without it the energy columns are NaN and the energy balance is not formed, another result.
"""

from __future__ import annotations

import logging

from pig_exudyn.config.study import Study, StudyCase
from pig_exudyn.results.layout import SOLUTION_FILE
from pig_exudyn.results.study_folder import CaseRecord, StudyFolder

log = logging.getLogger("pig_exudyn")

RETRY_REASON = "they failed (--retry-failed)"  #: the reason of a failed case run again on request
SHOWN_NAMES = 5  #: case names listed in one line of the resume's account; the rest are counted


def rerun_reason(case: StudyCase, record: CaseRecord, folder: StudyFolder, retry_failed: bool = False) -> str | None:
    """Why a finished case of the folder must run again; None if it is kept.

    Parameters
    ----------
    case : StudyCase
        The case as this run would run it.
    record : CaseRecord
        Its intact record in the folder.
    folder : StudyFolder
        The result folder.
    retry_failed : bool
        Run failed cases again.

    Returns
    -------
    str or None
        The reason, worded to follow "run again:", or None.
    """
    output = case.config.output
    if not case.config.matches_hash(record.config_hash):
        return "their configuration changed"
    if retry_failed and not record.entry.ok:
        return RETRY_REASON
    if record.entry.ok and output.solution_file and not (folder.root / case.name / SOLUTION_FILE).is_file():
        return f"they have no {SOLUTION_FILE} (--solution asks for one)"
    if record.entry.ok and output.timeseries != "none" and record.timeseries == "none":
        return f"they have no time series (output.timeseries: {output.timeseries})"
    return None


def kept_records(study: Study, folder: StudyFolder, retry_failed: bool = False, *, say: bool = True) -> dict:
    """The finished cases of ``folder`` that a run of ``study`` keeps, by name.

    With ``say``, one line per reason names the cases run again (see :func:`rerun_reason`), and a
    warning names the case folders that are not cases of the study.

    Parameters
    ----------
    study : Study
        The study to run.
    folder : StudyFolder
        Its result folder.
    retry_failed : bool
        Run failed cases again.
    say : bool
        Log what is run again and why.

    Returns
    -------
    dict of str to CaseRecord
        Case name -> record, in the study's order.
    """
    finished = folder.finished(quiet=not say)
    others = sorted(set(finished) - {c.name for c in study.cases})
    if others and say:
        log.warning(
            "%d case folder(s) in %s are not cases of this study and stay out of its summary: %s",
            len(others),
            folder.root,
            _names(others),
        )
    kept, again = {}, {}
    for case in study.cases:
        record = finished.get(case.name)
        if record is None:
            continue
        reason = rerun_reason(case, record, folder, retry_failed)
        if reason is None:
            kept[case.name] = record
        else:
            again.setdefault(reason, []).append(case.name)
    for reason, names in again.items() if say else ():
        level = logging.INFO if reason == RETRY_REASON else logging.WARNING  # asked for: no warning
        log.log(level, "%d finished case(s) run again: %s: %s", len(names), reason, _names(names))
    return kept


def _names(names: list[str]) -> str:
    shown = ", ".join(names[:SHOWN_NAMES])
    return shown + (f", ... ({len(names) - SHOWN_NAMES} more)" if len(names) > SHOWN_NAMES else "")
