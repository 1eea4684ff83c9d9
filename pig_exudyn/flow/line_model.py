"""The reduced model of a whole line: a rigid PIG pushed by the medium, braked by friction and features.

The line's scale of :mod:`pig_exudyn.workflows.line` (``line.method: two_scale``). The PIG is one mass
M (body and discs) at the line position ``x`` of its centre; the medium is the two-column flow model of
:mod:`pig_exudyn.flow.column` over the whole line (the inlet ``upstream_length`` behind the start, the
outlet ``downstream_length`` past the line's end), on a grid that resolves the line's waves. Each step
solves, implicitly in the velocity at frozen face coefficients (:class:`~pig_exudyn.flow.rigid_pig.RigidPigLine`),

    M dv/dt = A (p_rear - p_front) - F0 s(v) - M g sin(theta(x)) - sum_d F_d(x) s(v),

with ``F0`` the preloaded steady friction of the multibody model (its Coulomb law at the wall; past a
bore step each disc's share changes to that of the bore the step leaves, ``LineDrive.friction_steps``), ``s(v)``
the regularised sign ``tanh(v / v_reg)`` (a PIG held at rest is held by up to the force, not pushed
back), ``theta`` the line's inclination (gravity along the pipe) and ``F_d`` a feature's brake on disc
``d`` while that disc's contact window lies over it.

A feature's passage law is the work it takes. A full multibody passage at entry speed ``v`` gives the
work of every wall force beyond the steady friction, ``W(v)`` [J] per disc
(:func:`pig_exudyn.analysis.passage_take.passage_take`); the reduced model spreads it evenly over the
disc's contact window of length ``2 a`` (``a`` the axial reach of a tip's contact either side of the
feature, :func:`pig_exudyn.geometry.contact_reach`), ``F_d = W / (2 a)``. The work is then exactly the
table's at any speed through the window, and a PIG whose drive cannot pay it stops in the window and
is held until the medium's pressure has built up: the surge of :mod:`studies/flow_surge.yaml` at line
scale. The momentum taken follows, ``J = F_d * (time in the window)``, ``W / v`` at a steady speed.

No Exudyn; SI floats.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from pig_exudyn.flow.column import PigFlowLine
from pig_exudyn.flow.rigid_pig import RigidPigLine

STANDARD_GRAVITY = 9.80665  #: [m/s^2] (only where a configuration gives none)
REGULARISATION_SPEED = 1e-3  #: [m/s] v_reg of s(v): 1 mm/s, far below any speed the line reports
STEPS_PER_WINDOW = 12  #: steps at least over a disc's contact window (the brake's work to ~1e-3)
NEWTON_ITERATIONS = 8  #: of a step's implicit velocity before Brent's bracketing takes over
#: [-] a column's cells may stretch this far from the target length (either way) before both are regridded
REGRID_STRETCH = 1.5


@dataclass(frozen=True)
class LineFeatureWindow:
    """One feature as the reduced line sees it.

    Parameters
    ----------
    index : int
        Its index in the line's feature list (girth welds and given features, by position).
    kind : str
        ``girth_weld``, ``dent`` or ``bore_step``.
    position : float
        Its centre [m] from the line's start.
    reach : float
        Half-length [m] of a disc's contact window about ``position``.
    """

    index: int
    kind: str
    position: float
    reach: float


@dataclass
class FeatureCrossing:
    """What the reduced line saw at one feature (filled in as the PIG passes it)."""

    index: int
    kind: str
    position: float  #: [m]
    entry_time_s: float = math.nan  #: the front disc's window opens
    entry_speed_m_s: float = math.nan
    entry_pressure_rear_pa: float = math.nan
    entry_pressure_front_pa: float = math.nan
    work_j: tuple[float, float] = (math.nan, math.nan)  #: [J] front and rear disc, the law at the entry speed
    exit_time_s: float = math.nan  #: the rear disc's window closes
    exit_speed_m_s: float = math.nan
    impulse_n_s: float = 0.0  #: [N s] the brake's impulse over both windows (the momentum taken)


@dataclass(frozen=True)
class LineHistory:
    """The reduced line's record, one row per recorded time (SI)."""

    time: np.ndarray  #: [s]
    position: np.ndarray  #: [m] the PIG's centre from the line's start
    velocity: np.ndarray  #: [m/s]
    pressure_rear: np.ndarray  #: [Pa]
    pressure_front: np.ndarray  #: [Pa]
    crossings: tuple[FeatureCrossing, ...] = ()
    arrival_time_s: float = math.nan  #: when the centre reached the line's end (NaN: it did not in the time)
    steps: int = 0
    regrids: int = 0  #: times the flow's columns were put back on cells near the target length


@dataclass
class LineDrive:
    """The reduced line's forces beside the medium's (see the module text).

    Parameters
    ----------
    mass : float
        M [kg], everything that moves axially.
    steady_friction : float
        F0 [N], positive.
    disc_offsets : sequence of float
        Axial positions [m] of the discs' contact points from the centre (front first).
    inclination : callable
        ``inclination(x)`` [rad] up the line at position x [m].
    gravity : float
        g [m/s^2].
    """

    mass: float
    steady_friction: float
    disc_offsets: Sequence[float]
    inclination: Callable[[float], float]
    gravity: float = STANDARD_GRAVITY
    brakes: list[float] = field(default_factory=list)  #: [N] per disc, this step's feature brake
    position: float = 0.0  #: [m] this step's centre
    #: bore steps: (position [m], per disc the change of its steady friction [N]) - a disc past a step's
    #: window centre slides at the friction of the bore the step leaves (by position)
    friction_steps: tuple[tuple[float, tuple[float, ...]], ...] = ()

    def friction(self) -> float:
        """The steady friction F0 at this step's position: the discs past a bore step at its bore's.

        Returns
        -------
        float
            [N] F0 plus each bore step's change for the discs past its window centre.
        """
        total = self.steady_friction
        for place, changes in self.friction_steps:
            total += sum(c for offset, c in zip(self.disc_offsets, changes) if self.position + offset >= place)
        return total

    def resistance(self, v: float) -> float:
        """The friction, gravity and the features' brakes opposing the PIG.

        Parameters
        ----------
        v : float
            [m/s] the PIG's velocity.

        Returns
        -------
        float
            [N] the resistance, positive against forward motion.
        """
        sign = math.tanh(v / REGULARISATION_SPEED)
        slope = self.mass * self.gravity * math.sin(self.inclination(self.position))
        return (self.friction() + sum(self.brakes)) * sign + slope

    def resistance_slope(self, v: float) -> float:
        """The resistance's derivative by the velocity (the regularised sign's slope).

        Parameters
        ----------
        v : float
            [m/s] the PIG's velocity.

        Returns
        -------
        float
            [N s/m] d resistance / dv.
        """
        sech2 = 1.0 - math.tanh(v / REGULARISATION_SPEED) ** 2
        return (self.friction() + sum(self.brakes)) * sech2 / REGULARISATION_SPEED


def run_line(
    flow: PigFlowLine,
    drive: LineDrive,
    features: Sequence[LineFeatureWindow],
    work_law: Callable[[LineFeatureWindow, float], tuple[float, float]],
    *,
    start_velocity: float,
    length: float,
    max_time: float,
    record_every: float = 0.05,
    progress: Callable[[float], None] | None = None,
    cell_length: float | None = None,
) -> LineHistory:
    """Run the PIG from the line's start to its end (or ``max_time``).

    Parameters
    ----------
    flow : PigFlowLine
        The flow over the line, started (:meth:`PigFlowLine.set_steady`); its displacement is the position.
    drive : LineDrive
        Mass, friction, inclination and disc offsets.
    features : sequence of LineFeatureWindow
        The features, by position.
    work_law : callable
        ``work_law(feature, entry_speed)`` -> (front disc, rear disc) work [J] the passage takes.
    start_velocity : float
        [m/s] at t = 0 (the flow's steady state).
    length : float
        [m] the line; the run ends when the centre reaches it.
    max_time : float
        [s] the run ends then at the latest (a PIG held for good).
    record_every : float
        [s] between recorded rows (every crossing is recorded in full regardless).
    progress : callable, optional
        Called with the share [-] of the line travelled, about every 1 %.
    cell_length : float, optional
        [m] the target cell length (the one the flow was built with): once either column's cells leave
        [target / :data:`REGRID_STRETCH`, :data:`REGRID_STRETCH` target], both columns are regridded
        (:meth:`PigFlowLine.regrid`) to ``max(2, round(column length / target))`` cells. Without it the
        columns keep their cell counts and stretch with the PIG (the upstream cells grow, the downstream
        ones shrink, and the CFL step with them).

    Returns
    -------
    LineHistory
        The record and one :class:`FeatureCrossing` per feature reached.
    """
    pig = RigidPigLine(flow, drive.mass, drive.resistance, start_velocity)
    crossings = {f.index: FeatureCrossing(f.index, f.kind, f.position) for f in features}
    finder = _Finder(features, drive)
    rows = [_row(flow, start_velocity)]
    next_record, next_progress, steps, regrids = record_every, 0.01, 0, 0
    while flow.displacement < length and flow.time < max_time:
        if cell_length is not None and _keep_cells(flow, cell_length):
            regrids += 1  # the step below reads the new cells' stable step
        near = finder.near(flow.displacement)
        dt = _step_size(flow, near, pig.velocity)
        _set_brakes(drive, near, finder, crossings, work_law, flow, pig.velocity)
        v_new = _implicit_velocity(pig, drive, dt)
        flow.advance(flow.time + dt, flow.displacement + dt * v_new)
        pig.velocity = v_new
        steps += 1
        _book_impulse(drive, near, finder, crossings, dt, v_new)
        if flow.time >= next_record:
            rows.append(_row(flow, v_new))
            next_record = flow.time + record_every
        if progress is not None and flow.displacement >= next_progress * length:
            progress(min(flow.displacement / length, 1.0))
            next_progress += 0.01
    rows.append(_row(flow, pig.velocity))
    arrival = flow.time if flow.displacement >= length else math.nan
    data = np.asarray(rows, dtype=float)
    reached = tuple(c for c in crossings.values() if not math.isnan(c.entry_time_s))
    return LineHistory(*data.T, crossings=reached, arrival_time_s=arrival, steps=steps, regrids=regrids)


def _keep_cells(flow: PigFlowLine, target: float) -> bool:
    """Regrid both columns to cells near ``target`` [m] if either column's cells left the stretch band.

    Both at once: the one regrid's smoothing of the state is paid for both columns, and the other column's
    cells, which are inside the band, come back to the target too (the next regrid is further away).
    """
    lengths = flow.cell_lengths()
    if all(target / REGRID_STRETCH <= dx <= REGRID_STRETCH * target for dx in lengths):
        return False
    now = (flow.upstream_cells, flow.downstream_cells)
    cells = tuple(max(2, round(dx * n / target)) for dx, n in zip(lengths, now))
    if cells == now:  # a column under 2 / 1.5 targets long is below the band on its 2 cells: nothing to gain
        return False
    flow.regrid(*cells)
    return True


def _implicit_velocity(pig: RigidPigLine, drive: LineDrive, dt: float) -> float:
    """v+ of the step's implicit equation by Newton's method (the medium's force is affine in v for a
    sealed PIG, so it converges in one or two iterations); Brent's bracketing where it does not."""
    flow, mass, v = pig.flow, pig.mass, pig.velocity
    x = v
    for _ in range(NEWTON_ITERATIONS):
        residual = mass * (x - v) / dt - flow.force(x) + drive.resistance(x)
        slope = mass / dt - flow.force_derivative(x) + drive.resistance_slope(x)
        step = residual / slope
        x -= step
        if abs(step) <= 1e-12 * max(1.0, abs(x)):
            return x
    return pig.solve_velocity(dt)  # near rest the regularised sign is steep: bracket it


def _row(flow: PigFlowLine, velocity: float) -> tuple[float, float, float, float, float]:
    p_rear, p_front, _ = flow.face_pressures(velocity)
    return (flow.time, flow.displacement, velocity, p_rear, p_front)


class _Finder:
    """The features near the PIG, found by bisection of their positions (the line may hold thousands)."""

    def __init__(self, features: Sequence[LineFeatureWindow], drive: LineDrive):
        self.features = list(features)
        self.positions = np.array([f.position for f in self.features], dtype=float)
        self.offsets = tuple(drive.disc_offsets)
        self.front, self.rear = max(self.offsets), min(self.offsets)
        self.reach = max((f.reach for f in self.features), default=0.0)

    def places(self, feature: LineFeatureWindow, x: float) -> list[float]:
        """Per disc its place in the feature's window [-]: <0 before, 0..1 inside, >1 past."""
        start, width = feature.position - feature.reach, 2.0 * feature.reach
        return [(x + offset - start) / width for offset in self.offsets]

    def near(self, x: float) -> list[LineFeatureWindow]:
        """The features whose window some disc lies in or is about to enter (within one window)."""
        margin = 3.0 * self.reach
        lo = int(np.searchsorted(self.positions, x + self.rear - margin, side="left"))
        hi = int(np.searchsorted(self.positions, x + self.front + margin, side="right"))
        return [f for f in self.features[lo:hi] if any(-1.0 <= p <= 2.0 for p in self.places(f, x))]


def _step_size(flow: PigFlowLine, near: Sequence[LineFeatureWindow], v: float) -> float:
    """The flow's stable step, shortened near a window so that a window takes STEPS_PER_WINDOW steps."""
    dt = flow.stable_step
    speed = max(abs(v), REGULARISATION_SPEED)
    for feature in near:
        dt = min(dt, 2.0 * feature.reach / speed / STEPS_PER_WINDOW)
    return dt


def _set_brakes(drive, near, finder, crossings, work_law, flow, v) -> None:
    """Each disc's brake this step: its feature's work over the window, the law read when the front enters."""
    x = flow.displacement
    drive.position = x
    drive.brakes = [0.0] * len(drive.disc_offsets)
    for feature in near:
        crossing = crossings[feature.index]
        places = finder.places(feature, x)
        if math.isnan(crossing.entry_time_s) and places[0] >= 0.0:
            p_rear, p_front, _ = flow.face_pressures(v)
            crossing.entry_time_s, crossing.entry_speed_m_s = flow.time, v
            crossing.entry_pressure_rear_pa, crossing.entry_pressure_front_pa = p_rear, p_front
            crossing.work_j = tuple(float(w) for w in work_law(feature, v))
        for disc, place in enumerate(places):
            if 0.0 <= place < 1.0 and not math.isnan(crossing.entry_time_s):
                drive.brakes[disc] += crossing.work_j[disc] / (2.0 * feature.reach)
        if places[-1] >= 1.0 and math.isnan(crossing.exit_time_s) and not math.isnan(crossing.entry_time_s):
            crossing.exit_time_s, crossing.exit_speed_m_s = flow.time, v


def _book_impulse(drive, near, finder, crossings, dt, v_new) -> None:
    """Add this step's brake impulse to the crossing it belongs to (the momentum the feature took)."""
    if not any(drive.brakes):
        return
    sign = math.tanh(v_new / REGULARISATION_SPEED)
    for feature in near:
        crossing = crossings[feature.index]
        for disc, place in enumerate(finder.places(feature, drive.position)):
            if 0.0 <= place < 1.0 and not math.isnan(crossing.entry_time_s):
                crossing.impulse_n_s += crossing.work_j[disc] / (2.0 * feature.reach) * sign * dt
