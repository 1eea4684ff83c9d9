"""The resolved, SI configuration of one case as frozen records: :class:`PigConfig` and its sections.

Each section (``body``, ``disc`` ...) is one dataclass whose fields are the second part of the
dotted keys of :data:`~pig_exudyn.config.specs.PARAMETER_SPECS`, in SI units. A ``PigConfig`` is
made by :func:`pig_exudyn.config.resolve.resolve_config` (or :meth:`PigConfig.replace`), which
checks every value and the rules between them first.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from pig_exudyn.config.specs import unknown_key_message
from pig_exudyn.errors import ConfigError
from pig_exudyn.geometry import bead_equivalent_radius

#: keys left out of :meth:`PigConfig.config_hash`: the series' file format changes no result, so a
#: case run with either format keeps its hash (and an older folder's finished cases stay finished)
UNHASHED_KEYS = ("output.timeseries",)
#: output keys that choose a file written beside the result (Exudyn's solution file), not the result: hashed at
#: these values (the paper set's), so a case run with ``--solution`` and one without share one hash, the hash a
#: case run without it had before this rule (:meth:`PigConfig.matches_hash` also takes the hashes of before)
SOLUTION_OUTPUT_KEYS = {"output.solution_file": False, "output.solution_write_period": 2e-4}
#: keys added later with their earlier behaviour as default: (key, that default, keys acting only through it);
#: a case at the default hashes as before the key existed
NEUTRAL_DEFAULTS = (
    ("model.coordinates", "redundant", ()),
    ("solver.stretch_step", 0.0, ("solver.stretch_tolerance",)),
    ("solver.ringdown_level", 0.0, ()),
    ("weld.hilo_height", 0.0, ("weld.hilo_start", "weld.hilo_end", "weld.hilo_ramp")),
    ("pipe.ovality", 0.0, ("pipe.ovality_angle",)),
    ("weld.train", (), ()),
    ("pipe.step", 0.0, ("pipe.step_position", "pipe.step_taper")),
)
#: keys that act only on a flow-driven case (``drive.mode: flow``); another drive's hash leaves them out,
#: so the cases run before the flow drive existed keep their hash
FLOW_ONLY_PREFIXES = ("flow.", "medium.", "pipe.roughness", "pipe.wall_thickness", "pipe.youngs_modulus")


def _short_hash(values: Mapping[str, Any]) -> str:
    """16 hexadecimal digits of the SHA-256 of ``values`` as sorted JSON."""
    return hashlib.sha256(json.dumps(values, sort_keys=True).encode()).hexdigest()[:16]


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
    roughness: float  #: [m] absolute wall roughness (Darcy factor of the flow drive)
    wall_thickness: float  #: [m] (the liquid wave speed: pipe elasticity)
    youngs_modulus: float  #: [Pa] of the pipe wall (the liquid wave speed)
    ovality: float  #: [-] R(theta) = R0 (1 + ovality cos(2 (theta - ovality_angle))) (pig_exudyn.geometry)
    ovality_angle: float  #: [rad] clock angle of the widest radius (0 at the top, towards +y)
    step: float = (
        0.0  #: [m] a bore step's change of the inner radius, negative narrowing (pig_exudyn.geometry.BoreStep)
    )
    step_position: float = 0.0  #: [m] where the step's taper leaves the upstream wall
    step_taper: float = math.radians(30.0)  #: [rad] the taper's angle to the axis

    @property
    def area(self) -> float:
        """Bore area [m^2]."""
        return math.pi * self.inner_diameter**2 / 4.0

    @property
    def radius(self) -> float:
        """Inner radius [m]."""
        return 0.5 * self.inner_diameter


@dataclass(frozen=True)
class WeldConfig:
    height: float  #: [m] bead height h above the wall
    length: float  #: [m] bead length L along the pipe
    position: float  #: [m] axial position of the bead crest
    hilo_height: float  #: [m] extra bead height over the hi-lo sector (0: an axisymmetric bead)
    hilo_start: float  #: [rad] clock angle where the hi-lo sector begins, in [0, 2 pi)
    hilo_end: float  #: [rad] clock angle where it ends, after the start (past 2 pi: through the top)
    hilo_ramp: float  #: [rad] width of the transition centred on each edge of the sector
    #: [m] a train of beads, (crest position, height) pairs by increasing position, each ``length`` long and
    #: axisymmetric; it replaces the single bead of ``height`` and ``position`` (empty: that bead alone)
    train: tuple[tuple[float, float], ...] = ()

    def __post_init__(self):
        """Hold the train as a tuple of (position, height) float pairs (hashable, the same in JSON and pickles)."""
        object.__setattr__(self, "train", train_pairs(self.train))

    @property
    def equivalent_radius(self) -> float:
        """Radius R_w = (L^2/4 + h^2)/(2h) of the circular arc through the bead (paper Eq. 17) [m]."""
        return bead_equivalent_radius(self.height, self.length)

    @property
    def hilo_width(self) -> float:
        """Angular width of the hi-lo sector [rad]."""
        return self.hilo_end - self.hilo_start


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
class FlowConfig:
    """The medium that drives the PIG in ``drive.mode: flow`` (:mod:`pig_exudyn.flow`)."""

    medium: str  #: name of the medium (a media file, or the ``medium.*`` keys given with it)
    process: str  #: gas columns: "isentropic" or "isothermal"
    pressure: float  #: [Pa] line pressure at the PIG's front face at the start
    bypass_area: float  #: [m^2] open area of the bypass through the PIG (0 = sealed)
    bypass_discharge_coefficient: float  #: [-] C_d of the bypass orifice
    upstream_length: float  #: [m] medium column behind the PIG, to the inlet
    downstream_length: float  #: [m] medium column ahead of the PIG, to the outlet
    cell_length: float  #: [m] finite-volume cell length of the columns
    cfl: float  #: [-] Courant number of the flow's sub-steps
    inlet: str  #: "mass_flow" or "pressure" held at the inlet
    inlet_ramp_time: float  #: [s] the inlet value ramps from steady to factor x steady over this time
    inlet_ramp_factor: float  #: [-] the inlet's target over its steady value (1 = held)


@dataclass(frozen=True)
class MediumConfig:
    """Properties of the medium (NaN where its kind does not need one)."""

    kind: str  #: "gas" or "liquid"
    molar_mass: float  #: [kg/mol] (gas)
    compressibility_factor: float  #: [-] Z (gas)
    heat_capacity_ratio: float  #: [-] gamma (gas, isentropic)
    temperature: float  #: [K] (gas)
    viscosity: float  #: [Pa s]
    density: float  #: [kg/m^3] (liquid, at the line pressure)
    bulk_modulus: float  #: [Pa] (liquid)


@dataclass(frozen=True)
class EnvironmentConfig:
    gravity: float  #: [m/s^2] acting in -z


@dataclass(frozen=True)
class SolverConfig:
    """Time integration settings: the solver, its step schedule and the Newton tolerances (SI)."""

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
    stretch_step: float  #: [s] step of a steady outer stretch (weld_windows; 0 = outer_step throughout)
    stretch_tolerance: float  #: [-] normal forces and velocity within this share count as steady
    ringdown_level: float  #: [-] tail waits in coarse steps until each disc's ringing is below this share


@dataclass(frozen=True)
class OutputConfig:
    solution_file: bool  #: write an Exudyn solution file (binary) for the viewer
    solution_write_period: float  #: [s], 0 = every step
    energy: bool  #: record the energy sensors and form the energy balance
    timeseries: str  #: the case's series file: "parquet", "csv" or "none" (results.timeseries)


@dataclass(frozen=True)
class ModelConfig:
    """How the multibody model is formulated (the physics is the same in each)."""

    coordinates: str  #: "redundant" (bodies and joints, model.builder) or "minimal" (a kinematic tree, model.tree)


@dataclass(frozen=True)
class PigConfig:
    """The resolved, SI configuration of one case."""

    body: BodyConfig
    pipe: PipeConfig
    weld: WeldConfig
    disc: DiscConfig
    contact: ContactConfig
    drive: DriveConfig
    flow: FlowConfig
    medium: MediumConfig
    environment: EnvironmentConfig
    solver: SolverConfig
    output: OutputConfig
    model: ModelConfig

    def __post_init__(self):
        """Refuse a broken bead train however the record was made (``dataclasses.replace`` checks nothing else).

        Raises
        ------
        ConfigError
            The first broken rule of :func:`pig_exudyn.config.checks.train_problems`, naming its key.
        """
        if self.weld.train:
            from pig_exudyn.config.checks import train_problems  # checks imports this module

            for keys, text in train_problems(self):
                raise ConfigError(text, key=keys[0])

    @property
    def hinge_radius(self) -> float:
        """Radius of the block/rod hinges in the unloaded disc [m] (tip sphere touches R + interference)."""
        return self.pipe.radius + self.disc.interference - self.contact.tip_radius - self.disc.rod_length

    def flat(self) -> dict[str, Any]:
        """Return dotted key -> SI value (sub-sections such as ``disc.ancf`` give three-part keys).

        Returns
        -------
        dict of str to any
            Every value of the configuration, in SI units.
        """
        return dict(flatten(dataclasses.asdict(self)))

    def config_hash(self) -> str:
        """Short SHA-256 of the resolved values, to trace a result to its configuration.

        The keys of :data:`UNHASHED_KEYS` are left out and those of :data:`SOLUTION_OUTPUT_KEYS` fixed:
        they choose how a result is stored, not what it is; so are the flow drive's keys
        (:data:`FLOW_ONLY_PREFIXES`) left out in a case another drive moves.

        Returns
        -------
        str
            16 hexadecimal digits.
        """
        return _short_hash({**self.hashed_values(), **SOLUTION_OUTPUT_KEYS})

    def matches_hash(self, recorded: str) -> bool:
        """Tell whether a case recorded with hash ``recorded`` was run with this configuration.

        Besides :meth:`config_hash`, the hashes of before :data:`SOLUTION_OUTPUT_KEYS` were fixed count
        (the solution file on or off, at this write period), so a case of an older folder run with
        ``--solution`` is the same case resumed without it.

        Parameters
        ----------
        recorded : str
            The ``config_hash`` of a case record.

        Returns
        -------
        bool
            True if ``recorded`` is this configuration's hash, now or before.
        """
        if recorded == self.config_hash():
            return True
        values = self.hashed_values()
        return any(recorded == _short_hash({**values, "output.solution_file": on}) for on in (False, True))

    def hashed_values(self) -> dict[str, Any]:
        """The values a result depends on: :meth:`flat` without the unhashed and (other drives) the flow keys.

        Returns
        -------
        dict of str to any
            Dotted key -> SI value.
        """
        values = {k: v for k, v in self.acting_values().items() if k not in UNHASHED_KEYS}
        for key, neutral, depending in NEUTRAL_DEFAULTS:  # the cases run before the key existed keep their hash
            if values.get(key) == neutral:
                for dropped in (key, *depending):
                    values.pop(dropped, None)
        return values

    def acting_values(self) -> dict[str, Any]:
        """:meth:`flat` without the flow drive's keys in a case another drive moves (they act on nothing there).

        Returns
        -------
        dict of str to any
            Dotted key -> SI value.
        """
        inert = () if self.drive.mode == "flow" else FLOW_ONLY_PREFIXES
        return {k: v for k, v in self.flat().items() if not k.startswith(inert)}

    def replace(self, **dotted: Any) -> PigConfig:
        """Return a copy with some SI values replaced (dotted keys), validated again.

        Parameters
        ----------
        **dotted : any
            Dotted key -> new value, in SI units (``replace(**{"drive.velocity": 2.0})``).

        Returns
        -------
        PigConfig
            The new, validated configuration.

        Raises
        ------
        ConfigError
            An unknown key, a value out of its range, or a broken rule between keys.
        """
        from pig_exudyn.config.resolve import build_config, check_si_value  # resolve imports this module

        values = self.flat()
        for key, value in dotted.items():
            if key not in values:
                raise ConfigError(unknown_key_message(key), key=key)
            values[key] = check_si_value(key, value, source="replace()")
        return build_config(values, ranks=dict.fromkeys(dotted, 1))  # a broken rule blames a replaced key


SECTIONS = {
    "body": BodyConfig,
    "pipe": PipeConfig,
    "weld": WeldConfig,
    "disc": DiscConfig,
    "contact": ContactConfig,
    "drive": DriveConfig,
    "flow": FlowConfig,
    "medium": MediumConfig,
    "environment": EnvironmentConfig,
    "solver": SolverConfig,
    "output": OutputConfig,
    "model": ModelConfig,
}
#: Sub-sections of a section (keys ``section.sub.field``).
SUBSECTIONS = {DiscConfig: {"front": DiscSideConfig, "rear": DiscSideConfig, "ancf": AncfRingConfig}}


def train_pairs(value: Any) -> tuple[tuple[float, float], ...]:
    """Return a bead train as a tuple of (crest position [m], height [m]) float pairs.

    Parameters
    ----------
    value : sequence of pairs
        ``[(x, h), ...]`` in SI (a JSON record gives lists).

    Returns
    -------
    tuple of (float, float)
        The pairs, in the order given.

    Raises
    ------
    ConfigError
        An entry is no pair of finite numbers (key ``weld.train``).
    """
    pairs = []
    for entry in value if isinstance(value, (list, tuple)) else [value]:
        ok = isinstance(entry, (list, tuple)) and len(entry) == 2
        numbers = [v for v in (entry if ok else ()) if isinstance(v, (int, float)) and not isinstance(v, bool)]
        if not ok or len(numbers) != 2 or not all(math.isfinite(v) for v in numbers):
            raise ConfigError(
                f"{entry!r:.80} is not a (crest position, height) pair of finite SI numbers", key="weld.train"
            )
        pairs.append((float(numbers[0]), float(numbers[1])))
    return tuple(pairs)


def flatten(mapping: Mapping[str, Any], prefix: str = ""):
    """(dotted key, value) pairs of a nested mapping, in its order."""
    for name, value in mapping.items():
        if isinstance(value, Mapping):
            yield from flatten(value, f"{prefix}{name}.")
        else:
            yield f"{prefix}{name}", value


def build_section(cls: type, fields: dict[str, Any]) -> Any:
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
        plain[head] = SUBSECTIONS[cls][head](**sub_fields)
    return cls(**plain)
