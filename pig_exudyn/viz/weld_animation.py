"""Headless animation of a solved case's weld passage, encoded to GIF or MP4.

Two renderers draw the frames of a replayed case (:class:`pig_exudyn.viz.replay.ReplayCase`):

* ``matplotlib`` (always available): a side view of the section through the pipe axis (pipe wall,
  weld bead, body, both discs' segments) that follows the PIG, a zoomed true-scale view of one disc's
  top segment passing the bead, and the body's axial acceleration with a time cursor. Rod and tip
  deflections are sub-millimetre to millimetres on a 150 mm pipe, so in the side view every radial
  deviation from the steady sliding state (the solution's first row, moved with the body) and the
  bead height are drawn ``exaggeration`` times larger; the frame says so.
* ``exudyn``: Exudyn's own OpenGL renderer, in a child process, under a virtual X server
  (``xvfb-run``) when there is no display. ``auto`` uses it when it can and falls back to
  matplotlib, with a log line, when it cannot (no Xvfb, no OpenGL, or the child fails).

Frames are taken at ``fps * slowmo`` per simulated second (coordinates interpolated linearly between
stored rows) and encoded with Pillow (GIF) or an ffmpeg executable (MP4: from PATH or the
``imageio-ffmpeg`` package).
"""
from __future__ import annotations

import logging
import math
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Protocol, Sequence

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Circle
from PIL import Image

from pig_exudyn.errors import ConfigError, PigError
from pig_exudyn.results.timeseries import TimeSeries
from pig_exudyn.geometry import WeldBead
from pig_exudyn.viz.display import display_problem
from pig_exudyn.viz.exudyn_graphics import add_graphics, configure_visualization
from pig_exudyn.viz.replay import ReplayCase, load_case, pipe_extent

log = logging.getLogger("pig_exudyn")

FORMATS = ("gif", "mp4")
VIEWS = ("both", "side", "zoom")
RENDERERS = ("auto", "matplotlib", "exudyn")
DISCS = ("front", "rear")

#: extra time around the predicted weld window, as a fraction of its length, and at least [s]
WINDOW_WIDEN_FRACTION = 0.75
WINDOW_WIDEN_MIN_S = 0.002
#: more frames than this is almost certainly a mistake (a 1 s run at one frame per 0.2 ms row)
MAX_FRAMES = 1500


@dataclass(frozen=True)
class AnimationOptions:
    """What to render and how (SI units).

    ``t_start``/``t_end`` None: the chosen disc's predicted weld window, widened. ``slowmo`` None:
    one frame per stored solution row.
    """

    t_start: float | None = None   #: [s] first simulated time
    t_end: float | None = None     #: [s] last simulated time
    slowmo: float | None = None    #: [-] video seconds per simulated second
    fps: float = 25.0              #: [1/s] video frame rate
    fmt: str = "gif"               #: "gif" or "mp4"
    view: str = "both"             #: "both", "side" or "zoom"
    renderer: str = "auto"         #: "auto", "matplotlib" or "exudyn"
    disc: str = "front"            #: disc of the default time window and of the zoomed view
    exaggeration: float = 10.0     #: [-] radial deviations drawn this many times larger (side view)
    width: int = 960               #: [px] (even, for MP4)
    height: int = 720              #: [px]

    def check(self) -> None:
        """Raise ConfigError for an option out of range (names the CLI option)."""
        _choice("--format", self.fmt, FORMATS)
        _choice("--view", self.view, VIEWS)
        _choice("--renderer", self.renderer, RENDERERS)
        _choice("--disc", self.disc, DISCS)
        for key, value in (("--fps", self.fps), ("--slowmo", self.slowmo), ("--exaggerate", self.exaggeration)):
            if value is not None and not (math.isfinite(value) and value > 0):
                raise ConfigError(f"{value!r} is out of range; must be > 0", key=key)
        if self.exaggeration < 1:
            raise ConfigError(f"{self.exaggeration!r} is out of range; must be >= 1 (1 = true scale)", key="--exaggerate")
        for key, value in (("--width", self.width), ("--height", self.height)):
            if value < 64 or value % 2:
                raise ConfigError(f"{value!r} is out of range; must be an even number >= 64", key=key)
        if self.renderer == "exudyn" and self.view == "both":
            raise ConfigError("'exudyn' draws --view side or zoom; --view both is drawn with matplotlib", key="--renderer")
        if self.t_start is not None and self.t_end is not None and self.t_end <= self.t_start:
            raise ConfigError(f"{self.t_end!r} s is out of range; must be later than --from {self.t_start!r} s", key="--to")


def _choice(key: str, value: str, allowed: Sequence[str]) -> None:
    if value not in allowed:
        raise ConfigError(f"{value!r} is not allowed; choose one of {', '.join(allowed)}", key=key)


# ---------------------------------------------------------------- time window and frames


def weld_window(case: ReplayCase, disc: str = "front") -> tuple[float, float]:
    """Predicted time window [s] of a disc's weld passage.

    From the case's summary.json entry (``predicted_<disc>_weld_window_s``) when there is one,
    otherwise from the rebuilt system's preload solve (the same prediction).
    """
    key = f"predicted_{disc}_weld_window_s"
    if case.summary and case.summary.get(key):
        start, end = case.summary[key]
    else:
        start, end = case.system.drive_law.pulse_windows[DISCS.index(disc)]
    return float(start), float(end)


def default_time_window(case: ReplayCase, disc: str = "front") -> tuple[float, float]:
    """The disc's weld window widened a little, clipped to the stored times [s].

    If the stored run ends before the disc reaches the weld, the whole stored run is returned.
    """
    start, end = weld_window(case, disc)
    widen = max(WINDOW_WIDEN_FRACTION * (end - start), WINDOW_WIDEN_MIN_S)
    first, last = float(case.times[0]), float(case.times[-1])
    lo, hi = max(start - widen, first), min(end + widen, last)
    if hi <= lo:
        log.info("the %s disc reaches the weld at %.4f s, after the stored run (%.4f s); animating all of it",
                 disc, start, last)
        return first, last
    return lo, hi


def frame_times(t_start: float, t_end: float, fps: float, slowmo: float) -> np.ndarray:
    """Simulated times [s] of the frames: ``fps * slowmo`` per simulated second from ``t_start``.

    The last frame is the last one not after ``t_end``; there are always at least two frames.
    """
    step = 1.0 / (fps * slowmo)
    n = max(2, int(math.floor((t_end - t_start) / step + 1e-9)) + 1)
    return t_start + step * np.arange(n)


def resolve_times(case: ReplayCase, options: AnimationOptions) -> tuple[np.ndarray, float]:
    """Frame times [s] and the slow-motion factor used, from the options and the stored solution.

    Raises
    ------
    ConfigError
        A requested time outside the stored run, or too many frames.
    """
    first, last = float(case.times[0]), float(case.times[-1])
    lo, hi = default_time_window(case, options.disc)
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
        raise ConfigError(f"{times.size} frames is too many (at most {MAX_FRAMES}); shorten --from/--to or lower --slowmo",
                          key="--slowmo")
    return times, slowmo


# ---------------------------------------------------------------- geometry of one frame


@dataclass(frozen=True)
class FrameGeometry:
    """Global positions [m] (x, y, z) of the drawn points at one time, true scale."""

    time: float                #: [s]
    body_outline: np.ndarray   #: (5, 3) closed side-view outline of the body (x-z plane)
    hubs: np.ndarray           #: (2, 2, 3) front and rear hub plate, bottom and top end
    hinges: np.ndarray         #: (n_segments, 3) block/hinge points
    tips: np.ndarray           #: (n_segments, 3) tip sphere centres
    body_x: float              #: [m] axial position of the geometric centre


def _tracked_points(case: ReplayCase) -> tuple[list[tuple[int, list[float]]], int]:
    """(body index, local position) of every drawn point; and the number of body points."""
    cfg = case.config
    b, d = cfg.body, cfg.disc
    c = -b.com_offset
    half_l, half_h = 0.5 * b.length, 0.8 * cfg.hinge_radius
    body_pts = [[c - half_l, 0.0, -half_h], [c + half_l, 0.0, -half_h], [c + half_l, 0.0, half_h],
                [c - half_l, 0.0, half_h], [c - half_l, 0.0, -half_h]]
    for x_plane in (d.front_position, d.rear_position):
        body_pts += [[c + x_plane, 0.0, -cfg.hinge_radius], [c + x_plane, 0.0, cfg.hinge_radius]]
    body_pts.append([c, 0.0, 0.0])
    points = [(case.system.body, p) for p in body_pts]
    tip = [0.0, 0.5 * d.rod_length, 0.0]
    points += [(seg.block, [0.0, 0.0, 0.0]) for seg in case.system.segments]
    points += [(seg.rod, tip) for seg in case.system.segments]
    return points, len(body_pts)


def point_positions(case: ReplayCase, q: np.ndarray, t: float) -> np.ndarray:
    """Global positions (n_points, 3) [m] of the drawn points for coordinates ``q``."""
    import exudyn as exu

    case.set_state(q, t)
    mbs = case.system.mbs
    visual = exu.ConfigurationType.Visualization
    position = exu.OutputVariableType.Position
    points, _ = _tracked_points(case)
    return np.array([mbs.GetObjectOutputBody(body, position, localPosition=local, configuration=visual)
                     for body, local in points])


def _geometry(case: ReplayCase, points: np.ndarray, t: float) -> FrameGeometry:
    _, n_body = _tracked_points(case)
    n_seg = len(case.system.segments)
    body, segs = points[:n_body], points[n_body:]
    return FrameGeometry(time=t, body_outline=body[:5], hubs=body[5:9].reshape(2, 2, 3), hinges=segs[:n_seg],
                         tips=segs[n_seg:], body_x=float(body[9, 0]))


def exaggerate(case: ReplayCase, points: np.ndarray, nominal: np.ndarray, exaggeration: float) -> np.ndarray:
    """Points with their radial (y, z) deviations from the steady sliding state scaled up.

    Each point is drawn at ``p_nom + diag(1, E, E) (p - p_nom)``, where ``p_nom`` is the point in
    the steady sliding state (``nominal``: the first stored row) moved axially with the body.
    """
    _, n_body = _tracked_points(case)
    centre = n_body - 1  # the geometric centre of the body
    shifted = nominal + np.array([points[centre, 0] - nominal[centre, 0], 0.0, 0.0])
    return shifted + (points - shifted) * np.array([1.0, exaggeration, exaggeration])


def frame_geometry(case: ReplayCase, t: float, exaggeration: float = 1.0,
                   nominal: np.ndarray | None = None) -> FrameGeometry:
    """Drawn positions at time ``t`` [s], radial deviations exaggerated (``E = 1``: true positions).

    Parameters
    ----------
    nominal : ndarray, optional
        :func:`point_positions` of the first stored row (computed if needed; pass it to save time).
    """
    points = point_positions(case, case.coordinates_at(t), t)
    if exaggeration != 1.0:
        if nominal is None:
            nominal = point_positions(case, case.coordinates_at(case.times[0]), case.times[0])
        points = exaggerate(case, points, nominal, exaggeration)
    return _geometry(case, points, t)


# ---------------------------------------------------------------- matplotlib renderer


class MatplotlibRenderer:
    """Draws frames of a case with matplotlib (Agg), reusing one figure; call :meth:`close` after use."""

    def __init__(self, case: ReplayCase, options: AnimationOptions, series: TimeSeries | None = None,
                 window: tuple[float, float] | None = None):
        self.case, self.options = case, options
        self.series = series
        self.window = window if window is not None else (float(case.times[0]), float(case.times[-1]))
        self.t0 = float(case.times[0])
        self.nominal = point_positions(case, case.coordinates_at(self.t0), self.t0)
        dpi = 100
        self.figure = Figure(figsize=(options.width / dpi, options.height / dpi), dpi=dpi)
        self.canvas = FigureCanvasAgg(self.figure)
        self.side_ax = self.zoom_ax = self.trace_ax = None
        self._layout()
        self._static()

    # -- set-up
    def _layout(self) -> None:
        view, fig = self.options.view, self.figure
        if view == "side":
            self.side_ax = fig.add_axes([0.08, 0.1, 0.88, 0.78])
        elif view == "zoom":
            self.zoom_ax = fig.add_axes([0.1, 0.1, 0.85, 0.78])
        else:
            grid = fig.add_gridspec(2, 2, height_ratios=[1.15, 1.0], left=0.08, right=0.97, bottom=0.08, top=0.9,
                                    hspace=0.35, wspace=0.28)
            self.side_ax = fig.add_subplot(grid[0, :])
            self.zoom_ax = fig.add_subplot(grid[1, 0])
            self.trace_ax = fig.add_subplot(grid[1, 1])

    def _static(self) -> None:
        case = self.case
        self.title = self.figure.suptitle("", fontsize=11)
        n = len(case.system.segments)
        self.highlight = [i for i, seg in enumerate(case.system.segments)
                          if abs(math.cos(seg.angle)) > 0.99]  # segments in the section plane (top, bottom)
        if self.side_ax is not None:
            self._static_side(n)
        if self.zoom_ax is not None:
            self._static_zoom()
        if self.trace_ax is not None:
            self._static_trace()

    def _static_side(self, n: int) -> None:
        ax, cfg, e = self.side_ax, self.case.config, self.options.exaggeration
        r, w = cfg.pipe.radius, cfg.weld
        lo, hi = pipe_extent(self.case)
        x = np.union1d(np.linspace(lo, hi, 200), np.linspace(w.position - w.length, w.position + w.length, 101))
        bead = e * WeldBead.from_config(cfg).height_at(x)
        wall = 0.006
        for sign in (1.0, -1.0):
            ax.fill_between(x, sign * (r - bead), sign * (r + wall), color="0.6", lw=0)
            ax.plot(x, sign * (r - bead), color="0.3", lw=0.8)
        ax.axvline(cfg.weld.position, color="tab:orange", lw=0.8, ls=":")
        self.body_line, = ax.plot([], [], color="tab:blue", lw=1.6)
        self.hub_lines = [ax.plot([], [], color="tab:blue", lw=2.5)[0] for _ in range(2)]
        self.rod_lines = [ax.plot([], [], color="goldenrod" if i in self.highlight else "0.75",
                                  lw=2.2 if i in self.highlight else 1.0, zorder=3 if i in self.highlight else 2)[0]
                          for i in range(n)]
        self.tip_patches = []
        for i in range(n):
            patch = Circle((0, 0), cfg.contact.tip_radius, color="tab:red" if i in self.highlight else "0.7",
                           zorder=4 if i in self.highlight else 2)
            ax.add_patch(patch)
            self.tip_patches.append(patch)
        ax.set_aspect("equal")
        ax.set_ylim(-(r + 0.012), r + 0.012)
        ax.set_xlabel("x along the pipe [m]")
        ax.set_ylabel("z [m]")
        ax.set_title(f"side view, section y = 0 (out-of-plane segments grey); radial deviations and bead x{e:g}",
                     fontsize=9)

    def _zoom_segment(self) -> int:
        segs = self.case.system.segments
        return next(i for i, s in enumerate(segs) if s.disc == self.options.disc and abs(s.angle) < 1e-9)

    def _static_zoom(self) -> None:
        ax, cfg = self.zoom_ax, self.case.config
        r, w = cfg.pipe.radius, cfg.weld
        half = max(2.0 * w.length, 0.02)
        x = np.linspace(w.position - half, w.position + half, 800)
        ax.fill_between(x, r - WeldBead.from_config(cfg).height_at(x), r + 0.004, color="0.6", lw=0)
        ax.plot(x, r - WeldBead.from_config(cfg).height_at(x), color="0.3", lw=0.8)
        self.zoom_rod, = ax.plot([], [], color="goldenrod", lw=3, solid_capstyle="round")
        self.zoom_block, = ax.plot([], [], "s", color="0.35", ms=7)
        self.zoom_tip = Circle((0, 0), cfg.contact.tip_radius, color="tab:red", alpha=0.85, zorder=4)
        ax.add_patch(self.zoom_tip)
        self.zoom_force = ax.annotate("", xy=(0, 0), xytext=(0, 0), zorder=5,
                                      arrowprops=dict(arrowstyle="-|>", color="tab:green", lw=1.8))
        self.zoom_text = ax.text(0.02, 0.04, "", transform=ax.transAxes, fontsize=8, va="bottom")
        ax.set_xlim(w.position - half, w.position + half)
        ax.set_ylim(r - 0.03, r + 0.004)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("radius [m]")
        ax.set_title(f"{self.options.disc} disc, top segment at the bead (true scale)", fontsize=9)

    def _static_trace(self) -> None:
        ax, s = self.trace_ax, self.series
        if s is None:
            ax.text(0.5, 0.5, "no timeseries.csv", ha="center", va="center", transform=ax.transAxes)
            ax.set_axis_off()
            self.cursor = None
            return
        t0, t1 = self.window
        margin = 0.5 * (t1 - t0)
        shown = (s.time >= t0 - margin) & (s.time <= t1 + margin)
        ax.plot(s.time[shown], s["axial_acc_com_m_s2"][shown], color="tab:blue", lw=0.8)
        ax.axvspan(t0, t1, color="0.92", zorder=0)
        self.cursor = ax.axvline(t0, color="tab:red", lw=1)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("axial acc. CoM [m/s²]")
        ax.set_title("body axial acceleration (animated span shaded)", fontsize=9)
        ax.grid(alpha=0.3)

    # -- per frame
    def render(self, t: float) -> np.ndarray:
        """RGB image (height, width, 3) of the frame at simulated time ``t`` [s]."""
        case, opts = self.case, self.options
        self.title.set_text(f"{case.folder.parent.name}/{case.name}    t = {1e3 * t:8.2f} ms")
        true = point_positions(case, case.coordinates_at(t), t)
        if self.side_ax is not None:
            drawn = exaggerate(case, true, self.nominal, opts.exaggeration) if opts.exaggeration != 1.0 else true
            self._draw_side(_geometry(case, drawn, t))
        if self.zoom_ax is not None:
            self._draw_zoom(_geometry(case, true, t))
        if self.trace_ax is not None and self.cursor is not None:
            self.cursor.set_xdata([t, t])
        self.canvas.draw()
        return np.asarray(self.canvas.buffer_rgba())[:, :, :3].copy()

    def _draw_side(self, g: FrameGeometry) -> None:
        ax = self.side_ax
        self.body_line.set_data(g.body_outline[:, 0], g.body_outline[:, 2])
        for line, hub in zip(self.hub_lines, g.hubs):
            line.set_data(hub[:, 0], hub[:, 2])
        for i, (line, patch) in enumerate(zip(self.rod_lines, self.tip_patches)):
            line.set_data([g.hinges[i, 0], g.tips[i, 0]], [g.hinges[i, 2], g.tips[i, 2]])
            patch.center = (g.tips[i, 0], g.tips[i, 2])
        span = 0.5 * self.case.config.body.length + 0.12
        ax.set_xlim(g.body_x - span, g.body_x + span)

    def _draw_zoom(self, g: FrameGeometry) -> None:
        i = self._zoom_segment()
        seg = self.case.system.segments[i]
        rho = lambda p: float(math.hypot(p[1], p[2]))  # noqa: E731 - radius of a point
        hinge, tip = g.hinges[i], g.tips[i]
        self.zoom_rod.set_data([hinge[0], tip[0]], [rho(hinge), rho(tip)])
        self.zoom_block.set_data([hinge[0]], [rho(hinge)])
        self.zoom_tip.center = (tip[0], rho(tip))
        state = seg.contact_law.evaluate(tip[0], tip[1], tip[2], 0.0, 0.0, 0.0)
        fx, fy, fz = state.force
        e_r = np.array([0.0, tip[1], tip[2]]) / max(rho(tip), 1e-12)
        fr = fy * e_r[1] + fz * e_r[2]
        scale = 4e-4  # [m/N] drawn arrow length
        self.zoom_force.xy = (tip[0] + scale * fx, rho(tip) + scale * fr)
        self.zoom_force.set_position((tip[0], rho(tip)))
        pushed = (self.case.config.pipe.radius - self.case.config.contact.tip_radius) - rho(tip)
        self.zoom_text.set_text(f"tip pushed in {1e3 * pushed:5.2f} mm from wall contact\n"
                                f"elastic contact force {state.normal_force:5.1f} N (green)")

    def close(self) -> None:
        self.figure.clear()


# ---------------------------------------------------------------- Exudyn renderer (child process)


def exudyn_render_command(case_dir: Path, times_file: Path, frame_dir: Path, options: AnimationOptions,
                          environ: dict[str, str]) -> list[str] | None:
    """Command that renders the frames with Exudyn in a child process, or None if it cannot run here.

    With a usable display the child uses it; otherwise it runs under ``xvfb-run`` if installed.
    """
    child = [sys.executable, "-m", "pig_exudyn.viz.weld_animation", str(case_dir), str(times_file), str(frame_dir),
             options.view, options.disc, str(options.width), str(options.height)]
    if display_problem(environ) is None:
        return child
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        return None
    screen = f"-screen 0 {options.width + 64}x{options.height + 64}x24"
    return [xvfb, "-a", "-s", screen] + child


def render_exudyn_frames(case_dir: Path, times: np.ndarray, frame_dir: Path, view: str, disc: str,
                         size: tuple[int, int]) -> None:
    """Child-process side: open Exudyn's renderer and save one PNG per time in ``frame_dir``.

    Must run with a working display (the caller checks): Exudyn aborts the process otherwise.
    """
    case = load_case(case_dir)
    cfg = case.config
    add_graphics(case.system, pipe_extent(case), show_contact_forces=True)
    sc = case.system.system_container
    zoom = view == "zoom"
    center = (cfg.weld.position, 0.0, cfg.pipe.radius - 0.015) if zoom else (0.0, 0.0, 0.0)
    configure_visualization(sc, case.system, window_size=size, track=not zoom, zoom=0.025 if zoom else 0.17,
                            tilt_deg=0.0 if zoom else 20.0, center=center)
    vs = sc.visualizationSettings
    vs.exportImages.saveImageFileName = str(Path(frame_dir) / "frame")
    vs.exportImages.saveImageFormat = "PNG"
    vs.exportImages.saveImageSingleFile = False
    vs.exportImages.saveImageFileCounter = 0
    sc.renderer.Start()
    try:
        sc.renderer.DoIdleTasks(0.2)
        label = f"{case.folder.parent.name}/{case.name}"
        for t in times:
            vs.general.renderWindowString = f"{label}   t = {1e3 * t:.2f} ms"
            case.set_state(case.coordinates_at(float(t)), float(t))
            sc.renderer.SendRedrawSignal()
            sc.renderer.DoIdleTasks(0.0)
            sc.renderer.RedrawAndSaveImage()
    finally:
        sc.renderer.Stop()


def _exudyn_frames(case: ReplayCase, times: np.ndarray, options: AnimationOptions,
                   workdir: Path) -> Iterator[np.ndarray] | None:
    """Render with Exudyn in a child process; None (and a log line) when it cannot or fails."""
    env = dict(os.environ)
    times_file = workdir / "times.npy"
    np.save(times_file, times)
    frame_dir = workdir / "frames"
    frame_dir.mkdir()
    command = exudyn_render_command(case.folder, times_file, frame_dir, options, env)
    if command is None:
        log.info("Exudyn renderer unavailable (no display and no xvfb-run); using matplotlib")
        return None
    try:
        done = subprocess.run(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                              timeout=60 + 2.0 * len(times), cwd=workdir)
    except subprocess.TimeoutExpired:
        log.info("Exudyn renderer timed out; using matplotlib")
        return None
    files = sorted(frame_dir.glob("frame*.png"))
    if done.returncode != 0 or len(files) != len(times):
        last = (done.stderr or "").strip().splitlines()[-1:] or [f"exit {done.returncode}"]
        log.info("Exudyn renderer failed (%s, %d of %d frames); using matplotlib", last[0], len(files), len(times))
        return None
    return _read_frames(files, (options.width, options.height))


def _read_frames(files: list[Path], size: tuple[int, int]) -> Iterator[np.ndarray]:
    for path in files:
        with Image.open(path) as image:
            image = image.convert("RGB")
            if image.size != size:  # Exudyn aligns widths to 4 px; pad or crop to the requested size
                canvas = Image.new("RGB", size, (255, 255, 255))
                canvas.paste(image, (0, 0))
                image = canvas
            yield np.asarray(image)


# ---------------------------------------------------------------- encoders


class FrameWriter(Protocol):
    def add(self, frame: np.ndarray) -> None: ...
    def close(self) -> None: ...


#: colours the matplotlib frames use (RGB): always in the GIF palette, even if absent from frame 1
KEY_COLORS = ((31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (218, 165, 32), (153, 153, 153),
              (77, 77, 77), (191, 191, 191), (235, 235, 235), (0, 0, 0), (255, 255, 255))


class GifWriter:
    """Collects frames quantised to one palette and writes a looping GIF.

    The palette comes from the first frame plus :data:`KEY_COLORS`: one palette for all frames
    lets the GIF store only what changed from frame to frame.
    """

    def __init__(self, path: Path, fps: float):
        self.path, self.duration_ms = Path(path), max(20, round(1000.0 / fps))
        self.frames = []
        self.palette = None

    def add(self, frame: np.ndarray) -> None:
        image = Image.fromarray(np.ascontiguousarray(frame, dtype=np.uint8), "RGB")
        if self.palette is None:
            swatch = np.repeat(np.array(KEY_COLORS, dtype=np.uint8)[None, :, :], 16, axis=0).repeat(16, axis=1)
            sample = Image.new("RGB", (max(image.width, swatch.shape[1]), image.height + swatch.shape[0]), (255, 255, 255))
            sample.paste(image, (0, 0))
            sample.paste(Image.fromarray(swatch, "RGB"), (0, image.height))
            self.palette = sample.quantize(colors=255, method=Image.Quantize.MEDIANCUT)
        self.frames.append(image.quantize(palette=self.palette, dither=Image.Dither.NONE))

    def close(self) -> None:
        if not self.frames:
            raise PigError("no frames were rendered")
        first, *rest = self.frames
        first.save(self.path, save_all=True, append_images=rest, duration=self.duration_ms, loop=0, optimize=False)


def ffmpeg_executable() -> str | None:
    """An ffmpeg executable: from PATH, else the one shipped by the ``imageio-ffmpeg`` package."""
    found = shutil.which("ffmpeg")
    if found:
        return found
    try:
        import imageio_ffmpeg
    except ImportError:
        return None
    return imageio_ffmpeg.get_ffmpeg_exe()


class Mp4Writer:
    """Streams RGB frames to ffmpeg (H.264, yuv420p)."""

    def __init__(self, path: Path, fps: float, size: tuple[int, int]):
        exe = ffmpeg_executable()
        if exe is None:
            raise ConfigError("MP4 needs ffmpeg: apt-get install ffmpeg, or pip install imageio-ffmpeg; "
                              "or use --format gif", key="--format")
        self.path = Path(path)
        w, h = size
        self.process = subprocess.Popen(
            [exe, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{w}x{h}", "-r", f"{fps:g}",
             "-i", "-", "-an", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "20", "-movflags", "+faststart",
             str(self.path)], stdin=subprocess.PIPE, stderr=subprocess.PIPE)
        self.count = 0

    def add(self, frame: np.ndarray) -> None:
        try:
            self.process.stdin.write(np.ascontiguousarray(frame, dtype=np.uint8).tobytes())
        except BrokenPipeError:
            self._finish()
        self.count += 1

    def _finish(self) -> None:
        _, err = self.process.communicate()
        if self.process.returncode != 0:
            raise PigError(f"ffmpeg failed: {err.decode(errors='replace').strip()[-300:]}")

    def close(self) -> None:
        self._finish()


def open_writer(path: Path, options: AnimationOptions) -> FrameWriter:
    if options.fmt == "gif":
        return GifWriter(path, options.fps)
    return Mp4Writer(path, options.fps, (options.width, options.height))


# ---------------------------------------------------------------- the command


@dataclass(frozen=True)
class AnimationResult:
    """What :func:`animate_case` wrote."""

    path: Path
    frames: int
    renderer: str            #: "matplotlib" or "exudyn"
    t_start: float           #: [s]
    t_end: float             #: [s] time of the last frame
    slowmo: float            #: [-]
    fps: float               #: [1/s]


def animate_case(case_dir: Path, out: Path | None = None, options: AnimationOptions | None = None) -> AnimationResult:
    """Render a solved case's weld passage headless and encode it.

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` with config.json and solution.sol (timeseries.csv optional).
    out : Path, optional
        Output file; default ``<case_dir>/animation.<fmt>``. A .gif or .mp4 suffix must match
        ``options.fmt``.
    options : AnimationOptions, optional

    Raises
    ------
    ConfigError
        Bad options, a case that cannot be replayed, or no encoder for the format.
    """
    options = options or AnimationOptions()
    options.check()
    suffix = Path(out).suffix.lower().lstrip(".") if out is not None else options.fmt
    if suffix in FORMATS and suffix != options.fmt:
        raise ConfigError(f"{str(out)!r} does not end in .{options.fmt}", key="--out")
    case = load_case(case_dir)
    out = Path(out) if out is not None else case.folder / f"animation.{options.fmt}"
    out.parent.mkdir(parents=True, exist_ok=True)
    times, slowmo = resolve_times(case, options)
    writer = open_writer(out, options)
    renderer_used = "matplotlib"
    with tempfile.TemporaryDirectory(prefix="pig-animate-") as tmp:
        frames = None
        if options.renderer in ("auto", "exudyn") and options.view != "both":
            frames = _exudyn_frames(case, times, options, Path(tmp))
            if frames is None and options.renderer == "exudyn":
                writer_abort(writer)
                raise ConfigError("the Exudyn renderer cannot run here (needs a display or xvfb-run with OpenGL); "
                                  "use --renderer matplotlib", key="--renderer")
        if frames is not None:
            renderer_used = "exudyn"
        else:
            frames = _matplotlib_frames(case, times, options)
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


def writer_abort(writer: FrameWriter) -> None:
    """Stop a writer without producing a file (ffmpeg is killed; GIF frames are dropped)."""
    process = getattr(writer, "process", None)
    if process is not None:
        process.kill()
        process.wait()
        Path(writer.path).unlink(missing_ok=True)


def _matplotlib_frames(case: ReplayCase, times: np.ndarray, options: AnimationOptions) -> Iterator[np.ndarray]:
    csv = case.folder / "timeseries.csv"
    series = TimeSeries.from_csv(csv) if csv.is_file() else None
    renderer = MatplotlibRenderer(case, options, series, (float(times[0]), float(times[-1])))
    try:
        for t in times:
            yield renderer.render(float(t))
    finally:
        renderer.close()


def _child_main(argv: list[str]) -> int:
    """``python -m pig_exudyn.viz.weld_animation CASE TIMES.npy FRAME_DIR VIEW DISC WIDTH HEIGHT`` (Exudyn frames)."""
    case_dir, times_file, frame_dir, view, disc, width, height = argv
    render_exudyn_frames(Path(case_dir), np.load(times_file), Path(frame_dir), view, disc, (int(width), int(height)))
    return 0


if __name__ == "__main__":
    sys.exit(_child_main(sys.argv[1:]))
