"""Where the drawn points of a replayed case are at a time, and which times are drawn.

Pure geometry of frames, shared by the weld-passage and the mode animations: the time window of a
disc's weld passage and the frame times; the tracked points (body outline, hub plates, blocks/
hinges, rod tips; for a ring disc its contact points along the rim and their virtual hinges) of a
:class:`pig_exudyn.viz.replay.ReplayCase`, their global positions for any coordinates (read
through Exudyn's visualization state, the rim from the ring nodes' coordinates), their split into a
:class:`FrameGeometry`, and the exaggeration of radial deviations from the steady sliding state;
and the coordinates of one cycle ``q0 + A sin(2 pi k / K) phi`` of a mode shape, normalised by the
drawn points. A PIG may carry a disc of either model in either place (``disc.<front|rear>.model``).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.errors import ConfigError, SimulationError
from pig_exudyn.results.modal import ModeShapes
from pig_exudyn.viz.replay import ReplayCase

log = logging.getLogger("pig_exudyn")

#: the discs, in the order of the drive law's pulse windows
DISCS = ("front", "rear")

#: extra time around the predicted weld window, as a fraction of its length, and at least [s]
WINDOW_WIDEN_FRACTION = 0.75
WINDOW_WIDEN_MIN_S = 0.002


# ---------------------------------------------------------------- time window and frame times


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


def _widened(case: ReplayCase, disc: str) -> tuple[float, float]:
    """The disc's predicted weld window [s], widened by :data:`WINDOW_WIDEN_FRACTION` (not clipped)."""
    start, end = weld_window(case, disc)
    widen = max(WINDOW_WIDEN_FRACTION * (end - start), WINDOW_WIDEN_MIN_S)
    return start - widen, end + widen


def default_time_window(case: ReplayCase, disc: str = "front") -> tuple[float, float]:
    """The disc's weld window widened a little, clipped to the stored times [s].

    If the stored run ends before the disc reaches the weld, the whole stored run is returned.
    """
    start, _ = weld_window(case, disc)
    first, last = float(case.times[0]), float(case.times[-1])
    lo, hi = _widened(case, disc)
    lo, hi = max(lo, first), min(hi, last)
    if hi <= lo:
        log.info(
            "the %s disc reaches the weld at %.4f s, after the stored run (%.4f s); animating all of it",
            disc,
            start,
            last,
        )
        return first, last
    return lo, hi


#: the events a still or a clip can be centred on (``animate --at``): name -> (disc, summary key of its time)
EVENTS: dict[str, tuple[str, str]] = {
    "front-touch": ("front", "front_disc_bead_first_touch_s"),
    "rear-touch": ("rear", "rear_disc_bead_first_touch_s"),
    "front-peak": ("front", "front_disc_bead_peak_force_time_s"),
    "rear-peak": ("rear", "rear_disc_bead_peak_force_time_s"),
}


def event_time(summary: Mapping[str, Any] | None, event: str) -> float:
    """Time [s] of ``event`` (a key of :data:`EVENTS`) in a case's summary entry.

    A disc's first touch of the bead and its peak bead force, as the run found them at step
    resolution in the case's own series (``<disc>_disc_bead_first_touch_s``,
    ``<disc>_disc_bead_peak_force_time_s`` of ``summary.json``).

    Parameters
    ----------
    summary : mapping or None
        The case's entry of ``summary.json`` (:attr:`pig_exudyn.viz.replay.ReplayCase.summary`).
    event : str
        ``front-touch``, ``rear-touch``, ``front-peak`` or ``rear-peak``.

    Returns
    -------
    float
        The time [s].

    Raises
    ------
    ConfigError
        (key ``--at``) an unknown event, no summary entry, a disc that never touched the bead, or a
        summary written before first-touch times.
    """
    if event not in EVENTS:
        raise ConfigError(f"{event!r} is not an event; choose one of {', '.join(EVENTS)}", key="--at")
    disc, key = EVENTS[event]
    if not summary:
        raise ConfigError("the case has no entry in its study's summary.json to find the event in", key="--at")
    value = summary.get(key)
    if value is not None:
        return float(value)
    if summary.get(f"{disc}_disc_bead_peak_force_time_s") is None:
        raise ConfigError(f"the {disc} disc never touched the bead in this run", key="--at")
    raise ConfigError(
        f"the case's summary.json has no {key} (written before it): rerun the case, or give --from/--to or --frame T",
        key="--at",
    )


def event_window(case: ReplayCase, event: str) -> tuple[float, float]:
    """A time window [s] centred on ``event`` (:func:`event_time`), clipped to the stored times.

    As long as the event's disc's default window (:func:`default_time_window`, before clipping).
    """
    t = event_time(case.summary, event)
    lo, hi = _widened(case, EVENTS[event][0])
    half = 0.5 * (hi - lo)
    first, last = float(case.times[0]), float(case.times[-1])
    return max(t - half, first), min(t + half, last)


def frame_times(t_start: float, t_end: float, fps: float, slowmo: float) -> np.ndarray:
    """Simulated times [s] of the frames: ``fps * slowmo`` per simulated second from ``t_start``.

    The last frame is the last one not after ``t_end``; there are always at least two frames.
    """
    step = 1.0 / (fps * slowmo)
    n = max(2, int(math.floor((t_end - t_start) / step + 1e-9)) + 1)
    return t_start + step * np.arange(n)


# ---------------------------------------------------------------- geometry of one frame


@dataclass(frozen=True)
class FrameGeometry:
    """Global positions [m] (x, y, z) of the drawn points at one time, true scale.

    The segments are those of ``PigSystem.segments`` (both segment discs), the rims those of
    ``PigSystem.rings`` (the ring discs), in their order.
    """

    time: float  #: [s]
    body_outline: np.ndarray  #: (5, 3) closed side-view outline of the body (x-z plane)
    hubs: np.ndarray  #: (2, 2, 3) front and rear hub plate, bottom and top end
    hinges: np.ndarray  #: (n_segments, 3) block/hinge points
    tips: np.ndarray  #: (n_segments, 3) tip sphere centres
    body_x: float  #: [m] axial position of the geometric centre
    rims: tuple[np.ndarray, ...] = ()  #: per ring disc (M, 3): its contact point centres, point k at 2 pi k / M
    rim_hinges: tuple[np.ndarray, ...] = ()  #: per ring disc (M, 3): the points' virtual hinges (:func:`rim_hinges`)


def tracked_points(case: ReplayCase) -> tuple[list[tuple[int, list[float]]], int]:
    """(body index, local position [m]) of every drawn body point; and the number of points of the PIG body.

    Order: the body outline (5 points, closed), the front and rear hub plates (bottom, top), the
    geometric centre of the body; then every segment's block (hinge), then every segment's rod tip.
    The drawn points of the ring discs follow these (:func:`point_positions`); they are not points
    of rigid bodies.
    """
    cfg = case.config
    b, d = cfg.body, cfg.disc
    c = -b.com_offset
    half_l, half_h = 0.5 * b.length, 0.8 * cfg.hinge_radius
    body_pts = [
        [c - half_l, 0.0, -half_h],
        [c + half_l, 0.0, -half_h],
        [c + half_l, 0.0, half_h],
        [c - half_l, 0.0, half_h],
        [c - half_l, 0.0, -half_h],
    ]
    for x_plane in (d.front_position, d.rear_position):
        body_pts += [[c + x_plane, 0.0, -cfg.hinge_radius], [c + x_plane, 0.0, cfg.hinge_radius]]
    body_pts.append([c, 0.0, 0.0])
    points = [(case.system.body, p) for p in body_pts]
    tip = [0.0, 0.5 * d.rod_length, 0.0]
    points += [(seg.block, [0.0, 0.0, 0.0]) for seg in case.system.segments]
    points += [(seg.rod, tip) for seg in case.system.segments]
    return points, len(body_pts)


def n_drawn_points(case: ReplayCase) -> int:
    """Number of rows of :func:`point_positions`: the body points, then two per rim point of every ring disc."""
    return len(tracked_points(case)[0]) + sum(2 * ring.mesh.n_points for ring in case.system.rings)


def rim_section_points(n_points: int) -> list[int]:
    """Indices of a rim's points in the side view's section plane y = 0: the top one (0) and the bottom one."""
    return sorted({0, int(round(0.5 * n_points)) % n_points})


def rim_points(case: ReplayCase, ring, q: np.ndarray) -> np.ndarray:
    """Global contact point centres (M, 3) [m] along the rim of ``ring`` for ODE2 coordinates ``q``.

    The ring nodes' positions and slopes (reference plus their coordinates in ``q``) through the
    cable's Hermite shape functions (:meth:`pig_exudyn.model.ancf.RingMesh.points`): the
    points its contact law acts on, exactly. ``ring`` is one of ``case.system.rings`` (an
    ``AncfRing`` handle of the built system).
    """
    mbs = case.system.mbs
    first = np.array([mbs.GetNodeODE2Index(node) for node in ring.nodes])
    nodes = ring.mesh.reference + np.asarray(q, dtype=float)[first[:, None] + np.arange(6)]
    return ring.mesh.points(nodes)


def rim_hinges(ring, points: np.ndarray, body_position: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """Virtual rod hinges (M, 3) [m] of the rim points ``points`` (M, 3), for the body's pose.

    Each rim point hangs on the body like a segment's rod tip (:class:`pig_exudyn.model.ancf.RingElement`):
    a rod of length l leaning by ``alpha = asin(u_a / l)`` for the point's axial displacement u_a
    from its anchor in the body frame. Its hinge lies l behind the point along the leaning rod,
    ``p - A (u_a e_x + l cos(alpha) e_r)``, so that hinge to point reads as a segment's rod.

    Parameters
    ----------
    ring : AncfRing
        One of ``PigSystem.rings`` (its element's anchors and radial directions, its suspension's lever).
    points : numpy.ndarray
        (M, 3) [m] the ring's contact point centres.
    body_position : numpy.ndarray
        (3,) global position of the body node [m].
    rotation : numpy.ndarray
        (3, 3) rotation matrix A of the body (body frame to global).
    """
    element, lever = ring.element, ring.suspension.lever
    local = (points - body_position) @ rotation  # A^T (p - x_b)
    u_axial = local[:, 0] - element.anchors[:, 0]
    sin_lean = np.clip(u_axial / lever, -0.95, 0.95)  # as the suspension's kernel
    rod = lever * (sin_lean[:, None] * np.array([1.0, 0.0, 0.0]) + np.sqrt(1.0 - sin_lean**2)[:, None] * element.radial)
    return points - rod @ rotation.T


def point_positions(case: ReplayCase, q: np.ndarray, t: float) -> np.ndarray:
    """Global positions (n_points, 3) [m] of the drawn points for coordinates ``q``.

    The rows of :func:`tracked_points`, then per ring disc (``PigSystem.rings`` order) its rim's
    virtual hinges and its contact points (M each).
    """
    import exudyn as exu

    case.set_state(q, t)
    mbs = case.system.mbs
    visual = exu.ConfigurationType.Visualization
    position = exu.OutputVariableType.Position
    points, _ = tracked_points(case)
    rows = [
        np.array(
            [
                mbs.GetObjectOutputBody(body, position, localPosition=local, configuration=visual)
                for body, local in points
            ]
        )
    ]
    if case.system.rings:
        node = case.system.body_node
        body_position = np.asarray(mbs.GetNodeOutput(node, position, configuration=visual))
        rotation = np.asarray(
            mbs.GetNodeOutput(node, exu.OutputVariableType.RotationMatrix, configuration=visual)
        ).reshape(3, 3)
        for ring in case.system.rings:
            rim = rim_points(case, ring, q)
            rows += [rim_hinges(ring, rim, body_position, rotation), rim]
    return np.concatenate(rows)


def geometry_from_points(case: ReplayCase, points: np.ndarray, t: float) -> FrameGeometry:
    """The :class:`FrameGeometry` of ``points`` (n_points, 3) [m], ordered as :func:`point_positions`."""
    _, n_body = tracked_points(case)
    n_seg = len(case.system.segments)
    body, segs = points[:n_body], points[n_body : n_body + 2 * n_seg]
    rims, hinges, start = [], [], n_body + 2 * n_seg
    for ring in case.system.rings:
        m = ring.mesh.n_points
        hinges.append(points[start : start + m])
        rims.append(points[start + m : start + 2 * m])
        start += 2 * m
    return FrameGeometry(
        time=t,
        body_outline=body[:5],
        hubs=body[5:9].reshape(2, 2, 3),
        hinges=segs[:n_seg],
        tips=segs[n_seg:],
        body_x=float(body[9, 0]),
        rims=tuple(rims),
        rim_hinges=tuple(hinges),
    )


def exaggerate(case: ReplayCase, points: np.ndarray, nominal: np.ndarray, exaggeration: float) -> np.ndarray:
    """Points with their radial (y, z) deviations from the steady sliding state scaled up.

    Each point is drawn at ``p_nom + diag(1, E, E) (p - p_nom)``, where ``p_nom`` is the point in
    the steady sliding state (``nominal``: the first stored row) moved axially with the body.
    """
    _, n_body = tracked_points(case)
    centre = n_body - 1  # the geometric centre of the body
    shifted = nominal + np.array([points[centre, 0] - nominal[centre, 0], 0.0, 0.0])
    return shifted + (points - shifted) * np.array([1.0, exaggeration, exaggeration])


def frame_geometry(
    case: ReplayCase, t: float, exaggeration: float = 1.0, nominal: np.ndarray | None = None
) -> FrameGeometry:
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
    return geometry_from_points(case, points, t)


# ---------------------------------------------------------------- one cycle of a mode shape


def mode_replay(shapes: ModeShapes, rows: np.ndarray) -> ReplayCase:
    """A :class:`ReplayCase` whose 'solution' rows are ``rows`` (k, q) at times 0, 1, 2, ...

    It lets the weld-animation renderer draw the frames of a mode: row 0 is its nominal
    (undeformed) state, the equilibrium when ``rows`` starts there.
    """
    rows = drawn_rows(shapes, rows)
    data = np.column_stack([np.arange(rows.shape[0], dtype=float), rows])
    solution = {"data": data, "columnsExported": [rows.shape[1], 0, 0], "nRows": rows.shape[0]}
    system = shapes.drawn if shapes.drawn is not None else shapes.system
    return ReplayCase(Path(shapes.name), shapes.name, shapes.config, system, solution, None)


def drawn_rows(shapes: ModeShapes, rows: np.ndarray) -> np.ndarray:
    """Coordinate rows (k, n) of the modes' system as the drawn system's (its ``view``, if it has one)."""
    rows = np.atleast_2d(rows)
    return shapes.view(rows) if shapes.view is not None else rows


def point_displacements(shapes: ModeShapes, vector: np.ndarray) -> np.ndarray:
    """Linearised displacements (n_points, 3) [m per unit of ``vector``] of the drawn points.

    Central differences of the drawn points' positions (:func:`point_positions`)
    along ``vector``, with a step that moves no coordinate more than 1e-6.
    """
    case = mode_replay(shapes, shapes.q0)
    scale = float(np.max(np.abs(vector)))
    if scale == 0.0:
        return np.zeros((n_drawn_points(case), 3))
    eps = 1e-6 / scale
    plus = point_positions(case, drawn_rows(shapes, shapes.q0 + eps * vector)[0], 0.0)
    minus = point_positions(case, drawn_rows(shapes, shapes.q0 - eps * vector)[0], 0.0)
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

    The points are those of :func:`tracked_points`, in its order.
    """
    case = mode_replay(shapes, mode_coordinates(shapes, order, amplitude, frames))
    return np.array([point_positions(case, case.coordinates_at(float(k)), float(k)) for k in range(frames)])
