"""Report figures drawn in parallel processes (report.plots.FigureWriter): the same bytes as drawn here."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter

from pig_exudyn.report import plots


def _figure(k: int) -> Figure:
    fig = Figure(figsize=(4, 2.5))
    ax = fig.add_subplot()
    t = np.linspace(0.0, 1.0, 2000)
    ax.plot(t, np.sin(2 * np.pi * (k + 1) * t), label=f"case {k}")
    ax.set_xlabel("time [s]")
    ax.legend()
    return fig


def test_figures_drawn_by_worker_processes_equal_those_drawn_here(tmp_path):
    for k in range(3):
        plots.save_figure(_figure(k), tmp_path / "here" / f"f{k}.png", 80)
    with plots.FigureWriter(workers=2) as writer:  # built and drawn in the workers
        built = [writer.draw(tmp_path / "built" / f"f{k}.png", 80, _figure, k) for k in range(3)]
    assert [p.name for p in built] == ["f0.png", "f1.png", "f2.png"]
    for k in range(3):
        assert (tmp_path / "built" / f"f{k}.png").read_bytes() == (tmp_path / "here" / f"f{k}.png").read_bytes()


def _figure_with(formatter) -> Figure:
    fig = _figure(0)
    fig.axes[0].xaxis.set_major_formatter(FuncFormatter(formatter))
    return fig


def test_data_that_cannot_be_pickled_is_built_here(tmp_path):
    # results/paper_velocity_flow: a flow trace carried a lambda, and the worker pool raised PicklingError
    with plots.FigureWriter(workers=2) as writer:
        path = writer.draw(tmp_path / "closure.png", 80, _figure_with, lambda x, _: f"{x:.1f} s")
        assert path.is_file()  # built and written at once


def test_a_worker_error_is_raised_at_the_end_of_the_block(tmp_path):
    blocked = tmp_path / "a file"
    blocked.write_text("")
    with pytest.raises(OSError):
        with plots.FigureWriter(workers=2) as writer:
            writer.draw(blocked / "f.png", 80, _figure, 0)  # its folder is a file


def test_the_default_draws_here_beside_other_threads(monkeypatch):
    # a spawned worker would import matplotlib anew; a fork beside threads is unsafe: draw here
    monkeypatch.setattr(plots.threading, "active_count", lambda: 3)
    assert plots.FigureWriter().workers == 1
    monkeypatch.setattr(plots.threading, "active_count", lambda: 1)
    monkeypatch.setattr(plots, "usable_cores", lambda: 2)
    assert plots.FigureWriter().workers == 2
