"""Headless animation of a solved case's weld passage, encoded to GIF or MP4.

Two renderers draw the frames of a replayed case (:class:`pig_exudyn.viz.replay.ReplayCase`):

* ``matplotlib`` (always available): a side view of the section through the pipe axis (pipe wall,
  weld bead, body, both discs' segments) that follows the PIG, a zoomed true-scale view of one disc's
  top segment passing the bead, and the body's axial acceleration with a time cursor. Rod and tip
  deflections are sub-millimetre to millimetres on a 150 mm pipe, so in the side view every radial
  deviation from the steady sliding state (the solution's first row, moved with the body) and the
  bead height are drawn ``exaggeration`` times larger; the frame says so.
* ``exudyn``: Exudyn's own OpenGL renderer, in a child process, under a virtual X server
  (``xvfb-run``) when there is no display; where it cannot run, ``exudyn`` is refused with the
  reason. ``auto`` uses it when it can and falls back to matplotlib, with a log line, when it
  cannot (no Xvfb, no OpenGL, or the child fails).

An animation is a .gif or .mp4 file; a .png holds one frame, written by :func:`render_still`.

Frames are taken at ``fps * slowmo`` per simulated second (coordinates interpolated linearly between
stored rows) and encoded with Pillow (GIF) or an ffmpeg executable (MP4: from PATH or the
``imageio-ffmpeg`` package).

This module holds the options and :func:`animate_case`; the pieces live beside it:
:mod:`~pig_exudyn.viz.frames` (time window, frame times, drawn points), :mod:`~pig_exudyn.viz.renderers`
(matplotlib), :mod:`~pig_exudyn.viz.exudyn_renderer` (Exudyn in a child process) and
:mod:`~pig_exudyn.viz.encoders` (GIF, MP4).
"""

from __future__ import annotations

import logging
import math
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image

from pig_exudyn.errors import ConfigError, echo
from pig_exudyn.results.layout import ANIMATION_STEM
from pig_exudyn.results.timeseries import read_case_series
from pig_exudyn.viz.encoders import open_writer, writer_abort
from pig_exudyn.viz.exudyn_renderer import RendererUnavailable, exudyn_frames
from pig_exudyn.viz.frames import DISCS, EVENTS, default_time_window, event_window, frame_times
from pig_exudyn.viz.renderers import MatplotlibRenderer, matplotlib_frames
from pig_exudyn.viz.replay import ReplayCase, SystemBuilder, load_case

FORMATS = ("gif", "mp4")
VIEWS = ("both", "side", "zoom")
RENDERERS = ("auto", "matplotlib", "exudyn")

#: more frames than this is almost certainly a mistake (a 1 s run at one frame per 0.2 ms row)
MAX_FRAMES = 1500

log = logging.getLogger("pig_exudyn")


@dataclass(frozen=True)
class AnimationOptions:
    """What to render and how (SI units).

    ``t_start``/``t_end`` None: the chosen disc's predicted weld window, widened, or with ``at`` a
    window as long centred on that event. ``slowmo`` None: one frame per stored solution row.
    """

    t_start: float | None = None  #: [s] first simulated time
    t_end: float | None = None  #: [s] last simulated time
    slowmo: float | None = None  #: [-] video seconds per simulated second
    fps: float = 25.0  #: [1/s] video frame rate
    fmt: str = "gif"  #: "gif" or "mp4"
    view: str = "both"  #: "both", "side" or "zoom"
    renderer: str = "auto"  #: "auto", "matplotlib" or "exudyn"
    disc: str = "front"  #: disc of the default time window and of the zoomed view
    exaggeration: float = 10.0  #: [-] radial deviations drawn this many times larger (side view)
    width: int = 960  #: [px] (even, for MP4)
    height: int = 720  #: [px]
    at: str | None = None  #: event the window is centred on (:data:`pig_exudyn.viz.frames.EVENTS`)

    def check(self) -> None:
        """Raise ConfigError for an option out of range (names the CLI option)."""
        _choice("--format", self.fmt, FORMATS)
        _choice("--view", self.view, VIEWS)
        _choice("--renderer", self.renderer, RENDERERS)
        _choice("--disc", self.disc, DISCS)
        if self.at is not None:
            _choice("--at", self.at, tuple(EVENTS))
            if self.t_start is not None or self.t_end is not None:
                raise ConfigError("centres the window on an event; give --at or --from/--to, not both", key="--at")
        for key, value in (("--fps", self.fps), ("--slowmo", self.slowmo), ("--exaggerate", self.exaggeration)):
            if value is not None and not (math.isfinite(value) and value > 0):
                raise ConfigError(f"{value!r} is out of range; must be > 0", key=key)
        if self.exaggeration < 1:
            raise ConfigError(
                f"{self.exaggeration!r} is out of range; must be >= 1 (1 = true scale)", key="--exaggerate"
            )
        for key, value in (("--width", self.width), ("--height", self.height)):
            if value < 64 or value % 2:
                raise ConfigError(f"{value!r} is out of range; must be an even number >= 64", key=key)
        if self.renderer == "exudyn" and self.view == "both":
            raise ConfigError(
                "'exudyn' draws --view side or zoom; --view both is drawn with matplotlib", key="--renderer"
            )
        if self.t_start is not None and self.t_end is not None and self.t_end <= self.t_start:
            raise ConfigError(
                f"{self.t_end!r} s is out of range; must be later than --from {self.t_start!r} s", key="--to"
            )


def _choice(key: str, value: str, allowed: Sequence[str]) -> None:
    if value not in allowed:
        raise ConfigError(f"{value!r} is not allowed; choose one of {', '.join(allowed)}", key=key)


def resolve_times(case: ReplayCase, options: AnimationOptions) -> tuple[np.ndarray, float]:
    """Frame times [s] and the slow-motion factor used, from the options and the stored solution.

    Raises
    ------
    ConfigError
        A requested time outside the stored run, or too many frames.
    """
    first, last = float(case.times[0]), float(case.times[-1])
    lo, hi = event_window(case, options.at) if options.at else default_time_window(case, options.disc)
    t0 = lo if options.t_start is None else options.t_start
    t1 = hi if options.t_end is None else options.t_end
    for key, value in (("--from", t0), ("--to", t1)):
        if not first - 1e-12 <= value <= last + 1e-12:
            raise ConfigError(f"{value:g} s is out of range; the solution holds {first:g} s to {last:g} s", key=key)
    if t1 <= t0:
        raise ConfigError(f"{t1:g} s is out of range; must be later than --from {t0:g} s", key="--to")
    slowmo = options.slowmo
    if slowmo is None:  # one frame per stored row
        row_step = float(np.median(np.diff(case.times))) if case.times.size > 1 else (t1 - t0)
        slowmo = 1.0 / (options.fps * row_step)
    times = frame_times(t0, t1, options.fps, slowmo)
    if times.size > MAX_FRAMES:
        raise ConfigError(
            f"{times.size} frames is too many (at most {MAX_FRAMES}); shorten --from/--to or lower --slowmo",
            key="--slowmo",
        )
    return times, slowmo


# ---------------------------------------------------------------- one still


def render_still(
    case_dir: Path, t: float, out: Path | None = None, options: AnimationOptions | None = None, *, build: SystemBuilder
) -> Path:
    """Write one PNG of a solved case at simulated time ``t`` [s] (matplotlib renderer, ``options.view``).

    The acceleration trace spans the disc's default weld window (or the window about ``options.at``)
    around ``t``; default ``out``:
    ``<case_dir>/still_<t in ms>ms.png``. ``build`` rebuilds the case's system
    (:func:`pig_exudyn.viz.replay.load_case`).

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` with config.json and solution.sol (its time series optional, for the
        acceleration trace).
    t : float
        Simulated time of the frame [s], within the stored solution.
    out : Path, optional
        The PNG file (must end in .png); default ``<case_dir>/still_<t in ms>ms.png`` (two decimals).
        Its folder is created if missing.
    options : AnimationOptions, optional
        View, disc, exaggeration and size (default :class:`AnimationOptions`); ``renderer="exudyn"``
        is refused.
    build : SystemBuilder
        Rebuilds the case's preloaded system (:func:`pig_exudyn.workflows.viz.replay_system`).

    Returns
    -------
    Path
        The PNG written.

    Raises
    ------
    ConfigError
        ``t`` outside the stored solution, ``out`` not a .png, bad options, or a case that cannot be replayed.
    """
    options = options or AnimationOptions()
    options.check()
    if options.renderer == "exudyn":
        raise ConfigError(
            "a still (--frame) is drawn with matplotlib; --renderer exudyn draws videos only", key="--renderer"
        )
    if out is not None and Path(out).suffix.lower() != ".png":
        raise ConfigError(f"{echo(str(out))} must end in .png (one frame)", key="--out")
    case = load_case(case_dir, build=build)
    first, last = float(case.times[0]), float(case.times[-1])
    if not first - 1e-12 <= t <= last + 1e-12:
        raise ConfigError(f"{t:g} s is out of range; the solution holds {first:g} s to {last:g} s", key="--frame")
    out = Path(out) if out is not None else case.folder / f"still_{1e3 * t:.2f}ms.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    lo, hi = event_window(case, options.at) if options.at else default_time_window(case, options.disc)
    series = read_case_series(case.folder)
    renderer = MatplotlibRenderer(case, options, series, (min(lo, t), max(hi, t)))
    try:
        Image.fromarray(renderer.render(float(t)), "RGB").save(out)
    finally:
        renderer.close()
    return out


# ---------------------------------------------------------------- the command


@dataclass(frozen=True)
class AnimationResult:
    """What :func:`animate_case` wrote."""

    path: Path  #: the animation file
    frames: int  #: frames encoded
    renderer: str  #: "matplotlib" or "exudyn"
    t_start: float  #: [s]
    t_end: float  #: [s] time of the last frame
    slowmo: float  #: [-]
    fps: float  #: [1/s]


def animate_case(
    case_dir: Path, out: Path | None = None, options: AnimationOptions | None = None, *, build: SystemBuilder
) -> AnimationResult:
    """Render a solved case's weld passage headless and encode it.

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` with config.json and solution.sol (its time series optional).
    out : Path, optional
        Output file; default ``<case_dir>/animation.<fmt>``. It must end in .gif or .mp4, matching
        ``options.fmt`` (a .png is refused: :func:`render_still` writes one frame).
    options : AnimationOptions, optional
        Time window, slow motion, frame rate, format, view, renderer, disc, exaggeration and size
        (default :class:`AnimationOptions`).
    build : SystemBuilder
        Rebuilds the case's preloaded system (:func:`pig_exudyn.workflows.viz.replay_system`); a
        module-level function, which Exudyn's renderer rebuilds in its child process by name.

    Returns
    -------
    AnimationResult
        The file, the number of frames, the renderer used (``auto`` falls back to matplotlib when
        Exudyn's cannot run), the first and last frame time [s], the slow-motion factor and frame rate.

    Raises
    ------
    ConfigError
        Bad options or ``out``, a case that cannot be replayed, no encoder for the format, or
        ``renderer="exudyn"`` where Exudyn's renderer cannot run (the message says why).
    """
    options = options or AnimationOptions()
    options.check()
    suffix = Path(out).suffix.lower().lstrip(".") if out is not None else options.fmt
    if suffix == "png":  # Pillow would write every frame into one animated PNG
        raise ConfigError(
            f"{echo(str(out))} is a .png, which holds one frame: add --frame T for a still, or write .gif or .mp4",
            key="--out",
        )
    if suffix not in FORMATS:
        raise ConfigError(f"{echo(str(out))} must end in .gif or .mp4 (or .png with --frame T)", key="--out")
    if suffix != options.fmt:
        raise ConfigError(f"{echo(str(out))} does not end in .{options.fmt}", key="--out")
    case = load_case(case_dir, build=build)
    out = Path(out) if out is not None else case.folder / f"{ANIMATION_STEM}.{options.fmt}"
    out.parent.mkdir(parents=True, exist_ok=True)
    times, slowmo = resolve_times(case, options)
    writer = open_writer(out, options)
    renderer_used = "matplotlib"
    with tempfile.TemporaryDirectory(prefix="pig-animate-") as tmp:
        frames = None
        if options.renderer in ("auto", "exudyn") and options.view != "both":
            try:
                frames = exudyn_frames(case, times, options, Path(tmp), build=build)
            except RendererUnavailable as exc:
                if options.renderer == "exudyn":
                    writer_abort(writer)
                    raise ConfigError(
                        f"the Exudyn renderer cannot run here ({exc}; it needs a display or xvfb-run "
                        "with OpenGL); use --renderer matplotlib",
                        key="--renderer",
                    ) from None
                log.info("Exudyn renderer unavailable (%s); using matplotlib", exc)
        if frames is not None:
            renderer_used = "exudyn"
        else:
            frames = matplotlib_frames(case, times, options)
        count = 0
        try:
            for frame in frames:
                writer.add(frame)
                count += 1
        except BaseException:
            writer_abort(writer)
            raise
        writer.close()
    return AnimationResult(out, count, renderer_used, float(times[0]), float(times[-1]), slowmo, options.fps)
