"""Reduced axial models of paper Sec. 3: Eqs. 17-25 (the bead compresses the radial springs) and 26-34
(the bead turns the rods), solved with scipy's implicit integrators, and their linearised frequencies.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from pig_exudyn.analysis.theory.bead import BeadProfile, RodBeadGeometry
from pig_exudyn.analysis.theory.disc import natural_frequencies_hz
from pig_exudyn.config.records import PigConfig

FloatArray = np.ndarray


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
        events = _next_switch_event(contacts)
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
    return _response(model, method, nfev, n, imposed, times, states, accelerations)


def _next_switch_event(contacts: _Contacts) -> list | None:
    """A terminal event on x reaching the next switch of the contact set (None when none is left)."""
    if not contacts.switches:
        return None
    target = contacts.switches[0][0]

    def reach(_t, state, target=target):
        return state[0] - target

    reach.terminal, reach.direction = True, 1.0
    return [reach]


def _response(model: str, method: str, nfev: int, n: int, imposed, times, states, accelerations) -> PassageResponse:
    """The pieces of a piecewise integration joined into one :class:`PassageResponse`."""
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
