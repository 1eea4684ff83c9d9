"""The pictures the command line asks for: replaying, animating and viewing solved cases and modes.

These are the public entries of ``pig-exudyn view``, ``animate`` and ``animate-modes --interactive``;
the drawing is :mod:`pig_exudyn.viz`, the modes :mod:`pig_exudyn.workflows.modes`. The command line
calls this module, never :mod:`pig_exudyn.viz` itself. The drawing neither builds nor solves: the
system a replay starts from is built and preloaded here (:func:`replay_system`) and handed to it,
with the ring discs' contact law it draws the forces of (:func:`ring_contact_at_rest`).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.config.records import PigConfig
from pig_exudyn.results.formatting import format_frequency
from pig_exudyn.viz.mode_animation import ModeAnimationOptions, check_mode_viewer
from pig_exudyn.viz.replay import DrawnSystem, ReplayCase
from pig_exudyn.viz.weld_animation import AnimationOptions, AnimationResult

__all__ = [
    "AnimationOptions",
    "ModeAnimationOptions",
    "animate_case",
    "case_event_time",
    "format_frequency",
    "load_case",
    "render_still",
    "replay_system",
    "ring_contact_at_rest",
    "view_case",
    "view_modes",
]


def ring_contact_at_rest(ring, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A ring disc's contact law on its points at rest (the drawn elastic contact forces).

    Parameters
    ----------
    ring : pig_exudyn.model.ancf.AncfRing
        One of the built system's ring discs.
    points : numpy.ndarray
        (M, 3) [m] its contact point centres.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Elastic contact forces (M, 3) [N] and normal forces (M,) [N] (zero velocities: no damping,
        no friction).
    """
    from pig_exudyn.model.ancf import evaluate_points

    state = evaluate_points(ring.contact_law, points, np.zeros_like(points))
    return state.force, state.normal_force


def replay_system(cfg: PigConfig) -> DrawnSystem:
    """The preloaded system a case's stored solution starts from, for drawing.

    The same builder and steady-state preload solve as the run (:func:`pig_exudyn.simulate.preload.preloaded_system`),
    with the ring discs' contact law (:func:`ring_contact_at_rest`).

    Parameters
    ----------
    cfg : PigConfig
        The case's configuration (SI), as its ``config.json`` holds it.

    Returns
    -------
    DrawnSystem
        The preloaded system and :func:`ring_contact_at_rest`.

    Raises
    ------
    SimulationError
        The preload solve failed.
    """
    from pig_exudyn.simulate.preload import preloaded_system

    system, _ = preloaded_system(cfg)
    if system.tree is None:
        return DrawnSystem(system, ring_contact_at_rest)
    bodies, view = tree_as_bodies(cfg, system)
    return DrawnSystem(bodies, ring_contact_at_rest, system, view)


def tree_as_bodies(cfg: PigConfig, tree_system) -> tuple[Any, Any]:
    """The redundant model's bodies for a kinematic-tree system, and the map of its coordinate rows.

    A tree has links, not bodies: it is drawn as the redundant model's bodies in the poses it gives
    them. Returns ``(bodies, view)``, ``view`` mapping tree rows (m, 6 + 2 n) to the bodies' (m, n_bodies).
    """
    from functools import partial

    from pig_exudyn.model.builder import build_pig_system

    bodies = build_pig_system(cfg.replace(**{"model.coordinates": "redundant"}))
    return bodies, partial(_bodies_coordinates, tree_system, bodies)


def _bodies_coordinates(tree_system, bodies, q: np.ndarray) -> np.ndarray:
    """The redundant system's ODE2 coordinates (m, n) of the tree coordinate rows ``q`` (m, 6 + 2 n)."""
    from pig_exudyn.model.tree import body_poses

    mbs = bodies.mbs
    body, blocks, rods = body_poses(tree_system.tree.geometry, q)
    out = np.zeros((q.shape[0], mbs.systemData.ODE2Size()))
    poses = [(bodies.body, body)] + [(s.block, blocks[k]) for k, s in enumerate(bodies.segments)]
    poses += [(s.rod, rods[k]) for k, s in enumerate(bodies.segments)]
    for item, pose in poses:
        node = mbs.GetObject(item)["nodeNumber"]
        first = mbs.GetNodeODE2Index(node)
        reference = np.asarray(mbs.GetNodeParameter(node, "referenceCoordinates"), dtype=float)
        displacement = pose - reference
        displacement[:, 3:] = (displacement[:, 3:] + np.pi) % (2.0 * np.pi) - np.pi  # angles: the nearest turn
        out[:, first : first + 6] = displacement
    return out


def load_case(case_dir: Path) -> ReplayCase:
    """A solved case rebuilt (:func:`replay_system`) with its solution loaded (:func:`pig_exudyn.viz.replay.load_case`).

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` holding ``config.json`` and ``solution.sol``.

    Returns
    -------
    ReplayCase
        The case, ready to be drawn at any stored time [s].

    Raises
    ------
    ConfigError
        Missing or unreadable files, or a solution that does not fit the rebuilt system.
    """
    from pig_exudyn.viz.replay import load_case as load

    return load(case_dir, build=replay_system)


def view_case(case_dir: Path, *, show_contact_forces: bool = False, row_increment: int = 1, track: bool = True) -> None:
    """Replay a solved case in Exudyn's SolutionViewer (:func:`pig_exudyn.viz.replay.view_case`).

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` holding ``config.json`` and ``solution.sol``.
    show_contact_forces : bool
        Draw the tips' elastic contact forces.
    row_increment : int
        Show every n-th stored row.
    track : bool
        Camera follows the PIG.

    Raises
    ------
    ConfigError
        No display, or missing or unreadable files.
    """
    from pig_exudyn.viz.replay import view_case as replay

    replay(
        case_dir,
        build=replay_system,
        show_contact_forces=show_contact_forces,
        row_increment=row_increment,
        track=track,
    )


def animate_case(case_dir: Path, out: Path | None, options: AnimationOptions) -> AnimationResult:
    """Render a solved case's weld passage headless and encode it (:func:`pig_exudyn.viz.weld_animation.animate_case`).

    The case's system is rebuilt with :func:`replay_system`.

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` holding ``config.json`` and ``solution.sol`` (its time series optional).
    out : Path or None
        The .gif or .mp4 file, matching ``options.fmt``; None: ``<case_dir>/animation.<fmt>``.
    options : AnimationOptions
        Time window, slow motion, frame rate, format, view, renderer, disc, exaggeration and size.

    Returns
    -------
    AnimationResult
        The file, the number of frames, the renderer used, the first and last frame time [s], the
        slow-motion factor and frame rate.

    Raises
    ------
    ConfigError
        Bad options or a case folder without a solution.
    """
    from pig_exudyn.viz.weld_animation import animate_case as animate

    return animate(case_dir, out, options, build=replay_system)


def case_event_time(case_dir: Path, event: str) -> float:
    """Time [s] of ``event`` of a solved case, from its entry in the study's ``summary.json``.

    Nothing is rebuilt (:func:`pig_exudyn.viz.frames.event_time`).

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE``.
    event : str
        ``front-touch``, ``rear-touch`` (a disc's first touch of the bead), ``front-peak`` or
        ``rear-peak`` (its peak bead force).

    Returns
    -------
    float
        The time [s].

    Raises
    ------
    ConfigError
        An unknown event, no summary entry, or a disc that never touched the bead.
    """
    from pig_exudyn.viz.frames import event_time
    from pig_exudyn.viz.replay import summary_entry

    return event_time(summary_entry(Path(case_dir)), event)


def render_still(case_dir: Path, t: float, out: Path | None, options: AnimationOptions) -> Path:
    """One PNG of a solved case at simulated time ``t`` [s] (:func:`pig_exudyn.viz.weld_animation.render_still`).

    The case's system is rebuilt with :func:`replay_system`.

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` holding ``config.json`` and ``solution.sol`` (its time series optional).
    t : float
        Simulated time of the frame [s], within the stored solution.
    out : Path or None
        The .png file; None: ``<case_dir>/still_<t in ms>ms.png``.
    options : AnimationOptions
        View, disc, exaggeration, size and the event the trace is centred on (matplotlib renderer;
        ``renderer="exudyn"`` is refused).

    Returns
    -------
    Path
        The PNG written.

    Raises
    ------
    ConfigError
        Bad options or a case folder without a solution.
    """
    from pig_exudyn.viz.weld_animation import render_still as still

    return still(case_dir, t, out, options, build=replay_system)


def view_modes(cfg: PigConfig, name: str, *, amplitude: float = 1e-3, environ: Mapping[str, str] | None = None) -> None:
    """Open Exudyn's interactive ``AnimateModes`` on the modes of one case.

    The display is checked before the modes are computed (Exudyn aborts the process when it opens a
    window headless).

    Parameters
    ----------
    cfg : PigConfig
        The case.
    name : str
        Case name, in the window's title.
    amplitude : float
        [m] largest displacement of a drawn point at scale 1 in the dialog.
    environ : mapping, optional
        Environment whose display is checked (default ``os.environ``), see
        :func:`pig_exudyn.viz.mode_animation.check_mode_viewer`.

    Raises
    ------
    ConfigError
        No usable display.
    SimulationError
        The equilibrium or the eigen-solution failed.
    """
    from pig_exudyn.viz.mode_animation import view_modes as show
    from pig_exudyn.workflows.modes import compute_mode_shapes

    check_mode_viewer(environ)
    from pig_exudyn.workflows.mode_animation import drawable

    show(drawable(compute_mode_shapes(cfg, name)), amplitude=amplitude)
