"""Is there a display an Exudyn render window can open on? Checked without touching this process.

Exudyn's renderer (GLFW on X11) aborts the whole process when it is asked to open a window without
a usable display, so every interactive tool (:func:`pig_exudyn.viz.replay.view_case`,
:func:`pig_exudyn.viz.mode_animation.view_modes`) and the Exudyn frame renderer ask
:func:`display_problem` first; it probes the X server in a child process.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Mapping

NO_DISPLAY_HINT = (
    "run it on a desktop session, with X forwarding (ssh -X), or under a virtual display "
    "(xvfb-run -a pig-exudyn view ...), or export a video with 'pig-exudyn animate'"
)

# Run in a child process: opening a display can hang or fail, and must never touch this process.
X_PROBE_SCRIPT = r"""
import ctypes, ctypes.util, sys
name = ctypes.util.find_library("X11") or "libX11.so.6"
try:
    x11 = ctypes.CDLL(name)
except OSError:
    sys.exit(3)
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
x11.XQueryExtension.argtypes = [ctypes.c_void_p, ctypes.c_char_p] + [ctypes.POINTER(ctypes.c_int)] * 3
x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
display = x11.XOpenDisplay(None)
if not display:
    sys.exit(4)
a, b, c = ctypes.c_int(), ctypes.c_int(), ctypes.c_int()
has_glx = x11.XQueryExtension(display, b"GLX", ctypes.byref(a), ctypes.byref(b), ctypes.byref(c))
x11.XCloseDisplay(display)
sys.exit(0 if has_glx else 5)
"""

#: exit code of :data:`X_PROBE_SCRIPT` -> reason (formatted with the display name)
X_PROBE_REASONS = {
    3: "libX11 is not installed",
    4: "cannot connect to the X display {display!r}",
    5: "the X display {display!r} has no OpenGL (GLX)",
}


def display_problem(environ: Mapping[str, str] | None = None, timeout: float = 10.0) -> str | None:
    """Why an Exudyn render window cannot be opened here, or None if it can.

    Exudyn's renderer (GLFW, X11) aborts the process without a display, so this checks first, in a
    child process: ``DISPLAY`` is set, an X connection opens and the server offers GLX.

    Parameters
    ----------
    environ : mapping, optional
        Environment to check (default ``os.environ``).
    timeout : float
        [s] allowed for the connection probe.

    Returns
    -------
    str or None
        One-line reason, or None when a window can open.
    """
    env = dict(os.environ if environ is None else environ)
    if sys.platform.startswith("win") or sys.platform == "darwin":
        return None  # native windowing, no X server needed
    display = env.get("DISPLAY", "")
    if not display:
        if env.get("WAYLAND_DISPLAY"):
            return "WAYLAND_DISPLAY is set but DISPLAY is not; Exudyn's renderer needs X (XWayland)"
        return "no display (DISPLAY is not set)"
    try:
        probe = subprocess.run(
            [sys.executable, "-c", X_PROBE_SCRIPT],
            env=env,
            timeout=timeout,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    except subprocess.TimeoutExpired:
        return f"the X display {display!r} did not answer within {timeout:g} s"
    if probe.returncode == 0:
        return None
    reason = X_PROBE_REASONS.get(probe.returncode, "the X display check failed (exit {code})")
    return reason.format(display=display, code=probe.returncode)
