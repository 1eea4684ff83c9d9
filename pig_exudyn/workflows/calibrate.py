"""Calibration of unstated parameters to the paper's numbers, and a new named parameter set.

A calibration file (:mod:`pig_exudyn.config.calibration_spec`, validated by
:mod:`pig_exudyn.config.calibration_parsing`) names a base parameter set, fixed overrides, a small set
of parameters to fit (each with a start value and physical bounds) and targets (modal frequencies,
peaks of simulated passages, numbers the paper quotes for its cases).

Method: ``scipy.optimize.least_squares`` (trust-region reflective, bounds) on the logarithms of
the fitted parameters, residuals ``w_k (model_k - target_k) / target_k`` (by magnitude for a value
quoted with a negative sign, a minimum). The Jacobian is taken by
forward differences of ``relative_step`` in each log-parameter, the perturbed points evaluated in
parallel on the study runner's executor (:mod:`pig_exudyn.workflows.executor`), **one model
evaluation per fresh process**, so no Exudyn state is shared between evaluations and a crashed
evaluation is an error of that point, not a broken pool. A frequency evaluation is a static solve and a dense
eigen-solution (:func:`pig_exudyn.workflows.modes.compute_modes`, no time integration); a peak target runs
the case (:func:`pig_exudyn.simulate.run.run_case`) and costs a full time integration; a paper target
analyses that run as a study report does (:func:`pig_exudyn.analysis.case_analysis.analyse_case`,
:func:`pig_exudyn.analysis.paper_values.compare_with_paper`) and reads its number at step resolution,
point-sampled at the paper's output rate or filtered. Targets sharing a case share its run. Held-out
targets and weight-0 peak/paper targets are not needed by the fit: they are evaluated at the start
point and at the optimum only.

Outputs: the new parameter set - the base set's values and sources, with each fitted value and its
source ("calibrated to ..., residual ...") and a ``calibration`` block (residual per target,
sensitivity of each target to each parameter as ``d ln(model) / d ln(parameter)`` at the optimum) -
and a report folder (``calibration.json``, ``calibration.md``, ``calibration.html``: residual per
target with its role, the held-out targets in a section of their own). The set is written to a user folder
on the parameter-set search path, ``./parameters/`` by default
(:func:`pig_exudyn.config.parameter_sets.user_folder`), never into the installed package.

What a calibration writes: :mod:`pig_exudyn.workflows.calibration_output`.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.analysis.metrics import PEAK_METRICS
from pig_exudyn.analysis.modal import ModeSelector
from pig_exudyn.analysis.paper_values import PaperComparison, load_paper_values
from pig_exudyn.config import calibration_parsing
from pig_exudyn.config.calibration_spec import CalibrationSpec, Target
from pig_exudyn.config.records import PigConfig
from pig_exudyn.errors import SimulationError
from pig_exudyn.workflows.executor import make_executor

log = logging.getLogger("pig_exudyn")

#: summary peaks (analysis.metrics.PEAK_METRICS) a peak target may use, with their units
METRICS = {m.key: m.plain_unit for m in PEAK_METRICS}


def load_calibration(path: str | Path) -> CalibrationSpec:
    """Read and validate a calibration file, its peak targets checked against :data:`METRICS`.

    Its paper targets are checked against the paper values
    (:func:`pig_exudyn.analysis.paper_values.load_paper_values`). See
    :func:`pig_exudyn.config.calibration_parsing.load_calibration`.

    Parameters
    ----------
    path : str or Path
        The calibration file.

    Returns
    -------
    CalibrationSpec
        The validated calibration.

    Raises
    ------
    ConfigError
        Missing file, YAML error, unknown key, bad value or bound: the message names file and key.
    """
    return calibration_parsing.load_calibration(path, METRICS, {v.id: v for v in load_paper_values()})


@dataclass
class CalibrationResult:
    """What a calibration found (SI values; target values in their own units)."""

    spec: CalibrationSpec
    values: dict[str, float]  #: fitted SI value per key
    start_model: list[float]  #: model value per target at the start
    final_model: list[float]  #: model value per target at the optimum
    sensitivity: list[list[float]]  #: [target][parameter] d ln(model) / d ln(parameter)
    evaluations: int
    wall_time_s: float
    status: str
    cost: float
    history: list[dict[str, Any]] = field(default_factory=list)

    def residuals(self, model: list[float] | None = None) -> list[float]:
        """Relative residual (model - target) / target per target [-], unweighted (:meth:`Target.residual`)."""
        model = self.final_model if model is None else model
        return [t.residual(m) for m, t in zip(model, self.spec.targets)]

    def weighted_rms(self) -> float:
        """Root mean square of the weighted relative residuals over the fitted targets [-]."""
        fitted = [(t.weight * r) ** 2 for t, r in zip(self.spec.targets, self.residuals()) if t.weight > 0]
        return math.sqrt(sum(fitted) / len(fitted)) if fitted else 0.0


# ---------------------------------------------------------------------------------------------
# Evaluation (one model per process)
# ---------------------------------------------------------------------------------------------


def evaluate_point(config: PigConfig, values: dict[str, float], targets: tuple[Target, ...]) -> dict[str, Any]:
    """Model value of every target at the fitted ``values`` (SI); runs in a worker process.

    Targets sharing a case share one run of it. Returns ``{"model": [...], "frequencies_hz": [...],
    "kinds": [...]}``; a failed evaluation returns ``{"error": message}``.
    """
    from pig_exudyn.errors import PigError

    try:
        frequencies, kinds = [], []
        modal = None
        if any(t.kind == "frequency" for t in targets):
            from pig_exudyn.workflows.modes import compute_modes

            modal = compute_modes(config.replace(**values), "calibration", sliding=False, compare_exudyn=False)
            frequencies = modal.frequencies_hz[:24]
            kinds = [m.label for m in modal.modes[:24]]
        runs: dict[PigConfig, CaseRun] = {}  # by resolved case: overrides spelled differently share a run
        model: list[float] = []
        for target in targets:
            if target.kind == "frequency":
                mode = ModeSelector(target.modes, target.rank).select(modal.modes)
                model.append(mode.frequency_hz if mode is not None else math.nan)
                continue
            if target.case_config not in runs:
                runs[target.case_config] = CaseRun.solve(target, values)
            model.append(runs[target.case_config].model_value(target))
        return {"model": model, "frequencies_hz": frequencies, "kinds": kinds}
    except PigError as exc:
        return {"error": str(exc)}


class CaseRun:
    """One run of a target's case at one point: its summary entry, its series and, once needed, its analysis."""

    def __init__(self, entry: Any, series: Any):
        self.entry = entry  #: pig_exudyn.results.summary.CaseSummary with statistics and metrics
        self.series = series  #: pig_exudyn.results.timeseries.TimeSeries
        self._analysis = None

    @classmethod
    def solve(cls, target: Target, values: dict[str, float]) -> CaseRun:
        """Run ``target``'s case with the fitted ``values`` (SI) and summarise it as a study would."""
        from pig_exudyn.analysis.metrics import case_metrics
        from pig_exudyn.simulate.run import run_case
        from pig_exudyn.workflows.study import case_entry

        config = target.case_config.replace(**values)
        result = run_case(config, target.name)
        entry = replace(case_entry(target.name, config), statistics=result.statistics, metrics=case_metrics(result))
        return cls(entry, result.series)

    def analysis(self) -> Any:
        """The case's analysis with the report's default options (computed once, for its paper targets)."""
        from pig_exudyn.analysis.case_analysis import analyse_case, report_options

        if self._analysis is None:
            self._analysis = analyse_case(self.entry, self.series, report_options(None))
        return self._analysis

    def model_value(self, target: Target) -> float:
        """The model's value of a peak or paper target in the target's unit; NaN where the case has none."""
        if target.kind == "metric":
            return float(self.entry.metrics.peaks[target.metric])
        from pig_exudyn.analysis.case_analysis import report_options
        from pig_exudyn.analysis.paper_values import compare_with_paper

        return select_reading(compare_with_paper(self.analysis(), [target.paper_value], report_options(None)), target)


def select_reading(rows: list[PaperComparison], target: Target) -> float:
    """A paper target's model value among the comparison rows of its paper value.

    A spectral value has a frequency row (``... frequency``, in Hz) and a value row; ``target.part``
    picks one, ``target.reading`` the field (``step``, ``paper_rate`` or ``filtered``). NaN if no row fits.
    """
    wanted = target.part == "frequency"
    for row in rows:
        if row.value.id == target.paper and _is_frequency_row(row) == wanted:
            return float(getattr(row, target.reading))
    return math.nan


def _is_frequency_row(row: PaperComparison) -> bool:
    """Whether a comparison row is a frequency (a fundamental, a spectral peak's frequency), not a value."""
    return row.what.endswith("frequency") and row.unit == "Hz"


#: The evaluator a :class:`Calibration` takes: model values of several points (SI values per key),
#: one array per point in the order of the targets given (default: every target of the spec).
#: It raises :class:`pig_exudyn.errors.SimulationError` when a point has no model value.
PointEvaluator = Callable[[list[dict[str, float]], tuple[Target, ...] | None], list[np.ndarray]]


class CaseEvaluator:
    """The default evaluator: runs the real cases of each point on the executor.

    ``jobs`` fresh processes at a time (one model evaluation each), or in this process (``jobs = 0``).
    """

    def __init__(self, spec: CalibrationSpec, jobs: int):
        self.spec = spec
        self.jobs = jobs
        self._executor = make_executor("local", jobs) if jobs >= 1 else make_executor("inline")

    def close(self) -> None:
        """Stop the executor's processes."""
        self._executor.shutdown(cancel=True)

    def __call__(self, points: list[dict[str, float]], targets: tuple[Target, ...] | None = None) -> list[np.ndarray]:
        """Model values (one array per point, in the order of ``targets``, default all) of several points.

        Raises
        ------
        SimulationError
            An evaluation failed, or a target has no model value (e.g. no mode of its kinds).
        """
        base, targets = self.spec.config, self.spec.targets if targets is None else targets
        futures = [self._executor.submit(evaluate_point, base, p, targets) for p in points]
        results = []
        for future in futures:
            try:
                results.append(future.result())
            except Exception as exc:  # the evaluation's process died, or an unexpected error in it
                results.append({"error": f"{type(exc).__name__}: {exc}"})
        return [_model_values(point, result, targets) for point, result in zip(points, results)]


def _model_values(point: dict[str, float], result: dict[str, Any], targets: tuple[Target, ...]) -> np.ndarray:
    """The model values of one :func:`evaluate_point` result; a failed or incomplete one raises."""
    if "error" in result:
        raise SimulationError(f"model evaluation at {point} failed: {result['error']}")
    model = np.asarray(result["model"], dtype=float)
    if not np.all(np.isfinite(model)):
        missing = [t.name for t, m in zip(targets, model) if not math.isfinite(m)]
        raise SimulationError(
            f"no model value for target(s) {', '.join(missing)} at {point} "
            f"(modes: {', '.join(result.get('kinds', [])[:12])})"
        )
    return model


# ---------------------------------------------------------------------------------------------
# The fit
# ---------------------------------------------------------------------------------------------


class Calibration:
    """Least-squares fit of ``spec.parameters`` to ``spec.targets`` with a given evaluator.

    The fit works on ``z = ln(p / p_start)`` (bounds from the parameters' physical bounds), with
    residuals ``w (model - target) / target`` and a forward-difference Jacobian whose points are
    evaluated together (in parallel, with :class:`CaseEvaluator`). Every point is evaluated once:
    its model values are cached by ``z`` rounded to 14 decimals.

    Parameters
    ----------
    spec : CalibrationSpec
        The validated calibration.
    evaluate : PointEvaluator
        Model values of several points (:class:`CaseEvaluator` runs the real cases).
    progress : callable, optional
        Called with a one-line status after every Jacobian.
    """

    def __init__(self, spec: CalibrationSpec, evaluate: PointEvaluator, progress: Callable[[str], None] | None = None):
        self.spec, self.evaluate, self.progress = spec, evaluate, progress
        self.params = spec.parameters
        self.every = [i for i, t in enumerate(spec.targets) if t.at_every_point]
        self.ends = [i for i, t in enumerate(spec.targets) if not t.at_every_point]
        self.fitted = tuple(spec.targets[i] for i in self.every)
        self.start = np.array([p.start for p in self.params])
        self.lower = np.log(np.array([p.minimum for p in self.params]) / self.start)
        self.upper = np.log(np.array([p.maximum for p in self.params]) / self.start)
        self.magnitude = np.array([t.by_magnitude for t in self.fitted])
        self.targets = np.array([abs(t.value) if t.by_magnitude else t.value for t in self.fitted])
        self.weights = np.array([t.weight for t in self.fitted])
        self.count = 0  #: points evaluated
        self.history: list[dict[str, Any]] = []  #: every point evaluated, with its targets and model values
        self._cache: dict[tuple, np.ndarray] = {}
        self._last_jacobian: dict[str, np.ndarray] = {}

    # ------------------------------------------------------------ points and their model values

    def point(self, z: np.ndarray) -> dict[str, float]:
        """The SI value of every fitted (and linked) key at ``z`` = ln(p / p_start)."""
        return {k: float(v) for p, x in zip(self.params, self.start * np.exp(z)) for k, v in p.expand(float(x)).items()}

    def compared(self, model: np.ndarray) -> np.ndarray:
        """Model values as the targets compare them: a negative target by magnitude."""
        return np.where(self.magnitude, np.abs(model), model)

    def evaluated(self, points: list[dict[str, float]], targets: tuple[Target, ...] | None = None) -> list[np.ndarray]:
        """The evaluator's model values of ``points``, counted and kept in the history."""
        targets = self.spec.targets if targets is None else targets
        values = self.evaluate(points, targets)
        for point, model in zip(points, values):
            self.count += 1
            self.history.append({"values": dict(point), "targets": [t.name for t in targets], "model": model.tolist()})
        return values

    @staticmethod
    def _key(z: np.ndarray) -> tuple:
        return tuple(np.round(z, 14))

    def model_at(self, zs: list[np.ndarray]) -> list[np.ndarray]:
        """Model values of the fitted targets at each ``z``; only points not seen before are evaluated."""
        keys = [self._key(z) for z in zs]
        unique = list(dict((k, z) for k, z in zip(keys, zs) if k not in self._cache).items())
        for (k, _), values in zip(unique, self.evaluated([self.point(z) for _, z in unique], self.fitted)):
            self._cache[k] = values
        return [self._cache[k] for k in keys]

    # ------------------------------------------------------------ what least_squares calls

    def residual(self, z: np.ndarray) -> np.ndarray:
        """Weighted relative residuals of the fitted targets at ``z`` [-]."""
        return self.weights * (self.compared(self.model_at([z])[0]) - self.targets) / self.targets

    def jacobian(self, z: np.ndarray) -> np.ndarray:
        """d residual / d z by forward differences of ``spec.relative_step`` (backward at an upper bound)."""
        h = self.spec.relative_step
        steps = [h if z[j] + h <= self.upper[j] else -h for j in range(len(self.params))]
        shifted = []
        for j, step in enumerate(steps):
            zj = z.copy()
            zj[j] += step
            shifted.append(zj)
        base, *others = (self.compared(m) for m in self.model_at([z] + shifted))
        d_model = np.column_stack([(m - base) / s for m, s in zip(others, steps)])  # d model / d ln p
        self._last_jacobian.update(z=z.copy(), model=base, d_model=d_model)
        self._report(z, base)
        return (self.weights / self.targets)[:, None] * d_model

    def _report(self, z: np.ndarray, model: np.ndarray) -> None:
        if self.progress is None:
            return
        rms = float(np.sqrt(np.mean(((model - self.targets) / self.targets)[self.weights > 0] ** 2)))
        self.progress(
            f"evaluations {self.count}: rms relative residual {100 * rms:.2f} %, "
            + ", ".join(f"{p.key}={v:.4g}" for p, v in zip(self.params, self.start * np.exp(z)))
        )

    # ------------------------------------------------------------ the fit

    def run(self) -> CalibrationResult:
        """Fit, then evaluate every target at the optimum; the sensitivities from the last Jacobian.

        Raises
        ------
        SimulationError
            A model evaluation failed or a target has no model value.
        """
        from scipy.optimize import least_squares

        started = time.perf_counter()
        z0 = np.zeros(len(self.params))
        start_model = self.evaluated([self.point(z0)])[0]  # every target once: a missing value shows before the fit
        self._cache[self._key(z0)] = start_model[self.every]
        spec = self.spec
        solution = least_squares(
            self.residual,
            z0,
            jac=self.jacobian,
            bounds=(self.lower, self.upper),
            method="trf",
            x_scale=1.0,
            max_nfev=spec.max_evaluations,
            xtol=spec.tolerance,
            ftol=spec.tolerance,
            gtol=spec.tolerance,
        )
        z = solution.x
        final_model = self._final_model(z)
        return CalibrationResult(
            spec,
            self.point(z),
            start_model.tolist(),
            final_model.tolist(),
            self._sensitivity(z).tolist(),
            self.count,
            time.perf_counter() - started,
            f"{solution.status}: {solution.message}",
            float(solution.cost),
            self.history,
        )

    def _final_model(self, z: np.ndarray) -> np.ndarray:
        """Every target's model value at the optimum (the ones the fit did not need evaluated now)."""
        final_model = np.empty(len(self.spec.targets))
        final_model[self.every] = self.model_at([z])[0]
        if self.ends:
            final_model[self.ends] = self.evaluated([self.point(z)], tuple(self.spec.targets[i] for i in self.ends))[0]
        return final_model

    def _sensitivity(self, z: np.ndarray) -> np.ndarray:
        """d ln(model) / d ln(parameter) per target at ``z`` (NaN for the targets the fit did not need)."""
        if "z" not in self._last_jacobian or not np.allclose(self._last_jacobian["z"], z):
            self.jacobian(z)
        sensitivity = np.full((len(self.spec.targets), len(self.params)), np.nan)
        sensitivity[self.every] = self._last_jacobian["d_model"] / self._last_jacobian["model"][:, None]
        return sensitivity


def calibrate(spec: CalibrationSpec, jobs: int = 1, progress: Callable[[str], None] | None = None) -> CalibrationResult:
    """Fit ``spec.parameters`` to ``spec.targets`` by least squares on the real cases (see the module docstring).

    The targets the fit needs (:attr:`Target.at_every_point`) are evaluated at every point; the
    others - held out, or weight-0 peak/paper targets - at the start point and at the optimum only,
    with no sensitivity (NaN). The fit itself is :class:`Calibration` with a :class:`CaseEvaluator`.

    Parameters
    ----------
    spec : CalibrationSpec
        The validated calibration.
    jobs : int
        Worker processes (one model evaluation each); 0 evaluates in this process.
    progress : callable, optional
        Called with a one-line status after every Jacobian.

    Returns
    -------
    CalibrationResult
        The fitted SI value per key (``values``), the model's value per target at the start and at
        the optimum, the sensitivities d ln(model) / d ln(parameter) [-] and the optimizer's status;
        ``residuals()`` gives the relative residual per target [-].

    Raises
    ------
    SimulationError
        A model evaluation failed or a target has no matching mode.
    """
    evaluator = CaseEvaluator(spec, jobs)
    try:
        return Calibration(spec, evaluator, progress).run()
    finally:
        evaluator.close()
