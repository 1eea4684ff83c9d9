"""The warm fork server: each task a fresh fork of a process that imported the package once."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from pig_exudyn.workflows.executor import LocalExecutor, run_isolated
from pig_exudyn.workflows.fork_server import PRELOAD, ForkServer

pytestmark = pytest.mark.skipif(os.name != "posix", reason="only POSIX systems fork")

_MARK = {"seen": None}  # module state a task writes: a later task must not see it


def read_then_mark(value):
    before = _MARK["seen"]
    _MARK["seen"] = value
    return before


def loaded_at_start():
    """Which preloaded modules this task found imported, and who its parent is."""
    return [name for name in PRELOAD if name in sys.modules], os.getppid()


def test_a_task_never_sees_what_an_earlier_task_left_in_its_process():
    with LocalExecutor(jobs=1) as pool:
        first = pool.submit(read_then_mark, "first").result()
        second = pool.submit(read_then_mark, "second").result()
    assert first is None and second is None  # each a fresh fork of the server, not a reused process


def test_a_forked_task_starts_with_the_package_imported_by_its_server():
    with LocalExecutor(jobs=1) as pool:
        loaded, parent = pool.submit(loaded_at_start).result()
    assert set(loaded) == set(PRELOAD)  # all of them importable here, so all preloaded
    assert parent != os.getpid()  # the server forked it, not this process


def test_without_a_server_the_task_is_a_fresh_interpreter_of_this_process():
    with LocalExecutor(jobs=1, warm=False) as pool:
        loaded, parent = pool.submit(loaded_at_start).result()
    assert parent == os.getpid()
    assert "exudyn" not in loaded  # a fresh interpreter imports only what the task needs


def test_a_server_that_cannot_start_leaves_the_task_to_a_fresh_interpreter():
    server = ForkServer(start_timeout=1e-6)  # gives up before the imports are done
    try:
        _, parent = run_isolated(loaded_at_start, server=server)
    finally:
        server.close()
    assert parent == os.getpid()


@pytest.mark.skipif(not os.path.exists("/proc/self/stat"), reason="reads /proc")
def test_killing_the_run_ends_its_server_and_its_forked_tasks(tmp_path):
    marker = tmp_path / "task.pid"
    script = textwrap.dedent(
        f"""
        import sys, time
        sys.path.insert(0, {str(os.path.dirname(__file__))!r})
        from pig_exudyn.workflows.executor import LocalExecutor
        import test_fork_server as tasks
        pool = LocalExecutor(jobs=1)
        pool.submit(tasks.write_pid_and_sleep, {str(marker)!r})
        time.sleep(600)
        """
    )
    run = subprocess.Popen([sys.executable, "-c", script], start_new_session=True)
    try:
        task_pid = _wait_for_pid(marker)
        server_pid = _parent_of(task_pid)
        run.send_signal(signal.SIGKILL)
        run.wait()
        assert _ends_within(task_pid, 15.0) and _ends_within(server_pid, 15.0)
    finally:
        if run.poll() is None:
            run.kill()


def write_pid_and_sleep(path):
    with open(path + ".partial", "w") as handle:
        handle.write(str(os.getpid()))
    os.replace(path + ".partial", path)
    time.sleep(120)


def _wait_for_pid(path, limit: float = 60.0) -> int:
    deadline = time.monotonic() + limit
    while not path.exists():
        assert time.monotonic() < deadline, "the task never started"
        time.sleep(0.1)
    return int(path.read_text())


def _parent_of(pid: int) -> int:
    with open(f"/proc/{pid}/stat") as handle:
        return int(handle.read().rsplit(")", 1)[1].split()[1])


def _ends_within(pid: int, limit: float) -> bool:
    deadline = time.monotonic() + limit
    while time.monotonic() < deadline:
        try:
            with open(f"/proc/{pid}/stat") as handle:
                state = handle.read().rsplit(")", 1)[1].split()[0]
            if state == "Z":  # ended, waiting to be reaped by its parent
                return True
        except FileNotFoundError:
            return True
        time.sleep(0.1)
    return False


def test_a_server_of_another_copy_of_the_package_is_refused(monkeypatch):
    import pig_exudyn.workflows.fork_server as fork_server

    monkeypatch.setattr(fork_server, "_package_folder", lambda: "/nowhere/pig_exudyn")
    server = ForkServer()  # the server finds its own package elsewhere than the executor's
    try:
        _, parent = run_isolated(loaded_at_start, server=server)
    finally:
        server.close()
    assert parent == os.getpid()  # a fresh interpreter ran the task
