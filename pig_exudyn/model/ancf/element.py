"""Suspension and contact of all points of one ANCF ring as one compiled generalised-force function
(:mod:`pig_exudyn.model.ancf`, sections Suspension and Contact)."""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import exudyn as exu
import numpy as np

from pig_exudyn.config.records import PigConfig
from pig_exudyn.flow.jit import njit
from pig_exudyn.model.ancf.mesh import RingMesh, RingSuspension, hermite
from pig_exudyn.model.contact import ContactLaw
from pig_exudyn.model.contact_vectorised import (
    _N_RESULTS,
    FD_FLOOR,
    FD_RELATIVE,
    TipContacts,
    _tip_contact,
    evaluate_tips,
    kernel_parameters,
)


def ring_contact_law(cfg: PigConfig) -> ContactLaw:
    """The contact law of one ring point: the tip law with stiffness and damping times n_segments / M."""
    weight = cfg.disc.segments / (cfg.disc.ancf.elements * cfg.disc.ancf.points_per_element)
    return ContactLaw(cfg, weight)


# ---------------------------------------------------------------- contact of many points


def evaluate_points(law: ContactLaw, positions: np.ndarray, velocities: np.ndarray) -> TipContacts:
    """Evaluate the contact law on many point spheres at once (the compiled law family of ``contact_vectorised``).

    Parameters
    ----------
    law : ContactLaw
        The contact law.
    positions : numpy.ndarray
        Sphere centres [m], shape ``S + (3,)``.
    velocities : numpy.ndarray
        Their velocities [m/s], shape ``S + (3,)``.

    Returns
    -------
    TipContacts
        The contacts, of shape ``positions.shape[:-1]``.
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


@njit()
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
    state = np.empty(_N_RESULTS)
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


@njit()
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
        The law of one point in the dynamic solve (:func:`ring_contact_law`); its kernel parameters
        are built here, once. A preload phase evaluates its own law inside :meth:`phase`.
    suspension : RingSuspension
    body_reference : numpy.ndarray
        (6,) reference coordinates of the body node (position [m], angles [rad]; angles zero).
    """

    def __init__(self, mesh: RingMesh, law: ContactLaw, suspension: RingSuspension, body_reference: np.ndarray):
        self.mesh = mesh
        self.law = law
        self.parameters = kernel_parameters(law)  #: the contact kernel's vector of ``law``
        self._evaluated = self.parameters  # what the user functions evaluate: ``law``'s, or a phase's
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

    @contextmanager
    def phase(self, law: ContactLaw) -> Iterator[None]:
        """Evaluate ``law`` (a preload phase's) instead of :attr:`law` inside the ``with`` block."""
        self._evaluated = kernel_parameters(law)
        try:
            yield
        finally:
            self._evaluated = self.parameters

    def contact(self, q: np.ndarray, q_t: np.ndarray, law: ContactLaw | None = None) -> TipContacts:
        """Contact of every point (``TipContacts`` (M,)) for displacement coordinates q (6 + 6N,).

        ``law`` is the law to evaluate (:attr:`law` if None).
        """
        q_total = self._reference + np.asarray(q, dtype=float)
        _, _, _, _, nodes, nodes_t = self.split(q_total, np.asarray(q_t, dtype=float))
        return evaluate_points(law or self.law, self.mesh.points(nodes), self.mesh.points(nodes_t))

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
            self._evaluated,
            out,
        )
        return out

    def generalised_forces_numpy(self, q: np.ndarray, q_t: np.ndarray, law: ContactLaw | None = None) -> np.ndarray:
        """:meth:`generalised_forces` from the array formulas of :meth:`suspension` (the kernel's reference).

        ``law`` is the contact law to evaluate (:attr:`law` if None; a phase's law to compare inside :meth:`phase`).
        """
        q_total = self._reference + np.asarray(q, dtype=float)
        x_b, v_b, rotation, omega_local, nodes, nodes_t = self.split(q_total, np.asarray(q_t, dtype=float))
        positions, velocities = self.mesh.points(nodes), self.mesh.points(nodes_t)
        hanging = self.suspension(positions, velocities, x_b, v_b, rotation, omega_local)
        pull = hanging.gradient @ rotation.T  # A g per point, global
        touching = evaluate_points(law or self.law, positions, velocities)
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
            self._evaluated,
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
