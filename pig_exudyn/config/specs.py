"""The dotted keys a case accepts: :class:`ParamSpec` and :data:`PARAMETER_SPECS` (SI unit, range, choices).

A case is described by dotted keys (``disc.k_radial``, ``solver.step`` ...). Their values come from a
named parameter set (:mod:`pig_exudyn.config.parameter_sets`, each value with unit and source), then
from the study's ``set``, then from the case's own overrides. The configuration is built in four
modules along its seams:

* :mod:`pig_exudyn.config.specs` (this module) - what each key accepts;
* :mod:`pig_exudyn.config.records` - the frozen SI records, :class:`~pig_exudyn.config.records.PigConfig`
  and its sections;
* :mod:`pig_exudyn.config.resolve` - raw values with units to a validated ``PigConfig``
  (:func:`~pig_exudyn.config.resolve.resolve_config`, :func:`~pig_exudyn.config.resolve.convert_value`);
* :mod:`pig_exudyn.config.checks` - the rules between keys and the warnings on doubtful values.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class ParamSpec:
    """What a dotted key accepts.

    ``kind`` is ``"quantity"`` (float converted to ``unit``), ``"int"``, ``"bool"``, ``"choice"``,
    ``"name"`` (a file name on the parameter search path, e.g. the medium of ``flow.medium``) or
    ``"train"`` (a list of (position, height) pairs, each converted to ``unit``: ``weld.train``).
    ``minimum``/``maximum`` are SI bounds; ``exclusive_minimum`` forbids the bound itself.
    ``low``/``high`` are the physical range [SI]: a value outside it is a unit slip or has no meaning
    for a pipeline pig; ``reason`` says why, in the error message.

    A unit with a power set by another key (``contact.stiffness`` in N/m^e, e = ``contact.exponent``)
    has ``unit_template`` (``"N/m^{e}"``) and ``unit_power_key``; ``unit`` is then the unit at e = 1.
    """

    kind: str
    unit: str = ""
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False
    choices: tuple[str, ...] = ()
    unit_template: str = ""
    unit_power_key: str = ""
    low: float | None = None
    high: float | None = None
    reason: str = ""

    def unit_for(self, values: Mapping[str, Any]) -> str:
        """The SI unit of this key given the resolved SI ``values`` of the key its power depends on."""
        if not self.unit_power_key or values[self.unit_power_key] == 1:
            return self.unit
        return self.unit_template.format(e=repr(float(values[self.unit_power_key])))


def _q(
    unit: str,
    minimum: float | None = None,
    maximum: float | None = None,
    *,
    positive: bool = False,
    low: float | None = None,
    high: float | None = None,
    reason: str = "",
) -> ParamSpec:
    return ParamSpec(
        "quantity",
        unit,
        0.0 if positive else minimum,
        maximum,
        exclusive_minimum=positive,
        low=low,
        high=high,
        reason=reason,
    )


NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,99}")  #: a name that is a file name (no path)

SOLVER_TYPES = ("generalized_alpha", "trapezoidal")
DRIVE_MODES = ("paper", "velocity", "constant_force", "flow")
PULSE_TRIGGERS = ("time", "position")  #: what places the paper drive's pulses: the clock or the body's travel
LINEAR_SOLVERS = ("sparse", "dense")
CONTACT_LAWS = ("kelvin", "hunt_crossley", "impact")  #: normal laws of pig_exudyn.model.contact
FRICTION_LAWS = ("stribeck", "adams")  #: friction laws of pig_exudyn.model.contact
CONTACT_EVALUATIONS = ("per_tip", "vectorised")
STEP_SCHEDULES = ("fixed", "weld_windows")
COORDINATE_FORMULATIONS = ("redundant", "minimal")  #: model.coordinates (model.builder, model.tree)
DISC_MODELS = ("segments", "ancf_ring")  #: disc models of pig_exudyn.model (builder, ancf)
DISC_SIDE_MODELS = ("inherit",) + DISC_MODELS  #: per-disc choice; inherit = take disc.model
MEDIUM_KINDS = ("gas", "liquid")  #: equations of state of pig_exudyn.flow.media
GAS_PROCESSES = ("isentropic", "isothermal")  #: how a gas column's pressure follows its density
INLET_KINDS = ("mass_flow", "pressure")  #: what the inlet boundary of the flow model holds
#: the medium's properties each kind needs (the others are not used and may be left out)
MEDIUM_NEEDS = {
    "gas": ("molar_mass", "compressibility_factor", "heat_capacity_ratio", "temperature", "viscosity"),
    "liquid": ("density", "bulk_modulus", "viscosity"),
}
#: how a case's time series is written (pig_exudyn.results.timeseries): timeseries.parquet, .csv or no file
TIMESERIES_FORMATS = ("parquet", "csv", "none")

MIN_STEP = 1e-8  #: [s] smallest time step accepted
MAX_END_TIME = 100.0  #: [s] longest simulated time accepted
MAX_STEPS = 1e8  #: most time steps (end_time / step) of one case
MIN_OUTPUT_ROWS = 10  #: fewest output rows (end_time / output_step) of one case
_STEP_REASON = (
    "below 10 ns the simulated time (~1 s) holds the step to fewer than 8 digits and a 1 s run needs 1e8 "
    "steps; the model's fastest motion (a 5 g tip on its contact stiffness) lasts ~1 ms"
)
_PART_MASS = "a disc segment's block or rod from a milligram to 100 kg; outside that is a unit slip"
#: a body's moments of inertia: a 1 g laboratory model 1 cm across (~1e-8 kg*m^2) to a 100 t pig in
#: a 5 m bore (~3e5 kg*m^2); kg*mm^2 read as kg*m^2 lands a million times too high
_INERTIA = "a pig's body from a 1 g laboratory model (~1e-8 kg*m^2) to a 100 t pig of a 5 m bore (~3e5 kg*m^2)"
#: a disc spring: a foam disc (~10 N/m over a lip) to a steel-backed one (~1e8 N/m); the paper's k1 is 5e4 N/m
_SPRING = "disc springs from a soft foam lip (~10 N/m) to a steel-backed disc (~1e8 N/m); the paper's are 5e4 N/m"
#: a damper: at most critical damping 2 sqrt(k m) of the stiffest spring (1e9 N/m) on 100 kg, 6e5 N*s/m
_DAMPER = "at most about the critical damping 2 sqrt(k m) of a 1e9 N/m spring on a 100 kg part (6e5 N*s/m)"
_HINGE = (
    "a lip's hinge spring from a thin foam lip (~1e-4 N*m/rad) to a steel one (~1e5 N*m/rad); the paper's k3 is "
    "1.1 N*m/rad (20 N*mm/deg)"
)
_HINGE_DAMPER = "at most about the critical damping of the stiffest hinge spring on a 100 kg rod"

#: Every dotted key a study may set, with its SI unit and physical range.
PARAMETER_SPECS: dict[str, ParamSpec] = {
    "body.mass": _q(
        "kg",
        positive=True,
        low=1e-3,
        high=1e5,
        reason="a pig weighs from grams (a laboratory model) to tonnes; outside that is a unit slip",
    ),
    "body.length": _q(
        "m",
        positive=True,
        low=1e-2,
        high=50.0,
        reason="pigs are 0.1 m (1 cm for a laboratory model) to a few metres long",
    ),
    "body.inertia_axial": _q("kg*m^2", positive=True, low=1e-9, high=1e6, reason=_INERTIA),
    "body.inertia_transverse": _q("kg*m^2", positive=True, low=1e-9, high=1e6, reason=_INERTIA),
    "body.com_offset": _q("m"),
    "body.front_mark": _q("m"),
    "pipe.inner_diameter": _q(
        "m",
        positive=True,
        low=1e-2,
        high=5.0,
        reason="pipelines have bores from 1 cm (laboratory rigs) to under 2 m (60 inch)",
    ),
    "pipe.roughness": _q("m", 0.0, high=0.01, reason="pipe walls are 1 um (plastic) to ~3 mm (corroded) rough"),
    "pipe.wall_thickness": _q("m", positive=True, high=0.2, reason="pipe walls are millimetres to centimetres thick"),
    "pipe.youngs_modulus": _q(
        "Pa", positive=True, low=1e8, high=1e12, reason="pipe materials from polyethylene (~1 GPa) to steel (~210 GPa)"
    ),
    "pipe.ovality": _q("", 0.0, 0.5),
    "pipe.ovality_angle": _q("rad"),
    "pipe.step": _q(
        "m",
        low=-0.05,
        high=0.05,
        reason="a bore step is a change of wall thickness: millimetres, a few centimetres at most",
    ),
    "pipe.step_position": _q("m"),
    "pipe.step_taper": _q("rad", positive=True, maximum=1.55),  # 1.55 rad = 88.8 deg: a taper, not a wall
    "weld.height": _q("m", 0.0),
    "weld.length": _q("m", positive=True),
    "weld.position": _q("m"),
    "weld.hilo_height": _q("m", 0.0),
    "weld.hilo_start": _q("rad"),
    "weld.hilo_end": _q("rad"),
    "weld.hilo_ramp": _q("rad", 0.0),
    "weld.train": ParamSpec("train", "m"),
    "disc.segments": ParamSpec("int", minimum=3, maximum=64),
    "disc.front_position": _q("m"),
    "disc.rear_position": _q("m"),
    "disc.interference": _q("m", 0.0),
    "disc.rod_length": _q("m", positive=True),
    "disc.block_mass": _q("kg", positive=True, low=1e-6, high=100.0, reason=_PART_MASS),
    "disc.rod_mass": _q("kg", positive=True, low=1e-6, high=100.0, reason=_PART_MASS),
    "disc.rod_thickness": _q("m", positive=True),
    "disc.k_radial": _q("N/m", positive=True, low=1.0, high=1e9, reason=_SPRING),
    "disc.c_radial": _q("N*s/m", 0.0, high=1e6, reason=_DAMPER),
    "disc.k_axial": _q("N*m/rad", positive=True, low=1e-4, high=1e5, reason=_HINGE),
    "disc.c_axial": _q("N*m*s/rad", 0.0, high=1e3, reason=_HINGE_DAMPER),
    "disc.k_circumferential": _q("N/m", 0.0, high=1e9, reason=_SPRING),
    "disc.c_circumferential": _q("N*s/m", 0.0, high=1e6, reason=_DAMPER),
    "disc.model": ParamSpec("choice", choices=DISC_MODELS),
    "disc.front.model": ParamSpec("choice", choices=DISC_SIDE_MODELS),
    "disc.rear.model": ParamSpec("choice", choices=DISC_SIDE_MODELS),
    "disc.ancf.elements": ParamSpec("int", minimum=3, maximum=256),
    "disc.ancf.points_per_element": ParamSpec("int", minimum=1, maximum=64),
    "disc.ancf.youngs_modulus": _q(
        "Pa", positive=True, low=1e4, high=1e12, reason="disc materials from soft foam (~10 kPa) to steel (210 GPa)"
    ),
    "disc.ancf.density": _q(
        "kg/m^3",
        positive=True,
        low=10.0,
        high=2e4,
        reason="disc materials from foam (~30 kg/m^3) to steel (7850 kg/m^3)",
    ),
    "disc.ancf.width": _q("m", positive=True),
    "disc.ancf.thickness": _q("m", positive=True),
    "contact.tip_radius": _q("m", positive=True),
    "contact.law": ParamSpec("choice", choices=CONTACT_LAWS),
    "contact.stiffness": ParamSpec(
        "quantity", "N/m", 0.0, exclusive_minimum=True, unit_template="N/m^{e}", unit_power_key="contact.exponent"
    ),
    "contact.exponent": _q("", 1.0, 10.0),
    "contact.damping": _q("N*s/m", 0.0, high=1e6, reason=_DAMPER),
    "contact.damping_depth": _q("m", positive=True),
    "contact.hc_alpha": _q("s/m", 0.0),
    "contact.friction": ParamSpec("choice", choices=FRICTION_LAWS),
    "contact.mu_static": _q("", 0.0, 2.0),
    "contact.mu_dynamic": _q("", 0.0, 2.0),
    "contact.stribeck_velocity": _q("m/s", positive=True),
    "contact.regularization_velocity": _q("m/s", positive=True),
    "contact.stiction_velocity": _q("m/s", positive=True),
    "contact.friction_transition_velocity": _q("m/s", positive=True),
    "contact.evaluation": ParamSpec("choice", choices=CONTACT_EVALUATIONS),
    "drive.mode": ParamSpec("choice", choices=DRIVE_MODES),
    "drive.velocity": _q(
        "m/s",
        positive=True,
        high=50.0,
        reason="pigs travel with the product at up to ~7 m/s; beyond 50 m/s no pipeline flows",
    ),
    "drive.force": _q("N"),
    "drive.pulse_amplitude": _q("N"),
    "drive.pulse_velocity_exponent": _q("", 0.0, 3.0),
    "drive.pulse_reference_velocity": _q("m/s", positive=True, high=50.0),
    "drive.pulse_trigger": ParamSpec("choice", choices=PULSE_TRIGGERS),
    "drive.gain_velocity": _q("N*s/m", 0.0),
    "drive.gain_position": _q("N/m", 0.0),
    "flow.medium": ParamSpec("name"),
    "flow.process": ParamSpec("choice", choices=GAS_PROCESSES),
    "flow.pressure": _q(
        "Pa", positive=True, low=1e3, high=5e7, reason="pipelines run from ~0.01 bar (vacuum lines) to 500 bar"
    ),
    "flow.bypass_area": _q("m^2", 0.0),
    "flow.bypass_discharge_coefficient": _q("", 0.0, 1.0, positive=True),
    "flow.upstream_length": _q("m", positive=True, high=1e6, reason="a column of up to 1000 km of line"),
    "flow.downstream_length": _q("m", positive=True, high=1e6, reason="a column of up to 1000 km of line"),
    "flow.cell_length": _q("m", positive=True),
    "flow.cfl": _q("", 0.0, 1.0, positive=True),
    "flow.inlet": ParamSpec("choice", choices=INLET_KINDS),
    "flow.inlet_ramp_time": _q("s", 0.0),
    "flow.inlet_ramp_factor": _q("", 0.0, high=100.0, reason="the inlet's target over its steady value"),
    "medium.kind": ParamSpec("choice", choices=MEDIUM_KINDS),
    "medium.molar_mass": _q("kg/mol", positive=True, low=1e-3, high=1.0, reason="hydrogen 2 g/mol to heavy vapours"),
    "medium.compressibility_factor": _q("", positive=True, low=0.1, high=3.0, reason="real gases lie within 0.1-3"),
    "medium.heat_capacity_ratio": _q("", 1.0, 2.0),
    "medium.temperature": _q("K", positive=True, low=100.0, high=1000.0, reason="pipeline media from LNG to hot oil"),
    "medium.viscosity": _q("Pa*s", positive=True, high=100.0, reason="gases ~1e-5 Pa s to heavy crude ~10 Pa s"),
    "medium.density": _q("kg/m^3", positive=True, low=0.01, high=2e4, reason="gases to dense brines"),
    "medium.bulk_modulus": _q("Pa", positive=True, low=1e5, high=1e11, reason="liquids are ~0.5-3 GPa"),
    "environment.gravity": _q(
        "m/s^2", 0.0, high=100.0, reason="Earth's 9.81 m/s^2, or 0 to switch it off; beyond 10 g it is a unit slip"
    ),
    "solver.type": ParamSpec("choice", choices=SOLVER_TYPES),
    "solver.spectral_radius": _q("", 0.0, 1.0),
    "solver.step": _q("s", positive=True, low=MIN_STEP, reason=_STEP_REASON),
    "solver.end_time": _q(
        "s",
        positive=True,
        high=MAX_END_TIME,
        reason="a case is one weld passage (0.1-1 s at 1-4 m/s); the model's pipe holds one weld, "
        "and 100 s at the fine step is days of CPU time",
    ),
    "solver.output_step": _q("s", 0.0),
    "solver.newton_relative_tolerance": _q("", positive=True),
    "solver.newton_absolute_tolerance": _q("", positive=True),
    "solver.linear_solver": ParamSpec("choice", choices=LINEAR_SOLVERS),
    "solver.newton_contractivity": _q("", 0.0, 1.0, positive=True),
    "solver.schedule": ParamSpec("choice", choices=STEP_SCHEDULES),
    "solver.coarse_step": _q("s", positive=True, low=MIN_STEP, reason=_STEP_REASON),
    "solver.outer_step": _q("s", positive=True, low=MIN_STEP, reason=_STEP_REASON),
    "solver.window_margin": _q("s", 0.0),
    "solver.stretch_step": _q("s", 0.0, high=0.1, reason="0 = off; beyond 0.1 s a stretch is a handful of steps"),
    "solver.stretch_tolerance": _q("", positive=True, high=0.1, reason="the relative change that counts as steady"),
    "solver.ringdown_level": _q(
        "", 0.0, high=1.0, reason="0 = off; a share of the steady normal force changed within one outer step"
    ),
    "output.solution_file": ParamSpec("bool"),
    "output.solution_write_period": _q("s", 0.0),
    "output.energy": ParamSpec("bool"),
    "output.timeseries": ParamSpec("choice", choices=TIMESERIES_FORMATS),
    "model.coordinates": ParamSpec("choice", choices=COORDINATE_FORMULATIONS),
}

#: keys a parameter set need not give, with the value they take then (added later, their default the earlier
#: behaviour): ``weld.train`` empty is the single bead of ``weld.height``/``weld.position``
OPTIONAL_DEFAULTS: dict[str, Any] = {"weld.train": ()}

#: the sections of a configuration (the first part of every dotted key), in the table's order
SECTION_NAMES = tuple(dict.fromkeys(key.split(".", 1)[0] for key in PARAMETER_SPECS))


def unknown_key_message(key: str) -> str:
    """The message for a key not in :data:`PARAMETER_SPECS`: the closest known keys, else the sections."""
    close = difflib.get_close_matches(str(key)[:200], PARAMETER_SPECS, n=3)  # a YAML key may be an int
    hint = f"; did you mean {', '.join(close)}?" if close else f"; known sections: {', '.join(SECTION_NAMES)}"
    return f"unknown key{hint}"


def registry(names: tuple[str, ...], implementations: dict, key: str) -> dict:
    """``implementations`` checked to implement exactly the choices ``names`` of ``key``.

    The names of a choice live once, here in the specs; a layer that maps them to code (the
    contact laws, Exudyn's solver types) builds its table through this check, so a name added or
    dropped on one side fails at import instead of at a user's run.

    Parameters
    ----------
    names : tuple of str
        The allowed values of ``key`` (e.g. :data:`SOLVER_TYPES`).
    implementations : dict
        Name -> implementation.
    key : str
        The dotted key the names belong to (for the message).

    Returns
    -------
    dict
        ``implementations`` in the order of ``names``.

    Raises
    ------
    ValueError
        The two sets of names differ.
    """
    if set(names) != set(implementations):
        raise ValueError(f"{key}: implemented {sorted(implementations)} but specified {sorted(names)}")
    return {name: implementations[name] for name in names}
