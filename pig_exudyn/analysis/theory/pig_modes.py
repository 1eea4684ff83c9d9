"""Analytic estimate of the whole PIG's first modes: the rigid body on its disc supports plus the disc
modes of Eqs. 10-16 (the "analytic" column of the modal report)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pig_exudyn.analysis.theory.disc import natural_frequencies_hz
from pig_exudyn.config.records import PigConfig


@dataclass(frozen=True)
class AnalyticMode:
    """One mode of the analytic PIG estimate."""

    kind: str  #: classification label, as in :mod:`pig_exudyn.analysis.modal`
    frequency_hz: float  #: [Hz]
    note: str  #: what it is made of


def analytic_pig_modes(cfg: PigConfig) -> list[AnalyticMode]:
    """First modes of the PIG from the paper's theory, ascending (SI config, frequencies in Hz).

    * rigid axial and roll: free (0 Hz) - no stiffness resists them (Table 2's first two modes);
    * heave, lateral, pitch, yaw: the rigid body on 2n radial supports at the disc planes, each the
      series of the radial spring k1 and the tip contact stiffness (rods, ring and gravity
      neglected); masses and inertias include the segments as point masses at the hinges;
    * disc modes of Eqs. 10-16 with the body held: rod flapping ``sqrt(k3 / (M l^2/3))`` and radial
      breathing ``sqrt((k1 + k2 theta^2 + k_c) / (m + M))`` (the contact spring in parallel, since a
      block moving out presses its tip into the wall).
    """
    d, b = cfg.disc, cfg.body
    n = d.segments
    m_seg = d.block_mass + d.rod_mass
    total = b.mass + 2 * n * m_seg
    k_support = 1.0 / (1.0 / d.k_radial + 1.0 / cfg.contact.stiffness)
    arms = [d.front_position - b.com_offset, d.rear_position - b.com_offset]
    rho = cfg.hinge_radius
    # per disc: sum sin^2 = sum cos^2 = n/2 over n equally spaced segments
    k_lat = sum(0.5 * n * k_support for _ in arms)
    k_rot = sum(0.5 * n * k_support * a * a for a in arms)
    k_cross = sum(0.5 * n * k_support * a for a in arms)
    j_tilt = b.inertia_transverse + sum(n * m_seg * (a * a + 0.5 * rho * rho) for a in arms)
    mass = np.diag([total, j_tilt])
    stiffness = np.array([[k_lat, k_cross], [k_cross, k_rot]])
    translation, tilt = natural_frequencies_hz(mass, stiffness)
    theta = 2.0 * math.pi / n
    f_rod = math.sqrt(d.k_axial / (d.rod_mass * d.rod_length**2 / 3.0)) / (2.0 * math.pi)
    k_radial_total = d.k_radial + d.k_circumferential * theta**2 + cfg.contact.stiffness
    f_radial = math.sqrt(k_radial_total / m_seg) / (2.0 * math.pi)
    support = "rigid body on 2n radial supports k1 + k_c in series"
    modes = [
        AnalyticMode("rigid axial", 0.0, "free: nothing resists axial motion"),
        AnalyticMode("rigid roll", 0.0, "free: nothing resists roll"),
        AnalyticMode("heave", float(translation), support),
        AnalyticMode("lateral", float(translation), support),
        AnalyticMode("pitch", float(tilt), support),
        AnalyticMode("yaw", float(tilt), support),
        AnalyticMode("rod flapping", f_rod, "Eqs. 11, 15: sqrt(k3 / (M l^2 / 3)), body held"),
        AnalyticMode("disc breathing", f_radial, "Eqs. 10, 14 plus the contact spring, body held"),
    ]
    return sorted(modes, key=lambda m: m.frequency_hz)
