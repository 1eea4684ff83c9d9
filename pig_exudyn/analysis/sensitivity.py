"""Sensitivity indices of a sampled study (``design:``) from the metrics of its cases.

Which index a design allows:

* ``morris`` - elementary effects (SALib ``morris.analyze``): mu* (mean absolute effect), its 95 %
  confidence half-width, sigma (spread: interaction or non-linearity) and mu, per key. Effects are
  per whole range (the design's unit cube), in the metric's unit, so keys compare directly. Only
  complete trajectories count (a failed case drops its trajectory).
* ``saltelli`` - Sobol' indices (SALib ``sobol.analyze``, first and total order, with 95 %
  confidence half-widths). A failed case drops its group of k + 2 cases.
* ``latin_hypercube``, ``sobol`` - Spearman rank correlation of each key with the metric (a
  space-filling sample carries no variance decomposition; the rank correlation is a screening).

The design's points are drawn again from its record (same seed, same points): SALib finds a Morris
step by comparing points exactly, which values read back from files would spoil.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pig_exudyn.config.design import Design

METHOD_OF_DESIGN = {
    "morris": "Morris elementary effects",
    "saltelli": "Sobol' indices",
    "latin_hypercube": "Spearman rank correlation",
    "sobol": "Spearman rank correlation",
}
#: the index columns of each method, in order
INDEX_NAMES = {
    "morris": ("mu_star", "mu_star_conf", "sigma", "mu"),
    "saltelli": ("S1", "S1_conf", "ST", "ST_conf"),
    "latin_hypercube": ("rho", "p_value"),
    "sobol": ("rho", "p_value"),
}
MIN_USED = 3  #: fewest usable cases for any index


@dataclass(frozen=True)
class Sensitivity:
    """The indices of one metric: ``indices[key][name]`` (names: :data:`INDEX_NAMES` of the method)."""

    design_method: str
    metric: str
    used_cases: int
    indices: dict[str, dict[str, float]] = field(default_factory=dict)
    note: str = ""

    @property
    def method(self) -> str:
        """The analysis method of the design's sampling method."""
        return METHOD_OF_DESIGN[self.design_method]

    @property
    def names(self) -> tuple[str, ...]:
        """The names of the indices of that method."""
        return INDEX_NAMES[self.design_method]


def sensitivity(design: Design, values: np.ndarray, metric: str, *, seed: int = 0) -> Sensitivity:
    """Indices of ``metric`` over the design's keys.

    Parameters
    ----------
    design : Design
        The study's design (:func:`pig_exudyn.config.design.design_from_record`).
    values : array, shape (cases,)
        The metric of every case in the design's order; NaN where a case failed.
    metric : str
        Its name (for the record).
    seed : int
        Seed of the bootstrap confidence intervals.
    """
    values = np.asarray(values, dtype=float)
    if values.shape != (design.point_count,):
        return Sensitivity(design.method, metric, 0, note=f"{values.size} values for {design.point_count} points")
    points = design.unit_points()
    if design.method == "morris":
        return _morris(design, points, values, metric, seed)
    if design.method == "saltelli":
        return _sobol(design, values, metric, seed)
    return _rank(design, points, values, metric)


def by_condition(design: Design, case_values: np.ndarray) -> np.ndarray:
    """Case values in the design's order -> shape (points, conditions) (one column without ``at:``)."""
    values = np.asarray(case_values, dtype=float)
    return values.reshape(design.point_count, design.condition_count)


def study_sensitivities(design: Design, case_values: np.ndarray, metric: str, *, seed: int = 0) -> list[Sensitivity]:
    """Compute the indices of ``metric`` from the values of every case: one per condition of the design's ``at:``.

    The metric of each is named ``metric`` without conditions, ``metric @ key = value unit`` with them.

    Parameters
    ----------
    design : Design
        The study's design.
    case_values : numpy.ndarray
        The metric of every case, in the design's case order [unit of the metric].
    metric : str
        The metric's name.
    seed : int
        Seed of the analysis' resampling.

    Returns
    -------
    list of Sensitivity
        One per condition; a single one with a note if the values do not match the cases.
    """
    values = np.asarray(case_values, dtype=float)
    if values.shape != (design.case_count,):
        return [Sensitivity(design.method, metric, 0, note=f"{values.size} values for {design.case_count} cases")]
    columns = by_condition(design, values)
    if design.at is None:
        return [sensitivity(design, columns[:, 0], metric, seed=seed)]
    return [
        sensitivity(design, columns[:, j], f"{metric} @ {design.at.label(j)}", seed=seed)
        for j in range(design.condition_count)
    ]


def _problem(design: Design) -> dict[str, Any]:
    return {"num_vars": len(design.keys), "names": list(design.keys), "bounds": [[0.0, 1.0]] * len(design.keys)}


def _complete_groups(values: np.ndarray, size: int) -> np.ndarray:
    """Row mask keeping the consecutive groups of ``size`` rows whose values are all finite."""
    groups = np.isfinite(values).reshape(-1, size).all(axis=1)
    return np.repeat(groups, size)


def _morris(design: Design, points: np.ndarray, values: np.ndarray, metric: str, seed: int) -> Sensitivity:
    from SALib.analyze import morris

    keep = _complete_groups(values, len(design.keys) + 1)
    used = int(keep.sum())
    if keep.sum() // (len(design.keys) + 1) < 2:
        return Sensitivity(design.method, metric, used, note="fewer than 2 complete trajectories")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = morris.analyze(_problem(design), points[keep], values[keep], num_levels=design.levels, seed=seed)
    return Sensitivity(design.method, metric, used, _by_key(design, result, INDEX_NAMES["morris"]))


def _sobol(design: Design, values: np.ndarray, metric: str, seed: int) -> Sensitivity:
    from SALib.analyze import sobol

    keep = _complete_groups(values, len(design.keys) + 2)
    used = int(keep.sum())
    if used // (len(design.keys) + 2) < 2:
        return Sensitivity(design.method, metric, used, note="fewer than 2 complete Saltelli groups")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = sobol.analyze(_problem(design), values[keep], calc_second_order=False, seed=seed)
    return Sensitivity(design.method, metric, used, _by_key(design, result, INDEX_NAMES["saltelli"]))


def _rank(design: Design, points: np.ndarray, values: np.ndarray, metric: str) -> Sensitivity:
    from scipy.stats import spearmanr

    keep = np.isfinite(values)
    used = int(keep.sum())
    if used < MIN_USED or np.ptp(values[keep]) == 0:
        return Sensitivity(design.method, metric, used, note="too few cases, or the metric does not vary")
    indices = {}
    for j, key in enumerate(design.keys):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            rho, p_value = spearmanr(points[keep, j], values[keep])
        indices[key] = {"rho": float(rho), "p_value": float(p_value)}
    return Sensitivity(design.method, metric, used, indices)


def _by_key(design: Design, result: Any, names: tuple[str, ...]) -> dict[str, dict[str, float]]:
    return {
        key: {name: float(np.asarray(result[name], dtype=float)[j]) for name in names}
        for j, key in enumerate(design.keys)
    }
