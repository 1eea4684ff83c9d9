"""Exudyn graphics of the PIG: drawn shapes of a built system and the render settings of its views.

Visualization only; nothing here changes a result. :func:`add_graphics` gives the bodies of a
built system (:func:`pig_exudyn.model.builder.build_pig_system`) their shapes and draws the pipe
with its weld beads (:func:`pipe_graphics`, the near half transparent; each bead of a train a ring of
its own; a bore step's taper a cone between the upstream and the downstream wall), optionally with
the tips' elastic contact forces as arrows (a ring disc's: one per sector, summed over its points,
at the sector's middle point); a ring disc's cables are drawn by Exudyn itself as a tube of the
rim's thickness, coloured like the rods; :func:`configure_visualization` sets up the side view used
by the solution viewer, the mode viewer and the Exudyn frame renderer."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from pig_exudyn.config.records import PigConfig
from pig_exudyn.errors import ConfigError
from pig_exudyn.geometry import BoreStep, WeldBead, sector_weights, weld_beads

# Colours (RGBA) of the drawn PIG
PIPE_COLOR = [0.7, 0.72, 0.75, 1.0]
BEAD_COLOR = [0.85, 0.45, 0.1, 1.0]
BODY_COLOR = [0.2, 0.4, 0.8, 1.0]
HUB_COLOR = [0.3, 0.5, 0.85, 1.0]
BLOCK_COLOR = [0.4, 0.4, 0.4, 1.0]
ROD_COLOR = [0.9, 0.75, 0.1, 1.0]
TIP_COLOR = [0.8, 0.15, 0.15, 1.0]
FORCE_COLOR = [0.1, 0.7, 0.2, 1.0]


def revolved_surface(
    xs: np.ndarray, radii: np.ndarray, phi_range: tuple[float, float], n_phi: int = 24
) -> tuple[np.ndarray, np.ndarray]:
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


def add_graphics(
    system,
    pipe_range: tuple[float, float],
    *,
    show_contact_forces: bool = False,
    force_scale: float = 5e-4,
    ring_contact: Callable[[Any, np.ndarray], tuple[np.ndarray, np.ndarray]] | None = None,
) -> None:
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
    ring_contact : callable, optional
        ``(ring, point centres (M, 3) [m]) -> (forces (M, 3) [N], normal forces (M,) [N])``: the
        ring discs' contact law at rest (:attr:`pig_exudyn.viz.replay.ReplayCase.ring_contact_at_rest`);
        needed for the contact forces of a system with ring discs.

    Raises
    ------
    ConfigError
        Contact forces asked of a system with ring discs but no ``ring_contact`` given.
    """
    import exudyn.graphics as gr

    cfg, mbs, d = system.config, system.mbs, system.config.disc
    ground = _ground_object(mbs)
    mbs.SetObjectParameter(ground, "VgraphicsData", pipe_graphics(cfg, pipe_range))
    if show_contact_forces:
        if system.rings and ring_contact is None:
            raise ConfigError("the contact forces of ring discs need their contact law (ring_contact)")
        draw = contact_force_graphics(system, force_scale, ring_contact)
        mbs.SetObjectParameter(ground, "VgraphicsDataUserFunction", draw)

    b = cfg.body
    centre = -b.com_offset  # geometric centre in the body frame (node at the centre of mass)
    body_graphics = [
        gr.Cylinder(
            pAxis=[centre - 0.5 * b.length, 0.0, 0.0],
            vAxis=[b.length, 0.0, 0.0],
            radius=0.8 * cfg.hinge_radius,
            color=BODY_COLOR,
            nTiles=32,
        )
    ]
    for x_plane in (d.front_position, d.rear_position):
        body_graphics.append(
            gr.Cylinder(
                pAxis=[centre + x_plane - 0.5 * d.rod_thickness, 0.0, 0.0],
                vAxis=[d.rod_thickness, 0.0, 0.0],
                radius=cfg.hinge_radius,
                color=HUB_COLOR,
                nTiles=32,
            )
        )
    mbs.SetObjectParameter(system.body, "VgraphicsData", body_graphics)
    _segment_graphics(system)
    for ring in system.rings:
        for element in ring.elements:
            mbs.SetObjectParameter(element, "Vcolor", ROD_COLOR)


def _segment_graphics(system) -> None:
    """Every segment's block (a cube) and rod (a cylinder) with its tip."""
    import exudyn.graphics as gr

    cfg, mbs, d = system.config, system.mbs, system.config.disc
    side = d.rod_thickness * 1.5
    half = 0.5 * d.rod_length
    for seg in system.segments:
        block = gr.Brick(centerPoint=[0.0, -0.5 * side, 0.0], size=[side, side, side], color=BLOCK_COLOR)
        mbs.SetObjectParameter(seg.block, "VgraphicsData", [block])
        mbs.SetObjectParameter(
            seg.rod,
            "VgraphicsData",
            [
                gr.Cylinder(
                    pAxis=[0.0, -half, 0.0],
                    vAxis=[0.0, 2.0 * half, 0.0],
                    radius=0.5 * d.rod_thickness,
                    color=ROD_COLOR,
                    nTiles=12,
                ),
                # the tip sphere drawn as a short cylinder about the tangential axis (local z): Exudyn's
                # sphere primitives were drawn only in part under Mesa/Xvfb
                gr.Cylinder(
                    pAxis=[0.0, half, -0.75 * d.rod_thickness],
                    vAxis=[0.0, 0.0, 1.5 * d.rod_thickness],
                    radius=cfg.contact.tip_radius,
                    color=TIP_COLOR,
                    nTiles=16,
                ),
            ],
        )


def bead_heights(beads: tuple[WeldBead, ...], x: float | np.ndarray) -> float | np.ndarray:
    """Height [m] of the wall's beads above the pipe wall at axial position(s) ``x`` [m].

    The sum of each bead's :meth:`~pig_exudyn.geometry.WeldBead.height_at`: the beads of a train never
    overlap (:func:`pig_exudyn.config.checks.train_problems`), so at any ``x`` at most one of them counts.

    Parameters
    ----------
    beads : tuple of WeldBead
        At least one bead (:func:`pig_exudyn.geometry.weld_beads`).
    x : float or numpy.ndarray
        Axial position(s) [m].

    Returns
    -------
    float or numpy.ndarray
        Height [m] at each position, 0 away from every bead; for one bead its own ``height_at(x)``.
    """
    # start from the first bead's heights, not from 0: one bead's values come out exactly as its own
    return sum((bead.height_at(x) for bead in beads[1:]), beads[0].height_at(x))


def wall_radii(
    step: BoreStep, beads: tuple[WeldBead, ...], x: float | np.ndarray, exaggeration: float = 1.0
) -> float | np.ndarray:
    """Inner radius [m] of the drawn wall at axial position(s) ``x``: the stepped bore less the beads.

    The wall's deviations from R0 (the step's and the beads') are drawn ``exaggeration`` times larger,
    as the side view draws the tips' radial deviations, so that a tip following the wall stays on it.

    Parameters
    ----------
    step : BoreStep
        The bore step (:meth:`pig_exudyn.geometry.BoreStep.from_config`; ``step = 0``: none).
    beads : tuple of WeldBead
        At least one bead (:func:`pig_exudyn.geometry.weld_beads`).
    x : float or numpy.ndarray
        Axial position(s) [m].
    exaggeration : float
        [-] scale on the deviations from R0 (1: true scale).

    Returns
    -------
    float or numpy.ndarray
        ``R0 + E (radius_at(x) - R0) - E h(x)`` [m]; without a step ``R0 - E h(x)``.
    """
    bead = bead_heights(beads, x) if exaggeration == 1.0 else exaggeration * bead_heights(beads, x)
    if not step.exists:  # the plain wall's arithmetic, so a case without a step draws as it always did
        return step.radius - bead
    return step.radius + exaggeration * (step.radius_at(x) - step.radius) - bead


def wall_pieces(a: float, b: float, step: BoreStep) -> list[np.ndarray]:
    """The stations [m] of the plain wall's pieces from ``a`` to ``b``: cut where the taper starts and ends.

    Each piece is then one cylinder or the cone (its two ends' radii), never a surface bent at a corner.

    Parameters
    ----------
    a, b : float
        [m] the wall's axial extent, ``a < b``.
    step : BoreStep
        The bore step (``step = 0``: one piece).

    Returns
    -------
    list of numpy.ndarray
        Each piece's two end stations [m], by increasing x, together covering ``a`` to ``b``.
    """
    cuts = [x for x in (step.start, step.end) if step.exists and a < x < b]
    ends = [a, *cuts, b]
    return [np.array([lo, hi]) for lo, hi in zip(ends[:-1], ends[1:])]


def pipe_graphics(cfg: PigConfig, pipe_range: tuple[float, float]) -> list[dict]:
    """The pipe's inner wall with its beads: the far half (+y) opaque, the near half (-y) transparent.

    The camera looks from -y, so the PIG is seen through the near half against the far one. Every bead
    of :func:`pig_exudyn.geometry.weld_beads` that exists (height > 0) and lies wholly within
    ``pipe_range`` is a ring of its own colour; the wall between the beads is drawn in one piece each,
    except where a bore step (:class:`pig_exudyn.geometry.BoreStep`) lies in it: there the wall is the
    upstream cylinder (R0), the taper's cone (R0 to ``R0 + step``) and the downstream cylinder.

    Parameters
    ----------
    cfg : PigConfig
        A resolved configuration (SI values).
    pipe_range : (float, float)
        [m] axial extent of the drawn pipe.

    Returns
    -------
    list of dict
        Exudyn graphics data: two items (far and near half) per piece of wall and per bead ring.
    """
    import exudyn.graphics as gr

    beads, step = weld_beads(cfg), BoreStep.from_config(cfg)
    x0, x1 = pipe_range
    parts, start = [], x0
    for bead in beads:
        foot, end = bead.position - 0.5 * bead.length, bead.position + 0.5 * bead.length
        # a bead of no height would only add items, one not wholly drawn would be cut at the pipe's end
        if bead.exists and start < foot and end < x1:
            xb = np.linspace(foot, end, 13)
            parts += [(xs, PIPE_COLOR) for xs in wall_pieces(start, xb[0], step)] + [(xb, BEAD_COLOR)]
            start = xb[-1]
    parts += [(xs, PIPE_COLOR) for xs in wall_pieces(start, x1, step)]
    graphics = []
    for xs, color in parts:
        # Exudyn's SolidOfRevolution and Cylinder close the full circle or keep one radius: the halves
        # (opaque and transparent) of a cone are meshed here as every other piece
        radii = wall_radii(step, beads, xs)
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


def contact_force_graphics(system, scale: float, ring_contact=None):
    """graphicsDataUserFunction drawing each tip's elastic contact force at the visualization state.

    A ring disc's sectors get one arrow each, at their middle point: the sector's share of its
    points' forces from ``ring_contact`` (see :func:`add_graphics`).
    """
    import exudyn as exu
    import exudyn.graphics as gr

    visual = exu.ConfigurationType.Visualization
    tip = [0.0, 0.5 * system.config.disc.rod_length, 0.0]

    def arrow(position, force):
        if np.linalg.norm(force) * scale > 1e-4:
            return [gr.Arrow(pAxis=list(position), vAxis=list(force * scale), radius=0.0008, color=FORCE_COLOR)]
        return []

    def draw(mbs, item_number):
        arrows = []
        for seg in system.segments:
            p = mbs.GetObjectOutputBody(
                seg.rod, exu.OutputVariableType.Position, localPosition=tip, configuration=visual
            )
            arrows += arrow(p, np.asarray(seg.contact_law.evaluate(p[0], p[1], p[2], 0.0, 0.0, 0.0).force))
        for ring in system.rings:
            points = ring_points_now(mbs, ring)
            forces = sector_weights(ring.mesh.n_points, ring.sectors) @ ring_contact(ring, points)[0]
            middle = np.rint(np.arange(ring.sectors) * ring.mesh.n_points / ring.sectors).astype(int)
            for k, force in zip(middle, forces):
                arrows += arrow(points[k], force)
        return arrows

    return draw


def ring_points_now(mbs, ring) -> np.ndarray:
    """Contact point centres (M, 3) [m] of a ring disc at the visualization state."""
    import exudyn as exu

    visual = exu.ConfigurationType.Visualization
    nodes = ring.mesh.reference + np.array(
        [mbs.GetNodeOutput(node, exu.OutputVariableType.Coordinates, configuration=visual) for node in ring.nodes]
    )
    return ring.mesh.points(nodes)


def body_marker(system) -> int:
    """A marker on the PIG body for the camera to track (the builder's centre-of-mass marker)."""
    mbs = system.mbs
    for i in range(mbs.systemData.NumberOfMarkers()):
        marker = mbs.GetMarker(i)
        on_body = int(marker.get("bodyNumber", -1)) == int(system.body)
        if on_body and marker["markerType"] in ("BodyMass", "BodyRigid", "BodyPosition"):
            return i
    raise ConfigError("the rebuilt system has no marker on the PIG body for the camera to follow")


def configure_visualization(
    system_container,
    system,
    *,
    window_size: tuple[int, int] = (1280, 720),
    track: bool = True,
    zoom: float = 0.2,
    tilt_deg: float = 20.0,
    center: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> None:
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
        vs.view0.camera.trackMarkerPosition = [1.0, 0.0, 0.0]  # follow the axial motion only
        vs.view0.camera.trackMarkerOrientation = [0.0, 0.0, 0.0]
