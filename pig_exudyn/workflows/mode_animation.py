"""Mode-shape animations of a study's cases (``pig-exudyn animate-modes``): the loop and the folder's index.

For each chosen case the modes are computed (:func:`pig_exudyn.workflows.modes.compute_mode_shapes`),
every requested mode number is checked, and only then is one cycle of each mode rendered
(:func:`pig_exudyn.viz.mode_animation.render_mode`) into ``<case>_modeNN.gif|mp4`` of the output
folder. The folder's index ``modes_animation.md`` (file, frequency, classification, amplitude,
exaggeration; from the template ``report/templates/modes_animation.md.j2``) is kept together with
its machine-readable twin ``modes_animation.json``: a later run adds to or replaces entries, and
entries whose files are gone are dropped.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import re
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from pig_exudyn.config.study import Study
from pig_exudyn.errors import ConfigError
from pig_exudyn.report.templating import render
from pig_exudyn.results.files import write_json_atomic, write_text_atomic
from pig_exudyn.results.layout import MODE_ANIMATION_INDEX_JSON, MODE_ANIMATION_INDEX_MD
from pig_exudyn.results.modal import ModeShapes
from pig_exudyn.simulate.linearise import LINEARISATION
from pig_exudyn.viz.encoders import ffmpeg_executable
from pig_exudyn.viz.mode_animation import ModeAnimationOptions, render_mode, section_disc
from pig_exudyn.workflows.modes import compute_mode_shapes

log = logging.getLogger("pig_exudyn")

INDEX_MD = MODE_ANIMATION_INDEX_MD  #: the folder's index of mode animations (name from results.layout)
INDEX_JSON = MODE_ANIMATION_INDEX_JSON  #: its machine-readable twin
INDEX_TEMPLATE = "modes_animation.md.j2"
#: modes animated when neither a list nor a count is given (Table 2 lists eight)
DEFAULT_FIRST = 8


# ---------------------------------------------------------------- selection


def parse_mode_list(text: str) -> list[int]:
    """Turn ``"1,2,5-7"`` into ``[1, 2, 5, 6, 7]`` (1-based mode numbers, order kept, duplicates dropped).

    Parameters
    ----------
    text : str
        Comma-separated numbers and ``low-high`` ranges.

    Returns
    -------
    list of int
        The mode numbers.

    Raises
    ------
    ConfigError
        Not a comma-separated list of numbers and ranges, or a number below 1.
    """
    orders: list[int] = []
    for part in str(text).split(","):
        part = part.strip()
        match = re.fullmatch(r"(\d+)(?:\s*-\s*(\d+))?", part)
        if match is None:
            raise ConfigError(f"{text!r} is not a list of mode numbers; use e.g. 1,2,5-7", key="--modes")
        lo = int(match.group(1))
        hi = int(match.group(2)) if match.group(2) else lo
        if lo < 1 or hi < lo:
            raise ConfigError(f"{part!r} is out of range; mode numbers start at 1 (ranges low-high)", key="--modes")
        orders += [k for k in range(lo, hi + 1) if k not in orders]
    return orders


def select_cases(study: Study, name: str | None) -> list:
    """Return the study's cases to animate: the named one, or all of them.

    Parameters
    ----------
    study : Study
        The loaded study.
    name : str or None
        A case name, or None for every case.

    Returns
    -------
    list of StudyCase
        The cases.

    Raises
    ------
    ConfigError
        No case of that name (the message lists the cases).
    """
    if name is None:
        return list(study.cases)
    for case in study.cases:
        if case.name == name:
            return [case]
    raise ConfigError(
        f"{name!r} is not a case of study {study.name}; choose one of {', '.join(c.name for c in study.cases)}",
        key="--case",
    )


def resolve_orders(orders: Sequence[int] | None, first: int | None, available: int, case: str) -> list[int]:
    """The 1-based mode numbers to animate, checked against the ``available`` modes of ``case``.

    Raises
    ------
    ConfigError
        Both a list and a count, a count below 1, or a mode number beyond the available ones.
    """
    if orders is not None and first is not None:
        raise ConfigError("give either --modes or --first, not both", key="--modes")
    if first is not None:
        if first < 1:
            raise ConfigError(f"{first} is out of range; must be >= 1", key="--first")
        if first > available:
            raise ConfigError(f"{first} is out of range; case {case} has {available} modes", key="--first")
        return list(range(1, first + 1))
    if orders is None:
        return list(range(1, min(DEFAULT_FIRST, available) + 1))
    beyond = [k for k in orders if not 1 <= k <= available]
    if beyond:
        raise ConfigError(f"mode {beyond[0]} is out of range; case {case} has modes 1 .. {available}", key="--modes")
    return list(orders)


# ---------------------------------------------------------------- the command


@dataclass(frozen=True)
class ModeAnimation:
    """One written animation (an entry of the index)."""

    file: str  #: name in the output folder
    case: str
    mode: int  #: 1-based order
    frequency_hz: float  #: [Hz]
    eigenvalue: float  #: omega^2 [1/s^2]
    kind: str
    label: str  #: classification
    format: str
    frames: int
    fps: float
    amplitude_m: float  #: [m] largest true point displacement
    exaggeration: float  #: [-] drawn displacements / true ones
    section_disc: str
    study: str
    created: str


def mode_file_name(case: str, order: int, fmt: str) -> str:
    """``<case>_modeNN.<fmt>``: the file of the 1-based mode ``order`` of ``case``."""
    return f"{case}_mode{order:02d}.{fmt}"


def animate_modes(
    study: Study,
    out_dir: Path,
    *,
    case: str | None = None,
    orders: Sequence[int] | None = None,
    first: int | None = None,
    options: ModeAnimationOptions | None = None,
    progress=None,
) -> list[ModeAnimation]:
    """Animate the chosen modes of the chosen cases of ``study`` into ``out_dir`` and update its index.

    Every case's modes are computed and every requested number is checked before a file is written.

    Parameters
    ----------
    study : Study
        The loaded study.
    out_dir : Path
        The animations' folder (with its index).
    case : str, optional
        One case of the study; default every case.
    orders : sequence of int, optional
        1-based mode numbers.
    first : int, optional
        Or the first ``first`` modes; default the first :data:`DEFAULT_FIRST`.
    options : ModeAnimationOptions, optional
        Amplitude, frames per cycle, format, frame rate, exaggeration and size; default the defaults.
    progress : callable, optional
        Called with each animation's entry once it is written.

    Returns
    -------
    list of ModeAnimation
        The entries of the animations written.

    Raises
    ------
    ConfigError
        Unknown case, a mode number out of range, bad options, no ffmpeg for MP4, or ``out_dir`` is a file.
    SimulationError
        The linearisation of a case failed.
    """
    options = options or ModeAnimationOptions()
    options.check()
    if orders is not None and first is not None:
        raise ConfigError("give either --modes or --first, not both", key="--modes")
    if first is not None and first < 1:
        raise ConfigError(f"{first} is out of range; must be >= 1", key="--first")
    if options.fmt == "mp4" and ffmpeg_executable() is None:
        raise ConfigError(
            "MP4 needs ffmpeg: apt-get install ffmpeg, or pip install imageio-ffmpeg; or use --format gif",
            key="--format",
        )
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise ConfigError("exists and is not a folder", key="--out")
    planned = plan_animations(study, case, orders, first)  # everything is checked before anything is written
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    created = datetime.now(timezone.utc).isoformat(timespec="seconds")
    for shapes, chosen in planned:
        for order in chosen:
            mode = shapes.modes[order - 1]
            name = mode_file_name(shapes.name, order, options.fmt)
            frames = render_mode(shapes, order, out_dir / name, options)
            entry = ModeAnimation(
                name,
                shapes.name,
                order,
                mode.frequency_hz,
                mode.eigenvalue,
                mode.kind,
                mode.label,
                options.fmt,
                frames,
                options.fps,
                options.amplitude,
                options.drawn_exaggeration,
                section_disc(mode),
                study.name,
                created,
            )
            written.append(entry)
            if progress is not None:
                progress(entry)
    update_index(out_dir, written)
    return written


def plan_animations(
    study: Study, case: str | None, orders: Sequence[int] | None, first: int | None
) -> list[tuple[ModeShapes, list[int]]]:
    """The mode shapes of every chosen case and the mode numbers to animate of each (all checked).

    Raises
    ------
    ConfigError
        Unknown case, or a mode number out of range.
    SimulationError
        The linearisation of a case failed.
    """
    planned = []
    for study_case in select_cases(study, case):
        shapes = drawable(compute_mode_shapes(study_case.config, study_case.name))
        chosen = resolve_orders(orders, first, len(shapes.modes), study_case.name)
        log.info("modes of case %s: %d, animating %s", study_case.name, len(shapes.modes), ", ".join(map(str, chosen)))
        planned.append((shapes, chosen))
    return planned


def drawable(shapes: ModeShapes) -> ModeShapes:
    """``shapes`` with the bodies to draw where its system is a kinematic tree (links, not bodies).

    The tree's coordinates are drawn as the redundant model's bodies in the poses the tree gives them,
    as a solved minimal case is replayed (:func:`pig_exudyn.workflows.viz.replay_system`).
    """
    if getattr(shapes.system, "tree", None) is None:
        return shapes
    from pig_exudyn.workflows.viz import tree_as_bodies

    bodies, view = tree_as_bodies(shapes.config, shapes.system)
    return dataclasses.replace(shapes, drawn=bodies, view=view)


def read_index(out_dir: Path) -> list[dict[str, Any]]:
    """The entries of ``out_dir``'s ``modes_animation.json`` whose files still exist ([] if none or unreadable)."""
    path = Path(out_dir) / INDEX_JSON
    try:
        entries = json.loads(path.read_text()).get("animations", [])
    except (OSError, ValueError, AttributeError):
        if path.exists():
            log.info("%s is unreadable; starting a new index", path)
        return []
    return [
        e
        for e in entries
        if isinstance(e, dict) and isinstance(e.get("file"), str) and (Path(out_dir) / e["file"]).is_file()
    ]


def update_index(out_dir: Path, written: Iterable[ModeAnimation]) -> None:
    """Merge ``written`` into the folder's index (same file name: replaced) and rewrite both index files."""
    entries = {e["file"]: e for e in read_index(out_dir)}
    entries.update({w.file: asdict(w) for w in written})
    ordered = sorted(entries.values(), key=lambda e: (str(e.get("case")), int(e.get("mode", 0)), str(e.get("format"))))
    write_json_atomic(Path(out_dir) / INDEX_JSON, {"linearisation": LINEARISATION, "animations": ordered})
    write_text_atomic(Path(out_dir) / INDEX_MD, index_markdown(ordered))


def index_markdown(entries: Sequence[dict[str, Any]]) -> str:
    """``modes_animation.md``: one row per animation file (entries as in ``modes_animation.json``)."""
    return render(INDEX_TEMPLATE, keep_trailing_newline=True, linearisation=LINEARISATION, entries=entries)
