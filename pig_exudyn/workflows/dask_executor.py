"""The ``dask`` kind of :mod:`pig_exudyn.workflows.executor`: tasks on a ``dask.distributed`` cluster.

Each task runs in a fresh child process of the worker that takes it (:func:`run_isolated`), so a
case that crashes kills its child, never the Dask worker. The child is forked from the worker's own
warm server (:mod:`pig_exudyn.workflows.fork_server`, started at the worker's first task and ended
with it), so a task pays no imports: :func:`run_on_worker`.

**One task per worker thread.** Tasks go to the cluster only as worker threads free up; the others
wait here, in submission order. A worker that dies thus holds only the task it was running: that
task fails (:class:`~pig_exudyn.workflows.executor.WorkerLost`), and every queued one runs on the
workers left, as with the local executor. (Submitted all at once, Dask would hand each worker more
than one task, and a killed worker would fail its queued task too.)

**Bounded waits** (command line: ``--connect-timeout``, ``--worker-timeout``):

``connect_timeout`` [s], default :data:`CONNECT_TIMEOUT_S`
    the scheduler must answer Dask's handshake within it; a port that accepts and stays silent, or a
    server that is not a Dask scheduler (an HTTP port), is a :class:`~pig_exudyn.errors.ConfigError`
    naming ``--scheduler`` (exit 2).
``worker_timeout`` [s], default :data:`WORKER_TIMEOUT_S`
    with tasks left and no worker on the cluster (or no answer from its scheduler) for this long,
    every unfinished task fails with
    :class:`~pig_exudyn.workflows.executor.DaskUnavailable` (exit 2); so does every task at once
    when the connection to the scheduler is lost for good.
"""

from __future__ import annotations

import asyncio
import concurrent.futures as cf
import functools
import logging
import signal
import threading
import time
import uuid
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from pig_exudyn.errors import ConfigError, clip
from pig_exudyn.workflows.executor import DaskUnavailable, TaskCancelled, WorkerLost, run_isolated
from pig_exudyn.workflows.fork_server import ForkServer

CONNECT_TIMEOUT_S = 10.0  #: [s] default limit of the scheduler's handshake (--connect-timeout)
WORKER_TIMEOUT_S = 60.0  #: [s] default longest time without a worker while tasks are left (--worker-timeout)
_POLL_S = 0.25  #: [s] how often the dispatcher counts the cluster's threads


def run_on_worker(fn: Callable, args: tuple, kwargs: dict, *, timeout: float | None, task_name: str | None) -> Any:
    """:func:`run_isolated` on a Dask worker, the child forked from the worker's warm server.

    Parameters
    ----------
    fn, args, kwargs
        The task (see :func:`run_isolated`).
    timeout : float, optional
        [s] its time limit.
    task_name : str, optional
        Its name on the child's command line.

    Returns
    -------
    Any
        What ``fn`` returned.
    """
    return run_isolated(fn, args, kwargs, timeout=timeout, task_name=task_name, server=_worker_server())


@functools.cache
def _worker_server() -> ForkServer:
    """The fork server of this worker process: one, started at its first task, ended with the process
    (the server exits when its stdin, held by this process, closes)."""
    return ForkServer()


@dataclass(eq=False)
class _Task:
    """A submitted task: its future here and, once dispatched, its Dask future."""

    fn: Callable
    args: tuple
    kwargs: dict
    name: str | None
    future: cf.Future = field(default_factory=cf.Future)
    remote: Any = None


class DaskExecutor:
    """Tasks on a ``dask.distributed`` cluster, each in a fresh child process of the worker that takes it.

    Parameters
    ----------
    jobs : int
        Workers of the :class:`~distributed.LocalCluster` started when no ``scheduler`` is given
        (one thread each).
    scheduler : str, optional
        Address of a running scheduler (``tcp://HOST:PORT``) to join instead.
    timeout : float, optional
        [s] limit of each task, enforced on the worker.
    connect_timeout : float
        [s] limit of the connection to the scheduler, its handshake included.
    worker_timeout : float
        [s] longest time with tasks left and no worker before they fail with
        :class:`~pig_exudyn.workflows.executor.DaskUnavailable`.

    A worker process that dies with a task (not the task's child, which is caught as
    :class:`WorkerLost`) fails that task at once on the local cluster (``allowed-failures: 0``);
    a joined cluster applies its own setting (its default reruns the task on another worker).

    Raises
    ------
    ConfigError
        Dask is not installed, or the scheduler cannot be reached or does not answer as one.
    """

    kind = "dask"

    def __init__(
        self,
        jobs: int = 1,
        scheduler: str | None = None,
        timeout: float | None = None,
        *,
        connect_timeout: float = CONNECT_TIMEOUT_S,
        worker_timeout: float = WORKER_TIMEOUT_S,
    ):
        try:
            import dask
            import distributed
        except ImportError:
            raise ConfigError("needs Dask: pip install 'pig_exudyn[dask]'", key="--executor") from None
        self.jobs = max(1, int(jobs))
        self.timeout = timeout
        self.connect_timeout, self.worker_timeout = float(connect_timeout), float(worker_timeout)
        self.cluster = None
        _quiet_dask_logs()
        if scheduler:
            self.client = _join(distributed, scheduler, self.connect_timeout)
        else:
            self.cluster = _local_cluster(dask, distributed, self.jobs)
            self.client = distributed.Client(self.cluster, timeout=f"{self.connect_timeout}s", set_as_default=False)
        self.address = self.client.scheduler.address
        self._queue: deque[_Task] = deque()
        self._running: dict[cf.Future, _Task] = {}
        self._lock = threading.Lock()
        self._wake = threading.Event()
        self._closing = threading.Event()
        self._dispatcher = threading.Thread(target=self._dispatch_loop, daemon=True, name="pig-dask-dispatch")
        self._dispatcher.start()

    def submit(
        self,
        fn: Callable,
        *args: Any,
        progress: Callable[[Any], None] | None = None,
        task_name: str | None = None,
        **kwargs: Any,
    ) -> cf.Future:
        """Queue ``fn(*args, **kwargs)`` for a worker, in a child process; ``progress`` is not relayed."""
        task = _Task(fn, args, kwargs, task_name)
        with self._lock:
            self._queue.append(task)
        self._wake.set()
        return task.future

    # ------------------------------------------------------------ dispatch and watch

    def _dispatch_loop(self) -> None:
        """Send queued tasks to free worker threads; fail what is left after ``worker_timeout`` without one."""
        without_workers_since = None
        while not self._closing.is_set():
            self._wake.wait(_POLL_S)
            self._wake.clear()
            if self.client.status == "closed":  # the connection to the scheduler is lost for good
                self._fail_unfinished(DaskUnavailable(f"the connection to the Dask scheduler {self.address} was lost"))
            polled = time.monotonic()
            threads = self._threads()
            with self._lock:
                busy = bool(self._queue or self._running)
            if threads or not busy:
                without_workers_since = None
                self._dispatch(threads)
                continue
            if without_workers_since is None:
                without_workers_since = polled  # a scheduler that did not answer counts from the question
            if time.monotonic() - without_workers_since >= self.worker_timeout:
                self._fail_unfinished(
                    DaskUnavailable(
                        f"no Dask worker at {self.address} (or no answer from its scheduler) for "
                        f"{self.worker_timeout:g} s (--worker-timeout): the cases left did not run"
                    )
                )
                without_workers_since = None

    def _threads(self) -> int:
        """Worker threads on the cluster now; 0 when the scheduler does not answer in time."""
        if self.client.status != "running":
            return 0
        limit = min(self.connect_timeout, self.worker_timeout)  # a silent scheduler is found within worker_timeout
        try:
            return sum(self.client.sync(self.client.scheduler.ncores, callback_timeout=limit).values())
        except Exception:  # a scheduler gone or reconnecting: counted as no worker, bounded by worker_timeout
            return 0

    def _dispatch(self, threads: int) -> None:
        with self._lock:
            while self._queue and len(self._running) < threads:
                task = self._queue.popleft()
                if not task.future.set_running_or_notify_cancel():
                    continue  # cancelled while queued
                key = f"{task.name or getattr(task.fn, '__name__', 'task')}-{uuid.uuid4().hex[:12]}"
                task.remote = self.client.submit(
                    run_on_worker,
                    task.fn,
                    task.args,
                    task.kwargs,
                    timeout=self.timeout,
                    task_name=task.name,
                    key=key,
                    pure=False,
                    retries=0,
                )
                self._running[task.future] = task
                task.remote.add_done_callback(lambda remote, task=task: self._settle(task, remote))

    def _settle(self, task: _Task, remote) -> None:
        """The Dask future ended (in Dask's callback thread): pass its outcome on, in this package's terms."""
        with self._lock:
            self._running.pop(task.future, None)
        self._wake.set()
        if remote.cancelled():
            lost = DaskUnavailable(f"the connection to the Dask scheduler {self.address} was lost")
            _resolve(task.future, error=lost)
            return
        try:
            _resolve(task.future, result=remote.result())
        except Exception as exc:
            _resolve(task.future, error=_translated(exc))

    def _fail_unfinished(self, error: BaseException) -> None:
        """Fail every queued and running task with ``error``; the running ones are cancelled on the cluster."""
        with self._lock:
            tasks = [*self._queue, *self._running.values()]
            self._queue.clear()
            self._running.clear()
        remote = [t.remote for t in tasks if t.remote is not None]
        for task in tasks:
            if task.remote is None and not task.future.set_running_or_notify_cancel():
                continue  # cancelled while queued
            _resolve(task.future, error=error)
        if remote:
            try:
                self.client.cancel(remote)
            except Exception:  # a scheduler that is gone has nothing left to cancel
                pass

    # ------------------------------------------------------------ the executor protocol

    def shutdown(self, cancel: bool = False) -> None:
        """Wait for every task (with ``cancel``: drop the queued, stop the running); close client and cluster."""
        try:
            if cancel:
                with self._lock:
                    queued = list(self._queue)
                    self._queue.clear()
                for task in queued:
                    task.future.cancel()
                self._fail_unfinished(TaskCancelled("stopped: the run was interrupted"))
            else:
                while True:
                    with self._lock:
                        left = [t.future for t in (*self._queue, *self._running.values())]
                    if not left:
                        break
                    cf.wait(left, timeout=_POLL_S)
        finally:
            self._closing.set()
            self._wake.set()
            self._dispatcher.join()
            self.client.close()
            if self.cluster is not None:
                self.cluster.close()

    def describe(self) -> str:
        where = "local cluster" if self.cluster is not None else f"cluster at {self.address}"
        return f"dask, {where}, {len(self.client.scheduler_info().get('workers', {}))} worker(s)"

    def __enter__(self) -> DaskExecutor:
        return self

    def __exit__(self, exc_type, *_) -> None:
        self.shutdown(cancel=exc_type is not None)


def _quiet_dask_logs() -> None:
    """Dask's own log lines (worker chatter, a lost worker's or scheduler's traceback) are not the study's output:
    this executor reports each lost task in one line."""
    names = [name for name in logging.root.manager.loggerDict if name.split(".")[0] == "distributed"]
    for name in {"distributed", *names}:
        logging.getLogger(name).setLevel(logging.CRITICAL)


def _resolve(future: cf.Future, *, result: Any = None, error: BaseException | None = None) -> None:
    """Set the outcome of ``future`` unless it has one (a task failed by the watchdog may still answer)."""
    try:
        if error is not None:
            future.set_exception(error)
        else:
            future.set_result(result)
    except cf.InvalidStateError:
        pass


def _translated(exc: Exception) -> Exception:
    """A worker process lost with its task (Dask's ``KilledWorker``) as this package's :class:`WorkerLost`."""
    if type(exc).__name__ == "KilledWorker":
        return WorkerLost("the Dask worker process running it died (killed, out of memory or crashed)")
    return exc


def _local_cluster(dask, distributed, jobs: int):
    """A LocalCluster of ``jobs`` one-thread worker processes; a worker that dies fails its task at once."""
    try:
        with dask.config.set({"distributed.scheduler.allowed-failures": 0}), _sigint_ignored():
            return distributed.LocalCluster(
                n_workers=jobs,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                silence_logs=logging.CRITICAL,
            )
    except (RuntimeError, OSError, TimeoutError) as exc:  # e.g. a __main__ the workers cannot import
        raise ConfigError(f"a local Dask cluster did not start ({exc})", key="--executor") from None


def _join(distributed, scheduler: str, timeout: float):
    """A client of the scheduler at ``scheduler``, after a bounded handshake with it."""
    handshake(scheduler, timeout)
    try:
        return distributed.Client(scheduler, timeout=f"{timeout}s", set_as_default=False)
    except (OSError, TimeoutError, ValueError) as exc:
        raise ConfigError(f"cannot reach the Dask scheduler {scheduler!r} ({exc})", key="--scheduler") from None


def handshake(scheduler: str, timeout: float) -> None:
    """Open and close one Dask connection to ``scheduler``, its handshake included, within ``timeout``.

    ``distributed.Client`` bounds the TCP connection but not the handshake that follows: a port that
    accepts and never answers holds it forever, and a server that answers in another protocol (HTTP)
    is read as a frame length of exabytes (a ``MemoryError``).

    Parameters
    ----------
    scheduler : str
        Its address, ``tcp://HOST:PORT``.
    timeout : float
        [s] limit of the whole exchange.

    Raises
    ------
    ConfigError
        No answer within ``timeout``, a refused or unreachable address, or an answer that is not
        Dask's (named ``--scheduler``; one line).
    """
    try:
        from distributed.comm import connect
    except ImportError:
        raise ConfigError("needs Dask: pip install 'pig_exudyn[dask]'", key="--executor") from None

    async def exchange() -> None:
        comm = await asyncio.wait_for(connect(scheduler, timeout=timeout), timeout)
        await comm.close()

    def fail(why: str) -> ConfigError:
        return ConfigError(why, key="--scheduler")

    with cf.ThreadPoolExecutor(1, thread_name_prefix="pig-dask-handshake") as pool:  # its own event loop
        try:
            pool.submit(asyncio.run, exchange()).result()
        except (asyncio.TimeoutError, TimeoutError):
            raise fail(
                f"no answer from {scheduler!r} within {timeout:g} s (--connect-timeout): "
                "is a Dask scheduler listening there?"
            ) from None
        except OSError as exc:
            raise fail(f"cannot reach the Dask scheduler {scheduler!r} ({clip(str(exc), 200)})") from None
        except ValueError as exc:
            raise fail(f"{scheduler!r} is not a Dask scheduler address ({clip(str(exc), 200)})") from None
        except Exception as exc:  # e.g. MemoryError from reading an HTTP reply as a Dask frame length
            raise fail(
                f"{scheduler!r} did not answer as a Dask scheduler does ({type(exc).__name__}): another server there?"
            ) from None


class _sigint_ignored:
    """Children started inside inherit an ignored SIGINT: a Ctrl-C is the parent's to handle."""

    def __enter__(self):
        self.previous = None
        if threading.current_thread() is threading.main_thread():
            self.previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
        return self

    def __exit__(self, *_):
        if self.previous is not None:
            signal.signal(signal.SIGINT, self.previous)
