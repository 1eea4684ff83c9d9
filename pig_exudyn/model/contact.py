"""Contact of a disc's rod-tip sphere with the pipe wall and the girth-weld bead.

Geometry (pipe axis = x, wall radius R):

* wall: a cylinder; penetration ``rho + r_tip - R`` with ``rho = sqrt(y^2 + z^2)``.
* a bore step (``pipe.step``): the wall's two cylinders and the taper between them, each face and
  corner a contact of its own (:func:`pig_exudyn.geometry.bore_step_surfaces`); the taper's and the
  corners' forces count as the feature's (the bead's) in the results.
* weld: a ring bead of height h and length L, modelled as a sphere-line contact with its centre
  circle - the circle of radius ``R + R_w - h`` around the axis at ``x = x_w`` - and the bead
  radius ``R_w = (L^2/4 + h^2)/(2h)`` of the paper's Eq. 17, so that the bead stands h proud of the
  wall and meets it over the length L. Penetration ``R_w + r_tip - |tip - circle|``.

Each penetrated surface pushes along its true normal (for the bead: from the circle to the tip
centre, so the bead slope gives the axial pulse) with a normal force F_n(d, d_dot) of penetration d
[m] and penetration rate d_dot [m/s] (never pulling), chosen by ``contact.law``:

* ``kelvin``: ``k d + c d_dot`` - a linear penalty; its damping acts at full strength from d = 0, so
  the force jumps at touch-down by ``c d_dot``;
* ``hunt_crossley``: ``k d^e (1 + 3/2 alpha d_dot)`` (Hunt and Crossley 1975, J. Appl. Mech. 42:440;
  Lankarani and Nikravesh 1990, J. Mech. Des. 112:369, give ``3/2 alpha = 3 (1 - e_r^2) / (4 v_impact)``
  from a restitution coefficient e_r), continuous at touch-down;
* ``impact``: ADAMS' IMPACT function ``k d^e + STEP(d; 0, 0, d_max, c_max) d_dot``, the damping
  ramped in by the cubic STEP over the first d_max of penetration, continuous at touch-down.

All three share the elastic part ``k d^e`` and its potential ``k d^(e+1) / (e+1)``; the rest of the
normal force is dissipative, its power ``(F_n - k d^e) d_dot >= 0``. Friction opposes the tangential
slip with a coefficient chosen by ``contact.friction``:

* ``stribeck``: ``(mu_d + (mu_s - mu_d) exp(-(v/v_s)^2)) tanh(v/v_reg)`` - regularised Coulomb
  friction with a Stribeck transition;
* ``adams``: ADAMS' contact friction, 0 -> mu_s over slip 0 -> v_st and mu_s -> mu_d over
  v_st -> v_tr (cubic STEP), mu_d above; the law of ``exudyn.physics.RegularizedFriction``.

The law formulas are module-level pure functions of floats or numpy arrays (elementwise), chosen by
name from :data:`NORMAL_FORCES` and :data:`FRICTION_COEFFICIENTS`; their parameters are read as attributes
(``stiffness``, ``exponent``, ... - a :class:`~pig_exudyn.config.records.ContactConfig` or a
:class:`ContactLaw` serves). :class:`ContactLaw` applies them to one tip against wall and bead (the
Exudyn user function: hot path, plain floats; the preload; the reference of any vectorised form), so
every part of the model uses one law. With a bead train (``weld.train``) each tip meets the bead
nearest to it (:meth:`ContactLaw.bead_near`): the beads lie metres apart, so no other can touch it.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import numpy as np

from pig_exudyn.config.records import PigConfig
from pig_exudyn.config.specs import CONTACT_LAWS, FRICTION_LAWS, registry
from pig_exudyn.errors import ConfigError
from pig_exudyn.geometry import BoreStep, WeldBead, bore_step_surfaces, clock_angle, clock_wall, weld_beads

# ---------------------------------------------------------------- float-or-array helpers
# The laws run on one tip's floats in the Exudyn user function (math is ~10x faster than numpy
# there) and on arrays of many tips elsewhere: max(x, 0) is written as 0.5 (x + |x|), exact for
# both, and a law that needs exp or tanh takes them from the module its argument's type asks for.


def _positive_part(x):
    """max(x, 0), elementwise; exact for floats and arrays alike."""
    return 0.5 * (x + abs(x))


def _select(condition, if_true, if_false, _array=np.ndarray):
    """``if_true`` where ``condition`` holds, else ``if_false`` (elementwise for arrays)."""
    if isinstance(condition, _array):
        return np.where(condition, if_true, if_false)
    return if_true if condition else if_false


def step(x, x0: float, h0: float, x1: float, h1: float):
    """ADAMS' cubic STEP: h0 for x <= x0, h1 for x >= x1, ``h0 + (h1 - h0) z^2 (3 - 2 z)`` between.

    ``z = (x - x0) / (x1 - x0)``; value and slope are continuous at both ends.
    """
    z = (x - x0) / (x1 - x0)
    z = _positive_part(z) - _positive_part(z - 1.0)  # clip to [0, 1]
    return h0 + (h1 - h0) * (z * z * (3.0 - 2.0 * z))


# ---------------------------------------------------------------- normal laws
# Each takes the penetration d [m] (> 0 where the surfaces touch), its rate d_dot [m/s] and the
# parameters, and returns F_n [N] >= 0. normal_force() adds the gate d > 0.


def elastic_force(d, p: Any):
    """Elastic part ``k d^e`` [N] of every law of the family (0 for d <= 0)."""
    return p.stiffness * (0.5 * (d + abs(d))) ** p.exponent  # _positive_part(d) inlined: hot path


def elastic_potential(d, p: Any):
    """Potential ``k d^(e+1) / (e+1)`` [J] of :func:`elastic_force` (0 for d <= 0)."""
    return elastic_force(d, p) * (0.5 * (d + abs(d))) / (p.exponent + 1.0)


def kelvin_force(d, d_dot, p: Any):
    """Linear penalty ``max(0, k d + c d_dot)`` [N]; ``contact.exponent`` is 1 for this law."""
    return _positive_part(p.stiffness * d + p.damping * d_dot)


def hunt_crossley_force(d, d_dot, p: Any):
    """Hunt-Crossley ``max(0, k d^e (1 + 3/2 alpha d_dot))`` [N], alpha = ``hc_alpha`` [s/m]."""
    return _positive_part(elastic_force(d, p) * (1.0 + 1.5 * p.hc_alpha * d_dot))


def impact_damping(d, p: Any):
    """Damping coefficient [N s/m] of the IMPACT law: ``STEP(d; 0, 0, d_max, c_max)``."""
    return step(d, 0.0, 0.0, p.damping_depth, p.damping)


def impact_force(d, d_dot, p: Any):
    """ADAMS IMPACT ``max(0, k d^e + STEP(d; 0, 0, d_max, c_max) d_dot)`` [N]."""
    return _positive_part(elastic_force(d, p) + impact_damping(d, p) * d_dot)


#: Normal-force laws by ``contact.law`` name: (d [m], d_dot [m/s], params) -> F_n [N].
NORMAL_FORCES: dict[str, Callable] = registry(
    CONTACT_LAWS, {"kelvin": kelvin_force, "hunt_crossley": hunt_crossley_force, "impact": impact_force}, "contact.law"
)


def normal_law(name: str) -> Callable:
    """The normal-force function of ``contact.law`` ``name``.

    Raises
    ------
    ConfigError
        Unknown name; the message lists the valid ones.
    """
    return _lookup(NORMAL_FORCES, name, "contact.law")


def normal_force(law: str, d, d_dot, p: Any):
    """Normal force F_n [N] of law ``law`` at penetration d [m] and its rate d_dot [m/s]; 0 where d <= 0."""
    force = normal_law(law)(d, d_dot, p)
    return _select(d > 0.0, force, 0.0 * force)


def normal_dissipation_power(law: str, d, d_dot, p: Any):
    """Power [W] >= 0 taken out by the non-elastic part of the normal force: ``(F_n - k d^e) d_dot``."""
    return (normal_force(law, d, d_dot, p) - elastic_force(d, p)) * d_dot


# ---------------------------------------------------------------- friction laws
# Each takes the slip speed v >= 0 [m/s] and returns the effective coefficient mu(v) [-] (0 at
# v = 0, so the friction force mu F_n stays finite and smooth through rest).


def stribeck_coefficient(slip, p: Any):
    """``(mu_d + (mu_s - mu_d) exp(-(v/v_s)^2)) tanh(v/v_reg)`` [-]."""
    xp = np if isinstance(slip, np.ndarray) else math
    ratio = slip / p.stribeck_velocity
    mu = p.mu_dynamic + (p.mu_static - p.mu_dynamic) * xp.exp(-ratio * ratio)
    return mu * xp.tanh(slip / p.regularization_velocity)


def adams_coefficient(slip, p: Any):
    """ADAMS contact friction [-]: STEP 0 -> mu_s on [0, v_st], STEP mu_s -> mu_d on [v_st, v_tr], mu_d above.

    Below v_st the curve is ADAMS' STEP from -mu_s at -v_st to mu_s at v_st (0 at rest), as in
    ``exudyn.physics.RegularizedFriction(v, mu_d, mu_s - mu_d, v_st, v_tr)`` for v >= 0.
    """
    v_st, v_tr = p.stiction_velocity, p.friction_transition_velocity
    mu_s, mu_d = p.mu_static, p.mu_dynamic
    return _select(slip < v_st, step(slip, -v_st, -mu_s, v_st, mu_s), step(slip, v_st, mu_s, v_tr, mu_d))


#: Friction laws by ``contact.friction`` name: (slip speed [m/s], params) -> coefficient [-].
FRICTION_COEFFICIENTS: dict[str, Callable] = registry(
    FRICTION_LAWS, {"stribeck": stribeck_coefficient, "adams": adams_coefficient}, "contact.friction"
)


def friction_law(name: str) -> Callable:
    """The friction-coefficient function of ``contact.friction`` ``name``.

    Raises
    ------
    ConfigError
        Unknown name; the message lists the valid ones.
    """
    return _lookup(FRICTION_COEFFICIENTS, name, "contact.friction")


def friction_coefficient(kind: str, slip, p: Any):
    """Friction coefficient [-] of law ``kind`` at slip speed ``slip`` >= 0 [m/s]."""
    return friction_law(kind)(slip, p)


def _lookup(registry: dict[str, Callable], name: str, key: str) -> Callable:
    try:
        return registry[name]
    except (KeyError, TypeError):
        raise ConfigError(f"{name!r} is not a known law; choose one of {', '.join(registry)}", key=key) from None


# ---------------------------------------------------------------- one tip


@dataclass
class ContactState:
    """One tip's contact evaluation (SI): force on the tip and its energy terms."""

    force: tuple[float, float, float]  #: [N] total contact force on the tip
    normal_force: float  #: [N] sum of the normal force magnitudes (wall + bead)
    weld_normal_force: float  #: [N] normal force of the bead alone
    potential_energy: float  #: [J] elastic energy k pen^(e+1)/(e+1), summed
    dissipation_power: float  #: [W] contact damping + friction, >= 0


@dataclass(frozen=True)
class ContactPhase:
    """The inputs of the contact law that the preload changes: which friction, at which steady slip.

    The dynamic solve uses :data:`DYNAMIC_PHASE`; the steady-state preload (all velocities zero) asks
    for the friction of steady sliding with ``sliding_velocity_bias`` = the motion velocity, ramped
    in over a few static solves with ``friction_scale`` < 1.
    """

    friction_scale: float = 1.0  #: [-] factor on ``mu_static`` and ``mu_dynamic``
    sliding_velocity_bias: float = 0.0  #: [m/s] added to the tip's axial velocity in the friction law only
    #: [m] the whole wall (and its beads) this much further out: a preload stage of less interference
    wall_offset: float = 0.0


DYNAMIC_PHASE = ContactPhase()  #: the law as configured: full friction, no slip bias


class ContactLaw:
    """Contact with friction of one tip sphere against wall and bead (laws chosen by the config).

    Its attributes carry the law parameters under the :class:`~pig_exudyn.config.records.ContactConfig`
    names, so the law functions read them from the instance. A law is not changed after it is made:
    a preload phase is another law, :meth:`in_phase`.

    Parameters
    ----------
    cfg : PigConfig
    weight : float
        Factor [-] on ``contact.stiffness`` and ``contact.damping`` (a ring point stands for a share of
        the tips: n_segments / M).
    phase : ContactPhase
        Friction scale and sliding-velocity bias [m/s] (:data:`DYNAMIC_PHASE`: as configured).
    """

    def __init__(self, cfg: PigConfig, weight: float = 1.0, phase: ContactPhase = DYNAMIC_PHASE):
        c = cfg.contact
        self._made_from = (cfg, weight)
        self.phase = phase
        self.pipe_radius = cfg.pipe.radius + phase.wall_offset
        self.tip_radius = c.tip_radius
        self.law = c.law
        self.stiffness = c.stiffness * weight
        self.exponent = c.exponent
        self.damping = c.damping * weight
        self.damping_depth = c.damping_depth
        self.hc_alpha = c.hc_alpha
        self.friction = c.friction
        self.mu_static = phase.friction_scale * c.mu_static
        self.mu_dynamic = phase.friction_scale * c.mu_dynamic
        self.stribeck_velocity = c.stribeck_velocity
        self.regularization_velocity = c.regularization_velocity
        self.stiction_velocity = c.stiction_velocity
        self.friction_transition_velocity = c.friction_transition_velocity
        self._normal_force = normal_law(c.law)
        self._friction_coefficient = friction_law(c.friction)
        #: the bead train's beads that stand proud, (crest x [m], R_w [m], centre circle radius [m]) by x;
        #: empty without a train (the single bead below)
        step = BoreStep.from_config(cfg)  # a bead past a bore step sits on the downstream wall (checks: off the taper)
        self.train = tuple(
            (b.position, b.equivalent_radius, b.centre_circle_radius(step.radius_at(b.position) + phase.wall_offset))
            for b in (weld_beads(cfg) if cfg.weld.train else ())
            if b.exists
        )
        self._train_x = tuple(x for x, _, _ in self.train)
        bead = WeldBead.from_config(cfg)
        self.has_weld = bead.exists if not cfg.weld.train else bool(self.train)
        self.weld_x = bead.position
        self.weld_radius = bead.equivalent_radius if bead.exists else 0.0
        local = step.radius_at(bead.position) + phase.wall_offset
        self.weld_circle_radius = bead.centre_circle_radius(local) if bead.exists else 0.0
        #: the bore step (pig_exudyn.geometry.BoreStep): the wall the tips meet is stepped where it exists
        self.has_step = step.exists
        self.step, self.step_position, self.step_taper = step.step, step.start, step.taper
        self.sliding_velocity_bias = phase.sliding_velocity_bias
        self.ovality, self.ovality_angle = cfg.pipe.ovality, cfg.pipe.ovality_angle
        w = cfg.weld
        self.weld_height, self.weld_length = w.height, w.length
        self.hilo_height = w.hilo_height if self.has_weld else 0.0
        self.hilo_start, self.hilo_width, self.hilo_ramp = w.hilo_start, w.hilo_width, w.hilo_ramp
        #: whether the wall depends on the clock angle (else today's axisymmetric arithmetic, unchanged)
        self.clock_dependent = self.ovality != 0.0 or self.hilo_height != 0.0

    def in_phase(self, phase: ContactPhase) -> ContactLaw:
        """The same law (configuration and weight) in ``phase``: a new law, this one unchanged."""
        cfg, weight = self._made_from
        return ContactLaw(cfg, weight, phase)

    # The Exudyn user function; marker 0 is the ground origin, so 'displacement' is the tip position.
    def exudyn_force(self, mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
        """springForceUserFunction of ObjectConnectorCartesianSpringDamper (returns -force on tip)."""
        fx, fy, fz = self.evaluate(
            displacement[0], displacement[1], displacement[2], velocity[0], velocity[1], velocity[2]
        ).force
        return [-fx, -fy, -fz]  # the connector applies -f on marker 1 (the tip)

    def evaluate(self, x: float, y: float, z: float, vx: float, vy: float, vz: float) -> ContactState:
        """Contact force and energy terms for a tip-sphere centre at (x, y, z) [m] with velocity v [m/s]."""
        rho = math.sqrt(y * y + z * z)
        ey, ez = (y / rho, z / rho) if rho > 0.0 else (0.0, 1.0)
        fx = fy = fz = 0.0
        normal_total = weld_normal = energy = power = 0.0
        for pen, nx, ny, nz, is_weld, gradient in self._surfaces(x, y, z, rho, ey, ez):
            vn = vx * nx + vy * ny + vz * nz  # = -pen_rate (times the penetration's gradient, below)
            if gradient == 1.0:  # an axisymmetric wall: the penetration's gradient is the unit normal
                fn = self._normal_force(pen, -vn, self)
                elastic = potential_force = elastic_force(pen, self)
            else:  # the force k d^e grad(d) of the potential, grad(d) = gradient x the unit normal
                potential_force = elastic_force(pen, self)
                fn = gradient * self._normal_force(pen, -gradient * vn, self)
                elastic = gradient * potential_force
            # friction on the tangential slip
            sx = vx + self.sliding_velocity_bias - vn * nx
            sy = vy - vn * ny
            sz = vz - vn * nz
            slip = math.sqrt(sx * sx + sy * sy + sz * sz)
            ft_over_slip = self._friction_coefficient(slip, self) * fn / slip if slip > 0.0 else 0.0
            fx += fn * nx - ft_over_slip * sx
            fy += fn * ny - ft_over_slip * sy
            fz += fn * nz - ft_over_slip * sz
            normal_total += fn
            if is_weld:
                weld_normal += fn
            energy += potential_force * pen / (self.exponent + 1.0)  # = elastic_potential(pen), from the force at hand
            # non-elastic part of the normal force times penetration rate, plus friction power
            power += -(fn - elastic) * vn + ft_over_slip * slip * slip
        return ContactState((fx, fy, fz), normal_total, weld_normal, energy, power)

    def _surfaces(self, x: float, y: float, z: float, rho: float, ey: float, ez: float) -> list[tuple]:
        """:meth:`_penetrated_surfaces` (axisymmetric, gradient 1) or :meth:`_clock_surfaces`."""
        if self.clock_dependent:
            return self._clock_surfaces(x, y, z, rho, ey, ez)
        return [(*surface, 1.0) for surface in self._penetrated_surfaces(x, rho, ey, ez)]

    def _clock_surfaces(self, x: float, y: float, z: float, rho: float, ey: float, ez: float) -> list[tuple]:
        """Touched surfaces of the wall at the tip's clock angle: (pen [m], unit normal, is_weld, gradient [-]).

        The penetrations are the radial overlap with the wall ``rho + r_t - R(theta)`` and the bead's
        ``R_w(theta) + r_t - dist`` (:func:`pig_exudyn.geometry.clock_wall`); their gradient has a
        clock-angle part, ``-(dR/dtheta / rho) e_theta`` (e_theta = (ez, -ey) in (y, z)), and its
        length ``gradient`` >= 1 scales the force so that it derives from the potential.
        """
        theta = clock_angle(y, z)
        wall, wall_slope, bead, bead_slope, circle, circle_slope = clock_wall(
            theta, self.pipe_radius, self.ovality, self.ovality_angle, self.weld_height, self.weld_length,
            self.hilo_height, self.hilo_start, self.hilo_width, self.hilo_ramp,
        )  # fmt: skip
        surfaces = []
        inv_rho = 1.0 / rho if rho > 0.0 else 0.0
        pen_wall = rho + self.tip_radius - wall
        if pen_wall > 0.0:
            b = wall_slope * inv_rho
            g = math.sqrt(1.0 + b * b)
            surfaces.append((pen_wall, 0.0, (-ey + b * ez) / g, (-ez - b * ey) / g, False, g))
        if self.has_weld:
            dx = x - self.weld_x
            drho = rho - circle
            dist = math.sqrt(dx * dx + drho * drho)
            pen_weld = bead + self.tip_radius - dist
            if pen_weld > 0.0 and dist > 0.0:
                cx, cr = dx / dist, drho / dist
                a = (cr * circle_slope + bead_slope) * inv_rho
                g = math.sqrt(1.0 + a * a)
                surfaces.append((pen_weld, cx / g, (cr * ey - a * ez) / g, (cr * ez + a * ey) / g, True, g))
        return surfaces

    def _penetrated_surfaces(self, x: float, rho: float, ey: float, ez: float) -> list[tuple]:
        """(penetration [m], unit normal into the pipe (nx, ny, nz), is_weld) of each touched surface."""
        surfaces = []
        if self.has_step:  # the stepped wall: its faces and corners touched (a taper's or corner's is the feature's)
            for pen, nx, nr, on_taper in bore_step_surfaces(
                x, rho, self.tip_radius, self.pipe_radius, self.step, self.step_position, self.step_taper
            ):
                if pen > 0.0:
                    surfaces.append((pen, nx, nr * ey, nr * ez, on_taper == 1.0))
        else:
            pen_wall = rho + self.tip_radius - self.pipe_radius
            if pen_wall > 0.0:
                surfaces.append((pen_wall, 0.0, -ey, -ez, False))  # normal points from wall into the pipe
        if self.has_weld:
            weld_x, weld_radius, weld_circle = self.bead_near(x)
            dx = x - weld_x
            drho = rho - weld_circle
            dist = math.sqrt(dx * dx + drho * drho)
            pen_weld = weld_radius + self.tip_radius - dist
            if pen_weld > 0.0 and dist > 0.0:
                surfaces.append((pen_weld, dx / dist, drho / dist * ey, drho / dist * ez, True))
        return surfaces

    def bead_near(self, x: float) -> tuple[float, float, float]:
        """Return the bead nearest to axial position ``x`` [m]: crest x, R_w, centre circle radius [m].

        The single bead without a train. The beads of a train lie further apart than twice a tip's
        contact reach (:func:`pig_exudyn.config.checks.train_problems`), so only the nearest can touch.
        """
        if not self.train:
            return self.weld_x, self.weld_radius, self.weld_circle_radius
        k = bisect.bisect_left(self._train_x, x)
        if k == len(self.train) or (k > 0 and x - self._train_x[k - 1] <= self._train_x[k] - x):
            k -= 1
        return self.train[k]


class TipConnectorLaw:
    """The law a per-tip connector's user function evaluates: its dynamic law, or a preload phase's.

    The preload asks for its phase explicitly (:meth:`phase`, a ``with`` block); outside it the
    connector evaluates :attr:`law`, which nothing changes.
    """

    def __init__(self, law: ContactLaw):
        self.law = law
        self._evaluated = law

    @contextmanager
    def phase(self, law: ContactLaw) -> Iterator[None]:
        """Evaluate ``law`` instead of :attr:`law` inside the ``with`` block."""
        self._evaluated = law
        try:
            yield
        finally:
            self._evaluated = self.law

    def exudyn_force(self, mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
        """springForceUserFunction of ObjectConnectorCartesianSpringDamper (see :meth:`ContactLaw.exudyn_force`)."""
        return self._evaluated.exudyn_force(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset)


def support_compression(interference: float, support_stiffness: float, p: Any) -> float:
    """Return the compression s [m] of a support spring that shares an interference in series with the contact.

    Solves ``k_s s = k (i - s)^e`` on [0, i] (the spring force equals the contact's elastic force at
    penetration ``i - s``): closed form for e = 1, else Newton steps kept inside a bisection bracket.

    Parameters
    ----------
    interference : float
        i [m], the total overlap to be shared.
    support_stiffness : float
        k_s [N/m] of the spring in series with the contact.
    p : ContactConfig or ContactLaw
        Contact parameters (``stiffness`` [N/m^e], ``exponent`` [-]).

    Returns
    -------
    float
        s [m] in [0, i]; 0 for no interference.
    """
    k, e, i, ks = p.stiffness, p.exponent, interference, support_stiffness
    if i <= 0.0:
        return 0.0
    if e == 1.0:
        return i * k / (k + ks)
    low, high = 0.0, i
    s = i * k * i ** (e - 1.0) / (k * i ** (e - 1.0) + ks)  # the contact linearised at d = i
    for _ in range(200):
        residual = ks * s - k * (i - s) ** e
        if residual > 0.0:
            high = s
        else:
            low = s
        if abs(residual) <= 1e-13 * ks * i or high - low <= 1e-15 * i:
            break
        newton = s - residual / (ks + e * k * (i - s) ** (e - 1.0))
        s = newton if low < newton < high else 0.5 * (low + high)
    return s


def weld_contact_half_width(cfg: PigConfig) -> float:
    """Return the axial distance from the bead crest at which a tip sliding on the wall first touches the bead [m].

    Parameters
    ----------
    cfg : PigConfig
        A resolved configuration (weld bead and tip radius).

    Returns
    -------
    float
        The half width [m]; 0 without a bead.
    """
    return WeldBead.from_config(cfg).contact_half_width(cfg.contact.tip_radius)
