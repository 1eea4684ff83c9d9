"""Geometry, section and strain measures of the ANCF ring (:mod:`pig_exudyn.model.ancf`): parameters from the
configuration, the cable's Hermite shape functions, the closed ring mesh and its M points, the cable's energy
formulas. The sectors of the per-tip outputs are :func:`pig_exudyn.geometry.sector_weights`."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pig_exudyn.config.records import PigConfig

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
    """Return the strain energy [J] of the ring, ``int 1/2 EA (eps - eps_ref)^2 + 1/2 EI |kappa - kappa_ref|^2 dx``.

    Parameters
    ----------
    mesh : RingMesh
        The ring's mesh (reference coordinates).
    section : RingSection
        Its cross-section (axial and bending stiffness).
    coordinates : numpy.ndarray
        Total (reference + displacement) nodal coordinates [m, -], shape ``(..., N, 6)``.

    Returns
    -------
    numpy.ndarray of shape ``(...)``
        The energy [J], with Exudyn's quadrature, so that its elastic forces are exactly this energy's gradient.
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
    """Return the power [W] >= 0 of the axial and bending damping, ``int d_eps eps_t^2 + d_kappa |kappa_t|^2 dx``.

    ``coordinates`` (total) and ``velocities`` have shape ``(..., N, 6)``; the rates are Exudyn's:
    ``eps_t = r'.r'_t / |r'|`` and ``kappa_t = (f_t g - f g_t) / g^2`` with ``f = r' x r''``, ``g = |r'|^2``.

    Parameters
    ----------
    mesh : RingMesh
        The ring's mesh.
    section : RingSection
        Its cross-section (damping coefficients).
    coordinates : numpy.ndarray
        Total nodal coordinates [m, -] (positions and slopes), shape ``(..., N, 6)``.
    velocities : numpy.ndarray
        Nodal velocities [m/s, 1/s], shape ``(..., N, 6)``.

    Returns
    -------
    numpy.ndarray
        The power [W], shape ``(...)``.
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
    """Return the kinetic energy [J] ``1/2 q_t^T M q_t`` of the ring from nodal velocities ``(..., N, 6)``.

    Parameters
    ----------
    mesh : RingMesh
        The ring's mesh.
    section : RingSection
        Its cross-section (mass per length).
    velocities : numpy.ndarray
        Nodal velocities [m/s, 1/s], shape ``(..., N, 6)``.

    Returns
    -------
    numpy.ndarray
        The energy [J], shape ``(...)``.
    """
    mass = hermite_mass_matrix(mesh.element_length, section.mass_per_length)
    rates = mesh.element_coordinates(velocities)  # (..., N, 4, 3)
    return 0.5 * np.einsum("...nkd,kl,...nld->...", rates, mass, rates)
