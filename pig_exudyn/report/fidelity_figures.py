"""The fidelity page's figures (Agg): the paper's values per set, the screening's ranking, the axial peak's growth.

:func:`draw_fidelity_figures` writes them under ``fidelity_figures/`` and returns their paths
relative to the page.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from pig_exudyn.analysis.fidelity import (
    GROWTH,
    Screening,
)
from pig_exudyn.report.fidelity_readings import SetReading
from pig_exudyn.report.plots import save_figure

FIGURES = "fidelity_figures"  #: the figures' folder beside the page
HEADLINE_SCREENED = (
    "axial_peak_v1.5",
    "axial_peak_v2.5",
    "axial_peak_v3.5",
    GROWTH,
    "vertical_max_front_v1.5",
    "pitch_max_rear_v1.5",
    "axial_fundamental_v1.5",
)  #: the outputs whose ranking the page shows


# ---------------------------------------------------------------- figures


def draw_fidelity_figures(
    folder: Path, sets: Sequence[SetReading], screening: Screening | None, tolerance: float
) -> dict[str, str]:
    """Draw the page's figures into ``folder``: the sets' paper values, and the screening's if there is one.

    Parameters
    ----------
    folder : Path
        The figures' folder (``fidelity_figures`` beside the page); made if missing.
    sets : sequence of SetReading
        Each parameter set's numbers.
    screening : Screening or None
        The screening study read point by point; None without one.
    tolerance : float
        Relative error counted as reproduced [-].

    Returns
    -------
    dict of str to str
        Figure name to its path relative to the page (figures with nothing to draw left out).
    """
    folder.mkdir(parents=True, exist_ok=True)
    figures = {"values": _values_figure(sets, tolerance)}
    if screening is not None:
        figures["morris"] = _morris_figure(screening)
        figures["growth"] = _growth_figure(screening, tolerance)
    written = {}
    for name, fig in figures.items():
        if fig is not None:
            path = save_figure(fig, folder / f"{name}.png", dpi=110)
            written[name] = f"{FIGURES}/{path.name}"
    return written


def _values_figure(sets: Sequence[SetReading], tolerance: float):
    from matplotlib.figure import Figure

    keys = [
        k
        for k in dict.fromkeys(k for s in sets for k in s.rows)
        if any(s.rows.get(k) is not None and s.rows[k].value.measure in ("peak_abs", "max", "min") for s in sets)
    ]
    if not keys:
        return None
    fig = Figure(figsize=(9, 3.6), layout="constrained")
    ax = fig.subplots()
    width = 0.8 / len(sets)
    for i, s in enumerate(sets):
        ratios = [abs(s.rows[k].step) / abs(s.rows[k].paper) if k in s.rows else np.nan for k in keys]
        ax.bar(np.arange(len(keys)) + (i - (len(sets) - 1) / 2) * width, ratios, width, label=s.name)
    ax.axhspan(1 - tolerance, 1 + tolerance, color="0.85", zorder=0, label=f"within {tolerance:.0%}")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_yscale("log")
    ax.set_xticks(np.arange(len(keys)), [k.split("|")[0] for k in keys], rotation=35, ha="right", fontsize=7)
    ax.set_ylabel("model / paper (step resolution)")
    ax.legend(fontsize=7, ncols=len(sets) + 1)
    ax.set_title("Every quoted peak: model over paper", fontsize=9)
    return fig


def _morris_figure(screening: Screening):
    from matplotlib.figure import Figure

    shown = [
        o
        for o in screening.outputs
        if o.key.endswith("|step") and o.key.split("|")[0] in HEADLINE_SCREENED and o.indices.indices
    ]
    if not shown:
        return None
    columns = min(3, len(shown))
    rows = math.ceil(len(shown) / columns)
    fig = Figure(figsize=(3.4 * columns, 2.8 * rows + 0.6), layout="constrained")
    axs = np.atleast_1d(fig.subplots(rows, columns, squeeze=False)).ravel()
    for ax in axs[len(shown) :]:
        ax.set_visible(False)
    keys = list(screening.design.keys)
    for ax, output in zip(axs, shown):
        for j, key in enumerate(keys):
            idx = output.indices.indices[key]
            ax.plot(idx["mu_star"], idx["sigma"], "o" if j < 10 else "s", ms=4, color=f"C{j % 10}", label=key)
        ax.set_title(output.label.split(" (")[0], fontsize=7)
        ax.set_xlabel(f"mu* [{output.unit}]", fontsize=7)
        ax.set_ylabel("sigma", fontsize=7)
        ax.tick_params(labelsize=6)
    fig.legend(*axs[0].get_legend_handles_labels(), loc="outside lower center", ncols=4, fontsize=6)
    fig.suptitle("Morris screening of the unstated parameters", fontsize=9)
    return fig


def _growth_figure(screening: Screening, tolerance: float):
    from matplotlib.figure import Figure

    slow = next(
        (o for o in screening.outputs if o.key.startswith("axial_peak_v1.5|") and o.key.endswith("|step")), None
    )
    growth = screening.output(f"{GROWTH}|step")
    if slow is None or growth is None:
        return None
    fig = Figure(figsize=(5.2, 3.6), layout="constrained")
    ax = fig.subplots()
    keys = list(screening.design.keys)
    colour = screening.unit_points[:, keys.index("drive.pulse_amplitude")] if "drive.pulse_amplitude" in keys else None
    points = ax.scatter(slow.values, growth.values, c=colour, cmap="viridis", s=14)
    if colour is not None:
        fig.colorbar(points, ax=ax, label="drive.pulse_amplitude (share of its range)")
    ax.plot([slow.paper], [growth.paper], "r*", ms=14, label="paper")
    ax.axvspan(slow.paper * (1 - tolerance), slow.paper * (1 + tolerance), color="r", alpha=0.08)
    ax.axhspan(growth.paper * (1 - tolerance), growth.paper * (1 + tolerance), color="r", alpha=0.08)
    ax.set_xlabel("axial peak at 1.5 m/s [g]")
    ax.set_ylabel("axial peak 3.5 m/s / 1.5 m/s")
    ax.legend(fontsize=7)
    ax.set_title("Screening points: size and growth of the axial peak", fontsize=9)
    return fig
