"""The executor: tasks in fresh child processes; a crash, a hang or an interruption fails one task only."""

from __future__ import annotations

import concurrent.futures as cf
import os
import signal
import threading
import time

import pytest

from pig_exudyn.errors import ConfigError
from pig_exudyn.workflows.executor import (
    InlineExecutor,
    LocalExecutor,
    TaskCancelled,
    TaskTimeout,
    WorkerLost,
    death_reason,
    make_executor,
    run_isolated,
)

# ---------------------------------------------------------------- tasks (module level: the child imports them)


def square(x):
    return x * x


def process_id():
    return os.getpid()


def die_by(signal_name):
    os.kill(os.getpid(), getattr(signal, signal_name))
    time.sleep(10)


def abort():
    os.abort()


def exit_quietly(code):
    os._exit(code)


def sleep(seconds):
    time.sleep(seconds)
    return seconds


def own_command_line():
    """The command line as ``ps`` shows it: a fresh interpreter's arguments, or a forked child's title."""
    with open(f"/proc/{os.getpid()}/cmdline", "rb") as handle:
        return handle.read().replace(b"\0", b" ").strip()


def raise_value_error(text):
    raise ValueError(text)


def chatty(progress=None):
    print("printed by the task")  # must not corrupt the answer
    for k in range(5):
        progress(k / 4)
    return "done"


# ---------------------------------------------------------------- run_isolated


@pytest.mark.skipif(not os.path.exists("/proc/self/cmdline"), reason="reads /proc")
def test_the_child_command_line_ends_with_the_task_name_so_ps_shows_the_case():
    assert run_isolated(own_command_line, task_name="front-weld 2.5").endswith(b"worker_process front-weld 2.5")
    assert run_isolated(own_command_line).endswith(b"worker_process")
    with LocalExecutor(jobs=1) as pool:  # forked from the warm server, named by its title
        assert pool.submit(own_command_line, task_name="case-b").result().endswith(b"worker_process case-b")


def test_a_task_runs_in_a_fresh_process_and_returns_its_value():
    assert run_isolated(square, (7,)) == 49
    assert run_isolated(process_id) != os.getpid()


def test_the_task_exception_is_raised_in_the_parent():
    with pytest.raises(ValueError, match="bad input"):
        run_isolated(raise_value_error, ("bad input",))


def test_progress_values_reach_the_parent_and_prints_do_not_corrupt_the_result():
    seen = []
    assert run_isolated(chatty, progress=seen.append) == "done"
    assert seen == [0.0, 0.25, 0.5, 0.75, 1.0]


@pytest.mark.parametrize(
    "task, args, fragment",
    [
        (die_by, ("SIGKILL",), "killed (out of memory, or by hand) (SIGKILL)"),
        (die_by, ("SIGSEGV",), "segmentation fault (SIGSEGV)"),
        (abort, (), "aborted (SIGABRT)"),
        (exit_quietly, (3,), "exited with code 3"),
    ],
)
def test_a_dying_worker_is_a_worker_lost_with_its_reason(task, args, fragment):
    with pytest.raises(WorkerLost, match="the worker process") as info:
        run_isolated(task, args)
    assert fragment in str(info.value)
    assert "\n" not in str(info.value)


def test_a_segfault_names_the_fatal_error_from_the_child_stderr():
    with pytest.raises(WorkerLost) as info:
        run_isolated(die_by, ("SIGSEGV",))
    assert "Segmentation fault" in str(info.value)  # faulthandler's banner


def test_timeout_kills_the_task():
    started = time.monotonic()
    with pytest.raises(TaskTimeout, match="2 s"):
        run_isolated(sleep, (60,), timeout=2)
    assert time.monotonic() - started < 15


def test_cancel_event_kills_the_task():
    event = threading.Event()
    threading.Timer(1.0, event.set).start()
    with pytest.raises(TaskCancelled):
        run_isolated(sleep, (60,), cancelled=event)


def test_death_reason_is_one_line():
    assert death_reason(-9) == "the worker process died: killed (out of memory, or by hand) (SIGKILL)"
    assert "last output: boom" in death_reason(1, "boom")


# ---------------------------------------------------------------- executors


def test_local_executor_one_crash_fails_one_task_the_others_complete():
    with LocalExecutor(jobs=2) as executor:
        futures = [
            executor.submit(square, 2),
            executor.submit(die_by, "SIGKILL"),
            executor.submit(square, 3),
            executor.submit(square, 4),
        ]
        cf.wait(futures)
    assert [futures[i].result() for i in (0, 2, 3)] == [4, 9, 16]
    assert isinstance(futures[1].exception(), WorkerLost)


def test_local_executor_timeout_fails_only_that_task():
    with LocalExecutor(jobs=2, timeout=3) as executor:
        slow, fast = executor.submit(sleep, 60), executor.submit(sleep, 0.1)
        cf.wait([slow, fast])
    assert isinstance(slow.exception(), TaskTimeout)
    assert fast.result() == 0.1


def test_local_executor_cancel_stops_running_and_queued_tasks():
    executor = LocalExecutor(jobs=1)
    running, queued = executor.submit(sleep, 60), executor.submit(sleep, 60)
    time.sleep(1.0)
    started = time.monotonic()
    executor.shutdown(cancel=True)
    assert time.monotonic() - started < 10
    assert queued.cancelled()
    assert isinstance(running.exception(), TaskCancelled)


def test_inline_executor_runs_in_this_process():
    future = InlineExecutor().submit(process_id)
    assert future.result() == os.getpid()


@pytest.mark.parametrize(
    "kwargs, key",
    [
        ({"kind": "threads"}, "--executor"),
        ({"jobs": 0}, "--jobs"),
        ({"timeout": 0}, "--case-timeout"),
        ({"scheduler": "tcp://127.0.0.1:8786"}, "--scheduler"),
    ],
)
def test_make_executor_refuses_bad_settings(kwargs, key):
    with pytest.raises(ConfigError) as info:
        make_executor(**kwargs)
    assert info.value.key == key


def test_dask_local_cluster_runs_tasks_and_survives_a_crash():
    pytest.importorskip("distributed")
    with make_executor("dask", jobs=2) as executor:
        futures = [executor.submit(square, 5), executor.submit(die_by, "SIGKILL"), executor.submit(square, 6)]
        cf.wait(futures, timeout=120)
        assert futures[0].result() == 25 and futures[2].result() == 36
        assert isinstance(futures[1].exception(), WorkerLost)
