"""The matplotlib renderer of a replayed case's frames (always available; Agg, no display needed).

:class:`MatplotlibRenderer` draws a side view of the section through the pipe axis that follows the
PIG (radial deviations, the beads and a bore step exaggerated), a true-scale zoom of one disc's top segment at the
bead, and the body's axial acceleration with a time cursor; the mode animation's renderer
(:class:`pig_exudyn.viz.mode_animation.ModeRenderer`) extends it. A ring disc (``disc.model:
ancf_ring``) is drawn by its rim: the contact points along it (grey where out of the section
plane), and where a segment disc has its top and bottom rods, the rim's top and bottom contact
points on their virtual rods (:func:`pig_exudyn.viz.frames.rim_hinges`); its zoom shows the rim's
top point and the contact force of the top sector (the ``tip_normal_force_<disc>_0_n`` column).
Exudyn's own OpenGL renderer is in :mod:`pig_exudyn.viz.exudyn_renderer`.

Text fits the frame at any size: font sizes scale with the frame (:func:`text_scale`), titles are
broken into lines that fit their width as measured by the renderer (:func:`fit_lines`), and the
axes are placed once, by matplotlib's constrained layout on the first frame, then kept (so that
nothing moves between frames).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.font_manager import FontProperties
from matplotlib.layout_engine import ConstrainedLayoutEngine
from matplotlib.patches import Circle
from matplotlib.ticker import MaxNLocator

from pig_exudyn.geometry import BoreStep, WeldBead, sector_weights, weld_beads
from pig_exudyn.results.timeseries import TimeSeries, read_case_series
from pig_exudyn.viz.exudyn_graphics import wall_radii
from pig_exudyn.viz.frames import FrameGeometry, exaggerate, geometry_from_points, point_positions, rim_section_points
from pig_exudyn.viz.replay import ReplayCase, pipe_extent

if TYPE_CHECKING:  # the options are only read here; weld_animation imports this module
    from pig_exudyn.viz.weld_animation import AnimationOptions


REFERENCE_PX = (960, 720)  #: [px] the frame size the base font sizes below are chosen for
TITLE_PT, LABEL_PT, TICK_PT, NOTE_PT = 9.0, 9.0, 8.0, 8.0  #: [pt] base font sizes: titles, labels, ticks, notes
TIME_PLACEHOLDER = "\x00"  #: stands for the frame's time in the title template


def text_scale(width: int, height: int) -> float:
    """Factor [-] on the base font sizes for a frame of ``width`` x ``height`` pixels.

    The square root of the smaller of the ratios to :data:`REFERENCE_PX` (text shrinks more slowly
    than the frame, and stays legible), clipped to 0.6-1.6: 0.82 at 640 x 480, 1 at 960 x 720.

    Parameters
    ----------
    width, height : int
        Frame size [px].

    Returns
    -------
    float
        The factor [-].

    Examples
    --------
    >>> round(text_scale(640, 480), 3)
    0.816
    """
    ratio = min(width / REFERENCE_PX[0], height / REFERENCE_PX[1])
    return float(min(max(math.sqrt(ratio), 0.6), 1.6))


def fit_lines(parts, width_px: float, measure, sep: str = "  ") -> str:
    """Join ``parts`` with ``sep`` into lines no wider than ``width_px`` (a part too wide alone gets its own line).

    Parameters
    ----------
    parts : sequence of str
        The pieces of the text, in order, each kept whole.
    width_px : float
        Widest line [px].
    measure : callable
        Width of a line of text [px].
    sep : str
        Between two parts on one line.

    Returns
    -------
    str
        The lines, joined by newlines.

    Examples
    --------
    >>> fit_lines(["aa", "bb", "cc"], 5.0, len, sep=" ").splitlines()
    ['aa bb', 'cc']
    """
    lines: list[str] = []
    for part in parts:
        if lines and measure(lines[-1] + sep + part) <= width_px:
            lines[-1] += sep + part
        else:
            lines.append(part)
    return "\n".join(lines)


def key_parameters(config) -> str:
    """The parameters a design review asks for first, in one line (units as the paper quotes them).

    Parameters
    ----------
    config : pig_exudyn.config.records.PigConfig
        The case's resolved configuration (SI).
    """
    d, w, s = config.disc, config.weld, config.solver
    k3 = d.k_axial * 1e3 * math.pi / 180.0  # [N m/rad] -> [N mm/deg]
    return (
        f"v = {config.drive.velocity:g} m/s  CoM {1e3 * config.body.com_offset:+g} mm  "
        f"weld {1e3 * w.height:g} x {1e3 * w.length:g} mm  k1 = {d.k_radial / 1e3:g} N/mm  "
        f"k3 = {k3:.3g} N mm/deg  {s.type.replace('_', '-')}, h = {s.step:g} s"
    )


def step_in_view(step: BoreStep, extent: tuple[float, float]) -> bool:
    """Whether a bore step exists and its taper reaches into the axial range ``extent`` [m].

    Parameters
    ----------
    step : BoreStep
        The bore step (:meth:`pig_exudyn.geometry.BoreStep.from_config`).
    extent : (float, float)
        [m] an axial range of the drawing.

    Returns
    -------
    bool
        True when ``step != 0`` and ``[start, end]`` overlaps ``extent``.
    """
    return step.exists and extent[0] <= step.end and step.start <= extent[1]


def side_view_wall(config, extent: tuple[float, float]) -> tuple[tuple[WeldBead, ...], np.ndarray]:
    """The beads the side view shows and the axial positions [m] its wall line is drawn at.

    The wall is sampled evenly over ``extent`` and finely across each shown bead (over twice its
    length: the 200 even samples alone, millimetres apart or more, would cut a bead's crest). A bead is shown when
    that fine range reaches into ``extent``; one farther away would only widen the drawn pipe. A bore
    step's taper in ``extent`` is sampled across from its start to its end, both corners included
    (a taper is a few millimetres long: the even samples would cut its corners too).

    Parameters
    ----------
    config : pig_exudyn.config.records.PigConfig
        The case's resolved configuration (SI).
    extent : (float, float)
        [m] axial range of the drawn pipe (:func:`pig_exudyn.viz.replay.pipe_extent`).

    Returns
    -------
    beads : tuple of WeldBead
        The shown beads of :func:`pig_exudyn.geometry.weld_beads`, by increasing position.
    x : numpy.ndarray
        Sorted axial positions [m] of the wall line, within ``extent``.
    """
    lo, hi = extent
    beads = tuple(b for b in weld_beads(config) if lo < b.position + b.length and b.position - b.length < hi)
    fine = [np.linspace(b.position - b.length, b.position + b.length, 101) for b in beads]
    step = BoreStep.from_config(config)
    if step_in_view(step, extent):
        taper = np.linspace(step.start, step.end, 21)
        fine.append(taper[(taper >= lo) & (taper <= hi)])
    return beads, np.union1d(np.linspace(lo, hi, 200), np.concatenate([np.empty(0), *fine]))


def draw_side_wall(ax, config, extent: tuple[float, float], exaggeration: float) -> None:
    """The side view's pipe wall (both sides of the axis), its beads' crests and a bore step's taper marked.

    The wall line is :func:`pig_exudyn.viz.exudyn_graphics.wall_radii` at :func:`side_view_wall`'s
    positions, its deviations from R0 drawn ``exaggeration`` times larger like the tips'; the wall
    is filled out to 6 mm beyond R0 (or beyond a widened bore). A dotted line marks each shown
    bead's crest and, when it lies in ``extent``, the taper's middle.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The side view's axes.
    config : pig_exudyn.config.records.PigConfig
        The case's resolved configuration (SI).
    extent : (float, float)
        [m] axial range of the drawn pipe.
    exaggeration : float
        [-] scale on the wall's radial deviations.
    """
    r, step = config.pipe.radius, BoreStep.from_config(config)
    shown, x = side_view_wall(config, extent)
    inner = wall_radii(step, weld_beads(config), x, exaggeration)
    outer = r + max(exaggeration * step.step, 0.0) + 0.006  # the wall keeps a thickness past a widening
    for sign in (1.0, -1.0):
        ax.fill_between(x, sign * inner, sign * outer, color="0.6", lw=0)
        ax.plot(x, sign * inner, color="0.3", lw=0.8)
    for b in shown:
        ax.axvline(b.position, color="tab:orange", lw=0.8, ls=":")
    if step_in_view(step, extent):  # the taper is millimetres long: one line at its middle
        ax.axvline(0.5 * (step.start + step.end), color="tab:purple", lw=0.8, ls=":")


def draw_zoom_wall(ax, config, window: tuple[float, float]) -> None:
    """The zoom's pipe wall at true scale over the axial ``window`` [m], a bore step's taper marked.

    Every bead of a train in the window is drawn, on the stepped bore
    (:func:`pig_exudyn.viz.exudyn_graphics.wall_radii`); the taper, when it reaches into the window, is
    sampled from its start to its end and marked by a dotted line at its middle, as the side view does.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The zoom's axes.
    config : pig_exudyn.config.records.PigConfig
        The case's resolved configuration (SI).
    window : (float, float)
        [m] the zoom's axial range.
    """
    r, step = config.pipe.radius, BoreStep.from_config(config)
    x = np.linspace(window[0], window[1], 800)
    if step_in_view(step, window):  # the even samples, some 50 micrometres apart, would round the corners
        x = np.union1d(x, np.clip(np.linspace(step.start, step.end, 21), *window))
    surface = wall_radii(step, weld_beads(config), x)
    ax.fill_between(x, surface, r + max(step.step, 0.0) + 0.004, color="0.6", lw=0)
    ax.plot(x, surface, color="0.3", lw=0.8)
    if step_in_view(step, window):
        ax.axvline(0.5 * (step.start + step.end), color="tab:purple", lw=0.8, ls=":")


class MatplotlibRenderer:
    """Draws frames of a case with matplotlib (Agg), reusing one figure; call :meth:`close` after use."""

    def __init__(
        self,
        case: ReplayCase,
        options: AnimationOptions,
        series: TimeSeries | None = None,
        window: tuple[float, float] | None = None,
    ):
        self.case, self.options = case, options
        self.series = series
        self.window = window if window is not None else (float(case.times[0]), float(case.times[-1]))
        self.t0 = float(case.times[0])
        self.nominal = point_positions(case, case.coordinates_at(self.t0), self.t0)
        dpi = 100
        self.figure = Figure(figsize=(options.width / dpi, options.height / dpi), dpi=dpi)
        self.canvas = FigureCanvasAgg(self.figure)
        self.scale = text_scale(options.width, options.height)
        self.side_ax = self.zoom_ax = self.trace_ax = None
        self._layout()
        self._static()

    # -- text that fits
    def pt(self, base: float) -> float:
        """[pt] a base font size scaled to the frame (:func:`text_scale`)."""
        return base * self.scale

    def fitted(self, parts, width_fraction: float, base_pt: float = TITLE_PT, sep: str = " ") -> str:
        """``parts`` broken into lines that fit ``width_fraction`` of the frame's width at ``base_pt`` (scaled)."""
        renderer = self.canvas.get_renderer()
        font = FontProperties(size=self.pt(base_pt))
        measure = lambda text: renderer.get_text_width_height_descent(text, font, ismath=False)[0]  # noqa: E731
        return fit_lines(parts, width_fraction * self.options.width, measure, sep)

    def label(self, ax, xlabel: str, ylabel: str, title_parts, width_fraction: float) -> None:
        """Axis labels, a title fitted to ``width_fraction`` of the frame, scaled tick labels, few enough ticks."""
        ax.set_xlabel(xlabel, fontsize=self.pt(LABEL_PT))
        ax.set_ylabel(ylabel, fontsize=self.pt(LABEL_PT))
        ax.set_title(self.fitted(title_parts, width_fraction), fontsize=self.pt(TITLE_PT))
        ax.tick_params(labelsize=self.pt(TICK_PT))
        ticks = max(3, int(width_fraction * self.options.width / 75))  # a tick label every 75 px at most
        ax.xaxis.set_major_locator(MaxNLocator(nbins=ticks))

    # -- set-up
    def _layout(self) -> None:
        view, fig = self.options.view, self.figure
        fig.set_layout_engine("constrained", w_pad=4 / 72, h_pad=4 / 72)  # run on the first frame, then kept
        if view == "side":
            self.side_ax = fig.add_subplot(fig.add_gridspec(1, 1)[0, 0])
        elif view == "zoom":
            self.zoom_ax = fig.add_subplot(fig.add_gridspec(1, 1)[0, 0])
        else:
            grid = fig.add_gridspec(2, 2, height_ratios=[1.15, 1.0])
            self.side_ax = fig.add_subplot(grid[0, :])
            self.zoom_ax = fig.add_subplot(grid[1, 0])
            self.trace_ax = fig.add_subplot(grid[1, 1])

    def _width(self, ax) -> float:
        """Fraction of the frame's width an axes' title may take (before the layout places it)."""
        return 0.9 if self.options.view != "both" or ax is self.side_ax else 0.43

    def _static(self) -> None:
        case = self.case
        self.title = self.figure.suptitle("", fontsize=self.pt(TITLE_PT), linespacing=1.3)
        sample = "t = 8888.88 ms"  # as wide as any frame's time
        head = self.fitted([f"{case.folder.parent.name}/{case.name}", sample], 0.94, sep="    ")
        tail = self.fitted(key_parameters(case.config).split("  "), 0.94, sep="  ")
        self.title_template = head.replace(sample, TIME_PLACEHOLDER) + "\n" + tail
        n = len(case.system.segments)
        self.highlight = [
            i for i, seg in enumerate(case.system.segments) if abs(math.cos(seg.angle)) > 0.99
        ]  # segments in the section plane (top, bottom)
        self.rim_highlight = [rim_section_points(ring.mesh.n_points) for ring in case.system.rings]
        self.zoom_ring = next((r for r, ring in enumerate(case.system.rings) if ring.disc == self.options.disc), None)
        if self.side_ax is not None:
            self._static_side(n)
        if self.zoom_ax is not None:
            self._static_zoom()
        if self.trace_ax is not None:
            self._static_trace()

    def _static_side(self, n: int) -> None:
        ax, cfg, e = self.side_ax, self.case.config, self.options.exaggeration
        r, step = cfg.pipe.radius, BoreStep.from_config(cfg)
        draw_side_wall(ax, cfg, pipe_extent(self.case), e)
        (self.body_line,) = ax.plot([], [], color="tab:blue", lw=1.6)
        self.hub_lines = [ax.plot([], [], color="tab:blue", lw=2.5)[0] for _ in range(2)]
        self.rod_lines = [
            ax.plot(
                [],
                [],
                color="goldenrod" if i in self.highlight else "0.75",
                lw=2.2 if i in self.highlight else 1.0,
                zorder=3 if i in self.highlight else 2,
            )[0]
            for i in range(n)
        ]
        self.tip_patches = []
        for i in range(n):
            patch = Circle(
                (0, 0),
                cfg.contact.tip_radius,
                color="tab:red" if i in self.highlight else "0.7",
                zorder=4 if i in self.highlight else 2,
            )
            ax.add_patch(patch)
            self.tip_patches.append(patch)
        self._static_rims(ax)
        ax.set_aspect("equal")
        lim = r + max(e * step.step, 0.0) + 0.012  # a widened bore's wall stays in the frame
        ax.set_ylim(-lim, lim)
        parts = " and rim" if self.case.system.rings else ""
        title = (
            "side view, section y = 0",
            f"(out-of-plane segments{parts} grey);",
            f"radial deviations, bead and step x{e:g}" if step.exists else f"radial deviations and bead x{e:g}",
        )
        self.label(ax, "x along the pipe [m]", "z [m]", title, self._width(ax))

    def _static_rims(self, ax) -> None:
        """Artists of the ring discs in the side view: the rim's points, and its top and bottom points on rods."""
        radius = self.case.config.contact.tip_radius
        self.rim_lines, self.rim_rods, self.rim_tips = [], [], []
        for section in self.rim_highlight:
            self.rim_lines.append(ax.plot([], [], ".", color="0.6", ms=3, zorder=2)[0])
            self.rim_rods.append([ax.plot([], [], color="goldenrod", lw=2.2, zorder=3)[0] for _ in section])
            tips = [Circle((0, 0), radius, color="tab:red", zorder=4) for _ in section]
            for patch in tips:
                ax.add_patch(patch)
            self.rim_tips.append(tips)

    def _zoom_segment(self) -> int:
        segs = self.case.system.segments
        return next(i for i, s in enumerate(segs) if s.disc == self.options.disc and abs(s.angle) < 1e-9)

    def _zoom_contact(self, g: FrameGeometry) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """(hinge, tip, elastic contact force [N] (3,), its normal force [N]) of the zoomed disc's top, true scale.

        A segment disc: its top segment's block and rod tip. A ring disc: its top rim point on its
        virtual rod, and the force summed over the top sector's points as in the time series.
        """
        if self.zoom_ring is None:
            i = self._zoom_segment()
            tip = g.tips[i]
            state = self.case.system.segments[i].contact_law.evaluate(tip[0], tip[1], tip[2], 0.0, 0.0, 0.0)
            return g.hinges[i], tip, np.asarray(state.force), float(state.normal_force)
        ring, points = self.case.system.rings[self.zoom_ring], g.rims[self.zoom_ring]
        force, normal_force = self.case.ring_contact_at_rest(ring, points)
        top = sector_weights(ring.mesh.n_points, ring.sectors)[0]
        return g.rim_hinges[self.zoom_ring][0], points[0], top @ force, float(top @ normal_force)

    def _static_zoom(self) -> None:
        ax, cfg = self.zoom_ax, self.case.config
        r, w = cfg.pipe.radius, cfg.weld
        half = max(2.0 * w.length, 0.02)  # the zoom stays at the bead; a step near it is drawn in its window
        draw_zoom_wall(ax, cfg, (w.position - half, w.position + half))
        (self.zoom_rod,) = ax.plot([], [], color="goldenrod", lw=3, solid_capstyle="round")
        (self.zoom_block,) = ax.plot([], [], "s", color="0.35", ms=7)
        self.zoom_tip = Circle((0, 0), cfg.contact.tip_radius, color="tab:red", alpha=0.85, zorder=4)
        ax.add_patch(self.zoom_tip)
        self.zoom_force = ax.annotate(
            "", xy=(0, 0), xytext=(0, 0), zorder=5, arrowprops=dict(arrowstyle="-|>", color="tab:green", lw=1.8)
        )
        self.zoom_text = ax.text(
            0.02,
            0.04,
            "",
            transform=ax.transAxes,
            fontsize=self.pt(NOTE_PT),
            va="bottom",
            zorder=6,
            bbox={"facecolor": "white", "alpha": 0.75, "linewidth": 0, "pad": 1.5},
        )
        ax.set_xlim(w.position - half, w.position + half)
        ax.set_ylim(r - 0.03, r + max(cfg.pipe.step, 0.0) + 0.004)
        ax.set_aspect("equal")
        top = "top segment" if self.zoom_ring is None else "rim's top point"
        title = (f"{self.options.disc} disc,", f"{top} at the bead", "(true scale)")
        self.label(ax, "x [m]", "radius [m]", title, self._width(ax))

    def _static_trace(self) -> None:
        ax, s = self.trace_ax, self.series
        if s is None:
            ax.text(
                0.5, 0.5, "no time series", ha="center", va="center", transform=ax.transAxes, fontsize=self.pt(NOTE_PT)
            )
            ax.set_axis_off()
            self.cursor = None
            return
        t0, t1 = self.window
        margin = 0.5 * (t1 - t0)
        shown = (s.time >= t0 - margin) & (s.time <= t1 + margin)
        ax.plot(s.time[shown], s["axial_acc_com_m_s2"][shown], color="tab:blue", lw=0.8)
        ax.axvspan(t0, t1, color="0.92", zorder=0)
        self.cursor = ax.axvline(t0, color="tab:red", lw=1)
        title = ("body axial acceleration", "(animated span shaded)")
        self.label(ax, "t [s]", "axial acc. CoM [m/s²]", title, self._width(ax))
        ax.grid(alpha=0.3)

    # -- per frame
    def render(self, t: float) -> np.ndarray:
        """RGB image (height, width, 3) of the frame at simulated time ``t`` [s]."""
        case, opts = self.case, self.options
        self.title.set_text(self.title_template.replace(TIME_PLACEHOLDER, f"t = {1e3 * t:8.2f} ms"))
        true = point_positions(case, case.coordinates_at(t), t)
        if self.side_ax is not None:
            drawn = exaggerate(case, true, self.nominal, opts.exaggeration) if opts.exaggeration != 1.0 else true
            self._draw_side(geometry_from_points(case, drawn, t))
        if self.zoom_ax is not None:
            self._draw_zoom(geometry_from_points(case, true, t))
        if self.trace_ax is not None and self.cursor is not None:
            self.cursor.set_xdata([t, t])
        self.canvas.draw()
        if isinstance(self.figure.get_layout_engine(), ConstrainedLayoutEngine):  # placed once: kept for every frame
            self.figure.set_layout_engine("none")
        return np.asarray(self.canvas.buffer_rgba())[:, :, :3].copy()

    def _draw_side(self, g: FrameGeometry) -> None:
        ax = self.side_ax
        self.body_line.set_data(g.body_outline[:, 0], g.body_outline[:, 2])
        for line, hub in zip(self.hub_lines, g.hubs):
            line.set_data(hub[:, 0], hub[:, 2])
        for i, (line, patch) in enumerate(zip(self.rod_lines, self.tip_patches)):
            line.set_data([g.hinges[i, 0], g.tips[i, 0]], [g.hinges[i, 2], g.tips[i, 2]])
            patch.center = (g.tips[i, 0], g.tips[i, 2])
        for line, rods, tips, section, hinges, rim in zip(
            self.rim_lines, self.rim_rods, self.rim_tips, self.rim_highlight, g.rim_hinges, g.rims
        ):
            line.set_data(rim[:, 0], rim[:, 2])
            for rod, patch, k in zip(rods, tips, section):
                rod.set_data([hinges[k, 0], rim[k, 0]], [hinges[k, 2], rim[k, 2]])
                patch.center = (rim[k, 0], rim[k, 2])
        span = 0.5 * self.case.config.body.length + 0.12
        ax.set_xlim(g.body_x - span, g.body_x + span)

    def _draw_zoom(self, g: FrameGeometry) -> None:
        rho = lambda p: float(math.hypot(p[1], p[2]))  # noqa: E731 - radius of a point
        hinge, tip, force, normal = self._zoom_contact(g)
        self.zoom_rod.set_data([hinge[0], tip[0]], [rho(hinge), rho(tip)])
        if self.zoom_ring is None:  # a ring's rim point has no block, only its virtual hinge
            self.zoom_block.set_data([hinge[0]], [rho(hinge)])
        self.zoom_tip.center = (tip[0], rho(tip))
        fx, fy, fz = force
        e_r = np.array([0.0, tip[1], tip[2]]) / max(rho(tip), 1e-12)
        fr = fy * e_r[1] + fz * e_r[2]
        scale = 4e-4  # [m/N] drawn arrow length
        self.zoom_force.xy = (tip[0] + scale * fx, rho(tip) + scale * fr)
        self.zoom_force.set_position((tip[0], rho(tip)))
        wall = BoreStep.from_config(self.case.config).radius_at(tip[0])  # the stepped bore's radius at the tip
        pushed = (wall - self.case.config.contact.tip_radius) - rho(tip)
        what = ("tip", "") if self.zoom_ring is None else ("top point", ",\ntop sector")
        self.zoom_text.set_text(  # short lines: the zoom is narrow in a small frame
            f"{what[0]} pushed in {1e3 * pushed:.2f} mm\nfrom wall contact\n"
            f"elastic contact force{what[1]}\n{normal:.1f} N (green)"
        )

    def close(self) -> None:
        self.figure.clear()


def matplotlib_frames(case: ReplayCase, times: np.ndarray, options: AnimationOptions) -> Iterator[np.ndarray]:
    """RGB frames of ``case`` at ``times`` [s], drawn by :class:`MatplotlibRenderer`.

    The acceleration trace reads the case's time series when there is one.
    """
    series = read_case_series(case.folder)
    renderer = MatplotlibRenderer(case, options, series, (float(times[0]), float(times[-1])))
    try:
        for t in times:
            yield renderer.render(float(t))
    finally:
        renderer.close()
