"""A bore step: the wall's radius changes over a conical taper, and a tip sphere's contacts with it (SI).

Where pipes of unequal wall thickness meet, ASME B31.4 (Fig. 434.8.6-2) and B31.8 (Appendix I, Fig.
I-5) join them by a taper no steeper than 30 degrees nor flatter than 14 degrees: the bore changes
from R0 to ``R0 + step`` over ``|step| / tan(alpha)``. The wall is then the upstream cylinder, the cone
and the downstream cylinder, meeting in a concave corner (a tip there touches two faces) and a convex
edge (a tip rolls over it). :func:`bore_step_surfaces` gives each face's and corner's contact in the
meridian plane; every contact path (the reference law, the compiled kernels, the ring) evaluates it.
Plain floats and ``math``, so the kernels compile this same code.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class BoreStep:
    """A bore step (SI): the wall's radius goes from ``radius`` to ``radius + step`` over a conical taper.

    ``step = 0`` means no step. A negative step narrows the bore (a heavier wall downstream: the
    discs are squeezed by ``-step`` more), a positive one widens it.
    """

    step: float  #: [m] change of the inner radius
    start: float  #: [m] where the taper leaves the upstream wall
    taper: float  #: [rad] the taper's angle to the pipe axis, in (0, pi/2)
    radius: float  #: [m] R0, the upstream inner radius

    @classmethod
    def from_config(cls, cfg) -> BoreStep:
        """Return the bore step of a resolved configuration.

        Parameters
        ----------
        cfg : PigConfig
            A resolved configuration (``pipe.step``, ``pipe.step_position``, ``pipe.step_taper``, its radius).

        Returns
        -------
        BoreStep
            Its step (``step = 0``: none).
        """
        p = cfg.pipe
        return cls(p.step, p.step_position, p.step_taper, p.radius)

    @property
    def exists(self) -> bool:
        """Whether the bore changes (``step != 0``)."""
        return self.step != 0.0

    @property
    def end(self) -> float:
        """[m] where the taper meets the downstream wall: ``start + |step| / tan(taper)``."""
        return self.start + abs(self.step) / math.tan(self.taper)

    def radius_at(self, x: float | np.ndarray) -> float | np.ndarray:
        """Return the wall's inner radius at axial position(s) ``x``.

        Parameters
        ----------
        x : float or numpy.ndarray
            Axial position(s) [m].

        Returns
        -------
        float or numpy.ndarray
            The radius [m]: R0 before the taper, ``R0 + step`` past it, linear between; a float for a scalar ``x``.
        """
        share = np.clip((np.asarray(x, dtype=float) - self.start) / max(self.end - self.start, 1e-300), 0.0, 1.0)
        radius = self.radius + self.step * share if self.exists else self.radius + 0.0 * share
        return float(radius) if np.ndim(x) == 0 else radius

    def contact_span(self, tip_radius: float) -> tuple[float, float]:
        """Return the tip centre's axial positions [m] where it first and last touches the taper.

        A tip sphere of radius r_t sliding on the wall meets a narrowing taper where the concave corner
        at its start comes within r_t, ``r_t tan(alpha/2)`` before it, and leaves it over the convex
        edge at its end; a widening step mirrors that. Both are the sphere's tangencies, exact.

        Parameters
        ----------
        tip_radius : float
            r_t [m].

        Returns
        -------
        (float, float)
            The first and the last touching tip-centre position [m].

        Examples
        --------
        >>> [round(1e3 * x, 4) for x in BoreStep(-2e-3, 0.1, math.radians(45.0), 0.075).contact_span(3e-3)]
        [98.7574, 102.0]
        """
        corner = tip_radius * math.tan(0.5 * self.taper)
        if self.step < 0.0:
            return self.start - corner, self.end
        return self.start, self.end + corner

    def contact_window(self, tip_x: float, tip_radius: float, velocity: float) -> tuple[float, float]:
        """Return the times at which a tip sliding at ``velocity`` from ``tip_x`` meets and leaves the taper.

        The step's counterpart of :meth:`WeldBead.contact_window` (negative times: a tip already past).

        Parameters
        ----------
        tip_x : float
            The tip centre's axial position at t = 0 [m].
        tip_radius : float
            r_t [m].
        velocity : float
            Its sliding speed [m/s], positive.

        Returns
        -------
        (float, float)
            Entry and exit times [s].
        """
        enter, leave = self.contact_span(tip_radius)
        return (enter - tip_x) / velocity, (leave - tip_x) / velocity


def bore_step_surfaces(
    x: float, r: float, tip_radius: float, radius: float, step: float, start: float, taper: float
) -> tuple[tuple[float, float, float, float], tuple[float, float, float, float]]:
    """Return a tip sphere's two nearest contacts with a stepped wall, in the meridian plane.

    The wall is the upstream cylinder (radius R0 up to ``start``), the cone and the downstream
    cylinder (``R0 + step`` from the cone's end). Each face touched pushes along its normal with the
    penetration ``r_t - distance`` of the tip centre at (x, r): a face's perpendicular distance where
    the centre projects onto it; past the face's end at a concave corner (the narrowing taper's start,
    the widening one's end: a sphere there touches both faces) the distance to the corner, continuous;
    at a convex corner (the edge a tip rolls over) the distance to the edge alone, counted once. So each
    term's penetration has a unit gradient and the force derives from the law's potential. At most two
    faces touch a tip at once (the corner's two); without a step the upstream cylinder alone.

    Parameters
    ----------
    x, r : float
        The tip centre's axial and radial position [m].
    tip_radius, radius, step, start, taper : float
        r_t [m] and the step (:class:`BoreStep`) [m, m, m, rad].

    Returns
    -------
    tuple
        Two contacts (penetration [m], normal into the pipe (n_x, n_r) [-], 1.0 on the taper or a corner
        else 0.0); a penetration <= 0 is no contact.
    """
    none = (0.0, 0.0, -1.0, 0.0)
    downstream = radius + step
    length = abs(step) / math.tan(taper) if step != 0.0 else 0.0
    end = start + length
    if x <= start - tip_radius or step == 0.0:  # the cone and its corners lie further than r_t away
        return (r + tip_radius - radius, 0.0, -1.0, 0.0), none
    if x >= end + tip_radius:
        return (r + tip_radius - downstream, 0.0, -1.0, 0.0), none
    sign = 1.0 if step > 0.0 else -1.0
    tx, tr = math.cos(taper), sign * math.sin(taper)  # the cone's tangent, downstream
    u = (x - start) * tx + (r - radius) * tr
    narrowing = step < 0.0  # its start is the concave corner, its end the convex edge (widening: the reverse)
    slant = abs(step) / math.sin(taper)
    upstream_face = (r + tip_radius - radius, 0.0, -1.0, 0.0)
    downstream_face = (r + tip_radius - downstream, 0.0, -1.0, 0.0)
    terms = (
        upstream_face if x <= start else _corner(x, r, start, radius, tip_radius, narrowing),
        _cone(x, r, start, radius, tip_radius, u, tx, tr, slant, end, downstream, step),
        downstream_face if x >= end else _corner(x, r, end, downstream, tip_radius, not narrowing),
        _corner(x, r, start, radius, tip_radius, not narrowing and x > start and u < 0.0),  # a widening's edge
        _corner(x, r, end, downstream, tip_radius, narrowing and x < end and u > slant),  # a narrowing's edge
    )
    first, second = none, none
    for term in terms:
        if term[0] > 0.0:
            if first[0] <= 0.0:
                first = term
            else:
                second = term
    return first, second


def _cone(x, r, start, radius, tip_radius, u, tx, tr, slant, end, downstream, step):
    """The taper's term: perpendicular where the centre projects onto it (normal ``(tr, -tx)`` into the
    pipe), else its concave corner's."""
    if 0.0 <= u <= slant:
        return (tip_radius - ((x - start) * tr - (r - radius) * tx), tr, -tx, 1.0)
    if u < 0.0:
        return _corner(x, r, start, radius, tip_radius, step < 0.0)
    return _corner(x, r, end, downstream, tip_radius, step > 0.0)


def _corner(x, r, corner_x, corner_r, tip_radius, active):
    """A corner's term (distance to the corner point) when ``active``, else no contact."""
    if not active:
        return (0.0, 0.0, -1.0, 0.0)
    dx, dr = x - corner_x, r - corner_r
    distance = math.sqrt(dx * dx + dr * dr)
    if distance <= 0.0:
        return (0.0, 0.0, -1.0, 0.0)
    return (tip_radius - distance, dx / distance, dr / distance, 1.0)
