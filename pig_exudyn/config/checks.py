"""The rules between the keys of a resolved configuration, and the warnings on doubtful values.

:func:`cross_field_problems` yields each broken rule with the keys it relates and what it requires
(:func:`pig_exudyn.config.resolve.resolve_config` raises the first, blaming the key set last);
:func:`config_warnings` lists values that are allowed deliberately but are doubtful.
"""

from __future__ import annotations

import math

from pig_exudyn.config.records import PigConfig, SolverConfig
from pig_exudyn.config.specs import MAX_STEPS, MIN_OUTPUT_ROWS
from pig_exudyn.config.weld_reach import weld_reach
from pig_exudyn.geometry import BoreStep, contact_reach


def cross_field_problems(cfg: PigConfig):
    """The broken rules between keys, as (keys the rule relates, what it requires); each with its reason."""
    w, d, c, sol = cfg.weld, cfg.disc, cfg.contact, cfg.solver
    radius = cfg.pipe.radius
    if w.height >= radius:
        yield ("weld.height", "pipe.inner_diameter"), f"the bead must be lower than the pipe radius {radius:g} m"
    if w.height >= 0.5 * w.length:
        yield ("weld.height", "weld.length"), f"a circular bead needs height < length/2 = {0.5 * w.length:g} m"
    if cfg.hinge_radius <= 0.2 * radius:
        yield (
            ("disc.rod_length", "disc.interference", "contact.tip_radius", "pipe.inner_diameter"),
            f"disc.rod_length {d.rod_length:g} m leaves no room for the disc hub; hinge radius would be "
            f"{cfg.hinge_radius:g} m, at least 0.2 x the pipe radius is needed",
        )
    if d.interference >= 0.5 * d.rod_length:
        yield (
            ("disc.interference", "disc.rod_length"),
            f"disc.interference {d.interference:g} m must be smaller than half of "
            f"disc.rod_length {d.rod_length:g} m "
            "(a bore that folds the rod by 60 degrees or more, 1 - cos 60 = 1/2, leaves no sealing lip)",
        )
    if w.height + d.interference >= d.rod_length:
        yield (
            ("weld.height", "disc.interference", "disc.rod_length"),
            f"weld.height {w.height:g} m + disc.interference {d.interference:g} m must be smaller than "
            f"disc.rod_length {d.rod_length:g} m (a tip moves inwards by at most the rod's length, the rod folded "
            "flat: a higher bead cannot be climbed)",
        )
    if abs(cfg.body.com_offset) > 0.5 * cfg.body.length:
        yield (
            ("body.com_offset", "body.length"),
            f"|body.com_offset| must be at most half of body.length {cfg.body.length:g} m (the centre of mass of a "
            "rigid body lies within it)",
        )
    if c.law == "kelvin" and c.exponent != 1:
        yield (
            ("contact.exponent", "contact.law"),
            "the kelvin law is linear and needs 1 (hunt_crossley and impact take other exponents)",
        )
    if c.stiction_velocity >= c.friction_transition_velocity:
        yield (
            ("contact.stiction_velocity", "contact.friction_transition_velocity"),
            f"contact.stiction_velocity {c.stiction_velocity:g} m/s must be smaller than "
            f"contact.friction_transition_velocity {c.friction_transition_velocity:g} m/s",
        )
    yield from _ancf_ring_problems(cfg)
    yield from _minimal_coordinate_problems(cfg)
    if c.mu_dynamic > c.mu_static:
        yield (
            ("contact.mu_dynamic", "contact.mu_static"),
            f"contact.mu_dynamic {c.mu_dynamic:g} must not exceed contact.mu_static {c.mu_static:g}",
        )
    if d.front_position <= d.rear_position:
        yield ("disc.front_position", "disc.rear_position"), "the front disc must lie ahead of the rear disc"
    yield from _geometry_problems(cfg)
    yield from _clock_wall_problems(cfg)
    yield from bore_step_problems(cfg)
    yield from _inertia_problems(cfg)
    yield from _solver_problems(sol)
    if cfg.drive.mode == "flow":
        yield from _flow_problems(cfg)


def _geometry_problems(cfg: PigConfig):
    """The discs sit on the body, and the bead lies ahead of the front disc when the run starts."""
    half = 0.5 * cfg.body.length
    for disc in ("front", "rear"):
        position = getattr(cfg.disc, f"{disc}_position")
        if abs(position) > half:
            yield (
                (f"disc.{disc}_position", "body.length"),
                f"disc.{disc}_position {position:g} m puts the {disc} disc off the body: it must lie within "
                f"half of body.length {cfg.body.length:g} m of the body's centre (the discs are mounted on the body)",
            )
    w = cfg.weld
    if w.height > 0.0 and w.position - 0.5 * w.length <= cfg.disc.front_position:
        yield (
            ("weld.position", "weld.length", "disc.front_position"),
            f"the bead's near foot weld.position - weld.length/2 = {w.position - 0.5 * w.length:g} m must lie ahead "
            f"of the front disc at disc.front_position {cfg.disc.front_position:g} m (the run starts with the PIG "
            "behind the weld and moving towards it; a bead already passed is never met)",
        )


def train_problems(cfg: PigConfig):
    """The rules of a bead train (``weld.train``), as (keys, what is required); none without a train.

    Each bead of the train is ``weld.length`` long and axisymmetric; the beads lie by increasing
    position, far enough apart that a tip meets one bead at a time (the contact laws evaluate the
    bead nearest to each tip only), and the first bead lies ahead of the front disc, as the single
    bead must (:func:`_geometry_problems`). ``PigConfig`` checks them however it is made.
    """
    w, d = cfg.weld, cfg.disc
    train = w.train
    if not train:
        return
    for key, value in (("weld.hilo_height", w.hilo_height), ("pipe.ovality", cfg.pipe.ovality)):
        if value > 0.0:
            yield ("weld.train", key), f"a bead train has axisymmetric beads in a round bore; it needs {key} = 0"
    reach = max(contact_reach(h, w.length, cfg.contact.tip_radius) for _, h in train)
    for k, (x, h) in enumerate(train):
        bead = f"bead {k} (crest {x:g} m, height {h:g} m)"
        if h < 0.0:
            yield ("weld.train",), f"{bead}: a bead height must be >= 0 m"
        elif h >= min(0.5 * w.length, cfg.pipe.radius):
            yield ("weld.train", "weld.length"), f"{bead}: a circular bead needs height < weld.length/2"
        elif h + d.interference >= d.rod_length:
            yield ("weld.train", "disc.rod_length"), f"{bead}: height + disc.interference must be < disc.rod_length"
        if k and x - train[k - 1][0] <= max(w.length, 2.0 * reach):
            yield (
                ("weld.train", "weld.length"),
                f"{bead} lies {x - train[k - 1][0]:g} m after the bead before it; crests must be more than "
                f"{max(w.length, 2.0 * reach):g} m apart, by increasing position (twice a tip's contact reach, "
                "at least weld.length: a tip meets one bead at a time)",
            )
    first = next(((k, x) for k, (x, h) in enumerate(train) if h > 0.0), None)
    if first is not None and first[1] - 0.5 * w.length <= d.front_position:
        yield (
            ("weld.train", "disc.front_position"),
            f"bead {first[0]}'s near foot {first[1] - 0.5 * w.length:g} m must lie ahead of the front disc "
            f"at disc.front_position {d.front_position:g} m (a bead already passed is never met)",
        )


def bore_step_problems(cfg: PigConfig):
    """The rules of a bore step (``pipe.step``), as (keys, what is required); none without a step.

    The step's wall is axisymmetric and each bead sits on the wall's radius at its crest, so a step takes
    a round bore and no hi-lo sector; its taper lies ahead of the front disc (the run starts before it)
    and clear of every bead; a widening step keeps the discs on the wall, a narrowing one leaves them a
    lip (the ovality's 60-degree rule).
    """
    p, d, w = cfg.pipe, cfg.disc, cfg.weld
    step = BoreStep.from_config(cfg)
    if not step.exists:
        return
    for key, value in (("pipe.ovality", p.ovality), ("weld.hilo_height", w.hilo_height)):
        if value != 0.0:
            yield (
                ("pipe.step", key),
                f"a bore step is modelled in a round bore with axisymmetric beads; it needs {key} = 0",
            )
    enter, leave = step.contact_span(cfg.contact.tip_radius)
    if enter <= d.front_position:
        yield (
            ("pipe.step_position", "disc.front_position"),
            f"the step's taper is first touched at {enter:g} m, which must lie ahead of the front disc at "
            f"disc.front_position {d.front_position:g} m (the run starts with the PIG before the step)",
        )
    if p.step >= d.interference:
        yield (
            ("pipe.step", "disc.interference"),
            f"a bore widening by pipe.step {p.step:g} m must stay below disc.interference {d.interference:g} m "
            "(a wider step lifts the discs off the wall: nothing is left to model)",
        )
    if d.interference - p.step >= 0.5 * d.rod_length:
        yield (
            ("pipe.step", "disc.interference", "disc.rod_length"),
            f"the narrowed bore squeezes the tips by disc.interference - pipe.step = {d.interference - p.step:g} m, "
            f"which must stay below half of disc.rod_length {d.rod_length:g} m (a rod folded by 60 degrees or "
            "more leaves no sealing lip)",
        )
    beads = w.train or ((w.position, w.height),)
    for k, (position, height) in enumerate(beads):
        reach = contact_reach(height, w.length, cfg.contact.tip_radius)
        if height > 0.0 and position + reach >= enter and position - reach <= leave:
            bead, keys = (
                (f"bead {k}", ("weld.train", "pipe.step_position"))
                if w.train
                else ("the bead", ("weld.position", "pipe.step_position"))
            )
            yield (
                keys,
                f"{bead}'s contact ({position - reach:g}-{position + reach:g} m) overlaps the step's taper "
                f"({enter:g}-{leave:g} m); move one or set its height 0",
            )


def _clock_wall_problems(cfg: PigConfig):
    """A hi-lo sector within one turn on a bead that exists; an ovality that leaves the disc a lip."""
    w, d, radius = cfg.weld, cfg.disc, cfg.pipe.radius
    if w.hilo_height > 0.0:
        yield from _hilo_sector_problems(cfg)
    if w.height + w.hilo_height >= 0.5 * w.length:
        yield (
            ("weld.hilo_height", "weld.height", "weld.length"),
            f"weld.height + weld.hilo_height = {w.height + w.hilo_height:g} m must stay below weld.length/2 = "
            f"{0.5 * w.length:g} m (a circular bead needs height < length/2)",
        )
    squeeze = radius * cfg.pipe.ovality
    if squeeze + d.interference >= 0.5 * d.rod_length:
        yield (
            ("pipe.ovality", "pipe.inner_diameter", "disc.interference", "disc.rod_length"),
            f"pipe.ovality {cfg.pipe.ovality:g} closes the pipe on the disc: its narrowest radius squeezes the tips by "
            f"pipe radius x ovality + disc.interference = {squeeze + d.interference:g} m, which must stay below half "
            f"of disc.rod_length {d.rod_length:g} m (ovality < {(0.5 * d.rod_length - d.interference) / radius:.3g}; a "
            "rod folded by 60 degrees or more, 1 - cos 60 = 1/2, leaves no sealing lip)",
        )
    climb = w.height + w.hilo_height + d.interference + squeeze
    if w.hilo_height + squeeze > 0.0 and climb >= d.rod_length:
        yield (
            ("weld.hilo_height", "pipe.ovality", "weld.height", "disc.interference", "disc.rod_length"),
            f"weld.height + weld.hilo_height + disc.interference + pipe radius x pipe.ovality = {climb:g} m must be "
            f"smaller than disc.rod_length {d.rod_length:g} m (a tip moves inwards by at most the rod's length)",
        )


def _hilo_sector_problems(cfg: PigConfig):
    """The hi-lo sector: on a bead, starting within one turn, ending after its start, ramps inside it."""
    w, turn = cfg.weld, 2.0 * math.pi
    if w.height <= 0.0:
        yield ("weld.hilo_height", "weld.height"), "a hi-lo sector raises a bead: it needs weld.height > 0"
    if not 0.0 <= w.hilo_start < turn:
        yield (
            ("weld.hilo_start",),
            f"weld.hilo_start {math.degrees(w.hilo_start):g} deg must lie within 0-360 deg (clock angle from the top)",
        )
    if not 0.0 < w.hilo_width <= turn:
        yield (
            ("weld.hilo_end", "weld.hilo_start"),
            f"weld.hilo_end {math.degrees(w.hilo_end):g} deg must lie after weld.hilo_start "
            f"{math.degrees(w.hilo_start):g} deg and at most 360 deg beyond it "
            "(an end past 360 deg runs through the top)",
        )
    elif w.hilo_ramp > min(w.hilo_width, turn - w.hilo_width) and w.hilo_width < turn:
        yield (
            ("weld.hilo_ramp", "weld.hilo_start", "weld.hilo_end"),
            f"weld.hilo_ramp {math.degrees(w.hilo_ramp):g} deg must be at most the sector's width "
            f"{math.degrees(w.hilo_width):g} deg and the rest of the turn (the two edges' ramps must not overlap)",
        )


#: [m] the penetration at which a contact law's force is checked against its physical range
_PROBE_DEPTH = 1e-3
_PROBE_FORCE = (1e-3, 1e7)  #: [N] a tip's contact force at 1 mm: from a foam lip to a steel-on-steel one


def _inertia_problems(cfg: PigConfig):
    """A rigid body's moments of inertia within what its mass inside the bore allows; a contact force in range."""
    b, radius = cfg.body, cfg.pipe.radius
    if b.inertia_axial > b.mass * radius**2:
        yield (
            ("body.inertia_axial", "body.mass", "pipe.inner_diameter"),
            f"body.inertia_axial {b.inertia_axial:g} kg*m^2 must be at most body.mass x (pipe radius)^2 = "
            f"{b.mass * radius**2:.4g} kg*m^2 (the body's mass lies within the bore)",
        )
    if b.inertia_axial > 2.0 * b.inertia_transverse:
        yield (
            ("body.inertia_axial", "body.inertia_transverse"),
            f"body.inertia_axial {b.inertia_axial:g} kg*m^2 must be at most twice body.inertia_transverse "
            f"{b.inertia_transverse:g} kg*m^2 (the triangle inequality of a rigid body's principal moments)",
        )
    bound = b.mass * (radius**2 + (0.5 * b.length) ** 2)
    if b.inertia_transverse > bound:
        yield (
            ("body.inertia_transverse", "body.mass", "body.length", "pipe.inner_diameter"),
            f"body.inertia_transverse {b.inertia_transverse:g} kg*m^2 must be at most body.mass x ((pipe radius)^2 "
            f"+ (body.length/2)^2) = {bound:.4g} kg*m^2 (the body's mass lies within the bore and its length)",
        )
    c = cfg.contact
    force = c.stiffness * _PROBE_DEPTH**c.exponent
    if not _PROBE_FORCE[0] <= force <= _PROBE_FORCE[1]:
        yield (
            ("contact.stiffness", "contact.exponent"),
            f"contact.stiffness x (1 mm)^contact.exponent = {force:.3g} N must lie within {_PROBE_FORCE[0]:g}-"
            f"{_PROBE_FORCE[1]:g} N (a tip's force at 1 mm penetration, from a foam lip to steel on steel)",
        )


#: the most finite-volume cells the two flow columns may have together (flow.cell_length sizes the arrays)
MAX_FLOW_CELLS = 1_000_000


def _flow_problems(cfg: PigConfig):
    """The flow drive's rules: a bypass that fits the bore, cells finer than the PIG and its columns."""
    f = cfg.flow
    if f.bypass_area >= cfg.pipe.area:
        yield (
            ("flow.bypass_area", "pipe.inner_diameter"),
            f"the bypass must be smaller than the bore area {cfg.pipe.area:.4g} m^2 (a PIG with no seal is no PIG)",
        )
    if f.cell_length > cfg.body.length:
        yield (
            ("flow.cell_length", "body.length"),
            f"the flow grid must be finer than the PIG's length {cfg.body.length:g} m (a coarser cell cannot "
            "tell the medium behind the PIG from the medium ahead of it)",
        )
    cells = (f.upstream_length + f.downstream_length) / f.cell_length
    if cells > MAX_FLOW_CELLS:
        yield (
            ("flow.cell_length", "flow.upstream_length"),
            f"gives {cells:.3g} cells over the two columns, more than {MAX_FLOW_CELLS:,}: every step updates "
            "every cell (a grid that fine needs hours per simulated second and GBs of state); coarsen it",
        )
    for key, length in (("flow.upstream_length", f.upstream_length), ("flow.downstream_length", f.downstream_length)):
        if length < 2.0 * f.cell_length:
            yield (
                (key, "flow.cell_length"),
                f"a column needs at least two cells of flow.cell_length {f.cell_length:g} m",
            )


def _solver_problems(sol: SolverConfig):
    if sol.step >= sol.end_time:
        yield (
            ("solver.step", "solver.end_time"),
            f"solver.step {sol.step:g} s must be smaller than solver.end_time {sol.end_time:g} s",
        )
    if sol.end_time / sol.step > MAX_STEPS:
        yield (
            ("solver.end_time", "solver.step"),
            f"solver.end_time {sol.end_time:g} s / solver.step {sol.step:g} s is {sol.end_time / sol.step:.3g} "
            f"steps, more than {MAX_STEPS:.0e} (beyond a day of CPU time)",
        )
    if sol.schedule == "weld_windows":
        ratio = sol.coarse_step / sol.step
        if ratio < 1.0 - 1e-9 or abs(ratio - round(ratio)) > 1e-6 * ratio:
            yield (
                ("solver.coarse_step", "solver.step", "solver.schedule"),
                f"solver.coarse_step must be a whole multiple of solver.step {sol.step:g} s "
                "(the fine steps then lie on the output grid)",
            )
        if sol.outer_step < sol.coarse_step:
            yield (
                ("solver.outer_step", "solver.coarse_step", "solver.schedule"),
                f"solver.outer_step must be >= solver.coarse_step {sol.coarse_step:g} s",
            )
    if 0 < sol.output_step < sol.step:
        yield ("solver.output_step", "solver.step"), "must be 0 (every step) or >= solver.step"
    if sol.output_step > sol.end_time / MIN_OUTPUT_ROWS:
        yield (
            ("solver.output_step", "solver.end_time"),
            f"solver.output_step must be at most solver.end_time / {MIN_OUTPUT_ROWS} = "
            f"{sol.end_time / MIN_OUTPUT_ROWS:g} s (peaks, spectra and weld events need at least {MIN_OUTPUT_ROWS} "
            "output rows)",
        )


def _minimal_coordinate_problems(cfg: PigConfig):
    """The kinematic tree holds segment discs only (pig_exudyn.model.tree); every contact law is compiled for it."""
    if cfg.model.coordinates != "minimal":
        return
    if "ancf_ring" in (cfg.disc.model_of("front"), cfg.disc.model_of("rear")):
        yield (
            ("model.coordinates", "disc.model"),
            "an ANCF ring disc has nodes, not joints, and no tree form: use model.coordinates redundant with it",
        )
    if cfg.contact.evaluation == "per_tip":
        yield (
            ("model.coordinates", "contact.evaluation"),
            "contact.evaluation per_tip (a Python connector per tip, the reference law) exists in the redundant form "
            "only; the tree evaluates every tip in its compiled kernel: use model.coordinates redundant with it",
        )


def ring_features(cfg: PigConfig) -> list[tuple[tuple[str, ...], str, float]]:
    """The features a ring disc's contact points must resolve: (keys, what it is, its length [m]).

    Along the circumference the points must lie closer than the smallest feature the wall has there:
    the arc of the hi-lo sector (``weld.hilo_start`` to ``weld.hilo_end``, at the ring's radius) - a
    coarser ring could straddle it with no point inside - and a quarter of the ovalised section's
    wave, pi R / 2 (widest to narrowest radius). An axisymmetric bead has no feature along the
    circumference; there the points are held closer than the bead is long (``weld.length``), the
    contact's own length scale, so the line load is sampled at least as finely round the rim as the
    bead loads it along the axis (the rule before the wall could depend on the clock angle).

    Parameters
    ----------
    cfg : PigConfig
        A resolved configuration.

    Returns
    -------
    list of (tuple of str, str, float)
        The keys that set each feature, its name and its length [m], shortest first.
    """
    ring = cfg.disc.ancf
    radius = ring.radius(cfg.pipe.radius, cfg.disc.interference, cfg.contact.tip_radius)
    features = [(("weld.length",), "bead (weld.length)", cfg.weld.length)]
    if cfg.weld.hilo_height > 0.0:
        arc = radius * cfg.weld.hilo_width
        features.append((("weld.hilo_start", "weld.hilo_end"), "hi-lo sector's arc (weld.hilo_start-hilo_end)", arc))
    if cfg.pipe.ovality > 0.0:
        features.append(
            (("pipe.ovality",), "ovalised section's quarter wave pi R/2 (pipe.ovality)", 0.5 * math.pi * radius)
        )
    return sorted(features, key=lambda feature: feature[2])


def _ancf_ring_problems(cfg: PigConfig):
    """A ring disc's contact points must resolve the smallest wall feature they meet (:func:`ring_features`)."""
    if "ancf_ring" not in (cfg.disc.model_of("front"), cfg.disc.model_of("rear")):
        return
    ring = cfg.disc.ancf
    ring_radius = ring.radius(cfg.pipe.radius, cfg.disc.interference, cfg.contact.tip_radius)
    spacing = ring.point_spacing(ring_radius)
    keys, feature, length = ring_features(cfg)[0]
    if spacing > length:
        needed = math.ceil(2.0 * math.pi * ring_radius / length)
        yield (
            ("disc.ancf.elements", "disc.ancf.points_per_element", *keys),
            f"{ring.elements} elements x {ring.points_per_element} points (disc.ancf.points_per_element) put the "
            f"ring's contact points {spacing * 1e3:.3g} mm apart round the rim, more than the {length * 1e3:.3g} mm "
            f"{feature} they must resolve; use elements x points_per_element >= {needed}",
        )


#: A bead crossed in fewer steps than this is under-resolved (its peaks read low)
MIN_STEPS_PER_PASSAGE = 10


def config_warnings(cfg: PigConfig) -> list[str]:
    """Values that are allowed deliberately but are doubtful; each warning says why (carried into the summary).

    * the fine step crosses the bead (weld.length / drive.velocity) in fewer than
      :data:`MIN_STEPS_PER_PASSAGE` steps, or the output rows do: the weld spike is under-read;
    * the bead plus the interference fold the rod by more than 60 degrees (more than half its
      length): a sealing lip bent that far is outside what the segment model was set up for;
    * gravity is neither Earth's (9.7-9.9 m/s^2) nor switched off (0);
    * the run ends before a disc has passed the bead (:func:`pig_exudyn.config.weld_reach.weld_reach`),
      with the end time it would need.
    """
    warnings = []
    passage = cfg.weld.length / cfg.drive.velocity
    for key, step in (("solver.step", cfg.solver.step), ("solver.output_step", cfg.solver.output_step)):
        if step > passage / MIN_STEPS_PER_PASSAGE:
            warnings.append(
                f"{key} {step:g} s resolves the bead passage (weld.length / drive.velocity = "
                f"{passage:.3g} s) with fewer than {MIN_STEPS_PER_PASSAGE} steps; its peaks read low"
            )
    climb = max(h for _, h in cfg.weld.train or ((0.0, cfg.weld.height),)) + cfg.disc.interference
    if climb > 0.5 * cfg.disc.rod_length:
        warnings.append(
            f"weld.height + disc.interference = {climb:g} m folds the rods by more than 60 degrees "
            f"(over half of disc.rod_length {cfg.disc.rod_length:g} m)"
        )
    gravity = cfg.environment.gravity
    if gravity != 0.0 and not 9.7 <= gravity <= 9.9:
        warnings.append(f"environment.gravity {gravity:g} m/s^2 is not Earth's (9.81 m/s^2) nor off (0)")
    missed = weld_reach(cfg).message()
    if missed:
        warnings.append(missed)
    return warnings
