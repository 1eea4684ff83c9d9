"""The child process of one task (``python -m pig_exudyn.workflows.worker_process``).

Protocol with :func:`pig_exudyn.workflows.executor.run_isolated`: the parent writes one frame to
the child's stdin (8-byte big-endian length, then a pickle of ``(sys.path, task)`` with ``task`` a
pickle of ``(fn, args, kwargs, wants_progress)``) and keeps stdin open. The child answers on its
original stdout with frames ``(kind, value, text)``: any number of ``("progress", value, "")``,
then one ``("result", value, "")`` or ``("error", exception or None, traceback text)``.

Anything else the task prints - Python or C code, Exudyn's solver banners - goes to stderr, which
the parent keeps for the reason of a crash; ``faulthandler`` writes a fatal error's stack there.
When stdin reaches its end (the parent died or gave up on the task) the child exits at once.
"""

from __future__ import annotations

import faulthandler
import os
import pickle
import struct
import sys
import threading
import traceback

_HEADER = struct.Struct("!Q")
_EXIT_PARENT_GONE = 75  #: exit code when the parent closed stdin before the task ended


def _read_exactly(stream, size: int) -> bytes:
    data = b""
    while len(data) < size:
        chunk = stream.read(size - len(data))
        if not chunk:
            os._exit(_EXIT_PARENT_GONE)
        data += chunk
    return data


def _watch_parent(stream) -> None:
    """Exit as soon as stdin closes: the parent is gone (killed, or it stopped this task)."""
    while stream.read(65536):
        pass
    os._exit(_EXIT_PARENT_GONE)


class _Channel:
    """Frames to the parent on the original stdout."""

    def __init__(self, fd: int):
        self.stream = os.fdopen(fd, "wb")
        self.lock = threading.Lock()

    def send(self, kind: str, value, text: str = "") -> None:
        try:
            body = pickle.dumps((kind, value, text), protocol=pickle.HIGHEST_PROTOCOL)
        except Exception as exc:  # an unpicklable result or exception: send its text
            body = pickle.dumps(("error", None, f"{kind} could not be sent back: {type(exc).__name__}: {exc}\n{text}"))
        with self.lock:
            self.stream.write(_HEADER.pack(len(body)) + body)
            self.stream.flush()


def main() -> None:
    channel = _Channel(os.dup(1))
    os.dup2(2, 1)  # prints of the task (Python and C) go to stderr, never into the frames
    faulthandler.enable()
    stdin = sys.stdin.buffer
    size = _HEADER.unpack(_read_exactly(stdin, _HEADER.size))[0]
    parent_path, task = pickle.loads(_read_exactly(stdin, size))
    sys.path[:] = list(dict.fromkeys([*parent_path, *sys.path]))
    threading.Thread(target=_watch_parent, args=(stdin,), daemon=True).start()
    try:
        fn, args, kwargs, wants_progress = pickle.loads(task)
        if wants_progress:
            kwargs["progress"] = lambda value: channel.send("progress", value)
        channel.send("result", fn(*args, **kwargs))
    except BaseException as exc:  # the parent decides what a failure means
        channel.send("error", exc, "".join(traceback.format_exception(exc)))
    sys.stderr.flush()
    os._exit(0)  # no interpreter teardown: nothing is left to do, and a C library may hang in it


if __name__ == "__main__":
    main()
