"""The Exudyn ring disc: its cables, the one item of its suspension and contact, its sensors and states
(:mod:`pig_exudyn.model.ancf`)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from pig_exudyn.config.records import PigConfig
from pig_exudyn.model.ancf.element import RingElement, ring_contact_law
from pig_exudyn.model.ancf.mesh import RingMesh, RingSection, RingSuspension, ring_radius, ring_section, ring_suspension
from pig_exudyn.model.contact import ContactLaw
from pig_exudyn.model.contact_vectorised import TipContacts

OV = exu.OutputVariableType


# ---------------------------------------------------------------- the Exudyn ring


@dataclass(frozen=True)
class AncfRing:
    """Exudyn indices and model data of one ring disc (complete once :func:`add_ring_sensors` has returned it)."""

    disc: str  #: "front" or "rear"
    mesh: RingMesh
    section: RingSection
    suspension: RingSuspension
    nodes: tuple[int, ...]
    elements: tuple[int, ...]
    item: int  #: the ObjectGenericODE2 over (body node, ring nodes): suspension, contact, gravity
    element: RingElement
    gravity_load: np.ndarray  #: (6N,) consistent gravity load on the ring nodes [N]
    sectors: int  #: n = ``disc.segments``: the sectors of the per-sector outputs (module docstring)
    sensors: Mapping[str, int] = field(default_factory=dict)  #: item coordinates and velocities

    @property
    def contact_law(self) -> ContactLaw:
        """The ring's dynamic contact law (the element's)."""
        return self.element.law


def add_ancf_disc(
    mbs: exu.MainSystem, cfg: PigConfig, body: int, disc: str, x_plane: float, gravity: list[float]
) -> AncfRing:
    """Add the ring disc ``disc`` in the plane ``x = x_plane`` [m], hung on ``body``.

    Returns
    -------
    AncfRing
        Its nodes, cable elements and the one item of its suspension and contact (module docstring).
    """
    a = cfg.disc.ancf
    mesh = RingMesh.circle(a.elements, a.points_per_element, ring_radius(cfg), x_plane)
    section = ring_section(cfg)
    nodes, elements = add_ring_cables(mbs, mesh, section, disc, [cfg.drive.velocity, 0.0, 0.0], 0.5 * a.thickness)
    suspension = ring_suspension(cfg)
    body_node = mbs.GetObject(body)["nodeNumber"]
    body_reference = np.asarray(mbs.GetNodeParameter(body_node, "referenceCoordinates"), dtype=float)
    element = RingElement(mesh, ring_contact_law(cfg), suspension, body_reference)
    gravity_load = mesh.consistent_load(section.mass_per_length * np.asarray(gravity, dtype=float))
    size = 6 + mesh.n_coordinates
    mass = exu.MatrixContainer()
    mass.Initialize(size, size, useDenseMatrix=False)  # empty: the body and the cables carry the inertia
    item = mbs.AddObject(
        eii.ObjectGenericODE2(
            name=f"{disc}_ring_suspension_contact",
            nodeNumbers=[body_node] + nodes,
            massMatrix=mass,
            forceVector=[0.0] * 6 + list(gravity_load),
            forceUserFunction=element.exudyn_force,
            jacobianUserFunction=element.exudyn_jacobian,
            visualization=eii.VObjectGenericODE2(show=False),
        )
    )
    return AncfRing(
        disc, mesh, section, suspension, tuple(nodes), tuple(elements), item, element, gravity_load, cfg.disc.segments
    )


def add_ring_cables(
    mbs: exu.MainSystem,
    mesh: RingMesh,
    section: RingSection,
    name: str,
    velocity=(0.0, 0.0, 0.0),
    draw_radius: float = 0.0,
) -> tuple[list[int], list[int]]:
    """The closed ring of cables alone: N slope nodes and N elements, element i on nodes i and (i+1) mod N.

    Parameters
    ----------
    velocity : sequence of float
        Initial velocity [m/s] of every node's position (slopes at rest).
    draw_radius : float
        Radius [m] of the drawn cable (0: centreline only).
    """
    initial = list(velocity) + [0.0, 0.0, 0.0]
    nodes = [
        mbs.AddNode(
            eii.NodePointSlope1(
                name=f"{name}_ring_node{i}",
                referenceCoordinates=list(mesh.reference[i]),
                initialVelocities=initial,
                visualization=eii.VNodePointSlope1(show=False),
            )
        )
        for i in range(mesh.elements)
    ]
    elements = [
        mbs.AddObject(
            eii.ObjectANCFCable(
                name=f"{name}_ring{i}",
                nodeNumbers=[nodes[i], nodes[(i + 1) % mesh.elements]],
                length=mesh.element_length,
                massPerLength=section.mass_per_length,
                bendingStiffness=section.bending_stiffness,
                axialStiffness=section.axial_stiffness,
                bendingDamping=section.bending_damping,
                axialDamping=section.axial_damping,
                strainIsRelativeToReference=1.0,
                visualization=eii.VObjectANCFCable(radius=draw_radius),
            )
        )
        for i in range(mesh.elements)
    ]
    return nodes, elements


# ---------------------------------------------------------------- sensors and states


def add_ring_sensors(mbs: exu.MainSystem, ring: AncfRing) -> AncfRing:
    """Record the item's coordinates and velocities (body node, ring nodes): forces and energy are formed from them.

    Returns the ring with its sensors (a new record; ``ring`` is left as it was).
    """

    def sensor(variable) -> int:
        return mbs.AddSensor(
            eii.SensorBody(bodyNumber=ring.item, outputVariableType=variable, storeInternal=True, writeToFile=False)
        )

    return replace(
        ring, sensors=MappingProxyType({"coordinates": sensor(OV.Coordinates), "velocities": sensor(OV.Coordinates_t)})
    )


def item_coordinates(
    mbs: exu.MainSystem, ring: AncfRing, configuration=exu.ConfigurationType.Current
) -> tuple[np.ndarray, np.ndarray]:
    """Displacement coordinates and velocities (6 + 6N,) of the ring's item (body node first)."""
    nodes = [mbs.GetObject(ring.item)["nodeNumbers"][0], *ring.nodes]
    q = np.concatenate([np.asarray(mbs.GetNodeOutput(n, OV.Coordinates, configuration=configuration)) for n in nodes])
    q_t = np.concatenate(
        [np.asarray(mbs.GetNodeOutput(n, OV.Coordinates_t, configuration=configuration)) for n in nodes]
    )
    return q, q_t


def ring_states_now(
    mbs: exu.MainSystem, ring: AncfRing, law: ContactLaw | None = None
) -> tuple[TipContacts, np.ndarray]:
    """Return the contact of every point at the current configuration at rest, and the point positions.

    ``law`` is the contact law to evaluate (the ring's dynamic law if None; the preload passes its phase's).

    Parameters
    ----------
    mbs : exudyn.MainSystem
        The system at its current configuration.
    ring : AncfRing
        The ring disc.
    law : ContactLaw, optional
        The contact law to evaluate.

    Returns
    -------
    tuple of (TipContacts, numpy.ndarray)
        The contacts of the M points (zero velocity) and their positions (M, 3) [m].
    """
    q, _ = item_coordinates(mbs, ring)
    nodes = (ring.mesh.reference.ravel() + q[6:]).reshape(-1, 6)
    return ring.element.contact(q, np.zeros_like(q), law), ring.mesh.points(nodes)


def precompress_ring(mbs: exu.MainSystem, ring: AncfRing, inward: float) -> None:
    """Shrink the ring uniformly by ``inward`` [m] in the initial and current coordinates (preload's start).

    Parameters
    ----------
    mbs : exudyn.MainSystem
        The assembled system holding the ring.
    ring : AncfRing
        The ring disc.
    inward : float
        Radial shrink [m] of every node (the slopes scaled to the smaller circle).
    """
    data = mbs.systemData
    q = data.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial)
    scale = inward / ring.mesh.radius
    for i, node in enumerate(ring.nodes):
        first = mbs.GetNodeODE2Index(node)
        reference = ring.mesh.reference[i]
        radial = (reference[:3] - np.array([ring.mesh.x_plane, 0.0, 0.0])) / ring.mesh.radius
        q[first : first + 3] += -inward * radial
        q[first + 3 : first + 6] += -scale * reference[3:]  # the slope of a circle of radius R - inward
    data.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Initial)
    data.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Current)


def ring_support_stiffness(ring: AncfRing) -> float:
    """Return the radial stiffness [N/m] behind one point of a uniformly compressed ring: suspension + hoop, per point.

    Parameters
    ----------
    ring : AncfRing
        The ring disc.

    Returns
    -------
    float
        ``(k_radial + EA / R^2)`` times the point spacing [N/m].
    """
    per_length = ring.suspension.k_radial + ring.section.axial_stiffness / ring.mesh.radius**2
    return per_length * ring.mesh.point_spacing


def ring_mode_groups(mbs: exu.MainSystem, ring: AncfRing) -> tuple[float, float, np.ndarray, np.ndarray]:
    """Return the kinetic energy of the rim's motion relative to the body at the current state, for mode shapes.

    With a mode shape set as the velocities, returns the energy [J] of the points' in-plane (radial
    and tangential) and axial velocities relative to the body's rigid motion (``rho A`` times the
    point spacing per point), and the radial and axial amplitude patterns over the M equally
    spaced points (their dominant harmonic is the nodal diameter). They stand for the segment
    disc's radial-slide and rod groups.

    Parameters
    ----------
    mbs : exudyn.MainSystem
        The system, its current velocities set to a mode shape.
    ring : AncfRing
        The ring disc.

    Returns
    -------
    tuple of (float, float, numpy.ndarray, numpy.ndarray)
        In-plane energy [J], axial energy [J], radial and axial velocity patterns (M,) [m/s].
    """
    q, q_t = item_coordinates(mbs, ring)
    element = ring.element
    x_b, v_b, rotation, omega_local, nodes, nodes_t = element.split(element._reference + q, q_t)
    points, velocities = ring.mesh.points(nodes), ring.mesh.points(nodes_t)
    rigid = v_b + np.cross(rotation @ omega_local, points - x_b)
    local = (velocities - rigid) @ rotation  # body-frame components
    radial = np.sum(local * element.radial, axis=-1)
    tangential = np.sum(local * element.tangential, axis=-1)
    axial = local[:, 0]
    mass = ring.section.mass_per_length * ring.mesh.point_spacing
    return (0.5 * mass * float(np.sum(radial**2 + tangential**2)), 0.5 * mass * float(np.sum(axial**2)), radial, axial)
