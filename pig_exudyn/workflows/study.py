"""Run every case of a study, one process per case, and write the result folder.

The folder's layout is :mod:`pig_exudyn.results.layout`; ``summary.json`` is written as a
:class:`pig_exudyn.results.summary.StudySummary` with its provenance header
(:mod:`pig_exudyn.results.provenance`).

The folder is assembled in a hidden temporary sibling and renamed into place at the end, so an
interrupted run leaves no half-written result; an existing folder is replaced only with
``force=True``.
"""
from __future__ import annotations

import concurrent.futures as cf
import logging
import multiprocessing as mp
import shutil
import time
import traceback
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

from pig_exudyn.analysis.metrics import case_metrics
from pig_exudyn.config.specs import PigConfig
from pig_exudyn.config.study import Study
from pig_exudyn.results.files import refuse_existing_folder, write_json_atomic, write_result_folder
from pig_exudyn.results.layout import CONFIG_FILE, SOLUTION_FILE, STUDY_FILE, TIMESERIES_FILE
from pig_exudyn.results.provenance import Provenance, study_hash
from pig_exudyn.results.summary import CaseSummary, StudySummary, write_study_summary

log = logging.getLogger("pig_exudyn")

#: keys whose resolved values each summary entry lists under "parameters"
SUMMARY_PARAMETERS = (
    "body.mass", "body.com_offset", "pipe.inner_diameter", "weld.height", "weld.length", "weld.position",
    "disc.segments", "disc.interference", "disc.k_radial", "disc.c_radial", "disc.k_axial", "disc.c_axial",
    "disc.k_circumferential", "disc.c_circumferential", "contact.mu_static", "contact.mu_dynamic", "drive.mode",
    "drive.velocity", "solver.type", "solver.step", "solver.end_time",
)


def config_record(config: PigConfig, sources: dict[str, str], overrides: dict[str, Any]) -> dict[str, Any]:
    """Resolved SI values with the source of each: the override that set it, or the parameter set's."""
    record = {}
    for key, value in config.flat().items():
        source = f"study/CLI override {overrides[key]!r}" if key in overrides else sources.get(key, "")
        record[key] = {"value": value, "source": source}
    return record


# ---------------------------------------------------------------- one case (worker process)


def run_case_to_folder(name: str, config: PigConfig, sources: dict[str, str], overrides: dict[str, Any],
                       folder: str, progress_queue=None) -> CaseSummary:
    """Solve one case and write its files into ``folder``; returns its summary entry.

    Runs in a worker process. A failing simulation is recorded in the entry, never raised.
    """
    from pig_exudyn.simulate.run import run_case  # imported in the worker, after the fork/spawn
    from pig_exudyn.errors import PigError

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    write_json_atomic(out / CONFIG_FILE, config_record(config, sources, overrides))
    flat = config.flat()
    # the standard keys, then every key the study or the command line set (so a varied key is always listed)
    listed = SUMMARY_PARAMETERS + tuple(k for k in overrides if k in flat and k not in SUMMARY_PARAMETERS)
    entry = CaseSummary(name, parameters={k: flat[k] for k in listed}, solver=asdict(config.solver))

    def progress(fraction: float) -> None:
        if progress_queue is not None:
            progress_queue.put((name, fraction))

    try:
        solution = str(out / SOLUTION_FILE) if config.output.solution_file else None
        result = run_case(config, name=name, progress=progress, solution_path=solution)
    except PigError as exc:
        return replace(entry, status="failed", error=str(exc))
    except Exception as exc:  # an unexpected error must not take the other cases down
        return replace(entry, status="failed", error=f"{type(exc).__name__}: {exc}",
                       extra={"traceback": traceback.format_exc()})
    result.series.to_csv(out / TIMESERIES_FILE)
    progress(1.0)
    return replace(entry, statistics=result.statistics, metrics=case_metrics(result))


# ---------------------------------------------------------------- the study


def run_study(study: Study, out_dir: Path, *, force: bool = False, jobs: int = 1,
              show_progress: bool = True, report: bool = True) -> StudySummary:
    """Run all cases of ``study`` into ``out_dir``; returns the summary (also written to summary.json).

    With ``report`` the study report (report.md, report.html, figures) is written at the end.

    Raises
    ------
    ConfigError
        ``out_dir`` exists and ``force`` is False (nothing is touched then).
    """
    out_dir = Path(out_dir)
    refuse_existing_folder(out_dir, force)
    written: list[StudySummary] = []

    def write(staging: Path) -> None:
        shutil.copyfile(study.source, staging / STUDY_FILE)
        started = time.perf_counter()
        entries = _run_cases(study, staging, jobs, show_progress)
        header = Provenance.now(study_hash(study))
        summary = StudySummary(study.name, tuple(entries), study.description, study.parameter_set.name,
                               header.versions, header.config_hash, tuple(study.compare), header.created,
                               time.perf_counter() - started)
        write_study_summary(staging, summary)
        written.append(summary)
        if report:
            _write_report(staging)

    write_result_folder(out_dir, write)
    return written[0]


def _write_report(folder: Path) -> None:
    """Write the study report; a report failure must not discard the simulation results."""
    from pig_exudyn.report.study_report import write_report  # matplotlib and jinja2 only when reporting

    try:
        write_report(folder)
    except Exception as exc:
        log.error("report not written (%s: %s); run `pig-exudyn report` on the result folder", type(exc).__name__, exc)


def _run_cases(study: Study, staging: Path, jobs: int, show_progress: bool) -> list[CaseSummary]:
    sources = study.parameter_set.sources
    context = mp.get_context("spawn")  # a clean interpreter per case: no Exudyn state is inherited
    with context.Manager() as manager:
        queue = manager.Queue()
        bars = _ProgressBars([c.name for c in study.cases], enabled=show_progress)
        with cf.ProcessPoolExecutor(max_workers=max(1, jobs), mp_context=context, max_tasks_per_child=1) as pool:
            futures = {pool.submit(run_case_to_folder, c.name, c.config, sources, {**study.common, **c.overrides},
                                   str(staging / c.name), queue): c.name for c in study.cases}
            entries = {}
            pending = set(futures)
            while pending:
                done, pending = cf.wait(pending, timeout=0.5)
                bars.drain(queue)
                for future in done:
                    name = futures[future]
                    entries[name] = _entry_of(future, name)
                    bars.finish(name, entries[name].status)
            bars.close()
    return [entries[c.name] for c in study.cases]


def _entry_of(future: cf.Future, name: str) -> CaseSummary:
    try:
        return future.result()
    except Exception as exc:  # the worker process itself died (BrokenProcessPool, ...)
        return CaseSummary(name, "failed", f"worker process failed: {type(exc).__name__}: {exc}")


class _ProgressBars:
    """One tqdm bar per case (simulated-time percent); log lines when bars are off."""

    def __init__(self, names: list[str], enabled: bool):
        self.bars = {}
        if enabled:
            from tqdm import tqdm
            width = max(len(n) for n in names)
            self.bars = {n: tqdm(total=100, desc=n.ljust(width), position=i, unit="%", leave=True,
                                 bar_format="{desc} {bar} {n:3.0f}% [{elapsed}<{remaining}]")
                         for i, n in enumerate(names)}

    def drain(self, queue) -> None:
        while not queue.empty():
            name, fraction = queue.get_nowait()
            bar = self.bars.get(name)
            if bar is not None:
                bar.update(100 * fraction - bar.n)

    def finish(self, name: str, status: str) -> None:
        bar = self.bars.get(name)
        if bar is not None:
            bar.update(100 - bar.n)
            bar.set_postfix_str(status)
        log.info("case %s: %s", name, status)

    def close(self) -> None:
        for bar in self.bars.values():
            bar.close()
