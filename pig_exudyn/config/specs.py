"""Validated, SI-only configuration of one PIG simulation case.

A case is described by dotted keys (``disc.k_radial``, ``solver.step`` ...). Their values come from a
named parameter set (:mod:`pig_exudyn.config.parameter_sets`, each value with unit and source), then
from the study's ``set``, then from the case's own overrides. :func:`resolve_config` checks every key against
:data:`PARAMETER_SPECS` (unknown keys, units, ranges, cross-field rules) and returns a frozen
:class:`PigConfig` in SI units.
"""

from __future__ import annotations

import dataclasses
import difflib
import hashlib
import json
import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from pig_exudyn.config.units import to_si
from pig_exudyn.errors import ConfigError, echo
from pig_exudyn.geometry import bead_equivalent_radius

if TYPE_CHECKING:  # parameter_sets imports this module
    from pig_exudyn.config.parameter_sets import ParameterSet


@dataclass(frozen=True)
class ParamSpec:
    """What a dotted key accepts.

    ``kind`` is ``"quantity"`` (float converted to ``unit``), ``"int"``, ``"bool"`` or ``"choice"``.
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


SOLVER_TYPES = ("generalized_alpha", "trapezoidal")
DRIVE_MODES = ("paper", "velocity", "constant_force")
PULSE_TRIGGERS = ("time", "position")  #: what places the paper drive's pulses: the clock or the body's travel
LINEAR_SOLVERS = ("sparse", "dense")
CONTACT_LAWS = ("kelvin", "hunt_crossley", "impact")  #: normal laws of pig_exudyn.model.contact
FRICTION_LAWS = ("stribeck", "adams")  #: friction laws of pig_exudyn.model.contact
CONTACT_EVALUATIONS = ("per_tip", "vectorised")
STEP_SCHEDULES = ("fixed", "weld_windows")
DISC_MODELS = ("segments", "ancf_ring")  #: disc models of pig_exudyn.model (builder, ancf)
DISC_SIDE_MODELS = ("inherit",) + DISC_MODELS  #: per-disc choice; inherit = take disc.model

MIN_STEP = 1e-8  #: [s] smallest time step accepted
MAX_END_TIME = 100.0  #: [s] longest simulated time accepted
MAX_STEPS = 1e8  #: most time steps (end_time / step) of one case
MIN_OUTPUT_ROWS = 10  #: fewest output rows (end_time / output_step) of one case
_STEP_REASON = (
    "below 10 ns the simulated time (~1 s) holds the step to fewer than 8 digits and a 1 s run needs 1e8 "
    "steps; the model's fastest motion (a 5 g tip on its contact stiffness) lasts ~1 ms"
)
_PART_MASS = "a disc segment's block or rod from a milligram to 100 kg; outside that is a unit slip"

#: Every dotted key a study may set, with its SI unit and physical range.
PARAMETER_SPECS: dict[str, ParamSpec] = {
    "body.mass": _q(
        "kg",
        positive=True,
        low=1e-3,
        high=1e5,
        reason="a pig weighs from grams (a laboratory model) to tonnes; outside that is a unit slip",
    ),
    "body.length": _q("m", positive=True, high=50.0, reason="pigs are 0.1 m to a few metres long"),
    "body.inertia_axial": _q("kg*m^2", positive=True),
    "body.inertia_transverse": _q("kg*m^2", positive=True),
    "body.com_offset": _q("m"),
    "body.front_mark": _q("m"),
    "pipe.inner_diameter": _q(
        "m",
        positive=True,
        low=1e-2,
        high=5.0,
        reason="pipelines have bores from 1 cm (laboratory rigs) to under 2 m (60 inch)",
    ),
    "weld.height": _q("m", 0.0),
    "weld.length": _q("m", positive=True),
    "weld.position": _q("m"),
    "disc.segments": ParamSpec("int", minimum=3, maximum=64),
    "disc.front_position": _q("m"),
    "disc.rear_position": _q("m"),
    "disc.interference": _q("m", 0.0),
    "disc.rod_length": _q("m", positive=True),
    "disc.block_mass": _q("kg", positive=True, low=1e-6, high=100.0, reason=_PART_MASS),
    "disc.rod_mass": _q("kg", positive=True, low=1e-6, high=100.0, reason=_PART_MASS),
    "disc.rod_thickness": _q("m", positive=True),
    "disc.k_radial": _q("N/m", positive=True),
    "disc.c_radial": _q("N*s/m", 0.0),
    "disc.k_axial": _q("N*m/rad", positive=True),
    "disc.c_axial": _q("N*m*s/rad", 0.0),
    "disc.k_circumferential": _q("N/m", 0.0),
    "disc.c_circumferential": _q("N*s/m", 0.0),
    "disc.model": ParamSpec("choice", choices=DISC_MODELS),
    "disc.front.model": ParamSpec("choice", choices=DISC_SIDE_MODELS),
    "disc.rear.model": ParamSpec("choice", choices=DISC_SIDE_MODELS),
    "disc.ancf.elements": ParamSpec("int", minimum=3, maximum=256),
    "disc.ancf.points_per_element": ParamSpec("int", minimum=1, maximum=64),
    "disc.ancf.youngs_modulus": _q("Pa", positive=True),
    "disc.ancf.density": _q("kg/m^3", positive=True),
    "disc.ancf.width": _q("m", positive=True),
    "disc.ancf.thickness": _q("m", positive=True),
    "contact.tip_radius": _q("m", positive=True),
    "contact.law": ParamSpec("choice", choices=CONTACT_LAWS),
    "contact.stiffness": ParamSpec(
        "quantity", "N/m", 0.0, exclusive_minimum=True, unit_template="N/m^{e}", unit_power_key="contact.exponent"
    ),
    "contact.exponent": _q("", 1.0, 10.0),
    "contact.damping": _q("N*s/m", 0.0),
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
    "output.solution_file": ParamSpec("bool"),
    "output.solution_write_period": _q("s", 0.0),
    "output.energy": ParamSpec("bool"),
}


@dataclass(frozen=True)
class BodyConfig:
    mass: float  #: [kg]
    length: float  #: [m]
    inertia_axial: float  #: [kg m^2] about the pipe axis x
    inertia_transverse: float  #: [kg m^2] about y (pitch) and z (yaw)
    com_offset: float  #: [m] centre of mass ahead of the geometric centre
    front_mark: float  #: [m] front mark point ahead of the geometric centre


@dataclass(frozen=True)
class PipeConfig:
    inner_diameter: float  #: [m]

    @property
    def radius(self) -> float:
        """Inner radius [m]."""
        return 0.5 * self.inner_diameter


@dataclass(frozen=True)
class WeldConfig:
    height: float  #: [m] bead height h above the wall
    length: float  #: [m] bead length L along the pipe
    position: float  #: [m] axial position of the bead crest

    @property
    def equivalent_radius(self) -> float:
        """Radius R_w = (L^2/4 + h^2)/(2h) of the circular arc through the bead (paper Eq. 17) [m]."""
        return bead_equivalent_radius(self.height, self.length)


@dataclass(frozen=True)
class DiscConfig:
    segments: int
    front_position: float  #: [m] hinge plane ahead of the geometric centre
    rear_position: float  #: [m]
    interference: float  #: [m] free tip radius minus pipe radius
    rod_length: float  #: [m] hinge to tip-sphere centre
    block_mass: float  #: [kg]
    rod_mass: float  #: [kg]
    rod_thickness: float  #: [m]
    k_radial: float  #: [N/m] k1
    c_radial: float  #: [N s/m] c1
    k_axial: float  #: [N m/rad] k3
    c_axial: float  #: [N m s/rad] c3
    k_circumferential: float  #: [N/m] k2
    c_circumferential: float  #: [N s/m] c2
    model: str  #: "segments" (paper Sec. 2) or "ancf_ring" (pig_exudyn.model.ancf), both discs
    front: DiscSideConfig  #: per-disc override of ``model``
    rear: DiscSideConfig
    ancf: AncfRingConfig  #: the ANCF ring (used by discs whose model is ancf_ring)

    def model_of(self, disc: str) -> str:
        """The model of disc ``"front"`` or ``"rear"``: its own ``model`` unless that is ``inherit``."""
        own = getattr(self, disc).model
        return self.model if own == "inherit" else own


@dataclass(frozen=True)
class DiscSideConfig:
    model: str  #: "inherit" (take disc.model), "segments" or "ancf_ring"


@dataclass(frozen=True)
class AncfRingConfig:
    """The sealing disc's rim as a closed ring of 3D ANCF cable elements (pig_exudyn.model.ancf)."""

    elements: int  #: cable elements around the ring
    points_per_element: int  #: contact (and suspension) points per element, its first node included
    youngs_modulus: float  #: [Pa] E of the rim material
    density: float  #: [kg/m^3]
    width: float  #: [m] axial extent of the rim section
    thickness: float  #: [m] radial extent of the rim section

    def radius(self, pipe_radius: float, interference: float, tip_radius: float) -> float:
        """Centreline radius [m] of the free ring: its contact spheres reach the bore plus the interference."""
        return pipe_radius + interference - tip_radius

    def point_spacing(self, ring_radius: float) -> float:
        """Arc length [m] between neighbouring contact points of a ring of centreline radius ``ring_radius``."""
        return 2.0 * math.pi * ring_radius / (self.elements * self.points_per_element)


@dataclass(frozen=True)
class ContactConfig:
    tip_radius: float  #: [m]
    law: str  #: normal law: kelvin | hunt_crossley | impact
    stiffness: float  #: [N/m^e] k of the elastic part k d^e
    exponent: float  #: [-] e (1 for kelvin)
    damping: float  #: [N s/m] c (kelvin), c_max (impact)
    damping_depth: float  #: [m] d_max over which impact ramps its damping in
    hc_alpha: float  #: [s/m] Hunt-Crossley alpha
    friction: str  #: friction law: stribeck | adams
    mu_static: float  #: [-]
    mu_dynamic: float  #: [-]
    stribeck_velocity: float  #: [m/s] (stribeck)
    regularization_velocity: float  #: [m/s] (stribeck)
    stiction_velocity: float  #: [m/s] mu reaches mu_static (adams)
    friction_transition_velocity: float  #: [m/s] mu reaches mu_dynamic (adams)
    evaluation: str  #: "per_tip" (a connector per tip) or "vectorised" (all tips in one call)


@dataclass(frozen=True)
class DriveConfig:
    mode: str
    velocity: float  #: [m/s] motion velocity (initial and, in velocity mode, held)
    force: float  #: [N] extra force over the steady friction (constant_force mode)
    pulse_amplitude: float  #: [N] triangular pulses at the weld (paper mode), at pulse_reference_velocity
    pulse_velocity_exponent: float  #: [-] pulse amplitude ~ (velocity / pulse_reference_velocity)^exponent
    pulse_reference_velocity: float  #: [m/s] the velocity at which the pulse is pulse_amplitude
    pulse_trigger: str  #: "time": the predicted windows' clock; "position": the body's travel
    gain_velocity: float  #: [N s/m]
    gain_position: float  #: [N/m]


@dataclass(frozen=True)
class EnvironmentConfig:
    gravity: float  #: [m/s^2] acting in -z


@dataclass(frozen=True)
class SolverConfig:
    type: str
    spectral_radius: float
    step: float  #: [s]
    end_time: float  #: [s]
    output_step: float  #: [s], 0 = every step
    newton_relative_tolerance: float
    newton_absolute_tolerance: float
    linear_solver: str
    newton_contractivity: float  #: modified Newton refreshes its Jacobian when an iteration contracts less
    schedule: str  #: "fixed" (``step`` throughout) or "weld_windows" (``step`` only around the weld)
    coarse_step: float  #: [s] step between the weld windows (weld_windows schedule)
    outer_step: float  #: [s] step before the first and after the last weld window (weld_windows)
    window_margin: float  #: [s] fine step kept before and after each predicted weld window


@dataclass(frozen=True)
class OutputConfig:
    solution_file: bool  #: write an Exudyn solution file (binary) for the viewer
    solution_write_period: float  #: [s], 0 = every step
    energy: bool  #: record the energy sensors and form the energy balance


@dataclass(frozen=True)
class PigConfig:
    """The resolved, SI configuration of one case."""

    body: BodyConfig
    pipe: PipeConfig
    weld: WeldConfig
    disc: DiscConfig
    contact: ContactConfig
    drive: DriveConfig
    environment: EnvironmentConfig
    solver: SolverConfig
    output: OutputConfig

    @property
    def hinge_radius(self) -> float:
        """Radius of the block/rod hinges in the unloaded disc [m] (tip sphere touches R + interference)."""
        return self.pipe.radius + self.disc.interference - self.contact.tip_radius - self.disc.rod_length

    def flat(self) -> dict[str, Any]:
        """Dotted key -> SI value (sub-sections such as ``disc.ancf`` give three-part keys)."""
        return dict(_flatten(dataclasses.asdict(self)))

    def config_hash(self) -> str:
        """Short SHA-256 of the resolved values, to trace a result to its configuration."""
        text = json.dumps(self.flat(), sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def replace(self, **dotted: Any) -> PigConfig:
        """A copy with some SI values replaced (dotted keys), validated again."""
        values = self.flat()
        for key, value in dotted.items():
            if key not in values:
                raise ConfigError(_unknown_key_message(key), key=key)
            values[key] = _check_si_value(key, value, source="replace()")
        return _build_config(values, ranks=dict.fromkeys(dotted, 1))  # a broken rule blames a replaced key


_SECTIONS = {
    "body": BodyConfig,
    "pipe": PipeConfig,
    "weld": WeldConfig,
    "disc": DiscConfig,
    "contact": ContactConfig,
    "drive": DriveConfig,
    "environment": EnvironmentConfig,
    "solver": SolverConfig,
    "output": OutputConfig,
}
#: Sub-sections of a section (keys ``section.sub.field``).
_SUBSECTIONS = {DiscConfig: {"front": DiscSideConfig, "rear": DiscSideConfig, "ancf": AncfRingConfig}}


# ---------------------------------------------------------------- resolution


def resolve_config(
    parameter_set: ParameterSet, *overrides: Mapping[str, Any], sources: tuple[str | None, ...] = ()
) -> PigConfig:
    """Apply override layers (dotted key -> raw value) to a parameter set and validate.

    ``sources`` names the file of each override layer, for error messages. Every layer's value is
    checked, also one that a later layer replaces (a typo must not hide behind an override). A
    rule between keys (:func:`cross_field_problems`) blames the key set in the latest layer, in
    the file of that layer: the value the user changed, where it was changed.
    """
    layers = [
        *_parameter_set_layers(parameter_set),
        *((layer, sources[i] if i < len(sources) else None) for i, layer in enumerate(overrides)),
    ]
    values: dict[str, Any] = {}
    given: dict[str, tuple[Any, str | None, int]] = {}  # key -> (raw value, origin, rank of its layer)
    for rank, (layer, origin) in enumerate(layers):
        for key in layer:
            if key not in PARAMETER_SPECS:
                raise ConfigError(_unknown_key_message(key), source=origin, key=str(key))
        # keys whose unit has a power set by another key are converted once that key is known
        for key in sorted(layer, key=lambda k: bool(PARAMETER_SPECS[k].unit_power_key)):
            values[key] = _convert_layer_value(key, layer[key], origin, values)
            given[key] = (layer[key], origin, rank)
    for key, (value, origin, rank) in given.items():
        power_key = PARAMETER_SPECS[key].unit_power_key
        if power_key and power_key in given and given[power_key][2] > rank:  # the power changed after the value
            values[key] = _reconvert_for_new_power(key, value, origin, values, given[power_key])
    return _build_config(
        values, origins={k: o for k, (_, o, _) in given.items()}, ranks={k: r for k, (_, _, r) in given.items()}
    )


def _parameter_set_layers(parameter_set: ParameterSet) -> list[tuple[dict[str, Any], str]]:
    """The set's values as layers, its base chain first; each named by the file that gives its values."""
    chain = list(reversed(parameter_set.files)) or [parameter_set.name]  # files: this set first, then its bases
    layers: dict[str, dict[str, Any]] = {name: {} for name in chain}
    for key, value in parameter_set.values.items():
        layers.setdefault(parameter_set.defined_in.get(key, chain[-1]), {})[key] = value
    return [
        (layer, str(parameter_set.files[name]) if name in parameter_set.files else f"parameter set {name!r}")
        for name, layer in layers.items()
    ]


def _convert_layer_value(key: str, value: Any, origin: str | None, values: Mapping[str, Any]) -> Any:
    if PARAMETER_SPECS[key].unit_power_key and PARAMETER_SPECS[key].unit_power_key in values:
        return _convert_powered_unit(key, value, origin, values)
    return convert_value(key, value, source=origin)


def _reconvert_for_new_power(
    key: str, value: Any, origin: str | None, values: Mapping[str, Any], power: tuple[Any, str | None, int]
) -> float:
    """A powered value given before its power key changed, in the new power; an error blames the change."""
    try:
        return _convert_powered_unit(key, value, origin, values)
    except ConfigError:
        spec = PARAMETER_SPECS[key]
        raise ConfigError(
            f"{echo(power[0])} puts {key} in {spec.unit_for(values)}, but {key} is {echo(value)} "
            f"(from {origin}); give {key} in {spec.unit_for(values)} too",
            source=power[1],
            key=spec.unit_power_key,
        ) from None


def _convert_powered_unit(key: str, value: Any, origin: str | None, values: Mapping[str, Any]) -> float:
    """Convert a value whose unit is ``N/m^e`` with e another key's resolved value (``contact.stiffness``)."""
    spec = PARAMETER_SPECS[key]
    try:
        return convert_value(key, value, source=origin, unit=spec.unit_for(values))
    except ConfigError as exc:
        prefix = (f"{exc.source}: " if exc.source else "") + f"{exc.key}: "
        message = str(exc).removeprefix(prefix)
        power = values[spec.unit_power_key]
        raise ConfigError(
            f"{message} ({key} is in {spec.unit_template.format(e='e')} with e = {spec.unit_power_key} "
            f"= {power:g}: {spec.unit_for(values)})",
            source=origin,
            key=key,
        ) from None


def convert_value(key: str, value: Any, *, source: str | None = None, unit: str | None = None) -> Any:
    """Convert one raw value of a dotted key to SI and check its range.

    ``unit`` replaces the key's SI unit (a unit with a parameter-dependent power, see :class:`ParamSpec`).
    """
    spec = PARAMETER_SPECS.get(key)
    if spec is None:
        raise ConfigError(_unknown_key_message(key), source=source, key=key)
    unit = spec.unit if unit is None else unit
    if spec.kind == "bool":
        if not isinstance(value, bool):
            raise ConfigError(f"{echo(value)} is not allowed; use true or false", source=source, key=key)
        return value
    if spec.kind == "choice":
        if not isinstance(value, str) or value not in spec.choices:
            raise ConfigError(
                f"{echo(value)} is not allowed; choose one of {', '.join(spec.choices)}", source=source, key=key
            )
        return value
    number = to_si(value, unit, key=key, source=source)
    if spec.kind == "int":
        if number != int(number):
            raise ConfigError(f"{echo(value)} is not a whole number", source=source, key=key)
        number = int(number)
    _check_range(key, spec, number, value, source, unit)
    return number


def _check_si_value(key: str, value: Any, *, source: str | None) -> Any:
    """Check a value that is already SI (``PigConfig.replace``): type, finiteness and range."""
    spec = PARAMETER_SPECS[key]
    if spec.kind in ("choice", "bool"):
        return convert_value(key, value, source=source)
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise ConfigError(f"{echo(value)} is not a finite SI number", source=source, key=key)
    if spec.kind == "int":
        if value != int(value):
            raise ConfigError(f"{echo(value)} is not a whole number", source=source, key=key)
        value = int(value)
    else:
        value = float(value)
    _check_range(key, spec, value, value, source)
    return value


def _check_range(
    key: str, spec: ParamSpec, number: float, raw: Any, source: str | None, si_unit: str | None = None
) -> None:
    si_unit = spec.unit if si_unit is None else si_unit
    unit = f" {si_unit}" if si_unit else ""
    if spec.minimum is not None:
        if number < spec.minimum or (spec.exclusive_minimum and number == spec.minimum):
            relation = ">" if spec.exclusive_minimum else ">="
            raise ConfigError(
                f"{echo(raw)} is out of range; must be {relation} {spec.minimum:g}{unit}", source=source, key=key
            )
    if spec.maximum is not None and number > spec.maximum:
        raise ConfigError(f"{echo(raw)} is out of range; must be <= {spec.maximum:g}{unit}", source=source, key=key)
    too_low = spec.low is not None and number < spec.low
    if too_low or (spec.high is not None and number > spec.high):
        bound = f">= {spec.low:g}{unit}" if too_low else f"<= {spec.high:g}{unit}"
        raise ConfigError(
            f"{echo(raw)} is out of the physical range; must be {bound} ({spec.reason})", source=source, key=key
        )


def _flatten(mapping: Mapping[str, Any], prefix: str = ""):
    """(dotted key, value) pairs of a nested mapping, in its order."""
    for name, value in mapping.items():
        if isinstance(value, Mapping):
            yield from _flatten(value, f"{prefix}{name}.")
        else:
            yield f"{prefix}{name}", value


def _section(cls: type, fields: dict[str, Any]) -> Any:
    """One section's dataclass from its fields; ``sub.field`` names fill a sub-section (``disc.ancf``)."""
    plain: dict[str, Any] = {}
    nested: dict[str, dict[str, Any]] = {}
    for name, value in fields.items():
        head, dot, rest = name.partition(".")
        if dot:
            nested.setdefault(head, {})[rest] = value
        else:
            plain[name] = value
    for head, sub_fields in nested.items():
        plain[head] = _SUBSECTIONS[cls][head](**sub_fields)
    return cls(**plain)


def _build_config(
    values: dict[str, Any], *, origins: Mapping[str, str | None] | None = None, ranks: Mapping[str, int] | None = None
) -> PigConfig:
    sections: dict[str, dict[str, Any]] = {name: {} for name in _SECTIONS}
    for key, value in values.items():
        section, field = key.split(".", 1)
        sections[section][field] = value
    config = PigConfig(**{name: _section(cls, sections[name]) for name, cls in _SECTIONS.items()})
    _check_cross_fields(config, origins or {}, ranks or {})
    return config


def _check_cross_fields(cfg: PigConfig, origins: Mapping[str, str | None], ranks: Mapping[str, int]) -> None:
    """Raise the first broken rule between keys, blaming the key of the latest layer (the first on a tie)."""
    for keys, text in cross_field_problems(cfg):
        blamed = max(keys, key=lambda k: ranks.get(k, 0))  # max keeps the first of equal ranks
        flat = cfg.flat()
        others = [k for k in keys if k != blamed and origins.get(k) and origins.get(k) != origins.get(blamed)]
        note = "; ".join(f"{k} from {_file_name(origins[k])}" for k in others)
        raise ConfigError(
            f"{_shown(blamed, flat)} is out of range; {text}" + (f" ({note})" if note else ""),
            source=origins.get(blamed),
            key=blamed,
        )


def _file_name(origin: str) -> str:
    """A layer's file by its name only ("paper.yaml"), to keep a message short; other origins as they are."""
    return origin.replace("\\", "/").rsplit("/", 1)[-1] if origin.endswith(".yaml") else origin


def _shown(key: str, flat: Mapping[str, Any]) -> str:
    """A resolved SI value with its unit, for a message."""
    value, unit = flat[key], PARAMETER_SPECS[key].unit
    if isinstance(value, str):
        return repr(value)
    return f"{value:g} {unit}".strip() if not PARAMETER_SPECS[key].unit_power_key else f"{value:g}"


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
    if c.mu_dynamic > c.mu_static:
        yield (
            ("contact.mu_dynamic", "contact.mu_static"),
            f"contact.mu_dynamic {c.mu_dynamic:g} must not exceed contact.mu_static {c.mu_static:g}",
        )
    if d.front_position <= d.rear_position:
        yield ("disc.front_position", "disc.rear_position"), "the front disc must lie ahead of the rear disc"
    yield from _solver_problems(sol)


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


def _ancf_ring_problems(cfg: PigConfig):
    """A ring disc's contact points must lie closer than the bead is long, or a bead could sit between two."""
    if "ancf_ring" not in (cfg.disc.model_of("front"), cfg.disc.model_of("rear")):
        return
    ring = cfg.disc.ancf
    ring_radius = ring.radius(cfg.pipe.radius, cfg.disc.interference, cfg.contact.tip_radius)
    spacing = ring.point_spacing(ring_radius)
    if spacing > cfg.weld.length:
        needed = math.ceil(2.0 * math.pi * ring_radius / cfg.weld.length)
        yield (
            ("disc.ancf.elements", "disc.ancf.points_per_element", "weld.length"),
            f"{ring.elements} elements x {ring.points_per_element} points (disc.ancf.points_per_element) put the "
            f"ring's contact points {spacing * 1e3:.3g} mm apart, more than the {cfg.weld.length * 1e3:g} mm bead "
            f"(weld.length); use elements x points_per_element >= {needed}",
        )


#: A bead crossed in fewer steps than this is under-resolved (its peaks read low)
MIN_STEPS_PER_PASSAGE = 10


def config_warnings(cfg: PigConfig) -> list[str]:
    """Values that are allowed deliberately but are doubtful; each warning says why (carried into the summary).

    * the fine step crosses the bead (weld.length / drive.velocity) in fewer than
      :data:`MIN_STEPS_PER_PASSAGE` steps, or the output rows do: the weld spike is under-read;
    * the bead plus the interference fold the rod by more than 60 degrees (more than half its
      length): a sealing lip bent that far is outside what the segment model was set up for;
    * gravity is neither Earth's (9.7-9.9 m/s^2) nor switched off (0).
    """
    warnings = []
    passage = cfg.weld.length / cfg.drive.velocity
    for key, step in (("solver.step", cfg.solver.step), ("solver.output_step", cfg.solver.output_step)):
        if step > passage / MIN_STEPS_PER_PASSAGE:
            warnings.append(
                f"{key} {step:g} s resolves the bead passage (weld.length / drive.velocity = "
                f"{passage:.3g} s) with fewer than {MIN_STEPS_PER_PASSAGE} steps; its peaks read low"
            )
    climb = cfg.weld.height + cfg.disc.interference
    if climb > 0.5 * cfg.disc.rod_length:
        warnings.append(
            f"weld.height + disc.interference = {climb:g} m folds the rods by more than 60 degrees "
            f"(over half of disc.rod_length {cfg.disc.rod_length:g} m)"
        )
    gravity = cfg.environment.gravity
    if gravity != 0.0 and not 9.7 <= gravity <= 9.9:
        warnings.append(f"environment.gravity {gravity:g} m/s^2 is not Earth's (9.81 m/s^2) nor off (0)")
    return warnings


def _unknown_key_message(key: str) -> str:
    close = difflib.get_close_matches(str(key)[:200], PARAMETER_SPECS, n=3)  # a YAML key may be an int
    hint = f"; did you mean {', '.join(close)}?" if close else f"; known sections: {', '.join(_SECTIONS)}"
    return f"unknown key{hint}"
