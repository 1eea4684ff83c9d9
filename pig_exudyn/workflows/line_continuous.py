"""``line.method: continuous``: the full multibody model over the whole line, the reference for short lines.

One flow-driven multibody case (``<case>/continuous/line/``) meets every girth weld of the line as a
bead of one train (``weld.train``: the crests at the welds' line positions, the PIG's centre at the
line's start at t = 0), its flow columns the study's behind the PIG and the whole line ahead of it
(``flow.downstream_length`` = line length + the study's downstream column). Its record is then read
per feature as the two-scale line reads its passages: each feature's window runs from its front
disc's entry into the contact window (:data:`WINDOW_LEAD` before) to its rear disc's exit (plus
:data:`WINDOW_SETTLE`), its peaks are the case's metrics over that window, its lift-off and work
those of :mod:`pig_exudyn.analysis.line_readings` and :mod:`pig_exudyn.analysis.passage_take`.

A bore step is the case's stepped wall (``pipe.step``, its taper at the step's line position); the welds
past it stand on the narrower bore. Each feature's work is counted beyond the friction of the bore
the PIG is in: the preload's before the step, the step's own switch over its window
(:func:`pig_exudyn.analysis.passage_take.step_friction`), the narrower bore's past it.

What it cannot take yet is refused in one line naming the key: a dent (the train holds girth welds),
more than one bore step (the case has one wall), an inclined line (the multibody model's gravity is
vertical).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from pig_exudyn.analysis.line_readings import LineReadings, PassageRecord, line_readings
from pig_exudyn.analysis.metrics import METRIC_BY_KEY, PEAK_KEYS, peak_abs
from pig_exudyn.analysis.passage_take import passage_take, step_friction
from pig_exudyn.errors import ConfigError
from pig_exudyn.results.summary import CaseSummary
from pig_exudyn.results.timeseries import TimeSeries, read_case_series
from pig_exudyn.workflows.line_passages import LinePoint, pig_mass, taper_centre_offset, write_sub_study
from pig_exudyn.workflows.study import run_study

WINDOW_LEAD = 0.02  #: [s] a feature's window opens this long before its front disc's contact window
WINDOW_SETTLE = 0.05  #: [s] and closes this long after its rear disc's (the passages' own settle time)
CONTINUOUS_CASE = "line"


def check_continuous(spec, points: list[LinePoint], source: str | None = None) -> None:
    """Refuse, naming the key, what the continuous model cannot pass yet (before anything runs)."""
    steps = 0
    for i, feature in enumerate(spec.features):
        steps += feature.kind == "bore_step"
        if feature.kind not in ("girth_weld", "bore_step") or steps > 1:
            raise ConfigError(
                f"a {feature.kind} is passed by two_scale only (continuous meets girth welds and one bore step)",
                source=source,
                key=f"line.features[{i}].kind",
            )
    if any(angle != 0.0 for _, angle in spec.inclination):
        raise ConfigError(
            "continuous runs a level line (the multibody model's gravity is vertical); use two_scale",
            source=source,
            key="line.inclination",
        )


def continuous_config(config, spec, points: list[LinePoint]):
    """The line case's configuration with every weld in one train and the line ahead in its flow column."""
    train = tuple((p.position, p.height) for p in points if p.kind == "girth_weld")
    flow = replace(config.flow, downstream_length=spec.length + config.flow.downstream_length)
    end = spec.length / config.drive.velocity * 1.05 + 0.5  # the arrival with a margin for slow passages
    # a line without welds has no bead at all (an empty train would leave the study's single weld)
    weld = replace(config.weld, train=train) if train else replace(config.weld, height=0.0, train=())
    pipe = config.pipe
    for p in (p for p in points if p.kind == "bore_step"):  # its taper where the line lists it
        start = p.position - taper_centre_offset(config, p.height)
        pipe = replace(pipe, step=p.height, step_position=start)
    return replace(config, weld=weld, pipe=pipe, flow=flow, solver=replace(config.solver, end_time=end))


def run_continuous(study, case, points, folder: Path, options, force: bool, show_progress: bool, say) -> LineReadings:
    """Run a line case by ``continuous`` into ``folder`` and read it (see the module text).

    Parameters
    ----------
    study, case : Study, StudyCase
        The line study and the case.
    points : list of LinePoint
        The line's features (girth welds only).
    folder : Path
        The case's folder.
    options : ExecutorOptions
        Where the case runs.
    force : bool
        Run it again even if finished with the same configuration.
    show_progress : bool
        Its progress bar.
    say : callable
        The one-line progress.

    Returns
    -------
    LineReadings
        What ``line_summary.json`` holds.
    """
    spec = case.line or study.line
    config = continuous_config(case.config, spec, points)
    sub = write_sub_study(folder, "continuous", study, case, [(CONTINUOUS_CASE, {})], "the whole line in one run")
    sub = replace(sub, cases=(replace(sub.cases[0], config=config),))
    say(
        f"{case.name}: continuous, {len(config.weld.train)} welds in one multibody run of "
        f"{config.solver.end_time:.4g} s"
    )
    summary = run_study(sub, folder / "continuous", resume=not force, force=force, executor=options,
                        show_progress=show_progress, report=False)  # fmt: skip
    entry = summary.case(CONTINUOUS_CASE)
    if entry is None or not entry.ok:
        raise RuntimeError(f"the continuous line failed: {entry.error if entry else 'missing'}")
    series = read_case_series(folder / "continuous" / CONTINUOUS_CASE)
    history, records = read_continuous(series, config, points, entry, spec.length)
    return line_readings(spec, points, history, records, 1, config.disc.rod_length, "continuous")


@dataclass
class _Crossing:
    index: int
    entry_time_s: float
    entry_speed_m_s: float
    entry_pressure_front_pa: float
    exit_time_s: float
    exit_speed_m_s: float


def read_continuous(series: TimeSeries, config, points: list[LinePoint], entry: CaseSummary, length: float):
    """The continuous record as the line readings take it: a history and a passage record per feature.

    Parameters
    ----------
    series : TimeSeries
        The continuous case's record.
    config : PigConfig
        Its configuration (the train, the discs).
    points : list of LinePoint
        The line's features.
    entry : CaseSummary
        Its summary entry (the steady friction).
    length : float
        [m] the line.

    Returns
    -------
    (namespace, dict)
        ``position``, ``velocity``, ``crossings`` and ``arrival_time_s`` of the line; feature index ->
        its :class:`~pig_exudyn.analysis.line_readings.PassageRecord` over its window.
    """
    t = np.asarray(series["time_s"], dtype=float)
    x = np.asarray(series["axial_position_m"], dtype=float)
    x = x - x[0]  # the centre from its place at t = 0, the line's start
    v = np.asarray(series["axial_velocity_m_s"], dtype=float)
    front, rear = config.disc.front_position, config.disc.rear_position
    pressure = series["pressure_downstream_pa"] if series.has("pressure_downstream_pa") else np.full_like(t, math.nan)
    crossings, records = [], {}
    friction = entry.metrics.steady_friction_force_n if entry.metrics else math.nan
    m = entry.metrics  # the preload's normal forces: a bore step's friction before it
    for point in points:
        opens, closes = point.position - point.reach - front, point.position + point.reach - rear
        if x[-1] < closes:
            break  # the run ended before the PIG had passed it
        i_in, i_out = int(np.searchsorted(x, opens)), int(np.searchsorted(x, closes))
        crossings.append(_Crossing(point.index, t[i_in], v[i_in], float(pressure[i_in]), t[i_out], v[i_out]))
        mask = (t >= t[i_in] - WINDOW_LEAD) & (t <= t[i_out] + WINDOW_SETTLE)
        window = TimeSeries({name: np.asarray(values)[mask] for name, values in series.columns.items()})
        peaks = {key: METRIC_BY_KEY[key].from_si(peak_abs(window[METRIC_BY_KEY[key].column])) for key in PEAK_KEYS}
        rear_touch = float(np.interp(point.position - point.reach - rear, x, t))
        resisted = friction
        if point.kind == "bore_step":  # the switch over its window, then the narrower bore's friction
            here = x[mask][0]  # the discs' contact points at the window's start, in line coordinates
            normals = (m.steady_normal_force_front_disc_n, m.steady_normal_force_rear_disc_n)
            step = step_friction(window, friction, normals, (front + here, rear + here), point.position)
            resisted, friction = step.at(window["time_s"]), friction + sum(step.change_n)
        take = passage_take(window, pig_mass(config), resisted, rear_touch)
        records[point.index] = PassageRecord(
            point.label, window, take.work_j, take.impulse_n_s, peaks, f"continuous/{CONTINUOUS_CASE}"
        )
    arrival = float(np.interp(length, x, t)) if x[-1] >= length else math.nan
    history = SimpleNamespace(position=x, velocity=v, crossings=tuple(crossings), arrival_time_s=arrival)
    return history, records
