"""All rod tips' wall and weld contact in one Exudyn item: one compiled call per right-hand side.

The per-tip build (``contact.evaluation: per_tip``) gives every tip its own
``ObjectConnectorCartesianSpringDamper`` whose Python ``springForceUserFunction`` is
:meth:`ContactLaw.exudyn_force`: 16 Python calls per right-hand side, about half of a step's time.
Here (``vectorised``) one ``ObjectGenericODE2`` spans the rod nodes (Tait-Bryan ``Rxyz`` rigid-body
nodes, 6 coordinates each) and its ``forceUserFunction`` makes one call into a Numba-compiled kernel
that, for every rod,

* forms the tip position ``p = x + A(psi) r`` and velocity ``v = x_t + A (omega_local x r)`` with
  ``omega_local = G_local(psi) psi_t`` (``r`` the tip in the rod frame, ``A = Rx Ry Rz``);
* evaluates the contact law on the tip: the normal and friction laws of
  :mod:`pig_exudyn.model.contact` (its float-or-array functions pick numpy or math at run time, which
  the compiler cannot follow, so they are transcribed here operation for operation; the tests hold
  the compiled law equal to :meth:`ContactLaw.evaluate`, the reference, to round-off for every law);
* maps the tip force ``f`` to generalised forces: ``f`` on the translations,
  ``G_local^T (r x A^T f)`` (the local moment mapped to the angle rates) on the rotations.

Measured (16 tips): numpy on arrays of 16 costs ~320 us per call, more than the 16 Python calls it
replaces (~100 us); the compiled kernel ~5 us.

The tips are independent, so the Jacobian of the item is block diagonal (one 6 x 6 block per rod);
:meth:`TipContactElement.exudyn_jacobian` forms the blocks by finite differences, perturbing local
coordinate k of every rod at once, and returns them as sparse triplets.

:func:`evaluate_tips` is the same compiled law on arrays of tip states (the post-processing's
contact forces and energy terms, for either evaluation).

A bead train (``weld.train``) extends the parameter vector by its beads (see ``_N_BEADS``); each tip
meets the bead nearest to it, the same arithmetic as the single bead's.
"""

from __future__ import annotations

import math
import types
import weakref
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from pig_exudyn import geometry
from pig_exudyn.errors import ConfigError
from pig_exudyn.flow.jit import njit
from pig_exudyn.geometry import bore_step
from pig_exudyn.model.contact import ContactLaw

#: Relative finite-difference increment of the Jacobian [-] and its floor [m, rad, m/s or rad/s]
#: (Exudyn's own numerical differentiation uses 1e-7 relative to max(abs(q), 1e-2)).
FD_RELATIVE = 1e-7
FD_FLOOR = 1e-9

#: Compiled forms of the laws of :data:`pig_exudyn.model.contact.NORMAL_FORCES` and ``FRICTION_COEFFICIENTS``.
NORMAL_CODES = {"kelvin": 0, "hunt_crossley": 1, "impact": 2}
FRICTION_CODES = {"stribeck": 0, "adams": 1}

# positions in the parameter vector of the kernels (see law_parameters)
_PIPE_RADIUS, _TIP_RADIUS, _HAS_WELD, _WELD_X, _WELD_RADIUS, _WELD_CIRCLE = range(6)
_NORMAL_LAW, _STIFFNESS, _EXPONENT, _DAMPING, _DAMPING_DEPTH, _HC_ALPHA = range(6, 12)
_FRICTION_LAW, _MU_STATIC, _MU_DYNAMIC, _STRIBECK, _REGULARIZATION, _STICTION, _TRANSITION, _BIAS = range(12, 20)
#: the clock-dependent wall (pig_exudyn.geometry.clock_wall); _CLOCK = 0 keeps the axisymmetric arithmetic
_CLOCK, _OVALITY, _OVALITY_ANGLE, _WELD_HEIGHT, _WELD_LENGTH, _HILO_HEIGHT, _HILO_START, _HILO_WIDTH = range(20, 28)
_HILO_RAMP = 28
#: the bore step (pig_exudyn.geometry.BoreStep); _HAS_STEP = 0 keeps the plain wall's arithmetic
_HAS_STEP, _STEP, _STEP_POSITION, _STEP_TAPER = range(29, 33)
#: the bead train (ContactLaw.train): its bead count, then (crest x, R_w, centre circle radius) per bead from
#: _TRAIN on; a count of 0 is the single bead of _WELD_X, _WELD_RADIUS, _WELD_CIRCLE (its arithmetic unchanged)
_N_BEADS, _TRAIN = 33, 34
#: fx, fy, fz, normal force, bead normal force, potential energy, dissipation power, and the bead normal
#: force's axial component (+x: the bead's back face pushing the tip forward, -x: its front face holding it)
_N_RESULTS = 8


def law_parameters(law: ContactLaw) -> np.ndarray:
    """The parameters of ``law`` as the kernels' vector (a law is not changed once made: build it once per law).

    Raises
    ------
    ConfigError
        A normal or friction law without a compiled form here (``contact.evaluation: per_tip`` has every law).
    """
    codes = []
    choices = ((law.law, NORMAL_CODES, "contact.law"), (law.friction, FRICTION_CODES, "contact.friction"))
    for name, table, key in choices:
        if name not in table:
            raise ConfigError(
                f"{name!r} has no compiled form for contact.evaluation vectorised; "
                f"use per_tip or one of {', '.join(table)}",
                key=key,
            )
        codes.append(float(table[name]))
    return np.array(
        [
            law.pipe_radius,
            law.tip_radius,
            1.0 if law.has_weld else 0.0,
            law.weld_x,
            law.weld_radius,
            law.weld_circle_radius,
            codes[0],
            law.stiffness,
            law.exponent,
            law.damping,
            law.damping_depth,
            law.hc_alpha,
            codes[1],
            law.mu_static,
            law.mu_dynamic,
            law.stribeck_velocity,
            law.regularization_velocity,
            law.stiction_velocity,
            law.friction_transition_velocity,
            law.sliding_velocity_bias,
            1.0 if law.clock_dependent else 0.0,
            law.ovality,
            law.ovality_angle,
            law.weld_height,
            law.weld_length,
            law.hilo_height,
            law.hilo_start,
            law.hilo_width,
            law.hilo_ramp,
            1.0 if law.has_step else 0.0,
            law.step,
            law.step_position,
            law.step_taper,
            float(len(law.train)),
            *(value for bead in law.train for value in bead),
        ]
    )


#: the kernels' vector of each law object, built on its first use (a law is not changed once made)
_KERNEL_PARAMETERS: weakref.WeakKeyDictionary[ContactLaw, np.ndarray] = weakref.WeakKeyDictionary()


def kernel_parameters(law: ContactLaw) -> np.ndarray:
    """:func:`law_parameters` of ``law``, built once per law object and kept while the law lives."""
    parameters = _KERNEL_PARAMETERS.get(law)
    if parameters is None:
        parameters = _KERNEL_PARAMETERS[law] = law_parameters(law)
    return parameters


# The law formulas of pig_exudyn.model.contact, for one tip's floats (same operations, same order).


@njit()
def _positive_part(x):
    return 0.5 * (x + abs(x))


@njit()
def _step(x, x0, h0, x1, h1):
    z = (x - x0) / (x1 - x0)
    z = _positive_part(z) - _positive_part(z - 1.0)
    return h0 + (h1 - h0) * (z * z * (3.0 - 2.0 * z))


@njit()
def _normal_force(d, d_dot, prm):
    """F_n [N] of the configured normal law at penetration d > 0 [m] and rate d_dot [m/s]."""
    law = prm[_NORMAL_LAW]
    if law == 0.0:  # kelvin
        return _positive_part(prm[_STIFFNESS] * d + prm[_DAMPING] * d_dot)
    elastic = prm[_STIFFNESS] * _positive_part(d) ** prm[_EXPONENT]
    if law == 1.0:  # hunt_crossley
        return _positive_part(elastic * (1.0 + 1.5 * prm[_HC_ALPHA] * d_dot))
    return _positive_part(elastic + _step(d, 0.0, 0.0, prm[_DAMPING_DEPTH], prm[_DAMPING]) * d_dot)  # impact


@njit()
def _friction_coefficient(slip, prm):
    """Effective friction coefficient [-] of the configured friction law at slip speed ``slip`` >= 0 [m/s]."""
    mu_s, mu_d = prm[_MU_STATIC], prm[_MU_DYNAMIC]
    if prm[_FRICTION_LAW] == 0.0:  # stribeck
        ratio = slip / prm[_STRIBECK]
        mu = mu_d + (mu_s - mu_d) * math.exp(-ratio * ratio)
        return mu * math.tanh(slip / prm[_REGULARIZATION])
    v_st, v_tr = prm[_STICTION], prm[_TRANSITION]  # adams
    if slip < v_st:
        return _step(slip, -v_st, -mu_s, v_st, mu_s)
    return _step(slip, v_st, mu_s, v_tr, mu_d)


def _compiled(function: Callable, **calls: Callable) -> Callable:
    """``function`` of :mod:`pig_exudyn.geometry` compiled, the geometry functions it ``calls`` compiled too.

    The geometry is written once, in plain Python; the kernels compile that same code (its globals
    pointed at the compiled forms of the functions it calls).
    """
    clone = types.FunctionType(function.__code__, {**function.__globals__, **calls}, function.__name__)
    return njit()(clone)


_clock_angle = _compiled(geometry.clock_angle)
_clock_wall = _compiled(
    geometry.clock_wall,
    wall_radius=_compiled(geometry.wall_radius),
    hilo_share=_compiled(geometry.hilo_share),
    bead_equivalent_radius=_compiled(geometry.bead_equivalent_radius),
)
_corner = _compiled(bore_step._corner)
_bore_step_surfaces = _compiled(
    bore_step.bore_step_surfaces, _corner=_corner, _cone=_compiled(bore_step._cone, _corner=_corner)
)


@njit()
def _clock_surface(surface, px, py, pz, rho, ey, ez, prm):
    """(penetration [m], unit normal, gradient [-]) of surface 0 (wall) or 1 (bead) at the tip's clock angle.

    The transcription of :meth:`pig_exudyn.model.contact.ContactLaw._clock_surfaces`; a penetration
    <= 0 means no contact.
    """
    wall, wall_slope, bead, bead_slope, circle, circle_slope = _clock_wall(
        _clock_angle(py, pz), prm[_PIPE_RADIUS], prm[_OVALITY], prm[_OVALITY_ANGLE], prm[_WELD_HEIGHT],
        prm[_WELD_LENGTH], prm[_HILO_HEIGHT], prm[_HILO_START], prm[_HILO_WIDTH], prm[_HILO_RAMP],
    )  # fmt: skip
    inv_rho = 1.0 / rho if rho > 0.0 else 0.0
    if surface == 0:
        b = wall_slope * inv_rho
        g = math.sqrt(1.0 + b * b)
        return rho + prm[_TIP_RADIUS] - wall, 0.0, (-ey + b * ez) / g, (-ez - b * ey) / g, g
    dx = px - prm[_WELD_X]
    drho = rho - circle
    dist = math.sqrt(dx * dx + drho * drho)
    if dist <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 1.0
    cx, cr = dx / dist, drho / dist
    a = (cr * circle_slope + bead_slope) * inv_rho
    g = math.sqrt(1.0 + a * a)
    return bead + prm[_TIP_RADIUS] - dist, cx / g, (cr * ey - a * ez) / g, (cr * ez + a * ey) / g, g


@njit()
def _bead_near(px, prm):
    """(crest x, R_w, centre circle radius) [m] of the bead nearest to ``px``: the single bead, or the train's.

    The transcription of :meth:`pig_exudyn.model.contact.ContactLaw.bead_near` (bisection on the sorted crests).
    """
    n = int(prm[_N_BEADS])
    if n == 0:
        return prm[_WELD_X], prm[_WELD_RADIUS], prm[_WELD_CIRCLE]
    low, high = 0, n  # the first crest at or ahead of px: index ``low`` after the bisection
    while low < high:
        mid = (low + high) // 2
        if prm[_TRAIN + 3 * mid] < px:
            low = mid + 1
        else:
            high = mid
    k = low
    if k == n or (k > 0 and px - prm[_TRAIN + 3 * (k - 1)] <= prm[_TRAIN + 3 * k] - px):
        k -= 1
    o = _TRAIN + 3 * k
    return prm[o], prm[o + 1], prm[o + 2]


@njit()
def _tip_contact(px, py, pz, vx, vy, vz, prm, out):
    """Contact of one tip sphere at p with velocity v: fills ``out`` (``_N_RESULTS`` slots, see there).

    The surfaces in the order of :meth:`ContactLaw.evaluate`: the wall (or the bore step's faces), then the bead.
    """
    rho = math.sqrt(py * py + pz * pz)
    if rho > 0.0:
        ey, ez = py / rho, pz / rho
    else:
        ey, ez = 0.0, 1.0
    for i in range(_N_RESULTS):
        out[i] = 0.0
    if prm[_CLOCK] != 0.0:
        for surface in range(2):  # 0 = wall, 1 = bead
            if surface == 1 and prm[_HAS_WELD] == 0.0:
                continue
            pen, nx, ny, nz, gradient = _clock_surface(surface, px, py, pz, rho, ey, ez, prm)
            if pen > 0.0:
                _add_surface(pen, nx, ny, nz, gradient, surface == 1, vx, vy, vz, prm, out)
        return
    if prm[_HAS_STEP] != 0.0:
        faces = _bore_step_surfaces(
            px, rho, prm[_TIP_RADIUS], prm[_PIPE_RADIUS], prm[_STEP], prm[_STEP_POSITION], prm[_STEP_TAPER]
        )
        for pen, nx, nr, on_taper in faces:
            if pen > 0.0:
                _add_surface(pen, nx, nr * ey, nr * ez, 1.0, on_taper == 1.0, vx, vy, vz, prm, out)
    else:
        pen = rho + prm[_TIP_RADIUS] - prm[_PIPE_RADIUS]
        if pen > 0.0:
            _add_surface(pen, 0.0, -ey, -ez, 1.0, False, vx, vy, vz, prm, out)  # from the wall into the pipe
    if prm[_HAS_WELD] == 0.0:
        return
    weld_x, weld_radius, weld_circle = _bead_near(px, prm)
    dx = px - weld_x
    drho = rho - weld_circle
    dist = math.sqrt(dx * dx + drho * drho)
    pen = weld_radius + prm[_TIP_RADIUS] - dist
    if pen > 0.0 and dist > 0.0:  # the normal from the bead's centre circle to the tip
        _add_surface(pen, dx / dist, drho / dist * ey, drho / dist * ez, 1.0, True, vx, vy, vz, prm, out)


@njit()
def _add_surface(pen, nx, ny, nz, gradient, is_feature, vx, vy, vz, prm, out):
    """Add one touched surface's normal force, friction and energy terms to ``out``."""
    vn = vx * nx + vy * ny + vz * nz  # = -penetration rate (times the gradient, below)
    if gradient == 1.0:
        fn = _normal_force(pen, -vn, prm)
        elastic = potential_force = prm[_STIFFNESS] * _positive_part(pen) ** prm[_EXPONENT]
    else:  # the force of the potential k d^e grad(d), grad(d) = gradient x the unit normal
        potential_force = prm[_STIFFNESS] * _positive_part(pen) ** prm[_EXPONENT]
        fn = gradient * _normal_force(pen, -gradient * vn, prm)
        elastic = gradient * potential_force
    sx = vx + prm[_BIAS] - vn * nx
    sy = vy - vn * ny
    sz = vz - vn * nz
    slip = math.sqrt(sx * sx + sy * sy + sz * sz)
    ft_over_slip = 0.0
    if slip > 0.0:
        ft_over_slip = _friction_coefficient(slip, prm) * fn / slip
    out[0] += fn * nx - ft_over_slip * sx
    out[1] += fn * ny - ft_over_slip * sy
    out[2] += fn * nz - ft_over_slip * sz
    out[3] += fn
    if is_feature:
        out[4] += fn
        out[7] += fn * nx
    out[5] += potential_force * pen / (prm[_EXPONENT] + 1.0)  # the elastic potential k d^(e+1) / (e+1)
    out[6] += -(fn - elastic) * vn + ft_over_slip * slip * slip


@njit()
def _tip_series(positions, velocities, prm, out):
    """The contact of ``m`` tip states (rows of positions/velocities, (m, 3)) into ``out`` (m, 7)."""
    for j in range(positions.shape[0]):
        _tip_contact(
            positions[j, 0],
            positions[j, 1],
            positions[j, 2],
            velocities[j, 0],
            velocities[j, 1],
            velocities[j, 2],
            prm,
            out[j],
        )


@njit()
def _rod_forces(q, q_t, reference, tip, prm, out):
    """Generalised contact forces (6 per rod) of Rxyz rods with coordinates ``reference + q`` into ``out``."""
    r0, r1, r2 = tip[0], tip[1], tip[2]
    state = np.empty(_N_RESULTS)
    for i in range(reference.shape[0]):
        o = 6 * i
        a, b, c = reference[i, 3] + q[o + 3], reference[i, 4] + q[o + 4], reference[i, 5] + q[o + 5]
        ca, sa, cb, sb, cc, sc = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(c), math.sin(c)
        # A = Rx(a) Ry(b) Rz(c)
        a00, a01, a02 = cb * cc, -cb * sc, sb
        a10, a11, a12 = sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb
        a20, a21, a22 = -ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb
        # omega_local = G_local psi_t, G_local = [[cb cc, sc, 0], [-cb sc, cc, 0], [sb, 0, 1]]
        at, bt, ct = q_t[o + 3], q_t[o + 4], q_t[o + 5]
        w0, w1, w2 = cb * cc * at + sc * bt, -cb * sc * at + cc * bt, sb * at + ct
        u0, u1, u2 = w1 * r2 - w2 * r1, w2 * r0 - w0 * r2, w0 * r1 - w1 * r0  # omega_local x r
        px = reference[i, 0] + q[o] + a00 * r0 + a01 * r1 + a02 * r2
        py = reference[i, 1] + q[o + 1] + a10 * r0 + a11 * r1 + a12 * r2
        pz = reference[i, 2] + q[o + 2] + a20 * r0 + a21 * r1 + a22 * r2
        vx = q_t[o] + a00 * u0 + a01 * u1 + a02 * u2
        vy = q_t[o + 1] + a10 * u0 + a11 * u1 + a12 * u2
        vz = q_t[o + 2] + a20 * u0 + a21 * u1 + a22 * u2
        _tip_contact(px, py, pz, vx, vy, vz, prm, state)
        fx, fy, fz = state[0], state[1], state[2]
        l0 = a00 * fx + a10 * fy + a20 * fz  # A^T f
        l1 = a01 * fx + a11 * fy + a21 * fz
        l2 = a02 * fx + a12 * fy + a22 * fz
        m0, m1, m2 = r1 * l2 - r2 * l1, r2 * l0 - r0 * l2, r0 * l1 - r1 * l0  # r x A^T f
        out[o], out[o + 1], out[o + 2] = fx, fy, fz
        out[o + 3] = cb * cc * m0 - cb * sc * m1 + sb * m2  # G_local^T m
        out[o + 4] = sc * m0 + cc * m1
        out[o + 5] = m2


@njit()
def _rod_jacobian(q, q_t, reference, tip, prm, factor_q, factor_q_t, blocks):
    """``-(factor_q dQ/dq + factor_q_t dQ/dq_t)`` of :func:`_rod_forces` as (n, 6, 6) blocks, finite differences.

    The rods do not interact, so perturbing local coordinate k of every rod at once gives column k of
    every block.
    """
    n = reference.shape[0]
    f0 = np.empty(6 * n)
    f1 = np.empty(6 * n)
    _rod_forces(q, q_t, reference, tip, prm, f0)
    blocks[:] = 0.0
    for is_rate in range(2):
        factor = factor_q_t if is_rate else factor_q
        if factor == 0.0:
            continue
        for k in range(6):
            qq, qq_t = q.copy(), q_t.copy()
            steps = np.empty(n)
            for i in range(n):
                value = q_t[6 * i + k] if is_rate else reference[i, k] + q[6 * i + k]
                steps[i] = max(FD_RELATIVE * abs(value), FD_FLOOR)
                if is_rate:
                    qq_t[6 * i + k] += steps[i]
                else:
                    qq[6 * i + k] += steps[i]
            _rod_forces(qq, qq_t, reference, tip, prm, f1)
            for i in range(n):
                for row in range(6):
                    blocks[i, row, k] -= factor * (f1[6 * i + row] - f0[6 * i + row]) / steps[i]


#: the one-tip law and its result count, for other compiled kernels (pig_exudyn.model.tree_kernel)
tip_contact = _tip_contact
N_RESULTS = _N_RESULTS


@dataclass(frozen=True)
class TipContacts:
    """Contact of many tips (SI); leading shape ``S`` of the tip states given to :func:`evaluate_tips`."""

    force: np.ndarray  #: [N] shape S + (3,), total contact force on each tip
    normal_force: np.ndarray  #: [N] shape S, sum of the normal force magnitudes (wall + bead)
    weld_normal_force: np.ndarray  #: [N] shape S, normal force of the bead alone
    potential_energy: np.ndarray  #: [J] shape S, penalty energy, summed over the surfaces
    dissipation_power: np.ndarray  #: [W] shape S, contact damping + friction, >= 0
    #: [N] shape S, the bead normal force's axial component (+x forward: the back face; -x: the front face)
    weld_axial_force: np.ndarray | None = None


def evaluate_tips(law: ContactLaw, positions: np.ndarray, velocities: np.ndarray) -> TipContacts:
    """Evaluate the contact law of ``law`` on many tip-sphere centres at once (the compiled law).

    Parameters
    ----------
    law : ContactLaw
        Parameters of the law (wall, bead, penalty, friction), read now.
    positions, velocities : numpy.ndarray
        Tip-sphere centres [m] and their velocities [m/s], shape ``S + (3,)``.

    Returns
    -------
    TipContacts
        Forces [N], energies [J] and dissipation [W] of every tip, leading shape ``S``.
    """
    p = np.ascontiguousarray(positions, dtype=float)
    v = np.ascontiguousarray(velocities, dtype=float)
    shape = p.shape[:-1]
    out = np.empty((int(np.prod(shape)), _N_RESULTS))
    _tip_series(p.reshape(-1, 3), v.reshape(-1, 3), kernel_parameters(law), out)
    out = out.reshape(shape + (_N_RESULTS,))
    return TipContacts(out[..., :3], out[..., 3], out[..., 4], out[..., 5], out[..., 6], out[..., 7])


class TipContactElement:
    """The contact of the tips of ``n`` rigid rods (Rxyz nodes), as one generalised-force function.

    Parameters
    ----------
    law : ContactLaw
        The one contact law of every tip in the dynamic solve; its kernel parameters are built here,
        once. A preload phase evaluates its own law inside :meth:`phase`.
    reference : numpy.ndarray
        Reference coordinates of the rod nodes, shape (n, 6): position [m] and Tait-Bryan angles [rad].
    tip_local : sequence of float
        Tip-sphere centre in each rod's frame [m].
    """

    def __init__(self, law: ContactLaw, reference: np.ndarray, tip_local):
        self.law = law
        self.parameters = kernel_parameters(law)  #: the kernels' vector of ``law``
        self._evaluated = self.parameters  # what the user functions evaluate: ``law``'s, or a phase's
        self.reference = np.ascontiguousarray(reference, dtype=float).reshape(-1, 6)
        self.tip_local = np.ascontiguousarray(tip_local, dtype=float)
        self.n_nodes = self.reference.shape[0]
        block = np.arange(self.n_nodes)[:, None, None] * 6
        local = np.arange(6)
        self._rows = np.broadcast_to(block + local[None, :, None], (self.n_nodes, 6, 6)).ravel()
        self._cols = np.broadcast_to(block + local[None, None, :], (self.n_nodes, 6, 6)).ravel()

    @contextmanager
    def phase(self, law: ContactLaw) -> Iterator[None]:
        """Evaluate ``law`` (a preload phase's) instead of :attr:`law` inside the ``with`` block."""
        self._evaluated = kernel_parameters(law)
        try:
            yield
        finally:
            self._evaluated = self.parameters

    def generalised_forces(self, q: np.ndarray, q_t: np.ndarray) -> np.ndarray:
        """Generalised contact forces on the rod coordinates (displacements ``q``), shape (6 n,) [N, N m]."""
        out = np.empty(6 * self.n_nodes)
        _rod_forces(
            np.asarray(q, dtype=float),
            np.asarray(q_t, dtype=float),
            self.reference,
            self.tip_local,
            self._evaluated,
            out,
        )
        return out

    def jacobian_blocks(self, q: np.ndarray, q_t: np.ndarray, factor_q: float, factor_q_t: float) -> np.ndarray:
        """``-(factor_q dQ/dq + factor_q_t dQ/dq_t)`` as (n, 6, 6) blocks (finite differences)."""
        blocks = np.empty((self.n_nodes, 6, 6))
        _rod_jacobian(
            np.asarray(q, dtype=float),
            np.asarray(q_t, dtype=float),
            self.reference,
            self.tip_local,
            self._evaluated,
            float(factor_q),
            float(factor_q_t),
            blocks,
        )
        return blocks

    # Exudyn user functions of the ObjectGenericODE2
    def exudyn_force(self, mbs, t, itemNumber, q, q_t):
        """forceUserFunction: the generalised contact forces (right-hand side)."""
        return self.generalised_forces(q, q_t)

    def exudyn_jacobian(self, mbs, t, itemNumber, q, q_t, fODE2, fODE2_t):
        """jacobianUserFunction: the block-diagonal Jacobian of the left-hand side, as sparse triplets."""
        blocks = self.jacobian_blocks(q, q_t, fODE2, fODE2_t)
        matrix = exu.MatrixContainer()
        size = 6 * self.n_nodes
        matrix.SetWithSparseMatrix(
            np.column_stack([self._rows, self._cols, blocks.ravel()]), size, size, useDenseMatrix=False
        )
        return matrix


def add_vectorised_contact(
    mbs: exu.MainSystem, law: ContactLaw, rod_nodes: list[int], tip_local, jacobian_function: bool = True
) -> tuple[int, TipContactElement]:
    """Add one ObjectGenericODE2 carrying the contact of every rod tip.

    Parameters
    ----------
    mbs : exudyn.MainSystem
    law : ContactLaw
        The contact law shared by all tips.
    rod_nodes : list of int
        Rxyz nodes of the rods, in segment order.
    tip_local : sequence of float
        Tip-sphere centre in each rod's frame [m].
    jacobian_function : bool
        Give the block-diagonal Jacobian function; without it Exudyn differentiates the whole item.

    Returns
    -------
    (int, TipContactElement)
        The item's index and the element (its generalised-force function).

    Raises
    ------
    ConfigError
        The law has no compiled form (see :func:`law_parameters`).
    """
    reference = np.array([mbs.GetNodeParameter(n, "referenceCoordinates") for n in rod_nodes])
    element = TipContactElement(law, reference, tip_local)  # refuses a law without compiled form, before any solve
    size = 6 * len(rod_nodes)
    mass = exu.MatrixContainer()
    mass.Initialize(size, size, useDenseMatrix=False)  # empty: the rods' inertia is in their rigid bodies
    item = eii.ObjectGenericODE2(
        name="tip_contacts",
        nodeNumbers=list(rod_nodes),
        massMatrix=mass,
        forceUserFunction=element.exudyn_force,
        visualization=eii.VObjectGenericODE2(show=False),
    )
    if jacobian_function:
        item.jacobianUserFunction = element.exudyn_jacobian
    return mbs.AddObject(item), element
