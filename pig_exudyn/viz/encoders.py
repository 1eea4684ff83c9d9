"""Encoders of rendered frames: a looping GIF (Pillow) or an MP4 (H.264 through an ffmpeg executable).

A writer takes RGB frames (height, width, 3) of ``uint8`` one at a time (:meth:`add`) and writes its
file on :meth:`close`; :func:`writer_abort` stops one without leaving a file.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

import numpy as np
from PIL import Image

from pig_exudyn.errors import ConfigError, PigError

if TYPE_CHECKING:  # the options are only read here; weld_animation imports this module
    from pig_exudyn.viz.weld_animation import AnimationOptions


class FrameWriter(Protocol):
    """What :func:`open_writer` returns."""

    def add(self, frame: np.ndarray) -> None: ...
    def close(self) -> None: ...


#: colours the matplotlib frames use (RGB): always in the GIF palette, even if absent from frame 1
KEY_COLORS = (
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (218, 165, 32),
    (153, 153, 153),
    (77, 77, 77),
    (191, 191, 191),
    (235, 235, 235),
    (0, 0, 0),
    (255, 255, 255),
)


class GifWriter:
    """Collects frames quantised to one palette and writes a looping GIF.

    The palette comes from the first frame plus :data:`KEY_COLORS`: one palette for all frames
    lets the GIF store only what changed from frame to frame.
    """

    def __init__(self, path: Path, fps: float):
        self.path, self.duration_ms = Path(path), max(20, round(1000.0 / fps))
        self.frames = []
        self.palette = None

    def add(self, frame: np.ndarray) -> None:
        image = Image.fromarray(np.ascontiguousarray(frame, dtype=np.uint8), "RGB")
        if self.palette is None:
            swatch = np.repeat(np.array(KEY_COLORS, dtype=np.uint8)[None, :, :], 16, axis=0).repeat(16, axis=1)
            size = (max(image.width, swatch.shape[1]), image.height + swatch.shape[0])
            sample = Image.new("RGB", size, (255, 255, 255))
            sample.paste(image, (0, 0))
            sample.paste(Image.fromarray(swatch, "RGB"), (0, image.height))
            self.palette = sample.quantize(colors=255, method=Image.Quantize.MEDIANCUT)
        self.frames.append(image.quantize(palette=self.palette, dither=Image.Dither.NONE))

    def close(self) -> None:
        if not self.frames:
            raise PigError("no frames were rendered")
        first, *rest = self.frames
        first.save(self.path, save_all=True, append_images=rest, duration=self.duration_ms, loop=0, optimize=False)


def ffmpeg_executable() -> str | None:
    """An ffmpeg executable: from PATH, else the one shipped by the ``imageio-ffmpeg`` package.

    Returns
    -------
    str or None
        The path of ``ffmpeg`` on PATH, else ``imageio_ffmpeg.get_ffmpeg_exe()`` if that package is
        installed, else None.
    """
    found = shutil.which("ffmpeg")
    if found:
        return found
    try:
        import imageio_ffmpeg
    except ImportError:
        return None
    return imageio_ffmpeg.get_ffmpeg_exe()


class Mp4Writer:
    """Streams RGB frames to ffmpeg (H.264, yuv420p)."""

    def __init__(self, path: Path, fps: float, size: tuple[int, int]):
        exe = ffmpeg_executable()
        if exe is None:
            raise ConfigError(
                "MP4 needs ffmpeg: apt-get install ffmpeg, or pip install imageio-ffmpeg; or use --format gif",
                key="--format",
            )
        self.path = Path(path)
        w, h = size
        self.process = subprocess.Popen(
            [
                exe,
                "-y",
                "-loglevel",
                "error",
                "-f",
                "rawvideo",
                "-pix_fmt",
                "rgb24",
                "-s",
                f"{w}x{h}",
                "-r",
                f"{fps:g}",
                "-i",
                "-",
                "-an",
                "-c:v",
                "libx264",
                "-pix_fmt",
                "yuv420p",
                "-crf",
                "20",
                "-movflags",
                "+faststart",
                str(self.path),
            ],
            stdin=subprocess.PIPE,
            stderr=subprocess.PIPE,
        )
        self.count = 0

    def add(self, frame: np.ndarray) -> None:
        try:
            self.process.stdin.write(np.ascontiguousarray(frame, dtype=np.uint8).tobytes())
        except BrokenPipeError:
            self._finish()
        self.count += 1

    def _finish(self) -> None:
        _, err = self.process.communicate()
        if self.process.returncode != 0:
            raise PigError(f"ffmpeg failed: {err.decode(errors='replace').strip()[-300:]}")

    def close(self) -> None:
        self._finish()


def open_writer(path: Path, options: AnimationOptions) -> FrameWriter:
    """The writer of ``options.fmt`` for ``path``, at ``options.fps`` and of ``options.width x height`` [px].

    Raises
    ------
    ConfigError
        MP4 without an ffmpeg executable.
    """
    if options.fmt == "gif":
        return GifWriter(path, options.fps)
    return Mp4Writer(path, options.fps, (options.width, options.height))


def writer_abort(writer: FrameWriter) -> None:
    """Stop a writer without producing a file (ffmpeg is killed; GIF frames are dropped)."""
    process = getattr(writer, "process", None)
    if process is not None:
        process.kill()
        process.wait()
        Path(writer.path).unlink(missing_ok=True)
