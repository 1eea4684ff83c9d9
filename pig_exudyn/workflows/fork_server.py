"""A warm parent for the task processes: each task a fresh fork of an interpreter that has imported the package.

A task of :func:`pig_exudyn.workflows.executor.run_isolated` runs in a process of its own, so no
Exudyn state is shared between cases and a crash takes only its task down. A fresh interpreter pays
its imports first - numpy, SciPy's signal package, Exudyn, numba's compiled kernels: about 4 s of
an 8 s weld passage, measured on a line's passages. The fork server pays them once: it is started
by an executor (``python -m pig_exudyn.workflows.fork_server SOCKET``), imports :data:`PRELOAD`,
and then, for each task, forks a child from that warm state. The child is as fresh as an
interpreter started anew - the server never builds a system, solves or opens a result - and is
isolated as before: its own process group, its own pipes, killed alone.

Protocol. The server listens on a Unix socket. For each task a client connects and sends one
message with three file descriptors (the child's stdin, stdout and stderr, ``socket.send_fds``) and
the task's name as text; the server forks, and answers on the same connection with the child's
process id, then - when the child has ended - its exit code (``os.waitstatus_to_exitcode``: negative
for a signal), each as 8 signed big-endian bytes. The child then speaks
:mod:`pig_exudyn.workflows.worker_process`'s protocol on its pipes. The server exits when its own
stdin reaches end of file: the executor that started it is gone (its children watch their own stdin
and exit too).

Only POSIX systems fork; elsewhere the executor starts a fresh interpreter per task.
"""

from __future__ import annotations

import importlib
import os
import select
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time

#: what a task imports: loaded once by the server, inherited by every child
PRELOAD = (
    "numpy",
    "scipy.signal",
    "exudyn",
    "pig_exudyn.workflows.study",
    "pig_exudyn.workflows.worker_process",
    "pig_exudyn.simulate.run",
    "pig_exudyn.analysis.metrics",
    "pig_exudyn.model.builder",
    "pig_exudyn.results.timeseries",
    "pyarrow.parquet",
    "pandas",  # pyarrow's table conversion imports it (0.8 s)
)
READY = b"ready\n"  #: the server's one line on stdout once its imports are done
ANSWER = struct.Struct("!q")  #: a process id, then an exit code
_REAP_EVERY_S = 0.02  #: [s] how often ended children are reaped and reported
_NAME_BYTES = 4096
_REQUEST_TAG = b"T"  #: the first byte of a request, before the task's name


def preload(modules=PRELOAD) -> None:
    """Import ``modules`` (each that can be imported: a missing optional one is skipped), then start numba.

    Numba builds its compiler's target (LLVM, its type registries) at the first kernel it compiles or
    loads from its cache - about 0.9 s a process. One tiny kernel compiled here builds it once for
    every child; the package's own kernels are still loaded (from numba's cache) by the task that
    calls them, so a child runs exactly the code a fresh interpreter would.
    """
    for name in modules:
        try:
            importlib.import_module(name)
        except ImportError:
            pass
    try:
        import numba
    except ImportError:
        return
    numba.njit(cache=False)(_one_more)(1.0)


def _one_more(x: float) -> float:
    return x + 1.0


def serve(path: str) -> None:
    """Listen on the Unix socket ``path``; fork a child per request until stdin closes.

    Parameters
    ----------
    path : str
        The socket's path (its folder private to the executor that started this process).
    """
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(path)
    listener.listen(64)
    os.write(1, READY)
    children: dict[int, socket.socket] = {}
    while True:
        ready, _, _ = select.select([listener, 0], [], [], _REAP_EVERY_S)
        if 0 in ready and not os.read(0, 4096):
            return  # the executor is gone: its children watch their own stdin
        if listener in ready:
            connection, _ = listener.accept()
            pid = _fork_task(connection, listener)
            if pid:
                children[pid] = connection
        _reap(children)


def _fork_task(connection: socket.socket, listener: socket.socket) -> int:
    """Receive one request on ``connection`` and fork its child; returns the child's pid (0: a bad request)."""
    try:
        name, fds, _, _ = socket.recv_fds(connection, _NAME_BYTES, 3)
    except OSError:
        connection.close()
        return 0
    if len(fds) != 3:
        for fd in fds:
            os.close(fd)
        connection.close()
        return 0
    pid = os.fork()
    if pid == 0:
        _become_task(fds, name[len(_REQUEST_TAG) :].decode("utf-8", "replace"))
    for fd in fds:
        os.close(fd)  # the child has them; a later child must not inherit them
    try:
        os.setpgid(pid, pid)  # also done by the child: whichever runs first, a kill finds the group
    except OSError:
        pass
    connection.sendall(ANSWER.pack(pid))
    return pid


def _become_task(fds: list[int], name: str) -> None:
    """In the forked child: take the task's pipes as 0, 1, 2, drop everything else, run the task."""
    try:
        os.setpgid(0, 0)
        for target, fd in enumerate(fds):
            os.dup2(fd, target)
        os.closerange(3, _max_fd())  # the listener, other tasks' connections and pipes
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        _set_title(name)
        from pig_exudyn.workflows import worker_process

        worker_process.main()  # ends the process itself
    finally:
        os._exit(70)  # only reached when the task could not start


def _set_title(name: str) -> None:
    """Name the task on its command line, as a fresh interpreter's would end (``ps`` shows the case)."""
    try:
        import setproctitle
    except ImportError:
        return
    title = " ".join([sys.executable, "-m", "pig_exudyn.workflows.worker_process", *([name] if name else [])])
    setproctitle.setproctitle(title)


def _max_fd() -> int:
    try:
        return os.sysconf("SC_OPEN_MAX")
    except (ValueError, OSError):
        return 4096


def _reap(children: dict[int, socket.socket]) -> None:
    """Report each ended child's exit code on its connection and close it."""
    while children:
        try:
            pid, status = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            return
        connection = children.pop(pid, None)
        if connection is None:
            continue
        try:
            connection.sendall(ANSWER.pack(os.waitstatus_to_exitcode(status)))
        except OSError:
            pass  # the client gave up on the task
        connection.close()


# ---------------------------------------------------------------- the executor's side


class ForkServer:
    """The executor's handle on one fork server: started at the first task, stopped with :meth:`close`.

    Parameters
    ----------
    start_timeout : float
        [s] longest wait for the server's imports; a server not ready by then is given up (the tasks
        then start fresh interpreters).
    """

    def __init__(self, start_timeout: float = 120.0):
        self.start_timeout = float(start_timeout)
        self._lock = threading.Lock()
        self._process: subprocess.Popen | None = None
        self._folder: str | None = None
        self._failed = os.name != "posix" or not hasattr(socket, "send_fds")

    @property
    def path(self) -> str | None:
        """The server's socket, once it runs."""
        return None if self._folder is None else os.path.join(self._folder, "tasks.sock")

    def start_task(self, stdin_fd: int, stdout_fd: int, stderr_fd: int, name: str | None) -> ForkedChild | None:
        """Fork a task's child with these descriptors as its 0, 1, 2.

        Parameters
        ----------
        stdin_fd, stdout_fd, stderr_fd : int
            The child's ends of its pipes and its stderr file (the caller closes its copies after).
        name : str, optional
            The task's name, ending the child's command line.

        Returns
        -------
        ForkedChild or None
            The child; ``None`` where no server runs (the caller starts a fresh interpreter).
        """
        if not self._running():
            return None
        connection = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            connection.connect(self.path)
            # the request is never empty: a stream socket drops descriptors sent with no byte
            request = _REQUEST_TAG + (name or "").encode("utf-8")
            socket.send_fds(connection, [request], [stdin_fd, stdout_fd, stderr_fd])
            pid = ANSWER.unpack(_receive(connection, ANSWER.size))[0]
        except (OSError, EOFError):
            connection.close()
            return None
        return ForkedChild(pid, connection)

    def _running(self) -> bool:
        with self._lock:
            if self._failed:
                return False
            if self._process is None:
                self._start()
            elif self._process.poll() is not None:
                self._failed = True  # it died: the tasks left start fresh interpreters
            return not self._failed

    def _start(self) -> None:
        self._folder = tempfile.mkdtemp(prefix="pig-exudyn-fork-")
        command = [sys.executable, "-m", "pig_exudyn.workflows.fork_server", self.path, _package_folder()]
        # the server imports from this process's path, so its children run the package this process runs
        path = os.pathsep.join(entry for entry in sys.path if entry)
        environment = {**os.environ, "PYTHONPATH": path}
        posix = os.name == "posix"
        self._process = subprocess.Popen(
            command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
            close_fds=True, start_new_session=posix, env=environment,
        )  # fmt: skip
        ready, _, _ = select.select([self._process.stdout], [], [], self.start_timeout)
        if not ready or self._process.stdout.readline() != READY:
            self._failed = True
            self.close()

    def close(self) -> None:
        """Stop the server (the children it forked run on to their end) and remove its socket."""
        process, self._process = self._process, None
        if process is not None:
            for stream in (process.stdin, process.stdout):
                try:
                    stream.close()
                except OSError:
                    pass
            try:
                process.wait(timeout=5.0)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        if self._folder is not None:
            shutil.rmtree(self._folder, ignore_errors=True)
            self._folder = None


class ForkedChild:
    """A task's child forked by the server, seen like a :class:`subprocess.Popen` (``pid``, ``returncode``,
    ``wait``, ``poll``); its exit code arrives on the connection its request came by."""

    def __init__(self, pid: int, connection: socket.socket):
        self.pid = pid
        self.returncode: int | None = None
        self._connection = connection
        self._orphan = self._ended = False
        self.stdin = self.stdout = None  # set by the caller: its ends of the child's pipes

    def poll(self) -> int | None:
        """The exit code if the child has ended, else ``None``."""
        return self._settle(0.0)

    def wait(self, timeout: float | None = None) -> int | None:
        """Wait for the child's end; :class:`subprocess.TimeoutExpired` after ``timeout`` [s]."""
        code = self._settle(timeout)
        if code is None and not self._ended:
            raise subprocess.TimeoutExpired(f"task process {self.pid}", timeout)
        return code

    def _settle(self, timeout: float | None) -> int | None:
        if self.returncode is not None or self._ended:
            return self.returncode
        if self._orphan:  # its server died: only whether it still runs can be known
            return self._outlive(timeout)
        ready, _, _ = select.select([self._connection], [], [], timeout)
        if not ready:
            return None
        try:
            self.returncode = ANSWER.unpack(_receive(self._connection, ANSWER.size))[0]
        except EOFError:
            self._orphan = True
            return self._outlive(timeout)
        self._ended = True
        self._connection.close()
        return self.returncode

    def _outlive(self, timeout: float | None) -> int | None:
        deadline = None if timeout is None else time.monotonic() + timeout
        while not _gone(self.pid):
            if deadline is not None and time.monotonic() >= deadline:
                return None
            time.sleep(_REAP_EVERY_S)
        self._ended = True  # exit code unknown (None); the task's answer, if any, came by its pipe
        self._connection.close()
        return None


def _gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:
        return False
    return False


def _receive(connection: socket.socket, size: int) -> bytes:
    data = b""
    while len(data) < size:
        chunk = connection.recv(size - len(data))
        if not chunk:
            raise EOFError("the fork server closed the connection")
        data += chunk
    return data


def _package_folder() -> str:
    """The folder of the pig_exudyn package this process imported."""
    import pig_exudyn

    return os.path.dirname(os.path.abspath(pig_exudyn.__file__))


def main() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a Ctrl-C is the executor's to handle
    if len(sys.argv) > 2 and _package_folder() != sys.argv[2]:
        sys.exit(3)  # another copy of the package than the executor's: no READY, its tasks start afresh
    preload()
    sys.stdout.flush()
    serve(sys.argv[1])


if __name__ == "__main__":
    main()
