"""The full multibody passages of a line: its features, the passage table and the passages at the line's state.

A line's features (:func:`line_points`) are its girth welds (positions and heights drawn from the
line's seed, :mod:`pig_exudyn.config.line_spec`) and the features the study lists. Each becomes the
overrides of a multibody case: a girth weld its ``weld.height``; a dent a smooth inward bump of its
depth and length over a clock sector (the clock-dependent wall's hi-lo sector of
:func:`pig_exudyn.geometry.clock_wall` on a bead of negligible base height, :data:`DENT_BASE_HEIGHT`;
the sector's width is the dent's length over the pipe radius - assumption: a round dent - and its
edges ramp over a quarter of it); a bore step the stepped wall of :class:`pig_exudyn.geometry.BoreStep`
(``pipe.step``, its taper at ``weld.position``, no bead), its position on the line the centre of its
taper's contact span. Every feature past a bore step is passed in the bore it left: its case's
``disc.interference`` is the nominal one less the steps before it (a narrower bore squeezes the discs
more); the medium's columns keep the nominal bore (assumption: a step of a millimetre changes a 150 mm
bore's area by ~3 %).

The passages run as ordinary studies in sub-folders of the line case (``passage_table/``,
``passages/``), each with its own ``summary.json`` and report, through the study executor: local
processes or Dask. A rerun resumes them: a passage whose configuration hash is unchanged is never
recomputed (:func:`pig_exudyn.workflows.study.run_study` with ``resume``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from pig_exudyn.config.line_spec import LineSpec, bead_heights, weld_positions
from pig_exudyn.config.records import PigConfig
from pig_exudyn.config.specs import PARAMETER_SPECS
from pig_exudyn.config.study import Study, StudyCase, load_study
from pig_exudyn.errors import ConfigError
from pig_exudyn.geometry import BoreStep, contact_reach

DENT_BASE_HEIGHT = 1e-5  #: [m] the bead a dent's sector sits on outside it: 10 um, a ~1e-3 of any dent
PASSAGE_LEAD = 0.1  #: [m] travel past the rear disc's contact before a passage's record ends
PASSAGE_SETTLE = 0.05  #: [s] and the time after it (the discs' ring-down at their ~50-190 Hz modes)


@dataclass(frozen=True)
class LinePoint:
    """A feature of the line and the multibody case that passes it."""

    index: int  #: by position along the line
    kind: str  #: ``girth_weld``, ``dent`` or ``bore_step``
    position: float  #: [m]
    reach: float  #: [m] a disc's contact window half-length
    overrides: dict[str, Any] = field(default_factory=dict)  #: dotted key -> SI value of its passage case
    table_key: str = ""  #: the passage-table row it reads (welds share rows by height)
    height: float = 0.0  #: [m] bead height, dent depth or bore step (negative narrowing)
    bore: float = 0.0  #: [m] the change of the bore's radius the steps before it made (negative: narrower)

    @property
    def label(self) -> str:
        """Its case name, e.g. ``f0012_girth_weld``."""
        return f"f{self.index:04d}_{self.kind}"


def line_points(spec: LineSpec, cfg: PigConfig) -> list[LinePoint]:
    """The line's features in order of position, each with its passage overrides.

    Parameters
    ----------
    spec : LineSpec
        The line.
    cfg : PigConfig
        A line case's configuration (its bead length, tip radius and pipe).

    Returns
    -------
    list of LinePoint
        Girth welds from the seed and the listed features, by position.

    Raises
    ------
    ConfigError
        A bore step that leaves the discs off the wall or folds their rods, named by its key.
    """
    raw = []
    positions = weld_positions(spec)
    for position, height in zip(positions, bead_heights(spec, len(positions))):
        raw.append(("girth_weld", float(position), {"height": float(height)}, None))
    for i, feature in enumerate(spec.features):
        raw.append((feature.kind, feature.position, dict(feature.values), i))
    raw.sort(key=lambda item: item[1])
    points, narrowed = [], 0.0
    for index, (kind, position, values, given) in enumerate(raw):
        point = _point(index, kind, position, values, given, cfg)
        if narrowed:  # past a bore step: the discs pass this feature in the bore the steps left
            interference = cfg.disc.interference - narrowed
            point = replace(point, overrides={**point.overrides, "disc.interference": interference}, bore=narrowed)
        if kind == "bore_step":
            narrowed += values["step"]
            _check_squeeze(cfg, cfg.disc.interference - narrowed, given)
        points.append(point)
    return points


def _check_squeeze(cfg: PigConfig, interference: float, given: int) -> None:
    """Refuse a bore step whose bore leaves the discs off the wall or folds their rods (the case's rules)."""
    half_rod = 0.5 * cfg.disc.rod_length
    if not 0.0 < interference < half_rod:
        raise ConfigError(
            f"past this step the discs' interference is {interference:g} m; it must stay in (0, disc.rod_length/2 = "
            f"{half_rod:g} m): a wider bore lifts the discs off the wall, a rod folded by 60 degrees leaves no lip",
            key=f"line.features[{given}].step",
        )


def _point(index: int, kind: str, position: float, values: dict, given: int | None, cfg: PigConfig) -> LinePoint:
    tip = cfg.contact.tip_radius
    if kind == "girth_weld":
        height = values["height"]
        return LinePoint(
            index, kind, position, max(contact_reach(height, cfg.weld.length, tip), 1e-4),
            {"weld.height": height}, f"weld_{1e6 * height:.0f}um", height,
        )  # fmt: skip
    if kind == "dent":
        depth, length, clock = values["depth"], values["length"], values["clock"]
        width = min(length / (0.5 * cfg.pipe.inner_diameter), 2.0 * math.pi)
        start = (clock - 0.5 * width) % (2.0 * math.pi)  # the sector centred on the dent's clock
        overrides = {
            "weld.height": DENT_BASE_HEIGHT,
            "weld.length": length,
            "weld.hilo_height": depth,
            "weld.hilo_start": start,
            "weld.hilo_end": start + width,
            "weld.hilo_ramp": 0.25 * width,
        }  # the step planner's windows span the dent: a bead of its length is touched over its whole length
        reach = contact_reach(depth + DENT_BASE_HEIGHT, length, tip)
        return LinePoint(index, kind, position, reach, overrides, f"dent_{index:04d}", depth)
    if kind == "bore_step":
        step = BoreStep(
            values["step"], cfg.weld.position, cfg.pipe.step_taper, cfg.pipe.radius
        )  # at the passage's place
        enter, leave = step.contact_span(tip)
        overrides = {"weld.height": 0.0, "pipe.step": step.step, "pipe.step_position": step.start}
        centre = position + taper_centre_offset(cfg, step.step)  # the window's centre: F0 changes there
        return LinePoint(index, kind, centre, max(0.5 * (leave - enter), 1e-4), overrides, f"step_{index:04d}",
                         step.step)  # fmt: skip
    raise ConfigError(f"a {kind} is not passed by the multibody model", key=f"line.features[{given}].kind")


def taper_centre_offset(cfg: PigConfig, step: float) -> float:
    """[m] how far past the taper's start the centre of its contact span lies (a tip centre's x): where a
    line puts a bore step's window, and where each disc's friction changes."""
    enter, leave = BoreStep(step, 0.0, cfg.pipe.step_taper, cfg.pipe.radius).contact_span(cfg.contact.tip_radius)
    return 0.5 * (enter + leave)


def pig_mass(config: PigConfig) -> float:
    """[kg] everything that moves axially: the body and both discs' segments."""
    d = config.disc
    return config.body.mass + 2 * d.segments * (d.block_mass + d.rod_mass)


def passage_end_time(cfg: PigConfig, speed: float) -> float:
    """[s] a passage's record: until the rear disc is :data:`PASSAGE_LEAD` past the feature, then settled."""
    travel = cfg.weld.position - cfg.disc.rear_position + PASSAGE_LEAD
    return travel / max(speed, 0.05) + PASSAGE_SETTLE


def table_rows(points: list[LinePoint]) -> dict[str, LinePoint]:
    """One representative point per passage-table row (welds of one height share a row)."""
    rows: dict[str, LinePoint] = {}
    for point in points:
        rows.setdefault(point.table_key, point)
    return rows


def table_heights(points: list[LinePoint], count: int = 3, bore: float | None = None) -> list[float]:
    """[m] the girth-weld heights the table holds: ``count`` from the lowest to the tallest drawn (of the
    welds in the bore ``bore`` left by the steps before them, :attr:`LinePoint.bore`; None: of all)."""
    heights = sorted({p.height for p in points if p.kind == "girth_weld" and bore in (None, p.bore)})
    if len(heights) <= count:
        return heights
    return [float(h) for h in np.linspace(heights[0], heights[-1], count)]


def weld_rows(points: list[LinePoint], cfg: PigConfig) -> dict[str, tuple[float, float, dict[str, Any]]]:
    """The passage table's girth-weld rows: per bore the welds meet (the nominal one, and the one past each
    bore step), :func:`table_heights` of the welds in it - key -> (height [m], bore [m], case overrides)."""
    rows = {}
    for bore in sorted({p.bore for p in points if p.kind == "girth_weld"}, reverse=True):
        tag = f"_in{1e6 * (cfg.disc.interference - bore):.0f}um" if bore else ""  # a narrower bore squeezes more
        squeeze = {"disc.interference": cfg.disc.interference - bore} if bore else {}
        for h in table_heights(points, bore=bore):
            rows[f"weld_{1e6 * h:.0f}um{tag}"] = (h, bore, {"weld.height": h, **squeeze})
    return rows


def write_sub_study(
    folder: Path, name: str, study: Study, case: StudyCase, cases: list[tuple[str, dict[str, Any]]], what: str
) -> Study:
    """Write and load the study of a line case's passages: the line case's settings, one case per passage.

    Parameters
    ----------
    folder : Path
        Where its file goes (``<line case>/<name>.yaml``).
    name : str
        The sub-study's name (its folder's).
    study, case : Study, StudyCase
        The line study and the line case (their overrides go to every passage).
    cases : list of (str, dict)
        Case name -> dotted key -> SI value (numbers in SI units, as the loader reads plain numbers).
    what : str
        Its description.

    Returns
    -------
    Study
        The loaded, validated sub-study.
    """
    common = {k: v for k, v in {**study.common, **case.overrides}.items() if not k.startswith("line.")}
    data = {
        "name": name,
        "description": what,
        "parameters": study.parameter_set.name,
        "set": common,
        "cases": [{"name": n, "set": {k: _si_text(k, v) for k, v in o.items()}} for n, o in cases],
    }
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return load_study(path)


def _si_text(key: str, value: Any) -> Any:
    """A generated quantity as text with its SI unit (the loader wants the unit in the value)."""
    spec = PARAMETER_SPECS.get(key)
    unit = spec.unit if spec is not None and spec.kind == "quantity" and not spec.unit_power_key else ""
    return f"{float(value):.9g} {unit}" if unit else value
