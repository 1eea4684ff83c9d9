"""Mode-shape animations (``pig-exudyn animate-modes``): files, frames, index, shapes, bad input.

One short study in a temporary folder (the paper parameter set, two cases); only its 1.5 m/s case
is linearised and animated, with few small frames.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pig_exudyn.analysis.modal import DISC_KINDS
from pig_exudyn.cli import main
from pig_exudyn.config.study import load_study
from pig_exudyn.errors import ConfigError
from pig_exudyn.simulate.linearise import LINEARISATION
from pig_exudyn.viz.encoders import ffmpeg_executable
from pig_exudyn.viz.frames import mode_coordinates, mode_frame_points, mode_replay, tracked_points
from pig_exudyn.workflows.mode_animation import (
    INDEX_JSON,
    INDEX_MD,
    drawable,
    index_markdown,
    mode_file_name,
    parse_mode_list,
)
from pig_exudyn.workflows.modes import compute_mode_shapes, compute_modes

STUDY = """\
name: mode_animation_test
parameters: paper
set: {weld.height: 2 mm, body.com_offset: 0 mm, drive.mode: paper}
cases:
  - {name: v15, set: {drive.velocity: 1.5 m/s}}
  - {name: v25, set: {drive.velocity: 2.5 m/s}}
"""
FRAMES = 8
SMALL = ["--frames-per-cycle", str(FRAMES), "--size", "400x176"]


@pytest.fixture(scope="module")
def study_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("mode_animation") / "mode_animation_test.yaml"
    path.write_text(STUDY)
    return path


@pytest.fixture(scope="module")
def config(study_file):
    return next(c.config for c in load_study(study_file).cases if c.name == "v15")


@pytest.fixture(scope="module")
def shapes(config):
    # the shipped minimal coordinates: a tree, drawn as the redundant model's bodies
    return drawable(compute_mode_shapes(config, "v15"))


@pytest.fixture(scope="module")
def disc_order(shapes) -> int:
    """The first disc mode (rod flapping, for the paper set)."""
    return next(m.order for m in shapes.modes if m.kind in DISC_KINDS)


@pytest.fixture(scope="module")
def animated(study_file, disc_order, tmp_path_factory) -> tuple[Path, list[int]]:
    out = tmp_path_factory.mktemp("animated") / "modes"
    orders = [1, disc_order]
    code = main(
        [
            "animate-modes",
            str(study_file),
            "--case",
            "v15",
            "--modes",
            ",".join(map(str, orders)),
            "--out",
            str(out),
            *SMALL,
        ]
    )
    assert code == 0
    return out, orders


def gif_frames(path: Path) -> list[np.ndarray]:
    frames = []
    with Image.open(path) as image:
        assert image.format == "GIF"
        for k in range(image.n_frames):
            image.seek(k)
            frames.append(np.asarray(image.convert("RGB"), dtype=np.int16))
    return frames


# ----------------------------------------------------------------- files and index


def test_one_gif_per_mode_with_k_frames_not_all_identical(animated):
    out, orders = animated
    gifs = sorted(out.glob("*.gif"))
    assert [p.name for p in gifs] == [mode_file_name("v15", k, "gif") for k in orders]
    for path in gifs:
        frames = gif_frames(path)
        assert len(frames) == FRAMES
        assert frames[0].shape == (176, 400, 3)
        changed = [int(np.count_nonzero(np.any(f != frames[0], axis=2))) for f in frames[1:]]
        assert max(changed) > 200, f"{path.name}: frames hardly differ ({changed})"
    assert not list(out.glob(".*")), "temporary files left behind"


def index_rows(out: Path) -> dict[int, tuple[float, str, str]]:
    """mode -> (frequency, classification, file) from the rows of modes_animation.md."""
    rows = {}
    for line in (out / INDEX_MD).read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 9 and cells[0] == "v15":
            rows[int(cells[1])] = (float(cells[2]), cells[3], re.sub(r"^\[(.*)\]\(.*\)$", r"\1", cells[4]))
    return rows


def test_index_lists_the_frequencies_of_compute_modes(animated, config):
    out, orders = animated
    reference = compute_modes(config, "v15")
    rows = index_rows(out)
    assert sorted(rows) == sorted(orders)
    for order, (frequency, label, file) in rows.items():
        mode = reference.modes[order - 1]
        assert frequency == pytest.approx(mode.frequency_hz, rel=1e-5, abs=1e-12)
        assert label == mode.label
        assert (out / file).is_file()
    record = json.loads((out / INDEX_JSON).read_text())["animations"]
    expected = [(k, reference.modes[k - 1].frequency_hz) for k in orders]
    assert [(e["mode"], e["frequency_hz"]) for e in record] == expected


def test_index_markdown_keeps_its_row_format():
    entry = {
        "file": "v15_mode12.mp4",
        "case": "v15",
        "mode": 12,
        "frequency_hz": 123456.789,
        "label": "rod flapping",
        "amplitude_m": 2.5e-4,
        "exaggeration": 40.0,
        "frames": 8,
        "section_disc": "rear",
    }
    text = index_markdown([entry])
    assert text.startswith("# Mode-shape animations\n\nEach file shows one cycle of an undamped mode")
    assert f"\n\nLinearisation: {LINEARISATION}.\n\n" in text
    assert text.endswith(
        "| case | mode | frequency [Hz] | classification | file | A [mm] | drawn x E | frames "
        "| section |\n|---|---:|---:|---|---|---:|---:|---:|---|\n"
        "| v15 | 12 | 123457 | rod flapping | [v15_mode12.mp4](v15_mode12.mp4) | 0.25 | 40 | 8 "
        "| rear disc |\n"
    )


def test_shapes_are_those_of_compute_modes(shapes, config):
    reference = compute_modes(config, "v15", sliding=False, compare_exudyn=False)
    assert [m.label for m in shapes.modes] == [m.label for m in reference.modes]
    np.testing.assert_allclose([m.frequency_hz for m in shapes.modes], reference.frequencies_hz, rtol=1e-12)
    assert shapes.vectors.shape == (shapes.q0.size, len(reference.modes))


# ----------------------------------------------------------------- the shapes drawn


def hub_relative(shapes, points: np.ndarray, disc: str) -> np.ndarray:
    """Tip and hinge positions of ``disc`` relative to its hub centre, per frame (frames, 2 n_disc, 3)."""
    _, n_body = tracked_points(mode_replay(shapes, shapes.q0))
    segments = (shapes.drawn or shapes.system).segments
    n = len(segments)
    own = [i for i, s in enumerate(segments) if s.disc == disc]
    hub_rows = [5, 6] if disc == "front" else [7, 8]  # FrameGeometry.hubs: front bottom/top, rear bottom/top
    hub = points[:, hub_rows, :].mean(axis=1)
    rows = [n_body + i for i in own] + [n_body + n + i for i in own]
    return points[:, rows, :] - hub[:, None, :]


def test_rigid_mode_only_translates_and_a_disc_mode_deforms(shapes, disc_order):
    amplitude = 1e-3
    axial = next(m.order for m in shapes.modes if m.kind == "rigid axial")
    points = mode_frame_points(shapes, axial, amplitude, FRAMES)
    moved = points - points[0]
    assert np.max(np.linalg.norm(moved, axis=2)) == pytest.approx(amplitude, rel=1e-3)  # the stated amplitude
    assert np.max(np.abs(moved[..., 1:])) < 1e-3 * amplitude  # axial only
    for disc in ("front", "rear"):
        shape = hub_relative(shapes, points, disc)
        assert np.max(np.linalg.norm(shape - shape[0], axis=2)) < 1e-3 * amplitude  # the discs keep their shape

    disc = shapes.modes[disc_order - 1].disc
    points = mode_frame_points(shapes, disc_order, amplitude, FRAMES)
    shape = hub_relative(shapes, points, "front" if disc == "both" else disc)
    assert np.max(np.linalg.norm(shape - shape[0], axis=2)) > 0.5 * amplitude


def test_frames_follow_q0_plus_a_sine_of_the_shape(shapes, disc_order):
    rows = mode_coordinates(shapes, disc_order, 1e-3, FRAMES)
    np.testing.assert_array_equal(rows[0], shapes.q0)
    delta = rows - shapes.q0
    phase = np.sin(2 * math.pi * np.arange(FRAMES) / FRAMES)
    k = int(np.argmax(np.abs(delta[FRAMES // 4])))
    np.testing.assert_allclose(delta[:, k] / delta[FRAMES // 4, k], phase, atol=1e-12)


def test_mp4_and_an_index_that_collects_runs(study_file, tmp_path):
    if ffmpeg_executable() is None:
        pytest.skip("no ffmpeg")
    out = tmp_path / "modes"
    common = [
        "animate-modes",
        str(study_file),
        "--case",
        "v15",
        "--modes",
        "3",
        "--out",
        str(out),
        "--frames-per-cycle",
        "4",
        "--size",
        "320x140",
    ]
    assert main(common) == 0
    assert main(common + ["--format", "mp4"]) == 0
    mp4 = out / mode_file_name("v15", 3, "mp4")
    assert mp4.read_bytes()[4:8] == b"ftyp"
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
                "stream=nb_read_frames",
                "-of",
                "csv=p=0",
                str(mp4),
            ],
            capture_output=True,
            text=True,
        )
        assert probe.stdout.strip() == "4"
    files = [e["file"] for e in json.loads((out / INDEX_JSON).read_text())["animations"]]
    assert files == [mode_file_name("v15", 3, "gif"), mode_file_name("v15", 3, "mp4")]
    assert all(f in (out / INDEX_MD).read_text() for f in files)


# ----------------------------------------------------------------- bad input


def test_parse_mode_list():
    assert parse_mode_list("1, 3,5-7,3") == [1, 3, 5, 6, 7]
    for bad in ("", "a", "0", "3-1", "1,,2"):
        with pytest.raises(ConfigError):
            parse_mode_list(bad)


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--case", "nope"], "'nope' is not a case"),
        (["--case", "v15", "--modes", "2,99"], "mode 99 is out of range"),
        (["--case", "v15", "--first", "500"], "500 is out of range"),
        (["--case", "v15", "--modes", "1-x"], "not a list of mode numbers"),
        (["--case", "v15", "--modes", "1", "--first", "2"], "either --modes or --first"),
        (["--case", "v15", "--amplitude", "1"], "has no unit"),
        (["--case", "v15", "--amplitude", "5 cm"], "out of range"),
        (["--case", "v15", "--frames-per-cycle", "2"], "out of range"),
    ],
)
def test_bad_input_exits_2_with_one_line(study_file, tmp_path, capsys, extra, message):
    out = tmp_path / "modes"
    assert main(["animate-modes", str(study_file), "--out", str(out), *extra]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("pig-exudyn: error:") and message in err[0], err
    assert not out.exists()


def test_the_installed_command_reports_an_unknown_case_in_one_line(study_file, tmp_path):
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "pig_exudyn.cli",
            "animate-modes",
            str(study_file),
            "--case",
            "v99",
            "--out",
            str(tmp_path / "x"),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert "v15, v25" in done.stderr


# ----------------------------------------------------------------- interactive AnimateModes

_INTERACTIVE_IN_CHILD = """
import sys
from pig_exudyn.cli import main
sys.exit(main(["animate-modes", {study!r}, "--case", "velocity-1.5m_s", "--interactive"]))
"""


def test_interactive_mode_viewer_without_a_display_exits_2_with_one_line(studies_dir):
    study = str(studies_dir / "paper_velocity.yaml")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    done = subprocess.run(
        [sys.executable, "-c", _INTERACTIVE_IN_CHILD.format(study=study)],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 2, done.stderr  # not an abort (SIGABRT) from a window opened headless
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "cannot open the mode viewer" in lines[0], lines


def test_interactive_mode_viewer_runs_through_with_exudyn_windows_suppressed(studies_dir):
    study = str(studies_dir / "paper_velocity.yaml")
    code = textwrap.dedent(f"""
        import exudyn as exu
        from pig_exudyn.viz import mode_animation
        from pig_exudyn.cli import main
        exu.special.userInterface.SuppressAll(True)
        # pretend a display (view_modes asks it); nothing opens
        mode_animation.display_problem = lambda environ=None: None
        code = main(["animate-modes", {study!r}, "--case", "velocity-1.5m_s", "--interactive"])
        print("returned", code)
    """)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "returned 0" in done.stdout
