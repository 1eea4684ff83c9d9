"""Run the cases of a study into its result folder, resumably, on one executor.

The folder is the state of the run (:mod:`pig_exudyn.results.study_folder`): every case is keyed by
the hash of its resolved configuration and written into its case folder as it finishes, atomically
(``case.json`` last). So a run killed at any moment keeps every finished case, and
``run_study(..., resume=True)`` runs only the cases that have no intact finished folder with the same
hash (``retry_failed=True`` reruns the failed ones too), saying why it runs a finished case again
(:mod:`pig_exudyn.workflows.resume`: a damaged file, a changed configuration, a missing solution file).
``force=True`` replaces the results of an existing study folder; files that ``run`` does not write
(an animation) are kept. At the end
``summary.json`` (:class:`~pig_exudyn.results.summary.StudySummary`), the tidy table
(:mod:`pig_exudyn.report.study_table`) and the report (:func:`pig_exudyn.report.sweep_report.write_reports`:
the study report, or the sweep report for a larger sweep or design) are rebuilt from the case folders.

Cases run on the executor of :mod:`pig_exudyn.workflows.executor`, each in a fresh process: a case
whose process dies or overruns ``case_timeout`` is a failed case with the reason, the others run on.
"""

from __future__ import annotations

import concurrent.futures as cf
import logging
import queue
import time
import traceback
from collections.abc import Mapping, Sequence
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

from pig_exudyn.analysis.coverage import outside_coverage
from pig_exudyn.analysis.metrics import case_metrics, with_speed_metrics
from pig_exudyn.analysis.plausibility import assess_result, missed_weld
from pig_exudyn.analysis.trust import case_trust, measured_trust
from pig_exudyn.config.records import PigConfig
from pig_exudyn.config.study import Study, StudyCase
from pig_exudyn.errors import ConfigError, Interrupted, PigError, StorageError, Terminated, is_out_of_space
from pig_exudyn.results.files import write_json_atomic
from pig_exudyn.results.layout import CONFIG_FILE, SOLUTION_FILE
from pig_exudyn.results.out_folder import Owner
from pig_exudyn.results.provenance import Provenance, study_hash
from pig_exudyn.results.study_folder import CaseRecord, StudyFolder, prepare_study_folder
from pig_exudyn.results.summary import PARAMETER_SET_KEY, CaseSummary, StudySummary, write_study_summary
from pig_exudyn.results.timeseries import write_case_series
from pig_exudyn.results.trust import TRUST_KEY
from pig_exudyn.workflows.executor import (
    DaskUnavailable,
    ExecutorOptions,
    TaskCancelled,
    TaskTimeout,
    WorkerLost,
    make_executor,
)
from pig_exudyn.workflows.resume import kept_records
from pig_exudyn.workflows.run_guards import check_case_folders, remove_unused

log = logging.getLogger("pig_exudyn")

#: keys whose resolved values each summary entry lists under "parameters"
SUMMARY_PARAMETERS = (
    "body.mass",
    "body.com_offset",
    "pipe.inner_diameter",
    "weld.height",
    "weld.length",
    "weld.position",
    "disc.segments",
    "disc.interference",
    "disc.k_radial",
    "disc.c_radial",
    "disc.k_axial",
    "disc.c_axial",
    "disc.k_circumferential",
    "disc.c_circumferential",
    "contact.mu_static",
    "contact.mu_dynamic",
    "drive.mode",
    "drive.velocity",
    "solver.type",
    "solver.step",
    "solver.end_time",
)
MAX_CASE_BARS = 10  #: more cases than this get one progress bar for the study, not one per case


class StudyOutOfSpace(StorageError):
    """The disk filled up during a run; every finished case is kept as it was, the run can be resumed.

    Parameters
    ----------
    folder : Path
        The result folder.
    finished : int
        Cases of the study finished and kept.
    total : int
        Cases of the study.
    """

    def __init__(self, folder: Path, finished: int, total: int):
        self.finished, self.total = finished, total
        super().__init__(
            f"no space left on the device of {folder}: {finished} of {total} case(s) done and kept (a case "
            "rerun on the full disk keeps its old result); free space, then continue with --resume",
            Path(folder),
        )


class StudyClusterLost(DaskUnavailable):
    """The Dask cluster stopped running cases (no worker, no scheduler); the finished ones are kept for ``--resume``.

    Parameters
    ----------
    folder : Path
        The result folder.
    finished, total : int
        Cases finished and kept; cases of the study.
    reason : str
        What the executor said (:class:`~pig_exudyn.workflows.executor.DaskUnavailable`).
    """

    def __init__(self, folder: Path, finished: int, total: int, reason: str):
        self.folder, self.finished, self.total = Path(folder), finished, total
        super().__init__(f"{reason}; {finished} of {total} case(s) done and kept in {folder}; continue with --resume")


class StudyInterrupted(Interrupted):
    """The run was interrupted (Ctrl-C or SIGTERM); the finished cases are kept in the folder for ``--resume``.

    Parameters
    ----------
    folder : Path
        The result folder.
    finished : int
        Cases finished and kept.
    total : int
        Cases of the study.
    terminated : bool
        SIGTERM, not Ctrl-C, stopped the run: the message says so and the exit code is 143.
    """

    def __init__(self, folder: Path, finished: int, total: int, terminated: bool = False):
        self.folder, self.finished, self.total = Path(folder), finished, total
        if terminated:
            self.exit_code = Terminated.exit_code
        how = Terminated.reason if terminated else "interrupted"
        super().__init__(f"{how}: {finished} of {total} case(s) finished and kept in {folder}")


def config_record(config: PigConfig, sources: dict[str, str], overrides: dict[str, Any]) -> dict[str, Any]:
    """Resolved SI values with the source of each: the override that set it, or the parameter set's."""
    record = {}
    for key, value in config.flat().items():
        source = f"study/CLI override {overrides[key]!r}" if key in overrides else sources.get(key, "")
        record[key] = {"value": value, "source": source}
    return record


def case_entry(name: str, config: PigConfig, overrides: Mapping[str, Any] | None = None) -> CaseSummary:
    """The summary entry of a case before it ran: its summarised parameters and solver settings.

    The parameters are :data:`SUMMARY_PARAMETERS` plus every key the study or the command line set
    (``overrides``), so a varied key - a contact law, a schedule - is always listed.
    """
    flat = config.flat()
    listed = SUMMARY_PARAMETERS + tuple(k for k in (overrides or {}) if k in flat and k not in SUMMARY_PARAMETERS)
    return CaseSummary(name, parameters={k: flat[k] for k in listed}, solver=asdict(config.solver))


# ---------------------------------------------------------------- one case (in its own process)


def run_case_to_folder(
    name: str,
    config: PigConfig,
    sources: dict[str, str],
    overrides: dict[str, Any],
    folder: str,
    progress=None,
    varied: Sequence[str] = (),
) -> CaseSummary:
    """Solve one case and write its files into ``folder``; returns its summary entry.

    Runs in the case's own process. A failing simulation is recorded in the entry, never raised.
    ``progress`` (optional) is called with the fraction of simulated time done; ``varied`` names the
    keys the study or the command line set, listed in the entry's parameters.
    """
    from pig_exudyn.simulate.run import run_case  # imported in the case process only

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    write_json_atomic(out / CONFIG_FILE, config_record(config, sources, overrides))
    entry = case_entry(name, config, {**dict.fromkeys(varied), **overrides})
    try:
        solution = str(out / SOLUTION_FILE) if config.output.solution_file else None
        result = run_case(config, name=name, progress=progress, solution_path=solution)
    except PigError as exc:
        return replace(entry, status="failed", error=str(exc))
    except Exception as exc:  # an unexpected error must not take the other cases down
        return replace(
            entry, status="failed", error=f"{type(exc).__name__}: {exc}", extra={"traceback": traceback.format_exc()}
        )
    write_case_series(result.series, out, config.output.timeseries)
    if progress is not None:
        progress(1.0)
    extra = {**entry.extra, "warnings": list(result.warnings)} if result.warnings else entry.extra
    entry = replace(entry, statistics=result.statistics, metrics=case_metrics(result), extra=extra)
    # the trust line's numbers that need the series (energies over the passage, the drive's share)
    entry = replace(entry, extra={**entry.extra, TRUST_KEY: measured_trust(result.series, entry)})
    # the speed is the flow drive's answer; the prescribed drives set it by assumption
    return with_speed_metrics(entry, result) if config.drive.mode == "flow" else entry


# ---------------------------------------------------------------- the study


def run_study(
    study: Study,
    out_dir: Path,
    *,
    force: bool = False,
    resume: bool = False,
    retry_failed: bool = False,
    jobs: int = 1,
    executor: ExecutorOptions | None = None,
    show_progress: bool = True,
    report: bool = True,
) -> StudySummary:
    """Run the cases of ``study`` into ``out_dir``; returns the summary (also written to summary.json).

    Parameters
    ----------
    study : Study
        The validated study (:func:`pig_exudyn.load_study`).
    out_dir : Path
        The result folder: created if missing; an existing study folder needs ``resume`` or ``force``.
    force : bool
        Rerun every case of an existing study folder (files ``run`` does not write are kept).
    resume : bool
        Keep the finished cases whose configuration hash matches, run the rest.
    retry_failed : bool
        As ``resume``, and rerun the failed cases too.
    jobs : int
        Cases at a time (when ``executor`` is not given).
    executor : ExecutorOptions, optional
        The executor (default: local, ``jobs`` processes).
    show_progress : bool
        Progress bars (else one log line per finished case).
    report : bool
        Write the report at the end.

    Returns
    -------
    StudySummary
        What ``summary.json`` holds: the study, its parameter set and one ``CaseSummary`` per case
        (status, error, peaks, bead contact times, solver statistics).

    Raises
    ------
    ConfigError
        ``out_dir`` may not be used (see :func:`~pig_exudyn.results.study_folder.prepare_study_folder`:
        among others a folder of another study), another run holds its lock, or an executor setting
        is wrong; nothing was run.
    StudyOutOfSpace
        The disk filled up: the finished cases are kept (a case being rerun keeps its old result),
        the folder can be resumed.
    StudyInterrupted
        Ctrl-C: the cases that finished are kept, the folder can be resumed.
    """
    options = executor or ExecutorOptions(jobs=jobs)
    options.check(reach=True)  # before the folder is touched: a wrong setting or silent scheduler leaves nothing
    owner = Owner(study.name, tuple(c.name for c in study.cases))  # a folder of another study is refused
    created = not Path(out_dir).exists() and not Path(out_dir).is_symlink()
    folder = StudyFolder(prepare_study_folder(out_dir, force=force, resume=resume or retry_failed, owner=owner))
    nothing_ran = False
    try:
        with folder.lock():
            try:
                return _run_in_folder(study, folder, force, retry_failed, options, show_progress, report)
            except OSError as exc:
                if not is_out_of_space(exc):
                    raise
                folder.clean_staging()  # unfinished cases only: every finished one stays as it was
                raise StudyOutOfSpace(folder.root, len(_done_cases(study, folder)), len(study.cases)) from None
            except ConfigError:  # nothing ran: a bad executor setting, an unwritable case folder
                nothing_ran = created
                raise
            except DaskUnavailable as exc:
                folder.clean_staging()
                raise StudyClusterLost(
                    folder.root, len(_done_cases(study, folder)), len(study.cases), str(exc)
                ) from None
    finally:
        if nothing_ran:  # after the lock is released (and its file gone)
            remove_unused(folder)


def _done_cases(study: Study, folder: StudyFolder) -> list[str]:
    """The cases of ``study`` finished in ``folder`` with their present configuration (a resume skips them)."""
    return list(kept_records(study, folder, say=False))


def _run_in_folder(
    study: Study,
    folder: StudyFolder,
    force: bool,
    retry_failed: bool,
    options: ExecutorOptions,
    show_progress: bool,
    report: bool,
) -> StudySummary:
    """The run proper, with the folder's lock held (see :func:`run_study`)."""
    started = time.perf_counter()
    removed = folder.clean_staging()
    if removed:
        log.info("removed %d unfinished case(s) an earlier run left in %s", removed, folder.root)
    if force:
        folder.forget_results({c.name for c in study.cases})
    folder.write_study_file(study.recorded_text())  # with --sweep: the sweep that ran, not the file's
    records = kept_records(study, folder, retry_failed)
    todo = [c for c in study.cases if c.name not in records]
    check_case_folders(folder, todo)
    if records:
        log.info(
            "%s: %d of %d case(s) already finished, running %d", study.name, len(records), len(study.cases), len(todo)
        )
    records.update(_run_cases(study, folder, todo, options, show_progress, len(records)))
    folder.clean_staging()
    summary = _study_summary(study, records, time.perf_counter() - started)
    write_study_summary(folder.root, summary)
    _write_outputs(folder.root, report)
    return summary


def _study_summary(study: Study, records: dict[str, CaseRecord], wall_time_s: float) -> StudySummary:
    header = Provenance.now(study_hash(study))
    extra = {"design": study.design.record()} if study.design is not None else {}
    sets = study.parameter_set_names
    return StudySummary(
        study.name,
        tuple(_with_parameter_set(records[c.name].entry, sets) for c in study.cases),
        study.description,
        ", ".join(study.parameter_set_names),  # a study comparing sets (per-case parameters:) names each
        header.versions,
        header.config_hash,
        tuple(study.compare),
        header.created,
        wall_time_s,
        extra,
    )


def _with_parameter_set(entry: CaseSummary, sets: Sequence[str]) -> CaseSummary:
    """The entry naming its parameter set; one kept from before the name was recorded gets the study's only set."""
    if PARAMETER_SET_KEY in entry.extra or len(sets) != 1:  # of several sets, which one it was is not known
        return entry
    return replace(entry, extra={PARAMETER_SET_KEY: sets[0], **entry.extra})


def _write_outputs(folder: Path, report: bool) -> None:
    """The tidy table and the report; their failure must not discard the simulation results."""
    from pig_exudyn.report.study_table import write_study_table  # pyarrow, matplotlib, jinja2: only here

    try:
        write_study_table(folder)
    except Exception as exc:
        log.error("table not written (%s: %s); run `pig-exudyn report` on the result folder", type(exc).__name__, exc)
    if not report:
        return
    from pig_exudyn.report.sweep_report import write_reports

    try:
        write_reports(folder)
    except Exception as exc:
        log.error("report not written (%s: %s); run `pig-exudyn report` on the result folder", type(exc).__name__, exc)


# ---------------------------------------------------------------- the cases


def _run_cases(
    study: Study,
    folder: StudyFolder,
    todo: Sequence[StudyCase],
    options: ExecutorOptions,
    show_progress: bool,
    finished_before: int,
) -> dict[str, CaseRecord]:
    """Run ``todo`` on the executor; commit each case as it finishes; returns their records."""
    if not todo:
        return {}
    committed: dict[str, CaseRecord] = {}
    bars = _Progress([c.name for c in todo], enabled=show_progress)
    updates: queue.Queue = queue.Queue()
    versions = Provenance.now().versions
    futures: dict[cf.Future, tuple[StudyCase, Path]] = {}
    try:
        with make_executor(options.kind, options.jobs, **options.arguments()) as pool:
            log.debug("executor: %s", pool.describe())
            for case in todo:
                staging = folder.staging_path(case.name)
                on_progress = None
                if bars.per_case:
                    on_progress = lambda fraction, name=case.name: updates.put((name, fraction))  # noqa: E731
                future = pool.submit(
                    run_case_to_folder,
                    case.name,
                    case.config,
                    case.value_sources(),
                    {},
                    str(staging),
                    progress=on_progress,
                    task_name=case.name,
                    varied=_varied_keys(study, case),
                )
                futures[future] = (case, staging)
            pending = set(futures)
            while pending:
                done, pending = cf.wait(pending, timeout=0.5, return_when=cf.FIRST_COMPLETED)
                bars.drain(updates)
                for future in [f for f in futures if f in done]:  # in submission order
                    record = _commit(study, folder, *futures[future], future, versions)
                    committed[record.name] = record
                    bars.finish(record.name, record.entry.status)
    except KeyboardInterrupt as exc:
        _keep_finished(study, folder, futures, committed, versions)
        folder.clean_staging()
        terminated = isinstance(exc, Terminated)
        raise StudyInterrupted(folder.root, finished_before + len(committed), len(study.cases), terminated) from None
    except OSError as exc:
        if is_out_of_space(exc):  # the cases that finished whole are kept; run_study says how to go on
            _keep_finished(study, folder, futures, committed, versions)
        raise
    except DaskUnavailable:  # the cluster, not a case, failed: the cases left stay to run (--resume)
        _keep_finished(study, folder, futures, committed, versions)
        raise
    finally:
        bars.close()
    return committed


def _commit(
    study: Study, folder: StudyFolder, case: StudyCase, staging: Path, future: cf.Future, versions: dict[str, str]
) -> CaseRecord:
    entry = _entry_of(future, case)
    pset = case.parameter_set or study.parameter_set  # the case's own set, else the study's
    entry = replace(entry, extra={PARAMETER_SET_KEY: pset.name, **entry.extra})
    entry = missed_weld(entry, case.config)
    # flags of an unphysical result; config warnings, and settings outside the convergence study's coverage
    # (each said once: in the summary, which the command line prints at the end, and in the trust line)
    flat = case.config.flat()
    entry = assess_result(entry, case.config, (*case.warnings, *outside_coverage(flat)))
    trust = case_trust(entry, flat, entry.extra.get("warnings") or ())
    entry = replace(entry, extra={**entry.extra, TRUST_KEY: trust.to_dict()})
    staging.mkdir(parents=True, exist_ok=True)
    if not (staging / CONFIG_FILE).is_file():  # the case process died before writing anything
        write_json_atomic(staging / CONFIG_FILE, config_record(case.config, case.value_sources(), {}))
    record = CaseRecord(
        entry, case.config.config_hash(), Provenance.now().created, versions, case.config.output.timeseries
    )
    folder.commit(staging, record)
    return record


def _keep_finished(study: Study, folder: StudyFolder, futures: dict, committed: dict, versions: dict) -> None:
    """After an interruption or a full disk: commit the cases that finished while the executor stopped."""
    for future, (case, staging) in futures.items():
        if case.name in committed or not future.done() or future.cancelled():
            continue
        if isinstance(future.exception(), (TaskCancelled, KeyboardInterrupt, DaskUnavailable)):
            continue
        try:
            committed[case.name] = _commit(study, folder, case, staging, future, versions)
        except OSError as exc:
            if not is_out_of_space(exc):
                raise  # a case that met the full disk is not committed: an old result of it stays


def _entry_of(future: cf.Future, case: StudyCase) -> CaseSummary:
    """The case's entry, or a failed one saying why its process gave none."""
    try:
        return future.result()
    except (WorkerLost, TaskTimeout) as exc:
        error = str(exc)
    except OSError as exc:
        if is_out_of_space(exc):  # not the case's failure: the run stops, an old result stays
            raise
        error = f"worker process failed: {type(exc).__name__}: {exc}"
    except DaskUnavailable:  # not the case's failure either
        raise
    except Exception as exc:  # e.g. a Dask worker lost with the case
        error = f"worker process failed: {type(exc).__name__}: {exc}"
    return replace(case_entry(case.name, case.config, case.overrides), status="failed", error=error)


def _varied_keys(study: Study, case: StudyCase) -> tuple[str, ...]:
    """The dotted keys the study (set:, solver:, sweep/cases/design) or --set gave this case."""
    return tuple(dict.fromkeys([*study.common, *case.overrides]))


class _Progress:
    """One tqdm bar per case (simulated-time percent) for a few cases, one for the study beyond
    :data:`MAX_CASE_BARS`; log lines when bars are off."""

    def __init__(self, names: list[str], enabled: bool):
        self.bars: dict[str, Any] = {}
        self.study_bar = None
        self.per_case = enabled and len(names) <= MAX_CASE_BARS
        if not enabled:
            return
        from tqdm import tqdm

        if self.per_case:
            width = max(len(n) for n in names)
            self.bars = {
                n: tqdm(
                    total=100,
                    desc=n.ljust(width),
                    position=i,
                    unit="%",
                    leave=True,
                    bar_format="{desc} {bar} {n:3.0f}% [{elapsed}<{remaining}]",
                )
                for i, n in enumerate(names)
            }
        else:
            self.study_bar = tqdm(total=len(names), desc="cases", unit="case", leave=True)

    def drain(self, updates: queue.Queue) -> None:
        while True:
            try:
                name, fraction = updates.get_nowait()
            except queue.Empty:
                return
            bar = self.bars.get(name)
            if bar is not None:
                bar.update(100 * fraction - bar.n)

    def finish(self, name: str, status: str) -> None:
        bar = self.bars.get(name)
        if bar is not None:
            bar.update(100 - bar.n)
            bar.set_postfix_str(status)
        if self.study_bar is not None:
            self.study_bar.update(1)
            if status != "ok":
                self.study_bar.write(f"case {name}: {status}")
        if not self.bars and self.study_bar is None:
            log.info("case %s: %s", name, status)

    def close(self) -> None:
        for bar in [*self.bars.values(), self.study_bar]:
            if bar is not None:
                bar.close()
