"""What a full multibody passage takes from the PIG: the work and momentum of the wall beyond steady friction.

The passage law of the reduced line (:mod:`pig_exudyn.flow.line_model`). Over a flow-driven case's
record the PIG's axial momentum and mechanical energy obey

    M (v1 - v0)           = int (F_flow - F0) dt - J,
    M (v1^2 - v0^2) / 2   = int (F_flow - F0) v dt - W,

with ``F_flow`` the medium's force on the body, ``F0`` the preloaded steady friction and ``J``, ``W`` the
impulse and the energy the passage takes from the PIG's motion beyond ``F0`` - the bead's normal
forces, the extra friction they bring, and what the discs keep: their ringing at the record's end
(under 1 mJ after a weld, measured) and, past a bore step, the elastic energy of their new
compression (0.66 J for a 0.8 mm narrowing of the paper's PIG). Both are read off the series by these
balances, so they need no estimate of which force is "the bead's". The energy is the rigid PIG's,
``M v^2 / 2`` at the body's axial velocity, because the reduced line moves a rigid mass: energy stored
in the discs does not move it. The work is split between the discs at the rear disc's first bead
touch: what the wall took before it is the front disc's passage (the rear disc then still slides at
F0). ``M`` is the PIG's whole mass (body and disc segments), the mass the reduced line moves. Past a
bore step ``F0`` is each disc's friction in the bore it is in (:func:`step_friction`).

Pure numpy on a :class:`~pig_exudyn.results.timeseries.TimeSeries`; no Exudyn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pig_exudyn.results.timeseries import TimeSeries


@dataclass(frozen=True)
class PassageTake:
    """The impulse and work a passage took beyond the steady friction (SI), and its speeds."""

    impulse_n_s: float  #: J [N s], positive: the wall held the PIG back
    work_j: float  #: W [J], positive: the wall took energy
    front_work_j: float  #: [J] the share before the rear disc's first touch
    rear_work_j: float  #: [J] the rest
    entry_speed_m_s: float  #: [m/s] at the record's start
    exit_speed_m_s: float  #: [m/s] at its end
    least_speed_m_s: float  #: [m/s] the slowest the PIG went


def _force_column(series: TimeSeries) -> str:
    return "flow_force_n" if series.has("flow_force_n") else "drive_force_n"


def passage_take(
    series: TimeSeries, mass: float, steady_friction: float | np.ndarray, rear_first_touch: float | None
) -> PassageTake:
    """The impulse and work of the wall beyond steady friction over a case's record.

    Parameters
    ----------
    series : TimeSeries
        The case's series (``time_s``, ``axial_velocity_m_s``, the drive's force).
    mass : float
        M [kg], the PIG's whole mass.
    steady_friction : float or numpy.ndarray
        F0 [N] of the preloaded steady state, or per sample (a bore step's, :meth:`StepFriction.at`).
    rear_first_touch : float or None
        [s] the rear disc's first bead touch (None: all the work is the front disc's).

    Returns
    -------
    PassageTake
        J, W, its split by disc and the speeds.
    """
    t = np.asarray(series["time_s"], dtype=float)
    v = np.asarray(series["axial_velocity_m_s"], dtype=float)
    excess = np.asarray(series[_force_column(series)], dtype=float) - steady_friction
    energy = 0.5 * mass * v * v  # the rigid PIG's (module text): what the discs store does not move it
    impulse = float(np.trapezoid(excess, t)) - mass * float(v[-1] - v[0])
    power = excess * v
    work_to = np.concatenate(([0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t)))) - (energy - energy[0])
    work = float(work_to[-1])
    if rear_first_touch is None or not math.isfinite(rear_first_touch):
        front = work
    else:
        front = float(np.interp(rear_first_touch, t, work_to))
    return PassageTake(impulse, work, front, work - front, float(v[0]), float(v[-1]), float(v.min()))


#: [s] the record's last stretch whose mean normal forces are the discs' steady ones past a bore step
#: (its settling time, PASSAGE_SETTLE = 50 ms, spans several periods of the discs' 50-190 Hz modes)
AFTER_STEP_SPAN = 0.02


@dataclass(frozen=True)
class StepFriction:
    """Each disc's steady friction before and past a bore step (SI), and when it changes in a record.

    The friction of sliding tips is the friction law's coefficient times their normal force, the
    same law at every tip: the preload's ratio ``kappa = F0 / (N_front + N_rear)`` turns a disc's
    normal force into its friction, before the step (the preload's forces) and past it (the mean of the
    record's last :data:`AFTER_STEP_SPAN`).
    """

    before_n: tuple[float, float]  #: [N] front, rear disc
    after_n: tuple[float, float]  #: [N]
    switch_s: tuple[float, float]  #: [s] when each disc's contact point crosses the step's window centre

    @property
    def change_n(self) -> tuple[float, float]:
        """[N] per disc, the friction past the step less that before it."""
        return tuple(a - b for a, b in zip(self.after_n, self.before_n, strict=True))

    def at(self, time: np.ndarray) -> np.ndarray:
        """F0(t) [N]: both discs' friction, each switched at its crossing."""
        t = np.asarray(time, dtype=float)
        return sum(np.where(t < s, b, a) for b, a, s in zip(self.before_n, self.after_n, self.switch_s, strict=True))


def step_friction(
    series: TimeSeries,
    steady_friction: float,
    steady_normals: tuple[float, float],
    disc_positions: tuple[float, float],
    centre: float,
) -> StepFriction:
    """The discs' friction about a bore step over a passage's record (see :class:`StepFriction`).

    Parameters
    ----------
    series : TimeSeries
        The passage (``time_s``, ``axial_position_m``, ``normal_force_{front,rear}_disc_n``).
    steady_friction : float
        F0 [N] of the preload, before the step.
    steady_normals : (float, float)
        [N] the preload's normal force of the front and the rear disc.
    disc_positions : (float, float)
        [m] the discs' contact points at t = 0 (their hinge planes).
    centre : float
        [m] the step's window centre, where the line switches the friction.

    Returns
    -------
    StepFriction
        Before, after and the switch times.
    """
    t = np.asarray(series["time_s"], dtype=float)
    travel = np.asarray(series["axial_position_m"], dtype=float)
    travel = np.maximum.accumulate(travel - travel[0])  # the furthest reached: a first crossing
    kappa = steady_friction / sum(steady_normals)
    last = t >= t[-1] - AFTER_STEP_SPAN
    after = tuple(kappa * float(np.mean(series[f"normal_force_{d}_disc_n"][last])) for d in ("front", "rear"))
    switch = tuple(float(np.interp(centre - x, travel, t)) for x in disc_positions)
    return StepFriction(tuple(kappa * n for n in steady_normals), after, switch)
