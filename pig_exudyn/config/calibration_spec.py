"""Calibration files: what to fit, within which bounds, to which targets (validated, SI, no Exudyn).

A calibration file names a base parameter set, fixed overrides, a small set of parameters to fit
(each with a start value and physical bounds) and targets:

.. code-block:: yaml

    name: paper_table2             # the parameter set written (./parameters/paper_table2.yaml by default)
    description: ...
    parameters: paper              # base parameter set (pig_exudyn.config.parameter_sets search path)
    set: {body.com_offset: 0 mm}   # fixed overrides, dotted keys with units
    fit:
      disc.rod_mass: {start: 5 g, min: 0.5 g, max: 20 g}
      contact.stiffness: {start: 1e5 N/m, min: 1e4 N/m, max: 1e7 N/m}
      disc.front_position: {start: 80 mm, min: 60 mm, max: 99 mm, link: {disc.rear_position: -1}}  # mirrored
    targets:
      # a modal frequency: the rank-th lowest mode of the listed kinds (pig_exudyn.analysis.modal.ModeSelector)
      - {name: table2_4, frequency: 38.55 Hz, modes: [heave, lateral], rank: 1, source: "Table 2"}
      # a peak of a simulated passage (pig_exudyn.analysis.metrics), in the metric's own unit
      - {name: axial_peak, metric: peak_axial_acc_com_g, value: 9.09, case: {drive.velocity: 1.5 m/s}, weight: 0.5}
      # a number the paper quotes (an id of pig_exudyn/reference/paper_values.yaml): value, unit and
      # source come from there; the case must be the paper value's (velocity, centre-of-mass position)
      - {paper: axial_peak_v1.5, case: {drive.velocity: 1.5 m/s, body.com_offset: 0 mm}, reading: step}
      # a spectral peak has a value and a frequency: part picks one (default: the value)
      - {paper: vertical_amplitude_peak_v1.5, part: frequency, case: {drive.velocity: 1.5 m/s}, weight: 0.5}
      # held out: not fitted, evaluated at the start and at the optimum, reported as generalisation
      - {paper: pitch_min_front_v1.5, case: {drive.velocity: 1.5 m/s}, reading: paper_rate, held_out: true}
    tolerance: 25 %                # |residual| counted as "within tolerance" in the report (default 25 %)
    optimizer: {max_evaluations: 80, relative_step: 0.01, tolerance: 1e-6}

Target keys: ``name`` (a paper target's defaults to its id), ``weight`` (default 1; 0 = reported, not
fitted), ``held_out`` (peak and paper targets above all: weight 0, reported in a section of its own),
``note``; ``source`` for frequency and metric targets. A paper target's ``reading`` is ``step``
(step resolution, the default), ``paper_rate`` (point-sampled at the paper's 250 Hz output) or
``filtered`` (through the report's low-pass filter). A paper value quoted with a negative sign (a
minimum) is compared by magnitude. Band measures (a low and a high edge) are no targets. With any
peak or paper target (each costs a full time integration per point) at most
:data:`MAX_FIT_WITH_RUNS` parameters are fitted; weight-0 and held-out peak/paper targets are
evaluated at the start point and at the optimum only.

:func:`pig_exudyn.config.calibration_parsing.load_calibration` checks all of it before anything runs; the fit itself is
:mod:`pig_exudyn.workflows.calibrate`. The mode kinds a frequency target may select are named
here (:data:`MODE_KINDS`): they are the words of the file format, and the modal classification
(:mod:`pig_exudyn.analysis.modal`) names its modes with them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from pig_exudyn.config.calibration_paper import QuotedValue
from pig_exudyn.config.parameter_sets import ParameterSet
from pig_exudyn.config.records import PigConfig
from pig_exudyn.config.study import ValueOrigin

CALIBRATION_KEYS = ("name", "description", "parameters", "set", "fit", "targets", "tolerance", "optimizer")
FIT_KEYS = ("start", "min", "max")
FIT_OPTIONAL_KEYS = ("link",)
TARGET_KEYS = (
    "name",
    "frequency",
    "modes",
    "rank",
    "metric",
    "paper",
    "part",
    "reading",
    "value",
    "case",
    "weight",
    "held_out",
    "source",
    "note",
)
#: keys a paper target may not give: its value, unit and source are the paper value's
PAPER_REFUSED_KEYS = ("value", "source", "modes", "rank")
#: how a paper target reads our signal (fields of pig_exudyn.analysis.paper_values.PaperComparison)
READINGS = ("step", "paper_rate", "filtered")
#: case keys a paper value is matched by: fitting them would move the case off the paper's
PAPER_CASE_KEYS = ("drive.velocity", "body.com_offset")
#: most fitted parameters with peak or paper targets: every point of the fit costs full time integrations
MAX_FIT_WITH_RUNS = 4
#: a fitted value within this distance of a bound in ln(value) (~1 %) is reported "at bound"
AT_BOUND_LOG = 0.01
DEFAULT_TARGET_TOLERANCE = 0.25  #: [-] relative residual counted as "within tolerance"
OPTIMIZER_KEYS = ("max_evaluations", "relative_step", "tolerance")
#: The kinds of disc-dominated modes (a selector's "disc").
DISC_KINDS = ("rod flapping", "disc breathing", "disc radial")
#: Kinds a frequency target may select: "elastic", "rigid" and "disc" group the classification's
#: kinds (pig_exudyn.analysis.modal.ModeSelector), the others are its kinds themselves.
MODE_KINDS = (
    "elastic",
    "rigid",
    "disc",
    "rigid axial",
    "rigid roll",
    "axial",
    "lateral",
    "heave",
    "roll",
    "pitch",
    "yaw",
    *DISC_KINDS,
)
#: Keys that make a YAML file a calibration file rather than a study.
CALIBRATION_MARKERS = ("fit", "targets")


@dataclass(frozen=True)
class FitParameter:
    """A fitted parameter: dotted key, start and bounds in SI."""

    key: str
    start: float
    minimum: float
    maximum: float
    unit: str  #: SI unit of the key
    links: tuple[tuple[str, float], ...] = ()  #: other keys set to factor x this value (e.g. a mirrored disc)

    def expand(self, value: float) -> dict[str, float]:
        """Return this key and its linked keys for a fitted ``value`` (SI).

        Parameters
        ----------
        value : float
            The fitted value [SI unit of the key].

        Returns
        -------
        dict of str to float
            Dotted key -> SI value: the key itself and each linked key times its factor.
        """
        return {self.key: value, **{key: factor * value for key, factor in self.links}}

    def text(self, value: float) -> str:
        """Format ``value`` (SI) with this key's unit, six significant digits (``6e+04 N/m``): a parameter-set value.

        Parameters
        ----------
        value : float
            The value [SI unit of the key].

        Returns
        -------
        str
            The value as a parameter-set file writes it.
        """
        return f"{value:.6g} {self.unit}".strip() if self.unit else f"{value:.6g}"

    def at_bound(self, value: float) -> bool:
        """Tell whether ``value`` (SI) lies within :data:`AT_BOUND_LOG` of a bound in ln(value) (fitted in log space).

        Parameters
        ----------
        value : float
            A fitted value [SI unit of the key].

        Returns
        -------
        bool
            True if the fit ended at (or next to) ``minimum`` or ``maximum``.
        """
        return min(abs(math.log(value / self.minimum)), abs(math.log(self.maximum / value))) <= AT_BOUND_LOG


@dataclass(frozen=True)
class Target:
    """A calibration target: a modal frequency [Hz], a peak metric (in the metric's unit) or a paper value."""

    name: str
    value: float
    weight: float
    source: str
    note: str = ""
    modes: tuple[str, ...] = ()  #: frequency targets: the kinds selected (MODE_KINDS) ...
    rank: int = 1  #: ... and the rank among them (1 = lowest)
    metric: str | None = None  #: peak targets
    case: tuple[tuple[str, Any], ...] = ()  #: raw overrides of a peak target's case
    case_config: PigConfig | None = None  #: its resolved configuration (before the fitted values)
    unit: str = "Hz"  #: unit of value
    paper: str | None = None  #: paper targets: the paper value's id ...
    paper_value: QuotedValue | None = None  #: ... the paper value itself
    part: str = "value"  #: ... which of its numbers (PARTS)
    reading: str = "step"  #: ... and how our signal is read (READINGS)
    held_out: bool = False  #: not fitted (weight 0), reported as generalisation

    @property
    def kind(self) -> str:
        """``"frequency"``, ``"metric"`` or ``"paper"``."""
        return "paper" if self.paper is not None else "metric" if self.metric is not None else "frequency"

    @property
    def runs_case(self) -> bool:
        """Whether the target's model value needs a time integration of its case (peak and paper targets)."""
        return self.kind != "frequency"

    @property
    def role(self) -> str:
        """``"fitted"``, ``"held out"`` or ``"reported"`` (weight 0)."""
        return "held out" if self.held_out else "fitted" if self.weight > 0 else "reported"

    @property
    def at_every_point(self) -> bool:
        """Whether the fit evaluates this target at every point; else only at the start and the optimum.

        Held-out targets, and weight-0 targets that cost a run, are not needed by the fit itself.
        """
        return not (self.held_out or (self.runs_case and self.weight == 0))

    @property
    def by_magnitude(self) -> bool:
        """A value quoted with a negative sign (a minimum) is compared by magnitude."""
        return self.value < 0

    def residual(self, model: float) -> float:
        """Return the relative residual [-]: ``(model - value) / value``, by magnitude for a negative value.

        Parameters
        ----------
        model : float
            The model's value of the target quantity [unit of the target, SI].

        Returns
        -------
        float
            The relative residual [-].
        """
        if self.by_magnitude:
            return (abs(model) - abs(self.value)) / abs(self.value)
        return (model - self.value) / self.value


@dataclass(frozen=True)
class CalibrationSpec:
    """A validated calibration file."""

    name: str
    description: str
    parameter_set: ParameterSet
    fixed: dict[str, Any]  #: raw fixed overrides
    config: PigConfig  #: base configuration with the fixed overrides and the start values
    parameters: tuple[FitParameter, ...]
    targets: tuple[Target, ...]
    max_evaluations: int = 80
    relative_step: float = 0.01
    tolerance: float = 1e-6
    source: str = ""
    origins: dict[str, ValueOrigin] = field(default_factory=dict)  #: dotted key -> where its start value comes from
    target_tolerance: float = DEFAULT_TARGET_TOLERANCE  #: [-] largest relative residual magnitude within tolerance

    def within_tolerance(self, residual: float) -> bool:
        """Tell whether a relative residual [-] lies within :attr:`target_tolerance` (a missing one does not).

        Parameters
        ----------
        residual : float
            Relative residual [-] of a target (NaN if missing).

        Returns
        -------
        bool
            True if finite and ``abs(residual) <= target_tolerance``.
        """
        return math.isfinite(residual) and abs(residual) <= self.target_tolerance
