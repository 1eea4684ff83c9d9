"""The girth-weld bead: the one place its geometry is written (SI units); and the sectors of a disc.

The bead is a ring of height h and axial length L on the pipe wall, crest at ``x = position``. Its
cross-section is the circular arc through the bead's two ends and its crest, of radius

    R_w = (L^2/4 + h^2) / (2 h)                                   (paper Eq. 17: 7.25 mm for 2 x 10 mm)

whose centre circle lies ``R_w - h`` outside the wall. A tip sphere of radius r_t sliding on the wall
touches the bead at an axial distance ``sqrt((R_w + r_t)^2 - (R_w - h + r_t)^2)`` from the crest; over
the bead its centre follows the arc of radius ``R_w + r_t`` (the corrected Eq. 17 of
:mod:`pig_exudyn.analysis.theory`).

A clock-dependent wall (:func:`wall_radius`, :func:`hilo_share`, :func:`clock_wall`) makes the wall
radius and the bead height functions of the clock angle ``theta = atan2(y, z)`` (0 at the top, +z,
turning towards +y, as the tips are numbered): an ovalised section
``R(theta) = R0 (1 + ovality cos(2 (theta - ovality_angle)))`` and a hi-lo weld, the bead taller by
``hilo_height`` over a clock sector whose edges ramp in over ``hilo_ramp``. Every contact path
(the reference law, the compiled kernels, the ring) evaluates them at each point's own clock angle.

A ring disc's M contact points report to the n sectors of a segment disc's tips by the shares of
:func:`sector_weights` (the model's time series, the drawings).

A line's girth welds are a train of such beads (``weld.train``, :func:`weld_beads`), metres apart:
a tip is in reach of one bead at a time, so every contact path evaluates the bead nearest to it.

A bore step (:class:`BoreStep`, ``pipe.step``) changes the wall's radius from R0 to ``R0 + step`` over
a conical taper of angle alpha, the transition ASME B31.4 (Fig. 434.8.6-2) and B31.8 (Appendix I,
Fig. I-5) prescribe where pipes of unequal wall thickness meet: a taper no steeper than 30 degrees nor
flatter than 14 degrees (:mod:`pig_exudyn.geometry.bore_step`; :func:`bore_step_surfaces` gives a tip
sphere's contacts with that wall).

Every function takes plain numbers, so the configuration, the contact law, the analytic theory and
the graphics share one definition without importing each other.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pig_exudyn.geometry.bore_step import BoreStep as BoreStep  # re-exported: one import for every feature
from pig_exudyn.geometry.bore_step import bore_step_surfaces as bore_step_surfaces


@dataclass(frozen=True)
class WeldBead:
    """A girth-weld bead (SI). ``height = 0`` means no weld."""

    height: float  #: h [m]
    length: float  #: L [m]
    position: float  #: crest x_w [m]

    @classmethod
    def from_config(cls, cfg) -> WeldBead:
        """Return the bead of a resolved configuration (anything with ``weld.height/length/position``).

        Parameters
        ----------
        cfg : PigConfig
            A resolved configuration (SI values).

        Returns
        -------
        WeldBead
            Its weld bead.
        """
        w = cfg.weld
        return cls(w.height, w.length, w.position)

    @property
    def exists(self) -> bool:
        """Whether there is a bead (``height > 0``)."""
        return self.height > 0.0

    @property
    def equivalent_radius(self) -> float:
        """R_w [m] of the arc through the bead's ends and crest (paper Eq. 17); inf without a bead."""
        return bead_equivalent_radius(self.height, self.length)

    def centre_circle_radius(self, pipe_radius: float) -> float:
        """Return the radius [m] of the circle (around the pipe axis) on which the arc's centre lies.

        Parameters
        ----------
        pipe_radius : float
            Inner radius of the pipe wall [m].

        Returns
        -------
        float
            ``pipe_radius + equivalent_radius - height`` [m].
        """
        return pipe_radius + self.equivalent_radius - self.height

    def contact_half_width(self, tip_radius: float) -> float:
        """Return the axial distance [m] from the crest at which a tip sphere on the wall first touches the bead.

        Parameters
        ----------
        tip_radius : float
            Radius of the tip sphere [m].

        Returns
        -------
        float
            The half width [m]; 0 without a bead.

        Examples
        --------
        >>> bead = WeldBead(height=0.002, length=0.01, position=0.0)
        >>> round(1e3 * bead.contact_half_width(0.005), 3)
        6.708
        """
        if not self.exists:
            return 0.0
        rw = self.equivalent_radius
        return math.sqrt((rw + tip_radius) ** 2 - (rw - self.height + tip_radius) ** 2)

    def contact_window(self, tip_x: float, tip_radius: float, velocity: float) -> tuple[float, float]:
        """Return the times [s] at which a tip sliding at ``velocity`` from ``tip_x`` enters and leaves the bead.

        The one prediction of when a disc meets the weld: the preload's windows, the step schedule and the
        check that a run lasts long enough all take it from here. A tip that starts past the bead gets
        negative times.

        Parameters
        ----------
        tip_x : float
            Axial position of the tip at t = 0 [m].
        tip_radius : float
            Radius of the tip sphere [m].
        velocity : float
            Axial velocity of the tip, held [m/s], positive.

        Returns
        -------
        (float, float)
            (enter, leave) [s]; both the crest's time without a bead.

        Examples
        --------
        >>> bead = WeldBead(height=0.002, length=0.01, position=0.5)
        >>> [round(t, 4) for t in bead.contact_window(0.08, 0.005, 1.5)]
        [0.2755, 0.2845]
        """
        half = self.contact_half_width(tip_radius)
        return ((self.position - half - tip_x) / velocity, (self.position + half - tip_x) / velocity)

    def height_at(self, x: float | np.ndarray) -> float | np.ndarray:
        """Return the height [m] of the bead surface above the wall at axial position ``x`` [m].

        Parameters
        ----------
        x : float or numpy.ndarray
            Axial position(s) [m].

        Returns
        -------
        float or numpy.ndarray
            Height [m] at each position, 0 outside the bead; a float for a scalar ``x``.

        Examples
        --------
        >>> bead = WeldBead(height=0.002, length=0.01, position=0.0)
        >>> bead.height_at(0.0), bead.height_at(0.01)
        (0.002, 0.0)
        """
        scalar = np.ndim(x) == 0
        if not self.exists:
            return 0.0 if scalar else np.zeros_like(np.asarray(x, dtype=float))
        rw = self.equivalent_radius
        dx = np.asarray(x, dtype=float) - self.position
        inside = np.abs(dx) < 0.5 * self.length
        height = np.where(inside, np.sqrt(np.maximum(rw * rw - dx * dx, 0.0)) - (rw - self.height), 0.0)
        height = np.maximum(height, 0.0)
        return float(height) if scalar else height


def weld_beads(cfg) -> tuple[WeldBead, ...]:
    """Return the beads a run meets, by increasing position: ``weld.train``'s, else the single bead.

    A train's beads are each ``weld.length`` long (heights of 0 included: such a bead is met by nobody
    but keeps its place in the train); without a train it is the one bead of
    :meth:`WeldBead.from_config` (also of height 0).

    Parameters
    ----------
    cfg : PigConfig
        A resolved configuration (anything with ``weld.train/height/length/position``).

    Returns
    -------
    tuple of WeldBead
        At least one bead.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> cfg = NS(weld=NS(height=0.002, length=0.01, position=0.5, train=((1.0, 0.002), (2.5, 0.003))))
    >>> [(b.position, b.height) for b in weld_beads(cfg)]
    [(1.0, 0.002), (2.5, 0.003)]
    """
    w = cfg.weld
    if not w.train:
        return (WeldBead.from_config(cfg),)
    return tuple(WeldBead(height, w.length, position) for position, height in w.train)


def bead_equivalent_radius(height: float, length: float) -> float:
    """Return R_w = (L^2/4 + h^2) / (2 h) [m] (paper Eq. 17); inf for ``height <= 0`` (no bead).

    Parameters
    ----------
    height : float
        Bead height h [m].
    length : float
        Bead length L along the pipe axis [m].

    Returns
    -------
    float
        Radius R_w of the circular arc through the bead's crest and its two feet [m].

    Examples
    --------
    >>> round(bead_equivalent_radius(0.002, 0.01), 6)
    0.00725
    >>> bead_equivalent_radius(0.0, 0.01)
    inf
    """
    if height <= 0.0:
        return math.inf
    return (0.25 * length**2 + height**2) / (2.0 * height)


def contact_reach(height: float, length: float, tip_radius: float) -> float:
    """Return the axial reach [m] of a tip's contact with the bead, either side of its crest.

    A tip sphere of radius r_t sliding on the wall first touches the bead (height h, length L, arc
    radius R_w of Eq. 17) at ``sqrt((R_w + r_t)^2 - (R_w - h + r_t)^2)`` before the crest and leaves it
    as far past it (L / 2 for a point tip: the bead's ends).

    Parameters
    ----------
    height, length : float
        The bead's height and length [m].
    tip_radius : float
        r_t [m].

    Returns
    -------
    float
        The reach [m]; 0 for no bead.

    Examples
    --------
    >>> round(1e3 * contact_reach(2e-3, 10e-3, 0.0), 3)  # the bare arc ends at the bead's ends
    5.0
    """
    if height <= 0.0:
        return 0.0
    radius = bead_equivalent_radius(height, length)
    return math.sqrt(max((radius + tip_radius) ** 2 - (radius - height + tip_radius) ** 2, 0.0))


def sector_weights(n_points: int, sectors: int) -> np.ndarray:
    """Return the share of each of M equally spaced points in each of n sectors, shape (n, M) [-].

    Point k sits at the angle ``2 pi k / M`` and stands for the arc of one point spacing about it;
    sector i is the arc of width ``2 pi / n`` centred on ``2 pi i / n`` (tip i of the segment disc);
    the columns sum to 1.
    The share is the part of the point's arc inside the sector (:mod:`pig_exudyn.model.ancf`, Sectors).

    Parameters
    ----------
    n_points : int
        M, the points equally spaced round the circle [-].
    sectors : int
        n, the sectors (the segment disc's tips) [-].

    Returns
    -------
    numpy.ndarray
        (n, M) shares [-]; a sector's value of a per-point quantity is its row times that quantity.
    """
    point = np.arange(n_points, dtype=float)[None, :]  # angles in units of the point spacing
    width = n_points / sectors
    centre = width * np.arange(sectors, dtype=float)[:, None]
    weights = np.zeros((sectors, n_points))
    for wrap in (-n_points, 0.0, n_points):  # the sectors' arcs round the circle
        low = np.maximum(point - 0.5, centre - 0.5 * width + wrap)
        high = np.minimum(point + 0.5, centre + 0.5 * width + wrap)
        weights += np.clip(high - low, 0.0, None)
    return weights


def clock_angle(y: float, z: float) -> float:
    """Return the clock angle theta [rad] of a point, in [0, 2 pi): 0 at the top (+z), turning towards +y.

    Parameters
    ----------
    y, z : float
        Transverse coordinates of the point [m].

    Returns
    -------
    float
        ``atan2(y, z)`` wrapped to [0, 2 pi) [rad]; tip i of an n-segment disc sits at ``2 pi i / n``.

    Examples
    --------
    >>> round(math.degrees(clock_angle(1.0, 0.0)), 6), round(math.degrees(clock_angle(-1.0, 0.0)), 6)
    (90.0, 270.0)
    """
    theta = math.atan2(y, z)
    if theta < 0.0:
        theta += 2.0 * math.pi
    return theta


def wall_radius(theta: float, radius: float, ovality: float, ovality_angle: float) -> tuple[float, float]:
    """Return the wall radius R(theta) [m] of an ovalised section and its slope dR/dtheta [m/rad].

    ``R(theta) = R0 (1 + ovality cos(2 (theta - ovality_angle)))``: the widest diameter at
    ``ovality_angle`` and opposite it, the narrowest a quarter turn away; ovality 0 is the round bore.

    Parameters
    ----------
    theta : float
        Clock angle [rad] (:func:`clock_angle`).
    radius : float
        R0, the nominal inner radius [m].
    ovality : float
        ``(R_max - R_min) / (2 R0)`` [-].
    ovality_angle : float
        Clock angle of the widest radius [rad].

    Returns
    -------
    (float, float)
        R [m] and dR/dtheta [m/rad].

    Examples
    --------
    >>> [round(1e3 * r, 6) for r in wall_radius(0.5 * math.pi, 0.075, 0.01, 0.0)]
    [74.25, -0.0]
    """
    phase = 2.0 * (theta - ovality_angle)
    return radius * (1.0 + ovality * math.cos(phase)), -2.0 * radius * ovality * math.sin(phase)


def hilo_share(theta: float, start: float, width: float, ramp: float) -> tuple[float, float]:
    """Return the share w(theta) [-] of the hi-lo height at clock angle theta, and dw/dtheta [1/rad].

    The sector runs from ``start`` over ``width`` (through the top when ``start + width`` passes
    2 pi). At each edge the share ramps from 0 to 1 by the cubic ``z^2 (3 - 2 z)`` over ``ramp``,
    centred on the edge (a point on an edge sees half the extra height); ``ramp = 0`` is a step.

    Parameters
    ----------
    theta : float
        Clock angle [rad].
    start : float
        Clock angle where the sector begins [rad].
    width : float
        Angular width of the sector [rad], in (0, 2 pi].
    ramp : float
        Angular width of each edge's transition [rad], at most ``width``.

    Returns
    -------
    (float, float)
        w in [0, 1] [-] and its slope [1/rad].

    Examples
    --------
    >>> [hilo_share(math.radians(a), math.radians(315.0), 0.5 * math.pi, 0.0)[0] for a in (0.0, 90.0)]
    [1.0, 0.0]
    """
    if width >= 2.0 * math.pi:
        return 1.0, 0.0
    offset = theta - (start + 0.5 * width)  # from the sector's centre, wrapped to [-pi, pi)
    offset = (offset + math.pi) % (2.0 * math.pi) - math.pi
    inside = 0.5 * width - abs(offset)  # [rad] to the nearer edge, positive inside
    if ramp <= 0.0:
        return (1.0 if inside > 0.0 else 0.0), 0.0
    z = (inside + 0.5 * ramp) / ramp
    if z <= 0.0:
        return 0.0, 0.0
    if z >= 1.0:
        return 1.0, 0.0
    slope = 6.0 * z * (1.0 - z) / ramp  # d w / d inside
    return z * z * (3.0 - 2.0 * z), (-slope if offset > 0.0 else slope)


def clock_wall(
    theta: float,
    radius: float,
    ovality: float,
    ovality_angle: float,
    height: float,
    length: float,
    hilo_height: float,
    hilo_start: float,
    hilo_width: float,
    hilo_ramp: float,
) -> tuple[float, float, float, float, float, float]:
    """Return the wall and the bead seen at clock angle theta: radii and their slopes by theta.

    The bead there has the height ``h = height + hilo_height w(theta)`` (:func:`hilo_share`), the
    equivalent radius R_w(h) of :func:`bead_equivalent_radius` and its centre circle
    ``R_c = R(theta) + R_w - h`` (:func:`wall_radius`).

    Parameters
    ----------
    theta : float
        Clock angle [rad].
    radius, ovality, ovality_angle : float
        The section (:func:`wall_radius`) [m, -, rad].
    height, length : float
        The bead's height outside the hi-lo sector and its length [m]; ``height > 0``.
    hilo_height : float
        Extra height over the sector [m].
    hilo_start, hilo_width, hilo_ramp : float
        The sector (:func:`hilo_share`) [rad].

    Returns
    -------
    (float, float, float, float, float, float)
        R [m], dR/dtheta [m/rad], R_w [m], dR_w/dtheta [m/rad], R_c [m], dR_c/dtheta [m/rad].
    """
    wall, wall_slope = wall_radius(theta, radius, ovality, ovality_angle)
    share, share_slope = hilo_share(theta, hilo_start, hilo_width, hilo_ramp)
    h = height + hilo_height * share
    bead = bead_equivalent_radius(h, length)
    height_slope = hilo_height * share_slope
    bead_slope = (0.5 - length * length / (8.0 * h * h)) * height_slope  # dR_w/dh = 1/2 - L^2 / (8 h^2)
    return wall, wall_slope, bead, bead_slope, wall + bead - h, wall_slope + bead_slope - height_slope
