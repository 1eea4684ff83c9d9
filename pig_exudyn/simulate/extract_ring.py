"""Time series of an ANCF ring disc from its item's recorded coordinates: the contact law on every point and
the energy terms the cable has no outputs for (:mod:`pig_exudyn.model.ancf`, sections Energy and Sectors)."""

from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import numpy as np

from pig_exudyn.model.ancf import (
    AncfRing,
    evaluate_points,
    internal_dissipation_power,
    kinetic_energy,
    sector_weights,
    strain_energy,
)


@dataclass(frozen=True)
class RingContactSeries:
    """Per-sample contact of one ring, summed over its points (and per sector)."""

    normal_force: np.ndarray  #: (S,) [N]
    weld_normal_force: np.ndarray  #: (S,) [N]
    potential_energy: np.ndarray  #: (S,) [J]
    dissipation_power: np.ndarray  #: (S,) [W]
    sector_normal_force: np.ndarray  #: (S, n) [N] normal force of each sector (:func:`sector_weights`)


@dataclass(frozen=True)
class RingEnergySeries:
    """Per-sample energy terms of one ring (without its contact)."""

    kinetic: np.ndarray  #: [J]
    potential: np.ndarray  #: [J] strain + suspension + gravity (relative to the reference)
    dissipation_power: np.ndarray  #: [W] internal damping + suspension dampers


def ring_history(mbs: exu.MainSystem, ring: AncfRing) -> tuple[np.ndarray, np.ndarray]:
    """Total coordinates and velocities of the ring's item on every stored sample, each (S, 6 + 6N)."""
    q = np.asarray(mbs.GetSensorStoredData(ring.sensors["coordinates"]))[:, 1:] + ring.element._reference
    q_t = np.asarray(mbs.GetSensorStoredData(ring.sensors["velocities"]))[:, 1:]
    return q, q_t


def ring_contact_series(mbs: exu.MainSystem, ring: AncfRing) -> RingContactSeries:
    """The contact law on every point of every stored sample, summed per sample and per sector."""
    q, q_t = ring_history(mbs, ring)
    *_, nodes, nodes_t = ring.element.split(q, q_t)
    state = evaluate_points(ring.contact_law, ring.mesh.points(nodes), ring.mesh.points(nodes_t))
    sectors = state.normal_force @ sector_weights(ring.mesh.n_points, ring.sectors).T
    return RingContactSeries(
        state.normal_force.sum(axis=-1),
        state.weld_normal_force.sum(axis=-1),
        state.potential_energy.sum(axis=-1),
        state.dissipation_power.sum(axis=-1),
        sectors,
    )


def ring_energy_series(mbs: exu.MainSystem, ring: AncfRing) -> RingEnergySeries:
    """Kinetic, potential and dissipated-power terms of one ring (its cables and suspension) on the stored samples."""
    q, q_t = ring_history(mbs, ring)
    element, mesh, section = ring.element, ring.mesh, ring.section
    x_b, v_b, rotation, omega_local, nodes, nodes_t = element.split(q, q_t)
    hanging = element.suspension(mesh.points(nodes), mesh.points(nodes_t), x_b, v_b, rotation, omega_local)
    gravity = -(nodes - mesh.reference).reshape(len(q), -1) @ ring.gravity_load
    potential = strain_energy(mesh, section, nodes) + hanging.potential_energy + gravity
    power = internal_dissipation_power(mesh, section, nodes, nodes_t) + hanging.dissipation_power
    return RingEnergySeries(kinetic_energy(mesh, section, nodes_t), potential, power)
