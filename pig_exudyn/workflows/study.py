"""Run every case of a study, one process per case, and write the result folder.

Layout of ``results/<study>/``::

    summary.json             study, versions, config hash, one entry per case
    study.yaml               copy of the study file that produced it
    <case>/config.json       resolved SI configuration with the source of every value
    <case>/timeseries.csv    step-resolution time series (columns in SI, see timeseries.COLUMNS)
    <case>/solution.sol      Exudyn binary solution file, when output.solution_file is true

The folder is assembled in a hidden temporary sibling and renamed into place at the end, so an
interrupted run leaves no half-written result; an existing folder is replaced only with
``force=True``.
"""
from __future__ import annotations

import concurrent.futures as cf
import json
import logging
import multiprocessing as mp
import os
import platform
import shutil
import time
import traceback
from dataclasses import asdict
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import exudyn
import numpy as np

from pig_exudyn import __version__
from pig_exudyn.analysis.metrics import case_metrics
from pig_exudyn.config.specs import PigConfig
from pig_exudyn.results.files import refuse_existing_folder, write_json_atomic, write_result_folder
from pig_exudyn.config.study import Study

log = logging.getLogger("pig_exudyn")

SOLUTION_FILE = "solution.sol"  #: Exudyn binary solution file of a case (output.solution_file: true)

#: keys whose resolved values each summary entry lists under "parameters"
SUMMARY_PARAMETERS = (
    "body.mass", "body.com_offset", "pipe.inner_diameter", "weld.height", "weld.length", "weld.position",
    "disc.segments", "disc.interference", "disc.k_radial", "disc.c_radial", "disc.k_axial", "disc.c_axial",
    "disc.k_circumferential", "disc.c_circumferential", "contact.mu_static", "contact.mu_dynamic", "drive.mode",
    "drive.velocity", "solver.type", "solver.step", "solver.end_time",
)


def versions() -> dict[str, str]:
    return {"pig_exudyn": __version__, "exudyn": exudyn.__version__, "python": platform.python_version(),
            "numpy": np.__version__}


def study_hash(study: Study) -> str:
    """Hash over the resolved configurations of all cases."""
    import hashlib
    text = json.dumps({c.name: c.config.flat() for c in study.cases}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def config_record(config: PigConfig, sources: dict[str, str], overrides: dict[str, Any]) -> dict[str, Any]:
    """Resolved SI values with the source of each: the override that set it, or the parameter set's."""
    record = {}
    for key, value in config.flat().items():
        source = f"study/CLI override {overrides[key]!r}" if key in overrides else sources.get(key, "")
        record[key] = {"value": value, "source": source}
    return record


# ---------------------------------------------------------------- one case (worker process)


def run_case_to_folder(name: str, config: PigConfig, sources: dict[str, str], overrides: dict[str, Any],
                       folder: str, progress_queue=None) -> dict[str, Any]:
    """Solve one case and write its files into ``folder``; returns its summary entry.

    Runs in a worker process. A failing simulation is recorded in the entry, never raised.
    """
    from pig_exudyn.simulate.run import run_case  # imported in the worker, after the fork/spawn
    from pig_exudyn.errors import PigError

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    write_json_atomic(out / "config.json", config_record(config, sources, overrides))
    flat = config.flat()
    entry: dict[str, Any] = {"name": name, "parameters": {k: flat[k] for k in SUMMARY_PARAMETERS},
                             "solver": asdict(config.solver), "status": "ok", "error": None}

    def progress(fraction: float) -> None:
        if progress_queue is not None:
            progress_queue.put((name, fraction))

    try:
        solution = str(out / SOLUTION_FILE) if config.output.solution_file else None
        result = run_case(config, name=name, progress=progress, solution_path=solution)
    except PigError as exc:
        entry.update(status="failed", error=str(exc))
        return entry
    except Exception as exc:  # an unexpected error must not take the other cases down
        entry.update(status="failed", error=f"{type(exc).__name__}: {exc}", traceback=traceback.format_exc())
        return entry
    csv = out / "timeseries.csv"
    tmp = out / ".timeseries.csv.tmp"
    result.series.to_csv(tmp)
    os.replace(tmp, csv)
    entry.update(asdict(result.statistics))
    entry.update(case_metrics(result))
    entry["steady_normal_force_front_disc_n"] = result.steady.normal_force_front_n
    entry["steady_normal_force_rear_disc_n"] = result.steady.normal_force_rear_n
    progress(1.0)
    return entry


# ---------------------------------------------------------------- the study


def run_study(study: Study, out_dir: Path, *, force: bool = False, jobs: int = 1,
              show_progress: bool = True, report: bool = True) -> dict[str, Any]:
    """Run all cases of ``study`` into ``out_dir``; returns the summary (also written to summary.json).

    With ``report`` the study report (report.md, report.html, figures) is written at the end.

    Raises
    ------
    ConfigError
        ``out_dir`` exists and ``force`` is False (nothing is touched then).
    """
    out_dir = Path(out_dir)
    refuse_existing_folder(out_dir, force)
    summary: dict[str, Any] = {}

    def write(staging: Path) -> None:
        shutil.copyfile(study.source, staging / "study.yaml")
        started = time.perf_counter()
        entries = _run_cases(study, staging, jobs, show_progress)
        summary.update({
            "study": study.name, "description": study.description, "parameter_set": study.parameter_set.name,
            "versions": versions(), "config_hash": study_hash(study), "compare": list(study.compare),
            "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "wall_time_s": time.perf_counter() - started, "cases": entries,
        })
        write_json_atomic(staging / "summary.json", summary)
        if report:
            _write_report(staging)

    write_result_folder(out_dir, write)
    return summary


def _write_report(folder: Path) -> None:
    """Write the study report; a report failure must not discard the simulation results."""
    from pig_exudyn.report.study_report import write_report  # matplotlib and jinja2 only when reporting

    try:
        write_report(folder)
    except Exception as exc:
        log.error("report not written (%s: %s); run `pig-exudyn report` on the result folder", type(exc).__name__, exc)


def _run_cases(study: Study, staging: Path, jobs: int, show_progress: bool) -> list[dict[str, Any]]:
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
                    bars.finish(name, entries[name]["status"])
            bars.close()
    return [entries[c.name] for c in study.cases]


def _entry_of(future: cf.Future, name: str) -> dict[str, Any]:
    try:
        return future.result()
    except Exception as exc:  # the worker process itself died (BrokenProcessPool, ...)
        return {"name": name, "status": "failed", "error": f"worker process failed: {type(exc).__name__}: {exc}"}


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
