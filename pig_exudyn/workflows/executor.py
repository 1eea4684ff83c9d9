"""The one executor of the package: study cases and calibration points as ``concurrent.futures`` futures.

Every task runs in a **fresh child process** (:func:`run_isolated`): forked from a warm server that
has imported the package once (:mod:`pig_exudyn.workflows.fork_server`; POSIX), else a new Python
interpreter per task. Either way no Exudyn state is shared between cases, and a task that crashes (abort, segmentation
fault, SIGKILL by the kernel's out-of-memory killer) or overruns its time limit takes only itself
down. Its future then raises :class:`WorkerLost` or :class:`TaskTimeout` with the reason; the other
tasks run on. Where the child processes run is the executor's kind:

``local`` (:class:`LocalExecutor`)
    up to ``jobs`` children of this process at a time.
``dask`` (:class:`~pig_exudyn.workflows.dask_executor.DaskExecutor`)
    a ``dask.distributed`` client: a :class:`~distributed.LocalCluster` of ``jobs`` single-thread
    workers started here, or an existing cluster joined at ``scheduler="tcp://HOST:PORT"``. Each
    worker thread starts the child process of its task (so a crash never kills a Dask worker), and
    takes one task at a time (a dying worker fails only its own task); the waits for the
    scheduler and for workers are bounded (:mod:`pig_exudyn.workflows.dask_executor`).
    Needs the extra ``pip install pig_exudyn[dask]`` on the client and on every worker.
``inline`` (:class:`InlineExecutor`)
    in this process, one task after the other (``jobs=0`` of the calibration; no isolation).

:func:`make_executor` builds one by name; every kind is a context manager whose ``submit(fn, *args,
progress=None, task_name=None, **kwargs)`` returns a :class:`concurrent.futures.Future`. ``fn`` must be
importable by name (a module-level function). ``task_name`` (a case name) ends the child's command
line, so ``ps`` or ``top`` shows which case each process computes. With ``progress`` (local executor
only) ``fn`` is called with a ``progress`` keyword: a callable the child uses to send a float back,
which the parent passes to ``progress`` (from a reader thread).

The child (:mod:`pig_exudyn.workflows.worker_process`) exits when its parent dies: it watches its
standard input, which the operating system closes with the parent. Killing the ``run`` process
therefore leaves no case computing on.
"""

from __future__ import annotations

import concurrent.futures as cf
import logging
import os
import pickle
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

from pig_exudyn.errors import EXIT_BAD_INPUT, EXIT_INTERRUPTED, ConfigError, ExecutionError, Interrupted
from pig_exudyn.workflows.fork_server import ForkServer

log = logging.getLogger("pig_exudyn")

EXECUTORS = ("local", "dask")  #: the kinds a study run may choose (inline is for in-process calibration)
_POLL_S = 0.2  #: [s] how often a waiting task checks its deadline and cancellation
_KILL_GRACE_S = 2.0  #: [s] between SIGTERM and SIGKILL of a child that must stop
_HEADER = struct.Struct("!Q")  #: length prefix of every message frame between parent and child


class WorkerLost(ExecutionError):
    """The process running a task died before it returned (a signal, an abort, ``os._exit``)."""


class TaskTimeout(ExecutionError):
    """A task ran longer than its time limit and was killed."""


class TaskCancelled(ExecutionError, Interrupted):
    """A task was stopped because its executor was shut down with ``cancel=True`` (an interruption: exit 130)."""

    exit_code: ClassVar[int] = EXIT_INTERRUPTED


class DaskUnavailable(ExecutionError):
    """The Dask cluster cannot run the tasks left: no worker for ``worker_timeout`` s, or the scheduler is gone.

    Not a failure of a case (exit 2, like a scheduler that cannot be reached): the cases left did not
    run, and a ``--resume`` on a working cluster runs them.
    """

    exit_code: ClassVar[int] = EXIT_BAD_INPUT


class TaskFailed(ExecutionError):
    """A task raised an exception that could not be sent back from its process; the message is its traceback."""


# ---------------------------------------------------------------- one task in a fresh process


def run_isolated(
    fn: Callable,
    args: tuple = (),
    kwargs: dict | None = None,
    *,
    timeout: float | None = None,
    progress: Callable[[Any], None] | None = None,
    cancelled: threading.Event | None = None,
    task_name: str | None = None,
    server: ForkServer | None = None,
) -> Any:
    """Call ``fn(*args, **kwargs)`` in a fresh child process and return its result.

    Parameters
    ----------
    fn : callable
        A module-level function (pickled by reference; the child imports it with this process's
        ``sys.path``).
    args, kwargs
        Its arguments (pickled).
    timeout : float, optional
        [s] wall-time limit of the task, child start-up included; the child is killed after it.
    progress : callable, optional
        Receives each value the child sends through its ``progress`` keyword argument.
    cancelled : threading.Event, optional
        When set, the child is killed and :class:`TaskCancelled` raised.
    task_name : str, optional
        Appended to the child's command line (only shown there: ``ps`` names the case).
    server : ForkServer, optional
        Fork the child from this warm server (:mod:`pig_exudyn.workflows.fork_server`: no imports to
        pay); without one, or where it cannot fork, the child is a fresh interpreter.

    Raises
    ------
    WorkerLost
        The child died without a result; the message says how (signal name, exit code) with the
        last lines it wrote to stderr.
    TaskTimeout, TaskCancelled
        The child was killed for the reason named.
    Exception
        Whatever ``fn`` raised, re-raised here (a :class:`RuntimeError` with its text if it could
        not be pickled).
    """
    task = pickle.dumps((fn, tuple(args), dict(kwargs or {}), progress is not None), protocol=pickle.HIGHEST_PROTOCOL)
    payload = pickle.dumps((list(sys.path), task), protocol=pickle.HIGHEST_PROTOCOL)
    with tempfile.TemporaryFile() as stderr:
        child = _forked_child(server, stderr, task_name) or _start_child(stderr, task_name)
        reader = _FrameReader(child.stdout, progress)
        reader.start()
        try:
            _send_payload(child, payload)
            _wait(child, timeout, cancelled)
        finally:
            _stop(child)
            reader.join()
        if reader.outcome is None:
            raise WorkerLost(death_reason(child.returncode, _tail(stderr)))
    kind, value, text = reader.outcome
    if kind == "result":
        return value
    if isinstance(value, BaseException):
        raise value
    raise TaskFailed(text)


def _forked_child(server: ForkServer | None, stderr, task_name: str | None):
    """The task's child forked by ``server`` with fresh pipes (None: no server, or it cannot fork)."""
    if server is None:
        return None
    stdin_r, stdin_w = os.pipe()
    stdout_r, stdout_w = os.pipe()
    child = server.start_task(stdin_r, stdout_w, stderr.fileno(), task_name)
    os.close(stdin_r)  # the child's ends: the server passed them on
    os.close(stdout_w)
    if child is None:
        os.close(stdin_w)
        os.close(stdout_r)
        return None
    child.stdin, child.stdout = os.fdopen(stdin_w, "wb"), os.fdopen(stdout_r, "rb")
    return child


def _start_child(stderr, task_name: str | None = None) -> subprocess.Popen:
    """The child interpreter; its own session, so a Ctrl-C at the terminal reaches only the parent."""
    posix = os.name == "posix"
    command = [sys.executable, "-m", "pig_exudyn.workflows.worker_process", *([str(task_name)] if task_name else [])]
    return subprocess.Popen(
        command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=stderr, close_fds=True, start_new_session=posix
    )


def _send_payload(child: subprocess.Popen, payload: bytes) -> None:
    """Write the task; stdin stays open (its end of file tells the child that the parent is gone)."""
    try:
        child.stdin.write(_HEADER.pack(len(payload)) + payload)
        child.stdin.flush()
    except (BrokenPipeError, OSError):
        pass  # the child died at start-up; its exit status tells why


def _wait(child: subprocess.Popen, timeout: float | None, cancelled: threading.Event | None) -> None:
    deadline = None if timeout is None else time.monotonic() + timeout
    while True:
        try:
            child.wait(timeout=_POLL_S)
            return
        except subprocess.TimeoutExpired:
            pass
        if cancelled is not None and cancelled.is_set():
            _kill(child)
            raise TaskCancelled("stopped: the run was interrupted")
        if deadline is not None and time.monotonic() > deadline:
            _kill(child)
            raise TaskTimeout(f"killed after the time limit of {timeout:g} s (--case-timeout)")


def _kill(child: subprocess.Popen) -> None:
    """SIGTERM, then SIGKILL after a grace period, to the child's whole process group."""
    for sig, grace in ((signal.SIGTERM, _KILL_GRACE_S), (getattr(signal, "SIGKILL", signal.SIGTERM), None)):
        try:
            if os.name == "posix":
                os.killpg(child.pid, sig)
            else:
                child.kill()
        except (ProcessLookupError, PermissionError):
            return
        try:
            child.wait(timeout=grace)
            return
        except subprocess.TimeoutExpired:
            continue
    child.wait()


def _stop(child: subprocess.Popen) -> None:
    """Close the child's stdin (it exits if still running) and reap it."""
    try:
        child.stdin.close()
    except OSError:
        pass
    if child.poll() is None:
        _kill(child)


class _FrameReader(threading.Thread):
    """Reads the child's message frames: progress values, then one result or error."""

    def __init__(self, stream, progress: Callable[[Any], None] | None):
        super().__init__(daemon=True, name="pig-task-reader")
        self.stream = stream
        self.progress = progress
        self.outcome: tuple[str, Any, str] | None = None

    def run(self) -> None:
        try:
            while True:
                head = self.stream.read(_HEADER.size)
                if len(head) < _HEADER.size:
                    return
                body = self.stream.read(_HEADER.unpack(head)[0])
                try:
                    kind, value, text = pickle.loads(body)
                except Exception as exc:  # e.g. an exception type that cannot be rebuilt here
                    kind, value, text = "error", None, f"the task's answer could not be read: {exc!r}"
                if kind == "progress":
                    if self.progress is not None:
                        self.progress(value)
                else:
                    self.outcome = (kind, value, text)
        except Exception as exc:  # a torn frame: the child died while writing
            log.debug("reading from a task process failed: %s", exc)
        finally:
            self.stream.close()


def death_reason(returncode: int | None, stderr_tail: str = "") -> str:
    """One line saying how a child process ended without a result.

    Parameters
    ----------
    returncode : int
        ``subprocess`` return code: negative for a signal.
    stderr_tail : str
        The last lines the child wrote to stderr (a fatal error's banner), appended.
    """
    if returncode is not None and returncode < 0:
        try:
            name = signal.Signals(-returncode).name
        except ValueError:
            name = f"signal {-returncode}"
        meaning = {
            "SIGKILL": "killed (out of memory, or by hand)",
            "SIGSEGV": "segmentation fault",
            "SIGABRT": "aborted",
            "SIGBUS": "bus error",
            "SIGFPE": "floating-point exception",
            "SIGTERM": "terminated",
        }.get(name, "killed")
        text = f"the worker process died: {meaning} ({name})"
    else:
        text = f"the worker process exited with code {returncode} without a result"
    return f"{text}; its last output: {stderr_tail}" if stderr_tail else text


def _tail(stream, lines: int = 3, limit: int = 300) -> str:
    """The last non-empty lines of a child's stderr, joined into one line of at most ``limit`` characters."""
    stream.seek(0, os.SEEK_END)
    size = stream.tell()
    stream.seek(max(0, size - 8192))
    text = stream.read().decode("utf-8", "replace")
    kept = [line.strip() for line in text.splitlines() if line.strip()]
    fatal = next((i for i, line in enumerate(kept) if line.startswith("Fatal Python error")), None)
    if fatal is not None:  # faulthandler: the error, then the innermost frame (most recent call first)
        frame = next((line for line in kept[fatal:] if line.startswith("File ")), "")
        kept = [kept[fatal], frame] if frame else [kept[fatal]]
    joined = " | ".join(kept[-lines:])
    return joined if len(joined) <= limit else "..." + joined[-limit:]


# ---------------------------------------------------------------- executors


class LocalExecutor:
    """Up to ``jobs`` tasks at a time, each in a fresh child process of this one.

    Parameters
    ----------
    jobs : int
        Child processes at a time (>= 1).
    timeout : float, optional
        [s] limit of each task (see :func:`run_isolated`).
    warm : bool
        Fork each task's process from a server that has imported the package once
        (:mod:`pig_exudyn.workflows.fork_server`; POSIX), instead of starting a fresh interpreter
        that pays the imports again (about 4 s of an 8 s passage).
    """

    kind = "local"

    def __init__(self, jobs: int = 1, timeout: float | None = None, warm: bool = True):
        self.jobs = max(1, int(jobs))
        self.timeout = timeout
        self._cancel = threading.Event()
        self._threads = cf.ThreadPoolExecutor(max_workers=self.jobs, thread_name_prefix="pig-task")
        self._server = ForkServer() if warm else None

    def submit(
        self,
        fn: Callable,
        *args: Any,
        progress: Callable[[Any], None] | None = None,
        task_name: str | None = None,
        **kwargs: Any,
    ) -> cf.Future:
        """Run ``fn(*args, **kwargs)`` in a child process; returns its future."""
        return self._threads.submit(
            run_isolated,
            fn,
            args,
            kwargs,
            timeout=self.timeout,
            progress=progress,
            cancelled=self._cancel,
            task_name=task_name,
            server=self._server,
        )

    def shutdown(self, cancel: bool = False) -> None:
        """Wait for the running tasks; with ``cancel`` drop the queued ones and kill the running ones."""
        if cancel:
            self._cancel.set()
        self._threads.shutdown(wait=True, cancel_futures=cancel)
        if self._server is not None:
            self._server.close()

    def describe(self) -> str:
        start = "forked from a warm server" if self._server is not None else "fresh interpreters"
        return f"local, {self.jobs} process(es), {start}"

    def __enter__(self) -> LocalExecutor:
        return self

    def __exit__(self, exc_type, *_) -> None:
        self.shutdown(cancel=exc_type is not None)


class InlineExecutor:
    """Every task in this process, at submission (no isolation, no time limit): debugging, ``jobs=0``."""

    kind = "inline"
    jobs = 1

    def submit(
        self,
        fn: Callable,
        *args: Any,
        progress: Callable[[Any], None] | None = None,
        task_name: str | None = None,
        **kwargs: Any,
    ) -> cf.Future:
        future: cf.Future = cf.Future()
        future.set_running_or_notify_cancel()
        try:
            future.set_result(fn(*args, **({"progress": progress, **kwargs} if progress else kwargs)))
        except Exception as exc:
            future.set_exception(exc)
        return future

    def shutdown(self, cancel: bool = False) -> None:
        pass

    def describe(self) -> str:
        return "in this process"

    def __enter__(self) -> InlineExecutor:
        return self

    def __exit__(self, *_) -> None:
        pass


def make_executor(
    kind: str = "local",
    jobs: int = 1,
    *,
    scheduler: str | None = None,
    timeout: float | None = None,
    connect_timeout: float | None = None,
    worker_timeout: float | None = None,
):
    """The executor named ``kind`` (``local``, ``dask`` or ``inline``).

    ``connect_timeout`` and ``worker_timeout`` [s] bound the waits of the ``dask`` kind (see
    :mod:`pig_exudyn.workflows.dask_executor`; ``None`` takes its defaults, 10 s and 60 s).

    Raises
    ------
    ConfigError
        A setting :func:`check_executor` refuses; a Dask scheduler that cannot be joined.
    """
    waits = check_executor(
        kind, jobs, scheduler=scheduler, timeout=timeout, connect_timeout=connect_timeout, worker_timeout=worker_timeout
    )
    if kind == "dask":
        from pig_exudyn.workflows.dask_executor import DaskExecutor  # distributed only when asked for

        return DaskExecutor(jobs, scheduler, timeout, **waits)
    if kind == "inline":
        return InlineExecutor()
    return LocalExecutor(jobs, timeout)


def check_executor(
    kind: str = "local",
    jobs: int = 1,
    *,
    scheduler: str | None = None,
    timeout: float | None = None,
    connect_timeout: float | None = None,
    worker_timeout: float | None = None,
    reach: bool = False,
) -> dict[str, float]:
    """Check the settings of :func:`make_executor` (same arguments) without starting anything.

    Parameters
    ----------
    reach : bool
        Also shake hands with ``scheduler`` (within ``connect_timeout``): a run checks this before it
        writes anything into its result folder.

    Returns
    -------
    dict
        The Dask waits given (:func:`check_dask_waits`).

    Raises
    ------
    ConfigError
        An unknown kind, ``jobs`` < 1, a ``timeout`` that is not positive, a ``scheduler`` without
        ``kind="dask"``, a connect or worker timeout outside its range or without ``kind="dask"``;
        with ``reach``, a scheduler that does not answer as one.
    """
    if kind not in (*EXECUTORS, "inline"):
        raise ConfigError(f"{kind!r} is not an executor; choose one of {', '.join(EXECUTORS)}", key="--executor")
    if jobs < 1:
        raise ConfigError(f"{jobs} is out of range; must be >= 1", key="--jobs")
    if timeout is not None and not timeout > 0:
        raise ConfigError(f"{timeout} is out of range; must be > 0 s", key="--case-timeout")
    if scheduler and kind != "dask":
        raise ConfigError("joins a Dask cluster; give it with --executor dask", key="--scheduler")
    waits = check_dask_waits(connect_timeout, worker_timeout)
    if waits and kind != "dask":
        raise ConfigError(
            "bounds a wait of Dask; give it with --executor dask", key="--" + next(iter(waits)).replace("_", "-")
        )
    if reach and scheduler:
        from pig_exudyn.workflows.dask_executor import CONNECT_TIMEOUT_S, handshake

        handshake(scheduler, waits.get("connect_timeout", CONNECT_TIMEOUT_S))
    return waits


@dataclass(frozen=True)
class ExecutorOptions:
    """Where and how the cases of a study run: the arguments of :func:`make_executor`, as one value."""

    kind: str = "local"  #: "local" or "dask"
    jobs: int = 1  #: processes (local) or workers of a local Dask cluster
    scheduler: str | None = None  #: address of a Dask scheduler to join
    case_timeout: float | None = None  #: [s] wall-time limit of one case
    connect_timeout: float | None = None  #: [s] Dask: limit of joining the scheduler (None: 10 s)
    worker_timeout: float | None = None  #: [s] Dask: longest wait with no worker (None: 60 s)

    def arguments(self) -> dict[str, Any]:
        """The keyword arguments of :func:`make_executor` and :func:`check_executor` after ``kind`` and ``jobs``.

        Returns
        -------
        dict
            ``scheduler``, ``timeout`` [s] (the case timeout), ``connect_timeout`` and ``worker_timeout`` [s].
        """
        waits = {"connect_timeout": self.connect_timeout, "worker_timeout": self.worker_timeout}
        return {"scheduler": self.scheduler, "timeout": self.case_timeout, **waits}

    def check(self, reach: bool = False) -> None:
        """Refuse wrong settings (see :func:`check_executor`).

        Parameters
        ----------
        reach : bool
            Also refuse a scheduler that does not answer as one (a handshake within ``connect_timeout``).
        """
        check_executor(self.kind, self.jobs, **self.arguments(), reach=reach)


DASK_WAIT_RANGES = {"connect_timeout": (0.1, 3600.0), "worker_timeout": (0.1, 86400.0)}  #: [s] allowed waits


def check_dask_waits(connect_timeout: float | None = None, worker_timeout: float | None = None) -> dict[str, float]:
    """The Dask waits that were given, each checked against :data:`DASK_WAIT_RANGES`.

    Parameters
    ----------
    connect_timeout, worker_timeout : float, optional
        [s] the waits (``None``: the executor's default).

    Returns
    -------
    dict
        The given ones by name.

    Raises
    ------
    ConfigError
        A wait that is not a number within its range (named as its command-line option).
    """
    given = {"connect_timeout": connect_timeout, "worker_timeout": worker_timeout}
    waits = {}
    for name, value in given.items():
        if value is None:
            continue
        low, high = DASK_WAIT_RANGES[name]
        if not low <= value <= high:  # also refuses nan
            option = "--" + name.replace("_", "-")
            raise ConfigError(f"{value:g} is out of range; must be between {low:g} and {high:g} s", key=option)
        waits[name] = float(value)
    return waits
