"""The preloaded steady sliding state of a PIG, found before any dynamic solve.

The PIG starts already sliding at the motion velocity in its preloaded steady state, so no start-up
transient is left when the front disc reaches the weld. That state is found by a static solve in
which the body's axial position and roll angle are pinned and the friction law sees the steady slip
velocity (a :class:`~pig_exudyn.model.contact.ContactPhase` with ``sliding_velocity_bias``): the
tips then carry their interference preload, the rods lean back under the sliding friction, the body
sags under gravity. Newton starts from a disc pre-compressed by its expected share of the
interference, and the friction is ramped up over a few static solves (a large interference with full
friction at once makes Newton overshoot): each stage is a phase of its own, evaluated inside
``PigSystem.contact_phase``; the system's contact laws stay those of the dynamic solve. The steady
friction force is read from the contact forces of the last phase. The predicted weld windows are the
front and the rear disc's at each bead (:func:`pig_exudyn.geometry.weld_beads`): front then rear, bead
by bead - one bead's pair without a train.

:func:`find_steady_state` returns the steady state as values; :func:`preloaded_system`, the one way
to get a system ready for a dynamic solve, a linearisation or a replay, builds, preloads, and installs
it in the drive law once.
"""

from __future__ import annotations

import math
from dataclasses import replace

import exudyn as exu
import numpy as np

from pig_exudyn.config.records import PigConfig
from pig_exudyn.errors import SimulationError
from pig_exudyn.geometry import BoreStep, WeldBead, weld_beads
from pig_exudyn.model.ancf import precompress_ring, ring_states_now, ring_support_stiffness
from pig_exudyn.model.builder import PigSystem, build_pig_system, radial_axis
from pig_exudyn.model.contact import ContactPhase, support_compression
from pig_exudyn.results.records import SteadyState
from pig_exudyn.simulate.solver import static_settings


def preloaded_system(cfg: PigConfig) -> tuple[PigSystem, SteadyState]:
    """Build the system of ``cfg`` and bring it to its preloaded steady sliding state.

    Parameters
    ----------
    cfg : PigConfig
        The resolved configuration.

    Returns
    -------
    (PigSystem, SteadyState)
        The system, its initial configuration the steady state, the preload pins off and the drive
        law installed with the steady friction and the predicted weld windows; and the steady
        state's numbers.

    Raises
    ------
    SimulationError
        The static preload solve failed.
    """
    system = build_pig_system(cfg)
    steady = find_steady_state(system)
    system.drive_law.install(steady.friction_force_n, steady.pulse_windows_s)
    return system, steady


def sliding_phase(cfg: PigConfig, friction_scale: float = 1.0) -> ContactPhase:
    """The preload's contact phase: steady sliding at the motion velocity, friction scaled by ``friction_scale``."""
    return ContactPhase(friction_scale, cfg.drive.velocity)


def find_steady_state(system: PigSystem) -> SteadyState:
    """Static solve of the steady sliding state; leaves it as the system's initial configuration, the pins off.

    The drive law is not touched (it gives no force until installed); the contact laws are evaluated
    in the preload's phases (:func:`sliding_phase`), not changed.
    """
    cfg, mbs = system.config, system.mbs
    unloaded_x = [float(p[0]) for p in tip_positions_now(system)]
    unloaded = np.array(mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial))
    _precompress_discs(system)
    try:
        _solve_preload(system)
    except SimulationError:
        if cfg.disc.interference <= 0.0:
            raise
        _ramp_interference(system, unloaded)  # the same equilibrium by another path (its docstring)
    _refuse_folded_rods(system, unloaded_x)
    steady = _steady_state(system, sliding_phase(cfg))
    _make_initial(mbs)
    for pin in system.preload_constraints:
        mbs.SetObjectParameter(pin, "activeConnector", False)
    return steady


def _steady_state(system: PigSystem, phase: ContactPhase) -> SteadyState:
    """Friction, normal forces and tip positions at the current (static) configuration, the laws in ``phase``."""
    mbs = system.mbs
    forces = {"front": [], "rear": []}
    tips_x = {"front": [], "rear": []}
    friction = 0.0
    for seg, position in zip(system.segments, tip_positions_now(system), strict=True):
        state = seg.contact_law.in_phase(phase).evaluate(*position, 0.0, 0.0, 0.0)
        friction -= state.force[0]
        forces[seg.disc].append(state.normal_force)
        tips_x[seg.disc].append(position[0])
    for ring in system.rings:  # the ring's contact points stand for the tips
        state, points = ring_states_now(mbs, ring, ring.contact_law.in_phase(phase))
        friction -= float(np.sum(state.force[:, 0]))
        forces[ring.disc].append(float(np.sum(state.normal_force)))
        tips_x[ring.disc].extend(points[:, 0])
    mean_x = {d: float(np.mean(tips_x[d])) for d in ("front", "rear")}
    cfg = system.config
    windows = tuple(_weld_window(cfg, bead, mean_x[d]) for bead in weld_beads(cfg) for d in ("front", "rear"))
    step = BoreStep.from_config(cfg)
    if step.exists:  # the taper's windows after the bead's (the planner merges them by time)
        windows += tuple(
            step.contact_window(mean_x[d], cfg.contact.tip_radius, cfg.drive.velocity) for d in ("front", "rear")
        )
    return SteadyState(
        friction,
        float(np.sum(forces["front"])),
        float(np.sum(forces["rear"])),
        float(np.mean(tips_x["front"])),
        float(np.mean(tips_x["rear"])),
        windows,
    )


FRICTION_RAMP = (0.0, 0.25, 0.5, 0.75, 1.0)  #: friction fractions of the staged preload solve
#: the smallest friction stage a failed stage is halved down to before the preload gives up [-]
MIN_FRICTION_STAGE = 1.0 / 64.0


#: shares of the interference of the preload's second path, each at full friction (the wall moved out by the rest)
INTERFERENCE_RAMP = (0.25, 0.5, 0.75, 1.0)


def _ramp_interference(system: PigSystem, unloaded: np.ndarray) -> None:
    """The preload's second path: the interference in stages, the rods leaning back from the first.

    A large interference loads each rod's tip past the column limit of its hinge spring, ``F l > k3``
    (:func:`folding_hint`): upright, the rod has no stable equilibrium, and Newton from the upright
    guess fails even at a little friction. The equilibrium a sliding disc reaches - its rods leaning
    back, as the dynamic passage of a narrowing shows (2 mm more on the paper's disc: 25-28 degrees) -
    is reached here along that branch: the wall first moved out so that a quarter of the interference
    is left, the friction ramped in there (:func:`_solve_preload`), then the wall moved back in stages
    (:data:`INTERFERENCE_RAMP`) at full friction, each from the last equilibrium, a failed stage halved
    down to :data:`MIN_FRICTION_STAGE` of the interference.
    """
    cfg, mbs = system.config, system.mbs
    interference = cfg.disc.interference
    for configuration in (exu.ConfigurationType.Initial, exu.ConfigurationType.Current):
        mbs.systemData.SetODE2Coordinates(unloaded, configuration=configuration)
    _precompress_discs(system, INTERFERENCE_RAMP[0] * interference)
    _solve_preload(system, (1.0 - INTERFERENCE_RAMP[0]) * interference)
    _staged_solves(
        system,
        INTERFERENCE_RAMP[1:],
        lambda share: replace(sliding_phase(cfg), wall_offset=(1.0 - share) * interference),
        lambda share: f"{share:.0%} of the interference",
        reached=INTERFERENCE_RAMP[0],
    )


def _solve_preload(system: PigSystem, wall_offset: float = 0.0) -> None:
    """Static solves with the friction ramped up, each starting from the previous equilibrium.

    The sliding friction leans the rods back; applied at once on a large interference, Newton
    overshoots, so the friction is switched on in stages (:data:`FRICTION_RAMP`), each a contact
    phase of its own. A stage whose Newton fails (near the rods' fold-back Newton can cycle: seen with
    stiff contacts and long rods) is retried from the last equilibrium at half the friction step,
    down to :data:`MIN_FRICTION_STAGE`. The equilibrium does not depend on the path: the stages only
    give Newton a start near it, and a case that converges on the shipped ramp takes exactly it.
    """
    cfg = system.config

    def phase(fraction: float) -> ContactPhase:
        sliding = sliding_phase(cfg, fraction)
        return replace(sliding, wall_offset=wall_offset) if wall_offset else sliding

    _staged_solves(system, FRICTION_RAMP, phase, lambda fraction: f"{fraction:.0%} friction")


def _staged_solves(system: PigSystem, stages, phase_of, what, reached: float | None = None) -> None:
    """Static solves over ``stages``, each in ``phase_of(stage)`` from the last equilibrium; a failed stage is
    retried at half the step from the last one reached, down to :data:`MIN_FRICTION_STAGE` (the first
    stage, with none reached, is not halved). ``what(stage)`` names a stage in the error.
    """
    cfg, mbs = system.config, system.mbs
    settings = static_settings(cfg)
    stages = list(stages)
    while stages:
        stage = stages[0]
        try:
            with system.contact_phase(phase_of(stage)):
                mbs.SolveStatic(settings)
        except exu.ExudynError as exc:
            half = None if reached is None else reached + 0.5 * (stage - reached)
            if half is None or half - reached < MIN_FRICTION_STAGE:
                raise SimulationError(
                    f"preload (steady sliding) solve failed at {what(stage)}: {exc}{folding_hint(cfg)}"
                ) from None
            stages.insert(0, half)  # SolveStatic starts again from the initial state: the last equilibrium
            continue
        _make_initial(mbs)
        reached = stages.pop(0)


FOLDED_LEAN_DEG = 60.0  #: [deg] a rod leaning back further than this from radial has folded: no sealing lip left
#: [deg] a rod leaning forward more than this slides against its own friction: the other branch of the fold
FORWARD_LEAN_DEG = 5.0


def _refuse_folded_rods(system: PigSystem, unloaded_x: list[float]) -> None:
    """Refuse an equilibrium whose rods have folded: back past :data:`FOLDED_LEAN_DEG`, or forward.

    With the body pinned axially, a tip behind its unloaded place by dx leans its rod back by
    asin(dx / l); sliding friction drags every tip back, so a steady sliding disc leans back. Past
    fold-back a static solve can still find an equilibrium - the rods lying back, or folded forward
    against their own friction (seen: 9 mm interference on 20 mm rods, 19 degrees forward) - which no
    sealing disc is; halving the friction stages must not turn such a case into a result (checks.py
    warns at input where the bead plus the interference fold the rods by more than 60 degrees).
    """
    length = system.config.disc.rod_length
    back = [x0 - float(p[0]) for x0, p in zip(unloaded_x, tip_positions_now(system), strict=True)]
    if not back:
        return
    leans = [math.degrees(math.asin(max(-1.0, min(1.0, b / length)))) for b in back]
    if max(leans) > FOLDED_LEAN_DEG or min(leans) < -FORWARD_LEAN_DEG:
        worst = max(leans, key=abs)
        way = "back" if worst > 0 else "forward, against the sliding friction"
        raise SimulationError(
            f"preload (steady sliding): the rods fold (a rod leans {abs(worst):.0f} degrees {way}; upright discs "
            f"lean back by less than {FOLDED_LEAN_DEG:g}){folding_hint(system.config)}"
        )


def folding_hint(cfg: PigConfig) -> str:
    """Why a preload may fail: a rod is a column on its hinge spring and folds back under its tip load.

    Its tip preload F (the interference shared by the disc springs and the contact in series) times its
    length l against the hinge stiffness k3: beyond F l > k3 there is no upright equilibrium. Returns
    ``"; ..."`` naming the numbers when F l exceeds 0.8 k3 (gravity adds to the lower tips), else ``""``.
    """
    d = cfg.disc
    k_disc = d.k_radial + 4.0 * d.k_circumferential * math.sin(math.pi / d.segments) ** 2
    compression = support_compression(d.interference, k_disc, cfg.contact)
    moment = k_disc * compression * d.rod_length  # [N m] tip preload x rod length
    if moment <= 0.8 * d.k_axial:
        return ""
    return (
        f"; the rods likely fold back: tip preload {k_disc * compression:.3g} N x rod length "
        f"{d.rod_length * 1e3:.3g} mm = {moment:.3g} N*m against the hinge stiffness disc.k_axial "
        f"{d.k_axial:.3g} N*m/rad (lower disc.interference or disc.rod_length, or stiffen disc.k_axial)"
    )


def _precompress_discs(system: PigSystem, interference: float | None = None) -> None:
    """Start Newton near the preloaded state: move every block and rod radially inward.

    The unloaded disc penetrates the wall by the interference; the share taken by the disc springs
    (contact and disc in series; uniform compression: k1 + 4 k2 sin^2(theta/2) per segment) is
    applied as the initial guess, so the static solve starts with the tips just penetrating. The
    share solves ``k_disc s = k (i - s)^e``, so it holds for a nonlinear contact too.
    """
    cfg, mbs = system.config, system.mbs
    d = cfg.disc
    half_angle = math.pi / d.segments
    k_disc = d.k_radial + 4.0 * d.k_circumferential * math.sin(half_angle) ** 2
    interference = d.interference if interference is None else interference
    inward = support_compression(interference, k_disc, cfg.contact)
    q = mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial)
    if system.tree is not None:  # the tree's radial slides are its coordinates 6, 8, 10, ...
        first = mbs.GetNodeODE2Index(system.tree.node)
        for k, _ in enumerate(system.segments):
            q[first + 6 + 2 * k] -= inward
    for seg in system.segments if system.tree is None else ():
        shift = -inward * radial_axis(seg.angle)
        for body in (seg.block, seg.rod):
            first = mbs.GetNodeODE2Index(mbs.GetObject(body)["nodeNumber"])
            q[first : first + 3] += shift
    mbs.systemData.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Initial)
    mbs.systemData.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Current)
    for ring in system.rings:  # a ring: suspension and hoop stiffness behind each point, in series with its contact
        precompress_ring(mbs, ring, support_compression(interference, ring_support_stiffness(ring), ring.contact_law))


def _make_initial(mbs: exu.MainSystem) -> None:
    """Copy the current (static) coordinates to the initial configuration of the dynamic solve."""
    data = mbs.systemData
    data.SetODE2Coordinates(data.GetODE2Coordinates(), configuration=exu.ConfigurationType.Initial)
    data.SetAECoordinates(data.GetAECoordinates(), configuration=exu.ConfigurationType.Initial)


def tip_positions_now(system: PigSystem) -> list[np.ndarray]:
    """Every segment tip's centre in the current configuration [m] (the tree's from its coordinates)."""
    mbs = system.mbs
    if system.tree is None:
        return [
            np.asarray(
                mbs.GetObjectOutputBody(
                    seg.rod, exu.OutputVariableType.Position, localPosition=system.tip_local_position
                )
            )
            for seg in system.segments
        ]
    q = np.asarray(mbs.GetNodeOutput(system.tree.node, exu.OutputVariableType.Coordinates))
    positions, _ = system.tree.geometry.points(q, np.zeros_like(q), system.tree.geometry.tip)
    return list(positions[:, 0, :])


def _weld_window(cfg: PigConfig, bead: WeldBead, tip_x: float) -> tuple[float, float]:
    """Times [s] at which a tip sliding at the motion velocity enters and leaves ``bead``."""
    return bead.contact_window(tip_x, cfg.contact.tip_radius, cfg.drive.velocity)
