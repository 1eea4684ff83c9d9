"""Quantities whose figures would show an earlier quantity's curves again: drawn once, the caption says so.

The front mark point turns with the body, so its pitch acceleration *is* the centre of mass's (a
rigid body), and its axial acceleration differs from the centre of mass's only by the pitch terms
times the mark's height above it: at most 0.9 % of the peak in the committed studies
(results/paper_velocity, 1.5 m/s). Drawn twice they are the same picture under two names (three
figures a quantity: grid, overlay, weld zoom; ~80 kB a study). Every number of the repeated
quantity stays in the case tables; only its figures are left out, and the caption of the figure
that shows its curves names it with the largest difference.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from pig_exudyn.analysis.case_analysis import QUANTITIES, QUANTITY_BY_KEY, CaseAnalysis, Quantity

#: [-] largest difference of two time histories, as a share of the first one's peak, drawn as one curve
#: (1 % of a 150 px panel is under 2 px)
SAME_CURVE_SHARE = 0.01


@dataclass(frozen=True)
class Repeat:
    """A quantity not drawn again, and the quantity whose figures show its curves."""

    key: str  #: the quantity left out of the figures
    same_as: str  #: the quantity drawn: the centre of mass's
    share: float  #: [-] largest difference over every case and sample, as a share of the drawn one's peak


def largest_share(cases: Sequence[CaseAnalysis], drawn: str, other: str) -> float | None:
    """The largest difference of ``other`` from ``drawn`` over every case and sample, as a share of ``drawn``'s peak
    magnitude (step resolution); None where a case lacks either."""
    shares = []
    for case in cases:
        if drawn not in case.step or other not in case.step:
            return None
        a, b = np.asarray(case.step[drawn].values, float), np.asarray(case.step[other].values, float)
        if a.shape != b.shape or not np.isfinite(a).any():
            return None
        peak = float(np.nanmax(np.abs(a)))
        difference = float(np.nanmax(np.abs(b - a))) if np.isfinite(b - a).any() else np.inf
        if peak == 0.0:
            return 0.0 if difference == 0.0 else None
        shares.append(difference / peak)
    return max(shares) if shares else None


def repeated_quantities(
    cases: Sequence[CaseAnalysis], quantities: Sequence[Quantity] = QUANTITIES, share: float = SAME_CURVE_SHARE
) -> dict[str, Repeat]:
    """Quantity key -> :class:`Repeat`: each front-mark quantity (``*_front``) whose curves equal the centre of
    mass's (``*_com``, same unit) within ``share`` in every case."""
    keys = {q.key: q for q in quantities}
    repeats: dict[str, Repeat] = {}
    for quantity in quantities:
        com = keys.get(quantity.key.removesuffix("_front") + "_com")
        if not cases or not quantity.key.endswith("_front") or com is None or com.unit != quantity.unit:
            continue
        found = largest_share(cases, com.key, quantity.key)
        if found is not None and found <= share:
            repeats[quantity.key] = Repeat(quantity.key, com.key, found)
    return repeats


def repeat_note(key: str, repeats: Mapping[str, Repeat]) -> str:
    """The caption's sentence on the quantities a figure of ``key`` also shows ("" if none)."""
    shown = [r for r in repeats.values() if r.same_as == key]
    if not shown:
        return ""
    parts = [
        f"{QUANTITY_BY_KEY[r.key].title.lower()} ("
        + ("identical" if r.share == 0.0 else f"within {100 * r.share:.2g} % of the peak")
        + ")"
        for r in shown
    ]
    return (
        f" The same curves show the {'; the '.join(parts)} in every case: not drawn again (its peaks: the case tables)."
    )
