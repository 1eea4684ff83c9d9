"""Conservative remap of cell averages between two uniform grids over the same interval.

The flow's columns (:mod:`pig_exudyn.flow.column`) hold piecewise-constant cell averages on uniform
grids that stretch with the column; :meth:`~pig_exudyn.flow.column.PigFlowLine.regrid` moves them onto a
grid of another cell count with :func:`remap_uniform`. The new averages are the exact overlap integrals
of the old piecewise-constant field, so the integral (a column's mass, its momentum) is kept to
round-off. Pure numpy, no Exudyn.
"""

from __future__ import annotations

import numpy as np


def remap_uniform(values: np.ndarray, cells: int) -> np.ndarray:
    """Cell averages of a piecewise-constant field on ``cells`` uniform cells of the same interval.

    The overlaps are counted in integers: with ``n`` old and ``m`` new cells, in units of
    ``length / (n m)`` an old face lies at ``i m`` and a new face at ``j n``, so every piece of the common
    refinement has an exact integer length and no face position is rounded. A new cell's average is
    ``sum(value_i * overlap_i / n)``; where the grids nest (``m`` a multiple of ``n`` or the reverse) refining
    copies the old values exactly and coarsening averages whole cells.

    Parameters
    ----------
    values : numpy.ndarray
        The old cell averages, shape (n,), any unit (e.g. density [kg/m^3], momentum [kg/(m^2 s)]);
        the interval's length does not enter (both grids span it).
    cells : int
        The new cell count m [-], at least 1.

    Returns
    -------
    numpy.ndarray
        The m new cell averages, in the unit of ``values``; ``sum(new) / m == sum(values) / n`` to round-off.

    Raises
    ------
    ValueError
        ``values`` not a non-empty 1-D array, or ``cells`` below 1.
    """
    values = np.asarray(values, dtype=float)
    if values.ndim != 1 or values.size == 0:
        raise ValueError(f"values must be a non-empty 1-D array, got shape {values.shape}")
    if int(cells) != cells or cells < 1:
        raise ValueError(f"new cell count must be an integer >= 1, got {cells!r}")
    n, m = values.size, int(cells)
    if m == n:
        return values.copy()
    old_faces = np.arange(n + 1, dtype=np.int64) * m
    new_faces = np.arange(m + 1, dtype=np.int64) * n
    breaks = np.union1d(old_faces, new_faces)  # sorted, both ends shared
    starts, overlaps = breaks[:-1], np.diff(breaks)
    # each piece of the common refinement lies in one old and one new cell: the last face at or before its start
    old_cell = np.searchsorted(old_faces, starts, side="right") - 1
    new_cell = np.searchsorted(new_faces, starts, side="right") - 1
    # the weight is the piece's share of a new cell (1.0 exactly where a new cell lies in one old cell)
    return np.bincount(new_cell, weights=values[old_cell] * (overlaps / n), minlength=m)
