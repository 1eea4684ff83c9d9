"""Replay of a solved case: solution-file round trip, refusal of a foreign file, viewer without a
display, headless animations (GIF, MP4, Exudyn renderer under Xvfb). No test needs a display."""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from pig_exudyn.cli import main
from pig_exudyn.cli.viz import VIEWER_COMMANDS, add_viewer_commands
from pig_exudyn.errors import ConfigError
from pig_exudyn.results.timeseries import TimeSeries
from pig_exudyn.viz.encoders import ffmpeg_executable
from pig_exudyn.viz.frames import frame_geometry, frame_times
from pig_exudyn.workflows.viz import AnimationOptions, animate_case, load_case

STUDY = """\
name: viewer_test
parameters: paper
set: {weld.position: 0.1 m, drive.velocity: 1.5 m/s}
solver: {end_time: 0.026 s}
cases:
  - {name: v15}
"""


@pytest.fixture(scope="module")
def case_dir(tmp_path_factory) -> Path:
    """A 26 ms case whose front disc passes a weld at 0.1 m, with its solution file."""
    root = tmp_path_factory.mktemp("viewer")
    study = root / "viewer_test.yaml"
    study.write_text(STUDY)
    out = root / "result"
    assert main(["run", str(study), "--out", str(out), "--solution", "--no-progress"]) == 0
    return out / "v15"


@pytest.fixture(scope="module")
def replay(case_dir):
    return load_case(case_dir)


def viewer_cli(argv: list[str]) -> int:
    """The viewer subcommands on a parser of their own, with the main CLI's error handling."""
    parser = argparse.ArgumentParser(prog="pig-exudyn")
    add_viewer_commands(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args([str(a) for a in argv])
    try:
        return VIEWER_COMMANDS[args.command](args)
    except ConfigError as exc:
        print(f"pig-exudyn: error: {exc}", file=sys.stderr)
        return 2


def copy_case(case_dir: Path, tmp_path: Path, **config_changes) -> Path:
    """A copy of the case folder with some config.json values changed (SI)."""
    copy = tmp_path / "study" / case_dir.name
    shutil.copytree(case_dir, copy)
    record = json.loads((copy / "config.json").read_text())
    for key, value in config_changes.items():
        record[key]["value"] = value
    (copy / "config.json").write_text(json.dumps(record))
    # a folder without its record's file digests (as written before them): its config.json is read as it
    # is, so the solution file's own checks are what refuses it (with the record, the digest would)
    (copy / "case.json").unlink(missing_ok=True)
    return copy


# ----------------------------------------------------------------- round trip


def test_solution_coordinates_match_the_sensors_of_the_same_run(case_dir, replay):
    series = TimeSeries.read(case_dir / "timeseries.parquet")
    cfg = replay.config
    data = replay.solution["data"]
    assert data.shape[1] == 1 + replay.system.mbs.systemData.ODE2Size()
    for t in (0.004, 0.012, 0.024):
        row = int(np.argmin(np.abs(data[:, 0] - t)))
        k = int(np.argmin(np.abs(series.time - data[row, 0])))
        assert series.time[k] == pytest.approx(data[row, 0], abs=1e-9)
        # the CSV holds the centre of mass; the body node sits there, at reference x = com_offset
        stored = cfg.body.com_offset + data[row, 1]
        assert stored == pytest.approx(series["axial_position_m"][k], abs=2e-9)  # CSV has 9 digits
        # the same through the rebuilt system's state (the drawing path)
        geometry = frame_geometry(replay, float(data[row, 0]))
        centre = geometry.body_x + cfg.body.com_offset  # drawn point: the geometric centre
        assert centre == pytest.approx(series["axial_position_m"][k], abs=2e-9)


@pytest.mark.slow  # a run of its own (~27 s); the pose mapping has its unit test (tests/unit/model/test_tree.py)
def test_a_minimal_coordinate_case_is_drawn_as_bodies_where_its_tips_were(tmp_path):
    """The tree's 38 stored coordinates become the redundant model's bodies: their tips where the run's
    tip normal forces say the tips were (pressed into the wall by the interference)."""
    import exudyn as exu

    study = tmp_path / "tree.yaml"
    study.write_text(STUDY.replace("drive.velocity: 1.5 m/s", "drive.velocity: 1.5 m/s, model.coordinates: minimal"))
    assert main(["run", str(study), "--out", str(tmp_path / "result"), "--solution", "--no-progress"]) == 0
    case = load_case(tmp_path / "result" / "v15")
    assert int(case.solution["columnsExported"][0]) == case.system.mbs.systemData.ODE2Size() == 198
    cfg = case.config
    series = TimeSeries.read(tmp_path / "result" / "v15" / "timeseries.parquet")
    t = 0.002  # steady sliding, before the front disc reaches the bead
    case.set_state(case.coordinates_at(t), t)
    mbs, visual = case.system.mbs, exu.ConfigurationType.Visualization
    tip = [0.0, 0.5 * cfg.disc.rod_length, 0.0]
    rho = [
        np.hypot(
            *mbs.GetObjectOutputBody(s.rod, exu.OutputVariableType.Position, localPosition=tip, configuration=visual)[
                1:
            ]
        )
        for s in case.system.segments
    ]
    penetration = np.array(rho) + cfg.contact.tip_radius - cfg.pipe.radius
    k = int(np.argmin(np.abs(series.time - t)))
    forces = [
        series[f"tip_normal_force_{s.disc}_{i % cfg.disc.segments}_n"][k] for i, s in enumerate(case.system.segments)
    ]
    assert np.all(penetration > 0.0) and np.all(np.array(forces) > 0.0)
    # the penalty law's elastic part (the tips slide steadily: no penetration rate)
    np.testing.assert_allclose(penetration, np.array(forces) / cfg.contact.stiffness, rtol=0.02)


def test_first_row_is_the_preloaded_state_and_the_pig_moves(replay):
    times = replay.times
    assert times[0] == 0.0 and times[-1] == pytest.approx(0.026)
    # output.solution_write_period (2e-4 s) of the paper set where the steps are finer (the weld_windows
    # schedule's fine and coarse stretches), one row per step where they are longer (its outer step)
    gaps = np.diff(times)
    assert np.median(gaps) == pytest.approx(2e-4)
    assert np.all(gaps <= replay.config.solver.outer_step + 1e-12)
    travel = replay.solution["data"][-1, 1] - replay.solution["data"][0, 1]
    assert travel == pytest.approx(1.5 * 0.026, rel=0.05)


def test_a_file_with_another_coordinate_count_is_refused(case_dir, tmp_path):
    other = copy_case(case_dir, tmp_path, **{"disc.segments": 6})
    with pytest.raises(ConfigError, match="holds 38 position coordinates but the rebuilt system has 30"):
        load_case(other)


def test_a_file_from_another_preload_is_refused(case_dir, tmp_path):
    other = copy_case(case_dir, tmp_path, **{"body.mass": 3.3})
    with pytest.raises(ConfigError, match="first row differs from the rebuilt preloaded state"):
        load_case(other)


def test_a_study_folder_is_refused_with_its_case_names(case_dir, capsys):
    assert viewer_cli(["view", case_dir.parent]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "this is a study folder, give one of its cases: v15" in err[0]


# ----------------------------------------------------------------- viewer without a display

VIEW_IN_CHILD = textwrap.dedent("""
    import argparse, sys
    from pig_exudyn.cli.viz import VIEWER_COMMANDS, add_viewer_commands
    from pig_exudyn.errors import ConfigError
    parser = argparse.ArgumentParser(prog="pig-exudyn")
    add_viewer_commands(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(["view", {case!r}])
    try:
        sys.exit(VIEWER_COMMANDS[args.command](args))
    except ConfigError as exc:
        print(f"pig-exudyn: error: {{exc}}", file=sys.stderr)
        sys.exit(2)
""")


@pytest.mark.parametrize(
    "env_change, message",
    [
        ({"DISPLAY": None, "WAYLAND_DISPLAY": None}, "no display (DISPLAY is not set)"),
        ({"DISPLAY": ":97", "WAYLAND_DISPLAY": None}, "cannot connect to the X display ':97'"),
    ],
    ids=["unset", "unreachable"],
)
def test_view_without_a_display_exits_2_with_one_line(case_dir, env_change, message):
    import os

    env = dict(os.environ)
    for key, value in env_change.items():
        env.pop(key, None) if value is None else env.__setitem__(key, value)
    code = VIEW_IN_CHILD.format(case=str(case_dir))
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 2, done.stderr  # not -6 (SIGABRT) or 134: the process was not aborted
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, lines
    assert message in lines[0]
    assert "xvfb-run" in lines[0] and "pig-exudyn animate" in lines[0]


def test_view_runs_through_with_exudyn_windows_suppressed(case_dir):
    """The whole viewer path (rebuild, graphics, settings, SolutionViewer) with Exudyn's UI suppressed."""
    code = textwrap.dedent(f"""
        import exudyn as exu
        from pig_exudyn.viz import replay
        from pig_exudyn.workflows.viz import replay_system
        exu.special.userInterface.SuppressAll(True)
        replay.display_problem = lambda environ=None: None  # pretend a display (view_case asks it); nothing opens
        replay.view_case({str(case_dir)!r}, build=replay_system, show_contact_forces=True)
        print("viewer returned")
    """)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "viewer returned" in done.stdout


# ----------------------------------------------------------------- animations


def gif_frames(path: Path) -> list[np.ndarray]:
    from PIL import Image

    frames = []
    with Image.open(path) as image:
        for i in range(image.n_frames):
            image.seek(i)
            frames.append(np.asarray(image.convert("RGB")))
    return frames


def test_gif_of_the_weld_passage_has_the_expected_frames(case_dir, tmp_path, capsys):
    out = tmp_path / "weld.gif"
    code = viewer_cli(
        [
            "animate",
            case_dir,
            "--out",
            out,
            "--from",
            "12 ms",
            "--to",
            "0.02",
            "--slowmo",
            "100",
            "--renderer",
            "matplotlib",
            "--size",
            "640x480",
        ]
    )
    assert code == 0
    assert "animation:" in capsys.readouterr().out
    expected = frame_times(0.012, 0.02, 25.0, 100.0)
    assert expected.size == 21
    frames = gif_frames(out)
    assert len(frames) == expected.size
    assert frames[0].shape == (480, 640, 3)
    assert any(not np.array_equal(frames[0], f) for f in frames[1:])
    # below the title, the drawing itself changes: the PIG moves and the disc meets the bead
    assert not np.array_equal(frames[0][60:], frames[-1][60:])


def test_default_window_is_the_front_disc_weld_passage(replay, case_dir, tmp_path):
    result = animate_case(
        case_dir, tmp_path / "default.gif", AnimationOptions(renderer="matplotlib", view="zoom", width=320, height=240)
    )
    window = replay.summary["predicted_front_weld_window_s"]
    assert result.t_start < window[0] and result.t_end > window[1] - 2e-4
    assert result.t_end - result.t_start < 3.0 * (window[1] - window[0])
    assert result.slowmo == pytest.approx(1.0 / (25.0 * 2e-4))  # one frame per stored row
    assert len(gif_frames(result.path)) == result.frames


def test_zoomed_tip_is_pushed_in_by_the_bead(replay):
    """The front disc's top tip moves radially inwards by about the bead height at the weld."""
    seg = next(i for i, s in enumerate(replay.system.segments) if s.disc == "front" and s.angle == 0.0)
    before = frame_geometry(replay, 0.004).tips[seg]
    window = replay.summary["predicted_front_weld_window_s"]
    lifts = [
        np.hypot(*before[1:]) - np.hypot(*frame_geometry(replay, t).tips[seg][1:])
        for t in np.linspace(window[0], window[1], 12)
    ]
    assert 0.5 * replay.config.weld.height < max(lifts) < 1.5 * replay.config.weld.height


def test_frame_writes_one_png_titled_with_the_key_parameters(case_dir, replay, tmp_path, capsys):
    from PIL import Image

    from pig_exudyn.viz.renderers import key_parameters

    out = tmp_path / "still.png"
    assert viewer_cli(["animate", case_dir, "--frame", "15 ms", "--out", out, "--size", "640x480"]) == 0
    assert "still:" in capsys.readouterr().out
    with Image.open(out) as image:
        assert image.format == "PNG" and image.size == (640, 480)
    caption = key_parameters(replay.config)
    assert caption.startswith("v = 1.5 m/s  CoM +0 mm  weld 2 x 10 mm  k1 = 50 N/mm")
    assert caption.endswith(f"generalized-alpha, h = {replay.config.solver.step:g} s")  # the shipped 1.25e-05 s
    assert viewer_cli(["animate", case_dir, "--frame", "0.5", "--out", out]) == 2
    assert "--frame: 0.5 s is out of range" in capsys.readouterr().err
    assert viewer_cli(["animate", case_dir, "--frame", "0.01", "--out", tmp_path / "still.gif"]) == 2
    assert "must end in .png" in capsys.readouterr().err


def test_bad_animation_options_exit_2(case_dir, tmp_path, capsys):
    assert viewer_cli(["animate", case_dir, "--from", "0.5", "--renderer", "matplotlib"]) == 2
    assert "--from: 0.5 s is out of range; the solution holds 0 s to 0.026 s" in capsys.readouterr().err
    assert viewer_cli(["animate", case_dir, "--out", tmp_path / "x.mp4", "--format", "gif"]) == 2
    assert "does not end in .gif" in capsys.readouterr().err


@pytest.mark.skipif(ffmpeg_executable() is None, reason="no ffmpeg (apt-get install ffmpeg)")
def test_mp4_is_a_valid_video_with_the_expected_frames(case_dir, tmp_path):
    out = tmp_path / "weld.mp4"
    options = AnimationOptions(
        t_start=0.014, t_end=0.018, slowmo=100, fmt="mp4", renderer="matplotlib", view="side", width=480, height=360
    )
    result = animate_case(case_dir, out, options)
    assert result.frames == frame_times(0.014, 0.018, 25.0, 100.0).size == 11
    assert out.read_bytes()[4:8] == b"ftyp"
    ffprobe = shutil.which("ffprobe")
    if ffprobe:
        probe = subprocess.run(
            [
                ffprobe,
                "-v",
                "error",
                "-count_frames",
                "-select_streams",
                "v:0",
                "-show_entries",
                "stream=nb_read_frames,width,height",
                "-of",
                "json",
                str(out),
            ],
            capture_output=True,
            text=True,
            check=True,
        )
        stream = json.loads(probe.stdout)["streams"][0]
        assert (int(stream["nb_read_frames"]), stream["width"], stream["height"]) == (11, 480, 360)


def _exudyn_can_render() -> bool:
    from pig_exudyn.viz.display import display_problem

    return display_problem() is None or shutil.which("xvfb-run") is not None


@pytest.mark.skipif(not _exudyn_can_render(), reason="neither a display nor xvfb-run (apt-get install xvfb)")
def test_exudyn_renderer_under_xvfb(case_dir, tmp_path):
    options = AnimationOptions(
        t_start=0.012, t_end=0.016, slowmo=100, renderer="exudyn", view="side", width=480, height=360
    )
    result = animate_case(case_dir, tmp_path / "exudyn.gif", options)
    assert result.renderer == "exudyn"
    frames = gif_frames(result.path)
    assert len(frames) == result.frames == 11
    assert frames[0].shape == (360, 480, 3)
    assert not np.array_equal(frames[0], frames[-1])


def test_auto_renderer_falls_back_to_matplotlib_without_opengl(case_dir, tmp_path, monkeypatch):
    from pig_exudyn.viz import exudyn_renderer

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr(exudyn_renderer.shutil, "which", lambda name: None)  # no xvfb-run
    options = AnimationOptions(
        t_start=0.012, t_end=0.013, slowmo=250, renderer="auto", view="zoom", width=320, height=240
    )
    result = animate_case(case_dir, tmp_path / "auto.gif", options)
    assert result.renderer == "matplotlib" and result.frames == 7
    with pytest.raises(ConfigError, match="--renderer: the Exudyn renderer cannot run here"):
        animate_case(case_dir, tmp_path / "exudyn.gif", AnimationOptions(renderer="exudyn", view="zoom"))


# ----------------------------------------------------------------- text that fits, events to centre on


def drawn_tick_labels(axis) -> list:
    """The tick labels an axis draws: those of the ticks inside its view (the others are not drawn)."""
    lo, hi = sorted(axis.get_view_interval())
    pad = 1e-9 * (hi - lo)
    ticks = axis.get_major_ticks()
    return [t.label1 for t in ticks if lo - pad <= t.get_loc() <= hi + pad and t.label1.get_visible()]


def frame_texts(figure) -> dict:
    """Window extents [px] of every text of a frame: the title, and per axes its title, axis labels,
    drawn tick labels and notes."""
    renderer = figure.canvas.get_renderer()
    named = [("title", figure._suptitle)]
    for k, ax in enumerate(figure.axes):
        named += [(f"axes {k} title", ax.title), (f"axes {k} x label", ax.xaxis.label)]
        named += [(f"axes {k} y label", ax.yaxis.label)]
        named += [(f"axes {k} x tick {i}", t) for i, t in enumerate(drawn_tick_labels(ax.xaxis))]
        named += [(f"axes {k} y tick {i}", t) for i, t in enumerate(drawn_tick_labels(ax.yaxis))]
        named += [(f"axes {k} note {i}", t) for i, t in enumerate(ax.texts)]
    return {name: text.get_window_extent(renderer) for name, text in named if text.get_text()}


@pytest.mark.parametrize("view", ["both", "side"])
def test_title_and_labels_fit_a_640x480_frame(replay, case_dir, view):
    """At the docs' --size 640x480 no text leaves the frame and no two texts overlap (matplotlib Agg's
    window extents); the title keeps the case, the time and every key parameter."""
    import itertools

    from pig_exudyn.results.timeseries import read_case_series
    from pig_exudyn.viz.renderers import MatplotlibRenderer, key_parameters

    options = AnimationOptions(renderer="matplotlib", view=view, width=640, height=480)
    renderer = MatplotlibRenderer(replay, options, read_case_series(case_dir), (0.012, 0.02))
    try:
        image = renderer.render(0.0188)
        figure, boxes = renderer.figure, frame_texts(renderer.figure)
        assert image.shape == (480, 640, 3) and len(boxes) > 12
        outside = [n for n, b in boxes.items() if b.x0 < 0 or b.y0 < 0 or b.x1 > 640 or b.y1 > 480]
        assert not outside, outside
        overlapping = [(a, b) for (a, p), (b, q) in itertools.combinations(boxes.items(), 2) if p.overlaps(q)]
        assert not overlapping, overlapping
        for ax in figure.axes:  # a note (the zoom's force) stays inside its own axes
            box = ax.get_window_extent(figure.canvas.get_renderer())
            for text in ax.texts:
                note = text.get_window_extent(figure.canvas.get_renderer())
                assert box.x0 <= note.x0 and note.x1 <= box.x1 and box.y0 <= note.y0 and note.y1 <= box.y1
        title = figure._suptitle.get_text()
        assert "v15" in title and "18.80 ms" in title
        assert all(part in title for part in key_parameters(replay.config).split("  "))
    finally:
        renderer.close()


def wall_bumps(line, radius: float, scale: float = 1.0) -> list[tuple[float, float]]:
    """(crest x [m], height [m]) of each bump of a drawn wall line ``radius - scale * height``."""
    x, height = line.get_xdata(), (radius - line.get_ydata()) / scale
    up = np.flatnonzero(np.diff(np.r_[0, (height > 1e-12).astype(int), 0]))
    return [(x[a + np.argmax(height[a:b])], height[a:b].max()) for a, b in zip(up[::2], up[1::2])]


def test_the_renderer_draws_every_bead_of_a_train(replay):
    """Side view: a bump and a crest line at each bead in the drawn pipe (not the far one), none between;
    zoom: both beads in its window. The stored run is drawn against the train's wall (drawing only)."""
    import dataclasses

    from pig_exudyn.viz.renderers import MatplotlibRenderer

    train = ((0.1, 0.002), (0.116, 0.002), (0.3, 0.0025), (1.5, 0.002))
    case = dataclasses.replace(replay, config=replay.config.replace(**{"weld.train": train}))
    options = AnimationOptions(renderer="matplotlib", width=640, height=480)
    renderer = MatplotlibRenderer(case, options, None, (0.012, 0.02))
    try:
        renderer.render(0.0188)
        side, zoom, r = renderer.side_ax, renderer.zoom_ax, replay.config.pipe.radius
        found = wall_bumps(side.lines[0], r, options.exaggeration)
        assert [round(x, 4) for x, _ in found] == [0.1, 0.116, 0.3]  # 1.5 m lies past the drawn pipe
        assert [h for _, h in found] == pytest.approx([0.002, 0.002, 0.0025], rel=1e-3)
        crest_lines = sorted(line.get_xdata()[0] for line in side.lines if line.get_linestyle() == ":")
        assert crest_lines == pytest.approx([0.1, 0.116, 0.3])
        assert side.get_xlim()[1] < 1.0
        assert [round(x, 3) for x, _ in wall_bumps(zoom.lines[0], r)] == [0.1, 0.116]
    finally:
        renderer.close()


def test_the_renderer_draws_a_single_bead_as_before(replay):
    """The one bead's wall lines: sampled and shaped as the one-bead drawing had them, value for value."""
    from pig_exudyn.geometry import WeldBead
    from pig_exudyn.viz.renderers import MatplotlibRenderer
    from pig_exudyn.viz.replay import pipe_extent

    options = AnimationOptions(renderer="matplotlib", width=640, height=480)
    renderer = MatplotlibRenderer(replay, options, None, (0.012, 0.02))
    try:
        cfg, e = replay.config, options.exaggeration
        w, r, bead = cfg.weld, cfg.pipe.radius, WeldBead.from_config(cfg)
        lo, hi = pipe_extent(replay)
        x = np.union1d(np.linspace(lo, hi, 200), np.linspace(w.position - w.length, w.position + w.length, 101))
        side = renderer.side_ax.lines
        assert np.array_equal(side[0].get_xdata(), x) and np.array_equal(side[0].get_ydata(), r - e * bead.height_at(x))
        assert np.array_equal(side[1].get_ydata(), -(r - e * bead.height_at(x)))
        assert [line.get_xdata()[0] for line in side if line.get_linestyle() == ":"] == [w.position]
        half = max(2.0 * w.length, 0.02)
        xz = np.linspace(w.position - half, w.position + half, 800)
        assert np.array_equal(renderer.zoom_ax.lines[0].get_ydata(), r - bead.height_at(xz))
    finally:
        renderer.close()


def test_still_and_clip_centred_on_the_front_disc_at_the_bead(case_dir, replay, tmp_path, capsys):
    entry = replay.summary
    touch, peak = entry["front_disc_bead_first_touch_s"], entry["front_disc_bead_peak_force_time_s"]
    assert 0.0 < touch < peak < entry["front_disc_bead_last_touch_s"] < 0.026  # the front disc crossed in the run
    out = tmp_path / "peak.png"
    assert viewer_cli(["animate", case_dir, "--at", "front-peak", "--frame", "--out", out, "--size", "320x240"]) == 0
    assert f"(t = {peak:.4f} s, front-peak, matplotlib)" in capsys.readouterr().out and out.is_file()
    gif = tmp_path / "touch.gif"
    argv = ["animate", case_dir, "--at", "front-touch", "--out", gif, "--view", "zoom", "--size", "320x240"]
    assert viewer_cli([*argv, "--renderer", "matplotlib", "--slowmo", "10"]) == 0  # a frame every 4 ms: 6 frames
    printed = capsys.readouterr().out
    assert f"centred on front-touch at {touch:.4f} s" in printed
    start, end = (float(t) for t in printed.split("t = ")[1].split(" s")[0].split("-"))
    frame_step = 1.0 / (25.0 * 10.0)  # [s] of simulated time between frames at 25 fps, slow motion x10
    assert abs(0.5 * (start + end) - touch) <= 0.5 * frame_step + 1e-4  # the last frame: not after the window's end
    assert viewer_cli(["animate", case_dir, "--at", "rear-touch", "--frame", "--out", out]) == 2
    assert "--at: the rear disc never touched the bead in this run" in capsys.readouterr().err
