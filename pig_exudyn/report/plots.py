"""Figures of a study report: time history / amplitude spectrum / PSD grids, overlays, forces.

Figures are built on ``matplotlib.figure.Figure`` (Agg rendering, no pyplot state) inside a
``matplotlib.style.context``, so no global ``rcParams`` change survives a call. Panel functions
take ``ax=None`` and return the axes; figure functions return the figure, which
:func:`save_figure` writes and clears.
"""

from __future__ import annotations

import concurrent.futures as cf
import io
import json
import multiprocessing
import os
import pickle
import threading
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from matplotlib import style
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from PIL import Image

from pig_exudyn.analysis.spectra import PsdResult, Spectrum
from pig_exudyn.results.files import write_text_atomic

#: Local style of every report figure (applied with ``matplotlib.style.context``).
REPORT_STYLE = {
    "font.size": 8,
    "axes.titlesize": 8,
    "axes.labelsize": 8,
    "legend.fontsize": 7,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "lines.linewidth": 0.8,
}
STEP_COLOR, COARSE_COLOR = "C0", "C3"
PNG_COLOURS = 64  #: palette size of a written figure (:func:`compact_png`)
MAX_FIGURE_PIXELS = 3.0e6  #: [px] largest figure area written (880 x 3400 px at 80 dpi)
MIN_DPI = 40  #: [1/in] the resolution a very tall figure is never drawn below


@dataclass(frozen=True)
class Trace:
    """One signal of one case, ready to plot (values already in the unit shown)."""

    label: str  #: case name
    time_s: np.ndarray  #: [s]
    values: np.ndarray  #: [unit]
    spectrum: Spectrum  #: amplitude spectrum [unit]
    psd: PsdResult  #: PSD [psd unit]
    markers_s: tuple[float, ...] = ()  #: [s] peak bead force times, drawn as dotted lines
    coarse: Trace | None = None  #: the same signal read at the paper's output rate
    coarse_label: str = ""


@dataclass(frozen=True)
class ForceTrace:
    """Drive force and disc normal forces of one case [N]."""

    label: str
    time_s: np.ndarray
    forces: dict[str, np.ndarray] = field(default_factory=dict)  #: panel title -> force [N]


def _margins(fig: Figure, top_in: float = 0.7, bottom_in: float = 0.45, hspace: float = 0.45) -> None:
    """Fixed margins in inches (cheaper than constrained layout, same look for every row count)."""
    height = fig.get_figheight()
    fig.subplots_adjust(
        left=0.065, right=0.99, wspace=0.27, hspace=hspace, top=1.0 - top_in / height, bottom=bottom_in / height
    )


def _title(fig: Figure, text: str) -> None:
    fig.suptitle(text, y=1.0 - 0.12 / fig.get_figheight(), va="top", fontsize=9)


def _new_axes(ax: Axes | None) -> Axes:
    return ax if ax is not None else Figure(figsize=(5, 3), layout="constrained").subplots()


def _band(frequency: np.ndarray, values: np.ndarray, fmax_hz: float) -> tuple[np.ndarray, np.ndarray]:
    keep = frequency <= fmax_hz
    return frequency[keep], values[keep]


def plot_time_history(
    trace: Trace,
    ax: Axes | None = None,
    *,
    ylabel: str = "",
    color: str = STEP_COLOR,
    label: str | None = None,
    show_coarse: bool = True,
    show_markers: bool = True,
) -> Axes:
    """Time history of ``trace`` (and, thin, its paper-rate samples); returns the axes."""
    ax = _new_axes(ax)
    ax.plot(
        trace.time_s,
        trace.values,
        color=color,
        lw=0.6,
        label=label or f"step resolution ({trace.spectrum.sample_rate_hz:.6g} Hz)",
    )
    if show_coarse and trace.coarse is not None:
        ax.plot(
            trace.coarse.time_s,
            trace.coarse.values,
            color=COARSE_COLOR,
            lw=0.7,
            marker=".",
            ms=2,
            label=trace.coarse_label or "paper output rate",
        )
    for t in trace.markers_s if show_markers else ():
        ax.axvline(t, color="0.4", ls=":", lw=0.7)
    ax.set_ylabel(ylabel)
    return ax


def plot_amplitude_spectrum(
    spectrum: Spectrum,
    ax: Axes | None = None,
    *,
    fmax_hz: float = 300.0,
    color: str = STEP_COLOR,
    label: str | None = None,
) -> Axes:
    """Single-sided amplitude spectrum up to ``fmax_hz``; returns the axes."""
    ax = _new_axes(ax)
    f, a = _band(spectrum.frequency_hz, spectrum.amplitude, fmax_hz)
    default_label = f"fs {spectrum.sample_rate_hz:.6g} Hz, Δf {spectrum.resolution_hz:.3g} Hz"
    ax.plot(f, a, color=color, label=label or default_label)
    ax.set_xlim(0.0, fmax_hz)
    ax.set_ylabel(f"amplitude [{spectrum.unit}]")
    return ax


def plot_psd(
    psd: PsdResult, ax: Axes | None = None, *, fmax_hz: float = 300.0, color: str = STEP_COLOR, label: str | None = None
) -> Axes:
    """Welch PSD up to ``fmax_hz``; returns the axes."""
    ax = _new_axes(ax)
    f, p = _band(psd.frequency_hz, psd.density, fmax_hz)
    ax.plot(f, p, color=color, label=label or f"fs {psd.sample_rate_hz:.6g} Hz, Δf {psd.resolution_hz:.3g} Hz")
    ax.set_xlim(0.0, fmax_hz)
    ax.set_ylabel(f"PSD [{psd.unit}]")
    return ax


def quantity_grid_figure(traces: Sequence[Trace], title: str, ylabel: str, *, fmax_hz: float = 300.0) -> Figure:
    """Rows = cases, columns = time history / amplitude spectrum / PSD, axes shared per column."""
    with style.context(REPORT_STYLE):
        fig = Figure(figsize=(11.0, 0.9 + 2.1 * len(traces)))
        _margins(fig)
        axes = fig.subplots(len(traces), 3, sharex="col", sharey="col", squeeze=False)
        for row, trace in zip(axes, traces):
            _grid_row(row, trace, ylabel, fmax_hz)
        for ax, xlabel in zip(axes[-1], ("time [s]", "frequency [Hz]", "frequency [Hz]")):
            ax.set_xlabel(xlabel)
        _title(fig, title)
    return fig


def _grid_row(row: Sequence[Axes], trace: Trace, ylabel: str, fmax_hz: float) -> None:
    plot_time_history(trace, row[0], ylabel=ylabel)
    plot_amplitude_spectrum(trace.spectrum, row[1], fmax_hz=fmax_hz)
    plot_psd(trace.psd, row[2], fmax_hz=fmax_hz)
    if trace.coarse is not None:
        plot_amplitude_spectrum(trace.coarse.spectrum, row[1], fmax_hz=fmax_hz, color=COARSE_COLOR)
        plot_psd(trace.coarse.psd, row[2], fmax_hz=fmax_hz, color=COARSE_COLOR)
    for ax, what in zip(row, ("time history", "amplitude spectrum", "power spectral density")):
        ax.set_title(f"{trace.label}: {what}", loc="left")
        ax.legend(loc="upper right")


def quantity_overlay_figure(traces: Sequence[Trace], title: str, ylabel: str, *, fmax_hz: float = 300.0) -> Figure:
    """All cases in one row of three panels (step resolution only)."""
    with style.context(REPORT_STYLE):
        fig = Figure(figsize=(11.0, 3.4))
        _margins(fig)
        axes = fig.subplots(1, 3)
        for i, trace in enumerate(traces):
            color = f"C{i % 10}"
            plot_time_history(
                trace, axes[0], ylabel=ylabel, color=color, label=trace.label, show_coarse=False, show_markers=False
            )
            plot_amplitude_spectrum(trace.spectrum, axes[1], fmax_hz=fmax_hz, color=color, label=trace.label)
            plot_psd(trace.psd, axes[2], fmax_hz=fmax_hz, color=color, label=trace.label)
        for ax, xlabel, what in zip(
            axes,
            ("time [s]", "frequency [Hz]", "frequency [Hz]"),
            ("time history", "amplitude spectrum", "power spectral density"),
        ):
            ax.set_xlabel(xlabel)
            ax.set_title(what, loc="left")
            ax.legend(loc="upper right")
        _title(fig, f"{title}: all cases (step resolution)")
    return fig


def forces_figure(traces: Sequence[ForceTrace]) -> Figure:
    """One panel per force (drive, front disc normal, rear disc normal), all cases overlaid."""
    names = list(traces[0].forces) if traces else []
    with style.context(REPORT_STYLE):
        fig = Figure(figsize=(11.0, 0.9 + 2.0 * max(1, len(names))))
        _margins(fig, hspace=0.35)
        axes = fig.subplots(max(1, len(names)), 1, sharex=True, squeeze=False)[:, 0]
        for ax, name in zip(axes, names):
            for i, trace in enumerate(traces):
                ax.plot(trace.time_s, trace.forces[name], color=f"C{i % 10}", lw=0.7, label=trace.label)
            ax.set_title(name, loc="left")
            ax.set_ylabel("force [N]")
            ax.legend(loc="upper right")
        axes[-1].set_xlabel("time [s]")
        _title(fig, "Drive force and disc normal forces")
    return fig


def save_figure(fig: Figure, path: Path, dpi: int = 80) -> Path:
    """Write ``fig`` as a palette PNG (see :func:`compact_png`) and release its artists.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure; it is cleared afterwards.
    path : pathlib.Path
        The PNG file to write.
    dpi : int
        Resolution [1/in]; lowered (to :data:`MIN_DPI` at least) where the figure would exceed
        :data:`MAX_FIGURE_PIXELS`.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    buffer = io.BytesIO()
    width, height = fig.get_size_inches()
    # a tall many-row figure is drawn at a lower resolution rather than at tens of megapixels
    dpi = max(MIN_DPI, min(dpi, int((MAX_FIGURE_PIXELS / (width * height)) ** 0.5)))
    with style.context(REPORT_STYLE):
        fig.savefig(buffer, format="png", dpi=dpi)
    fig.clear()
    compact_png(Image.open(buffer)).save(path, format="PNG", optimize=True)
    return path


def compact_png(image: Image.Image) -> Image.Image:
    """The figure on white in :data:`PNG_COLOURS` colours, without dithering.

    A line plot holds a dozen line colours, their anti-aliased edges, grey text and grid: a palette PNG
    is a quarter of the RGBA one (measured on results/step_convergence: a 36-row grid 2.30 -> 0.63 MB,
    an overlay 175 -> 43 kB at 256 colours). 64 colours still keep every line colour and the text's
    edges (measured on the figures of paper_velocity, solver_comparison and flow_convergence: no pixel
    off the 256-colour one by more than 80 of 255 in a channel) and take 12 % fewer bytes; 32 lose
    whole legend colours. Dithering would add noise that compresses badly and blurs thin lines.
    """
    rgba = image.convert("RGBA")
    flat = Image.alpha_composite(Image.new("RGBA", rgba.size, "white"), rgba).convert("RGB")
    return flat.quantize(colors=PNG_COLOURS, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)


#: most processes that draw one report's figures at once (:class:`FigureWriter`)
MAX_FIGURE_WORKERS = 4


def _build_and_render(path: str, dpi: int, pickled: bytes) -> str:
    """Build a figure from the pickled ``(build, args, kwargs)`` and draw it to ``path``, in a worker process."""
    build, args, kwargs = pickle.loads(pickled)
    return str(save_figure(build(*args, **kwargs), Path(path), dpi))


class FigureWriter:
    """Writes a report's figures as :func:`save_figure` does, drawing them in parallel worker processes.

    Building and drawing the figures (axes, ticks, text layout, rasterising) is most of a report's
    time (measured on results/paper_velocity: 80 % of it for 27 figures), and the figures are
    independent: :meth:`draw` sends a figure function and its data to one of ``workers`` processes,
    which builds and writes it; the bytes are those :func:`save_figure` writes. Data that cannot be
    pickled is drawn here. Use as a context manager: every file is on disk when the block ends, and a
    worker's error is raised there.

    Parameters
    ----------
    workers : int, optional
        Processes; default the cores this process may use, at most :data:`MAX_FIGURE_WORKERS`, where
        this process runs one thread (a fork is safe), else 1. 1 draws every figure here, at once.
    """

    def __init__(self, workers: int | None = None):
        if workers is None:  # a spawned worker imports matplotlib anew (~1-2 s): parallel only where fork is safe
            workers = min(MAX_FIGURE_WORKERS, usable_cores()) if _fork_is_safe() else 1
        self.workers = max(1, workers)
        self._pool: cf.ProcessPoolExecutor | None = None
        self._pending: list[cf.Future] = []

    def __enter__(self) -> FigureWriter:
        return self

    def __exit__(self, exc_type, *_) -> None:
        try:
            if exc_type is None:
                for future in self._pending:
                    future.result()
        finally:
            if self._pool is not None:
                self._pool.shutdown(wait=True, cancel_futures=exc_type is not None)

    def draw(self, path: Path, dpi: int, build, *args, **kwargs) -> Path:
        """Build ``build(*args, **kwargs)`` (a module-level figure function) and write it to ``path``.

        In parallel mode the worker builds it too: creating axes and ticks is a third of a figure's
        cost. Returns ``path``; the file is on disk by the block's end.
        """
        path = Path(path)
        if self.workers == 1:
            return save_figure(build(*args, **kwargs), path, dpi)
        try:
            pickled = pickle.dumps((build, args, kwargs), protocol=pickle.HIGHEST_PROTOCOL)
        except (pickle.PicklingError, TypeError, AttributeError):
            return save_figure(build(*args, **kwargs), path, dpi)  # data holding a closure: built here
        path.parent.mkdir(parents=True, exist_ok=True)
        self._pending.append(self._workers().submit(_build_and_render, str(path), dpi, pickled))
        return path

    def _workers(self) -> cf.ProcessPoolExecutor:
        if self._pool is None:
            self._pool = cf.ProcessPoolExecutor(self.workers, mp_context=_worker_context())
        return self._pool


def _fork_is_safe() -> bool:
    """Whether this process runs one thread on a platform that forks: a fork beside other threads may
    copy a lock one of them holds."""
    return threading.active_count() == 1 and "fork" in multiprocessing.get_all_start_methods()


def _worker_context() -> multiprocessing.context.BaseContext:
    """Fork where it is safe (the workers start at once, matplotlib already imported), else spawn."""
    return multiprocessing.get_context("fork" if _fork_is_safe() else "spawn")


def usable_cores() -> int:
    """The cores this process may run on (its affinity where the platform tells it)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


# ---------------------------------------------------------------- the figure index

FIGURE_INDEX = "figures.json"  #: in the figure folder: [{path, caption, key}] of the figures the report shows


def write_figure_index(folder: Path, figures: Sequence[dict[str, str]]) -> Path:
    """Write the figures' list (paths relative to the folder's parent, captions, keys) beside them.

    A report rebuilt where the time series are absent (a committed result folder) shows the figures
    of the run that wrote them, with their captions, from this index (:func:`read_figure_index`).
    """
    path = Path(folder) / FIGURE_INDEX
    write_text_atomic(path, json.dumps([dict(f) for f in figures], indent=1) + "\n")
    return path


def read_figure_index(folder: Path) -> list[dict[str, str]] | None:
    """The figures listed by :func:`write_figure_index` whose PNG is still there; None without an index."""
    path = Path(folder) / FIGURE_INDEX
    try:
        figures = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        figures = _unindexed_figures(Path(folder))
    if not isinstance(figures, list):
        return None
    return [
        f
        for f in figures
        if isinstance(f, dict) and isinstance(f.get("path"), str) and (Path(folder).parent / f["path"]).is_file()
    ]


def _unindexed_figures(folder: Path) -> list[dict[str, str]] | None:
    """The PNGs of a folder written before the index existed, keyed by their names; None if there are none."""
    pngs = sorted(folder.glob("*.png"))
    if not pngs:
        return None

    def key(name: str) -> str:
        return "story" if name == "weld_events.png" else "weld" if name.startswith("weld_") else "record"

    return [{"path": f"{folder.name}/{p.name}", "caption": p.stem.replace("_", " "), "key": key(p.name)} for p in pngs]


# ---------------------------------------------------------------- weld events


@dataclass(frozen=True)
class EventTrace:
    """One case's signal around one disc's peak bead force, on a time axis measured from that peak."""

    label: str  #: case name
    time_ms: np.ndarray  #: [ms] from the disc's peak bead force
    raw: np.ndarray  #: [unit] step resolution
    filtered: np.ndarray | None = None  #: [unit] through the report's low-pass filter


@dataclass(frozen=True)
class EventPanel:
    """One panel of a weld-event figure: a quantity at one disc, all cases."""

    title: str
    ylabel: str
    traces: tuple[EventTrace, ...]


def weld_event_figure(
    panels: Sequence[Sequence[EventPanel]],
    title: str,
    *,
    window_ms: float,
    filter_label: str = "",
    width_in: float = 11.0,
    row_in: float = 1.9,
) -> Figure:
    """A grid of weld-event panels (rows: quantities, columns: discs), all cases overlaid.

    Raw (step resolution) readings are drawn thin and light, the filtered ones solid in the same
    colour; the axis runs from ``-window_ms`` to ``+window_ms`` around the contact (0, dotted).
    """
    rows = max(1, len(panels))
    cols = max(1, max((len(r) for r in panels), default=1))
    with style.context(REPORT_STYLE):
        fig = Figure(figsize=(width_in, 0.85 + row_in * rows))
        _margins(fig, top_in=0.72, bottom_in=0.42, hspace=0.62)
        fig.subplots_adjust(left=0.72 / width_in, right=0.985, wspace=0.3)
        axes = fig.subplots(rows, cols, squeeze=False, sharex=True)
        for r, row in enumerate(panels):
            for c, panel in enumerate(row):
                _event_panel(axes[r][c], panel, window_ms)
            for c in range(len(row), cols):
                axes[r][c].set_visible(False)
        for ax in axes[-1]:
            ax.set_xlabel("time from the disc's peak bead force [ms]")
        handles, labels = axes[0][0].get_legend_handles_labels()
        if handles:
            fig.legend(
                handles,
                labels,
                loc="upper center",
                ncol=min(6, len(labels)),
                fontsize=7,
                frameon=False,
                bbox_to_anchor=(0.5, 1.0 - 0.26 / fig.get_figheight()),
            )
        note = f"thin: raw (step resolution), solid: {filter_label}" if filter_label else "step resolution"
        _title(fig, f"{title} — {note}")
    return fig


def _event_panel(ax: Axes, panel: EventPanel, window_ms: float) -> None:
    """Axes of one weld-event panel (the panel title is "quantity: disc")."""
    for i, trace in enumerate(panel.traces):
        color = f"C{i % 10}"
        if trace.filtered is not None:
            ax.plot(trace.time_ms, trace.raw, color=color, lw=0.5, alpha=0.35)
            ax.plot(trace.time_ms, trace.filtered, color=color, lw=1.1, label=trace.label)
        else:
            ax.plot(trace.time_ms, trace.raw, color=color, lw=0.8, label=trace.label)
    ax.axvline(0.0, color="0.4", ls=":", lw=0.7)
    ax.set_xlim(-window_ms, window_ms)
    ax.set_title(panel.title, loc="left", fontsize=7.5)
    ax.set_ylabel(panel.ylabel)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))


def tip_force_figure(
    rows: Sequence[tuple[str, Sequence[tuple[str, np.ndarray, dict[str, np.ndarray]]]]], *, window_ms: float
) -> Figure:
    """Normal force of every tip around each disc's peak bead force: rows = cases, columns = discs.

    ``rows``: (case name, [(disc title, time [ms] from the peak, {tip label: force [N]})]).
    """
    cols = max(1, max((len(r[1]) for r in rows), default=1))
    with style.context(REPORT_STYLE):
        fig = Figure(figsize=(11.0, 0.85 + 1.9 * max(1, len(rows))))
        _margins(fig, top_in=0.55, bottom_in=0.42, hspace=0.55)
        axes = fig.subplots(max(1, len(rows)), cols, squeeze=False, sharex=True)
        for r, (case, discs) in enumerate(rows):
            for c, (disc, time_ms, forces) in enumerate(discs):
                ax = axes[r][c]
                for i, (tip, force) in enumerate(forces.items()):
                    ax.plot(time_ms, force, color=f"C{i % 10}", lw=0.8, label=tip)
                ax.axvline(0.0, color="0.4", ls=":", lw=0.7)
                ax.set_xlim(-window_ms, window_ms)
                ax.set_title(f"{case}: {disc}", loc="left")
                ax.set_ylabel("tip normal force [N]")
        for ax in axes[-1]:
            ax.set_xlabel("time from the disc's peak bead force [ms]")
        handles, labels = axes[0][0].get_legend_handles_labels()
        if handles:
            fig.legend(
                handles,
                labels,
                loc="upper right",
                ncol=min(8, len(labels)),
                fontsize=7,
                frameon=False,
                bbox_to_anchor=(0.99, 1.0 - 0.28 / fig.get_figheight()),
            )
        _title(fig, "Tip normal forces at the weld (0 N: the tip has left the wall)")
    return fig
