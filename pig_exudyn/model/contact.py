"""Contact of a disc's rod-tip sphere with the pipe wall and the girth-weld bead.

Geometry (pipe axis = x, wall radius R):

* wall: a cylinder; penetration ``rho + r_tip - R`` with ``rho = sqrt(y^2 + z^2)``.
* weld: a ring bead of height h and length L, modelled as a sphere-line contact with its centre
  circle - the circle of radius ``R + R_w - h`` around the axis at ``x = x_w`` - and the bead
  radius ``R_w = (L^2/4 + h^2)/(2h)`` of the paper's Eq. 17, so that the bead stands h proud of the
  wall and meets it over the length L. Penetration ``R_w + r_tip - |tip - circle|``.

Each penetrated surface pushes along its true normal (for the bead: from the circle to the tip
centre, so the bead slope gives the axial pulse) with a penalty force ``k pen + d pen_rate``
(never pulling), plus regularised Coulomb friction with a Stribeck transition from the static to
the dynamic coefficient. The same :class:`ContactLaw` serves the Exudyn user function (hot path,
plain floats) and the energy bookkeeping of the post-processing, so both use one law.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from pig_exudyn.config.specs import PigConfig
from pig_exudyn.geometry import WeldBead


@dataclass
class ContactState:
    """One tip's contact evaluation (SI): force on the tip and its energy terms."""

    force: tuple[float, float, float]  #: [N] total contact force on the tip
    normal_force: float                #: [N] sum of the normal force magnitudes (wall + bead)
    weld_normal_force: float           #: [N] normal force of the bead alone
    potential_energy: float            #: [J] penalty energy 1/2 k pen^2, summed
    dissipation_power: float           #: [W] contact damping + friction, >= 0


class ContactLaw:
    """Penalty contact with friction of one tip sphere against wall and bead.

    ``sliding_velocity_bias`` [m/s] is added to the tip's axial velocity in the friction law only;
    the steady-state preload solve (all velocities zero) sets it to the motion velocity so that the
    friction is that of steady sliding. It is zero during the dynamic solve.
    """

    def __init__(self, cfg: PigConfig):
        c = cfg.contact
        self.pipe_radius = cfg.pipe.radius
        self.tip_radius = c.tip_radius
        self.stiffness = c.stiffness
        self.damping = c.damping
        self.mu_static = c.mu_static
        self.mu_dynamic = c.mu_dynamic
        self.stribeck_velocity = c.stribeck_velocity
        self.regularization_velocity = c.regularization_velocity
        bead = WeldBead.from_config(cfg)
        self.has_weld = bead.exists
        self.weld_x = bead.position
        self.weld_radius = bead.equivalent_radius if self.has_weld else 0.0
        self.weld_circle_radius = bead.centre_circle_radius(self.pipe_radius) if self.has_weld else 0.0
        self.sliding_velocity_bias = 0.0

    # The Exudyn user function; marker 0 is the ground origin, so 'displacement' is the tip position.
    def exudyn_force(self, mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
        """springForceUserFunction of ObjectConnectorCartesianSpringDamper (returns -force on tip)."""
        fx, fy, fz = self.evaluate(displacement[0], displacement[1], displacement[2],
                                   velocity[0], velocity[1], velocity[2]).force
        return [-fx, -fy, -fz]  # the connector applies -f on marker 1 (the tip)

    def evaluate(self, x: float, y: float, z: float, vx: float, vy: float, vz: float) -> ContactState:
        """Contact force and energy terms for a tip-sphere centre at (x, y, z) with velocity v."""
        rho = math.sqrt(y * y + z * z)
        ey, ez = (y / rho, z / rho) if rho > 0.0 else (0.0, 1.0)
        fx = fy = fz = 0.0
        normal_total = weld_normal = energy = power = 0.0

        surfaces = []
        pen_wall = rho + self.tip_radius - self.pipe_radius
        if pen_wall > 0.0:
            surfaces.append((pen_wall, 0.0, -ey, -ez, False))  # normal points from wall into the pipe
        if self.has_weld:
            dx = x - self.weld_x
            drho = rho - self.weld_circle_radius
            dist = math.sqrt(dx * dx + drho * drho)
            pen_weld = self.weld_radius + self.tip_radius - dist
            if pen_weld > 0.0 and dist > 0.0:
                surfaces.append((pen_weld, dx / dist, drho / dist * ey, drho / dist * ez, True))

        for pen, nx, ny, nz, is_weld in surfaces:
            vn = vx * nx + vy * ny + vz * nz          # = -pen_rate
            fn = self.stiffness * pen - self.damping * vn
            if fn <= 0.0:
                fn = 0.0
            # regularised Coulomb friction with Stribeck transition, on the tangential slip
            sx = vx + self.sliding_velocity_bias - vn * nx
            sy = vy - vn * ny
            sz = vz - vn * nz
            slip = math.sqrt(sx * sx + sy * sy + sz * sz)
            ft_over_slip = 0.0
            if slip > 0.0:
                ratio = slip / self.stribeck_velocity
                mu = self.mu_dynamic + (self.mu_static - self.mu_dynamic) * math.exp(-ratio * ratio)
                ft_over_slip = mu * fn * math.tanh(slip / self.regularization_velocity) / slip
            fx += fn * nx - ft_over_slip * sx
            fy += fn * ny - ft_over_slip * sy
            fz += fn * nz - ft_over_slip * sz
            normal_total += fn
            if is_weld:
                weld_normal += fn
            energy += 0.5 * self.stiffness * pen * pen
            # non-conservative part of the normal force times penetration rate, plus friction power
            power += -(fn - self.stiffness * pen) * vn + ft_over_slip * slip * slip
        return ContactState((fx, fy, fz), normal_total, weld_normal, energy, power)


def weld_contact_half_width(cfg: PigConfig) -> float:
    """Axial distance from the bead crest at which a tip sliding on the wall first touches the bead [m]."""
    return WeldBead.from_config(cfg).contact_half_width(cfg.contact.tip_radius)
