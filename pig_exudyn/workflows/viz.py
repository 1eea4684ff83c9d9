"""The pictures the command line asks for: replaying, animating and viewing solved cases and modes.

These are the public entries of ``pig-exudyn view``, ``animate`` and ``animate-modes --interactive``;
the drawing is :mod:`pig_exudyn.viz`, the modes :mod:`pig_exudyn.workflows.modes`. The command line
calls this module, never :mod:`pig_exudyn.viz` itself.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from pig_exudyn.config.records import PigConfig
from pig_exudyn.results.formatting import format_frequency
from pig_exudyn.viz.mode_animation import ModeAnimationOptions, check_mode_viewer
from pig_exudyn.viz.weld_animation import AnimationOptions, AnimationResult

__all__ = [
    "AnimationOptions",
    "ModeAnimationOptions",
    "animate_case",
    "format_frequency",
    "render_still",
    "view_case",
    "view_modes",
]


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

    replay(case_dir, show_contact_forces=show_contact_forces, row_increment=row_increment, track=track)


def animate_case(case_dir: Path, out: Path | None, options: AnimationOptions) -> AnimationResult:
    """Render a solved case's weld passage headless and encode it (:func:`pig_exudyn.viz.weld_animation.animate_case`).

    Raises
    ------
    ConfigError
        Bad options or a case folder without a solution.
    """
    from pig_exudyn.viz.weld_animation import animate_case as animate

    return animate(case_dir, out, options)


def render_still(case_dir: Path, t: float, out: Path | None, options: AnimationOptions) -> Path:
    """One PNG of a solved case at simulated time ``t`` [s] (:func:`pig_exudyn.viz.weld_animation.render_still`).

    Raises
    ------
    ConfigError
        Bad options or a case folder without a solution.
    """
    from pig_exudyn.viz.weld_animation import render_still as still

    return still(case_dir, t, out, options)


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
    show(compute_mode_shapes(cfg, name), amplitude=amplitude)
