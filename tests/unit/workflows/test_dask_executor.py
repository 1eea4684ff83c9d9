"""The Dask executor: bounded waits for the scheduler and for workers; a dying worker fails only its own task.

The faults are the ones a hostile probe found (issue 21, item 6 and 7): a port that accepts and
never answers hung the run with no output; an HTTP port ended in ``MemoryError: Unable to allocate
3.01 EiB`` (the reply's ``HTTP/1.0`` read as a frame length); a joined cluster whose only worker
died hung with ``--case-timeout 20`` for more than 150 s; a killed local worker failed two cases.
"""

from __future__ import annotations

import concurrent.futures as cf
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from helpers import wait_for

from pig_exudyn.errors import ConfigError
from pig_exudyn.workflows.executor import DaskUnavailable, WorkerLost, check_dask_waits, make_executor

distributed = pytest.importorskip("distributed")

STUDY = Path(__file__).resolve().parents[3] / "studies" / "paper_velocity.yaml"


def sleep(seconds):
    time.sleep(seconds)
    return seconds


# ---------------------------------------------------------------- servers that are not Dask schedulers


class FakeServer:
    """A TCP server on a free local port; ``reply`` (bytes or None: stay silent) is sent after the first read."""

    def __init__(self, reply: bytes | None):
        self.reply = reply
        self.sock = socket.create_server(("127.0.0.1", 0))
        self.address = f"tcp://127.0.0.1:{self.sock.getsockname()[1]}"
        self.held: list[socket.socket] = []
        threading.Thread(target=self._serve, daemon=True).start()

    def _serve(self):
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            self.held.append(conn)  # kept open: the client sees a live, silent peer
            if self.reply is not None:
                conn.recv(65536)
                conn.sendall(self.reply)

    def close(self):
        for conn in [*self.held, self.sock]:
            conn.close()


@pytest.fixture
def server(request):
    fake = FakeServer(request.param)
    yield fake
    fake.close()


@pytest.mark.parametrize("server", [None], indirect=True)
def test_a_port_that_accepts_and_never_answers_is_one_line_after_the_connect_timeout(server):
    started = time.monotonic()
    with pytest.raises(ConfigError) as info:
        make_executor("dask", scheduler=server.address, connect_timeout=1)
    elapsed = time.monotonic() - started
    assert info.value.key == "--scheduler" and "no answer" in str(info.value) and "--connect-timeout" in str(info.value)
    assert "\n" not in str(info.value)
    assert elapsed < 10  # 1 s handshake limit; before, no limit at all (killed at 600 s in the probe)


# an HTTP server's error reply, as Python's http.server writes it (HTTP/1.0): 3.01 EiB as a Dask frame length
HTTP_REPLY = b"HTTP/1.0 400 Bad request\r\nContent-Type: text/html\r\n\r\n<html>bad request</html>"


@pytest.mark.parametrize("server", [HTTP_REPLY, b"SSH-2.0-OpenSSH_9.6\r\n", b"\x00" * 3], indirect=True)
def test_a_server_that_answers_in_another_protocol_is_not_a_dask_scheduler(server):
    with pytest.raises(ConfigError) as info:
        make_executor("dask", scheduler=server.address, connect_timeout=1)
    message = str(info.value)
    assert info.value.key == "--scheduler" and server.address in message and "\n" not in message
    assert "did not answer as a Dask scheduler" in message or "no answer" in message  # 3 bytes: a short frame


@pytest.mark.parametrize("server", [HTTP_REPLY], indirect=True)
def test_a_run_joining_a_server_that_is_no_scheduler_leaves_no_folder_behind(server, tmp_path, capsys):
    from pig_exudyn.cli import main

    out = tmp_path / "out"
    code = main(
        ["run", str(STUDY), "--no-progress", "--out", str(out), "--executor", "dask", "--scheduler", server.address]
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith("pig-exudyn: error: --scheduler: "), err
    assert not out.exists()  # before: study.yaml was left, so the same command again was refused


@pytest.mark.parametrize(
    "waits, option",
    [
        ({"connect_timeout": 0}, "--connect-timeout"),
        ({"worker_timeout": -1}, "--worker-timeout"),
        ({"worker_timeout": float("nan")}, "--worker-timeout"),
        ({"worker_timeout": 1e9}, "--worker-timeout"),
    ],
)
def test_waits_outside_their_range_are_refused(waits, option):
    with pytest.raises(ConfigError) as info:
        check_dask_waits(**waits)
    assert info.value.key == option and "out of range" in str(info.value)


def test_waits_need_the_dask_executor():
    assert check_dask_waits(worker_timeout=5) == {"worker_timeout": 5.0}
    with pytest.raises(ConfigError) as info:
        make_executor("local", worker_timeout=5)
    assert info.value.key == "--worker-timeout"


# ---------------------------------------------------------------- a cluster without workers


@pytest.fixture
def scheduler_only():
    """A scheduler in this process with no worker (the cluster a run joins at --scheduler)."""
    cluster = distributed.LocalCluster(n_workers=0, processes=False, protocol="tcp", dashboard_address=None)
    yield cluster
    cluster.close()


@pytest.mark.slow
def test_a_run_on_a_cluster_without_workers_stops_after_the_worker_timeout_in_one_line(
    scheduler_only, tmp_path, capsys
):
    from pig_exudyn.cli import main  # here: the workers import this module for its tasks, light is fast
    from pig_exudyn.config.study import load_study
    from pig_exudyn.workflows import study  # noqa: F401  (imported by run: outside the time measured)

    load_study(STUDY)  # the parameter set, read once outside the time measured
    out = tmp_path / "out"
    args = ["run", str(STUDY), "--no-progress", "--out", str(out), "--executor", "dask"]
    args += ["--scheduler", scheduler_only.scheduler_address, "--worker-timeout", "1"]
    codes: list[int] = []
    run = threading.Thread(target=lambda: codes.append(main(args)), daemon=True)  # before: it never returned
    started = time.monotonic()
    run.start()
    run.join(timeout=120)
    assert not run.is_alive() and time.monotonic() - started < 60  # 1 s of waiting, the rest start-up
    err = capsys.readouterr().err.strip().splitlines()
    assert codes == [2] and len(err) == 1, err
    for fragment in ("no Dask worker", "for 1 s (--worker-timeout)", "0 of 3 case(s) done"):  # paper_velocity: 3
        assert fragment in err[0], err[0]
    assert err[0].endswith(
        f"--resume --executor dask --scheduler {scheduler_only.scheduler_address} --worker-timeout 1"
    )
    assert not (out / "summary.json").exists() and not (out / ".pig-exudyn.lock").exists()


@pytest.mark.slow
def test_a_joined_cluster_whose_only_worker_dies_fails_the_cases_left_within_the_worker_timeout(scheduler_only):
    address = scheduler_only.scheduler_address
    worker = subprocess.Popen(
        [sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1", "--no-nanny"]
        + ["--no-dashboard"],
        env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)},  # it imports this module's sleep
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        with make_executor("dask", scheduler=address, timeout=20, worker_timeout=2) as executor:
            wait_for(lambda: executor.client.nthreads(), 60, "the worker to join")
            futures = [executor.submit(sleep, 30) for _ in range(2)]
            wait_for(lambda: any(executor.client.processing().values()), 30, "a task on the worker")
            (pid,) = executor.client.run(os.getpid).values()
            os.kill(pid, signal.SIGKILL)
            killed = time.monotonic()
            done, _ = cf.wait(futures, timeout=20)  # before: both still pending after 160 s
            assert len(done) == 2 and time.monotonic() - killed < 15
            for future in futures:
                assert isinstance(future.exception(), DaskUnavailable)
                assert "no Dask worker" in str(future.exception()) and "2 s (--worker-timeout)" in str(
                    future.exception()
                )
    finally:
        worker.kill()
        worker.wait()


# ---------------------------------------------------------------- a local cluster that loses a worker


@pytest.mark.slow
def test_killing_one_local_worker_fails_only_the_task_it_ran():
    with make_executor("dask", jobs=2) as executor:
        futures = [executor.submit(sleep, 2) for _ in range(3)]
        wait_for(lambda: sum(map(len, executor.client.processing().values())) >= 2, 60, "two running tasks")
        busiest = max(executor.client.processing().items(), key=lambda item: len(item[1]))[0]
        os.kill(executor.client.run(os.getpid, workers=[busiest])[busiest], signal.SIGKILL)
        done, _ = cf.wait(futures, timeout=60)
    assert len(done) == 3
    lost = [f for f in futures if f.exception() is not None]
    assert len(lost) == 1  # before: 2, the one it ran and the one queued on it (KilledWorker)
    assert isinstance(lost[0].exception(), WorkerLost) and "Dask worker" in str(lost[0].exception())
    assert [f.result() for f in futures if f not in lost] == [2, 2]
