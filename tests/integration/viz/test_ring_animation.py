"""Replay of ring-disc cases (``disc.model: ancf_ring``): the rim drawn in the weld animation, in a still,
in the Exudyn graphics and in the mode animation; its per-sector tip columns. No test needs a display.

One short study (front disc through a weld at 0.1 m, 22 ms) run with ``--set disc.model=ancf_ring``:
case ``ring`` has two ring discs, case ``mixed`` a segment front disc and a ring rear disc.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pig_exudyn.cli import main
from pig_exudyn.model.ancf import ring_radius
from pig_exudyn.results.timeseries import TimeSeries, tip_columns
from pig_exudyn.viz.frames import frame_geometry, frame_times, geometry_from_points, mode_frame_points, mode_replay
from pig_exudyn.workflows.viz import AnimationOptions, animate_case, load_case

STUDY = """\
name: ring_viewer_test
parameters: paper
set: {weld.position: 0.1 m, drive.velocity: 1.5 m/s, model.coordinates: redundant}
solver: {end_time: 0.022 s}
cases:
  - {name: ring}
  - {name: mixed, set: {disc.front.model: segments}}
"""


@pytest.fixture(scope="module")
def result_dir(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("ring_viewer")
    study = root / "ring_viewer_test.yaml"
    study.write_text(STUDY)
    out = root / "result"
    assert (
        main(
            [
                "run",
                str(study),
                "--out",
                str(out),
                "--solution",
                "--no-progress",
                "--no-report",
                "--set",
                "disc.model=ancf_ring",
            ]
        )
        == 0
    )
    return out


@pytest.fixture(scope="module")
def ring_case(result_dir):
    return load_case(result_dir / "ring")


def gif_frames(path: Path) -> list[np.ndarray]:
    frames = []
    with Image.open(path) as image:
        for i in range(image.n_frames):
            image.seek(i)
            frames.append(np.asarray(image.convert("RGB")))
    return frames


def test_both_cases_carry_the_models_asked_for(result_dir, ring_case):
    assert [r.disc for r in ring_case.system.rings] == ["front", "rear"] and not ring_case.system.segments
    mixed = load_case(result_dir / "mixed")
    assert [r.disc for r in mixed.system.rings] == ["rear"]
    assert {s.disc for s in mixed.system.segments} == {"front"}


def test_sector_columns_sum_to_the_discs_normal_force(result_dir):
    for case, discs in (("ring", ("front", "rear")), ("mixed", ("rear",))):
        series = TimeSeries.read(result_dir / case / "timeseries.parquet")
        for disc in discs:
            columns = tip_columns(series.columns, disc)
            assert len(columns) == 8  # disc.segments sectors, as the segment disc has tips
            total = series[f"normal_force_{disc}_disc_n"]
            assert total.min() > 100.0
            sectors = np.sum([series[c] for c in columns], axis=0)
            np.testing.assert_allclose(sectors, total, rtol=1e-7, atol=1e-6)  # the CSV's 9 digits


def test_rim_is_drawn_at_the_contact_points(ring_case):
    cfg = ring_case.config
    start = frame_geometry(ring_case, 0.004)
    assert len(start.rims) == 2 and start.hinges.shape == (0, 3)
    for ring, rim, hinges in zip(ring_case.system.rings, start.rims, start.rim_hinges):
        assert rim.shape == (ring.mesh.n_points, 3)
        radius = np.hypot(rim[:, 1], rim[:, 2])
        # pressed onto the wall: between the free ring and the wall contact radius
        assert np.all(radius < ring_radius(cfg)) and np.all(radius > cfg.pipe.radius - cfg.contact.tip_radius - 1e-3)
        angle = np.arctan2(rim[:, 1], rim[:, 2]) % (2.0 * math.pi)  # point k at 2 pi k / M from +z towards +y
        expected = 2.0 * math.pi * np.arange(ring.mesh.n_points) / ring.mesh.n_points
        np.testing.assert_allclose(np.angle(np.exp(1j * (angle - expected))), 0.0, atol=0.02)
        np.testing.assert_allclose(np.linalg.norm(rim - hinges, axis=1), cfg.disc.rod_length, rtol=1e-9)
    # the front rim's top point is pushed in by about the bead height at the weld
    window = ring_case.summary["predicted_front_weld_window_s"]
    top = [
        np.hypot(*start.rims[0][0, 1:]) - np.hypot(*frame_geometry(ring_case, t).rims[0][0, 1:])
        for t in np.linspace(window[0], window[1], 12)
    ]
    assert 0.5 * cfg.weld.height < max(top) < 1.5 * cfg.weld.height


def test_gif_of_a_ring_case_has_the_expected_frames(result_dir, tmp_path, capsys):
    out = tmp_path / "ring.gif"
    assert (
        main(
            [
                "animate",
                str(result_dir / "ring"),
                "--out",
                str(out),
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
        == 0
    )
    assert "animation:" in capsys.readouterr().out
    frames = gif_frames(out)
    assert len(frames) == frame_times(0.012, 0.02, 25.0, 100.0).size == 21
    assert frames[0].shape == (480, 640, 3)
    assert not np.array_equal(frames[0][60:], frames[-1][60:])  # below the title the drawing changes


def test_a_pig_with_a_disc_of_each_model_animates(result_dir, tmp_path):
    for disc in ("front", "rear"):  # the zoom on the segment disc, then on the ring
        options = AnimationOptions(
            t_start=0.014, t_end=0.018, slowmo=100, renderer="matplotlib", disc=disc, width=480, height=360
        )
        result = animate_case(result_dir / "mixed", tmp_path / f"mixed_{disc}.gif", options)
        frames = gif_frames(result.path)
        assert len(frames) == result.frames == 11
        assert any(not np.array_equal(frames[0], f) for f in frames[1:])


def test_still_of_a_ring_case(result_dir, tmp_path, capsys):
    out = tmp_path / "still.png"
    assert main(["animate", str(result_dir / "ring"), "--frame", "16 ms", "--out", str(out), "--size", "640x480"]) == 0
    assert "still:" in capsys.readouterr().out
    with Image.open(out) as image:
        assert image.format == "PNG" and image.size == (640, 480)
        pixels = np.asarray(image.convert("RGB"))
    red = (pixels[..., 0] > 180) & (pixels[..., 1] < 110) & (pixels[..., 2] < 110)
    assert red.sum() > 200  # the rim's top and bottom contact points and the zoomed one


def test_exudyn_graphics_draw_one_force_arrow_per_sector(ring_case):
    from pig_exudyn.viz.exudyn_graphics import add_graphics, contact_force_graphics

    add_graphics(ring_case.system, (-0.2, 0.3), show_contact_forces=True, ring_contact=ring_case.ring_contact_at_rest)
    ring_case.set_state(ring_case.coordinates_at(0.004), 0.004)
    draw = contact_force_graphics(ring_case.system, 5e-4, ring_case.ring_contact_at_rest)
    arrows = draw(ring_case.system.mbs, 0)
    assert len(arrows) == 2 * 8  # every sector of both rims presses on the wall


def test_ring_mode_animation_moves_the_rim(ring_case, tmp_path):
    from pig_exudyn.viz.mode_animation import ModeAnimationOptions, render_mode
    from pig_exudyn.workflows.modes import compute_mode_shapes

    shapes = compute_mode_shapes(ring_case.config, "ring")
    mode = next(m for m in shapes.modes if m.kind == "rod flapping" and m.disc == "front" and m.nodal_diameter == 2)
    points = mode_frame_points(shapes, mode.order, 1e-3, 8)
    replay = mode_replay(shapes, shapes.q0)
    front = [geometry_from_points(replay, p, 0.0).rims[0] for p in points]
    axial = front[2][:, 0] - front[0][:, 0]  # the front rim's axial motion a quarter cycle on
    assert np.max(np.abs(axial)) > 0.5e-3
    assert int(np.argmax(np.abs(np.fft.rfft(axial)))) == 2  # two nodal diameters round the rim
    path = tmp_path / "mode.gif"
    count = render_mode(shapes, mode.order, path, ModeAnimationOptions(frames_per_cycle=8, width=400, height=176))
    frames = gif_frames(path)
    assert count == len(frames) == 8
    changed = [int(np.count_nonzero(np.any(f != frames[0], axis=2))) for f in frames[1:]]
    assert max(changed) > 200, changed


def test_view_of_a_ring_case_runs_through_with_exudyn_windows_suppressed(result_dir):
    """The whole viewer path (rebuild, graphics with force arrows, SolutionViewer) on a ring case, nothing opened."""
    import subprocess
    import sys
    import textwrap

    code = textwrap.dedent(f"""
        import exudyn as exu
        from pig_exudyn.viz import replay
        from pig_exudyn.workflows.viz import replay_system
        exu.special.userInterface.SuppressAll(True)
        replay.display_problem = lambda environ=None: None  # pretend a display (view_case asks it)
        replay.view_case({str(result_dir / "ring")!r}, build=replay_system, show_contact_forces=True)
        print("viewer returned")
    """)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "viewer returned" in done.stdout
