"""Checks of command-line option values shared by the subcommands (pure; no Exudyn)."""

from __future__ import annotations

import os

from pig_exudyn.errors import ConfigError

JOBS_PER_CPU = 4  #: --jobs may oversubscribe the CPUs this many times over (a case is one process)


def max_jobs() -> int:
    """Most worker processes ``--jobs`` may ask for on this machine: :data:`JOBS_PER_CPU` per CPU.

    Every job is a process holding a whole model (~100 MB); far more of them than CPUs only thrash
    memory and the scheduler, and ``--jobs 100000`` is a typo, not a plan.
    """
    return JOBS_PER_CPU * (os.cpu_count() or 1)


def check_jobs(jobs: int, key: str = "--jobs") -> int:
    """``jobs`` if it is between 1 and :func:`max_jobs`; else a one-line ConfigError naming ``key``."""
    if jobs < 1:
        raise ConfigError(f"{jobs} is out of range; must be >= 1", key=key)
    if jobs > max_jobs():
        raise ConfigError(
            f"{jobs} is out of range; must be <= {max_jobs()} ({JOBS_PER_CPU} per CPU of this machine, "
            f"{os.cpu_count() or 1})",
            key=key,
        )
    return jobs
