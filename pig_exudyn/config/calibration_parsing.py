"""Reading a calibration file: every key checked and converted to SI before anything runs (no Exudyn).

The file format and the records it becomes (:class:`~pig_exudyn.config.calibration_spec.FitParameter`,
:class:`~pig_exudyn.config.calibration_spec.Target`, :class:`~pig_exudyn.config.calibration_spec.CalibrationSpec`)
are :mod:`pig_exudyn.config.calibration_spec`; :func:`load_calibration` reads a file into them,
:func:`is_calibration_file` tells a calibration file from a study.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pig_exudyn.config._yaml import has_top_level_key, read_yaml_mapping
from pig_exudyn.config.calibration_paper import QuotedValue, check_paper_case, paper_part, paper_value
from pig_exudyn.config.calibration_spec import (
    CALIBRATION_KEYS,
    CALIBRATION_MARKERS,
    DEFAULT_TARGET_TOLERANCE,
    FIT_KEYS,
    FIT_OPTIONAL_KEYS,
    MAX_FIT_WITH_RUNS,
    MODE_KINDS,
    OPTIMIZER_KEYS,
    PAPER_CASE_KEYS,
    PAPER_REFUSED_KEYS,
    READINGS,
    TARGET_KEYS,
    CalibrationSpec,
    FitParameter,
    Target,
)
from pig_exudyn.config.parameter_sets import ParameterSet, load_named_set
from pig_exudyn.config.records import PigConfig
from pig_exudyn.config.resolve import convert_value, resolve_config
from pig_exudyn.config.specs import PARAMETER_SPECS
from pig_exudyn.config.study import mapping_value, value_origins
from pig_exudyn.errors import ConfigError


def is_calibration_file(path: str | Path) -> bool:
    """Tell whether ``path`` reads as a calibration file (a mapping with ``fit`` or ``targets``) rather than a study.

    An unreadable file is not a calibration file: reading it as a study then reports why.

    Parameters
    ----------
    path : str or Path
        A YAML file.

    Returns
    -------
    bool
        True if the file's top-level mapping has a calibration key.
    """
    return has_top_level_key(path, CALIBRATION_MARKERS)


def load_calibration(
    path: str | Path, metric_units: Mapping[str, str], paper_values: Mapping[str, QuotedValue] | None = None
) -> CalibrationSpec:
    """Read and validate a calibration file.

    Parameters
    ----------
    path : str or Path
        The calibration YAML. Its base parameter set is looked up along the parameter-set search
        path, the file's own folder included.
    metric_units : mapping
        The peak metrics a target may name, with the unit each is quoted in (the metric registry of
        :mod:`pig_exudyn.analysis.metrics`, passed in: this layer sits below the analysis).
    paper_values : mapping, optional
        The paper values a ``paper:`` target may name, by id
        (:func:`pig_exudyn.analysis.paper_values.load_paper_values`, passed in for the same reason);
        None: no paper targets.

    Raises
    ------
    ConfigError
        Missing file, YAML error, unknown key, bad value or bound: the message names file and key.
    """
    source = str(path)
    data = read_yaml_mapping(Path(path), "calibration file", "name, parameters, fit, targets, ...")
    unknown = sorted(map(str, set(data) - set(CALIBRATION_KEYS)))
    if unknown:
        raise ConfigError(
            f"unknown calibration key; allowed: {', '.join(CALIBRATION_KEYS)}", source=source, key=unknown[0]
        )
    name = data.get("name")
    if not isinstance(name, str) or not name.replace("_", "").replace("-", "").isalnum():
        raise ConfigError(f"{name!r} must be a parameter-set name (letters, digits, _ -)", source=source, key="name")
    base = load_named_set(data.get("parameters", "paper"), Path(path).parent, source)
    if name == base.name:
        raise ConfigError(
            f"{name!r} would overwrite the base parameter set; choose a new name", source=source, key="name"
        )
    fixed = mapping_value(data.get("set"), "set", source)
    parameters = _fit_parameters(data.get("fit"), fixed, source)
    start = {k: v for p in parameters for k, v in p.expand(p.start).items()}
    config = _fit_box_config(resolve_config(base, fixed, sources=(source,)), parameters, start, source)
    entries = _list(data.get("targets"), "targets", source)
    context = _TargetContext(base, fixed, source, metric_units, paper_values or {})
    targets = tuple(_target(i, entry, context) for i, entry in enumerate(entries))
    _check_targets(targets, parameters, source)
    max_evaluations, relative_step, tolerance = _optimizer(data.get("optimizer"), source)
    fitted = {key: p.text(value) for p in parameters for key, value in p.expand(p.start).items()}
    origins = value_origins(base, (fixed, f"{source}: set"), (fitted, f"{source}: fit (start value)"))
    return CalibrationSpec(
        name,
        str(data.get("description", "")),
        base,
        fixed,
        config,
        parameters,
        targets,
        max_evaluations,
        relative_step,
        tolerance,
        source,
        origins,
        _target_tolerance(data.get("tolerance"), source),
    )


def _fit_box_config(config: PigConfig, parameters: tuple[FitParameter, ...], start: dict, source: str) -> PigConfig:
    """The configuration at the fit's start; the start and each bound of each parameter checked against the rules.

    A start or a bound that breaks a rule between keys (the discs off the body, an interference
    the rod cannot take) would fail the fit when the optimiser gets there: refused here, naming the
    calibration file and the fitted key.
    """
    checks = [("start", None, start)]
    checks += [
        (f"{label} {v:g}", p, {**start, **p.expand(v)})
        for p in parameters
        for label, v in (("min", p.minimum), ("max", p.maximum))
    ]
    for label, p, values in checks:
        try:
            config.replace(**values)
        except ConfigError as exc:
            if p is None:  # the start: blame the fitted key the rule named, if it is one
                p = next((q for q in parameters if exc.key in q.expand(q.start)), None)
            raise ConfigError(
                f"the fit's {label} breaks a rule: {str(exc).removeprefix('replace(): ')}",
                source=source,
                key=f"fit.{p.key}" if p is not None else "fit",
            ) from None
    return config.replace(**start)


def _check_targets(targets: tuple[Target, ...], parameters: tuple[FitParameter, ...], source: str) -> None:
    """What holds across the targets: one fitted, unique names, few parameters and a fixed case with runs."""
    if not any(t.weight > 0 for t in targets):
        raise ConfigError("at least one target needs a weight > 0 (and not held out)", source=source, key="targets")
    names = [t.name for t in targets]
    if len(set(names)) != len(names):
        raise ConfigError("target names must be unique", source=source, key="targets")
    if any(t.runs_case for t in targets) and len(parameters) > MAX_FIT_WITH_RUNS:
        raise ConfigError(
            f"{len(parameters)} parameters with peak or paper targets; fit at most {MAX_FIT_WITH_RUNS} "
            "(every point of the fit runs the targets' cases)",
            source=source,
            key="fit",
        )
    paper = next((t for t in targets if t.kind == "paper"), None)
    for p in parameters:
        moved = sorted(set(p.expand(p.start)) & set(PAPER_CASE_KEYS))
        if paper is not None and moved:
            raise ConfigError(
                f"fitting {moved[0]} moves the case of paper target {paper.name!r} off the paper's; "
                "fix it in the target's case",
                source=source,
                key=f"fit.{p.key}",
            )


def _target_tolerance(value: Any, source: str) -> float:
    """The top-level ``tolerance`` (relative, ``25 %`` or 0.25) counted as within tolerance [-]."""
    if value is None:
        return DEFAULT_TARGET_TOLERANCE
    from pig_exudyn.config.units import to_si

    tolerance = to_si(value, "", key="tolerance", source=source)
    if not 0.0 < tolerance <= 1.0:
        raise ConfigError(
            f"{value!r} is out of range; give a relative tolerance in (0, 100 %], e.g. 25 %",
            source=source,
            key="tolerance",
        )
    return tolerance


def _optimizer(value: Any, source: str) -> tuple[int, float, float]:
    """(max_evaluations, relative_step, tolerance) of the ``optimizer`` block, defaults filled in."""
    optimizer = mapping_value(value, "optimizer", source)
    extra = sorted(set(optimizer) - set(OPTIMIZER_KEYS))
    if extra:
        raise ConfigError(
            f"unknown optimizer key; allowed: {', '.join(OPTIMIZER_KEYS)}", source=source, key=f"optimizer.{extra[0]}"
        )
    max_evaluations = _number(
        optimizer.get("max_evaluations", 80), "optimizer.max_evaluations", source, minimum=1, integer=True
    )
    relative_step = _number(
        optimizer.get("relative_step", 0.01), "optimizer.relative_step", source, minimum=1e-6, maximum=0.5
    )
    tolerance = _number(optimizer.get("tolerance", 1e-6), "optimizer.tolerance", source, minimum=1e-15, maximum=0.1)
    return int(max_evaluations), relative_step, tolerance


def _list(value: Any, key: str, source: str) -> list:
    if not isinstance(value, list) or not value:
        raise ConfigError("must be a non-empty list", source=source, key=key)
    return value


def _number(
    value: Any,
    key: str,
    source: str,
    *,
    minimum: float | None = None,
    maximum: float | None = None,
    integer: bool = False,
) -> float:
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
    fit = mapping_value(fit, "fit", source)
    if not fit:
        raise ConfigError("name at least one parameter to fit", source=source, key="fit")
    return tuple(_fit_parameter(key, entry, fit, fixed, source) for key, entry in fit.items())


def _fit_parameter(key: str, entry: Any, fit: Mapping[str, Any], fixed: Mapping[str, Any], source: str) -> FitParameter:
    where = f"fit.{key}"
    spec = PARAMETER_SPECS.get(key)
    if spec is None or spec.kind != "quantity":
        raise ConfigError("not a fittable quantity key (dotted key of a physical quantity)", source=source, key=where)
    if key in fixed:
        raise ConfigError("is both fixed (set) and fitted", source=source, key=where)
    entry = mapping_value(entry, where, source)
    missing = [k for k in FIT_KEYS if k not in entry]
    extra = sorted(set(entry) - set(FIT_KEYS) - set(FIT_OPTIONAL_KEYS))
    if missing or extra:
        raise ConfigError(f"needs {', '.join(FIT_KEYS)} (and optionally link)", source=source, key=where)
    start, low, high = (convert_value(key, entry[k], source=source) for k in FIT_KEYS)
    if not 0.0 < low < high:
        raise ConfigError(
            f"bounds must satisfy 0 < min < max (fitted in log space), got {low:g}, {high:g}", source=source, key=where
        )
    if not low <= start <= high:
        raise ConfigError(f"start {start:g} lies outside [{low:g}, {high:g}]", source=source, key=where)
    links = []
    for other, factor in mapping_value(entry.get("link"), f"{where}.link", source).items():
        other_spec = PARAMETER_SPECS.get(other)
        if other_spec is None or other_spec.kind != "quantity" or other_spec.unit != spec.unit:
            raise ConfigError(
                f"a linked key must be a quantity in {spec.unit}", source=source, key=f"{where}.link.{other}"
            )
        if other in fit or other in fixed:
            raise ConfigError("is linked and also fitted or fixed", source=source, key=f"{where}.link.{other}")
        links.append((other, _number(factor, f"{where}.link.{other}", source)))
    return FitParameter(key, start, low, high, spec.unit, tuple(links))


@dataclass(frozen=True)
class _TargetContext:
    """What every target of one file is read against."""

    base: ParameterSet
    fixed: Mapping[str, Any]
    source: str
    metric_units: Mapping[str, str]
    paper_values: Mapping[str, QuotedValue]


@dataclass(frozen=True)
class _Common:
    """The keys every kind of target shares."""

    name: str
    weight: float
    note: str
    held_out: bool


def _target(i: int, entry: Any, context: _TargetContext) -> Target:
    where, source = f"targets[{i}]", context.source
    entry = mapping_value(entry, where, source)
    extra = sorted(set(entry) - set(TARGET_KEYS))
    if extra:
        raise ConfigError(
            f"unknown target key; allowed: {', '.join(TARGET_KEYS)}", source=source, key=f"{where}.{extra[0]}"
        )
    if sum(k in entry for k in ("frequency", "metric", "paper")) != 1:
        raise ConfigError(
            "give one of frequency (with modes), metric (with value) or paper (an id of the paper's values)",
            source=source,
            key=where,
        )
    if "paper" not in entry:
        refused = next((k for k in ("part", "reading") if k in entry), None)
        if refused is not None:
            raise ConfigError("applies to paper targets only", source=source, key=f"{where}.{refused}")
    held_out = entry.get("held_out", False)
    if not isinstance(held_out, bool):
        raise ConfigError(f"{held_out!r} must be true or false", source=source, key=f"{where}.held_out")
    weight = _number(entry.get("weight", 1.0), f"{where}.weight", source, minimum=0.0)
    default_name = str(entry["paper"]) if "paper" in entry else f"target{i}"
    common = _Common(
        str(entry.get("name", default_name)), 0.0 if held_out else weight, str(entry.get("note", "")), held_out
    )
    if "frequency" in entry:
        return _frequency_target(where, entry, common, source)
    if "metric" in entry:
        return _metric_target(where, entry, common, context)
    return _paper_target(where, entry, common, context)


def _frequency_target(where: str, entry: Mapping[str, Any], common: _Common, source: str) -> Target:
    value = convert_frequency(entry["frequency"], f"{where}.frequency", source)
    kinds = entry.get("modes", ["elastic"])
    kinds = [kinds] if isinstance(kinds, str) else kinds
    if not isinstance(kinds, list) or not kinds or any(k not in MODE_KINDS for k in kinds):
        raise ConfigError(
            f"{kinds!r}: modes must list kinds from {', '.join(MODE_KINDS)}", source=source, key=f"{where}.modes"
        )
    rank = _number(entry.get("rank", 1), f"{where}.rank", source, minimum=1, integer=True)
    return Target(
        common.name,
        value,
        common.weight,
        str(entry.get("source", "")),
        common.note,
        modes=tuple(kinds),
        rank=int(rank),
        held_out=common.held_out,
    )


def _metric_target(where: str, entry: Mapping[str, Any], common: _Common, context: _TargetContext) -> Target:
    source, metric_units = context.source, context.metric_units
    metric = entry["metric"]
    if metric not in metric_units:
        raise ConfigError(
            f"{metric!r} is not a peak metric; choose one of {', '.join(metric_units)}",
            source=source,
            key=f"{where}.metric",
        )
    value = _number(entry.get("value"), f"{where}.value", source)
    if value <= 0:
        raise ConfigError(f"{value!r} must be positive (relative residuals)", source=source, key=f"{where}.value")
    case, config = _case(where, entry, context)
    return Target(
        common.name,
        value,
        common.weight,
        str(entry.get("source", "")),
        common.note,
        metric=metric,
        case=tuple(case.items()),
        case_config=config,
        unit=metric_units[metric],
        held_out=common.held_out,
    )


def _paper_target(where: str, entry: Mapping[str, Any], common: _Common, context: _TargetContext) -> Target:
    source = context.source
    refused = next((k for k in PAPER_REFUSED_KEYS if k in entry), None)
    if refused is not None:
        raise ConfigError(
            "a paper target takes value, unit and source from its paper value", source=source, key=f"{where}.{refused}"
        )
    pv = paper_value(entry["paper"], context.paper_values, f"{where}.paper", source)
    part = paper_part(entry.get("part"), pv, f"{where}.part", source)
    reading = entry.get("reading", "step")
    if reading not in READINGS:
        raise ConfigError(
            f"{reading!r} is not a reading; choose one of {', '.join(READINGS)}", source=source, key=f"{where}.reading"
        )
    value, unit = (pv.value, pv.unit) if part == "value" else (pv.frequency_hz, "Hz")
    if not value:
        raise ConfigError(
            f"paper value {pv.id} is {value!r}: no relative residual", source=source, key=f"{where}.paper"
        )
    case, config = _case(where, entry, context)
    check_paper_case(pv, config, f"{where}.case", source)
    return Target(
        common.name,
        float(value),
        common.weight,
        pv.where,
        common.note or pv.note,
        case=tuple(case.items()),
        case_config=config,
        unit=unit,
        paper=pv.id,
        paper_value=pv,
        part=part,
        reading=reading,
        held_out=common.held_out,
    )


def _case(where: str, entry: Mapping[str, Any], context: _TargetContext) -> tuple[dict[str, Any], PigConfig]:
    """A run target's raw case overrides and its resolved configuration (base, fixed, case)."""
    case = mapping_value(entry.get("case"), f"{where}.case", context.source)
    return case, resolve_config(context.base, context.fixed, case, sources=(context.source, context.source))


def convert_frequency(value: Any, key: str, source: str) -> float:
    """A frequency given with a unit ('38.55 Hz') or as a bare number of Hz, in Hz."""
    from pig_exudyn.config.units import to_si

    if isinstance(value, (int, float)) and not isinstance(value, bool):
        value = f"{value} Hz"
    hz = to_si(value, "Hz", key=key, source=source)
    if hz <= 0:
        raise ConfigError(f"{value!r} must be positive", source=source, key=key)
    return hz
