"""Calibration of unstated parameters to the paper's numbers, and a new named parameter set.

A calibration file names a base parameter set, fixed overrides, a small set of parameters to fit
(each with a start value and physical bounds) and targets:

```yaml
name: paper_table2             # the parameter set written (pig_exudyn/parameters/paper_table2.yaml)
description: ...
parameters: paper              # base parameter set
set: {body.com_offset: 0 mm}   # fixed overrides, dotted keys with units
fit:
  disc.rod_mass: {start: 5 g, min: 0.5 g, max: 20 g}
  contact.stiffness: {start: 1e5 N/m, min: 1e4 N/m, max: 1e7 N/m}
  disc.front_position: {start: 80 mm, min: 60 mm, max: 99 mm, link: {disc.rear_position: -1}}  # mirrored
targets:
  # a modal frequency: the rank-th lowest mode of the listed kinds (pig_exudyn.workflows.modes.ModeSelector)
  - {name: table2_4, frequency: 38.55 Hz, modes: [heave, lateral], rank: 1, source: "Table 2"}
  # a peak of a simulated passage (pig_exudyn.analysis.metrics.case_metrics), in the metric's own unit
  - {name: axial_peak, metric: peak_axial_acc_com_g, value: 9.09, case: {drive.velocity: 1.5 m/s}, weight: 0.5}
optimizer: {max_evaluations: 80, relative_step: 0.01, tolerance: 1e-6}
```

Method: ``scipy.optimize.least_squares`` (trust-region reflective, bounds) on the logarithms of
the fitted parameters, residuals ``w_k (model_k - target_k) / target_k``. The Jacobian is taken by
forward differences of ``relative_step`` in each log-parameter, the perturbed points evaluated in
parallel, **one model evaluation per worker process** (spawned fresh, like the study runner), so no
Exudyn state is shared between evaluations. A frequency evaluation is a static solve and a dense
eigen-solution (:func:`pig_exudyn.workflows.modes.compute_modes`, no time integration); a peak target runs
the case (:func:`pig_exudyn.simulate.run.run_case`) and costs a full time integration.

Outputs: the new parameter set - the base set's values and sources, with each fitted value and its
source ("calibrated to ..., residual ...") and a ``calibration`` block (residual per target,
sensitivity of each target to each parameter as ``d ln(model) / d ln(parameter)`` at the optimum) -
and a report folder (``calibration.json``, ``calibration.md``).
"""
from __future__ import annotations

import concurrent.futures as cf
import logging
import math
import multiprocessing as mp
import shutil
import time
from dataclasses import asdict, dataclass, field
from datetime import datetime, timezone
from importlib import resources
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np
import yaml

from pig_exudyn.config.parameter_sets import ParameterSet, load_parameter_set
from pig_exudyn.config.specs import PARAMETER_SPECS, PigConfig, convert_value, resolve_config
from pig_exudyn.errors import ConfigError, SimulationError
from pig_exudyn.results.files import refuse_existing_folder
from pig_exudyn.workflows.modes import DISC_KINDS, ModeSelector

log = logging.getLogger("pig_exudyn")

CALIBRATION_KEYS = ("name", "description", "parameters", "set", "fit", "targets", "optimizer")
FIT_KEYS = ("start", "min", "max")
FIT_OPTIONAL_KEYS = ("link",)
TARGET_KEYS = ("name", "frequency", "modes", "rank", "metric", "value", "case", "weight", "source", "note")
OPTIMIZER_KEYS = ("max_evaluations", "relative_step", "tolerance")
#: classification kinds a frequency target may select (see pig_exudyn.workflows.modes)
MODE_KINDS = ("elastic", "rigid", "disc", "rigid axial", "rigid roll", "axial", "lateral", "heave", "roll", "pitch",
              "yaw", *DISC_KINDS)
#: case_metrics keys a peak target may use, with their units
METRICS = {"peak_axial_acc_com_g": "g", "peak_vertical_acc_com_g": "g", "peak_pitch_acc_com_deg_s2": "deg/s^2",
           "peak_axial_acc_front_g": "g", "peak_vertical_acc_front_g": "g"}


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


@dataclass(frozen=True)
class Target:
    """A calibration target: a modal frequency [Hz] or a peak metric (in the metric's unit)."""

    name: str
    value: float
    weight: float
    source: str
    note: str = ""
    selector: ModeSelector | None = None      #: frequency targets
    metric: str | None = None                 #: peak targets
    case: tuple[tuple[str, Any], ...] = ()    #: raw overrides of a peak target's case
    case_config: PigConfig | None = None      #: its resolved configuration (before the fitted values)

    @property
    def kind(self) -> str:
        return "frequency" if self.selector is not None else "metric"

    @property
    def unit(self) -> str:
        return "Hz" if self.selector is not None else METRICS[self.metric]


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


@dataclass
class CalibrationResult:
    """What a calibration found (SI values; target values in their own units)."""

    spec: CalibrationSpec
    values: dict[str, float]                  #: fitted SI value per key
    start_model: list[float]                  #: model value per target at the start
    final_model: list[float]                  #: model value per target at the optimum
    sensitivity: list[list[float]]            #: [target][parameter] d ln(model) / d ln(parameter)
    evaluations: int
    wall_time_s: float
    status: str
    cost: float
    history: list[dict[str, Any]] = field(default_factory=list)

    def residuals(self, model: list[float] | None = None) -> list[float]:
        """Relative residual (model - target) / target per target [-], unweighted."""
        model = self.final_model if model is None else model
        return [(m - t.value) / t.value for m, t in zip(model, self.spec.targets)]

    def weighted_rms(self) -> float:
        """Root mean square of the weighted relative residuals over the fitted targets [-]."""
        fitted = [(t.weight * r) ** 2 for t, r in zip(self.spec.targets, self.residuals()) if t.weight > 0]
        return math.sqrt(sum(fitted) / len(fitted)) if fitted else 0.0


# ---------------------------------------------------------------------------------------------
# Loading
# ---------------------------------------------------------------------------------------------


def load_calibration(path: str | Path) -> CalibrationSpec:
    """Read and validate a calibration file.

    Raises
    ------
    ConfigError
        Missing file, YAML error, unknown key, bad value or bound: the message names file and key.
    """
    source = str(path)
    data = _read_yaml(Path(path))
    unknown = sorted(map(str, set(data) - set(CALIBRATION_KEYS)))
    if unknown:
        raise ConfigError(f"unknown calibration key; allowed: {', '.join(CALIBRATION_KEYS)}", source=source, key=unknown[0])
    name = data.get("name")
    if not isinstance(name, str) or not name.replace("_", "").replace("-", "").isalnum():
        raise ConfigError(f"{name!r} must be a parameter-set name (letters, digits, _ -)", source=source, key="name")
    base_name = data.get("parameters", "paper")
    if not isinstance(base_name, str):
        raise ConfigError(f"{base_name!r} must name a parameter set", source=source, key="parameters")
    try:
        base = load_parameter_set(base_name)
    except ConfigError as exc:
        raise ConfigError(str(exc).split(": ", 1)[-1], source=source, key="parameters") from None
    if name == base.name:
        raise ConfigError(f"{name!r} would overwrite the base parameter set; choose a new name", source=source, key="name")
    fixed = _mapping(data.get("set"), "set", source)
    parameters = _fit_parameters(data.get("fit"), fixed, source)
    start = {k: v for p in parameters for k, v in p.expand(p.start).items()}
    config = resolve_config(base, fixed, sources=(source,)).replace(**start)
    targets = tuple(_target(i, entry, base, fixed, source) for i, entry in enumerate(_list(data.get("targets"), "targets", source)))
    if not any(t.weight > 0 for t in targets):
        raise ConfigError("at least one target needs a weight > 0", source=source, key="targets")
    names = [t.name for t in targets]
    if len(set(names)) != len(names):
        raise ConfigError("target names must be unique", source=source, key="targets")
    optimizer = _mapping(data.get("optimizer"), "optimizer", source)
    extra = sorted(set(optimizer) - set(OPTIMIZER_KEYS))
    if extra:
        raise ConfigError(f"unknown optimizer key; allowed: {', '.join(OPTIMIZER_KEYS)}", source=source, key=f"optimizer.{extra[0]}")
    max_evaluations = _number(optimizer.get("max_evaluations", 80), "optimizer.max_evaluations", source, minimum=1, integer=True)
    relative_step = _number(optimizer.get("relative_step", 0.01), "optimizer.relative_step", source, minimum=1e-6, maximum=0.5)
    tolerance = _number(optimizer.get("tolerance", 1e-6), "optimizer.tolerance", source, minimum=1e-15, maximum=0.1)
    return CalibrationSpec(name, str(data.get("description", "")), base, fixed, config, parameters, targets,
                           int(max_evaluations), relative_step, tolerance, source)


def _read_yaml(path: Path) -> dict:
    if not path.is_file():
        raise ConfigError("calibration file not found", source=str(path))
    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"cannot read the calibration file ({exc})", source=str(path)) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = " ".join(str(getattr(exc, "problem", None) or exc).split())
        raise ConfigError(f"YAML syntax error{where}: {problem}", source=str(path)) from None
    if not isinstance(data, dict):
        raise ConfigError("a calibration file must be a mapping (name, parameters, fit, targets, ...)", source=str(path))
    return data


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
    out = []
    for key, entry in fit.items():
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
                raise ConfigError(f"a linked key must be a quantity in {spec.unit}", source=source, key=f"{where}.link.{other}")
            if other in fit or other in fixed:
                raise ConfigError("is linked and also fitted or fixed", source=source, key=f"{where}.link.{other}")
            links.append((other, _number(factor, f"{where}.link.{other}", source)))
        out.append(FitParameter(key, start, low, high, spec.unit, tuple(links)))
    return tuple(out)


def _target(i: int, entry: Any, base: ParameterSet, fixed: Mapping[str, Any], source: str) -> Target:
    where = f"targets[{i}]"
    entry = _mapping(entry, where, source)
    extra = sorted(set(entry) - set(TARGET_KEYS))
    if extra:
        raise ConfigError(f"unknown target key; allowed: {', '.join(TARGET_KEYS)}", source=source, key=f"{where}.{extra[0]}")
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
            raise ConfigError(f"{kinds!r}: modes must list kinds from {', '.join(MODE_KINDS)}", source=source, key=f"{where}.modes")
        rank = _number(entry.get("rank", 1), f"{where}.rank", source, minimum=1, integer=True)
        return Target(name, value, weight, text, note, selector=ModeSelector(tuple(kinds), int(rank)))
    metric = entry["metric"]
    if metric not in METRICS:
        raise ConfigError(f"{metric!r} is not a peak metric; choose one of {', '.join(METRICS)}", source=source, key=f"{where}.metric")
    value = _number(entry.get("value"), f"{where}.value", source)
    if value <= 0:
        raise ConfigError(f"{value!r} must be positive (relative residuals)", source=source, key=f"{where}.value")
    case = _mapping(entry.get("case"), f"{where}.case", source)
    config = resolve_config(base, fixed, case, sources=(source, source))
    return Target(name, value, weight, text, note, metric=metric, case=tuple(case.items()), case_config=config)


def convert_frequency(value: Any, key: str, source: str) -> float:
    """A frequency given with a unit ('38.55 Hz') or as a bare number of Hz, in Hz."""
    from pig_exudyn.config.units import to_si

    if isinstance(value, (int, float)) and not isinstance(value, bool):
        value = f"{value} Hz"
    hz = to_si(value, "Hz", key=key, source=source)
    if hz <= 0:
        raise ConfigError(f"{value!r} must be positive", source=source, key=key)
    return hz


# ---------------------------------------------------------------------------------------------
# Evaluation (one model per process)
# ---------------------------------------------------------------------------------------------


def evaluate_point(config: PigConfig, values: dict[str, float], targets: tuple[Target, ...]) -> dict[str, Any]:
    """Model value of every target at the fitted ``values`` (SI); runs in a worker process.

    Returns ``{"model": [...], "frequencies_hz": [...], "kinds": [...]}``; a failed evaluation
    returns ``{"error": message}``.
    """
    from pig_exudyn.errors import PigError

    try:
        model: list[float] = []
        frequencies, kinds = [], []
        modal = None
        if any(t.selector is not None for t in targets):
            from pig_exudyn.workflows.modes import compute_modes

            modal = compute_modes(config.replace(**values), "calibration", sliding=False, compare_exudyn=False)
            frequencies = modal.frequencies_hz[:24]
            kinds = [m.label for m in modal.modes[:24]]
        metrics_cache: dict[tuple, dict] = {}
        for target in targets:
            if target.selector is not None:
                mode = target.selector.select(modal.modes)
                model.append(mode.frequency_hz if mode is not None else math.nan)
            else:
                if target.case not in metrics_cache:
                    from pig_exudyn.analysis.metrics import case_metrics
                    from pig_exudyn.simulate.run import run_case

                    metrics_cache[target.case] = case_metrics(run_case(target.case_config.replace(**values), target.name))
                model.append(float(metrics_cache[target.case][target.metric]))
        return {"model": model, "frequencies_hz": frequencies, "kinds": kinds}
    except PigError as exc:
        return {"error": str(exc)}


class Evaluator:
    """Evaluates points, in fresh worker processes (``jobs >= 1``) or in this process (``jobs = 0``)."""

    def __init__(self, spec: CalibrationSpec, jobs: int):
        self.spec = spec
        self.jobs = jobs
        self.count = 0
        self.history: list[dict[str, Any]] = []
        self._pool = None
        if jobs >= 1:
            self._pool = cf.ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("spawn"), max_tasks_per_child=1)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)

    def __call__(self, points: list[dict[str, float]]) -> list[np.ndarray]:
        """Model values (one array per point, in target order) of several parameter points."""
        base, targets = self.spec.config, self.spec.targets
        if self._pool is None:
            results = [evaluate_point(base, p, targets) for p in points]
        else:
            futures = [self._pool.submit(evaluate_point, base, p, targets) for p in points]
            results = []
            for future in futures:
                try:
                    results.append(future.result())
                except Exception as exc:  # the worker process died
                    results.append({"error": f"worker process failed: {type(exc).__name__}: {exc}"})
        out = []
        for point, result in zip(points, results):
            self.count += 1
            if "error" in result:
                raise SimulationError(f"model evaluation at {point} failed: {result['error']}")
            model = np.asarray(result["model"], dtype=float)
            if not np.all(np.isfinite(model)):
                missing = [t.name for t, m in zip(targets, model) if not math.isfinite(m)]
                raise SimulationError(f"no model value for target(s) {', '.join(missing)} at {point} "
                                      f"(modes: {', '.join(result.get('kinds', [])[:12])})")
            self.history.append({"values": dict(point), "model": model.tolist()})
            out.append(model)
        return out


# ---------------------------------------------------------------------------------------------
# The fit
# ---------------------------------------------------------------------------------------------


def calibrate(spec: CalibrationSpec, jobs: int = 1, progress: Callable[[str], None] | None = None) -> CalibrationResult:
    """Least-squares fit of ``spec.parameters`` to ``spec.targets`` (see the module docstring).

    Parameters
    ----------
    spec : CalibrationSpec
        The validated calibration.
    jobs : int
        Worker processes (one model evaluation each); 0 evaluates in this process.
    progress : callable, optional
        Called with a one-line status after every Jacobian.

    Raises
    ------
    SimulationError
        A model evaluation failed or a target has no matching mode.
    """
    from scipy.optimize import least_squares

    params = spec.parameters
    start = np.array([p.start for p in params])
    lower = np.log(np.array([p.minimum for p in params]) / start)
    upper = np.log(np.array([p.maximum for p in params]) / start)
    targets = np.array([t.value for t in spec.targets])
    weights = np.array([t.weight for t in spec.targets])
    h = spec.relative_step
    cache: dict[tuple, np.ndarray] = {}
    last_jacobian: dict[str, np.ndarray] = {}
    evaluator = Evaluator(spec, jobs)
    started = time.perf_counter()

    def point(z: np.ndarray) -> dict[str, float]:
        return {k: float(v) for p, x in zip(params, start * np.exp(z)) for k, v in p.expand(float(x)).items()}

    def model_at(zs: list[np.ndarray]) -> list[np.ndarray]:
        keys = [tuple(np.round(z, 14)) for z in zs]
        todo = [(k, z) for k, z in zip(keys, zs) if k not in cache]
        unique = list(dict((k, z) for k, z in todo).items())
        for (key, _), values in zip(unique, evaluator([point(z) for _, z in unique])):
            cache[key] = values
        return [cache[k] for k in keys]

    def residual(z: np.ndarray) -> np.ndarray:
        return weights * (model_at([z])[0] - targets) / targets

    def jacobian(z: np.ndarray) -> np.ndarray:
        steps = [h if z[j] + h <= upper[j] else -h for j in range(len(params))]
        shifted = []
        for j, step in enumerate(steps):
            zj = z.copy()
            zj[j] += step
            shifted.append(zj)
        base, *others = model_at([z] + shifted)
        d_model = np.column_stack([(m - base) / s for m, s in zip(others, steps)])  # d model / d ln p
        last_jacobian["z"], last_jacobian["model"], last_jacobian["d_model"] = z.copy(), base, d_model
        if progress is not None:
            rms = float(np.sqrt(np.mean(((base - targets) / targets)[weights > 0] ** 2)))
            progress(f"evaluations {evaluator.count}: rms relative residual {100 * rms:.2f} %, "
                     + ", ".join(f"{p.key}={v:.4g}" for p, v in zip(params, start * np.exp(z))))
        return (weights / targets)[:, None] * d_model

    try:
        start_model = model_at([np.zeros(len(params))])[0]
        solution = least_squares(residual, np.zeros(len(params)), jac=jacobian, bounds=(lower, upper), method="trf",
                                 x_scale=1.0, max_nfev=spec.max_evaluations, xtol=spec.tolerance, ftol=spec.tolerance,
                                 gtol=spec.tolerance)
        z = solution.x
        final_model = model_at([z])[0]
        if "z" not in last_jacobian or not np.allclose(last_jacobian["z"], z):
            jacobian(z)
        sensitivity = last_jacobian["d_model"] / last_jacobian["model"][:, None]  # d ln model / d ln p
    finally:
        evaluator.close()
    values = point(z)
    return CalibrationResult(spec, values, start_model.tolist(), final_model.tolist(), sensitivity.tolist(), evaluator.count,
                             time.perf_counter() - started, f"{solution.status}: {solution.message}", float(solution.cost),
                             evaluator.history)


# ---------------------------------------------------------------------------------------------
# Outputs
# ---------------------------------------------------------------------------------------------


def parameter_directory() -> Path:
    """The package's parameter-set folder (a set written there is loadable by name)."""
    return Path(str(resources.files("pig_exudyn.config") / "parameters"))


def _si_text(value: float, unit: str) -> str:
    return f"{value:.6g} {unit}".strip() if unit else f"{value:.6g}"


def fitted_source(result: CalibrationResult, key: str) -> str:
    """Source text of a fitted value: what it was fitted to, with the residuals."""
    spec = result.spec
    fitted = [t for t in spec.targets if t.weight > 0]
    parameter = next(p for p in spec.parameters if p.key == key)
    names = ", ".join(f"{t.name} {t.value:g} {t.unit}" for t in fitted)
    return (f"calibrated ({spec.source or spec.name}) to {names}; weighted rms relative residual "
            f"{100 * result.weighted_rms():.2f} %; bounds [{_si_text(parameter.minimum, parameter.unit)}, "
            f"{_si_text(parameter.maximum, parameter.unit)}], start {_si_text(parameter.start, parameter.unit)}")


def parameter_set_document(result: CalibrationResult) -> dict[str, Any]:
    """The new parameter set as a YAML document: ``base`` names the start set, ``parameters`` holds
    only what the calibration fixed or fitted (so the set follows later additions to its base)."""
    spec = result.spec
    sections: dict[str, dict[str, Any]] = {}

    def put(key: str, value: Any, source: str) -> None:
        section, name = key.split(".", 1)
        sections.setdefault(section, {})[name] = {"value": value, "source": source}

    for key, raw in spec.fixed.items():
        put(key, raw, f"fixed for the calibration ({spec.source or spec.name})")
    for parameter in spec.parameters:
        put(parameter.key, _si_text(result.values[parameter.key], parameter.unit), fitted_source(result, parameter.key))
        for other, factor in parameter.links:
            put(other, _si_text(result.values[other], parameter.unit), f"linked to the calibrated {parameter.key} (x {factor:g})")
    description = (spec.description.strip() or f"{spec.parameter_set.name} calibrated") + (
        f" Base set: {spec.parameter_set.name}; fitted: {', '.join(p.key for p in spec.parameters)}.")
    return {"name": spec.name, "description": description, "base": spec.parameter_set.name, "parameters": sections,
            "calibration": calibration_record(result, brief=True)}


def calibration_record(result: CalibrationResult, brief: bool = False) -> dict[str, Any]:
    """JSON/YAML record of a calibration: parameters, residual per target, sensitivities."""
    spec = result.spec
    residual_start, residual_final = result.residuals(result.start_model), result.residuals()
    record: dict[str, Any] = {
        "calibration_file": spec.source,
        "base_parameter_set": spec.parameter_set.name,
        "method": "scipy.optimize.least_squares (trf) on ln(parameter), residual weight*(model-target)/target",
        "status": result.status,
        "evaluations": result.evaluations,
        "wall_time_s": round(result.wall_time_s, 2),
        "weighted_rms_relative_residual": result.weighted_rms(),
        "parameters": [{"key": p.key, "unit": p.unit, "start": p.start, "min": p.minimum, "max": p.maximum,
                        "fitted": result.values[p.key], "links": {k: f for k, f in p.links} or None,
                        "at_bound": bool(math.isclose(result.values[p.key], p.minimum, rel_tol=1e-6)
                                         or math.isclose(result.values[p.key], p.maximum, rel_tol=1e-6))}
                       for p in spec.parameters],
        "targets": [{"name": t.name, "kind": t.kind, "target": t.value, "unit": t.unit, "weight": t.weight,
                     "source": t.source, "note": t.note,
                     "selector": ({"modes": list(t.selector.kinds), "rank": t.selector.rank} if t.selector else None),
                     "metric": t.metric, "case": dict(t.case) or None,
                     "model_start": m0, "model_fitted": m1, "residual_start": r0, "residual_fitted": r1}
                    for t, m0, m1, r0, r1 in zip(spec.targets, result.start_model, result.final_model, residual_start, residual_final)],
        "sensitivity": {"definition": "d ln(model value) / d ln(parameter) at the fitted point (forward differences)",
                        "parameters": [p.key for p in spec.parameters],
                        "rows": {t.name: [round(v, 6) for v in row] for t, row in zip(spec.targets, result.sensitivity)}},
    }
    if not brief:
        record["history"] = result.history
    return record


def markdown_report(result: CalibrationResult) -> str:
    """``calibration.md``: fitted parameters, residual per target, sensitivity table."""
    spec = result.spec
    lines = [f"# Calibration `{spec.name}`", "", f"Base set `{spec.parameter_set.name}`, file `{spec.source}`; "
             f"{result.evaluations} model evaluations, {result.wall_time_s:.1f} s; optimizer: {result.status}.", "",
             f"Weighted rms relative residual of the fitted targets: {100 * result.weighted_rms():.2f} %.", "",
             "| parameter | start | fitted | bounds |", "|---|---:|---:|---|"]
    for p in spec.parameters:
        lines.append(f"| `{p.key}` | {_si_text(p.start, p.unit)} | {_si_text(result.values[p.key], p.unit)} | "
                     f"[{_si_text(p.minimum, p.unit)}, {_si_text(p.maximum, p.unit)}] |")
    lines += ["", "| target | value | weight | model at start | residual | model fitted | residual | source |",
              "|---|---:|---:|---:|---:|---:|---:|---|"]
    for t, m0, m1, r0, r1 in zip(spec.targets, result.start_model, result.final_model, result.residuals(result.start_model),
                                 result.residuals()):
        lines.append(f"| {t.name} | {t.value:g} {t.unit} | {t.weight:g} | {m0:.4g} | {100 * r0:+.1f} % | {m1:.4g} | "
                     f"{100 * r1:+.1f} % | {t.source} |")
    lines += ["", "Sensitivity d ln(model) / d ln(parameter) at the fitted point:", "",
              "| target | " + " | ".join(f"`{p.key}`" for p in spec.parameters) + " |",
              "|---|" + "---:|" * len(spec.parameters)]
    for t, row in zip(spec.targets, result.sensitivity):
        lines.append(f"| {t.name} | " + " | ".join(f"{v:+.3f}" for v in row) + " |")
    return "\n".join(lines) + "\n"


def write_calibration(result: CalibrationResult, out_dir: Path, parameter_dir: Path | None = None, *,
                      force: bool = False) -> Path:
    """Write the report folder and the new parameter set; returns the parameter set's path.

    Raises
    ------
    ConfigError
        ``out_dir`` or the parameter set exists and ``force`` is False (nothing is written then).
    """
    from pig_exudyn.results.files import write_json_atomic, write_result_folder, write_text_atomic
    from pig_exudyn.workflows.study import versions

    out_dir = Path(out_dir)
    target = Path(parameter_dir or parameter_directory()) / f"{result.spec.name}.yaml"
    check_outputs(out_dir, target, force)
    document = parameter_set_document(result)
    text = ("# Named parameter set written by `pig-exudyn calibrate`; do not edit by hand - rerun the calibration.\n"
            + yaml.safe_dump(document, sort_keys=False, allow_unicode=True, width=120))
    record = {"name": result.spec.name, "versions": versions(),
              "created": datetime.now(timezone.utc).isoformat(timespec="seconds"), **calibration_record(result)}

    def write(staging: Path) -> None:
        if result.spec.source:
            shutil.copyfile(result.spec.source, staging / "calibration.yaml")
        write_json_atomic(staging / "calibration.json", record)
        write_text_atomic(staging / "calibration.md", markdown_report(result))
        write_text_atomic(staging / target.name, text)

    write_result_folder(out_dir, write)
    write_text_atomic(target, text)
    return target


def check_outputs(out_dir: Path, parameter_file: Path, force: bool) -> None:
    """Refuse existing outputs unless ``force`` (checked before any work is done)."""
    refuse_existing_folder(out_dir, force)
    if Path(parameter_file).exists() and not force:
        raise ConfigError(f"parameter set {parameter_file} exists; use --force to replace it", key="name")


def result_summary(result: CalibrationResult) -> dict[str, Any]:
    """Short dictionary (fitted values, residuals) for logs and tests."""
    return {"values": dict(result.values), "residuals": dict(zip([t.name for t in result.spec.targets], result.residuals())),
            "weighted_rms": result.weighted_rms(), "evaluations": result.evaluations, "status": result.status,
            "parameters": [asdict(p) for p in result.spec.parameters]}
