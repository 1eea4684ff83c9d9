"""Run a line study: each case a whole line, by two scales (``line.method: two_scale``).

(a) The passage table: full multibody passages of each kind of feature at the line's
``table_speeds`` (welds by height), run once into ``<case>/passage_table/`` and resumed on a rerun;
each gives the work the wall takes beyond steady friction per disc
(:func:`pig_exudyn.analysis.passage_take.passage_take`). (b) The reduced line
(:mod:`pig_exudyn.flow.line_model`): the rigid PIG and the medium over the whole line, each feature
taking the table's work at its entry speed. (c) The full passage at every feature (or a seeded sample
of ``line.passages``), each started from the line's state there - the entry speed and the pressure
ahead of the PIG - in parallel on the study executor (``<case>/passages/``). (d) The correction: the
reduced line is run again with each passage's own work in place of the table's, the passages whose
entry speed moved by more than :data:`SPEED_TOLERANCE` are run again from the new state, until the
arrival times of two rounds agree within :data:`ARRIVAL_TOLERANCE` (at most :data:`MAX_ROUNDS`).

Each case folder gets ``line_summary.json`` (:mod:`pig_exudyn.analysis.line_readings`) and the
reduced line's record ``line_series.npz`` (left to the run, like every time series).
"""

from __future__ import annotations

import math
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.analysis.line_compare import method_comparison
from pig_exudyn.analysis.line_readings import LineReadings, PassageRecord, line_readings, series_liftoff
from pig_exudyn.analysis.passage_take import PassageTake, passage_take, step_friction
from pig_exudyn.config.study import Study, StudyCase
from pig_exudyn.errors import ConfigError
from pig_exudyn.flow.from_config import flow_line
from pig_exudyn.flow.line_model import LineDrive, LineFeatureWindow, LineHistory, run_line
from pig_exudyn.results.files import write_json_atomic, write_text_atomic
from pig_exudyn.results.summary import StudySummary
from pig_exudyn.results.timeseries import read_case_series
from pig_exudyn.workflows.executor import ExecutorOptions
from pig_exudyn.workflows.line_continuous import check_continuous, run_continuous
from pig_exudyn.workflows.line_convergence import (
    grid_check,
    half_step_folder,
    halved_steps,
    step_check,
    step_check_cases,
)
from pig_exudyn.workflows.line_passages import (
    LinePoint,
    line_points,
    passage_end_time,
    pig_mass,
    taper_centre_offset,
    weld_rows,
    write_sub_study,
)
from pig_exudyn.workflows.study import run_study

LINE_SUMMARY = "line_summary.json"
CONTINUOUS_SUMMARY = "continuous_summary.json"  #: ``method: both``: the continuous reference's readings
LINE_SERIES = "line_series.npz"
PLAIN_ROW = "plain"  #: the passage table's one row of a line without features
ARRIVAL_TOLERANCE = 1e-3  #: [-] two rounds' arrival times this close (relative) end the correction
SPEED_TOLERANCE = 0.01  #: [-] a passage is run again where its entry speed moved by more than this
MAX_ROUNDS = 4  #: correction rounds at most


@dataclass(frozen=True)
class LineRun:
    """One line case's outcome: where its folder is and what it read."""

    name: str
    folder: Path
    readings: LineReadings
    wall_time_s: float


def line_of(study: Study, case: StudyCase):
    """The line a case runs: its own (the study's with its ``line.*`` keys) or the study's."""
    return case.line or study.line


def line_study_points(study: Study) -> dict[str, list[LinePoint]]:
    """Each case's line features (:func:`line_points`), refusing what its method cannot pass (before anything runs).

    Parameters
    ----------
    study : Study
        A study with a ``line``.

    Returns
    -------
    dict
        Case name -> its features, by position.

    Raises
    ------
    ConfigError
        A bore step that leaves the discs off the wall or folds their rods, or a feature or an
        inclination ``continuous`` cannot take, the key named.
    """
    points = {c.name: line_points(line_of(study, c), c.config) for c in study.cases}
    for case in study.cases:
        if line_of(study, case).method in ("continuous", "both"):
            check_continuous(line_of(study, case), points[case.name], study.source)
    return points


def run_line_study(
    study: Study,
    out_dir: Path,
    *,
    jobs: int = 1,
    executor: ExecutorOptions | None = None,
    force: bool = False,
    resume: bool = False,
    show_progress: bool = True,
    report: bool = True,
    say=print,
) -> list[LineRun]:
    """Run every case of a line study into ``out_dir/<case>/``.

    Parameters
    ----------
    study : Study
        A validated study with a ``line`` (:func:`pig_exudyn.load_study`).
    out_dir : Path
        The study's result folder.
    jobs : int
        Passages at a time (when ``executor`` is not given).
    executor : ExecutorOptions, optional
        Where the passages run (local processes or Dask).
    force : bool
        Run every passage again.
    resume : bool
        Keep every finished passage of the same configuration (a line folder that holds a finished
        line needs ``resume`` or ``force``: a finished line is never overwritten silently).
    show_progress : bool
        Progress bars for the passages.
    report : bool
        Write each case's ``line_report.md`` / ``.html`` and its passages' report (``passages/report.html``,
        a section per passage, which the line report links).
    say : callable
        Where the one-line progress of the line goes.

    Returns
    -------
    list of LineRun
        One per case.

    Raises
    ------
    ConfigError
        No line, a feature or an inclination its method cannot take, or a finished line in the folder
        without ``resume`` or ``force``.
    """
    if study.line is None and not any(c.line for c in study.cases):
        raise ConfigError("has no line: run it with pig-exudyn run", source=study.source, key="line")
    points = line_study_points(study)
    options = executor or ExecutorOptions(jobs=jobs)
    folders = {c.name: Path(out_dir) if study.kind == "base" else Path(out_dir) / c.name for c in study.cases}
    finished = [f for f in folders.values() if (f / LINE_SUMMARY).exists()]
    if finished and not (force or resume):
        raise ConfigError(
            f"{finished[0]} holds a finished line: --resume keeps its passages, --force runs them again",
            key="--out",
        )
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    write_text_atomic(Path(out_dir) / "study.yaml", study.recorded_text())
    runs = []
    for case in study.cases:
        folder = folders[case.name]
        runs.append(_run_method(study, case, points[case.name], folder, options, force, show_progress, say))
        if report:
            _write_line_reports(folder, line_title(study.name, Path(out_dir), folder))
    return runs


def _run_method(study, case, points, folder: Path, options, force, show_progress, say) -> LineRun:
    """The line case by its method; ``both`` writes the continuous reference beside the two scales and
    the comparison into the two scales' summary (``method_comparison``)."""
    started = time.perf_counter()
    method = line_of(study, case).method
    if method == "continuous":
        readings = run_continuous(study, case, points, folder, options, force, show_progress, say)
        readings.timing = {"total_s": time.perf_counter() - started}
        write_json_atomic(folder / LINE_SUMMARY, readings.to_dict())
        return LineRun(case.name, folder, readings, time.perf_counter() - started)
    run = _run_line_case(study, case, points, folder, options, force, show_progress, say)
    if method == "both":
        begun = time.perf_counter()
        reference = run_continuous(study, case, points, folder, options, force, show_progress, say)
        reference.timing = {"total_s": time.perf_counter() - begun}
        write_json_atomic(folder / CONTINUOUS_SUMMARY, reference.to_dict())
        run.readings.method_comparison = method_comparison(run.readings.to_dict(), reference.to_dict())
        write_json_atomic(folder / LINE_SUMMARY, run.readings.to_dict())
    return run


def _run_line_case(study, case: StudyCase, points, folder: Path, options, force, show_progress, say) -> LineRun:
    started = time.perf_counter()
    clock = _Clock()
    spec, cfg = line_of(study, case), case.config
    say(f"{case.name}: {spec.length / 1e3:g} km, {len(points)} features")
    table = _passage_table(study, case, folder, points, options, force, show_progress)
    clock.lap("passage_table_s")
    law = _table_law(table, points)
    history = _reduced_line(cfg, spec, points, law, table)
    clock.lap("reduced_line_s")
    say(f"{case.name}: reduced line arrives at {history.arrival_time_s:.4g} s ({history.steps} steps)")
    records: dict[int, PassageRecord] = {}
    cases: dict[str, dict[str, Any]] = {}
    takes: dict[int, PassageTake] = {}
    passages, round_ = None, 0
    chosen = _sampled(points, spec)
    for round_ in range(1, MAX_ROUNDS + 1 if chosen else 1):
        passages, cases = _passages(
            study, case, folder, chosen, history, cases, options, force and round_ == 1, show_progress
        )
        clock.lap("passages_s")
        records, takes = _records(folder / "passages", passages, cfg, table.steady_friction, points)
        corrected = _reduced_line(cfg, spec, points, _corrected_law(law, takes), table)
        clock.lap("reduced_line_s")
        change = abs(corrected.arrival_time_s - history.arrival_time_s) / history.arrival_time_s
        moved = _moved_entries(history, corrected)
        history = corrected
        say(f"{case.name}: round {round_}: arrival {history.arrival_time_s:.5g} s (change {change:.2e})")
        if change <= ARRIVAL_TOLERANCE and moved <= SPEED_TOLERANCE:
            break
    _write_series(folder / LINE_SERIES, history)
    readings = line_readings(spec, points, history, records, round_, cfg.disc.rod_length)
    # the two checks at once: the half-cell line in this process, the half-step passages in the executor's
    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="pig-line-check") as checks:
        fine = checks.submit(_reduced_line, cfg, replace(spec, cell_length=0.5 * spec.cell_length), points,
                             _corrected_law(law, takes), table)  # fmt: skip
        step = None if passages is None else _step_check(study, case, folder, passages, cases, options, force,
                                                         show_progress)  # fmt: skip
        readings.convergence["flow_grid"] = grid_check(history, fine.result(), spec.cell_length)
    if step is not None:
        readings.convergence["passage_step"] = step
    clock.lap("checks_s")
    readings.timing = {**clock.laps, "total_s": time.perf_counter() - started, "reduced_line_steps": history.steps,
                       "reduced_line_regrids": history.regrids}  # fmt: skip
    write_json_atomic(folder / LINE_SUMMARY, readings.to_dict())
    return LineRun(case.name, folder, readings, time.perf_counter() - started)


#: the passages' report: a section per passage (the line report links them); no first screen, no grids, no
#: zoomable charts and figures of 550 px - a line holds many passages and its report stays light
PASSAGES_REPORT = {"first_screen": False, "grid_max_cases": 0, "interactive": False, "dpi": 50}


def line_title(study: str, out_dir: Path, folder: Path) -> str:
    """A line report's title: the study's name, and the case's where the study has many."""
    return study if Path(folder) == Path(out_dir) else f"{study}/{Path(folder).name}"


def rebuild_line_reports(out_dir: Path) -> dict[str, Any]:
    """Write again the reports of a line study's result folder from its saved results (``pig-exudyn report``).

    Parameters
    ----------
    out_dir : Path
        The line study's result folder (its ``study.yaml``, each case's ``line_summary.json``).

    Returns
    -------
    dict
        ``html``: the first line report written; ``figures``: every figure written.
    """
    import yaml

    out_dir = Path(out_dir)
    name = str(yaml.safe_load((out_dir / "study.yaml").read_text(encoding="utf-8")).get("name", out_dir.name))
    folders = line_case_folders(out_dir)
    for folder in folders:
        _write_line_reports(folder, line_title(name, out_dir, folder))
    figures = [str(p) for folder in folders for p in sorted((folder / "line_figures").glob("*.png"))]
    return {"kind": "line", "html": str(folders[0] / "line_report.html"), "figures": figures}


def line_case_folders(out_dir: Path) -> list[Path]:
    """The line cases of a result folder: itself (a one-case study) or its sub-folders with a line summary."""
    out_dir = Path(out_dir)
    if (out_dir / LINE_SUMMARY).exists():
        return [out_dir]
    return sorted(p.parent for p in out_dir.glob(f"*/{LINE_SUMMARY}"))


def _write_line_reports(folder: Path, name: str) -> None:
    from pig_exudyn.report.line_report import write_line_report
    from pig_exudyn.workflows.report import report_options, write_reports

    if (folder / "passages" / "summary.json").exists():
        write_reports(folder / "passages", report_options(PASSAGES_REPORT))
    write_line_report(folder, name)


class _Clock:
    """Wall seconds by stage, summed over the rounds (line_summary.json ``timing``)."""

    def __init__(self):
        self.laps: dict[str, float] = {}
        self._last = time.perf_counter()

    def lap(self, stage: str) -> None:
        now = time.perf_counter()
        self.laps[stage] = self.laps.get(stage, 0.0) + now - self._last
        self._last = now


# ---------------------------------------------------------------- (a) the passage table


@dataclass(frozen=True)
class PassageTable:
    """The work per disc [J] each table row's passage takes, over the table's entry speeds."""

    speeds: tuple[float, ...]  #: [m/s]
    rows: dict[str, np.ndarray]  #: table key -> (speeds, 2) front, rear work [J]
    heights: dict[str, float]  #: weld rows' bead height [m]
    steady_friction: float  #: [N] F0 of the preloaded steady state (the mean of the rows in the line's first bore)
    #: bore-step rows' change of each disc's steady friction past the step [N] (front, rear; the speeds' mean)
    friction_changes: dict[str, tuple[float, float]] = field(default_factory=dict)
    #: weld rows' bore: the radius change [m] of the steps before the welds they stand for (absent: 0, nominal)
    bores: dict[str, float] = field(default_factory=dict)


def _passage_table(study, case, folder, points, options, force, show_progress) -> PassageTable:
    cfg, speeds = case.config, line_of(study, case).table_speeds
    welds = weld_rows(points, cfg)
    rows: dict[str, dict[str, Any]] = {key: overrides for key, (_, _, overrides) in welds.items()}
    rows.update({p.table_key: p.overrides for p in points if p.kind != "girth_weld"})
    if not rows:  # a line without features: one plain slide at the set speed for the steady friction F0
        rows, speeds = {PLAIN_ROW: {"weld.height": 0.0}}, (cfg.drive.velocity,)
    cases = [
        (f"{key}_v{v:g}", {**overrides, "drive.velocity": v, "solver.end_time": passage_end_time(cfg, v)})
        for key, overrides in rows.items()
        for v in speeds
    ]
    sub = write_sub_study(folder, "passage_table", study, case, cases, "the line's passage table")
    summary = run_study(sub, folder / "passage_table", resume=not force, force=force, executor=options,
                        show_progress=show_progress, report=False)  # fmt: skip
    works, frictions, changes = {}, [], {}
    steps = {p.table_key: p for p in points if p.kind == "bore_step"}
    for key in rows:
        values, moved = [], []
        for v in speeds:
            entry = _ok(summary, f"{key}_v{v:g}")
            if not welds.get(key, (0.0, 0.0))[1]:  # F0 is the line's start's: no row of a narrower bore
                frictions.append(entry.metrics.steady_friction_force_n)
            take, step = _take_of(folder / "passage_table", entry, cfg, entry.metrics.steady_friction_force_n,
                                  steps.get(key))  # fmt: skip
            values.append((take.front_work_j, take.rear_work_j))
            moved += [step.change_n] if step is not None else []
        works[key] = np.asarray(values)
        if moved:
            changes[key] = tuple(float(c) for c in np.mean(moved, axis=0))
    heights = {key: height for key, (height, _, _) in welds.items()}
    bores = {key: bore for key, (_, bore, _) in welds.items()}
    return PassageTable(tuple(speeds), works, heights, float(np.mean(frictions)), changes, bores)


def _ok(summary: StudySummary, name: str):
    entry = summary.case(name)
    if entry is None or not entry.ok or entry.metrics is None:
        raise RuntimeError(f"passage {name} failed: {entry.error if entry else 'missing'}")
    return entry


def _take_of(folder: Path, entry, cfg, friction: float, point: LinePoint | None = None):
    """The passage's take, and about a bore step (``point``) its discs' friction (else None)."""
    series = read_case_series(folder / entry.name)
    if series is None:
        raise RuntimeError(f"passage {entry.name} has no time series (output.timeseries: none?)")
    step = None
    if point is not None and point.kind == "bore_step":
        m = entry.metrics
        normals = (m.steady_normal_force_front_disc_n, m.steady_normal_force_rear_disc_n)
        discs = (cfg.disc.front_position, cfg.disc.rear_position)
        step = step_friction(
            series, friction, normals, discs, cfg.weld.position + taper_centre_offset(cfg, point.height)
        )
        friction = step.at(series["time_s"])  # the work beyond the friction of the bore each disc is in
    take = passage_take(series, pig_mass(cfg), friction, entry.metrics.rear_disc_bead_first_touch_s)
    return take, step


def _table_law(table: PassageTable, points: list[LinePoint]):
    """work_law(feature window, speed) -> (front, rear) [J]: the table interpolated in speed (and weld height)."""
    by_index = {p.index: p for p in points}
    by_bore: dict[float, list[str]] = {}  # a weld reads the rows of the bore it is in, by height
    for key in sorted(table.heights, key=table.heights.get):
        by_bore.setdefault(table.bores.get(key, 0.0), []).append(key)

    def at_speed(key: str, speed: float) -> np.ndarray:
        values = table.rows[key]
        return np.array([np.interp(speed, table.speeds, values[:, d]) for d in (0, 1)])

    def law(window: LineFeatureWindow, speed: float) -> tuple[float, float]:
        point = by_index[window.index]
        if point.kind != "girth_weld":
            return tuple(at_speed(point.table_key, speed))
        weld_keys = by_bore[point.bore]
        if len(weld_keys) == 1:
            return tuple(at_speed(weld_keys[0], speed))
        per_height = np.array([at_speed(k, speed) for k in weld_keys])
        heights = np.array([table.heights[k] for k in weld_keys])
        return tuple(np.interp(point.height, heights, per_height[:, d]) for d in (0, 1))

    return law


# ---------------------------------------------------------------- (b) the reduced line


def _reduced_line(cfg, spec, points, law, table: PassageTable) -> LineHistory:
    flow = flow_line(
        cfg,
        upstream_length=cfg.flow.upstream_length,
        downstream_length=spec.length + cfg.flow.downstream_length,
        cell_length=spec.cell_length,
    )
    mass, v0 = pig_mass(cfg), cfg.drive.velocity
    gravity = cfg.environment.gravity
    slope = mass * gravity * math.sin(float(np.asarray(_inclination(spec)(0.0))))
    steady_friction = table.steady_friction
    flow.set_steady(v0, (steady_friction + slope) / flow.area, cfg.flow.pressure)
    steps = tuple((p.position, table.friction_changes[p.table_key]) for p in points if p.kind == "bore_step")
    drive = LineDrive(mass, steady_friction, (cfg.disc.front_position, cfg.disc.rear_position), _inclination(spec),
                      gravity, friction_steps=steps)  # fmt: skip
    windows = [LineFeatureWindow(p.index, p.kind, p.position, p.reach) for p in points]
    # the columns are kept near the grid's cells (the half-cell check regrids to its half cells)
    return run_line(flow, drive, windows, law, start_velocity=v0, length=spec.length, max_time=20.0 * spec.length / v0,
                    cell_length=spec.cell_length)  # fmt: skip


def _inclination(spec):
    from pig_exudyn.config.line_spec import inclination_lookup

    return inclination_lookup(spec)


def _corrected_law(law, takes: dict[int, PassageTake]):
    def corrected(window: LineFeatureWindow, speed: float) -> tuple[float, float]:
        take = takes.get(window.index)
        return (take.front_work_j, take.rear_work_j) if take is not None else law(window, speed)

    return corrected


def _moved_entries(before: LineHistory, after: LineHistory) -> float:
    """[-] the largest relative change of a feature's entry speed between two rounds."""
    old = {c.index: c.entry_speed_m_s for c in before.crossings}
    moves = [
        abs(c.entry_speed_m_s - old[c.index]) / max(abs(old[c.index]), 1e-9) for c in after.crossings if c.index in old
    ]
    return max(moves, default=0.0)


# ---------------------------------------------------------------- (c) the passages at the line's state


def _sampled(points: list[LinePoint], spec) -> list[LinePoint]:
    """The features whose full passage runs: all, or every listed feature (a dent is one of a kind) and a
    seeded sample of the girth welds, ``line.passages`` in all."""
    if spec.passages is None or spec.passages >= len(points):
        return points
    given = [p for p in points if p.kind != "girth_weld"]
    welds = [p for p in points if p.kind == "girth_weld"]
    count = min(max(spec.passages - len(given), 0), len(welds))
    rng = np.random.default_rng([spec.seed, 2])  # stream 2: the sample, independent of the welds
    chosen = [welds[i] for i in rng.choice(len(welds), size=count, replace=False)]
    return sorted(given + chosen, key=lambda p: p.index)


def _passages(study, case, folder, chosen, history, previous, options, force, show_progress):
    """The full passages at the line's state; one whose entry speed moved by at most SPEED_TOLERANCE since
    the last round keeps that round's state (its passage is not run again)."""
    state = {c.index: c for c in history.crossings}
    cases = []
    for point in chosen:
        crossing = state.get(point.index)
        if crossing is None:  # the PIG never reached it (held for good before it)
            continue
        speed = max(crossing.entry_speed_m_s, 0.05)
        last = previous.get(point.label)
        if last is not None and abs(speed - last["drive.velocity"]) <= SPEED_TOLERANCE * last["drive.velocity"]:
            cases.append((point.label, last))
            continue
        overrides = {
            **point.overrides,
            "drive.velocity": speed,
            "flow.pressure": crossing.entry_pressure_front_pa,
            "solver.end_time": passage_end_time(case.config, speed),
        }
        cases.append((point.label, overrides))
    sub = write_sub_study(folder, "passages", study, case, cases, "the full passages at the line's state")
    summary = run_study(sub, folder / "passages", resume=not force, force=force, executor=options,
                        show_progress=show_progress, report=False)  # fmt: skip
    return summary, dict(cases)


def _step_check(study, case, folder, passages, cases, options, force, show_progress) -> dict[str, Any]:
    """The passages of the largest peaks again at half the step (workflows.line_convergence)."""
    names = step_check_cases(passages)
    if not names:
        return {"passages": []}
    halved = [(n, {**cases[n], **halved_steps(case.config)}) for n in names]
    target = half_step_folder(folder)
    sub = write_sub_study(folder, target.name, study, case, halved, "the step check of the largest passages")
    again = run_study(sub, target, resume=not force, force=force, executor=options, show_progress=show_progress,
                      report=False)  # fmt: skip

    def liftoff(which: str, name: str) -> float:
        series = read_case_series((target if which == "halved" else folder / "passages") / name)
        return series_liftoff(series).duration_s if series is not None else math.nan

    return step_check(passages, again, liftoff)


def _records(folder: Path, passages: StudySummary, cfg, friction: float, points):
    """Per feature index its passage record and what it took (the ok passages)."""
    records, takes, by_index = {}, {}, {p.index: p for p in points}
    for entry in passages.cases:
        if entry.ok and entry.metrics is not None:
            index = int(entry.name[1:5])
            series = read_case_series(folder / entry.name)
            take, _ = _take_of(folder, entry, cfg, entry.metrics.steady_friction_force_n or friction, by_index[index])
            takes[index] = take
            records[index] = PassageRecord.of_case(entry, series, take.work_j, take.impulse_n_s)
    return records, takes


def _write_series(path: Path, history: LineHistory) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_suffix(".partial.npz")
    np.savez_compressed(
        temporary,
        time_s=history.time,
        position_m=history.position,
        velocity_m_s=history.velocity,
        pressure_rear_pa=history.pressure_rear,
        pressure_front_pa=history.pressure_front,
    )
    temporary.replace(path)
