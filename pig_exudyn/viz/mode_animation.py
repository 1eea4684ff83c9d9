"""Headless animations of the full model's mode shapes, and Exudyn's interactive mode viewer.

For a mode of :func:`pig_exudyn.workflows.modes.compute_mode_shapes` (the linearisation of
:func:`pig_exudyn.workflows.modes.compute_modes`: preloaded equilibrium, axial and roll pins
deactivated, complete stiffness, undamped eigen-solution) one cycle is drawn:

* frame ``k`` (``k = 0 .. K-1``) puts the rebuilt system into ``q = q0 + A sin(2 pi k / K) phi``, where
  ``q0`` are the equilibrium ODE2 coordinates and ``phi`` the mode shape over the ODE2 coordinates,
  normalised so that the largest displacement of any drawn point (body outline, hub plates,
  blocks/hinges, rod tips) is the amplitude ``A`` (default 1 mm) and signed so that this largest
  displacement's dominant component is positive;
* the drawn points are ``p0 + E (p(q) - p0)``: every displacement from the equilibrium, axial and
  radial, is drawn ``E`` times larger (default: ``E`` so that ``A`` is drawn as 10 mm); the frame says so.
  (The weld-passage animation exaggerates radial deviations only; here rod flapping moves the tips
  axially, so all components are scaled.)

Each frame shows the side view of :class:`pig_exudyn.viz.renderers.MatplotlibRenderer` (section
``y = 0``; out-of-plane segments grey), with a fixed camera so that rigid translations are seen, and
a cross-section (y-z plane, seen from ahead) of the disc the mode lives on (the front disc for body
modes and modes of both discs): there nodal-diameter patterns are visible, the tips' axial motion
drawn as red (forward, +x) and blue (backward) dots whose size grows with the motion. A ring disc
(``disc.model: ancf_ring``) is drawn as its rim through its contact points, the dots on those
points (see :mod:`pig_exudyn.viz.renderers` for its side view).

The study-level loop and the output folder's index are in :mod:`pig_exudyn.workflows.mode_animation`.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.patches import Circle, Wedge

from pig_exudyn.errors import ConfigError
from pig_exudyn.results.formatting import format_frequency
from pig_exudyn.results.modal import Mode, ModeShapes
from pig_exudyn.viz.display import display_problem
from pig_exudyn.viz.encoders import open_writer, writer_abort
from pig_exudyn.viz.exudyn_graphics import add_graphics, configure_visualization
from pig_exudyn.viz.frames import (
    drawn_rows,
    geometry_from_points,
    mode_coordinates,
    mode_replay,
    normalised_shape,
    point_positions,
)
from pig_exudyn.viz.renderers import MatplotlibRenderer
from pig_exudyn.viz.replay import ReplayCase
from pig_exudyn.viz.weld_animation import AnimationOptions

#: [m] default amplitude of the largest point displacement
DEFAULT_AMPLITUDE = 1e-3
#: [m] the amplitude is drawn this large by default (sets the default exaggeration)
DEFAULT_DRAWN_AMPLITUDE = 10e-3
#: [m] largest allowed amplitude (the shapes are linear; the drawing exaggerates anyway)
MAX_AMPLITUDE = 10e-3
MAX_FRAMES_PER_CYCLE = 240


# ---------------------------------------------------------------- options


@dataclass(frozen=True)
class ModeAnimationOptions:
    """How the mode animations are drawn (SI units)."""

    amplitude: float = DEFAULT_AMPLITUDE  #: [m] largest true point displacement
    frames_per_cycle: int = 24  #: K
    fmt: str = "gif"  #: "gif" (Pillow) or "mp4" (ffmpeg)
    fps: float = 12.0  #: [1/s] video frame rate
    exaggeration: float | None = None  #: [-] displacements drawn E times larger; None: A drawn as 10 mm
    width: int = 1000  #: [px] even
    height: int = 440  #: [px] even

    @property
    def drawn_exaggeration(self) -> float:
        """The factor [-] displacements are drawn larger by: ``exaggeration``, else ``amplitude`` drawn as 10 mm.

        The default is :data:`DEFAULT_DRAWN_AMPLITUDE` over ``amplitude``, at least 1.
        """
        if self.exaggeration is not None:
            return float(self.exaggeration)
        return max(1.0, DEFAULT_DRAWN_AMPLITUDE / self.amplitude)

    def check(self) -> None:
        """Raise ConfigError for an option out of range (names the CLI option)."""
        if not (math.isfinite(self.amplitude) and 0.0 < self.amplitude <= MAX_AMPLITUDE):
            raise ConfigError(
                f"{self.amplitude:g} m is out of range; must be > 0 and <= {1e3 * MAX_AMPLITUDE:g} mm",
                key="--amplitude",
            )
        if not 4 <= self.frames_per_cycle <= MAX_FRAMES_PER_CYCLE:
            raise ConfigError(
                f"{self.frames_per_cycle} is out of range; must be 4 .. {MAX_FRAMES_PER_CYCLE}",
                key="--frames-per-cycle",
            )
        self.animation_options().check()  # format, fps, exaggeration >= 1, size

    def animation_options(self) -> AnimationOptions:
        """The weld-animation options the shared renderer and writers read.

        Returns
        -------
        AnimationOptions
            These frame rate, format and size, the side view, the matplotlib renderer and
            :attr:`drawn_exaggeration` as the exaggeration.
        """
        return AnimationOptions(
            fps=self.fps,
            fmt=self.fmt,
            view="side",
            renderer="matplotlib",
            exaggeration=self.drawn_exaggeration,
            width=self.width,
            height=self.height,
        )


# ---------------------------------------------------------------- titles


def section_disc(mode: Mode) -> str:
    """The disc drawn in the cross-section: the mode's own, else the front one.

    Parameters
    ----------
    mode : Mode
        A mode of the full model.

    Returns
    -------
    str
        ``mode.disc`` if it is ``"front"`` or ``"rear"``; ``"front"`` for a body mode or a mode of both discs.
    """
    return mode.disc if mode.disc in ("front", "rear") else "front"


# ---------------------------------------------------------------- renderer: the side view plus a disc section


class ModeRenderer(MatplotlibRenderer):
    """Frames of one mode: the shared side view (fixed camera) and a y-z section of one disc.

    ``case`` is a :func:`mode_replay` of the cycle's coordinates (row 0 = the equilibrium).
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
        self.exaggeration_note = (
            f"every displacement drawn x{e:.3g} (largest true displacement {1e3 * a:.3g} mm); dotted: equilibrium"
        )
        rim = " and rim" if self.case.system.rings else ""
        self.side_ax.set_title(f"side view, section y = 0 (out-of-plane segments{rim} grey)", fontsize=9)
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
        self.section_ring = next((r for r, ring in enumerate(self.case.system.rings) if ring.disc == self.disc), None)
        hub = rest.hubs[0 if self.disc == "front" else 1].mean(axis=0)
        ax.add_patch(Circle((hub[1], hub[2]), cfg.hinge_radius, fill=False, color="0.55", lw=0.8, ls=":", zorder=6))
        self.section_hub = Circle((0.0, 0.0), cfg.hinge_radius, color="tab:blue", alpha=0.25, lw=0)
        ax.add_patch(self.section_hub)
        self.section_rods = [ax.plot([], [], color="goldenrod", lw=1.8, zorder=3)[0] for _ in self.section_segments]
        self.section_tips = [
            Circle((0.0, 0.0), cfg.contact.tip_radius, color="0.3", zorder=4) for _ in self.section_segments
        ]
        for patch in self.section_tips:
            ax.add_patch(patch)
        # a ring disc: its rim through the contact points, closed
        self.section_rim = ax.plot([], [], color="0.3", lw=1.4, zorder=4)[0] if self.section_ring is not None else None
        n_dots = len(self.section_segments) + (
            0 if self.section_ring is None else self.case.system.rings[self.section_ring].mesh.n_points
        )
        self.section_axial = ax.scatter(np.zeros(n_dots), np.zeros(n_dots), s=np.zeros(n_dots), zorder=5, linewidths=0)
        lim = r + 0.012
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel("y [m]")
        ax.set_ylabel("z [m]")
        ax.set_title(f"{self.disc} disc, y-z section seen from ahead", fontsize=9)
        moving = "tips'" if self.section_ring is None else "rim points'"
        self.figure.text(
            0.84, 0.015, f"{moving} axial motion: red +x, blue -x, size ~ |u_x|", ha="center", va="bottom", fontsize=8
        )

    def render(self, t: float) -> np.ndarray:
        """RGB image (height, width, 3) of frame ``k = t`` of the cycle."""
        case, e = self.case, self.options.exaggeration
        k = int(round(t))
        m = self.mode
        unstable = "" if m.stable else ", UNSTABLE (omega^2 < 0)"
        self.title.set_text(
            f"{case.name}: mode {m.order} of {self.n_modes}, {format_frequency(m.frequency_hz)} Hz, {m.label}{unstable}"
        )
        self.subtitle.set_text(f"{self.exaggeration_note};  phase {360.0 * k / self.frames:3.0f} deg")
        true = point_positions(case, case.coordinates_at(t), t)
        drawn = self.nominal + e * (true - self.nominal)
        self._draw_side(geometry_from_points(case, drawn, t))
        self.side_ax.set_xlim(*self.side_xlim)  # fixed camera: rigid translations stay visible
        self._draw_section(
            geometry_from_points(case, drawn, t),
            geometry_from_points(case, true, t),
            geometry_from_points(case, self.nominal, t),
        )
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
        if self.section_ring is not None:
            rim = drawn.rims[self.section_ring]
            self.section_rim.set_data(np.append(rim[:, 1], rim[0, 1]), np.append(rim[:, 2], rim[0, 2]))
            ux = true.rims[self.section_ring][:, 0] - nominal.rims[self.section_ring][:, 0]
            offsets += list(rim[:, 1:])
            sizes += list((6.0 * np.minimum(np.abs(ux) / self.amplitude, 1.5)) ** 2)
            colors += ["tab:red" if u >= 0.0 else "tab:blue" for u in ux]
        self.section_axial.set_offsets(np.array(offsets))
        self.section_axial.set_sizes(np.array(sizes))
        self.section_axial.set_facecolors(colors)


def render_mode(shapes: ModeShapes, order: int, path: Path, options: ModeAnimationOptions) -> int:
    """Render one cycle of mode ``order`` into ``path`` (written under a temporary name, then renamed).

    Parameters
    ----------
    shapes : ModeShapes
        The case's modes with their shapes (:func:`pig_exudyn.workflows.modes.compute_mode_shapes`).
    order : int
        The mode's order, 1-based (``shapes.modes[order - 1]``).
    path : Path
        The GIF or MP4 file; its folder must exist. On any error the partial file is removed and
        ``path`` is left as it was.
    options : ModeAnimationOptions
        Amplitude, frames per cycle, format, frame rate, exaggeration and size.

    Returns
    -------
    int
        The number of frames written (``options.frames_per_cycle``).

    Raises
    ------
    ConfigError
        MP4 without an ffmpeg executable.
    """
    mode = shapes.modes[order - 1]
    rows = mode_coordinates(shapes, order, options.amplitude, options.frames_per_cycle)
    case = mode_replay(shapes, rows)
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


# ---------------------------------------------------------------- interactive (needs a display)


def check_mode_viewer(environ: Mapping[str, str] | None = None) -> None:
    """Refuse to open the interactive mode viewer without a usable display.

    Checked before the modes are computed: Exudyn aborts the process when it opens a window headless.

    Parameters
    ----------
    environ : mapping, optional
        Environment to check (default ``os.environ``), see :func:`pig_exudyn.viz.display.display_problem`.

    Raises
    ------
    ConfigError
        No usable display.
    """
    problem = display_problem(environ)
    if problem:
        raise ConfigError(
            f"cannot open the mode viewer: {problem}; "
            "run it on a desktop session or under xvfb-run, or export files with "
            "'pig-exudyn animate-modes' without --interactive"
        )


def _drawn_vectors(shapes: ModeShapes, vectors: np.ndarray) -> np.ndarray:
    """Mode vectors (n, k) of a tree as directions of its drawn bodies' coordinates (n_drawn, k).

    The bodies are put at the tree's equilibrium (Exudyn's mode dialog moves them from their present
    coordinates), and each vector is the central difference of the drawn coordinates along it.
    """
    import exudyn as exu

    q0 = drawn_rows(shapes, shapes.q0)[0]
    shapes.drawn.mbs.systemData.SetODE2Coordinates(q0.tolist(), exu.ConfigurationType.Current)
    eps = 1e-6 / max(float(np.max(np.abs(vectors))), 1e-300)
    plus = drawn_rows(shapes, shapes.q0[None, :] + eps * vectors.T)
    minus = drawn_rows(shapes, shapes.q0[None, :] - eps * vectors.T)
    return ((plus - minus) / (2.0 * eps)).T


def view_modes(shapes: ModeShapes, *, amplitude: float = 1e-3) -> None:
    """Open Exudyn's interactive ``AnimateModes`` on the modes of one case.

    Call :func:`check_mode_viewer` first (the display is not checked here).

    Parameters
    ----------
    shapes : ModeShapes
        The case's modes with their shapes (:func:`pig_exudyn.workflows.modes.compute_mode_shapes`).
    amplitude : float
        [m] largest displacement of a drawn point at scale 1 in the dialog.
    """
    import exudyn.interactive as interactive

    vectors = np.column_stack([normalised_shape(shapes, m.order, amplitude) for m in shapes.modes])
    system = shapes.system
    if shapes.drawn is not None:  # a kinematic tree: its modes shown on the bodies that draw it
        system, vectors = shapes.drawn, _drawn_vectors(shapes, vectors)
    weld = shapes.config.weld.position
    add_graphics(system, (min(-0.25, weld - 0.25), max(0.25, weld + 0.25)))
    sc = system.system_container
    configure_visualization(sc, system, track=False)
    sc.renderer.Start()
    try:
        interactive.AnimateModes(
            sc, system.mbs, None, systemEigenVectors=vectors, title=f"pig-exudyn modes: {shapes.name}"
        )
    finally:
        sc.renderer.Stop()
