"""The girth-weld bead and the rod angle it imposes: paper Eqs. 17 and 26, corrected.

The corrections (a circular segment of height h, not a half circle; the rod released where its
transmission is back at 1/l) are listed in :mod:`pig_exudyn.analysis.theory`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pig_exudyn.config.records import PigConfig
from pig_exudyn.geometry import WeldBead, bead_equivalent_radius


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
