"""Replay a solved case: rebuild its system from ``config.json``, load ``solution.sol``, view it.

A result folder of a case (see :mod:`pig_exudyn.workflows.study`) holds the resolved SI configuration and,
with ``--solution``, an Exudyn binary solution file of the position coordinates. :func:`load_case`
rebuilds the identical system (the same builder, then the same steady-state preload solve) and
refuses a file that does not fit it: another coordinate count, or other initial coordinates (a file
from another package version, or an edited config.json). :func:`view_case` opens Exudyn's
``SolutionViewer`` on it with the PIG drawn (see :func:`add_graphics`), but only after
:func:`display_problem` has found a usable X display: Exudyn aborts the whole process when it is
asked to open a window without one.
"""
from __future__ import annotations

import json
import logging
import math
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from pig_exudyn.config.specs import PARAMETER_SPECS, PigConfig, load_parameter_set, resolve_config
from pig_exudyn.errors import ConfigError

log = logging.getLogger("pig_exudyn")

CONFIG_FILE = "config.json"
SOLUTION_FILE = "solution.sol"   # same name as runner.SOLUTION_FILE (runner imports exudyn at import)
SUMMARY_FILE = "summary.json"    # in the study folder, one level up

#: largest difference [m or rad] between the file's first row and the rebuilt preloaded state
INITIAL_STATE_TOLERANCE = 1e-9

NO_DISPLAY_HINT = ("run it on a desktop session, with X forwarding (ssh -X), or under a virtual display "
                   "(xvfb-run -a pig-exudyn view ...), or export a video with 'pig-exudyn animate'")

# Colours (RGBA) of the drawn PIG
PIPE_COLOR = [0.7, 0.72, 0.75, 1.0]
BEAD_COLOR = [0.85, 0.45, 0.1, 1.0]
BODY_COLOR = [0.2, 0.4, 0.8, 1.0]
HUB_COLOR = [0.3, 0.5, 0.85, 1.0]
BLOCK_COLOR = [0.4, 0.4, 0.4, 1.0]
ROD_COLOR = [0.9, 0.75, 0.1, 1.0]
TIP_COLOR = [0.8, 0.15, 0.15, 1.0]
FORCE_COLOR = [0.1, 0.7, 0.2, 1.0]


# ---------------------------------------------------------------- configuration and solution


def config_from_record(record: Mapping[str, Any], *, source: str = CONFIG_FILE) -> PigConfig:
    """Rebuild the configuration of a case from its ``config.json`` record.

    Parameters
    ----------
    record : mapping
        Dotted key -> ``{"value": SI value, "source": text}`` (as written by the runner), or
        dotted key -> SI value.
    source : str
        Name of the record's file, for error messages.

    Returns
    -------
    PigConfig
        The validated configuration; its :meth:`PigConfig.flat` equals the record's values.

    Raises
    ------
    ConfigError
        Keys missing or unknown (a record of another package version), or a value out of range.
    """
    values = {key: (entry["value"] if isinstance(entry, Mapping) else entry) for key, entry in record.items()}
    missing = sorted(set(PARAMETER_SPECS) - set(values))
    unknown = sorted(set(values) - set(PARAMETER_SPECS))
    if missing or unknown:
        parts = ([f"lacks {', '.join(missing)}"] if missing else []) + ([f"has unknown {', '.join(unknown)}"] if unknown else [])
        raise ConfigError(f"{'; '.join(parts)} (written by another pig_exudyn version?)", source=source)
    # any complete parameter set serves as the base: every value is replaced and validated again
    base = resolve_config(load_parameter_set("paper"))
    try:
        return base.replace(**values)
    except ConfigError as exc:
        raise ConfigError(str(exc), source=source) from None


def load_solution(path: Path) -> dict[str, Any]:
    """Read an Exudyn solution file (text or binary) with ``exudyn.utilities.LoadSolutionFile``.

    Raises
    ------
    ConfigError
        Missing, empty or unreadable file.
    """
    from exudyn.utilities import LoadSolutionFile

    path = Path(path)
    if not path.is_file():
        raise ConfigError("no solution file; run the study with --solution (or output.solution_file: true)",
                          source=str(path))
    try:
        solution = LoadSolutionFile(str(path), verbose=False)
    except Exception as exc:  # LoadSolutionFile raises ValueError, IndexError, ... on a bad file
        raise ConfigError(f"not a readable Exudyn solution file ({type(exc).__name__}: {exc})", source=str(path)) from None
    data = np.atleast_2d(np.asarray(solution["data"], dtype=float))
    if solution["nRows"] < 1 or data.shape[0] < 1:
        raise ConfigError("the solution file holds no rows", source=str(path))
    solution["data"] = data
    return solution


def check_solution_fits(system, solution: Mapping[str, Any], *, source: str = SOLUTION_FILE,
                        tolerance: float = INITIAL_STATE_TOLERANCE) -> None:
    """Refuse a solution that was not written by the rebuilt ``system``.

    The file must hold exactly the system's position (ODE2) coordinates, and its first row must be
    the system's preloaded initial state (``find_steady_state`` must have been called).

    Raises
    ------
    ConfigError
        Column count or initial coordinates differ.
    """
    import exudyn as exu

    n_ode2 = system.mbs.systemData.ODE2Size()
    columns = [int(c) for c in solution["columnsExported"]]
    if columns[0] != n_ode2 or solution["data"].shape[1] < 1 + n_ode2:
        raise ConfigError(f"holds {columns[0]} position coordinates but the rebuilt system has {n_ode2}; "
                          "the file was written by another model or package version", source=source)
    initial = np.asarray(system.mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial))
    first = solution["data"][0, 1:1 + n_ode2]
    deviation = float(np.max(np.abs(first - initial))) if n_ode2 else 0.0
    if not deviation <= tolerance:  # also catches NaN
        raise ConfigError(f"its first row differs from the rebuilt preloaded state by {deviation:.3g} (> {tolerance:g}); "
                          "the file does not belong to this config.json or package version", source=source)


@dataclass
class ReplayCase:
    """A rebuilt case and its stored solution, ready to be drawn at any stored time."""

    folder: Path
    name: str
    config: Any                 #: PigConfig of the case
    system: Any                 #: PigSystem rebuilt and preloaded like the solved one
    solution: dict[str, Any]    #: LoadSolutionFile output (``data`` rows: time, coordinates)
    summary: dict[str, Any] | None  #: the case's entry of the study's summary.json, if found

    @property
    def times(self) -> np.ndarray:
        """Stored times [s]."""
        return self.solution["data"][:, 0]

    @property
    def n_coordinates(self) -> int:
        return int(self.solution["columnsExported"][0])

    def coordinates_at(self, t: float) -> np.ndarray:
        """Position coordinates at time ``t`` [s], linearly interpolated between stored rows.

        Rows are ~0.2 ms apart; the rotation parameters change by far less than a degree between
        two rows, so linear interpolation of them is exact to drawing accuracy.
        """
        data, times = self.solution["data"], self.times
        q = data[:, 1:1 + self.n_coordinates]
        if t <= times[0]:
            return q[0].copy()
        if t >= times[-1]:
            return q[-1].copy()
        i = int(np.searchsorted(times, t, side="right")) - 1
        span = times[i + 1] - times[i]
        w = (t - times[i]) / span if span > 0 else 0.0
        return (1.0 - w) * q[i] + w * q[i + 1]

    def set_state(self, q: np.ndarray, t: float) -> None:
        """Put coordinates ``q`` into the system's visualization state (read by the drawing code)."""
        import exudyn as exu

        data = self.system.mbs.systemData
        data.SetODE2Coordinates(list(q), configuration=exu.ConfigurationType.Visualization)
        data.SetTime(float(t), configurationType=exu.ConfigurationType.Visualization)


def load_case(case_dir: Path) -> ReplayCase:
    """Rebuild the system of a solved case and load its solution file.

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` holding ``config.json`` and ``solution.sol``.

    Raises
    ------
    ConfigError
        Missing or unreadable files, or a solution that does not fit the rebuilt system.
    """
    from pig_exudyn.model.builder import build_pig_system
    from pig_exudyn.simulate.run import find_steady_state

    folder = check_case_folder(case_dir)
    config_path = folder / CONFIG_FILE
    try:
        record = json.loads(config_path.read_text())
    except (OSError, ValueError) as exc:
        raise ConfigError(f"cannot read it: {exc}", source=str(config_path)) from None
    cfg = config_from_record(record, source=str(config_path))
    solution = load_solution(folder / SOLUTION_FILE)
    system = build_pig_system(cfg)
    find_steady_state(system)  # the solution starts from this preloaded state; it changes the initial coordinates
    check_solution_fits(system, solution, source=str(folder / SOLUTION_FILE))
    return ReplayCase(folder, folder.name, cfg, system, solution, _summary_entry(folder))


def check_case_folder(case_dir: Path) -> Path:
    """Check that ``case_dir`` holds a case's config.json and solution.sol (cheap; nothing is loaded).

    Raises
    ------
    ConfigError
        Not a case folder (the message lists the cases if it is a study folder), or no solution file.
    """
    folder = Path(case_dir)
    if not (folder / CONFIG_FILE).is_file():
        hint = ""
        if (folder / SUMMARY_FILE).is_file():
            hint = f"; this is a study folder, give one of its cases: {', '.join(_case_names(folder))}"
        raise ConfigError(f"no {CONFIG_FILE} here: not a case folder of a result{hint}", source=str(folder))
    if not (folder / SOLUTION_FILE).is_file():
        raise ConfigError(f"no {SOLUTION_FILE}; run the study with --solution (or output.solution_file: true)",
                          source=str(folder))
    return folder


def _case_names(study_folder: Path) -> list[str]:
    return sorted(p.parent.name for p in study_folder.glob(f"*/{CONFIG_FILE}"))


def _summary_entry(case_folder: Path) -> dict[str, Any] | None:
    path = case_folder.parent / SUMMARY_FILE
    try:
        summary = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    for entry in summary.get("cases", []):
        if entry.get("name") == case_folder.name:
            return entry
    return None


# ---------------------------------------------------------------- display detection

# Run in a child process: opening a display can hang or fail, and must never touch this process.
_X_PROBE = r"""
import ctypes, ctypes.util, sys
name = ctypes.util.find_library("X11") or "libX11.so.6"
try:
    x11 = ctypes.CDLL(name)
except OSError:
    sys.exit(3)
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
x11.XQueryExtension.argtypes = [ctypes.c_void_p, ctypes.c_char_p] + [ctypes.POINTER(ctypes.c_int)] * 3
x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
display = x11.XOpenDisplay(None)
if not display:
    sys.exit(4)
a, b, c = ctypes.c_int(), ctypes.c_int(), ctypes.c_int()
has_glx = x11.XQueryExtension(display, b"GLX", ctypes.byref(a), ctypes.byref(b), ctypes.byref(c))
x11.XCloseDisplay(display)
sys.exit(0 if has_glx else 5)
"""

_X_PROBE_REASONS = {3: "libX11 is not installed", 4: "cannot connect to the X display {display!r}",
                    5: "the X display {display!r} has no OpenGL (GLX)"}


def display_problem(environ: Mapping[str, str] | None = None, timeout: float = 10.0) -> str | None:
    """Why an Exudyn render window cannot be opened here, or None if it can.

    Exudyn's renderer (GLFW, X11) aborts the process without a display, so this checks first, in a
    child process: ``DISPLAY`` is set, an X connection opens and the server offers GLX.

    Parameters
    ----------
    environ : mapping, optional
        Environment to check (default ``os.environ``).
    timeout : float
        [s] allowed for the connection probe.
    """
    env = dict(os.environ if environ is None else environ)
    if sys.platform.startswith("win") or sys.platform == "darwin":
        return None  # native windowing, no X server needed
    display = env.get("DISPLAY", "")
    if not display:
        if env.get("WAYLAND_DISPLAY"):
            return "WAYLAND_DISPLAY is set but DISPLAY is not; Exudyn's renderer needs X (XWayland)"
        return "no display (DISPLAY is not set)"
    try:
        probe = subprocess.run([sys.executable, "-c", _X_PROBE], env=env, timeout=timeout,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return f"the X display {display!r} did not answer within {timeout:g} s"
    if probe.returncode == 0:
        return None
    reason = _X_PROBE_REASONS.get(probe.returncode, "the X display check failed (exit {code})")
    return reason.format(display=display, code=probe.returncode)


# ---------------------------------------------------------------- Exudyn graphics


def revolved_surface(xs: np.ndarray, radii: np.ndarray, phi_range: tuple[float, float], n_phi: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """Triangle mesh of the surface ``rho = radii(x)`` about the x axis over an angle range.

    Angles as in the model (0 = +z, pi/2 = +y). Triangles face the axis (an inner pipe surface).

    Returns
    -------
    points : ndarray (n, 3) [m]; triangles : ndarray (m, 3) of point indices
    """
    phis = np.linspace(phi_range[0], phi_range[1], n_phi + 1)
    x = np.repeat(np.asarray(xs, dtype=float), phis.size)
    rho = np.repeat(np.asarray(radii, dtype=float), phis.size)
    phi = np.tile(phis, len(xs))
    points = np.column_stack([x, rho * np.sin(phi), rho * np.cos(phi)])
    m = phis.size
    triangles = []
    for i in range(len(xs) - 1):
        for j in range(n_phi):
            a, b, c, d = i * m + j, i * m + j + 1, (i + 1) * m + j, (i + 1) * m + j + 1
            triangles += [[a, c, b], [b, c, d]]
    return points, np.array(triangles, dtype=int)


def bead_height_at(cfg: PigConfig, x: float | np.ndarray) -> np.ndarray | float:
    """Height [m] of the bead above the wall at axial position ``x`` [m] (circular arc of radius R_w)."""
    w = cfg.weld
    if w.height <= 0.0:
        return np.zeros_like(np.asarray(x, dtype=float)) if np.ndim(x) else 0.0
    rw = w.equivalent_radius
    dx = np.asarray(x, dtype=float) - w.position
    inside = np.abs(dx) < 0.5 * w.length
    height = np.where(inside, np.sqrt(np.maximum(rw * rw - dx * dx, 0.0)) - (rw - w.height), 0.0)
    return np.maximum(height, 0.0) if np.ndim(x) else float(max(height, 0.0))


def add_graphics(system, pipe_range: tuple[float, float], *, show_contact_forces: bool = False,
                 force_scale: float = 5e-4) -> None:
    """Give the bodies of a built system their drawn shapes (visualization only, no effect on results).

    Parameters
    ----------
    system : PigSystem
        A built system (:func:`pig_exudyn.model.builder.build_pig_system`).
    pipe_range : (float, float)
        [m] axial extent of the drawn pipe.
    show_contact_forces : bool
        Draw the elastic part of each tip's contact force as an arrow (the solution file holds no
        velocities, so damping and friction are not shown).
    force_scale : float
        [m/N] arrow length per newton.
    """
    import exudyn.graphics as gr

    cfg, mbs, d = system.config, system.mbs, system.config.disc
    ground = _ground_object(mbs)
    mbs.SetObjectParameter(ground, "VgraphicsData", pipe_graphics(cfg, pipe_range))
    if show_contact_forces:
        mbs.SetObjectParameter(ground, "VgraphicsDataUserFunction", _contact_force_graphics(system, force_scale))

    b = cfg.body
    centre = -b.com_offset  # geometric centre in the body frame (node at the centre of mass)
    body_graphics = [gr.Cylinder(pAxis=[centre - 0.5 * b.length, 0.0, 0.0], vAxis=[b.length, 0.0, 0.0],
                                 radius=0.8 * cfg.hinge_radius, color=BODY_COLOR, nTiles=32)]
    for x_plane in (d.front_position, d.rear_position):
        body_graphics.append(gr.Cylinder(pAxis=[centre + x_plane - 0.5 * d.rod_thickness, 0.0, 0.0],
                                         vAxis=[d.rod_thickness, 0.0, 0.0], radius=cfg.hinge_radius,
                                         color=HUB_COLOR, nTiles=32))
    mbs.SetObjectParameter(system.body, "VgraphicsData", body_graphics)
    side = d.rod_thickness * 1.5
    half = 0.5 * d.rod_length
    for seg in system.segments:
        mbs.SetObjectParameter(seg.block, "VgraphicsData",
                               [gr.Brick(centerPoint=[0.0, -0.5 * side, 0.0], size=[side, side, side], color=BLOCK_COLOR)])
        mbs.SetObjectParameter(seg.rod, "VgraphicsData", [
            gr.Cylinder(pAxis=[0.0, -half, 0.0], vAxis=[0.0, 2.0 * half, 0.0], radius=0.5 * d.rod_thickness,
                        color=ROD_COLOR, nTiles=12),
            # the tip sphere drawn as a short cylinder about the tangential axis (local z): Exudyn's
            # sphere primitives were drawn only in part under Mesa/Xvfb
            gr.Cylinder(pAxis=[0.0, half, -0.75 * d.rod_thickness], vAxis=[0.0, 0.0, 1.5 * d.rod_thickness],
                        radius=cfg.contact.tip_radius, color=TIP_COLOR, nTiles=16)])


def pipe_graphics(cfg: PigConfig, pipe_range: tuple[float, float]) -> list[dict]:
    """The pipe's inner wall with the bead: the far half (+y) opaque, the near half (-y) transparent.

    The camera looks from -y, so the PIG is seen through the near half against the far one.
    """
    import exudyn.graphics as gr

    w, r = cfg.weld, cfg.pipe.radius
    x0, x1 = pipe_range
    parts = [(np.array([x0, x1]), PIPE_COLOR)]
    if w.height > 0.0 and x0 < w.position - 0.5 * w.length and w.position + 0.5 * w.length < x1:
        xb = np.linspace(w.position - 0.5 * w.length, w.position + 0.5 * w.length, 13)
        parts = [(np.array([x0, xb[0]]), PIPE_COLOR), (xb, BEAD_COLOR), (np.array([xb[-1], x1]), PIPE_COLOR)]
    graphics = []
    for xs, color in parts:
        radii = r - bead_height_at(cfg, xs)
        for phi_range, alpha in (((0.0, math.pi), 1.0), ((math.pi, 2.0 * math.pi), 0.18)):
            points, triangles = revolved_surface(xs, radii, phi_range)
            graphics.append(gr.FromPointsAndTrigs(points.tolist(), triangles.tolist(), color=color[:3] + [alpha]))
    return graphics


def _ground_object(mbs) -> int:
    """Index of the system's ground body (the builder does not hand it out)."""
    for i in range(mbs.systemData.NumberOfObjects()):
        if mbs.GetObject(i)["objectType"] == "Ground":
            return i
    raise ConfigError("the rebuilt system has no ground object to draw the pipe on")


def _contact_force_graphics(system, scale: float):
    """graphicsDataUserFunction drawing each tip's elastic contact force at the visualization state."""
    import exudyn as exu
    import exudyn.graphics as gr

    visual = exu.ConfigurationType.Visualization
    tip = [0.0, 0.5 * system.config.disc.rod_length, 0.0]

    def draw(mbs, item_number):
        arrows = []
        for seg in system.segments:
            p = mbs.GetObjectOutputBody(seg.rod, exu.OutputVariableType.Position, localPosition=tip, configuration=visual)
            force = np.asarray(seg.contact_law.evaluate(p[0], p[1], p[2], 0.0, 0.0, 0.0).force)
            if np.linalg.norm(force) * scale > 1e-4:
                arrows.append(gr.Arrow(pAxis=list(p), vAxis=list(force * scale), radius=0.0008, color=FORCE_COLOR))
        return arrows

    return draw


def body_marker(system) -> int:
    """A marker on the PIG body for the camera to track (the builder's centre-of-mass marker)."""
    mbs = system.mbs
    for i in range(mbs.systemData.NumberOfMarkers()):
        marker = mbs.GetMarker(i)
        if int(marker.get("bodyNumber", -1)) == int(system.body) and marker["markerType"] in ("BodyMass", "BodyRigid", "BodyPosition"):
            return i
    raise ConfigError("the rebuilt system has no marker on the PIG body for the camera to follow")


def configure_visualization(system_container, system, *, window_size: tuple[int, int] = (1280, 720),
                            track: bool = True, zoom: float = 0.2, tilt_deg: float = 20.0,
                            center: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> None:
    """Exudyn visualization settings for the PIG: bodies only, side view from slightly above.

    Parameters
    ----------
    track : bool
        The camera follows the PIG body axially.
    zoom : float
        [m] half the height of the visible scene.
    tilt_deg : float
        [deg] the camera looks from -y, this much from above.
    center : (float, float, float)
        [m] global point at the centre of the view (without tracking).
    """
    from exudyn.rigidBodyUtilities import RotationMatrixX

    vs = system_container.visualizationSettings
    vs.general.autoFitScene = False
    vs.view0.scene.drawCoordinateSystem = 0
    vs.general.showSolverInformation = False
    vs.general.showSolutionInformation = True
    vs.openGL.advanced.lightModelTwoSide = True
    vs.view0.window.showComputationInfo = False
    vs.view0.window.globalFontSize = 14
    vs.general.useGradientBackground = True
    vs.view0.window.renderWindowSize = list(window_size)
    vs.nodes.show = False
    vs.markers.show = False
    vs.connectors.show = False
    vs.loads.show = False
    vs.sensors.show = False
    vs.bodies.show = True
    vs.openGL.multiSampling = 4
    vs.openGL.lineWidth = 2
    vs.view0.scene.facesTransparent = False
    vs.openGL.advanced.depthSorting = True  # the transparent pipe
    vs.openGL.advanced.initialZoom = zoom
    vs.openGL.advanced.initialMaxSceneSize = 1.0
    # look from -y at the x-z plane (x to the right, z up), tilted down into the pipe
    rotation = RotationMatrixX(-0.5 * math.pi + math.radians(tilt_deg))
    vs.openGL.advanced.initialModelRotation = rotation.tolist()
    view_center = rotation @ np.asarray(center, dtype=float)  # the renderer's centre point is in view axes
    vs.openGL.advanced.initialCenterPoint = [float(view_center[0]), float(view_center[1]), 0.0]
    if track:
        vs.view0.camera.trackMarker = body_marker(system)
        vs.view0.camera.trackMarkerPosition = [1.0, 0.0, 0.0]   # follow the axial motion only
        vs.view0.camera.trackMarkerOrientation = [0.0, 0.0, 0.0]


def pipe_extent(case: ReplayCase, margin: float = 0.25) -> tuple[float, float]:
    """Axial range [m] of the pipe to draw: where the PIG goes, plus ``margin``, and the weld."""
    x = case.solution["data"][:, 1]  # body node axial displacement
    x0 = case.config.body.com_offset
    lo = min(float(np.min(x)) + x0, case.config.weld.position) - margin
    hi = max(float(np.max(x)) + x0, case.config.weld.position) + margin
    return lo, hi


# ---------------------------------------------------------------- the viewer


def view_case(case_dir: Path, *, show_contact_forces: bool = False, row_increment: int = 1,
              track: bool = True, environ: Mapping[str, str] | None = None) -> None:
    """Open Exudyn's SolutionViewer on a solved case.

    Parameters
    ----------
    case_dir : Path
        ``RESULT_DIR/CASE`` with config.json and solution.sol.
    show_contact_forces : bool
        Draw the tips' elastic contact forces.
    row_increment : int
        Show every n-th stored row.
    track : bool
        Camera follows the PIG.

    Raises
    ------
    ConfigError
        No usable display (checked before anything opens), or the case cannot be replayed.
    """
    check_case_folder(case_dir)  # a wrong path is reported before the display
    problem = display_problem(environ)
    if problem:
        raise ConfigError(f"cannot open the viewer: {problem}; {NO_DISPLAY_HINT}")
    if row_increment < 1:
        raise ConfigError(f"{row_increment} is out of range; must be >= 1", key="--every")
    case = load_case(case_dir)
    add_graphics(case.system, pipe_extent(case), show_contact_forces=show_contact_forces)
    sc = case.system.system_container
    configure_visualization(sc, case.system, track=track)
    import exudyn.interactive as interactive

    sc.renderer.Start()
    try:
        interactive.SolutionViewer(case.system.mbs, case.solution, rowIncrement=row_increment,
                                   title=f"pig-exudyn: {case.folder.parent.name}/{case.name}")
    finally:
        sc.renderer.Stop()
