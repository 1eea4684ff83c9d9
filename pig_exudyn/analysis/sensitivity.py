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

A metric that does not vary over the usable cases (:func:`is_constant`: a spread within
:data:`CONSTANT_RTOL` of its largest magnitude, plus :data:`CONSTANT_ATOL`) gets no index at all
(``constant``): the rank correlation of round-off - a steady drive force equal to 1e-10 N in every
case gave rho = -0.888, p = 0.0001 - says nothing. Cases the caller leaves out (``left_out``: a run
that ended before the discs passed the weld, :mod:`pig_exudyn.config.weld_reach`) count as failed
ones and are counted apart.

The design's points are drawn again from its record (same seed, same points): SALib finds a Morris
step by comparing points exactly, which values read back from files would spoil.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field, replace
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
#: [-] a metric whose spread (max - min) over the usable cases is at most this share of its largest
#: magnitude (plus CONSTANT_ATOL) is constant: far above the round-off between values that are equal
#: in every case (the steady drive force of issue 20: 1e-10 N on ~70 N, 1.4e-12), far below any
#: effect a study looks for
CONSTANT_RTOL = 1e-9
CONSTANT_ATOL = 1e-15  #: [unit of the metric] a metric that is zero in every case is constant too


@dataclass(frozen=True)
class Sensitivity:
    """The indices of one metric: ``indices[key][name]`` (names: :data:`INDEX_NAMES` of the method)."""

    design_method: str
    metric: str
    used_cases: int
    indices: dict[str, dict[str, float]] = field(default_factory=dict)
    note: str = ""
    constant: bool = False  #: the metric does not vary over the usable cases (:func:`is_constant`): no index
    left_out: int = 0  #: cases left out by the caller (missed the weld), not counted in ``used_cases``

    @property
    def method(self) -> str:
        """The analysis method of the design's sampling method."""
        return METHOD_OF_DESIGN[self.design_method]

    @property
    def names(self) -> tuple[str, ...]:
        """The names of the indices of that method."""
        return INDEX_NAMES[self.design_method]


def is_constant(values: np.ndarray, rtol: float = CONSTANT_RTOL, atol: float = CONSTANT_ATOL) -> bool:
    """Whether the finite ``values`` do not vary: max - min <= rtol * max(abs(values)) + atol.

    Parameters
    ----------
    values : numpy.ndarray
        A metric over cases [its unit]; NaN entries are ignored.
    rtol : float
        Relative spread below which the metric is constant [-].
    atol : float
        Absolute spread added to it [unit of the metric].

    Returns
    -------
    bool
        True for fewer than two finite values too (nothing to correlate).
    """
    finite = np.asarray(values, dtype=float)
    finite = finite[np.isfinite(finite)]
    if finite.size < 2:
        return True
    return bool(np.ptp(finite) <= rtol * float(np.max(np.abs(finite))) + atol)


def sensitivity(
    design: Design, values: np.ndarray, metric: str, *, seed: int = 0, left_out: np.ndarray | None = None
) -> Sensitivity:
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
    left_out : array of bool, shape (cases,), optional
        Cases to leave out (a run that missed the weld) [-]: dropped like failed ones, counted in ``left_out``.
    """
    values = np.asarray(values, dtype=float)
    if values.shape != (design.point_count,):
        return Sensitivity(design.method, metric, 0, note=f"{values.size} values for {design.point_count} points")
    skip = np.zeros(values.shape, bool) if left_out is None else np.asarray(left_out, dtype=bool)
    values = np.where(skip, np.nan, values)
    result = _indices(design, values, metric, seed)
    return replace(result, left_out=int(skip.sum())) if skip.any() else result


def _indices(design: Design, values: np.ndarray, metric: str, seed: int) -> Sensitivity:
    points = design.unit_points()
    finite = values[np.isfinite(values)]
    if finite.size >= MIN_USED and is_constant(finite):
        spread = f"spread {np.ptp(finite):.3g} within {CONSTANT_RTOL:g} of {np.max(np.abs(finite)):.4g}"
        note = f"constant ({spread}): no index"
        return Sensitivity(design.method, metric, int(finite.size), note=note, constant=True)
    if design.method == "morris":
        return _morris(design, points, values, metric, seed)
    if design.method == "saltelli":
        return _sobol(design, values, metric, seed)
    return _rank(design, points, values, metric)


def by_condition(design: Design, case_values: np.ndarray) -> np.ndarray:
    """Case values in the design's order -> shape (points, conditions) (one column without ``at:``)."""
    values = np.asarray(case_values, dtype=float)
    return values.reshape(design.point_count, design.condition_count)


def study_sensitivities(
    design: Design, case_values: np.ndarray, metric: str, *, seed: int = 0, left_out: np.ndarray | None = None
) -> list[Sensitivity]:
    """Compute the indices of ``metric`` from the values of every case: one per condition of the design's ``at:``.

    The metric of each is named ``metric`` without conditions, ``metric @ key = value unit`` with them.
    Cases in ``left_out`` (True: a run that missed the weld) are dropped like failed ones and counted.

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
    left_out : numpy.ndarray of bool, optional
        Per case, in the same order, whether to leave it out [-].

    Returns
    -------
    list of Sensitivity
        One per condition; a single one with a note if the values do not match the cases.
    """
    values = np.asarray(case_values, dtype=float)
    if values.shape != (design.case_count,):
        return [Sensitivity(design.method, metric, 0, note=f"{values.size} values for {design.case_count} cases")]
    columns = by_condition(design, values)
    skip = by_condition(design, np.zeros(values.shape) if left_out is None else np.asarray(left_out, dtype=float))
    if design.at is None:
        return [sensitivity(design, columns[:, 0], metric, seed=seed, left_out=skip[:, 0] > 0)]
    return [
        sensitivity(design, columns[:, j], f"{metric} @ {design.at.label(j)}", seed=seed, left_out=skip[:, j] > 0)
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
    if used < MIN_USED:
        return Sensitivity(design.method, metric, used, note=f"{used} usable cases, fewer than {MIN_USED}")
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
