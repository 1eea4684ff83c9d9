"""Calibration files: what to fit, within which bounds, to which targets (validated, SI, no Exudyn).

A calibration file names a base parameter set, fixed overrides, a small set of parameters to fit
(each with a start value and physical bounds) and targets:

```yaml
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
optimizer: {max_evaluations: 80, relative_step: 0.01, tolerance: 1e-6}
```

:func:`load_calibration` checks all of it before anything runs; the fit itself is
:mod:`pig_exudyn.workflows.calibrate`. The mode kinds a frequency target may select are named
here (:data:`MODE_KINDS`): they are the words of the file format, and the modal classification
(:mod:`pig_exudyn.analysis.modal`) names its modes with them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping


from pig_exudyn.config.parameter_sets import ParameterSet, load_named_set
from pig_exudyn.config.specs import PARAMETER_SPECS, PigConfig, convert_value, resolve_config
from pig_exudyn.config.study import ValueOrigin, value_origins
from pig_exudyn.config._yaml import read_yaml_mapping
from pig_exudyn.errors import ConfigError

CALIBRATION_KEYS = ("name", "description", "parameters", "set", "fit", "targets", "optimizer")
FIT_KEYS = ("start", "min", "max")
FIT_OPTIONAL_KEYS = ("link",)
TARGET_KEYS = ("name", "frequency", "modes", "rank", "metric", "value", "case", "weight", "source", "note")
OPTIMIZER_KEYS = ("max_evaluations", "relative_step", "tolerance")
#: The kinds of disc-dominated modes (a selector's "disc").
DISC_KINDS = ("rod flapping", "disc breathing", "disc radial")
#: Kinds a frequency target may select: "elastic", "rigid" and "disc" group the classification's
#: kinds (pig_exudyn.analysis.modal.ModeSelector), the others are its kinds themselves.
MODE_KINDS = ("elastic", "rigid", "disc", "rigid axial", "rigid roll", "axial", "lateral", "heave", "roll", "pitch",
              "yaw", *DISC_KINDS)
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
        """This key and its linked keys for a fitted ``value`` (SI)."""
        return {self.key: value, **{key: factor * value for key, factor in self.links}}

    def text(self, value: float) -> str:
        """``value`` (SI) with this key's unit, six significant digits (``6e+04 N/m``): a parameter-set value."""
        return f"{value:.6g} {self.unit}".strip() if self.unit else f"{value:.6g}"


@dataclass(frozen=True)
class Target:
    """A calibration target: a modal frequency [Hz] or a peak metric (in the metric's unit)."""

    name: str
    value: float
    weight: float
    source: str
    note: str = ""
    modes: tuple[str, ...] = ()               #: frequency targets: the kinds selected (MODE_KINDS) ...
    rank: int = 1                             #: ... and the rank among them (1 = lowest)
    metric: str | None = None                 #: peak targets
    case: tuple[tuple[str, Any], ...] = ()    #: raw overrides of a peak target's case
    case_config: PigConfig | None = None      #: its resolved configuration (before the fitted values)
    unit: str = "Hz"                          #: unit of value

    @property
    def kind(self) -> str:
        """``"frequency"`` or ``"metric"``."""
        return "frequency" if self.metric is None else "metric"


@dataclass(frozen=True)
class CalibrationSpec:
    """A validated calibration file."""

    name: str
    description: str
    parameter_set: ParameterSet
    fixed: dict[str, Any]             #: raw fixed overrides
    config: PigConfig                 #: base configuration with the fixed overrides and the start values
    parameters: tuple[FitParameter, ...]
    targets: tuple[Target, ...]
    max_evaluations: int = 80
    relative_step: float = 0.01
    tolerance: float = 1e-6
    source: str = ""
    origins: dict[str, ValueOrigin] = field(default_factory=dict)  #: dotted key -> where its start value comes from


def is_calibration_file(path: str | Path) -> bool:
    """Whether ``path`` reads as a calibration file (a mapping with ``fit`` or ``targets``) rather than a study.

    An unreadable file is not a calibration file: reading it as a study then reports why.
    """
    try:
        data = read_yaml_mapping(Path(path), "file", "")
    except ConfigError:
        return False
    return any(key in data for key in CALIBRATION_MARKERS)


def load_calibration(path: str | Path, metric_units: Mapping[str, str]) -> CalibrationSpec:
    """Read and validate a calibration file.

    Parameters
    ----------
    path : str or Path
        The calibration YAML. Its base parameter set is looked up along the parameter-set search
        path, the file's own folder included.
    metric_units : mapping
        The peak metrics a target may name, with the unit each is quoted in (the metric registry of
        :mod:`pig_exudyn.analysis.metrics`, passed in: this layer sits below the analysis).

    Raises
    ------
    ConfigError
        Missing file, YAML error, unknown key, bad value or bound: the message names file and key.
    """
    source = str(path)
    data = read_yaml_mapping(Path(path), "calibration file", "name, parameters, fit, targets, ...")
    unknown = sorted(map(str, set(data) - set(CALIBRATION_KEYS)))
    if unknown:
        raise ConfigError(f"unknown calibration key; allowed: {', '.join(CALIBRATION_KEYS)}", source=source,
                          key=unknown[0])
    name = data.get("name")
    if not isinstance(name, str) or not name.replace("_", "").replace("-", "").isalnum():
        raise ConfigError(f"{name!r} must be a parameter-set name (letters, digits, _ -)", source=source, key="name")
    base = load_named_set(data.get("parameters", "paper"), Path(path).parent, source)
    if name == base.name:
        raise ConfigError(f"{name!r} would overwrite the base parameter set; choose a new name", source=source,
                          key="name")
    fixed = _mapping(data.get("set"), "set", source)
    parameters = _fit_parameters(data.get("fit"), fixed, source)
    start = {k: v for p in parameters for k, v in p.expand(p.start).items()}
    config = resolve_config(base, fixed, sources=(source,)).replace(**start)
    entries = _list(data.get("targets"), "targets", source)
    targets = tuple(_target(i, entry, base, fixed, source, metric_units) for i, entry in enumerate(entries))
    if not any(t.weight > 0 for t in targets):
        raise ConfigError("at least one target needs a weight > 0", source=source, key="targets")
    names = [t.name for t in targets]
    if len(set(names)) != len(names):
        raise ConfigError("target names must be unique", source=source, key="targets")
    max_evaluations, relative_step, tolerance = _optimizer(data.get("optimizer"), source)
    fitted = {key: p.text(value) for p in parameters for key, value in p.expand(p.start).items()}
    origins = value_origins(base, (fixed, f"{source}: set"), (fitted, f"{source}: fit (start value)"))
    return CalibrationSpec(name, str(data.get("description", "")), base, fixed, config, parameters, targets,
                           max_evaluations, relative_step, tolerance, source, origins)


def _optimizer(value: Any, source: str) -> tuple[int, float, float]:
    """(max_evaluations, relative_step, tolerance) of the ``optimizer`` block, defaults filled in."""
    optimizer = _mapping(value, "optimizer", source)
    extra = sorted(set(optimizer) - set(OPTIMIZER_KEYS))
    if extra:
        raise ConfigError(f"unknown optimizer key; allowed: {', '.join(OPTIMIZER_KEYS)}", source=source,
                          key=f"optimizer.{extra[0]}")
    max_evaluations = _number(optimizer.get("max_evaluations", 80), "optimizer.max_evaluations", source, minimum=1,
                              integer=True)
    relative_step = _number(optimizer.get("relative_step", 0.01), "optimizer.relative_step", source, minimum=1e-6,
                            maximum=0.5)
    tolerance = _number(optimizer.get("tolerance", 1e-6), "optimizer.tolerance", source, minimum=1e-15, maximum=0.1)
    return int(max_evaluations), relative_step, tolerance


def _mapping(value: Any, key: str, source: str) -> dict[str, Any]:
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise ConfigError(f"{value!r} must be a mapping", source=source, key=key)
    return dict(value)


def _list(value: Any, key: str, source: str) -> list:
    if not isinstance(value, list) or not value:
        raise ConfigError("must be a non-empty list", source=source, key=key)
    return value


def _number(value: Any, key: str, source: str, *, minimum: float | None = None, maximum: float | None = None,
            integer: bool = False) -> float:
    try:
        number = float(value) if not isinstance(value, bool) else math.nan
    except (TypeError, ValueError):
        raise ConfigError(f"{value!r} is not a number", source=source, key=key) from None
    if not math.isfinite(number) or (integer and number != int(number)):
        raise ConfigError(f"{value!r} is not a finite {'whole ' if integer else ''}number", source=source, key=key)
    if (minimum is not None and number < minimum) or (maximum is not None and number > maximum):
        raise ConfigError(f"{value!r} is out of range; must lie in [{minimum}, {maximum}]", source=source, key=key)
    return number


def _fit_parameters(fit: Any, fixed: Mapping[str, Any], source: str) -> tuple[FitParameter, ...]:
    fit = _mapping(fit, "fit", source)
    if not fit:
        raise ConfigError("name at least one parameter to fit", source=source, key="fit")
    return tuple(_fit_parameter(key, entry, fit, fixed, source) for key, entry in fit.items())


def _fit_parameter(key: str, entry: Any, fit: Mapping[str, Any], fixed: Mapping[str, Any],
                   source: str) -> FitParameter:
    where = f"fit.{key}"
    spec = PARAMETER_SPECS.get(key)
    if spec is None or spec.kind != "quantity":
        raise ConfigError("not a fittable quantity key (dotted key of a physical quantity)", source=source, key=where)
    if key in fixed:
        raise ConfigError("is both fixed (set) and fitted", source=source, key=where)
    entry = _mapping(entry, where, source)
    missing = [k for k in FIT_KEYS if k not in entry]
    extra = sorted(set(entry) - set(FIT_KEYS) - set(FIT_OPTIONAL_KEYS))
    if missing or extra:
        raise ConfigError(f"needs {', '.join(FIT_KEYS)} (and optionally link)", source=source, key=where)
    start, low, high = (convert_value(key, entry[k], source=source) for k in FIT_KEYS)
    if not 0.0 < low < high:
        raise ConfigError(f"bounds must satisfy 0 < min < max (fitted in log space), got {low:g}, {high:g}",
                          source=source, key=where)
    if not low <= start <= high:
        raise ConfigError(f"start {start:g} lies outside [{low:g}, {high:g}]", source=source, key=where)
    links = []
    for other, factor in _mapping(entry.get("link"), f"{where}.link", source).items():
        other_spec = PARAMETER_SPECS.get(other)
        if other_spec is None or other_spec.kind != "quantity" or other_spec.unit != spec.unit:
            raise ConfigError(f"a linked key must be a quantity in {spec.unit}", source=source,
                              key=f"{where}.link.{other}")
        if other in fit or other in fixed:
            raise ConfigError("is linked and also fitted or fixed", source=source, key=f"{where}.link.{other}")
        links.append((other, _number(factor, f"{where}.link.{other}", source)))
    return FitParameter(key, start, low, high, spec.unit, tuple(links))


def _target(i: int, entry: Any, base: ParameterSet, fixed: Mapping[str, Any], source: str,
            metric_units: Mapping[str, str]) -> Target:
    where = f"targets[{i}]"
    entry = _mapping(entry, where, source)
    extra = sorted(set(entry) - set(TARGET_KEYS))
    if extra:
        raise ConfigError(f"unknown target key; allowed: {', '.join(TARGET_KEYS)}", source=source,
                          key=f"{where}.{extra[0]}")
    name = str(entry.get("name", f"target{i}"))
    weight = _number(entry.get("weight", 1.0), f"{where}.weight", source, minimum=0.0)
    text = str(entry.get("source", ""))
    note = str(entry.get("note", ""))
    if ("frequency" in entry) == ("metric" in entry):
        raise ConfigError("give either frequency (with modes) or metric (with value)", source=source, key=where)
    if "frequency" in entry:
        value = convert_frequency(entry["frequency"], f"{where}.frequency", source)
        kinds = entry.get("modes", ["elastic"])
        kinds = [kinds] if isinstance(kinds, str) else kinds
        if not isinstance(kinds, list) or not kinds or any(k not in MODE_KINDS for k in kinds):
            raise ConfigError(f"{kinds!r}: modes must list kinds from {', '.join(MODE_KINDS)}", source=source,
                              key=f"{where}.modes")
        rank = _number(entry.get("rank", 1), f"{where}.rank", source, minimum=1, integer=True)
        return Target(name, value, weight, text, note, modes=tuple(kinds), rank=int(rank))
    metric = entry["metric"]
    if metric not in metric_units:
        raise ConfigError(f"{metric!r} is not a peak metric; choose one of {', '.join(metric_units)}", source=source,
                          key=f"{where}.metric")
    value = _number(entry.get("value"), f"{where}.value", source)
    if value <= 0:
        raise ConfigError(f"{value!r} must be positive (relative residuals)", source=source, key=f"{where}.value")
    case = _mapping(entry.get("case"), f"{where}.case", source)
    config = resolve_config(base, fixed, case, sources=(source, source))
    return Target(name, value, weight, text, note, metric=metric, case=tuple(case.items()), case_config=config,
                  unit=metric_units[metric])


def convert_frequency(value: Any, key: str, source: str) -> float:
    """A frequency given with a unit ('38.55 Hz') or as a bare number of Hz, in Hz."""
    from pig_exudyn.config.units import to_si

    if isinstance(value, (int, float)) and not isinstance(value, bool):
        value = f"{value} Hz"
    hz = to_si(value, "Hz", key=key, source=source)
    if hz <= 0:
        raise ConfigError(f"{value!r} must be positive", source=source, key=key)
    return hz
