"""Pieces of the replay tools that need no solved case: frame times, options, encoders, geometry,
config records, display detection and CLI option parsing."""

from __future__ import annotations

import argparse
import math

import numpy as np
import pytest

from pig_exudyn.cli.viz import VIEWER_COMMANDS, add_viewer_commands, parse_size, parse_time
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.errors import ConfigError
from pig_exudyn.geometry import WeldBead
from pig_exudyn.viz.display import display_problem
from pig_exudyn.viz.encoders import GifWriter
from pig_exudyn.viz.exudyn_graphics import revolved_surface
from pig_exudyn.viz.frames import frame_times
from pig_exudyn.viz.replay import config_from_record
from pig_exudyn.viz.weld_animation import AnimationOptions


@pytest.fixture(scope="module")
def paper():
    return resolve_config(load_parameter_set("paper"))


# ----------------------------------------------------------------- frame times


def test_frame_times_step_and_count():
    times = frame_times(0.1, 0.2, fps=25.0, slowmo=40.0)  # 1000 frames per simulated second
    assert times.size == 101
    assert np.allclose(np.diff(times), 1e-3)
    assert times[0] == 0.1 and times[-1] == pytest.approx(0.2)


def test_frame_times_never_pass_the_end_and_keep_two_frames():
    times = frame_times(0.0, 0.0105, fps=10.0, slowmo=100.0)  # step 1 ms
    assert times.size == 11 and times[-1] <= 0.0105
    assert frame_times(0.0, 1e-6, fps=25.0, slowmo=1.0).size == 2


# ----------------------------------------------------------------- options


@pytest.mark.parametrize(
    "change, key",
    [
        ({"fmt": "avi"}, "--format"),
        ({"view": "top"}, "--view"),
        ({"renderer": "povray"}, "--renderer"),
        ({"disc": "middle"}, "--disc"),
        ({"fps": 0.0}, "--fps"),
        ({"slowmo": -2.0}, "--slowmo"),
        ({"exaggeration": 0.5}, "--exaggerate"),
        ({"width": 641}, "--width"),
        ({"height": 32}, "--height"),
        ({"t_start": 0.2, "t_end": 0.1}, "--to"),
        ({"fps": math.nan}, "--fps"),
        ({"renderer": "exudyn"}, "--renderer"),
    ],
)
def test_bad_options_name_the_cli_option(change, key):
    with pytest.raises(ConfigError, match=f"^{key}: "):
        AnimationOptions(**change).check()


def test_default_options_are_valid():
    AnimationOptions().check()


def test_parse_time_and_size():
    assert parse_time("0.25", "--from") == 0.25
    assert parse_time("250 ms", "--from") == pytest.approx(0.25)
    assert parse_time(None, "--from") is None
    with pytest.raises(ConfigError, match="--to"):
        parse_time("3 m", "--to")
    assert parse_size("640x480") == (640, 480)
    with pytest.raises(ConfigError, match="--size"):
        parse_size("640 by 480")


def test_format_and_out_suffix_must_agree_before_anything_loads(tmp_path):
    parser = argparse.ArgumentParser()
    add_viewer_commands(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(
        ["animate", str(tmp_path / "nowhere"), "--out", str(tmp_path / "a.gif"), "--format", "mp4"]
    )
    with pytest.raises(ConfigError, match="does not end in .mp4"):
        VIEWER_COMMANDS["animate"](args)


def test_missing_case_folder_is_a_config_error(tmp_path):
    parser = argparse.ArgumentParser()
    add_viewer_commands(parser.add_subparsers(dest="command", required=True))
    for argv in (["animate", str(tmp_path)], ["view", str(tmp_path)]):
        with pytest.raises(ConfigError, match="no config.json here"):
            VIEWER_COMMANDS[argv[0]](parser.parse_args(argv))


# ----------------------------------------------------------------- GIF encoder


def test_gif_writer_keeps_every_frame(tmp_path):
    from PIL import Image

    path = tmp_path / "synthetic.gif"
    writer = GifWriter(path, fps=20.0)
    for i in range(7):
        frame = np.full((40, 60, 3), 255, dtype=np.uint8)
        frame[10:20, 5 * i : 5 * i + 8] = (200, 30, 30)  # a square moving right
        writer.add(frame)
    writer.close()
    with Image.open(path) as image:
        assert image.n_frames == 7
        assert image.info["duration"] == 50
        image.seek(6)
        last = np.asarray(image.convert("RGB"))
    assert tuple(last[15, 32]) == (200, 30, 30) and tuple(last[15, 2]) == (255, 255, 255)


# ----------------------------------------------------------------- geometry


def test_bead_profile_is_the_circular_arc_of_eq_17(paper):
    w = paper.weld
    bead_height_at = WeldBead.from_config(paper).height_at  # the profile the pipe and the side view draw
    assert bead_height_at(w.position) == pytest.approx(w.height, rel=1e-12)
    assert bead_height_at(w.position + 0.5 * w.length) == pytest.approx(0.0, abs=1e-12)
    assert bead_height_at(w.position - 0.03) == 0.0
    x = np.linspace(w.position - w.length, w.position + w.length, 101)
    h = bead_height_at(x)
    assert h.shape == x.shape and np.all(h >= 0) and np.all(h <= w.height + 1e-15)
    assert np.allclose(h, h[::-1])  # symmetric about the crest


def test_revolved_surface_lies_on_the_profile():
    points, triangles = revolved_surface(
        np.array([0.0, 0.5, 1.0]), np.array([0.07, 0.06, 0.07]), (0.0, math.pi), n_phi=8
    )
    assert points.shape == (3 * 9, 3) and triangles.shape == (2 * 2 * 8, 3)
    rho = np.hypot(points[:, 1], points[:, 2])
    assert np.allclose(rho.reshape(3, 9), [[0.07], [0.06], [0.07]])
    assert np.all(points[:, 1] >= -1e-15)  # angles 0..pi: the +y half
    assert triangles.max() == len(points) - 1


# ----------------------------------------------------------------- config record


def test_config_record_round_trip(paper):
    record = {key: {"value": value, "source": "test"} for key, value in paper.flat().items()}
    assert config_from_record(record) == paper
    assert config_from_record(paper.flat()) == paper  # plain values work too


def test_config_record_of_another_version_is_refused(paper):
    record = paper.flat()
    del record["disc.rod_mass"]
    record["disc.lip_angle"] = 0.1
    with pytest.raises(ConfigError, match="lacks disc.rod_mass; has unknown disc.lip_angle"):
        config_from_record(record, source="old/config.json")


def test_config_record_value_out_of_range_names_the_file(paper):
    record = paper.flat()
    record["disc.k_radial"] = -1.0
    with pytest.raises(ConfigError, match=r"^c\.json: .*disc\.k_radial"):
        config_from_record(record, source="c.json")


# ----------------------------------------------------------------- display detection


def test_no_display_is_detected_without_touching_x():
    assert display_problem({}) == "no display (DISPLAY is not set)"
    assert "needs X (XWayland)" in display_problem({"WAYLAND_DISPLAY": "wayland-0"})


def test_unreachable_display_is_detected_in_a_child_process():
    problem = display_problem({"DISPLAY": ":93", "PATH": "/usr/bin:/bin"})
    assert problem is not None and (":93" in problem or "libX11" in problem)
