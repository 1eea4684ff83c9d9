"""Headless animations of the full model's mode shapes (``pig-exudyn animate-modes``).

For each requested mode of a case the model is linearised exactly as :func:`pig_exudyn.simulate.linearise.compute_modes`
does it (preloaded equilibrium from :func:`pig_exudyn.simulate.preload.preloaded_system`, axial and roll
pins deactivated, complete stiffness, undamped eigen-solution), and one cycle of the mode is drawn:

* frame ``k`` (``k = 0 .. K-1``) puts the rebuilt system into ``q = q0 + A sin(2 pi k / K) phi``, where
  ``q0`` are the equilibrium ODE2 coordinates and ``phi`` the mode shape over the ODE2 coordinates,
  normalised so that the largest displacement of any drawn point (body outline, hub plates,
  blocks/hinges, rod tips) is the amplitude ``A`` (default 1 mm) and signed so that this largest
  displacement's dominant component is positive;
* the drawn points are ``p0 + E (p(q) - p0)``: every displacement from the equilibrium, axial and
  radial, is drawn ``E`` times larger (default: ``E`` so that ``A`` is drawn as 10 mm); the frame says so.
  (The weld-passage animation exaggerates radial deviations only; here rod flapping moves the tips
  axially, so all components are scaled.)

Each frame shows the side view of :class:`pig_exudyn.viz.weld_animation.MatplotlibRenderer` (section
``y = 0``; out-of-plane segments grey), with a fixed camera so that rigid translations are seen, and
a cross-section (y-z plane, seen from ahead) of the disc the mode lives on (the front disc for body
modes and modes of both discs): there nodal-diameter patterns are visible, the tips' axial motion
drawn as red (forward, +x) and blue (backward) dots whose size grows with the motion.

Files: ``<case>_modeNN.gif|mp4`` in the output folder, and the folder's index ``modes_animation.md``
(file, frequency, classification, amplitude, exaggeration), kept together with its machine-readable
twin ``modes_animation.json``; a later run adds to or replaces entries, entries whose files are gone
are dropped.
"""
from __future__ import annotations

import json
import logging
import math
import os
import re
import tempfile
from dataclasses import asdict, dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np
from matplotlib.patches import Circle, Wedge

from pig_exudyn.viz.encoders import ffmpeg_executable, open_writer, writer_abort
from pig_exudyn.viz.frames import geometry_from_points, point_positions, tracked_points
from pig_exudyn.viz.renderers import MatplotlibRenderer
from pig_exudyn.viz.weld_animation import AnimationOptions
from pig_exudyn.config.specs import PigConfig
from pig_exudyn.errors import ConfigError, SimulationError
from pig_exudyn.analysis.modal import Mode
from pig_exudyn.simulate.linearise import LINEARISATION, classified_modes, equilibrium_system, linearise, undamped_eigen
from pig_exudyn.config.study import Study
from pig_exudyn.viz.display import display_problem
from pig_exudyn.viz.exudyn_graphics import add_graphics, configure_visualization
from pig_exudyn.viz.replay import ReplayCase

log = logging.getLogger("pig_exudyn")

INDEX_MD = "modes_animation.md"
INDEX_JSON = "modes_animation.json"
#: modes animated when neither a list nor a count is given (Table 2 lists eight)
DEFAULT_FIRST = 8
#: [m] default amplitude of the largest point displacement
DEFAULT_AMPLITUDE = 1e-3
#: [m] the amplitude is drawn this large by default (sets the default exaggeration)
DEFAULT_DRAWN_AMPLITUDE = 10e-3
#: [m] largest allowed amplitude (the shapes are linear; the drawing exaggerates anyway)
MAX_AMPLITUDE = 10e-3
MAX_FRAMES_PER_CYCLE = 240


# ---------------------------------------------------------------------------------------------
# Options and selection
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ModeAnimationOptions:
    """How the mode animations are drawn (SI units)."""

    amplitude: float = DEFAULT_AMPLITUDE   #: [m] largest true point displacement
    frames_per_cycle: int = 24             #: K
    fmt: str = "gif"                       #: "gif" (Pillow) or "mp4" (ffmpeg)
    fps: float = 12.0                      #: [1/s] video frame rate
    exaggeration: float | None = None      #: [-] displacements drawn E times larger; None: A drawn as 10 mm
    width: int = 1000                      #: [px] even
    height: int = 440                      #: [px] even

    @property
    def drawn_exaggeration(self) -> float:
        if self.exaggeration is not None:
            return float(self.exaggeration)
        return max(1.0, DEFAULT_DRAWN_AMPLITUDE / self.amplitude)

    def check(self) -> None:
        """Raise ConfigError for an option out of range (names the CLI option)."""
        if not (math.isfinite(self.amplitude) and 0.0 < self.amplitude <= MAX_AMPLITUDE):
            raise ConfigError(f"{self.amplitude:g} m is out of range; must be > 0 and <= {1e3 * MAX_AMPLITUDE:g} mm",
                              key="--amplitude")
        if not 4 <= self.frames_per_cycle <= MAX_FRAMES_PER_CYCLE:
            raise ConfigError(f"{self.frames_per_cycle} is out of range; must be 4 .. {MAX_FRAMES_PER_CYCLE}",
                              key="--frames-per-cycle")
        self.animation_options().check()  # format, fps, exaggeration >= 1, size

    def animation_options(self) -> AnimationOptions:
        """The weld-animation options the shared renderer and writers read."""
        return AnimationOptions(fps=self.fps, fmt=self.fmt, view="side", renderer="matplotlib",
                                exaggeration=self.drawn_exaggeration, width=self.width, height=self.height)


def parse_mode_list(text: str) -> list[int]:
    """``"1,2,5-7"`` -> ``[1, 2, 5, 6, 7]`` (1-based mode numbers, order kept, duplicates dropped).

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
    """The study's cases to animate: the named one, or all of them.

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
    raise ConfigError(f"{name!r} is not a case of study {study.name}; choose one of "
                      f"{', '.join(c.name for c in study.cases)}", key="--case")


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


# ---------------------------------------------------------------------------------------------
# Mode shapes
# ---------------------------------------------------------------------------------------------


@dataclass
class ModeShapes:
    """The modes of one case with their shapes, and the rebuilt system at its equilibrium."""

    name: str
    config: PigConfig
    system: Any                #: PigSystem at the preloaded equilibrium (pins off)
    q0: np.ndarray             #: (n,) equilibrium ODE2 coordinates [m, rad]
    modes: tuple[Mode, ...]    #: as :func:`pig_exudyn.simulate.linearise.compute_modes` gives them
    vectors: np.ndarray        #: (n, n_modes) mode shapes over the ODE2 coordinates, column i = modes[i]

    def shape(self, order: int) -> np.ndarray:
        """The raw (mass-normalised) shape of the 1-based mode ``order``."""
        return self.vectors[:, order - 1]

    def replay(self, rows: np.ndarray) -> ReplayCase:
        """A :class:`ReplayCase` whose 'solution' rows are ``rows`` (k, q) at times 0, 1, 2, ...

        It lets the weld-animation renderer draw the frames: row 0 is its nominal (undeformed) state.
        """
        rows = np.atleast_2d(rows)
        data = np.column_stack([np.arange(rows.shape[0], dtype=float), rows])
        solution = {"data": data, "columnsExported": [rows.shape[1], 0, 0], "nRows": rows.shape[0]}
        return ReplayCase(Path(self.name), self.name, self.config, self.system, solution, None)


def compute_mode_shapes(cfg: PigConfig, name: str = "case") -> ModeShapes:
    """The undamped modes of :func:`pig_exudyn.simulate.linearise.compute_modes` together with their shape vectors.

    Same steps and order as ``compute_modes`` (equilibrium, linearisation, eigen-solution sorted by
    frequency, classification); the damped modes at steady sliding and Exudyn's comparison
    frequencies are not computed (they do not change the undamped modes).

    Raises
    ------
    SimulationError
        The equilibrium or the eigen-solution failed, or a frequency is not finite.
    """
    import exudyn as exu

    system, q0 = equilibrium_system(cfg)
    try:
        eigenvalues, vectors, _ = undamped_eigen(linearise(system, q0))
    except exu.ExudynError as exc:
        raise SimulationError(f"linearisation failed: {exc}") from None
    modes, shapes = classified_modes(system, q0, eigenvalues, vectors)
    return ModeShapes(name, cfg, system, q0, modes, shapes)


def point_displacements(shapes: ModeShapes, vector: np.ndarray) -> np.ndarray:
    """Linearised displacements (n_points, 3) [m per unit of ``vector``] of the drawn points.

    Central differences of the drawn points' positions (:func:`pig_exudyn.viz.weld_animation.point_positions`)
    along ``vector``, with a step that moves no coordinate more than 1e-6.
    """
    case = shapes.replay(shapes.q0)
    scale = float(np.max(np.abs(vector)))
    if scale == 0.0:
        return np.zeros((len(tracked_points(case)[0]), 3))
    eps = 1e-6 / scale
    plus = point_positions(case, shapes.q0 + eps * vector, 0.0)
    minus = point_positions(case, shapes.q0 - eps * vector, 0.0)
    return (plus - minus) / (2.0 * eps)


def normalised_shape(shapes: ModeShapes, order: int, amplitude: float) -> np.ndarray:
    """Mode ``order`` scaled so that its largest point displacement is ``amplitude`` [m].

    Signed so that the dominant component of that largest displacement is positive.
    """
    phi = shapes.shape(order)
    u = point_displacements(shapes, phi)
    norms = np.linalg.norm(u, axis=1)
    i = int(np.argmax(norms))
    if norms[i] == 0.0:
        raise SimulationError(f"mode {order} of case {shapes.name} moves no drawn point")
    sign = 1.0 if u[i, int(np.argmax(np.abs(u[i])))] >= 0.0 else -1.0
    return sign * amplitude / float(norms[i]) * phi


def mode_coordinates(shapes: ModeShapes, order: int, amplitude: float, frames: int) -> np.ndarray:
    """(frames, n) coordinates ``q0 + A sin(2 pi k / K) phi`` of one cycle of mode ``order``."""
    phi = normalised_shape(shapes, order, amplitude)
    phase = np.sin(2.0 * math.pi * np.arange(frames) / frames)
    return shapes.q0[None, :] + phase[:, None] * phi[None, :]


def mode_frame_points(shapes: ModeShapes, order: int, amplitude: float, frames: int) -> np.ndarray:
    """(frames, n_points, 3) true positions [m] of the drawn points over one cycle (no exaggeration).

    The points are those of :class:`pig_exudyn.viz.weld_animation.FrameGeometry` (see ``_geometry``).
    """
    rows = mode_coordinates(shapes, order, amplitude, frames)
    case = shapes.replay(rows)
    return np.array([point_positions(case, q, float(k)) for k, q in enumerate(rows)])


def section_disc(mode: Mode) -> str:
    """The disc drawn in the cross-section: the mode's own, else the front one."""
    return mode.disc if mode.disc in ("front", "rear") else "front"


def format_hz(value: float) -> str:
    if value != 0.0 and (abs(value) < 1e-2 or abs(value) >= 1e5):
        return f"{value:.3g}"
    return f"{value:.4g}"


# ---------------------------------------------------------------------------------------------
# Renderer: the weld animation's side view plus a disc cross-section
# ---------------------------------------------------------------------------------------------


class ModeRenderer(MatplotlibRenderer):
    """Frames of one mode: the shared side view (fixed camera) and a y-z section of one disc.

    ``case`` is a :meth:`ModeShapes.replay` of the cycle's coordinates (row 0 = the equilibrium).
    """

    def __init__(self, case: ReplayCase, options: AnimationOptions, mode: Mode, n_modes: int, amplitude: float):
        self.mode, self.n_modes, self.amplitude = mode, n_modes, amplitude
        self.disc = section_disc(mode)
        self.frames = len(case.times)
        super().__init__(case, options)

    def _layout(self) -> None:
        fig = self.figure
        self.side_ax = fig.add_axes([0.065, 0.13, 0.6, 0.68])
        self.section_ax = fig.add_axes([0.7, 0.13, 0.28, 0.68])

    def _static(self) -> None:
        super()._static()  # title, highlighted segments, side view (pipe, bead, lines)
        self.title.set_y(0.975)
        e, a = self.options.exaggeration, self.amplitude
        self.subtitle = self.figure.text(0.5, 0.895, "", ha="center", fontsize=9)
        self.exaggeration_note = (f"every displacement drawn x{e:.3g} (largest true displacement {1e3 * a:.3g} mm); "
                                  "dotted: equilibrium")
        self.side_ax.set_title("side view, section y = 0 (out-of-plane segments grey)", fontsize=9)
        rest = geometry_from_points(self.case, self.nominal, 0.0)
        self.side_ax.plot(rest.body_outline[:, 0], rest.body_outline[:, 2], color="0.55", lw=0.8, ls=":", zorder=1)
        span = 0.5 * self.case.config.body.length + 0.12
        self.side_xlim = (rest.body_x - span, rest.body_x + span)
        self._static_section(rest)

    def _static_section(self, rest) -> None:
        ax, cfg = self.section_ax, self.case.config
        r = cfg.pipe.radius
        ax.add_patch(Wedge((0.0, 0.0), r + 0.006, 0.0, 360.0, width=0.006, color="0.6", lw=0))
        ax.add_patch(Circle((0.0, 0.0), r, fill=False, color="0.3", lw=0.8))
        self.section_segments = [i for i, s in enumerate(self.case.system.segments) if s.disc == self.disc]
        hub = rest.hubs[0 if self.disc == "front" else 1].mean(axis=0)
        ax.add_patch(Circle((hub[1], hub[2]), cfg.hinge_radius, fill=False, color="0.55", lw=0.8, ls=":", zorder=6))
        self.section_hub = Circle((0.0, 0.0), cfg.hinge_radius, color="tab:blue", alpha=0.25, lw=0)
        ax.add_patch(self.section_hub)
        self.section_rods = [ax.plot([], [], color="goldenrod", lw=1.8, zorder=3)[0] for _ in self.section_segments]
        self.section_tips = [Circle((0.0, 0.0), cfg.contact.tip_radius, color="0.3", zorder=4)
                             for _ in self.section_segments]
        for patch in self.section_tips:
            ax.add_patch(patch)
        self.section_axial = ax.scatter(np.zeros(len(self.section_segments)), np.zeros(len(self.section_segments)),
                                        s=np.zeros(len(self.section_segments)), zorder=5, linewidths=0)
        lim = r + 0.012
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel("y [m]")
        ax.set_ylabel("z [m]")
        ax.set_title(f"{self.disc} disc, y-z section seen from ahead", fontsize=9)
        self.figure.text(0.84, 0.015, "tips' axial motion: red +x, blue -x, size ~ |u_x|", ha="center",
                         va="bottom", fontsize=8)

    def render(self, t: float) -> np.ndarray:
        """RGB image (height, width, 3) of frame ``k = t`` of the cycle."""
        case, e = self.case, self.options.exaggeration
        k = int(round(t))
        m = self.mode
        unstable = "" if m.stable else ", UNSTABLE (omega^2 < 0)"
        self.title.set_text(f"{case.name}: mode {m.order} of {self.n_modes}, {format_hz(m.frequency_hz)} Hz, "
                            f"{m.label}{unstable}")
        self.subtitle.set_text(f"{self.exaggeration_note};  phase {360.0 * k / self.frames:3.0f} deg")
        true = point_positions(case, case.coordinates_at(t), t)
        drawn = self.nominal + e * (true - self.nominal)
        self._draw_side(geometry_from_points(case, drawn, t))
        self.side_ax.set_xlim(*self.side_xlim)  # fixed camera: rigid translations stay visible
        self._draw_section(geometry_from_points(case, drawn, t), geometry_from_points(case, true, t), geometry_from_points(case, self.nominal, t))
        self.canvas.draw()
        return np.asarray(self.canvas.buffer_rgba())[:, :, :3].copy()

    def _draw_section(self, drawn, true, nominal) -> None:
        hub = drawn.hubs[0 if self.disc == "front" else 1].mean(axis=0)
        self.section_hub.center = (hub[1], hub[2])
        offsets, sizes, colors = [], [], []
        for line, patch, i in zip(self.section_rods, self.section_tips, self.section_segments):
            hinge, tip = drawn.hinges[i], drawn.tips[i]
            line.set_data([hinge[1], tip[1]], [hinge[2], tip[2]])
            patch.center = (tip[1], tip[2])
            ux = float(true.tips[i, 0] - nominal.tips[i, 0])
            offsets.append((tip[1], tip[2]))
            sizes.append((14.0 * min(abs(ux) / self.amplitude, 1.5)) ** 2)
            colors.append("tab:red" if ux >= 0.0 else "tab:blue")
        self.section_axial.set_offsets(np.array(offsets))
        self.section_axial.set_sizes(np.array(sizes))
        self.section_axial.set_facecolors(colors)


def render_mode(shapes: ModeShapes, order: int, path: Path, options: ModeAnimationOptions) -> int:
    """Render one cycle of mode ``order`` into ``path`` (written under a temporary name, then renamed).

    Returns the number of frames written.
    """
    mode = shapes.modes[order - 1]
    rows = mode_coordinates(shapes, order, options.amplitude, options.frames_per_cycle)
    case = shapes.replay(rows)
    anim = options.animation_options()
    path = Path(path)
    renderer = ModeRenderer(case, anim, mode, len(shapes.modes), options.amplitude)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.partial-", suffix=path.suffix)
    os.close(fd)
    count, writer = 0, None
    try:
        writer = open_writer(Path(tmp), anim)
        for k in range(rows.shape[0]):
            writer.add(renderer.render(float(k)))
            count += 1
        writer.close()
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if writer is not None:
            writer_abort(writer)
        Path(tmp).unlink(missing_ok=True)
        raise
    finally:
        renderer.close()
    return count


# ---------------------------------------------------------------------------------------------
# The command
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ModeAnimation:
    """One written animation (an entry of the index)."""

    file: str              #: name in the output folder
    case: str
    mode: int              #: 1-based order
    frequency_hz: float    #: [Hz]
    eigenvalue: float      #: omega^2 [1/s^2]
    kind: str
    label: str             #: classification
    format: str
    frames: int
    fps: float
    amplitude_m: float     #: [m] largest true point displacement
    exaggeration: float    #: [-] drawn displacements / true ones
    section_disc: str
    study: str
    created: str


def mode_file_name(case: str, order: int, fmt: str) -> str:
    return f"{case}_mode{order:02d}.{fmt}"


def animate_modes(study: Study, out_dir: Path, *, case: str | None = None, orders: Sequence[int] | None = None,
                  first: int | None = None, options: ModeAnimationOptions | None = None,
                  progress=None) -> list[ModeAnimation]:
    """Animate the chosen modes of the chosen cases of ``study`` into ``out_dir`` and update its index.

    Parameters
    ----------
    case : str, optional
        One case of the study; default every case.
    orders, first : optional
        1-based mode numbers, or the first ``first`` modes; default the first :data:`DEFAULT_FIRST`.
    options : ModeAnimationOptions, optional

    Every case's modes are computed and every requested number is checked before a file is written.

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
        raise ConfigError("MP4 needs ffmpeg: apt-get install ffmpeg, or pip install imageio-ffmpeg; or use --format gif",
                          key="--format")
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise ConfigError("exists and is not a folder", key="--out")
    cases = select_cases(study, case)
    planned = []
    for study_case in cases:  # everything is checked before anything is written
        shapes = compute_mode_shapes(study_case.config, study_case.name)
        chosen = resolve_orders(orders, first, len(shapes.modes), study_case.name)
        log.info("modes of case %s: %d, animating %s", study_case.name, len(shapes.modes), ", ".join(map(str, chosen)))
        planned.append((shapes, chosen))
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    created = datetime.now(timezone.utc).isoformat(timespec="seconds")
    for shapes, chosen in planned:
        for order in chosen:
            mode = shapes.modes[order - 1]
            name = mode_file_name(shapes.name, order, options.fmt)
            frames = render_mode(shapes, order, out_dir / name, options)
            entry = ModeAnimation(name, shapes.name, order, mode.frequency_hz, mode.eigenvalue, mode.kind, mode.label,
                                  options.fmt, frames, options.fps, options.amplitude, options.drawn_exaggeration,
                                  section_disc(mode), study.name, created)
            written.append(entry)
            if progress is not None:
                progress(entry)
    update_index(out_dir, written)
    return written


def read_index(out_dir: Path) -> list[dict[str, Any]]:
    """The entries of ``out_dir``'s ``modes_animation.json`` whose files still exist ([] if none or unreadable)."""
    path = Path(out_dir) / INDEX_JSON
    try:
        entries = json.loads(path.read_text()).get("animations", [])
    except (OSError, ValueError, AttributeError):
        if path.exists():
            log.info("%s is unreadable; starting a new index", path)
        return []
    return [e for e in entries if isinstance(e, dict) and isinstance(e.get("file"), str)
            and (Path(out_dir) / e["file"]).is_file()]


def update_index(out_dir: Path, written: Iterable[ModeAnimation]) -> None:
    """Merge ``written`` into the folder's index (same file name: replaced) and rewrite both index files."""
    from pig_exudyn.results.files import write_json_atomic, write_text_atomic

    entries = {e["file"]: e for e in read_index(out_dir)}
    entries.update({w.file: asdict(w) for w in written})
    ordered = sorted(entries.values(), key=lambda e: (str(e.get("case")), int(e.get("mode", 0)), str(e.get("format"))))
    write_json_atomic(Path(out_dir) / INDEX_JSON, {"linearisation": LINEARISATION, "animations": ordered})
    write_text_atomic(Path(out_dir) / INDEX_MD, index_markdown(ordered))


def index_markdown(entries: Sequence[dict[str, Any]]) -> str:
    """``modes_animation.md``: one row per animation file."""
    lines = ["# Mode-shape animations", "",
             "Each file shows one cycle of an undamped mode of the full model: frame k of K puts the rebuilt system "
             "into q = q0 + A sin(2 pi k / K) phi, with q0 the preloaded equilibrium and phi the mode shape over the "
             "ODE2 coordinates, normalised so that the largest displacement of a drawn point (body, hub, block, rod "
             "tip) is the amplitude A. Every displacement is drawn E times larger. Left: side view, section y = 0; "
             "right: y-z section of the mode's disc (front for body modes), tip axial motion as red (forward) and "
             "blue (backward) dots.", "",
             f"Linearisation: {LINEARISATION}.", "",
             "| case | mode | frequency [Hz] | classification | file | A [mm] | drawn x E | frames | section |",
             "|---|---:|---:|---|---|---:|---:|---:|---|"]
    for e in entries:
        lines.append(f"| {e['case']} | {e['mode']} | {e['frequency_hz']:.6g} | {e['label']} | "
                     f"[{e['file']}]({e['file']}) | {1e3 * e['amplitude_m']:.3g} | {e['exaggeration']:.3g} | "
                     f"{e['frames']} | {e['section_disc']} disc |")
    lines.append("")
    return "\n".join(lines)


# ---------------------------------------------------------------- interactive (needs a display)


def view_modes(cfg: PigConfig, name: str, *, amplitude: float = 1e-3, environ: Mapping[str, str] | None = None) -> None:
    """Open Exudyn's interactive ``AnimateModes`` on the modes of one case.

    The display is checked first (Exudyn aborts the process when it opens a window headless).

    Parameters
    ----------
    cfg : PigConfig
        The case.
    amplitude : float
        [m] largest displacement of a drawn point at scale 1 in the dialog.

    Raises
    ------
    ConfigError
        No usable display.
    """
    problem = display_problem(environ)
    if problem:
        raise ConfigError(f"cannot open the mode viewer: {problem}; "
                          "run it on a desktop session or under xvfb-run, or export files with 'pig-exudyn animate-modes' without --interactive")
    import exudyn.interactive as interactive

    shapes = compute_mode_shapes(cfg, name)
    vectors = np.column_stack([normalised_shape(shapes, m.order, amplitude) for m in shapes.modes])
    system = shapes.system
    weld = cfg.weld.position
    add_graphics(system, (min(-0.25, weld - 0.25), max(0.25, weld + 0.25)))
    sc = system.system_container
    configure_visualization(sc, system, track=False)
    sc.renderer.Start()
    try:
        interactive.AnimateModes(sc, system.mbs, None, systemEigenVectors=vectors, title=f"pig-exudyn modes: {name}")
    finally:
        sc.renderer.Stop()
