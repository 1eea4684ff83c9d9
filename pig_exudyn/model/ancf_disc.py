"""The sealing disc as a flexible ANCF ring (``disc.model: ancf_ring``), beside the segment disc.

The ring is the disc's rim: a closed ring of ``N = disc.ancf.elements`` Exudyn 3D
``ObjectANCFCable`` elements on ``NodePointSlope1`` nodes (position r and slope r' = dr/ds, s the
reference arc length). Element i joins nodes i and (i + 1) mod N, so the first node is the last
node and position and slope are continuous round the ring. The free ring is a circle of centreline
radius ``R = R_pipe + interference - r_tip`` (the segment disc's free tip-sphere centres) in the
disc plane; each element is an arc of length ``L = 2 pi R / N`` whose nodal slopes are the tangents,
sized so that the cubic follows the circle closely (:func:`arc_slope_factor`), and
``strainIsRelativeToReference = 1`` makes that curved Hermite arc the stress-free state.

Section and material
--------------------
A polyurethane section of width b (axial) and thickness t (radial) gives ``EA = E b t``,
``rho A``, and ``EI = E b t^3 / 12`` for the in-plane (radial) bending. The 3D cable has only ONE
bending stiffness (it treats the section as isotropic) and no torsion: its bending energy is
``1/2 EI |kappa - kappa_ref|^2`` with the curvature vector ``kappa = r' x r'' / |r'|^2`` in
global components. A rim whose axial bending (``t b^3 / 12``) differs from its radial bending
(``b t^3 / 12``, e.g. 4x for a 10 x 20 mm lip) cannot be represented, so the section is chosen
square (b = t: both bending stiffnesses equal, the one EI right in both planes) and sized for the
hoop stiffness the weld passage loads first (below). What is left out of plane:

* in plane, the ring is the classic extensible curved Euler-Bernoulli beam; its n-diameter
  frequencies tend to ``f_n = 1/(2 pi) sqrt(EI / (rho A R^4)) n (n^2 - 1) / sqrt(n^2 + 1)`` for
  EA -> inf (exact 2 x 2 eigenproblem with EA: :func:`in_plane_frequency`);
* out of plane, a Kirchhoff ring would give ``omega^2 = EI n^2 (n^2-1)^2 / (rho A R^4 (n^2 +
  EI/GJ))`` - torsion enters, and with GJ = 0 all out-of-plane modes would have zero frequency. The
  cable has neither a twist nor a GJ: linearising its curvature vector for an axial displacement
  w(phi) of the ring gives ``Delta kappa = (-w_phiphi e_r + w_phi e_t) / R^2``, hence
  ``omega_n^2 = EI n^2 (n^2 + 1) / (rho A R^4)`` (:func:`out_of_plane_frequency`), above both
  Kirchhoff limits, and even n = 1 - a rigid tilt of the ring - is resisted (2 pi EI / R [N m/rad];
  the kappa_ref it compares with does not turn with the ring). With the paper's disc that tilt
  stiffness is ~2 % of the axial suspension's, and the axial response of the rim is carried by the
  suspension (k3), not by the ring's out-of-plane bending.

Suspension (replaces k1/c1 and k3/c3) and hoop stiffness (replaces k2/c2)
--------------------------------------------------------------------------
In the segment disc (paper Sec. 2), a rigid radial displacement delta of the rim - every tip moved
radially by delta, no rod turning - compresses each of the n radial springs: ``n k1 delta`` in
total (plus the circumferential springs' ``4 k2 sin^2(pi/n) delta`` per segment, which the ring's
own hoop stiffness ``EA / R^2`` per length replaces). A rigid axial displacement u of the rim turns
every rod by ``alpha = u / l`` (l the rod length, hinge to tip), whose hinge spring k3 then holds
the tip with ``k3 alpha / l = (k3 / l^2) u``: ``n k3 / l^2`` in total. Spread evenly round the
circumference 2 pi R, the ring hangs on the PIG body by distributed spring-dampers of

    k_r = n k1 / (2 pi R),  c_r = n c1 / (2 pi R)              radial     [N/m^2, N s/m^2]
    k_a = n k3 / (l^2 2 pi R),  c_a = n c3 / (l^2 2 pi R)      axial

per unit length, so that both rigid displacements see exactly the segment disc's k1 and k3. Beyond
the linear stiffness, each point hangs like a massless segment: an anchor on the body (the point's
free position), a radial slide s on ``k_r``/``c_r`` and a lean alpha on ``n k3 / (2 pi R)`` of a rod
of length l, so that a point displaced axially by u_a leans by ``alpha = asin(u_a / l)`` and drops
radially by ``l (1 - cos alpha)``, as a rod tip does (:class:`RingElement`). This keeps the
segment disc's lip kinematics - under the sliding friction the rods lean back ~0.08 rad and lose
~20 % of the interference; without it the ring's drag came out 22 % above the segment disc's. The
tangential direction gets the radial values (assumption: the segment disc's blocks are held
tangentially by their prismatic joints; the ring gets a finite, in-plane isotropic suspension).
The displacements are taken in the body's frame, so the suspension is a potential of the body's
pose and the point (its torque on the body included) and the energy balance is exact. Each of the
M contact points (below) carries ``2 pi R / M`` of it.

The ring's hoop stiffness replaces k2: the shipped section (paper set) is sized so that
``EA / R^2 = n 4 k2 sin^2(pi/n) / (2 pi R)``, i.e. ``EA = 2 n k2 sin^2(pi/n) R / pi`` - a
uniformly compressed ring then has the segment disc's stiffness and, without friction, its preload
(paper set: 176.7 against 176.9 N per disc). Sliding, they differ by where the hoop stiffness acts
- on the rods' centres (k2) or on the rim itself (the ring) - which leaning rods load differently
(half the lever, half the drop): the steady drag is 76.4 N against 71.9 N (without k2 and hoop
stiffness the two agree to 0.1 %, with a 10x stiffer k3 to 0.1 %).
The ring's internal damping replaces c2 with the same ratio: ``d_eps = (c2/k2) EA`` and
``d_kappa = (c2/k2) EI`` (Exudyn's axial and bending damping).

Contact
-------
Exudyn's cable contacts push a cable away from a circle (a pulley) and cannot hold a ring pressed
outward against a bore. The ring instead carries the segment disc's contact law family
(:mod:`pig_exudyn.model.contact`: wall + weld bead, friction) at M = N * ``points_per_element``
points along its centreline - the nodes and points inside the elements at local coordinates
``k L / points_per_element`` - each a sphere of ``contact.tip_radius`` like a rod tip. Their
positions come from the cable's cubic Hermite shape functions ``p = S(x) q_e`` and their forces
act on the nodal coordinates as ``S^T f``. The ring's contact is a line contact: each point takes
the stiffness and damping of the n tips spread over the M points (``contact.stiffness`` and
``contact.damping`` times n / M), so a uniformly pressed rim sees the segment disc's total contact
stiffness. The points must lie closer than the bead is long (``weld.length``); the configuration
refuses a coarser mesh (:mod:`pig_exudyn.config.specs`). The suspension and the contact of all
points of one ring are evaluated in ONE compiled call per right-hand side: an ``ObjectGenericODE2``
over the body's node and the ring's nodes whose ``forceUserFunction`` runs a Numba kernel (the
suspension kinematics above and the contact-law family of
:mod:`pig_exudyn.model.contact_vectorised`, whose per-tip kernel it calls for each point), and
whose constant force vector is the ring's consistent gravity load.

Energy
------
The cable has no energy outputs; :func:`ring_energy_series` forms them from the item's recorded
coordinates with the element's own formulas: kinetic ``1/2 q_t^T M q_t`` (consistent Hermite mass
matrix), strain energy ``int 1/2 EA (eps - eps_ref)^2 + 1/2 EI |kappa - kappa_ref|^2`` with
Exudyn's Gauss rules (5 points axial, 3 bending), gravity, the suspension's potential, and the
dissipation of the internal damping and of the suspension's dampers. The contact terms come from
the contact law (:func:`ring_contact_series`).

Sectors
-------
The time series has one normal force per rod tip of a segment disc; a ring disc gives one per
sector instead, n = ``disc.segments`` of them, so that the tips' columns and lift-off metrics read
the same for both models. Sector i is the arc of angular width 2 pi / n centred on the angle of
tip i, ``2 pi i / n`` from +z towards +y. Point k (at ``2 pi k / M``) stands for the arc of one
point spacing about it and counts towards each sector with the share of that arc lying in the
sector (:func:`sector_weights`): with M a multiple of n, as in every shipped mesh, a point on a
sector boundary counts half to each side and every other point wholly to its own. A sector's
normal force is the weighted sum over its points, so the sectors sum to the disc's normal force,
and it is zero - the sector is off the wall - when none of its points touches.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import exudyn as exu
import exudyn.itemInterface as eii
import numba
import numpy as np

from pig_exudyn.config.specs import PigConfig
from pig_exudyn.model.contact import ContactLaw
from pig_exudyn.model.contact_vectorised import (
    FD_FLOOR,
    FD_RELATIVE,
    TipContacts,
    _tip_contact,
    evaluate_tips,
    law_parameters,
)

OV = exu.OutputVariableType

#: Gauss-Legendre rules of Exudyn's cable (``useReducedOrderIntegration = 0``): order 9 (5 points)
#: for the axial strain, order 5 (3 points) for the curvature.
AXIAL_GAUSS = np.polynomial.legendre.leggauss(5)
BENDING_GAUSS = np.polynomial.legendre.leggauss(3)


# ---------------------------------------------------------------- parameters


@dataclass(frozen=True)
class RingSection:
    """Cross-section and material of the ring (SI)."""

    axial_stiffness: float  #: EA [N]
    bending_stiffness: float  #: EI [N m^2], the cable's one bending stiffness
    mass_per_length: float  #: rho A [kg/m]
    axial_damping: float  #: d_eps [N s] (Exudyn's axialDamping)
    bending_damping: float  #: d_kappa [N m^2 s] (Exudyn's bendingDamping)


@dataclass(frozen=True)
class RingSuspension:
    """The segment disc's block-and-rod suspension per unit ring length (SI), massless.

    ``k_radial``/``c_radial`` act on the block's radial slide s, ``k_hinge``/``c_hinge`` on the rod's
    lean alpha about the tangential axis, ``lever`` is the rod length l (hinge to rim point); the
    tangential direction takes the radial values on the displacement itself.
    """

    k_radial: float  #: n k1 / (2 pi R) [N/m^2]
    c_radial: float  #: n c1 / (2 pi R) [N s/m^2]
    k_hinge: float  #: n k3 / (2 pi R) [N m/rad per m]; axially k_hinge / l^2 [N/m^2] for small leans
    c_hinge: float  #: n c3 / (2 pi R) [N m s/rad per m]
    lever: float  #: l [m]

    @property
    def k_axial(self) -> float:
        """Small-lean axial stiffness per length ``n k3 / (l^2 2 pi R)`` [N/m^2]."""
        return self.k_hinge / self.lever**2


def ring_radius(cfg: PigConfig) -> float:
    """Centreline radius R [m] of the free ring (its contact spheres reach bore + interference)."""
    return cfg.disc.ancf.radius(cfg.pipe.radius, cfg.disc.interference, cfg.contact.tip_radius)


def ring_section(cfg: PigConfig) -> RingSection:
    """EA, EI (in-plane, ``b t^3/12``), rho A and the internal damping (ratio c2/k2) of ``cfg``'s ring."""
    d, a = cfg.disc, cfg.disc.ancf
    area = a.width * a.thickness
    ea = a.youngs_modulus * area
    ei = a.youngs_modulus * a.width * a.thickness**3 / 12.0
    ratio = d.c_circumferential / d.k_circumferential if d.k_circumferential > 0.0 else 0.0
    return RingSection(ea, ei, a.density * area, ratio * ea, ratio * ei)


def ring_suspension(cfg: PigConfig) -> RingSuspension:
    """Per-length suspension of the ring from Table 1's k1/c1 and k3/c3 (module docstring)."""
    d = cfg.disc
    per_length = d.segments / (2.0 * math.pi * ring_radius(cfg))
    return RingSuspension(
        per_length * d.k_radial, per_length * d.c_radial, per_length * d.k_axial, per_length * d.c_axial, d.rod_length
    )


def ring_contact_law(cfg: PigConfig) -> ContactLaw:
    """The contact law of one ring point: the tip law with stiffness and damping times n_segments / M."""
    law = ContactLaw(cfg)
    weight = cfg.disc.segments / (cfg.disc.ancf.elements * cfg.disc.ancf.points_per_element)
    law.stiffness *= weight
    law.damping *= weight
    return law


# ---------------------------------------------------------------- analytic references


def in_plane_frequency(n: int, section: RingSection, radius: float) -> float:
    """Lowest in-plane frequency [Hz] of the free ring with n nodal diameters (n >= 2), EA included.

    Extensible curved Euler-Bernoulli ring (the cable's continuum limit): hoop strain
    ``(u_phi + w)/R``, curvature change ``(u_phi - w_phiphi)/R^2``; with ``w = W cos(n phi)``,
    ``u = U sin(n phi)`` the 2 x 2 eigenproblem below. For EA -> inf it tends to
    ``sqrt(EI/(rho A R^4)) n (n^2 - 1) / sqrt(n^2 + 1) / (2 pi)``.
    """
    ea, ei, mass = section.axial_stiffness, section.bending_stiffness, section.mass_per_length
    stiffness = ea / radius**2 * np.array([[n * n, n], [n, 1.0]]) + ei * n * n / radius**4 * np.array(
        [[1.0, n], [n, n * n]]
    )
    return float(math.sqrt(np.linalg.eigvalsh(stiffness / mass)[0]) / (2.0 * math.pi))


def in_plane_frequency_inextensible(n: int, section: RingSection, radius: float) -> float:
    """``f_n = 1/(2 pi) sqrt(EI/(rho A R^4)) n (n^2-1)/sqrt(n^2+1)`` [Hz]: the classic inextensible ring."""
    base = math.sqrt(section.bending_stiffness / (section.mass_per_length * radius**4)) / (2.0 * math.pi)
    return base * n * (n * n - 1) / math.sqrt(n * n + 1)


def out_of_plane_frequency(n: int, section: RingSection, radius: float) -> float:
    """Out-of-plane frequency [Hz] with n nodal diameters of a free ring of Exudyn 3D cables.

    ``omega^2 = EI n^2 (n^2 + 1) / (rho A R^4)`` - no torsion (see the module docstring); n = 1 is
    the ring's rigid tilt, resisted by the global-frame reference curvature.
    """
    base = math.sqrt(section.bending_stiffness / (section.mass_per_length * radius**4)) / (2.0 * math.pi)
    return base * n * math.sqrt(n * n + 1)


def uniform_pressure_deflection(pressure: float, section: RingSection, radius: float) -> float:
    """Radial displacement [m] of a free thin ring under a uniform radial line load ``pressure`` [N/m].

    Hoop force ``N = p R``, strain ``N / EA``: ``delta = p R^2 / EA`` (the cable's material curvature
    measure does not change under a uniform expansion, so bending takes no part).
    """
    return pressure * radius**2 / section.axial_stiffness


# ---------------------------------------------------------------- Hermite shape functions


def hermite(xi: np.ndarray, length: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cubic Hermite shape functions of the cable and their first two derivatives in x = xi L.

    Parameters
    ----------
    xi : numpy.ndarray
        Local coordinates x / L in [0, 1].
    length : float
        Element length L [m].

    Returns
    -------
    (S, S_x, S_xx) : numpy.ndarray, each of shape ``xi.shape + (4,)``
        For the coordinates (r_0, r'_0, r_1, r'_1), as in Exudyn's ``ObjectANCFCable`` [-, 1/m, 1/m^2].
    """
    x = np.asarray(xi, dtype=float)
    s = np.stack(
        [
            1.0 - 3.0 * x**2 + 2.0 * x**3,
            length * (x - 2.0 * x**2 + x**3),
            3.0 * x**2 - 2.0 * x**3,
            length * (x**3 - x**2),
        ],
        axis=-1,
    )
    s_x = np.stack(
        [
            (-6.0 * x + 6.0 * x**2) / length,
            1.0 - 4.0 * x + 3.0 * x**2,
            (6.0 * x - 6.0 * x**2) / length,
            -2.0 * x + 3.0 * x**2,
        ],
        axis=-1,
    )
    s_xx = np.stack(
        [
            (12.0 * x - 6.0) / length**2,
            (6.0 * x - 4.0) / length,
            (6.0 - 12.0 * x) / length**2,
            (6.0 * x - 2.0) / length,
        ],
        axis=-1,
    )
    return s, s_x, s_xx


def hermite_mass_matrix(length: float, mass_per_length: float) -> np.ndarray:
    """Consistent 4 x 4 mass matrix ``rho A int S^T S dx`` [kg, kg m, kg m^2] of one element (per direction)."""
    L = length
    return (
        mass_per_length
        * L
        / 420.0
        * np.array(
            [
                [156.0, 22.0 * L, 54.0, -13.0 * L],
                [22.0 * L, 4.0 * L * L, 13.0 * L, -3.0 * L * L],
                [54.0, 13.0 * L, 156.0, -22.0 * L],
                [-13.0 * L, -3.0 * L * L, -22.0 * L, 4.0 * L * L],
            ]
        )
    )


# ---------------------------------------------------------------- ring mesh


def arc_slope_factor(angle: float) -> float:
    """Nodal slope length [-] of a cubic Hermite arc of ``angle`` [rad] that best follows its circle.

    ``4 tan(angle/4) / angle`` (the cubic Bezier circle's handles, 4/3 tan(angle/4) R, in Hermite form
    over the arc length R angle): the arc's midpoint then lies on the circle, off it by 1e-6 R at
    45 deg between, where unit slopes put it 1e-3 R inside - 0.07 mm of a 0.5 mm interference at 8
    elements. 1 + angle^2/48 + ... -> 1 as the mesh is refined.
    """
    return 4.0 * math.tan(0.25 * angle) / angle


@dataclass(frozen=True)
class RingMesh:
    """Geometry of a closed ring of N cable elements in the plane ``x = x_plane``, and its M points.

    Node i sits at angle ``phi_i = 2 pi i / N`` from +z towards +y (the segment disc's angles).
    Coordinates are ordered as Exudyn's: node by node, position then slope. ``weights`` maps the
    stacked nodal positions and slopes, shape (2N, 3), to the point positions: ``p = weights @ Y``.
    """

    elements: int
    radius: float  #: R [m]
    x_plane: float  #: [m]
    reference: np.ndarray  #: (N, 6) free nodal coordinates [m, -]
    point_element: np.ndarray  #: (M,) element of each point
    point_xi: np.ndarray  #: (M,) local coordinate x / L of each point
    weights: np.ndarray  #: (M, 2N) Hermite weights (positions, then slopes)

    @classmethod
    def circle(cls, elements: int, points_per_element: int, radius: float, x_plane: float) -> RingMesh:
        """The free ring: nodes on the circle, unit tangents as slopes, ``points_per_element`` points per element."""
        phi = 2.0 * np.pi * np.arange(elements) / elements
        radial = np.column_stack([np.zeros(elements), np.sin(phi), np.cos(phi)])
        tangent = np.column_stack([np.zeros(elements), np.cos(phi), -np.sin(phi)])
        position = radial * radius + np.array([x_plane, 0.0, 0.0])
        reference = np.hstack([position, arc_slope_factor(2.0 * np.pi / elements) * tangent])
        point_element = np.repeat(np.arange(elements), points_per_element)
        point_xi = np.tile(np.arange(points_per_element) / points_per_element, elements)
        length = 2.0 * np.pi * radius / elements
        shape, _, _ = hermite(point_xi, length)
        weights = np.zeros((len(point_xi), 2 * elements))
        rows = np.arange(len(point_xi))
        first, second = point_element, (point_element + 1) % elements
        for column, s in (
            (first, shape[:, 0]),
            (elements + first, shape[:, 1]),
            (second, shape[:, 2]),
            (elements + second, shape[:, 3]),
        ):
            np.add.at(weights, (rows, column), s)
        return cls(elements, radius, x_plane, reference, point_element, point_xi, weights)

    @property
    def element_length(self) -> float:
        """L = 2 pi R / N [m] (the arc of each element)."""
        return 2.0 * math.pi * self.radius / self.elements

    @property
    def n_points(self) -> int:
        return len(self.point_xi)

    @property
    def n_coordinates(self) -> int:
        return 6 * self.elements

    @property
    def point_spacing(self) -> float:
        """Arc length [m] each point stands for."""
        return 2.0 * math.pi * self.radius / self.n_points

    def reference_points(self) -> np.ndarray:
        """Free positions of the points, (M, 3) [m]."""
        return self.points(self.reference)

    def points(self, coordinates: np.ndarray) -> np.ndarray:
        """Point positions (or velocities) from nodal coordinates of shape ``(..., N, 6)`` -> ``(..., M, 3)``."""
        stacked = np.concatenate([coordinates[..., :3], coordinates[..., 3:]], axis=-2)  # (..., 2N, 3)
        return np.matmul(self.weights, stacked)

    def generalised(self, point_forces: np.ndarray) -> np.ndarray:
        """Nodal generalised forces ``S^T f`` (6N,) of point forces (M, 3) [N]."""
        stacked = self.weights.T @ point_forces  # (2N, 3)
        return np.hstack([stacked[: self.elements], stacked[self.elements :]]).ravel()

    def element_coordinates(self, coordinates: np.ndarray) -> np.ndarray:
        """``(..., N, 6)`` nodal -> ``(..., N, 4, 3)`` per element (r_0, r'_0, r_1, r'_1)."""
        following = np.roll(coordinates, -1, axis=-2)
        return np.stack([coordinates[..., :3], coordinates[..., 3:], following[..., :3], following[..., 3:]], axis=-2)

    def consistent_load(self, line_load: np.ndarray) -> np.ndarray:
        """Nodal forces (6N,) of a constant line load [N/m] on every element (gravity: rho A g)."""
        L = self.element_length
        per_element = np.array([L / 2.0, L * L / 12.0, L / 2.0, -L * L / 12.0])  # int S dx
        out = np.zeros((self.elements, 6))
        following = (np.arange(self.elements) + 1) % self.elements
        for e in range(self.elements):
            out[e, :3] += per_element[0] * line_load
            out[e, 3:] += per_element[1] * line_load
            out[following[e], :3] += per_element[2] * line_load
            out[following[e], 3:] += per_element[3] * line_load
        return out.ravel()


# ---------------------------------------------------------------- the cable's strain measures


def _element_derivatives(mesh: RingMesh, elements: np.ndarray, gauss) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """r' and r'' at the Gauss points of every element, shapes ``(..., N, G, 3)``, and the weights (G,) [m]."""
    points, weights = gauss
    length = mesh.element_length
    _, s_x, s_xx = hermite(0.5 * (points + 1.0), length)  # Exudyn maps [-1, 1] onto [0, L]
    r_x = np.einsum("gk,...nkd->...ngd", s_x, elements)
    r_xx = np.einsum("gk,...nkd->...ngd", s_xx, elements)
    return r_x, r_xx, 0.5 * length * weights


def _axial_strain(r_x: np.ndarray) -> np.ndarray:
    return np.linalg.norm(r_x, axis=-1) - 1.0


def _curvature(r_x: np.ndarray, r_xx: np.ndarray) -> np.ndarray:
    """The cable's material curvature vector ``r' x r'' / |r'|^2`` [1/m] (global components)."""
    return np.cross(r_x, r_xx) / np.sum(r_x * r_x, axis=-1, keepdims=True)


def strain_energy(mesh: RingMesh, section: RingSection, coordinates: np.ndarray) -> np.ndarray:
    """Strain energy [J] of the ring, ``int 1/2 EA (eps - eps_ref)^2 + 1/2 EI |kappa - kappa_ref|^2 dx``.

    Parameters
    ----------
    coordinates : numpy.ndarray
        Total (reference + displacement) nodal coordinates, shape ``(..., N, 6)``.

    Returns
    -------
    numpy.ndarray of shape ``(...)``
        With Exudyn's quadrature, so that its elastic forces are exactly this energy's gradient.
    """
    elements = mesh.element_coordinates(coordinates)
    reference = mesh.element_coordinates(mesh.reference)
    r_x, _, w = _element_derivatives(mesh, elements, AXIAL_GAUSS)
    r_x0, _, _ = _element_derivatives(mesh, reference, AXIAL_GAUSS)
    strain = _axial_strain(r_x) - _axial_strain(r_x0)
    axial = 0.5 * section.axial_stiffness * np.einsum("...ng,g->...", strain**2, w)
    r_x, r_xx, w = _element_derivatives(mesh, elements, BENDING_GAUSS)
    r_x0, r_xx0, _ = _element_derivatives(mesh, reference, BENDING_GAUSS)
    change = _curvature(r_x, r_xx) - _curvature(r_x0, r_xx0)
    bending = 0.5 * section.bending_stiffness * np.einsum("...ngd,g->...", change**2, w)
    return axial + bending


def internal_dissipation_power(
    mesh: RingMesh, section: RingSection, coordinates: np.ndarray, velocities: np.ndarray
) -> np.ndarray:
    """Power [W] >= 0 of the cable's axial and bending damping, ``int d_eps eps_t^2 + d_kappa |kappa_t|^2 dx``.

    ``coordinates`` (total) and ``velocities`` have shape ``(..., N, 6)``; the rates are Exudyn's:
    ``eps_t = r'.r'_t / |r'|`` and ``kappa_t = (f_t g - f g_t) / g^2`` with ``f = r' x r''``, ``g = |r'|^2``.
    """
    elements = mesh.element_coordinates(coordinates)
    rates = mesh.element_coordinates(velocities)
    r_x, _, w = _element_derivatives(mesh, elements, AXIAL_GAUSS)
    v_x, _, _ = _element_derivatives(mesh, rates, AXIAL_GAUSS)
    strain_rate = np.sum(r_x * v_x, axis=-1) / np.linalg.norm(r_x, axis=-1)
    power = section.axial_damping * np.einsum("...ng,g->...", strain_rate**2, w)
    r_x, r_xx, w = _element_derivatives(mesh, elements, BENDING_GAUSS)
    v_x, v_xx, _ = _element_derivatives(mesh, rates, BENDING_GAUSS)
    f = np.cross(r_x, r_xx)
    f_t = np.cross(v_x, r_xx) + np.cross(r_x, v_xx)
    g = np.sum(r_x * r_x, axis=-1, keepdims=True)
    g_t = 2.0 * np.sum(r_x * v_x, axis=-1, keepdims=True)
    curvature_rate = (f_t * g - f * g_t) / g**2
    return power + section.bending_damping * np.einsum("...ngd,g->...", curvature_rate**2, w)


def kinetic_energy(mesh: RingMesh, section: RingSection, velocities: np.ndarray) -> np.ndarray:
    """Kinetic energy [J] ``1/2 q_t^T M q_t`` of the ring from nodal velocities ``(..., N, 6)``."""
    mass = hermite_mass_matrix(mesh.element_length, section.mass_per_length)
    rates = mesh.element_coordinates(velocities)  # (..., N, 4, 3)
    return 0.5 * np.einsum("...nkd,kl,...nld->...", rates, mass, rates)


# ---------------------------------------------------------------- contact of many points


def evaluate_points(law: ContactLaw, positions: np.ndarray, velocities: np.ndarray) -> TipContacts:
    """The contact law on many point spheres at once (the compiled law family of ``contact_vectorised``).

    Returns a ``TipContacts`` of shape ``positions.shape[:-1]``.
    """
    return evaluate_tips(law, positions, velocities)


# ---------------------------------------------------------------- the body's pose (Exudyn Rxyz nodes)


def rxyz_rotation(angles: np.ndarray) -> np.ndarray:
    """``A = Rx(a) Ry(b) Rz(c)`` of Tait-Bryan angles ``(..., 3)`` [rad] -> ``(..., 3, 3)``."""
    a, b, c = np.moveaxis(np.asarray(angles, dtype=float), -1, 0)
    ca, sa, cb, sb, cc, sc = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(c), np.sin(c)
    rows = [
        [cb * cc, -cb * sc, sb],
        [sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb],
        [-ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb],
    ]
    return np.stack([np.stack(row, axis=-1) for row in rows], axis=-2)


def rxyz_local_rates(angles: np.ndarray) -> np.ndarray:
    """``G_local`` of Rxyz angles ``(..., 3)``: body-frame angular velocity ``omega_local = G_local angles_t``."""
    a, b, c = np.moveaxis(np.asarray(angles, dtype=float), -1, 0)
    cb, sb, cc, sc = np.cos(b), np.sin(b), np.cos(c), np.sin(c)
    zero, one = np.zeros_like(b), np.ones_like(b)
    rows = [[cb * cc, sc, zero], [-cb * sc, cc, zero], [sb, zero, one]]
    return np.stack([np.stack(row, axis=-1) for row in rows], axis=-2)


# ---------------------------------------------------------------- suspension of the points


@dataclass(frozen=True)
class SuspensionState:
    """The suspension of every point (leading shape ``S`` of the states given to :meth:`RingElement.suspension`)."""

    gradient: np.ndarray  #: (S, M, 3) dU/du + dD/du_t in the body frame [N]
    local_offset: np.ndarray  #: (S, M, 3) point minus body reference point, body frame [m]
    potential_energy: np.ndarray  #: (S,) [J]
    dissipation_power: np.ndarray  #: (S,) [W]


@numba.njit(cache=True)
def _ring_forces(q, q_t, reference, point_element, shape, anchors, radial, tangential, suspension, law, out):
    """Generalised suspension + contact forces of one ring item into ``out`` (6 + 6N) (see :class:`RingElement`).

    ``reference`` holds the item's reference coordinates (body node, then ring nodes), ``shape`` the
    Hermite values (M, 4) of each point, ``suspension`` (K_r, C_r, K_h, C_h, l) per point, ``law``
    the contact kernel's parameters.
    """
    n = (reference.shape[0] - 6) // 6
    k_r, c_r, k_h, c_h, lever = suspension[0], suspension[1], suspension[2], suspension[3], suspension[4]
    a, b, c = reference[3] + q[3], reference[4] + q[4], reference[5] + q[5]
    ca, sa, cb, sb, cc, sc = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(c), math.sin(c)
    rot = np.empty((3, 3))  # A = Rx(a) Ry(b) Rz(c)
    rot[0, 0], rot[0, 1], rot[0, 2] = cb * cc, -cb * sc, sb
    rot[1, 0], rot[1, 1], rot[1, 2] = sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb
    rot[2, 0], rot[2, 1], rot[2, 2] = -ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb
    at, bt, ct = q_t[3], q_t[4], q_t[5]
    w = np.array([cb * cc * at + sc * bt, -cb * sc * at + cc * bt, sb * at + ct])  # omega_local = G_local psi_t
    body = np.array([reference[0] + q[0], reference[1] + q[1], reference[2] + q[2]])
    body_t = np.array([q_t[0], q_t[1], q_t[2]])
    out[:] = 0.0
    torque = np.zeros(3)
    work = np.empty((8, 3))
    p, v, d, dv, u, rate, g, pull = work[0], work[1], work[2], work[3], work[4], work[5], work[6], work[7]
    state = np.empty(7)
    for k in range(point_element.shape[0]):
        e = point_element[k]
        first, second = e, (e + 1) % n
        for i in range(3):
            p[i] = 0.0
            v[i] = 0.0
            for slot in range(4):
                o = 6 + 6 * (first if slot < 2 else second) + 3 * (slot % 2) + i
                p[i] += shape[k, slot] * (reference[o] + q[o])
                v[i] += shape[k, slot] * q_t[o]
            d[i] = p[i] - body[i]
            dv[i] = v[i] - body_t[i]
        for i in range(3):  # A^T d, A^T dv - omega x (A^T d)
            u[i] = rot[0, i] * d[0] + rot[1, i] * d[1] + rot[2, i] * d[2]
            rate[i] = rot[0, i] * dv[0] + rot[1, i] * dv[1] + rot[2, i] * dv[2]
        rate[0] -= w[1] * u[2] - w[2] * u[1]
        rate[1] -= w[2] * u[0] - w[0] * u[2]
        rate[2] -= w[0] * u[1] - w[1] * u[0]
        offset0, offset1, offset2 = u[0], u[1], u[2]
        u_a = u[0] - anchors[k, 0]
        u_r = (u[1] - anchors[k, 1]) * radial[k, 1] + (u[2] - anchors[k, 2]) * radial[k, 2]
        u_t = (u[1] - anchors[k, 1]) * tangential[k, 1] + (u[2] - anchors[k, 2]) * tangential[k, 2]
        v_a = rate[0]
        v_r = rate[1] * radial[k, 1] + rate[2] * radial[k, 2]
        v_t = rate[1] * tangential[k, 1] + rate[2] * tangential[k, 2]
        sin_lean = min(max(u_a / lever, -0.95), 0.95)
        cos_lean = math.sqrt(1.0 - sin_lean * sin_lean)
        lean_t = v_a / (lever * cos_lean)
        radial_force = k_r * (u_r + lever * (1.0 - cos_lean)) + c_r * (v_r + lever * sin_lean * lean_t)
        g_a = (k_h * math.asin(sin_lean) + c_h * lean_t) / (lever * cos_lean) + radial_force * sin_lean / cos_lean
        g_t = k_r * u_t + c_r * v_t
        g[0] = g_a
        g[1] = radial_force * radial[k, 1] + g_t * tangential[k, 1]
        g[2] = radial_force * radial[k, 2] + g_t * tangential[k, 2]
        for i in range(3):
            pull[i] = rot[i, 0] * g[0] + rot[i, 1] * g[1] + rot[i, 2] * g[2]
            out[i] += pull[i]
        torque[0] += offset1 * g[2] - offset2 * g[1]
        torque[1] += offset2 * g[0] - offset0 * g[2]
        torque[2] += offset0 * g[1] - offset1 * g[0]
        _tip_contact(p[0], p[1], p[2], v[0], v[1], v[2], law, state)
        for slot in range(4):
            base = 6 + 6 * (first if slot < 2 else second) + 3 * (slot % 2)
            for i in range(3):
                out[base + i] += shape[k, slot] * (state[i] - pull[i])
    out[3] += cb * cc * torque[0] - cb * sc * torque[1] + sb * torque[2]  # G_local^T torque
    out[4] += sc * torque[0] + cc * torque[1]
    out[5] += torque[2]


@numba.njit(cache=True)
def _ring_jacobian(
    q,
    q_t,
    reference,
    point_element,
    shape,
    anchors,
    radial,
    tangential,
    suspension,
    law,
    factor_q,
    factor_q_t,
    rows,
    cols,
    values,
):
    """``-(factor_q dQ/dq + factor_q_t dQ/dq_t)`` of :func:`_ring_forces` at (rows, cols), by finite differences.

    Every column is differenced (the body couples to every point); ``values`` receives the entries
    listed in ``rows``/``cols`` (the pattern of :meth:`RingElement.jacobian_pattern`).
    """
    size = q.shape[0]
    f0 = np.empty(size)
    f1 = np.empty(size)
    dense = np.zeros((size, size))
    _ring_forces(q, q_t, reference, point_element, shape, anchors, radial, tangential, suspension, law, f0)
    for is_rate in range(2):
        factor = factor_q_t if is_rate else factor_q
        if factor == 0.0:
            continue
        for col in range(size):
            qq, qq_t = q.copy(), q_t.copy()
            value = q_t[col] if is_rate else reference[col] + q[col]
            h = max(FD_RELATIVE * abs(value), FD_FLOOR)
            if is_rate:
                qq_t[col] += h
            else:
                qq[col] += h
            _ring_forces(qq, qq_t, reference, point_element, shape, anchors, radial, tangential, suspension, law, f1)
            for row in range(size):
                dense[row, col] -= factor * (f1[row] - f0[row]) / h
    for k in range(rows.shape[0]):
        values[k] = dense[rows[k], cols[k]]


class RingElement:
    """Suspension and contact of all points of one ring, as one generalised-force function.

    Its coordinates are those of the ObjectGenericODE2: the body's Rxyz node (position, Tait-Bryan
    angles; 6) first, then the ring's N slope nodes (6 each).

    Each point hangs on the body like a massless segment of the segment disc: an anchor ``a`` (the
    point's free position in the body frame), a radial slide s and a lean alpha of a rod of length l
    about the tangential axis. For the point's displacement ``u = A^T (p - x_b) - a`` (axial u_a,
    radial u_r, tangential u_t components) the rod's kinematics give ``alpha = asin(u_a / l)``,
    ``s = u_r + l (1 - cos alpha)``, and the potential and Rayleigh dissipation per point are
    ``U = 1/2 (K_r s^2 + K_h alpha^2 + K_r u_t^2)``, ``D = 1/2 (C_r s_t^2 + C_h alpha_t^2 + C_r u_t_t^2)``
    (K, C: the per-length values times the point spacing). They act on the point as ``-A g`` and on
    the body as ``+A g`` and the torque ``G_local^T sum(d_local x g)``, with ``g = dU/du + dD/du_t``.

    Parameters
    ----------
    mesh : RingMesh
    law : ContactLaw
        The law of one point (:func:`ring_contact_law`); read on every call, so the preload's
        changes to friction and sliding bias apply.
    suspension : RingSuspension
    body_reference : numpy.ndarray
        (6,) reference coordinates of the body node (position [m], angles [rad]; angles zero).
    """

    def __init__(self, mesh: RingMesh, law: ContactLaw, suspension: RingSuspension, body_reference: np.ndarray):
        self.mesh = mesh
        self.law = law
        self.suspension_law = suspension
        self.body_reference = np.asarray(body_reference, dtype=float)
        self.anchors = mesh.reference_points() - self.body_reference[:3]  # the body frame is the global one at rest
        phi = 2.0 * np.pi * (mesh.point_element + mesh.point_xi) / mesh.elements
        self.radial = np.column_stack([np.zeros_like(phi), np.sin(phi), np.cos(phi)])
        self.tangential = np.column_stack([np.zeros_like(phi), np.cos(phi), -np.sin(phi)])
        ds = mesh.point_spacing
        self.k_radial, self.c_radial = ds * suspension.k_radial, ds * suspension.c_radial
        self.k_hinge, self.c_hinge = ds * suspension.k_hinge, ds * suspension.c_hinge
        self._reference = np.concatenate([self.body_reference, mesh.reference.ravel()])
        self._shape = np.ascontiguousarray(hermite(mesh.point_xi, mesh.element_length)[0])
        self._suspension = np.array([self.k_radial, self.c_radial, self.k_hinge, self.c_hinge, suspension.lever])
        self._pattern = None

    # -- states from coordinates (one state or many samples: leading dimensions)
    def split(self, q_total: np.ndarray, q_t: np.ndarray):
        """Body pose and ring nodes from total coordinates and velocities ``(..., 6 + 6N)``."""
        n = self.mesh.elements
        body, body_t = q_total[..., :6], q_t[..., :6]
        rotation = rxyz_rotation(body[..., 3:])
        omega_local = np.einsum("...ij,...j->...i", rxyz_local_rates(body[..., 3:]), body_t[..., 3:])
        nodes = q_total[..., 6:].reshape(q_total.shape[:-1] + (n, 6))
        nodes_t = q_t[..., 6:].reshape(q_t.shape[:-1] + (n, 6))
        return body[..., :3], body_t[..., :3], rotation, omega_local, nodes, nodes_t

    def suspension(self, positions, velocities, body_position, body_velocity, rotation, omega_local) -> SuspensionState:
        """The suspension of points at ``positions``/``velocities`` (..., M, 3) for a body pose (module docstring)."""
        lever = self.suspension_law.lever
        offset = np.einsum("...ji,...pj->...pi", rotation, positions - body_position[..., None, :])  # A^T d
        rate = np.einsum("...ji,...pj->...pi", rotation, velocities - body_velocity[..., None, :]) - np.cross(
            omega_local[..., None, :], offset
        )
        u = offset - self.anchors
        u_a, u_r, u_t = u[..., 0], np.sum(u * self.radial, axis=-1), np.sum(u * self.tangential, axis=-1)
        v_a, v_r, v_t = rate[..., 0], np.sum(rate * self.radial, axis=-1), np.sum(rate * self.tangential, axis=-1)
        sin_lean = np.clip(u_a / lever, -0.95, 0.95)  # a lean beyond ~70 deg is far outside the model anyway
        cos_lean = np.sqrt(1.0 - sin_lean**2)
        lean = np.arcsin(sin_lean)
        slide = u_r + lever * (1.0 - cos_lean)
        lean_t = v_a / (lever * cos_lean)
        slide_t = v_r + lever * sin_lean * lean_t
        radial_force = self.k_radial * slide + self.c_radial * slide_t
        hinge_moment = self.k_hinge * lean + self.c_hinge * lean_t
        g_a = hinge_moment / (lever * cos_lean) + radial_force * sin_lean / cos_lean
        g_t = self.k_radial * u_t + self.c_radial * v_t
        gradient = (
            g_a[..., None] * np.array([1.0, 0.0, 0.0])
            + radial_force[..., None] * self.radial
            + g_t[..., None] * self.tangential
        )
        energy = 0.5 * np.sum(self.k_radial * (slide**2 + u_t**2) + self.k_hinge * lean**2, axis=-1)
        power = np.sum(self.c_radial * (slide_t**2 + v_t**2) + self.c_hinge * lean_t**2, axis=-1)
        return SuspensionState(gradient, offset, energy, power)

    def contact(self, q: np.ndarray, q_t: np.ndarray) -> TipContacts:
        """Contact of every point (``TipContacts`` (M,)) for displacement coordinates q (6 + 6N,)."""
        q_total = self._reference + np.asarray(q, dtype=float)
        _, _, _, _, nodes, nodes_t = self.split(q_total, np.asarray(q_t, dtype=float))
        return evaluate_points(self.law, self.mesh.points(nodes), self.mesh.points(nodes_t))

    def generalised_forces(self, q: np.ndarray, q_t: np.ndarray) -> np.ndarray:
        """Generalised suspension + contact forces on (body, ring nodes), shape (6 + 6N,) [N, N m] (compiled)."""
        out = np.empty(6 + self.mesh.n_coordinates)
        _ring_forces(
            np.asarray(q, dtype=float),
            np.asarray(q_t, dtype=float),
            self._reference,
            self.mesh.point_element,
            self._shape,
            self.anchors,
            self.radial,
            self.tangential,
            self._suspension,
            law_parameters(self.law),
            out,
        )
        return out

    def generalised_forces_numpy(self, q: np.ndarray, q_t: np.ndarray) -> np.ndarray:
        """:meth:`generalised_forces` from the array formulas of :meth:`suspension` (the kernel's reference)."""
        q_total = self._reference + np.asarray(q, dtype=float)
        x_b, v_b, rotation, omega_local, nodes, nodes_t = self.split(q_total, np.asarray(q_t, dtype=float))
        positions, velocities = self.mesh.points(nodes), self.mesh.points(nodes_t)
        hanging = self.suspension(positions, velocities, x_b, v_b, rotation, omega_local)
        pull = hanging.gradient @ rotation.T  # A g per point, global
        touching = evaluate_points(self.law, positions, velocities)
        out = np.empty(6 + self.mesh.n_coordinates)
        out[:3] = pull.sum(axis=0)
        torque = np.cross(hanging.local_offset, hanging.gradient).sum(axis=0)
        out[3:6] = rxyz_local_rates(q_total[3:6]).T @ torque
        out[6:] = self.mesh.generalised(touching.force - pull)
        return out

    def jacobian_pattern(self) -> tuple[np.ndarray, np.ndarray]:
        """(rows, cols) of the item's Jacobian entries: body with everything, each node with its two neighbours."""
        n = self.mesh.elements
        body = np.arange(6)
        ring = 6 + np.arange(6 * n)
        node = (ring - 6) // 6
        rows = [np.repeat(body, 6 + 6 * n), np.repeat(ring, 6)]
        cols = [np.tile(np.arange(6 + 6 * n), 6), np.tile(body, 6 * n)]
        for shift in (-1, 0, 1):
            neighbour = 6 + 6 * ((node + shift) % n)
            rows.append(np.repeat(ring, 6))
            cols.append((neighbour[:, None] + np.arange(6)[None, :]).ravel())
        return np.concatenate(rows), np.concatenate(cols)

    def exudyn_force(self, mbs, t, itemNumber, q, q_t):
        """forceUserFunction of the ring's ObjectGenericODE2 (right-hand side)."""
        return self.generalised_forces(q, q_t)

    def exudyn_jacobian(self, mbs, t, itemNumber, q, q_t, fODE2, fODE2_t):
        """jacobianUserFunction: the item's Jacobian of the left-hand side as sparse triplets (compiled differences)."""
        if self._pattern is None:
            self._pattern = self.jacobian_pattern()
        rows, cols = self._pattern
        values = np.empty(len(rows))
        _ring_jacobian(
            np.asarray(q, dtype=float),
            np.asarray(q_t, dtype=float),
            self._reference,
            self.mesh.point_element,
            self._shape,
            self.anchors,
            self.radial,
            self.tangential,
            self._suspension,
            law_parameters(self.law),
            float(fODE2),
            float(fODE2_t),
            rows,
            cols,
            values,
        )
        matrix = exu.MatrixContainer()
        size = 6 + self.mesh.n_coordinates
        matrix.SetWithSparseMatrix(np.column_stack([rows, cols, values]), size, size, useDenseMatrix=False)
        return matrix


# ---------------------------------------------------------------- the Exudyn ring


@dataclass
class AncfRing:
    """Exudyn indices and model data of one ring disc."""

    disc: str  #: "front" or "rear"
    mesh: RingMesh
    section: RingSection
    suspension: RingSuspension
    nodes: list[int]
    elements: list[int]
    item: int  #: the ObjectGenericODE2 over (body node, ring nodes): suspension, contact, gravity
    element: RingElement
    gravity_load: np.ndarray  #: (6N,) consistent gravity load on the ring nodes [N]
    sectors: int  #: n = ``disc.segments``: the sectors of the per-sector outputs (module docstring)
    sensors: dict[str, int] = field(default_factory=dict)

    @property
    def contact_law(self) -> ContactLaw:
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
    return AncfRing(disc, mesh, section, suspension, nodes, elements, item, element, gravity_load, cfg.disc.segments)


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


def add_ring_sensors(mbs: exu.MainSystem, ring: AncfRing) -> None:
    """Record the item's coordinates and velocities (body node, ring nodes): forces and energy are formed from them."""

    def sensor(variable) -> int:
        return mbs.AddSensor(
            eii.SensorBody(bodyNumber=ring.item, outputVariableType=variable, storeInternal=True, writeToFile=False)
        )

    ring.sensors.update(coordinates=sensor(OV.Coordinates), velocities=sensor(OV.Coordinates_t))


def item_coordinates(
    mbs: exu.MainSystem, ring: AncfRing, configuration=exu.ConfigurationType.Current
) -> tuple[np.ndarray, np.ndarray]:
    """Displacement coordinates and velocities (6 + 6N,) of the ring's item (body node first)."""
    nodes = [mbs.GetObject(ring.item)["nodeNumbers"][0]] + ring.nodes
    q = np.concatenate([np.asarray(mbs.GetNodeOutput(n, OV.Coordinates, configuration=configuration)) for n in nodes])
    q_t = np.concatenate(
        [np.asarray(mbs.GetNodeOutput(n, OV.Coordinates_t, configuration=configuration)) for n in nodes]
    )
    return q, q_t


def ring_states_now(mbs: exu.MainSystem, ring: AncfRing) -> tuple[TipContacts, np.ndarray]:
    """Contact of every point at the current configuration at rest (``TipContacts`` (M,)) and the point positions."""
    q, _ = item_coordinates(mbs, ring)
    nodes = (ring.mesh.reference.ravel() + q[6:]).reshape(-1, 6)
    return ring.element.contact(q, np.zeros_like(q)), ring.mesh.points(nodes)


def precompress_ring(mbs: exu.MainSystem, ring: AncfRing, inward: float) -> None:
    """Shrink the ring uniformly by ``inward`` [m] in the initial and current coordinates (preload's start)."""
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
    """Radial stiffness [N/m] behind one point of a uniformly compressed ring: suspension + hoop, per point."""
    per_length = ring.suspension.k_radial + ring.section.axial_stiffness / ring.mesh.radius**2
    return per_length * ring.mesh.point_spacing


# ---------------------------------------------------------------- time series


def sector_weights(n_points: int, sectors: int) -> np.ndarray:
    """Share of each of M equally spaced points in each of n sectors, shape (n, M) [-]; columns sum to 1.

    Point k sits at the angle ``2 pi k / M`` and stands for the arc of one point spacing about it;
    sector i is the arc of width ``2 pi / n`` centred on ``2 pi i / n`` (tip i of the segment disc).
    The share is the part of the point's arc inside the sector (module docstring, Sectors).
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


def ring_mode_groups(mbs: exu.MainSystem, ring: AncfRing) -> tuple[float, float, np.ndarray, np.ndarray]:
    """Kinetic energy of the rim's motion relative to the body at the current state, for mode shapes.

    With a mode shape set as the velocities, returns the energy [J] of the points' in-plane (radial
    and tangential) and axial velocities relative to the body's rigid motion (``rho A`` times the
    point spacing per point), and the radial and axial amplitude patterns over the M equally
    spaced points (their dominant harmonic is the nodal diameter). They stand for the segment
    disc's radial-slide and rod groups.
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
