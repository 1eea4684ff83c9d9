"""The paper's analytic ("theoretical") models, Secs. 2-3, beside the Exudyn multibody answer.

Three layers, all SI, no Exudyn:

* **Sealing-disc matrices** (Eqs. 10-16): :class:`DiscTheory` holds the segment parameters;
  :func:`disc_matrices` gives M, C, K for any n; :func:`natural_frequencies_hz` and
  :func:`damped_modes` the undamped and damped natural frequencies.
* **Reduced axial models** (Eqs. 17-25: the bead only compresses the radial springs; Eqs. 26-34:
  the bead only turns the rods), as ODEs solved with scipy's implicit integrators (Radau or BDF):
  :func:`simulate_radial_passage`, :func:`simulate_rod_passage`, and their linearised
  frequencies :func:`passage_frequencies_hz`.
* **Analytic PIG estimate** (:func:`analytic_pig_modes`): the rigid body on its 2n disc supports
  plus the disc modes of Eqs. 10-16 - the "analytic" column of the modal report.

Corrections to the paper's equations (each is applied below; the reason is given)
-------------------------------------------------------------------------------
* Eq. 8 and Eq. 9 are garbled in print (``1/2 k3 alpha_n^2`` repeated nine times, a trailing
  ``1/2 c3 ...``). Read, consistently with Eqs. 12-15, as
  ``U = sum_i [1/2 k1 r_i^2 + 1/2 k2 (r_i theta)^2 + 1/2 k3 alpha_i^2]`` and
  ``D = sum_i [1/2 c1 rdot_i^2 + 1/2 c2 (rdot_i theta)^2 + 1/2 c3 alphadot_i^2]``.
  The generalised coordinates are ``q = [r_1..r_n, alpha_1..alpha_n]`` (the printed
  ``... alpha_n alpha_{n-1}`` order is a typo).
* Eq. 4 (``Delta L = -r theta``) holds only for the breathing pattern ``r_i = r_{i+1}`` and with the
  arc ``(R + l/2) theta`` standing for the chord. The linearised chord between two rod centres is
  ``Delta L_i = -sin(theta/2) (r_i + r_{i+1})``, which couples neighbours (a circulant ring
  matrix). ``ring="paper"`` gives the diagonal Eq. 14, ``ring="chord"`` the exact linear ring;
  they agree on the breathing mode up to ``theta^2`` vs ``(2 sin(theta/2))^2`` (for n = 8: -5 % on
  the ring term, -1.9 % on the breathing stiffness with k1 = k2).
* Eq. 17, ``Delta l = sqrt(R_w^2 - (R_w - x)^2)``, is a full half circle of radius R_w = 7.25 mm
  - a bead as tall as R_w, not h = 2 mm - and its slope is infinite where the tip first touches
  (Eq. 21 divides by ``sqrt(R_w^2 - (R_w - x)^2) = 0`` at x = 0). Used here: the circular segment of
  radius R_w and height h, ``Delta(s) = sqrt(R_w^2 - s^2) - (R_w - h)`` for ``|s| <= L/2`` (s from
  the crest), and, for a tip sphere of radius r_t, the path of its centre
  ``sqrt((R_w + r_t)^2 - s^2) - (R_w - h + r_t)`` (``r_t = 0`` is the bead itself). The "R" of
  Eqs. 19-23 is this R_w.
* Eq. 21: the k1 terms carry a minus sign while the damping terms carry a plus; Lagrange's
  equation (Eq. 6) with Eqs. 19-20 gives ``+`` for both (``dU/dx = k1 (Delta + r) Delta'``: the
  bead resists the climb). The second damping term is printed with ``c2``; Eq. 20 has only ``c1``
  (both front segments have radial dampers), so it is ``c1``.
* Eqs. 22-23 carry a stray ``] x ]``; read ``(M_i + m_i) r_i'' + c1 (Delta' x' + r_i') + k1 (Delta + r_i) = 0``.
* ``F_f`` on the right of Eqs. 22-25 and 31-34 is the friction of a rod - an axial force along the
  wall, which cannot enter the radial (or rotational) equation of a segment. It is dropped there;
  the paper's drive equals the steady friction (Sec. 4.2), so the net axial load on the body is the
  drive's extra part only (``force`` argument, default zero).
* Eq. 19 keeps each ``r_i`` free and makes the radial Kelvin element the link between the
  bead-following point (moved by ``Delta(x)``) and the segment mass ``M_i + m_i``: a base-excited
  Kelvin element. That structure is kept as written - it is what Eqs. 19-25 say.
* Eq. 26 takes the rod as a line tangent to the bead circle (again a full circle of radius R_w
  centred on the wall) and jumps back to zero at ``x = 2 R_w``. Used here: the tip-sphere centre on
  the bead path of Eq. 17 (corrected), the rod rigid and hinged at a fixed radius:
  ``l (1 - cos beta) = Delta(s - l sin beta)``, solved in closed form along beta for both flanks
  (:class:`RodBeadGeometry`). On the falling flank the transmission ``dbeta/ds`` grows without
  bound (the tip's circle about the hinge turns tangent to the bead: an infinite axial force for a
  finite torque); the rod is taken to leave the bead where ``|dbeta/ds|`` is back at ``1/l``, its
  value at first touch, and beta jumps to 0 there - a jump of the Kelvin element's force, as the
  printed Eq. 26 has at ``2 R_w``. This release point is a modelling choice of this module.
  :func:`paper_rod_angle_eq26` evaluates the printed formula for comparison.
* Eq. 27 drops the coupling of body and rod velocities: the rod's centre moves axially with
  ``x' - (l/2) cos(alpha) alpha'``, which adds ``-M_i (l/2) cos(alpha_i) x' alpha_i'`` to T. A
  multibody model has it; ``inertial_coupling=True`` (default) keeps it, ``False`` reproduces
  Eq. 27. For the paper's masses it shifts the rod frequency by ~0.1 %.
* Eq. 30 is consistent with Eqs. 28-29 (``d(-beta')/dx' = -dbeta/dx``) and is used as is.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.integrate import solve_ivp

from pig_exudyn.config.specs import PigConfig
from pig_exudyn.geometry import WeldBead, bead_equivalent_radius

FloatArray = np.ndarray

# ---------------------------------------------------------------------------------------------
# Sealing disc: Eqs. 10-16
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class DiscTheory:
    """Parameters of one sealing disc of n mass-block/rod segments (paper Sec. 2), SI.

    ``block_mass`` and ``rod_mass`` are per segment (length n): the paper allows ``m_i``, ``M_i``.
    """

    block_mass: tuple[float, ...]  #: m_i [kg]
    rod_mass: tuple[float, ...]  #: M_i [kg]
    rod_length: float  #: l [m], hinge to tip
    theta: float  #: [rad] angle between neighbouring rods
    k_radial: float  #: k1 [N/m]
    c_radial: float  #: c1 [N s/m]
    k_circumferential: float  #: k2 [N/m]
    c_circumferential: float  #: c2 [N s/m]
    k_axial: float  #: k3 [N m/rad]
    c_axial: float  #: c3 [N m s/rad]

    def __post_init__(self):
        if len(self.block_mass) != len(self.rod_mass) or not self.block_mass:
            raise ValueError("block_mass and rod_mass need one entry per segment")

    @property
    def n(self) -> int:
        """Number of segments."""
        return len(self.block_mass)

    @classmethod
    def uniform(
        cls,
        n: int,
        block_mass: float,
        rod_mass: float,
        rod_length: float,
        k_radial: float,
        c_radial: float,
        k_circumferential: float,
        c_circumferential: float,
        k_axial: float,
        c_axial: float,
        theta: float | None = None,
    ) -> DiscTheory:
        """n equal segments; ``theta`` defaults to ``2 pi / n`` [rad]."""
        return cls(
            (block_mass,) * n,
            (rod_mass,) * n,
            rod_length,
            2.0 * math.pi / n if theta is None else theta,
            k_radial,
            c_radial,
            k_circumferential,
            c_circumferential,
            k_axial,
            c_axial,
        )

    @classmethod
    def from_config(cls, cfg: PigConfig) -> DiscTheory:
        """The disc of a resolved configuration (all segments equal)."""
        d = cfg.disc
        return cls.uniform(
            d.segments,
            d.block_mass,
            d.rod_mass,
            d.rod_length,
            d.k_radial,
            d.c_radial,
            d.k_circumferential,
            d.c_circumferential,
            d.k_axial,
            d.c_axial,
        )


def _ring_matrix(p: DiscTheory, ring: str) -> FloatArray:
    """Radial ring stiffness pattern [-] times theta^2 (paper) or sin^2(theta/2) circulant (chord)."""
    n = p.n
    if ring == "paper":
        return p.theta**2 * np.eye(n)
    if ring == "chord":
        if n < 3:
            raise ValueError("the chord ring needs n >= 3 segments (n = 2 would join one pair twice)")
        s2 = math.sin(0.5 * p.theta) ** 2
        ring_matrix = 2.0 * np.eye(n) + np.roll(np.eye(n), 1, axis=1) + np.roll(np.eye(n), -1, axis=1)
        return s2 * ring_matrix
    raise ValueError(f"ring must be 'paper' or 'chord', not {ring!r}")


def mass_matrix(p: DiscTheory) -> FloatArray:
    """Eqs. 10-11: ``M = diag(M_i + m_i, M_i l^2 / 3)`` [kg, kg m^2], shape (2n, 2n)."""
    m = np.asarray(p.block_mass) + np.asarray(p.rod_mass)
    j = np.asarray(p.rod_mass) * p.rod_length**2 / 3.0
    return np.diag(np.concatenate([m, j]))


def damping_matrix(p: DiscTheory, ring: str = "paper") -> FloatArray:
    """Eqs. 12-13: ``C = diag(c1 + c2 theta^2, c3)`` [N s/m, N m s/rad]; ``ring`` as in :func:`stiffness_matrix`."""
    return _kelvin_matrix(p, p.c_radial, p.c_circumferential, p.c_axial, ring)


def stiffness_matrix(p: DiscTheory, ring: str = "paper") -> FloatArray:
    """Eqs. 14-15: ``K = diag(k1 + k2 theta^2, k3)`` [N/m, N m/rad].

    ``ring="chord"`` replaces ``k2 theta^2 I`` by the linearised chord ring
    ``k2 sin^2(theta/2) (2 I + S + S^T)`` (S the cyclic shift), see the module docstring.
    """
    return _kelvin_matrix(p, p.k_radial, p.k_circumferential, p.k_axial, ring)


def _kelvin_matrix(p: DiscTheory, radial: float, circumferential: float, axial: float, ring: str) -> FloatArray:
    n = p.n
    out = np.zeros((2 * n, 2 * n))
    out[:n, :n] = radial * np.eye(n) + circumferential * _ring_matrix(p, ring)
    out[n:, n:] = axial * np.eye(n)
    return out


def disc_matrices(p: DiscTheory, ring: str = "paper") -> tuple[FloatArray, FloatArray, FloatArray]:
    """M, C, K of Eq. 16, ``M q'' + C q' + K q = Q``, for ``q = [r_1..r_n, alpha_1..alpha_n]``."""
    return mass_matrix(p), damping_matrix(p, ring), stiffness_matrix(p, ring)


def natural_frequencies_hz(mass: FloatArray, stiffness: FloatArray) -> FloatArray:
    """Undamped natural frequencies [Hz], ascending: ``sqrt(eig(K, M)) / 2 pi`` (negative eigenvalues clipped to 0)."""
    eigenvalues = sla.eigh(stiffness, mass, eigvals_only=True)
    return np.sqrt(np.clip(eigenvalues, 0.0, None)) / (2.0 * math.pi)


def damped_modes(mass: FloatArray, damping: FloatArray, stiffness: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Damped natural frequencies [Hz] and damping ratios [-] of the oscillatory modes, by frequency.

    From the state-space eigenvalues ``lambda`` of ``M q'' + C q' + K q = 0``: the damped frequency
    is ``|Im lambda| / 2 pi``, the damping ratio ``-Re lambda / |lambda|``. Over-damped (real)
    eigenvalues are left out; one value is returned per conjugate pair.
    """
    n = mass.shape[0]
    minv = np.linalg.inv(mass)
    system = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ stiffness, -minv @ damping]])
    lam = np.linalg.eigvals(system)
    lam = lam[lam.imag > 1e-9 * max(1.0, float(np.max(np.abs(lam))))]
    order = np.argsort(lam.imag)
    lam = lam[order]
    return lam.imag / (2.0 * math.pi), -lam.real / np.abs(lam)


# ---------------------------------------------------------------------------------------------
# The girth-weld bead and the rod angle it imposes: Eqs. 17 and 26 (corrected)
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class BeadProfile:
    """Radial path a tip centre follows over the bead (corrected Eq. 17), SI.

    ``depth(x)`` is how far the bead pushes the tip centre in from the wall at axial position x;
    the bead crest is at ``position``. ``tip_radius = 0`` gives the bead surface itself.
    """

    height: float  #: h [m]
    length: float  #: L [m]
    position: float  #: crest x_w [m]
    tip_radius: float = 0.0  #: r_t [m]

    @property
    def equivalent_radius(self) -> float:
        """R_w = (L^2/4 + h^2) / (2 h) [m], the arc through the bead's ends and crest."""
        return bead_equivalent_radius(self.height, self.length)

    @property
    def _rho(self) -> float:
        return self.equivalent_radius + self.tip_radius

    @property
    def _centre_depth(self) -> float:
        return self.equivalent_radius - self.height + self.tip_radius

    @property
    def half_width(self) -> float:
        """Axial distance from the crest at which the tip centre's path meets the wall [m]."""
        return WeldBead(self.height, self.length, self.position).contact_half_width(self.tip_radius)

    @classmethod
    def from_config(cls, cfg: PigConfig, with_tip: bool = True) -> BeadProfile:
        """The configured bead; ``with_tip`` offsets it by the contact tip radius."""
        w = cfg.weld
        return cls(w.height, w.length, w.position, cfg.contact.tip_radius if with_tip else 0.0)

    def depth(self, x: float) -> float:
        """Delta(x) [m] >= 0."""
        s = x - self.position
        if abs(s) >= self.half_width:
            return 0.0
        return math.sqrt(self._rho**2 - s * s) - self._centre_depth

    def slope(self, x: float) -> float:
        """dDelta/dx [-] (positive on the rising flank)."""
        s = x - self.position
        if abs(s) >= self.half_width:
            return 0.0
        return -s / math.sqrt(self._rho**2 - s * s)

    def depth_of_crest_offset(self, s: float) -> float:
        """Delta at ``s`` from the crest (crest-relative form used by the rod geometry) [m]."""
        return self.depth(self.position + s)

    def depth_and_slope_on(self, x: float) -> tuple[float, float]:
        """The arc's (Delta, dDelta/dx) without the cut at the wall: smooth, negative beyond the edges.

        Used while a tip is known to be on the bead, so that an integrator's trial points just past
        an edge see the same smooth law (the switch is made at the located edge crossing).
        """
        s = x - self.position
        root = math.sqrt(max(self._rho**2 - s * s, 1e-30))
        return root - self._centre_depth, -s / root


def paper_depth_eq17(x: float, equivalent_radius: float) -> float:
    """The printed Eq. 17, ``sqrt(R_w^2 - (R_w - x)^2)`` for ``0 <= x <= 2 R_w`` [m] (see module docstring)."""
    if x <= 0.0 or x >= 2.0 * equivalent_radius:
        return 0.0
    return math.sqrt(equivalent_radius**2 - (equivalent_radius - x) ** 2)


def paper_rod_angle_eq26(x: float, equivalent_radius: float, rod_length: float) -> float:
    """The printed Eq. 26, ``arcsin(R_w/l cos(arctan((R_w - x)/l))) - arctan((R_w - x)/l)`` [rad].

    Valid as printed for ``0 <= x <= 2 R_w`` (zero outside); it jumps from ``2 arctan(R_w/l)`` to 0 at
    ``x = 2 R_w``. Kept for comparison only.
    """
    if x <= 0.0 or x >= 2.0 * equivalent_radius:
        return 0.0
    phi = math.atan((equivalent_radius - x) / rod_length)
    return math.asin(equivalent_radius / rod_length * math.cos(phi)) - phi


class RodBeadGeometry:
    """Rod angle beta(s) [rad] that keeps a rigid rod's tip centre on the bead path (corrected Eq. 26).

    The rod of length ``l`` (hinge to tip centre) is hinged at a fixed radius, its tip centre on the
    wall when the rod is radial. With the hinge at axial offset s from the crest and the rod leaning
    back by beta, the tip centre is at ``s - l sin(beta)`` and ``l (1 - cos beta)`` in from the wall,
    so ``l (1 - cos beta) = Delta(s - l sin beta)``. Both flanks are explicit in beta
    (``x_tip = -/+ sqrt(rho^2 - (c + l (1 - cos beta))^2)``, rho and c of the bead path).

    Rising flank: s(beta) is monotone; ``dbeta/ds`` falls from ``1/l`` at first touch to 0 at the
    crest. Falling flank: ``dbeta/ds`` is negative and grows without bound towards the point where
    the hinge is farthest with the tip still on the bead (the tip's circle about the hinge becomes
    tangent to the bead): an infinite transmission ratio, i.e. an infinite axial force for a finite
    Kelvin torque. The rod is therefore taken to leave the bead where ``|dbeta/ds|`` reaches
    ``1/l`` again, its value at first touch (``s_release``); beta jumps to 0 there - the printed
    Eq. 26 jumps too, at ``x = 2 R_w``. This cut is a modelling choice of this module.
    """

    def __init__(self, bead: BeadProfile, rod_length: float, samples: int = 2001):
        self.bead = bead
        self.l = rod_length
        self._rho = bead._rho
        self._c = bead._centre_depth
        h = bead.height
        if h >= rod_length:
            raise ValueError("the rod must be longer than the bead is high")
        self.beta_crest = math.acos(1.0 - h / rod_length)
        grid = np.linspace(0.0, self.beta_crest, samples)
        self._front_beta, self._front_s = grid, self._s_front(grid)
        rear_slope = np.array([self._ds_dbeta(b, 1.0) for b in grid[:-1]])
        # from the crest down, the first beta where ds/dbeta rises to -l (|dbeta/ds| = 1/l)
        k = int(np.nonzero(rear_slope <= -self.l)[0][0])
        lo, hi = grid[max(k - 1, 0)], grid[k]
        for _ in range(60):  # bisection on ds/dbeta + l, monotone between the grid points
            mid = 0.5 * (lo + hi)
            if self._ds_dbeta(mid, 1.0) <= -self.l:
                hi = mid
            else:
                lo = mid
        self.beta_release = hi
        rear = np.linspace(self.beta_release, self.beta_crest, samples)
        self._rear_beta = rear[::-1]  # beta descending from the crest, s ascending
        self._rear_s = self._s_rear(self._rear_beta)
        self.s_start = float(self._front_s[0])
        self.s_crest = float(self._front_s[-1])
        self.s_release = float(self._rear_s[-1])

    # s(beta) on the two flanks and its derivative -------------------------------------------
    def _x_tip(self, beta, sign):
        d = self.l * (1.0 - np.cos(beta))
        return sign * np.sqrt(np.clip(self._rho**2 - (self._c + d) ** 2, 0.0, None))

    def _s_front(self, beta):
        return self._x_tip(beta, -1.0) + self.l * np.sin(beta)

    def _s_rear(self, beta):
        return self._x_tip(beta, 1.0) + self.l * np.sin(beta)

    def _ds_dbeta(self, beta: float, sign: float) -> float:
        d = self.l * (1.0 - math.cos(beta))
        root = math.sqrt(max(self._rho**2 - (self._c + d) ** 2, 1e-300))
        return -sign * (self._c + d) * self.l * math.sin(beta) / root + self.l * math.cos(beta)

    def _solve(self, s: float, betas, ss, sign: float) -> float:
        beta = float(np.interp(s, ss, betas))
        for _ in range(3):  # Newton from the tabulated guess: converged to round-off
            f = float(self._x_tip(beta, sign)) + self.l * math.sin(beta) - s
            slope = self._ds_dbeta(beta, sign)
            if slope == 0.0:
                break
            beta = min(max(beta - f / slope, 0.0), self.beta_crest)
        return beta

    def angle_and_slope(self, s: float) -> tuple[float, float]:
        """(beta [rad], dbeta/ds [1/m]) for the hinge at crest offset ``s`` [m]."""
        if s <= self.s_start or s >= self.s_release:
            return 0.0, 0.0
        if s <= self.s_crest:
            beta = self._solve(s, self._front_beta, self._front_s, -1.0)
            return beta, 1.0 / self._ds_dbeta(beta, -1.0)
        beta = self._solve(s, self._rear_beta, self._rear_s, 1.0)
        return beta, 1.0 / self._ds_dbeta(beta, 1.0)

    def angle(self, s: float) -> float:
        """beta [rad] for the hinge at crest offset ``s`` [m]."""
        return self.angle_and_slope(s)[0]

    def angle_and_slope_on(self, s: float) -> tuple[float, float]:
        """(beta, dbeta/ds) with the tip on the bead, extended linearly past first touch and release.

        The smooth law an integrator sees between the located crossings (see
        :meth:`BeadProfile.depth_and_slope_on`).
        """
        if s <= self.s_start:
            return (s - self.s_start) / self.l, 1.0 / self.l
        if s >= self.s_release:
            slope = -1.0 / self.l
            return self.beta_release + slope * (s - self.s_release), slope
        return self.angle_and_slope(s)


# ---------------------------------------------------------------------------------------------
# Reduced axial models: Eqs. 17-25 (radial) and 26-34 (rod)
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PassageParameters:
    """Parameters of the reduced axial models of paper Sec. 3 (SI).

    ``offsets`` are the axial positions of the segments' contact points (hinges, rods radial)
    relative to the body coordinate x; the paper's 2-D model has four: two on the front disc, two
    on the rear.
    """

    body_mass: float  #: M [kg], everything that moves axially (body and all segments)
    segment_mass: float  #: M_i + m_i [kg]
    rod_mass: float  #: M_i [kg]
    rod_length: float  #: l [m]
    k_radial: float  #: k1 [N/m]
    c_radial: float  #: c1 [N s/m]
    k_axial: float  #: k3 [N m/rad]
    c_axial: float  #: c3 [N m s/rad]
    offsets: tuple[float, ...]  #: [m]
    bead: BeadProfile

    @property
    def rod_inertia(self) -> float:
        """M_i l^2 / 3 [kg m^2], the rod about its hinge (Eq. 27)."""
        return self.rod_mass * self.rod_length**2 / 3.0

    @classmethod
    def from_config(
        cls, cfg: PigConfig, segments_per_disc: int | None = None, with_tip: bool = True
    ) -> PassageParameters:
        """The reduced model of a configured PIG.

        ``segments_per_disc`` segments of each disc meet the ring bead together (default: all of
        them; the paper's 2-D cut has 2). The body mass includes every segment of the model.
        """
        d = cfg.disc
        n = d.segments if segments_per_disc is None else segments_per_disc
        total = cfg.body.mass + 2 * d.segments * (d.block_mass + d.rod_mass)
        offsets = (d.front_position,) * n + (d.rear_position,) * n
        return cls(
            total,
            d.block_mass + d.rod_mass,
            d.rod_mass,
            d.rod_length,
            d.k_radial,
            d.c_radial,
            d.k_axial,
            d.c_axial,
            offsets,
            BeadProfile.from_config(cfg, with_tip),
        )


@dataclass(frozen=True)
class PassageResponse:
    """Time response of a reduced axial model (SI).

    Where a segment meets or leaves the bead the force may jump; without ``t_eval`` that time is
    sampled twice, just before and just after the switch.
    """

    model: str  #: "radial" (Eqs. 17-25) or "rod" (Eqs. 26-34)
    time: FloatArray  #: [s]
    axial_position: FloatArray  #: x [m]
    axial_velocity: FloatArray  #: [m/s]
    axial_acceleration: FloatArray  #: [m/s^2]
    segment_coordinates: FloatArray  #: (n_segments, n_t): r_i [m] or alpha_i [rad]
    segment_rates: FloatArray  #: (n_segments, n_t): [m/s] or [rad/s]
    imposed: FloatArray  #: (n_segments, n_t): Delta(x) [m] or beta(x) [rad] at each segment
    method: str  #: scipy integrator
    rhs_evaluations: int


ForceFunction = Callable[[float], float]


class _Contacts:
    """Which segments are on the bead, as switched at the located crossings (breakpoints in x)."""

    def __init__(self, offsets: Sequence[float], entry: float, leave: float):
        self.on = np.zeros(len(offsets), dtype=bool)
        # (body position, segment, on) for every entry and exit, in the order the body meets them
        self.switches = sorted(
            [(entry - a, i, True) for i, a in enumerate(offsets)]
            + [(leave - a, i, False) for i, a in enumerate(offsets)]
        )

    def start(self, x0: float) -> None:
        for x, i, on in self.switches:
            if x <= x0:
                self.on[i] = on
        self.switches = [sw for sw in self.switches if sw[0] > x0]


def _radial_rhs(p: PassageParameters, force: ForceFunction | None, contacts: _Contacts):
    n = len(p.offsets)
    offsets = np.asarray(p.offsets)

    def rhs(t, y):
        x, r, v, rd = y[0], y[1 : n + 1], y[n + 1], y[n + 2 :]
        depth, slope = np.zeros(n), np.zeros(n)
        for i in np.nonzero(contacts.on)[0]:
            depth[i], slope[i] = p.bead.depth_and_slope_on(x + offsets[i])
        e = depth + r
        ed = slope * v + rd
        f = p.k_radial * e + p.c_radial * ed  # Kelvin force of each segment [N]
        drive = force(t) if force is not None else 0.0
        acc = (drive - float(np.dot(f, slope))) / p.body_mass  # Eq. 21 (corrected)
        racc = -f / p.segment_mass  # Eqs. 22-25 (corrected)
        return np.concatenate([[v], rd, [acc], racc])

    def imposed(x):
        return np.array([p.bead.depth(x + a) for a in offsets])

    return rhs, imposed


def _rod_rhs(
    p: PassageParameters,
    force: ForceFunction | None,
    inertial_coupling: bool,
    contacts: _Contacts,
    geometry: RodBeadGeometry,
):
    n = len(p.offsets)
    offsets = np.asarray(p.offsets)
    b = 0.5 * p.rod_mass * p.rod_length if inertial_coupling else 0.0
    j = p.rod_inertia

    def rhs(t, y):
        x, alpha, v, ad = y[0], y[1 : n + 1], y[n + 1], y[n + 2 :]
        beta, dbeta = np.zeros(n), np.zeros(n)
        for i in np.nonzero(contacts.on)[0]:
            beta[i], dbeta[i] = geometry.angle_and_slope_on(x + offsets[i] - p.bead.position)
        tau = p.k_axial * (alpha - beta) + p.c_axial * (ad - dbeta * v)  # Kelvin torque [N m]
        drive = force(t) if force is not None else 0.0
        # Lagrange with T = 1/2 M x'^2 + sum(1/2 J a'^2 - b cos(a) x' a'): mass matrix and rhs
        cos_a = np.cos(alpha)
        mass = np.zeros((n + 1, n + 1))
        mass[0, 0] = p.body_mass
        mass[0, 1:] = mass[1:, 0] = -b * cos_a
        mass[1:, 1:] = j * np.eye(n)
        rhs_x = drive + float(np.dot(tau, dbeta)) - b * float(np.dot(np.sin(alpha), ad * ad))  # Eq. 30
        rhs_a = -tau  # Eqs. 31-34
        acc = np.linalg.solve(mass, np.concatenate([[rhs_x], rhs_a]))
        return np.concatenate([[v], ad, acc])

    def imposed(x):
        return np.array([geometry.angle(x + a - p.bead.position) for a in offsets])

    return rhs, imposed


def _simulate(
    model: str,
    rhs,
    imposed,
    contacts: _Contacts,
    p: PassageParameters,
    velocity: float,
    end_time: float,
    x0: float,
    method: str,
    rtol: float,
    atol: float | None,
    max_step: float | None,
    t_eval: FloatArray | None,
) -> PassageResponse:
    """Integrate piecewise: each piece ends where a segment meets or leaves the bead (an event on x),
    where the contact set is switched; inside a piece the law is smooth, so the integrator never
    steps across a kink or a jump of the force."""
    if method not in ("Radau", "BDF"):
        raise ValueError(f"method must be 'Radau' or 'BDF' (implicit), not {method!r}")
    n = len(p.offsets)
    y = np.zeros(2 * n + 2)
    y[0], y[n + 1] = x0, velocity
    if max_step is None:
        # at least ~40 steps across one bead passage, so the solver cannot step over the bead
        max_step = 2.0 * p.bead.half_width / max(velocity, 1e-6) / 40.0
    if atol is None:
        atol = np.concatenate([np.full(n + 1, 1e-10), np.full(n + 1, 1e-8)])
    contacts.start(x0)
    times, states, accelerations, nfev, t = [], [], [], 0, 0.0
    while t < end_time:
        events = None
        if contacts.switches:
            target = contacts.switches[0][0]

            def reach(_t, state, target=target):
                return state[0] - target

            reach.terminal, reach.direction = True, 1.0
            events = [reach]
        piece_eval = None
        if t_eval is not None:  # a sample at a crossing belongs to the piece that ends there
            after = (t_eval > t) if times else (t_eval >= t)
            piece_eval = t_eval[after & (t_eval <= end_time)]
        solution = solve_ivp(
            rhs,
            (t, end_time),
            y,
            method=method,
            rtol=rtol,
            atol=atol,
            max_step=max_step,
            t_eval=piece_eval,
            events=events,
        )
        if solution.status < 0:
            raise RuntimeError(f"{method} failed on the {model} passage model at t = {t:.6g} s: {solution.message}")
        nfev += int(solution.nfev)
        times.append(solution.t)
        states.append(solution.y)
        accelerations.append(np.array([rhs(tk, solution.y[:, k])[n + 1] for k, tk in enumerate(solution.t)]))
        if solution.status == 1:  # a segment meets or leaves the bead: switch it, go on from there
            t, y = float(solution.t_events[0][0]), solution.y_events[0][0].copy()
            x_switch = contacts.switches[0][0]
            while contacts.switches and contacts.switches[0][0] <= x_switch:
                _, i, on = contacts.switches.pop(0)
                contacts.on[i] = on
        else:
            t = end_time
    # without t_eval the crossing time appears twice: the end of one piece, the start of the next
    time_all = np.concatenate(times)
    y_all = np.concatenate(states, axis=1)
    acc_all = np.concatenate(accelerations)
    return PassageResponse(
        model,
        time_all,
        y_all[0],
        y_all[n + 1],
        acc_all,
        y_all[1 : n + 1],
        y_all[n + 2 :],
        np.stack([imposed(x) for x in y_all[0]], axis=1),
        method,
        nfev,
    )


def simulate_radial_passage(
    p: PassageParameters,
    velocity: float,
    end_time: float,
    *,
    x0: float = 0.0,
    force: ForceFunction | None = None,
    method: str = "Radau",
    rtol: float = 1e-8,
    atol: float | None = None,
    max_step: float | None = None,
    t_eval: FloatArray | None = None,
) -> PassageResponse:
    """The PIG passing the bead with rigid rods, only the radial Kelvin elements working (Eqs. 17-25, corrected).

    Parameters
    ----------
    p : PassageParameters
        Masses, Kelvin elements, segment offsets and bead.
    velocity : float
        Initial axial velocity [m/s]; segments start at rest, unloaded.
    end_time : float
        [s]
    x0 : float
        Initial body position [m] (segment i touches the wall at ``x0 + offsets[i]``).
    force : callable, optional
        Net axial load on the body F(t) [N] (drive minus friction); default 0.
    method : {"Radau", "BDF"}
        scipy implicit integrator.
    rtol, atol, max_step : float
        Integrator tolerances [-], [SI of each state], largest step [s] (default: 1/40 of a bead passage).
    t_eval : array, optional
        Output times [s]; default the integrator's steps.

    Returns
    -------
    PassageResponse

    Raises
    ------
    RuntimeError
        The integrator failed.
    """
    half = p.bead.half_width
    contacts = _Contacts(p.offsets, p.bead.position - half, p.bead.position + half)
    rhs, imposed = _radial_rhs(p, force, contacts)
    return _simulate("radial", rhs, imposed, contacts, p, velocity, end_time, x0, method, rtol, atol, max_step, t_eval)


def simulate_rod_passage(
    p: PassageParameters,
    velocity: float,
    end_time: float,
    *,
    x0: float = 0.0,
    force: ForceFunction | None = None,
    method: str = "Radau",
    rtol: float = 1e-8,
    atol: float | None = None,
    max_step: float | None = None,
    t_eval: FloatArray | None = None,
    inertial_coupling: bool = True,
) -> PassageResponse:
    """The PIG passing the bead with rigid radial springs, only the rods turning (Eqs. 26-34, corrected).

    Same arguments as :func:`simulate_radial_passage`; ``inertial_coupling`` keeps the body-rod
    velocity coupling that Eq. 27 drops. The segment coordinates are the rod angles alpha_i [rad]
    (positive: tip leaning back), the imposed values the bead's beta(x) [rad].
    """
    geometry = RodBeadGeometry(p.bead, p.rod_length)
    contacts = _Contacts(p.offsets, p.bead.position + geometry.s_start, p.bead.position + geometry.s_release)
    rhs, imposed = _rod_rhs(p, force, inertial_coupling, contacts, geometry)
    return _simulate("rod", rhs, imposed, contacts, p, velocity, end_time, x0, method, rtol, atol, max_step, t_eval)


def passage_matrices(
    p: PassageParameters, model: str, inertial_coupling: bool = True
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """M, C, K of a reduced model linearised off the bead (tips on the wall), for ``[x, r_i | alpha_i]``."""
    n = len(p.offsets)
    mass, damping, stiffness = np.zeros((n + 1, n + 1)), np.zeros((n + 1, n + 1)), np.zeros((n + 1, n + 1))
    mass[0, 0] = p.body_mass
    if model == "radial":
        mass[1:, 1:] = p.segment_mass * np.eye(n)
        damping[1:, 1:] = p.c_radial * np.eye(n)
        stiffness[1:, 1:] = p.k_radial * np.eye(n)
    elif model == "rod":
        b = 0.5 * p.rod_mass * p.rod_length if inertial_coupling else 0.0
        mass[0, 1:] = mass[1:, 0] = -b
        mass[1:, 1:] = p.rod_inertia * np.eye(n)
        damping[1:, 1:] = p.c_axial * np.eye(n)
        stiffness[1:, 1:] = p.k_axial * np.eye(n)
    else:
        raise ValueError(f"model must be 'radial' or 'rod', not {model!r}")
    return mass, damping, stiffness


def passage_frequencies_hz(p: PassageParameters, model: str, inertial_coupling: bool = True) -> FloatArray:
    """Undamped frequencies [Hz] of a reduced model off the bead (the first, 0 Hz, is the free axial motion)."""
    mass, _, stiffness = passage_matrices(p, model, inertial_coupling)
    return natural_frequencies_hz(mass, stiffness)


# ---------------------------------------------------------------------------------------------
# Analytic estimate of the whole PIG's first modes
# ---------------------------------------------------------------------------------------------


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
