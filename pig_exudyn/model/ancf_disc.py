"""The sealing disc as a flexible ANCF ring (``disc.model: ancf_ring``), beside the segment disc.

The ring is the disc's rim: a closed ring of ``N = disc.ancf.elements`` Exudyn 3D
``ObjectANCFCable`` elements on ``NodePointSlope1`` nodes (position r and slope r' = dr/ds, s the
reference arc length). Element i joins nodes i and (i + 1) mod N, so the first node is the last
node and position and slope are continuous round the ring. The free ring is a circle of centreline
radius ``R = R_pipe + interference - r_tip`` (the segment disc's free tip-sphere centres) in the
disc plane; each element is an arc of length ``L = 2 pi R / N`` with unit tangents as nodal slopes,
and ``strainIsRelativeToReference = 1`` makes that curved Hermite arc the stress-free state.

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

per unit length, so that both rigid displacements see exactly the segment disc's k1 and k3. The
tangential direction gets the radial values (assumption: the segment disc's blocks are held
tangentially by their prismatic joints; the ring gets a finite, in-plane isotropic suspension).
Being isotropic in the disc plane, the suspension is built from Exudyn's global-frame
``ObjectConnectorCartesianSpringDamper`` (axial = global x): a potential of the two points, exact
for the energy balance; when the body pitches by beta its axial stiffness axis stays global,
an O(beta) (~1e-3) difference. Each of the M contact points (below) carries ``2 pi R / M`` of it,
anchored on the body at the point's free position (zero-length springs, unloaded when free).

The ring's hoop stiffness replaces k2: the shipped section (paper set) is sized so that
``EA / R^2 = n 4 k2 sin^2(pi/n) / (2 pi R)``, i.e. ``EA = 2 n k2 sin^2(pi/n) R / pi`` - a
uniformly compressed ring then has the segment disc's stiffness, and the same preload and drag.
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
refuses a coarser mesh (:mod:`pig_exudyn.config.specs`). All points of one ring are evaluated in
ONE call per right-hand side: an ``ObjectGenericODE2`` over the ring's nodes whose
``forceUserFunction`` evaluates the law on arrays (the compiled law of
:mod:`pig_exudyn.model.contact_vectorised` for kelvin/stribeck, the law functions on numpy arrays
otherwise), and whose constant force vector is the ring's consistent gravity load.

Energy
------
The cable has no energy outputs; :func:`ring_energy_series` forms them from the ring's recorded
coordinates with the element's own formulas: kinetic ``1/2 q_t^T M q_t`` (consistent Hermite mass
matrix), strain energy ``int 1/2 EA (eps - eps_ref)^2 + 1/2 EI |kappa - kappa_ref|^2`` with
Exudyn's Gauss rules (5 points axial, 3 bending), gravity, the suspension springs, and the
dissipation of the internal damping and the suspension dampers. The contact terms come from the
contact law (:func:`ring_contact_series`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from pig_exudyn.config.specs import PigConfig
from pig_exudyn.model.contact import ContactLaw, elastic_force, friction_law, normal_force
from pig_exudyn.model.contact_vectorised import TipContacts, evaluate_tips

OV = exu.OutputVariableType

#: Gauss-Legendre rules of Exudyn's cable (``useReducedOrderIntegration = 0``): order 9 (5 points)
#: for the axial strain, order 5 (3 points) for the curvature.
AXIAL_GAUSS = np.polynomial.legendre.leggauss(5)
BENDING_GAUSS = np.polynomial.legendre.leggauss(3)


# ---------------------------------------------------------------- parameters


@dataclass(frozen=True)
class RingSection:
    """Cross-section and material of the ring (SI)."""

    axial_stiffness: float     #: EA [N]
    bending_stiffness: float   #: EI [N m^2], the cable's one bending stiffness
    mass_per_length: float     #: rho A [kg/m]
    axial_damping: float       #: d_eps [N s] (Exudyn's axialDamping)
    bending_damping: float     #: d_kappa [N m^2 s] (Exudyn's bendingDamping)


@dataclass(frozen=True)
class RingSuspension:
    """Distributed spring-dampers from the ring to the PIG body, per unit ring length (SI)."""

    k_radial: float   #: [N/m^2], also the tangential value
    c_radial: float   #: [N s/m^2]
    k_axial: float    #: [N/m^2]
    c_axial: float    #: [N s/m^2]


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
    circumference = 2.0 * math.pi * ring_radius(cfg)
    per_tip_axial = 1.0 / d.rod_length**2  # k3 acts at the tip as k3 / l^2
    n = d.segments
    return RingSuspension(n * d.k_radial / circumference, n * d.c_radial / circumference,
                          n * d.k_axial * per_tip_axial / circumference, n * d.c_axial * per_tip_axial / circumference)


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
    stiffness = ea / radius**2 * np.array([[n * n, n], [n, 1.0]]) \
        + ei * n * n / radius**4 * np.array([[1.0, n], [n, n * n]])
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
    s = np.stack([1.0 - 3.0 * x**2 + 2.0 * x**3, length * (x - 2.0 * x**2 + x**3),
                  3.0 * x**2 - 2.0 * x**3, length * (x**3 - x**2)], axis=-1)
    s_x = np.stack([(-6.0 * x + 6.0 * x**2) / length, 1.0 - 4.0 * x + 3.0 * x**2,
                    (6.0 * x - 6.0 * x**2) / length, -2.0 * x + 3.0 * x**2], axis=-1)
    s_xx = np.stack([(12.0 * x - 6.0) / length**2, (6.0 * x - 4.0) / length,
                     (6.0 - 12.0 * x) / length**2, (6.0 * x - 2.0) / length], axis=-1)
    return s, s_x, s_xx


def hermite_mass_matrix(length: float, mass_per_length: float) -> np.ndarray:
    """Consistent 4 x 4 mass matrix ``rho A int S^T S dx`` [kg, kg m, kg m^2] of one element (per direction)."""
    L = length
    return mass_per_length * L / 420.0 * np.array([[156.0, 22.0 * L, 54.0, -13.0 * L],
                                                   [22.0 * L, 4.0 * L * L, 13.0 * L, -3.0 * L * L],
                                                   [54.0, 13.0 * L, 156.0, -22.0 * L],
                                                   [-13.0 * L, -3.0 * L * L, -22.0 * L, 4.0 * L * L]])


# ---------------------------------------------------------------- ring mesh


@dataclass(frozen=True)
class RingMesh:
    """Geometry of a closed ring of N cable elements in the plane ``x = x_plane``, and its M points.

    Node i sits at angle ``phi_i = 2 pi i / N`` from +z towards +y (the segment disc's angles).
    Coordinates are ordered as Exudyn's: node by node, position then slope. ``weights`` maps the
    stacked nodal positions and slopes, shape (2N, 3), to the point positions: ``p = weights @ Y``.
    """

    elements: int
    radius: float                 #: R [m]
    x_plane: float                #: [m]
    reference: np.ndarray         #: (N, 6) free nodal coordinates [m, -]
    point_element: np.ndarray     #: (M,) element of each point
    point_xi: np.ndarray          #: (M,) local coordinate x / L of each point
    weights: np.ndarray           #: (M, 2N) Hermite weights (positions, then slopes)

    @classmethod
    def circle(cls, elements: int, points_per_element: int, radius: float, x_plane: float) -> "RingMesh":
        """The free ring: nodes on the circle, unit tangents as slopes, ``points_per_element`` points per element."""
        phi = 2.0 * np.pi * np.arange(elements) / elements
        radial = np.column_stack([np.zeros(elements), np.sin(phi), np.cos(phi)])
        tangent = np.column_stack([np.zeros(elements), np.cos(phi), -np.sin(phi)])
        position = radial * radius + np.array([x_plane, 0.0, 0.0])
        reference = np.hstack([position, tangent])
        point_element = np.repeat(np.arange(elements), points_per_element)
        point_xi = np.tile(np.arange(points_per_element) / points_per_element, elements)
        length = 2.0 * np.pi * radius / elements
        shape, _, _ = hermite(point_xi, length)
        weights = np.zeros((len(point_xi), 2 * elements))
        rows = np.arange(len(point_xi))
        first, second = point_element, (point_element + 1) % elements
        for column, s in ((first, shape[:, 0]), (elements + first, shape[:, 1]),
                          (second, shape[:, 2]), (elements + second, shape[:, 3])):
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
        return np.hstack([stacked[:self.elements], stacked[self.elements:]]).ravel()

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


def internal_dissipation_power(mesh: RingMesh, section: RingSection, coordinates: np.ndarray,
                               velocities: np.ndarray) -> np.ndarray:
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
    """The contact law on many point spheres at once; returns a ``TipContacts`` of shape ``positions.shape[:-1]``.

    The compiled law of :mod:`pig_exudyn.model.contact_vectorised` serves the kelvin law with
    stribeck friction; the other laws run the law functions of :mod:`pig_exudyn.model.contact` on
    numpy arrays (:func:`evaluate_points_numpy`).
    """
    if law.law == "kelvin" and law.friction == "stribeck":
        return evaluate_tips(law, positions, velocities)
    return evaluate_points_numpy(law, positions, velocities)


def evaluate_points_numpy(law: ContactLaw, positions: np.ndarray, velocities: np.ndarray) -> TipContacts:
    """:meth:`ContactLaw.evaluate` on arrays (any law of the family): wall and bead, friction, energy terms."""
    p = np.asarray(positions, dtype=float)
    v = np.asarray(velocities, dtype=float)
    rho = np.hypot(p[..., 1], p[..., 2])
    safe = np.where(rho > 0.0, rho, 1.0)
    radial = np.stack([np.zeros_like(rho), np.where(rho > 0.0, p[..., 1] / safe, 0.0),
                       np.where(rho > 0.0, p[..., 2] / safe, 1.0)], axis=-1)
    force = np.zeros_like(p)
    normal = np.zeros_like(rho)
    weld = np.zeros_like(rho)
    energy = np.zeros_like(rho)
    power = np.zeros_like(rho)
    bias = np.array([law.sliding_velocity_bias, 0.0, 0.0])
    coefficient = friction_law(law.friction)
    for pen, n, is_weld in _point_surfaces(law, p, rho, radial):
        vn = np.sum(v * n, axis=-1)                      # = -penetration rate
        fn = np.where(pen > 0.0, normal_force(law.law, pen, -vn, law), 0.0)
        elastic = elastic_force(pen, law)
        slip_vector = v + bias - vn[..., None] * n
        slip = np.linalg.norm(slip_vector, axis=-1)
        ratio = np.divide(coefficient(slip, law) * fn, slip, out=np.zeros_like(slip), where=slip > 0.0)
        force += fn[..., None] * n - ratio[..., None] * slip_vector
        normal += fn
        if is_weld:
            weld += fn
        touching = pen > 0.0
        energy += np.where(touching, elastic * pen / (law.exponent + 1.0), 0.0)
        power += np.where(touching, -(fn - elastic) * vn + ratio * slip * slip, 0.0)
    return TipContacts(force, normal, weld, energy, power)


def _point_surfaces(law: ContactLaw, p: np.ndarray, rho: np.ndarray, radial: np.ndarray):
    """(penetration, unit normal into the pipe, is_weld) of the wall and the bead; penetration <= 0 where apart."""
    surfaces = [(rho + law.tip_radius - law.pipe_radius, -radial, False)]
    if law.has_weld:
        dx = p[..., 0] - law.weld_x
        drho = rho - law.weld_circle_radius
        dist = np.hypot(dx, drho)
        safe = np.where(dist > 0.0, dist, 1.0)
        n = np.stack([dx / safe, np.zeros_like(dx), np.zeros_like(dx)], axis=-1) + (drho / safe)[..., None] * radial
        pen = np.where(dist > 0.0, law.weld_radius + law.tip_radius - dist, 0.0)
        surfaces.append((pen, n, True))
    return surfaces


class RingContactElement:
    """Wall and bead contact of all points of one ring, as one generalised-force function.

    Parameters
    ----------
    mesh : RingMesh
        The ring (reference coordinates, point weights).
    law : ContactLaw
        The law of one point (:func:`ring_contact_law`); read on every call, so the preload's
        changes to friction and sliding bias apply.
    """

    def __init__(self, mesh: RingMesh, law: ContactLaw):
        self.mesh = mesh
        self.law = law
        self._reference = mesh.reference.ravel()

    def states(self, q: np.ndarray, q_t: np.ndarray):
        """Contact of every point (``TipContacts`` of shape (M,)) for displacement coordinates q (6N,)."""
        n = self.mesh.elements
        positions = self.mesh.points((self._reference + np.asarray(q, dtype=float)).reshape(n, 6))
        velocities = self.mesh.points(np.asarray(q_t, dtype=float).reshape(n, 6))
        return evaluate_points(self.law, positions, velocities)

    def generalised_forces(self, q: np.ndarray, q_t: np.ndarray) -> np.ndarray:
        """``S^T f`` of all point forces on the nodal coordinates, shape (6N,) [N]."""
        return self.mesh.generalised(self.states(q, q_t).force)

    def exudyn_force(self, mbs, t, itemNumber, q, q_t):
        """forceUserFunction of the ring's ObjectGenericODE2 (right-hand side)."""
        return self.generalised_forces(q, q_t)


# ---------------------------------------------------------------- the Exudyn ring


@dataclass
class AncfRing:
    """Exudyn indices and model data of one ring disc."""

    disc: str                    #: "front" or "rear"
    mesh: RingMesh
    section: RingSection
    suspension: RingSuspension
    nodes: list[int]
    elements: list[int]
    connectors: list[int]        #: suspension spring-dampers, one per point
    anchor_local: np.ndarray     #: (M, 3) their anchors in the body frame [m]
    point_stiffness: np.ndarray  #: (3,) per point, global x, y, z [N/m]
    point_damping: np.ndarray    #: (3,) [N s/m]
    contact: int                 #: the ObjectGenericODE2 over the nodes (contact + gravity)
    contact_element: RingContactElement
    gravity_load: np.ndarray     #: (6N,) consistent gravity load [N]
    sensors: dict[str, int] = field(default_factory=dict)

    @property
    def contact_law(self) -> ContactLaw:
        return self.contact_element.law


def add_ancf_disc(mbs: exu.MainSystem, cfg: PigConfig, body: int, disc: str, x_plane: float,
                  gravity: list[float]) -> AncfRing:
    """Add the ring disc ``disc`` in the plane ``x = x_plane`` [m], hung on ``body``.

    Returns
    -------
    AncfRing
        Its nodes, cable elements, suspension connectors and contact item (module docstring).
    """
    a = cfg.disc.ancf
    mesh = RingMesh.circle(a.elements, a.points_per_element, ring_radius(cfg), x_plane)
    section = ring_section(cfg)
    nodes, elements = add_ring_cables(mbs, mesh, section, disc, [cfg.drive.velocity, 0.0, 0.0], 0.5 * a.thickness)
    suspension = ring_suspension(cfg)
    connectors, anchors, stiffness, damping = _add_suspension(mbs, body, mesh, elements, suspension)
    gravity_load = mesh.consistent_load(section.mass_per_length * np.asarray(gravity, dtype=float))
    element = RingContactElement(mesh, ring_contact_law(cfg))
    contact = _add_contact_item(mbs, disc, nodes, element, gravity_load)
    return AncfRing(disc, mesh, section, suspension, nodes, elements, connectors, anchors, stiffness, damping,
                    contact, element, gravity_load)


def add_ring_cables(mbs: exu.MainSystem, mesh: RingMesh, section: RingSection, name: str,
                    velocity=(0.0, 0.0, 0.0), draw_radius: float = 0.0) -> tuple[list[int], list[int]]:
    """The closed ring of cables alone: N slope nodes and N elements, element i on nodes i and (i+1) mod N.

    Parameters
    ----------
    velocity : sequence of float
        Initial velocity [m/s] of every node's position (slopes at rest).
    draw_radius : float
        Radius [m] of the drawn cable (0: centreline only).
    """
    initial = list(velocity) + [0.0, 0.0, 0.0]
    nodes = [mbs.AddNode(eii.NodePointSlope1(name=f"{name}_ring_node{i}", referenceCoordinates=list(mesh.reference[i]),
                                             initialVelocities=initial, visualization=eii.VNodePointSlope1(show=False)))
             for i in range(mesh.elements)]
    elements = [mbs.AddObject(eii.ObjectANCFCable(
        name=f"{name}_ring{i}", nodeNumbers=[nodes[i], nodes[(i + 1) % mesh.elements]], length=mesh.element_length,
        massPerLength=section.mass_per_length, bendingStiffness=section.bending_stiffness,
        axialStiffness=section.axial_stiffness, bendingDamping=section.bending_damping,
        axialDamping=section.axial_damping, strainIsRelativeToReference=1.0,
        visualization=eii.VObjectANCFCable(radius=draw_radius))) for i in range(mesh.elements)]
    return nodes, elements


def _add_suspension(mbs: exu.MainSystem, body: int, mesh: RingMesh, elements: list[int],
                    suspension: RingSuspension) -> tuple[list[int], np.ndarray, np.ndarray, np.ndarray]:
    """One zero-length Cartesian spring-damper per point, from the body to the ring (global axes x, y, z)."""
    body_node = mbs.GetObject(body)["nodeNumber"]
    body_reference = np.asarray(mbs.GetNodeParameter(body_node, "referenceCoordinates"))[:3]
    ds = mesh.point_spacing
    stiffness = ds * np.array([suspension.k_axial, suspension.k_radial, suspension.k_radial])
    damping = ds * np.array([suspension.c_axial, suspension.c_radial, suspension.c_radial])
    anchors = mesh.reference_points() - body_reference  # the body's reference frame is the global one
    connectors = []
    for k in range(mesh.n_points):
        m_body = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=body, localPosition=list(anchors[k])))
        local = [float(mesh.point_xi[k] * mesh.element_length), 0.0, 0.0]
        m_ring = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=elements[mesh.point_element[k]], localPosition=local))
        connectors.append(mbs.AddObject(eii.ObjectConnectorCartesianSpringDamper(
            markerNumbers=[m_body, m_ring], stiffness=list(stiffness), damping=list(damping),
            visualization=eii.VCartesianSpringDamper(show=False))))
    return connectors, anchors, stiffness, damping


def _add_contact_item(mbs: exu.MainSystem, disc: str, nodes: list[int], element: RingContactElement,
                      gravity_load: np.ndarray) -> int:
    """The ObjectGenericODE2 over the ring's nodes: contact (user function) and gravity (force vector)."""
    size = 6 * len(nodes)
    mass = exu.MatrixContainer()
    mass.Initialize(size, size, useDenseMatrix=False)  # empty: the cables carry the ring's inertia
    return mbs.AddObject(eii.ObjectGenericODE2(
        name=f"{disc}_ring_contact", nodeNumbers=list(nodes), massMatrix=mass, forceVector=list(gravity_load),
        forceUserFunction=element.exudyn_force, visualization=eii.VObjectGenericODE2(show=False)))


# ---------------------------------------------------------------- sensors and states


def add_ring_sensors(mbs: exu.MainSystem, ring: AncfRing, body: int, energy: bool) -> None:
    """Record the ring's nodal coordinates and velocities (and, for the energy, the body's rotation)."""
    def sensor(number: int, variable) -> int:
        return mbs.AddSensor(eii.SensorBody(bodyNumber=number, outputVariableType=variable, storeInternal=True,
                                            writeToFile=False))

    ring.sensors.update(coordinates=sensor(ring.contact, OV.Coordinates), velocities=sensor(ring.contact, OV.Coordinates_t))
    if energy:
        ring.sensors.update(body_rotation=sensor(body, OV.RotationMatrix),
                            body_angular_velocity=sensor(body, OV.AngularVelocity))


def current_coordinates(mbs: exu.MainSystem, ring: AncfRing, configuration=exu.ConfigurationType.Current) -> np.ndarray:
    """Displacement coordinates (6N,) of the ring's nodes."""
    return np.concatenate([np.asarray(mbs.GetNodeOutput(n, OV.Coordinates, configuration=configuration))
                           for n in ring.nodes])


def ring_states_now(mbs: exu.MainSystem, ring: AncfRing):
    """Contact of every point at the current configuration at rest (``TipContacts`` (M,)) and the point positions."""
    q = current_coordinates(mbs, ring)
    points = ring.mesh.points((ring.mesh.reference.ravel() + q).reshape(-1, 6))
    return ring.contact_element.states(q, np.zeros_like(q)), points


def precompress_ring(mbs: exu.MainSystem, cfg: PigConfig, ring: AncfRing, inward: float) -> None:
    """Shrink the ring uniformly by ``inward`` [m] in the initial and current coordinates (preload's start)."""
    data = mbs.systemData
    q = data.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial)
    scale = inward / ring.mesh.radius
    for i, node in enumerate(ring.nodes):
        first = mbs.GetNodeODE2Index(node)
        reference = ring.mesh.reference[i]
        radial = (reference[:3] - np.array([ring.mesh.x_plane, 0.0, 0.0])) / ring.mesh.radius
        q[first:first + 3] += -inward * radial
        q[first + 3:first + 6] += -scale * reference[3:]  # the slope of a circle of radius R - inward
    data.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Initial)
    data.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Current)


def ring_support_stiffness(ring: AncfRing) -> float:
    """Radial stiffness [N/m] behind one point of a uniformly compressed ring: suspension + hoop, per point."""
    per_length = ring.suspension.k_radial + ring.section.axial_stiffness / ring.mesh.radius**2
    return per_length * ring.mesh.point_spacing


# ---------------------------------------------------------------- time series


@dataclass(frozen=True)
class RingContactSeries:
    """Per-sample contact of one ring, summed over its points."""

    normal_force: np.ndarray       #: [N]
    weld_normal_force: np.ndarray  #: [N]
    potential_energy: np.ndarray   #: [J]
    dissipation_power: np.ndarray  #: [W]


@dataclass(frozen=True)
class RingEnergySeries:
    """Per-sample energy terms of one ring (without its contact)."""

    kinetic: np.ndarray            #: [J]
    potential: np.ndarray          #: [J] strain + suspension springs + gravity (relative to the reference)
    dissipation_power: np.ndarray  #: [W] internal damping + suspension dampers


def _stored(mbs: exu.MainSystem, sensor: int) -> np.ndarray:
    return np.asarray(mbs.GetSensorStoredData(sensor))[:, 1:]


def ring_history(mbs: exu.MainSystem, ring: AncfRing) -> tuple[np.ndarray, np.ndarray]:
    """Total nodal coordinates and nodal velocities of every stored sample, each (S, N, 6)."""
    n = ring.mesh.elements
    q = _stored(mbs, ring.sensors["coordinates"]).reshape(-1, n, 6) + ring.mesh.reference
    q_t = _stored(mbs, ring.sensors["velocities"]).reshape(-1, n, 6)
    return q, q_t


def ring_contact_series(mbs: exu.MainSystem, ring: AncfRing) -> RingContactSeries:
    """The contact law on every point of every stored sample, summed per sample."""
    q, q_t = ring_history(mbs, ring)
    state = evaluate_points(ring.contact_law, ring.mesh.points(q), ring.mesh.points(q_t))
    return RingContactSeries(state.normal_force.sum(axis=-1), state.weld_normal_force.sum(axis=-1),
                             state.potential_energy.sum(axis=-1), state.dissipation_power.sum(axis=-1))


def ring_energy_series(mbs: exu.MainSystem, ring: AncfRing, body_position: np.ndarray,
                       body_velocity: np.ndarray) -> RingEnergySeries:
    """Kinetic, potential and dissipated-power terms of one ring on the stored samples.

    Parameters
    ----------
    body_position, body_velocity : numpy.ndarray
        (S, 3) position [m] and velocity [m/s] of the body's reference point, on the same samples.
    """
    q, q_t = ring_history(mbs, ring)
    mesh, section = ring.mesh, ring.section
    rotation = _stored(mbs, ring.sensors["body_rotation"]).reshape(-1, 3, 3)
    omega = _stored(mbs, ring.sensors["body_angular_velocity"])
    arm = np.einsum("sij,pj->spi", rotation, ring.anchor_local)  # (S, M, 3)
    anchor = body_position[:, None, :] + arm
    anchor_velocity = body_velocity[:, None, :] + np.cross(omega[:, None, :], arm)
    stretch = mesh.points(q) - anchor
    stretch_rate = mesh.points(q_t) - anchor_velocity
    springs = 0.5 * np.einsum("spd,d->s", stretch**2, ring.point_stiffness)
    dampers = np.einsum("spd,d->s", stretch_rate**2, ring.point_damping)
    displacement = (q - mesh.reference).reshape(len(q), -1)
    gravity = -displacement @ ring.gravity_load
    potential = strain_energy(mesh, section, q) + springs + gravity
    power = internal_dissipation_power(mesh, section, q, q_t) + dampers
    return RingEnergySeries(kinetic_energy(mesh, section, q_t), potential, power)
