"""Exudyn's own OpenGL renderer for the frames of a replayed case, run in a child process.

:func:`exudyn_frames` starts ``python -m pig_exudyn.viz.exudyn_renderer`` (:func:`render_exudyn_frames` on
the child side, which rebuilds the case's system with the builder it is named): with a usable display the
child uses it, otherwise it runs under ``xvfb-run`` if installed. Exudyn aborts a process that opens a
window without a display, so this never happens in the caller's process; when the child cannot run or fails,
:func:`exudyn_frames` raises :class:`RendererUnavailable` with the reason, and the caller falls back to
matplotlib (``auto``) or refuses (``exudyn``).
"""

from __future__ import annotations

import logging
import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PIL import Image

from pig_exudyn.errors import ConfigError, PigError
from pig_exudyn.viz.display import display_problem
from pig_exudyn.viz.exudyn_graphics import add_graphics, configure_visualization
from pig_exudyn.viz.replay import (
    ReplayCase,
    SystemBuilder,
    builder_reference,
    load_case,
    pipe_extent,
    resolve_builder,
)

if TYPE_CHECKING:  # the options are only read here; weld_animation imports this module
    from pig_exudyn.viz.weld_animation import AnimationOptions

log = logging.getLogger("pig_exudyn")


class RendererUnavailable(PigError):
    """Exudyn's renderer cannot draw here; the message says why (no display, timed out, the child failed)."""


def exudyn_render_command(
    case_dir: Path,
    times_file: Path,
    frame_dir: Path,
    options: AnimationOptions,
    environ: dict[str, str],
    build: SystemBuilder,
) -> list[str] | None:
    """Command that renders the frames with Exudyn in a child process, or None if it cannot run here.

    With a usable display the child uses it; otherwise it runs under ``xvfb-run`` if installed. The
    child rebuilds the case's system with ``build``, named by :func:`pig_exudyn.viz.replay.builder_reference`.
    """
    child = [
        sys.executable,
        "-m",
        "pig_exudyn.viz.exudyn_renderer",
        builder_reference(build),
        str(case_dir),
        str(times_file),
        str(frame_dir),
        options.view,
        options.disc,
        str(options.width),
        str(options.height),
    ]
    if display_problem(environ) is None:
        return child
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        return None
    screen = f"-screen 0 {options.width + 64}x{options.height + 64}x24"
    return [xvfb, "-a", "-s", screen] + child


def render_exudyn_frames(
    case_dir: Path,
    times: np.ndarray,
    frame_dir: Path,
    view: str,
    disc: str,
    size: tuple[int, int],
    *,
    build: SystemBuilder,
) -> None:
    """Child-process side: open Exudyn's renderer and save one PNG per time in ``frame_dir``.

    Must run with a working display (the caller checks): Exudyn aborts the process otherwise.
    ``build`` rebuilds the case's system (:func:`pig_exudyn.viz.replay.load_case`).
    """
    case = load_case(case_dir, build=build)
    cfg = case.config
    add_graphics(case.system, pipe_extent(case), show_contact_forces=True, ring_contact=case.ring_contact_at_rest)
    sc = case.system.system_container
    zoom = view == "zoom"
    center = (cfg.weld.position, 0.0, cfg.pipe.radius - 0.015) if zoom else (0.0, 0.0, 0.0)
    configure_visualization(
        sc,
        case.system,
        window_size=size,
        track=not zoom,
        zoom=0.025 if zoom else 0.17,
        tilt_deg=0.0 if zoom else 20.0,
        center=center,
    )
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


def exudyn_frames(
    case: ReplayCase, times: np.ndarray, options: AnimationOptions, workdir: Path, *, build: SystemBuilder
) -> Iterator[np.ndarray]:
    """Render with Exudyn in a child process.

    Parameters
    ----------
    build : SystemBuilder
        A module-level function rebuilding the case's system; the child finds it by its name.
    times : ndarray
        [s] simulated times of the frames.
    workdir : Path
        Empty scratch folder for the times file and the child's PNG frames.

    Returns
    -------
    iterator of ndarray
        RGB frames (height, width, 3) of the requested size, read lazily from the PNG files.

    Raises
    ------
    RendererUnavailable
        No display and no xvfb-run, the child timed out, or it failed (the reason is the message).
    """
    env = dict(os.environ)
    times_file = workdir / "times.npy"
    np.save(times_file, times)
    frame_dir = workdir / "frames"
    frame_dir.mkdir()
    try:
        command = exudyn_render_command(case.folder, times_file, frame_dir, options, env, build)
    except ConfigError as exc:  # a builder no other process can find
        raise RendererUnavailable(str(exc)) from None
    if command is None:
        raise RendererUnavailable("no display and no xvfb-run")
    try:
        done = subprocess.run(
            command,
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
            timeout=60 + 2.0 * len(times),
            cwd=workdir,
        )
    except subprocess.TimeoutExpired:
        raise RendererUnavailable("the renderer timed out") from None
    files = sorted(frame_dir.glob("frame*.png"))
    if done.returncode != 0 or len(files) != len(times):
        last = (done.stderr or "").strip().splitlines()[-1:] or [f"exit {done.returncode}"]
        raise RendererUnavailable(f"the renderer failed: {last[0][:200]}, {len(files)} of {len(times)} frames")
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


def _child_main(argv: list[str]) -> int:
    """``python -m pig_exudyn.viz.exudyn_renderer BUILDER CASE TIMES.npy FRAME_DIR VIEW DISC WIDTH HEIGHT``.

    ``BUILDER`` is the ``module:name`` of the system builder (:func:`pig_exudyn.viz.replay.builder_reference`).
    """
    builder, case_dir, times_file, frame_dir, view, disc, width, height = argv
    render_exudyn_frames(
        Path(case_dir),
        np.load(times_file),
        Path(frame_dir),
        view,
        disc,
        (int(width), int(height)),
        build=resolve_builder(builder),
    )
    return 0


if __name__ == "__main__":
    sys.exit(_child_main(sys.argv[1:]))
