"""Segment disc against ANCF ring: peaks, spectral peak, wall time and the ring's mesh convergence.

Reads the result folder of a study that runs the same cases with ``disc.model: segments`` and
``ancf_ring`` at several ``disc.ancf.elements`` (``studies/disc_model_comparison.yaml``). Cases are
grouped by ``drive.velocity``; in each group every peak is set against the segment disc's. The
ring's mesh convergence of a peak uses the element length ``h = 2 pi R / N`` as the grid step of
:func:`pig_exudyn.analysis.convergence.grid_convergence` (observed order, Richardson extrapolate,
GCI; with four meshes the asymptotic-range check).

``python -m pig_exudyn.analysis.disc_models RESULT_FOLDER`` prints the tables as markdown.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

from pig_exudyn.analysis.case_analysis import uniform_series
from pig_exudyn.analysis.comparison import case_setting
from pig_exudyn.analysis.convergence import GridConvergence, grid_convergence
from pig_exudyn.analysis.metrics import PEAK_METRICS, si_to_g
from pig_exudyn.analysis.spectra import amplitude_spectrum, spectral_peak
from pig_exudyn.results.layout import CONFIG_FILE, case_file
from pig_exudyn.results.summary import CaseSummary, read_study_summary
from pig_exudyn.results.timeseries import read_case_series

#: the peak whose mesh convergence is reported first (the paper's headline number)
AXIAL_PEAK = "peak_axial_acc_com_g"
SPECTRUM_BAND_HZ = (1.0, 500.0)  #: [Hz] where the spectral peak of the axial acceleration is looked for
#: [-] a relative spread of the ring meshes' peaks below this is mesh independence: the differences are
#: then of the order of the Newton tolerance and the contact switching, and no order is observable
MESH_INDEPENDENT_SPREAD = 1e-3


@dataclass(frozen=True)
class DiscModelRow:
    """One case: its disc model and mesh, peaks, spectral peak and cost."""

    case: str
    velocity_m_s: float
    model: str  #: "segments" or "ancf_ring"
    elements: int | None  #: ring elements (None for the segment disc)
    peaks: dict[str, float | None]  #: summary peak key -> value (in the metric's unit)
    spectral_peak_hz: float | None  #: [Hz] amplitude-spectrum peak of the axial CoM acceleration
    spectral_peak_g: float | None  #: [g] its amplitude
    drag_n: float | None  #: [N] steady friction of the preload
    wall_time_s: float | None  #: [s] of the dynamic solve


def _setting(folder: Path, entry: CaseSummary, key: str, default=None):
    """A case's value of ``key``: its summary parameters, else its config.json."""
    path = case_file(folder, entry.name, CONFIG_FILE)
    config = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
    value = case_setting(entry, key, config)
    return default if value is None else value


def _model_of(folder: Path, entry: CaseSummary) -> str:
    """``segments`` or ``ancf_ring``: the per-disc models if both discs agree, else ``disc.model``."""
    models = {_setting(folder, entry, key, "inherit") for key in ("disc.front.model", "disc.rear.model")} - {"inherit"}
    return models.pop() if len(models) == 1 else _setting(folder, entry, "disc.model", "segments")


def _spectral_peak(folder: Path, case: str) -> tuple[float | None, float | None]:
    stored = read_case_series(Path(folder) / case)
    if stored is None:
        return None, None
    series, _ = uniform_series(stored)
    rate = 1.0 / float(series.time[1] - series.time[0])
    spectrum = amplitude_spectrum(si_to_g(series["axial_acc_com_m_s2"]), rate, unit="g")
    low, high = SPECTRUM_BAND_HZ
    peak = spectral_peak(spectrum.frequency_hz, spectrum.amplitude, fmin_hz=low, fmax_hz=high)
    return float(peak.frequency_hz), float(peak.value)


def disc_model_rows(folder: str | Path) -> list[DiscModelRow]:
    """The ok cases of the result folder, ordered by velocity, then segments first, then by mesh."""
    folder = Path(folder)
    rows = []
    for entry in read_study_summary(folder).cases:
        if not entry.ok:
            continue
        model = _model_of(folder, entry)
        elements = int(_setting(folder, entry, "disc.ancf.elements")) if model == "ancf_ring" else None
        frequency, amplitude = _spectral_peak(folder, entry.name)
        metrics, stats = entry.metrics, entry.statistics
        rows.append(
            DiscModelRow(
                entry.name,
                float(_setting(folder, entry, "drive.velocity")),
                model,
                elements,
                {m.key: entry.peak(m.key) for m in PEAK_METRICS},
                frequency,
                amplitude,
                metrics.steady_friction_force_n if metrics else None,
                stats.wall_time_s if stats else None,
            )
        )
    return sorted(rows, key=lambda r: (r.velocity_m_s, r.model != "segments", r.elements or 0))


def ring_mesh_convergence(
    rows: list[DiscModelRow],
    ring_radius_m: float,
    metric: str = AXIAL_PEAK,
    tolerance: float = 0.02,
    noise_floor: float | None = None,
) -> dict[float, GridConvergence]:
    """Grid convergence of ``metric`` over the ring meshes of each velocity (three meshes or more);
    ``noise_floor`` as in :func:`~pig_exudyn.analysis.convergence.grid_convergence`."""
    out = {}
    for velocity in sorted({r.velocity_m_s for r in rows}):
        known = [r for r in rows if r.velocity_m_s == velocity and r.elements and r.peaks.get(metric) is not None]
        meshes = sorted(known, key=lambda r: -r.elements)  # finest first
        if len({r.elements for r in meshes}) >= 3:
            steps = [2.0 * math.pi * ring_radius_m / r.elements for r in meshes]
            out[velocity] = grid_convergence(
                steps, [r.peaks[metric] for r in meshes], tolerance=tolerance, noise_floor=noise_floor
            )
    return out


def _number(value: float | None, digits: int = 4) -> str:
    return "-" if value is None or not math.isfinite(value) else f"{value:.{digits}g}"


def _percent(value: float | None, reference: float | None) -> str:
    if value is None or reference in (None, 0.0):
        return "-"
    return f"{100.0 * (value - reference) / abs(reference):+.1f} %"


def comparison_table(rows: list[DiscModelRow]) -> str:
    """Markdown: every case's peaks (and their difference from the segment disc), spectral peak, drag, wall time."""
    shown = [m for m in PEAK_METRICS if any(r.peaks.get(m.key) is not None for r in rows)]
    head = [
        "v [m/s]",
        "disc",
        *[f"{m.label} [{m.unit}]" for m in shown],
        "axial spectrum peak [Hz, g]",
        "drag [N]",
        "wall [s]",
    ]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in rows:
        reference = next((r for r in rows if r.velocity_m_s == row.velocity_m_s and r.model == "segments"), None)
        cells = [f"{row.velocity_m_s:g}", "segments" if row.model == "segments" else f"ring {row.elements}"]
        for m in shown:
            value = row.peaks.get(m.key)
            delta = "" if reference is None or reference is row else f" ({_percent(value, reference.peaks.get(m.key))})"
            cells.append(_number(value) + delta)
        cells += [
            f"{_number(row.spectral_peak_hz)} Hz, {_number(row.spectral_peak_g, 3)}",
            _number(row.drag_n),
            _number(row.wall_time_s, 3),
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def convergence_table(
    convergence: dict[float, GridConvergence], rows: list[DiscModelRow], metric: str = AXIAL_PEAK
) -> str:
    """Markdown: the ring's peak per mesh, observed order, Richardson extrapolate and GCI per velocity."""
    lines = [
        "| v [m/s] | meshes (elements: peak) | spread | observed order | extrapolate | GCI fine | verdict |",
        "|---|---|---|---|---|---|---|",
    ]
    for velocity, result in convergence.items():
        meshes = sorted((r for r in rows if r.velocity_m_s == velocity and r.elements), key=lambda r: r.elements)
        values = ", ".join(f"{r.elements}: {_number(r.peaks.get(metric))}" for r in meshes)
        gci = "-" if result.gci_fine is None else f"{100 * result.gci_fine:.2g} %"
        spread = mesh_spread(result)
        if spread <= MESH_INDEPENDENT_SPREAD:
            verdict = f"mesh independent from {meshes[0].elements} elements"
        else:
            verdict = "converged" if result.converged else f"not converged ({result.reason})"
        lines.append(
            f"| {velocity:g} | {values} | {100 * spread:.2g} % | {_number(result.order, 3)} | "
            f"{_number(result.extrapolated)} | {gci} | {verdict} |"
        )
    return "\n".join(lines)


def mesh_spread(result: GridConvergence) -> float:
    """(max - min) / abs(mean) of a ladder's values [-]."""
    values = [v for v in result.values if v is not None]
    mean = sum(values) / len(values)
    return (max(values) - min(values)) / abs(mean) if mean else math.inf


def disc_model_report(folder: str | Path, ring_radius_m: float = 0.0725) -> str:
    """Both tables of a result folder as markdown (``ring_radius_m``: the ring's centreline radius [m])."""
    rows = disc_model_rows(folder)
    convergence = ring_mesh_convergence(rows, ring_radius_m)
    return (
        f"## Segment disc against ANCF ring ({Path(folder).name})\n\n{comparison_table(rows)}\n\n"
        f"## Ring mesh convergence of the axial peak (h = 2 pi R / elements)\n\n"
        f"{convergence_table(convergence, rows)}\n"
    )


if __name__ == "__main__":  # pragma: no cover - a convenience for the study's description
    print(disc_model_report(sys.argv[1]))
